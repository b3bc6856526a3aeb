#pragma once
// The `robot=` and `actuators=` arguments every planning, tracking and simulation call takes.

#include <string>

#include <pybind11/pybind11.h>

#include "fourws/config/robot_config.hpp"
#include "fourws/sim/actuator_model.hpp"

namespace fourws::python {

/// None: the paper robot; a RobotConfig; or a path (str or os.PathLike) of a robot YAML file.
/// @throws std::invalid_argument naming the file, line and key (loadRobotConfig).
RobotConfig robotArg(const pybind11::handle& robot);

/// "robot" (the robot file's actuator model), "default" (sim::ActuatorModel::defaults()) or
/// "ideal" (every command reached at once). @throws std::invalid_argument naming the value.
sim::ActuatorModel actuatorsArg(const std::string& name, const RobotConfig& robot);

}  // namespace fourws::python
