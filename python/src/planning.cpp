// plan(): one OMPL planning call of the robot's footprint on a map_server map.
#include <cmath>
#include <memory>
#include <optional>
#include <string>

#include <pybind11/stl.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "fourws/maps/map_loader.hpp"
#include "fourws/plan_and_track/plan_and_track.hpp"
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

// One map loaded once and the robot's footprint checker on it, for many plans.
struct PyPlanner {
  std::shared_ptr<const maps::OccupancyGrid> grid;  // outlives the planner that checks on it
  std::shared_ptr<const planning::PathPlanner> planner;
  maps::Footprint footprint = maps::Footprint::paperRobot();
  RobotConfig robot = RobotConfig::paper();  // headings and refinement for its wheels
};

PyPlanner makePlanner(const py::object& map_yaml, const py::object& robot) {
  const std::string path = py::module_::import("os").attr("fspath")(map_yaml).cast<std::string>();
  const RobotConfig config = robotArg(robot);
  PyPlanner p;
  p.footprint = config.footprint;
  p.robot = config;
  py::gil_scoped_release release;
  p.grid = std::make_shared<const maps::OccupancyGrid>(maps::loadMap(path));
  p.planner = std::make_shared<const planning::PathPlanner>(*p.grid, config.footprint);
  return p;
}

// work: None (the clock), True (PlanWork's counts) or (planner_polls, refine_evaluations).
std::optional<planning::PlanWork> workArg(const py::object& work) {
  if (work.is_none()) return std::nullopt;
  if (py::isinstance<py::bool_>(work)) {
    if (work.cast<bool>()) return planning::PlanWork{};
    return std::nullopt;
  }
  const auto bad = [&] {
    return std::invalid_argument("work = " + std::string(py::str(work)) +
                                 ": expected None, True or (planner_polls >= 1, refine_evaluations >= 0)");
  };
  if (!py::isinstance<py::sequence>(work) || py::len(work) != 2) throw bad();
  const py::sequence s = work.cast<py::sequence>();
  if (!py::isinstance<py::int_>(s[0]) || !py::isinstance<py::int_>(s[1])) throw bad();
  const long long polls = s[0].cast<long long>(), evals = s[1].cast<long long>();
  if (polls < 1 || evals < 0 || evals > 1'000'000'000) throw bad();
  return planning::PlanWork{static_cast<long>(polls), static_cast<int>(evals)};
}

PlanOutcome planOn(const PyPlanner& p, const py::object& start, const py::object& goal,
                   std::optional<double> time_arg, const std::optional<std::string>& planner, long long seed,
                   const py::object& work) {
  planning::PlanRequest rq;
  rq.start = poseArg(start, "start");
  rq.goal = poseArg(goal, "goal");
  rq.work = workArg(work);
  // With counted work the time is only the guard: 10 s unless given (as `fourws plan`).
  const double time = time_arg.value_or(rq.work ? 10.0 : 1.0);
  if (!std::isfinite(time) || !(time > 0.0))
    throw std::invalid_argument("time = " + std::string(py::str(py::float_(time))) +
                                ": must be finite and > 0 s");
  rq.time_budget = time;
  if (seed < 1 || seed > 0xFFFFFFFFLL)
    throw std::invalid_argument("seed = " + std::to_string(seed) + ": must be in [1, 2^32 - 1]");
  rq.seed = static_cast<std::uint32_t>(seed);
  if (planner) rq.planner = planning::parsePlannerType(*planner);
  rq.geometry = p.robot.geometry;
  rq.limits = p.robot.limits;
  PlanOutcome out;
  out.footprint = p.footprint;
  py::gil_scoped_release release;
  out.result = planForRobot(*p.planner, rq, p.robot.trackerConfig());  // as fourws plan does
  return out;
}

PlanOutcome plan(const py::object& map_yaml, const py::object& start, const py::object& goal,
                 std::optional<double> time, const std::optional<std::string>& planner, const py::object& robot,
                 long long seed, const py::object& work) {
  return planOn(makePlanner(map_yaml, robot), start, goal, time, planner, seed, work);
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
      .def_property_readonly("repeatable", [](const PlanOutcome& p) { return p.result.repeatable; },
                             "planned by counted work (work=...) and ended before the guard: the "
                             "same path for the same arguments however busy the machine")
      .def_property_readonly("planner_polls", [](const PlanOutcome& p) { return p.result.planner_polls; },
                             "polls of the planner's termination condition (its work)")
      .def_property_readonly("refine_evaluations",
                             [](const PlanOutcome& p) { return p.result.refine_evaluations; },
                             "timed references the refinement built")
      .def("__bool__", [](const PlanOutcome& p) { return p.result.solved(); })
      .def("__repr__", [](const PlanOutcome& p) {
        return "PlanResult(status='" + std::string(planning::toString(p.result.status)) +
               "', poses=" + std::to_string(p.result.path.size()) +
               ", length=" + std::string(py::str(py::float_(p.result.length))) + ")";
      });

  py::class_<PyPlanner>(m, "Planner", R"doc(
A map loaded once with the robot's footprint checker, for many plans on it (plan() loads the
map at every call).

>>> planner = fourws.Planner("maps/warehouse.yaml", robot="robots/paper.yaml")
>>> result = planner.plan((4.0, 3.35, 0.0), (20.0, 10.95, np.pi), time=1.0)
)doc")
      .def(py::init(&makePlanner), "map_yaml"_a, "robot"_a = py::none(),
           "Raises ValueError naming the map file, or the robot file and key.")
      .def("plan", &planOn, "start"_a, "goal"_a, "time"_a = py::none(), "planner"_a = py::none(),
           "seed"_a = 1, "work"_a = py::none(), "As fourws.plan() on this map and robot.")
      .def_property_readonly("footprint", [](const PyPlanner& p) {
        return py::make_tuple(p.footprint.length(), p.footprint.width(), p.footprint.margin());
      });

  m.def("plan", &plan, "map_yaml"_a, "start"_a, "goal"_a, "time"_a = py::none(),
        "planner"_a = py::none(), "robot"_a = py::none(), "seed"_a = 1, "work"_a = py::none(), R"doc(
Plans a collision-free path of the robot's footprint from start to goal (x, y, yaw) on a
map_server map (YAML + PGM) with OMPL, within `time` seconds (default 1).

work: None (stop by the clock), True (the library's counts: 50000 planner polls, 1000
refinement references) or (planner_polls, refine_evaluations): stop by counted work, so that
the same arguments give the same path however busy the machine; `time` is then only the guard
(default 10) and PlanResult.repeatable says whether the guard left it alone
(docs/planning.md, "Repeatable planning").

planner: None (RRTConnectRestarts, docs/planning.md) or an OMPL planner name ('RRTConnect',
'RRTstar', 'InformedRRTstar', 'PRMstar', 'LazyPRMstar', 'AITstar', 'BITstar').
robot: None (the paper robot), a RobotConfig or a robot YAML path. seed >= 1.
Returns a PlanResult; raises ValueError for a bad map file or argument.
)doc");
}

}  // namespace fourws::python
