#include "closed_loop_run.hpp"

#include <cmath>
#include <memory>
#include <stdexcept>

#include "fourws/config/robot_plant.hpp"
#include "robot_arg.hpp"

namespace fourws::python {

eval::TrackingRun runTrack(tracking::Tracker& tracker, const tracking::ReferenceTrajectory& reference,
                           const RobotConfig& robot, const tracking::TrackerConfig& config,
                           const TrackSettings& settings) {
  const config::PlantKind kind = config::parsePlantKind(settings.plant);
  const sim::SensorOptions sensors = sim::sensorOptions(sim::parseSensorPreset(settings.sensors));
  if (!std::isfinite(settings.time_limit) || settings.time_limit < 0.0)
    throw std::invalid_argument("time_limit = " + std::to_string(settings.time_limit) +
                                ": must be finite and >= 0 s (0: 2 x duration + 10 s)");
  eval::RunOptions opt;
  opt.actuators = actuatorsArg(settings.actuators, robot);
  opt.seed = settings.seed;
  opt.time_limit = settings.time_limit;
  opt.sensors = sensors;
  const std::unique_ptr<sim::Plant> plant = config::makePlant(kind, robot, opt.actuators, opt.seed);
  return eval::runTracking(tracker, reference, config, *plant, opt);
}

}  // namespace fourws::python
