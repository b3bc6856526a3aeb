#pragma once
// The parts of the fourws._fourws extension module, one function per concept (module.cpp calls
// them in order: classes used by a later part are registered first).

#include <pybind11/pybind11.h>

namespace fourws::python {

void bindKinematics(pybind11::module_& m);  // geometry, limits, maneuvers, forward problem
void bindRobot(pybind11::module_& m);       // RobotConfig (robot YAML)
void bindPlanning(pybind11::module_& m);    // plan()
void bindTracking(pybind11::module_& m);    // references, trackers, track(), replay()
void bindSimulation(pybind11::module_& m);  // plants, simulate()

}  // namespace fourws::python
