// plan(): one OMPL planning call of the robot's footprint on a map_server map.
#include <cmath>
#include <optional>
#include <string>

#include <pybind11/stl.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "fourws/maps/map_loader.hpp"
#include "fourws/planning/path_planner.hpp"
#include "robot_arg.hpp"

namespace fourws::python {
namespace {

using namespace pybind11::literals;

// A PlanResult with the footprint it was planned for.
struct PlanOutcome {
  planning::PlanResult result;
  maps::Footprint footprint = maps::Footprint::paperRobot();
};

PlanOutcome plan(const py::object& map_yaml, const py::object& start, const py::object& goal,
                 double time, const std::optional<std::string>& planner, const py::object& robot,
                 long long seed) {
  const std::string map_path = py::module_::import("os").attr("fspath")(map_yaml).cast<std::string>();
  const RobotConfig config = robotArg(robot);
  planning::PlanRequest rq;
  rq.start = poseArg(start, "start");
  rq.goal = poseArg(goal, "goal");
  if (!std::isfinite(time) || !(time > 0.0))
    throw std::invalid_argument("time = " + std::string(py::str(py::float_(time))) +
                                ": must be finite and > 0 s");
  rq.time_budget = time;
  if (seed < 1 || seed > 0xFFFFFFFFLL)
    throw std::invalid_argument("seed = " + std::to_string(seed) + ": must be in [1, 2^32 - 1]");
  rq.seed = static_cast<std::uint32_t>(seed);
  if (planner) rq.planner = planning::parsePlannerType(*planner);
  PlanOutcome out;
  out.footprint = config.footprint;
  py::gil_scoped_release release;
  const maps::OccupancyGrid grid = maps::loadMap(map_path);
  const planning::PathPlanner path_planner(grid, config.footprint);
  out.result = path_planner.plan(rq);
  return out;
}

}  // namespace

void bindPlanning(py::module_& m) {
  py::class_<PlanOutcome>(m, "PlanResult", R"doc(
The outcome of plan(): a value, never an exception. `ok` is True for an exact path.
)doc")
      .def_property_readonly("ok", [](const PlanOutcome& p) { return p.result.solved(); })
      .def_property_readonly("status",
                             [](const PlanOutcome& p) { return planning::toString(p.result.status); },
                             "'exact', 'approximate', 'no_path', 'invalid_start', "
                             "'invalid_goal', 'failed' or 'cancelled'")
      .def_property_readonly("message", [](const PlanOutcome& p) { return p.result.message; })
      .def_property_readonly("planner", [](const PlanOutcome& p) { return p.result.planner; })
      .def_property_readonly("path", [](const PlanOutcome& p) { return posesArray(p.result.path); },
                             "(N, 3) poses x, y, yaw in driving order (m, rad); (0, 3) without a path")
      .def_property_readonly("waypoints",
                             [](const PlanOutcome& p) { return posesArray(p.result.waypoints); },
                             "(M, 3) simplified waypoints the path interpolates")
      .def_property_readonly("length", [](const PlanOutcome& p) { return p.result.length; },
                             "m travelled by the body origin")
      .def_property_readonly("footprint",
                             [](const PlanOutcome& p) {
                               return py::make_tuple(p.footprint.length(), p.footprint.width(),
                                                     p.footprint.margin());
                             },
                             "(length, width, margin) planned for, m")
      .def_property_readonly("goal_distance", [](const PlanOutcome& p) { return p.result.goal_distance; })
      .def_property_readonly("min_clearance", [](const PlanOutcome& p) { return p.result.min_clearance; },
                             "m, footprint to obstacles")
      .def_property_readonly("first_solution_time",
                             [](const PlanOutcome& p) { return p.result.first_solution_time; })
      .def_property_readonly("solve_time", [](const PlanOutcome& p) { return p.result.solve_time; })
      .def_property_readonly("total_time", [](const PlanOutcome& p) { return p.result.total_time; })
      .def("__bool__", [](const PlanOutcome& p) { return p.result.solved(); })
      .def("__repr__", [](const PlanOutcome& p) {
        return "PlanResult(status='" + std::string(planning::toString(p.result.status)) +
               "', poses=" + std::to_string(p.result.path.size()) +
               ", length=" + std::string(py::str(py::float_(p.result.length))) + ")";
      });

  m.def("plan", &plan, "map_yaml"_a, "start"_a, "goal"_a, "time"_a = 1.0,
        "planner"_a = py::none(), "robot"_a = py::none(), "seed"_a = 1, R"doc(
Plans a collision-free path of the robot's footprint from start to goal (x, y, yaw) on a
map_server map (YAML + PGM) with OMPL, within `time` seconds.

planner: None (RRTConnectRestarts, docs/planning.md) or an OMPL planner name ('RRTConnect',
'RRTstar', 'InformedRRTstar', 'PRMstar', 'LazyPRMstar', 'AITstar', 'BITstar').
robot: None (the paper robot), a RobotConfig or a robot YAML path. seed >= 1.
Returns a PlanResult; raises ValueError for a bad map file or argument.
)doc");
}

}  // namespace fourws::python
