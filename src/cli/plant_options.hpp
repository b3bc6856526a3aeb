#pragma once
// The flags `--plant kinematic|mujoco` and `--sensors ideal|default` of the commands that run a
// tracker (cli-and-formats.md: mujoco by default for demo, track and bench track; kinematic for
// bench soak), and the plant they build.

#include <cstdint>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "fourws/config/robot_config.hpp"
#include "fourws/config/robot_plant.hpp"
#include "fourws/sim/actuator_model.hpp"
#include "fourws/sim/plant.hpp"
#include "fourws/sim/sensors.hpp"

namespace fourws::cli {

struct PlantArgs {
  std::string plant = "mujoco";
  std::string sensors = "default";
};

/// Adds --plant and --sensors to `sub`, with the defaults already in `args`.
void addPlantOptions(CLI::App* sub, PlantArgs& args);

/// The plant kind of `args`. @throws std::invalid_argument naming --plant.
config::PlantKind plantKindFromArgs(const PlantArgs& args);

/// The plant of `args` for `robot` driven through `act`, seeded with `seed` (at rest at the
/// origin: runTracking resets it to the run's start).
/// @throws std::invalid_argument naming --plant or the robot field.
std::unique_ptr<sim::Plant> makeRunPlant(const PlantArgs& args, const RobotConfig& robot,
                                         const sim::ActuatorModel& act, std::uint64_t seed);

/// The sensor model of `args`. @throws std::invalid_argument naming --sensors.
sim::SensorOptions sensorsFromArgs(const PlantArgs& args);

/// {"plant": ..., "sensors": ..., "sensor_model": {the figures}} for summary.json.
nlohmann::json plantJson(const PlantArgs& args);

}  // namespace fourws::cli
