// RobotConfig: one robot described once (docs/robot-config.md), from its YAML file.
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "robot_arg.hpp"

namespace fourws::python {

namespace py = pybind11;
using namespace pybind11::literals;

RobotConfig robotArg(const py::handle& robot) {
  if (robot.is_none()) return RobotConfig::paper();
  if (py::isinstance<RobotConfig>(robot)) return robot.cast<RobotConfig>();
  const py::object path = py::module_::import("os").attr("fspath")(robot);
  if (!py::isinstance<py::str>(path))
    throw std::invalid_argument("robot: expected None, a RobotConfig or a YAML file path");
  return loadRobotConfig(path.cast<std::string>());
}

sim::ActuatorModel actuatorsArg(const std::string& name, const RobotConfig& robot) {
  if (name == "robot") return robot.actuators();
  if (name == "default") return sim::ActuatorModel::defaults();
  if (name == "ideal") return sim::ActuatorModel::ideal();
  throw std::invalid_argument("actuators = '" + name + "': must be 'robot', 'default' or 'ideal'");
}

void bindRobot(py::module_& m) {
  py::class_<RobotConfig>(m, "RobotConfig", R"doc(
One physical robot: geometry, body footprint, limits, simulated motors, tracker tuning and
dynamics, as in a robot YAML file (docs/robot-config.md).

>>> robot = fourws.RobotConfig.from_yaml("robots/paper.yaml")
>>> robot.geometry.L, robot.limits.v_max
)doc")
      .def(py::init<>(), "The paper robot (equal to robots/paper.yaml).")
      .def_static("paper", &RobotConfig::paper, "The seed paper's robot.")
      .def_static(
          "from_yaml",
          [](const py::object& path) {
            const py::object p = py::module_::import("os").attr("fspath")(path);
            return loadRobotConfig(p.cast<std::string>());
          },
          "path"_a,
          "Reads and validates a robot YAML file. Raises ValueError 'PATH: line N: key 'a.b': "
          "what is wrong'.")
      .def_static("from_yaml_text", &parseRobotConfig, "text"_a, "source_name"_a = "robot.yaml",
                  "As from_yaml, on YAML text; source_name starts every error message.")
      .def("to_yaml", &robotConfigToYaml, "The robot as a complete robot file (reads back equal).")
      .def_readonly("name", &RobotConfig::name)
      .def_readonly("geometry", &RobotConfig::geometry)
      .def_readonly("limits", &RobotConfig::limits)
      .def_property_readonly(
          "footprint",
          [](const RobotConfig& r) {
            return py::make_tuple(r.footprint.length(), r.footprint.width(), r.footprint.margin());
          },
          "(length, width, margin) of the body rectangle checked against obstacles, m")
      .def_property_readonly("dt", [](const RobotConfig& r) { return r.tuning.dt; },
                             "the tracker's control period, s")
      .def("__repr__", [](const RobotConfig& r) {
        return "RobotConfig(name='" + r.name + "', L=" +
               std::string(py::str(py::float_(r.geometry.L()))) +
               ", W=" + std::string(py::str(py::float_(r.geometry.W()))) + ")";
      });
}

}  // namespace fourws::python
