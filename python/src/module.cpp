// fourws._fourws: the compiled half of the `fourws` Python package (python/fourws/__init__.py
// re-exports it with the pure-Python result types).
#include "bindings.hpp"

PYBIND11_MODULE(_fourws, m) {
  m.doc() = "fourws: planning, tracking and the ICR maneuver algorithm of 4WS4WD robots.";
  // pybind11 already turns std::invalid_argument into ValueError with its message, and
  // std::runtime_error into RuntimeError.
  fourws::python::bindKinematics(m);
  fourws::python::bindRobot(m);
  fourws::python::bindPlanning(m);
  fourws::python::bindTracking(m);
  fourws::python::bindSimulation(m);
}
