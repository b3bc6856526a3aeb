// References, trackers with step(input) -> output for the caller's own loop, and the closed
// loop in the simulator: track() of a reference, replay() of a recorded path file.
#include <cmath>
#include <memory>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>
#include <pybind11/stl.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "fourws/io/recorded_path.hpp"
#include "fourws/tracking/reference_trajectory.hpp"
#include "fourws/tracking/tracker.hpp"
#include "robot_arg.hpp"
#include "closed_loop_run.hpp"

// The CLI's JSON of the metrics (src/cli/track_run.hpp): the summary dict equals the
// "metrics" of a CLI run's summary.json.
#include "track_run.hpp"

namespace fourws::python {
namespace {

using namespace pybind11::literals;

// A reference with the robot it was timed for (trackers and track() take both from it).
struct PyReference {
  RobotConfig robot;
  tracking::ReferenceTrajectory reference;
};

// A tracker's output with the status its step() returned.
struct PyTrackerOutput {
  tracking::TrackerOutput out;
  tracking::TrackerStatus status = tracking::TrackerStatus::Working;
};

// A tracker for the caller's own loop, with the control period of its robot.
struct PyTracker {
  std::unique_ptr<tracking::Tracker> tracker;
  RobotConfig robot;
  double dt = 0.02;
};

py::object jsonToPython(const nlohmann::json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}

py::tuple poseTuple(const Pose2& p) { return py::make_tuple(p.x, p.y, p.yaw); }
py::tuple twistTuple(const Twist& t) { return py::make_tuple(t.vx, t.vy, t.omega); }

// The run as arrays: trajectory (N, 30), commands (N, 16) and measurements (N, 27), see
// TRAJECTORY_COLUMNS, COMMANDS_COLUMNS and MEASUREMENTS_COLUMNS in fourws/__init__.py (the
// columns of trajectory.csv, commands.csv and measurements.csv, with mode and result as numbers).
py::tuple runArrays(const eval::TrackingRun& run) {
  const auto n = static_cast<py::ssize_t>(run.samples.size());
  py::array_t<double> traj({n, py::ssize_t{30}}), cmds({n, py::ssize_t{16}}),
      meas({n, py::ssize_t{27}});
  double* t = traj.mutable_data();
  double* c = cmds.mutable_data();
  double* m = meas.mutable_data();
  for (const eval::RunSample& s : run.samples) {
    const double row[10] = {s.t,        s.pose.x,     s.pose.y, s.pose.yaw,     s.twist.vx,
                            s.twist.vy, s.twist.omega, s.slip,  s.cross_track, s.heading_error};
    for (double v : row) *t++ = v;
    for (double d : s.delta) *t++ = d;
    for (double v : s.V) *t++ = v;
    for (const auto& w : s.contact) *t++ = w.slip_speed;
    for (const auto& w : s.contact) *t++ = w.slip_angle;
    for (const auto& w : s.contact) *t++ = w.utilization;
    const tracking::TrackerInput& in = s.measured;
    const double mrow[10] = {s.t,
                             in.pose.x,
                             in.pose.y,
                             in.pose.yaw,
                             s.measured_twist.vx,
                             s.measured_twist.vy,
                             s.measured_twist.omega,
                             s.measured_slip,
                             s.measured_cross_track,
                             s.measured_heading_error};
    for (double v : mrow) *m++ = v;
    for (double d : in.delta) *m++ = d;
    for (double v : in.V) *m++ = v;
    for (double r : in.delta_rate) *m++ = r;
    *m++ = in.pose_age;
    for (double q : in.drive_torque) *m++ = q;
    const tracking::TrackerOutput& o = s.output;
    *c++ = s.t;
    *c++ = o.icr.R();
    *c++ = o.icr.beta();
    *c++ = static_cast<double>(static_cast<int>(o.icr.direction()));
    for (double d : o.commands.delta) *c++ = d;
    for (double v : o.commands.V) *c++ = v;
    *c++ = o.mode == tracking::TrackerMode::Tracking ? 0.0 : 1.0;
    *c++ = static_cast<double>(static_cast<int>(s.result));
    *c++ = s.solve_seconds * 1e6;
    *c++ = o.iterations;
  }
  return py::make_tuple(traj, cmds, meas);
}

// track() and replay(): the run, its arrays and its summary as a dict.
py::dict trackResult(const eval::TrackingRun& run, const PyReference& ref,
                     const std::string& tracker_name, const TrackSettings& settings,
                     py::dict summary) {
  const py::tuple arrays = runArrays(run);
  summary["tracker"] = tracker_name;
  summary["robot"] = ref.robot.name;
  summary["plant"] = settings.plant;
  summary["sensors"] = settings.sensors;
  summary["actuators"] = settings.actuators;
  summary["seed"] = settings.seed;
  summary["reference"] = py::dict("poses"_a = ref.reference.nodes().size(),
                                  "length"_a = ref.reference.length(),
                                  "duration"_a = ref.reference.duration());
  summary["metrics"] = jsonToPython(cli::metricsJson(run.metrics));
  py::dict out;
  out["trajectory"] = arrays[0];
  out["commands"] = arrays[1];
  out["measurements"] = arrays[2];
  out["summary"] = summary;
  out["finished"] = run.metrics.finished;
  return out;
}

py::dict track(const PyReference& ref, const std::string& tracker, const std::string& plant,
               const std::string& sensors, const std::string& actuators, std::uint64_t seed,
               double time_limit) {
  const tracking::TrackerConfig config = ref.robot.trackerConfig();
  auto trk = tracking::makeTracker(tracking::parseTrackerKind(tracker), config, ref.reference);
  const TrackSettings settings{plant, sensors, actuators, seed, time_limit};
  eval::TrackingRun run;
  {
    py::gil_scoped_release release;
    run = runTrack(*trk, ref.reference, ref.robot, config, settings);
  }
  return trackResult(run, ref, trk->name(), settings, py::dict("command"_a = "track"));
}

py::dict replay(const py::object& path, const py::object& robot, const std::string& tracker,
                const std::string& plant, const std::string& sensors,
                const std::string& actuators, std::uint64_t seed,
                bool repair, double speed_margin, double max_step, double max_yaw_step,
                double time_limit) {
  const std::string file = py::module_::import("os").attr("fspath")(path).cast<std::string>();
  const RobotConfig robot_config = robotArg(robot);
  const tracking::TrackerConfig config = robot_config.trackerConfig();
  io::RecordedPathOptions popt;
  try {
    popt = io::RecordedPathOptions::forRobot(config.geometry, config.limits, speed_margin);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("speed_margin: ") + e.what());
  }
  if (!(max_step > 0.0)) throw std::invalid_argument("max_step: must be > 0 m");
  if (!(max_yaw_step > 0.0)) throw std::invalid_argument("max_yaw_step: must be > 0 rad");
  popt.repair = repair;
  popt.allow_extra_columns = true;  // a trajectory.csv of an earlier run replays as it is
  popt.max_step = max_step;
  popt.max_yaw_step = max_yaw_step;
  const io::RecordedPath recorded = io::readRecordedPath(file, popt);
  std::vector<double> times = recorded.times;
  const double t0 = times.empty() ? 0.0 : times.front();
  for (double& t : times) t -= t0;  // the run starts at the first row
  std::optional<tracking::ReferenceTrajectory> timed;
  try {
    timed = times.empty()
                ? tracking::ReferenceTrajectory::fromPath(recorded.poses, config)
                : tracking::ReferenceTrajectory::fromTimedPath(recorded.poses, times, config);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(file + ": " + e.what());
  }
  const PyReference ref{robot_config, *timed};
  auto trk = tracking::makeTracker(tracking::parseTrackerKind(tracker), config, ref.reference);
  const TrackSettings settings{plant, sensors, actuators, seed, time_limit};
  eval::TrackingRun run;
  {
    py::gil_scoped_release release;
    run = runTrack(*trk, ref.reference, ref.robot, config, settings);
  }
  const auto& rep = recorded.repairs;
  py::dict summary("command"_a = "replay", "path"_a = file);
  summary["input"] = py::dict("rows"_a = recorded.poses.size(), "timed"_a = recorded.timed(),
                              "wrapped_yaws"_a = recorded.wrapped_yaws, "t0"_a = t0);
  summary["repairs"] = py::dict("duplicate_rows"_a = rep.duplicate_rows,
                                "repeated_times"_a = rep.repeated_times,
                                "non_finite_rows"_a = rep.non_finite_rows, "total"_a = rep.total());
  summary["warnings"] = recorded.warnings;
  return trackResult(run, ref, trk->name(), settings, summary);
}

PyReference referenceFromPath(const py::object& path, const py::object& robot,
                              const py::object& start_delta) {
  RobotConfig r = robotArg(robot);
  const std::vector<Pose2> poses = pathArg(path, "path");
  const PerWheel<double> d0 = wheelsArg(start_delta, "start_delta");
  auto ref = tracking::ReferenceTrajectory::fromPath(poses, r.trackerConfig(), d0);
  return PyReference{std::move(r), std::move(ref)};
}

PyReference referenceFromTimedPath(const py::object& path, const py::object& times,
                                   const py::object& robot, const py::object& start_delta) {
  RobotConfig r = robotArg(robot);
  const std::vector<Pose2> poses = pathArg(path, "path");
  const DoubleArray t = py::cast<DoubleArray>(times);
  if (t.ndim() != 1 || t.shape(0) != static_cast<py::ssize_t>(poses.size()))
    throw std::invalid_argument("times: expected shape (" + std::to_string(poses.size()) +
                                ",) (one per pose), got shape " + shapeText(t));
  const std::vector<double> tv(t.data(), t.data() + t.size());
  const PerWheel<double> d0 = wheelsArg(start_delta, "start_delta");
  auto ref = tracking::ReferenceTrajectory::fromTimedPath(poses, tv, r.trackerConfig(), d0);
  return PyReference{std::move(r), std::move(ref)};
}

tracking::TrackerInput makeInput(double t, const py::object& pose, const py::object& delta,
                                 const py::object& delta_rate, const py::object& V) {
  tracking::TrackerInput in;
  in.t = t;
  in.pose = poseArg(pose, "pose");
  in.delta = wheelsArg(delta, "delta");
  in.delta_rate = wheelsArg(delta_rate, "delta_rate");
  in.V = wheelsArg(V, "V");
  return in;
}

const char* modeName(tracking::TrackerMode m) {
  return m == tracking::TrackerMode::Tracking ? "tracking" : "resteering";
}

}  // namespace

void bindTracking(py::module_& m) {
  py::class_<PyReference>(m, "Reference", R"doc(
A timed reference from a path of poses for one robot: constant-ICR segments, legs between
re-steering stops, the fastest speed profile under the robot's limits (the time-optimal bound).

>>> ref = fourws.Reference.from_path(result.path, robot="robots/paper.yaml")
>>> ref.duration, ref.sample(1.5)["pose"]
)doc")
      .def_static("from_path", &referenceFromPath, "path"_a, "robot"_a = py::none(),
                  "start_delta"_a = py::none(),
                  "Times an (N, 3) path (x, y, yaw) for the robot (None: the paper robot, a "
                  "RobotConfig or a YAML path). Raises ValueError naming the pose ('poses[3].yaw').")
      .def_static("from_timed_path", &referenceFromTimedPath, "path"_a, "times"_a,
                  "robot"_a = py::none(), "start_delta"_a = py::none(),
                  "Follows the given times (s, strictly increasing, one per pose).")
      .def_property_readonly("duration", [](const PyReference& r) { return r.reference.duration(); },
                             "s")
      .def_property_readonly("length", [](const PyReference& r) { return r.reference.length(); },
                             "m travelled by the body origin")
      .def_property_readonly("nodes", [](const PyReference& r) { return posesArray(r.reference.nodes()); },
                             "(M, 3) the path's distinct poses")
      .def_property_readonly("legs", [](const PyReference& r) { return r.reference.legs().size(); },
                             "number of legs (stretches driven without stopping)")
      .def_property_readonly("robot", [](const PyReference& r) { return r.robot; })
      .def(
          "sample",
          [](const PyReference& r, double t) {
            const tracking::ReferenceSample s = r.reference.sample(t);
            return py::dict("pose"_a = poseTuple(s.pose), "twist"_a = twistTuple(s.twist),
                            "segment"_a = s.segment, "leg"_a = s.leg,
                            "stationary"_a = s.stationary);
          },
          "t"_a, "The reference at time t (s): dict of pose, twist (body frame), segment, leg, stationary.")
      .def(
          "poses",
          [](const PyReference& r, DoubleArray t) {
            const Column times(std::move(t), "t");
            std::vector<Pose2> poses(static_cast<std::size_t>(times.size()));
            for (py::ssize_t i = 0; i < times.size(); ++i)
              poses[static_cast<std::size_t>(i)] = r.reference.sample(times[i]).pose;
            return posesArray(poses);
          },
          "t"_a, "The reference poses at the times t (N,), shape (N, 3).")
      .def("__repr__", [](const PyReference& r) {
        return "Reference(poses=" + std::to_string(r.reference.nodes().size()) +
               ", length=" + std::string(py::str(py::float_(r.reference.length()))) +
               ", duration=" + std::string(py::str(py::float_(r.reference.duration()))) + ")";
      });

  py::class_<tracking::TrackerInput>(m, "TrackerInput", R"doc(
The measured state of the robot at the control instant: t (s, non-decreasing), pose (x, y, yaw),
the actual steering angles delta, steering rates delta_rate and wheel speeds V (4 each).
)doc")
      .def(py::init(&makeInput), "t"_a = 0.0, "pose"_a = py::make_tuple(0.0, 0.0, 0.0),
           "delta"_a = py::none(), "delta_rate"_a = py::none(), "V"_a = py::none())
      .def_readwrite("t", &tracking::TrackerInput::t)
      .def_property(
          "pose", [](const tracking::TrackerInput& in) { return poseTuple(in.pose); },
          [](tracking::TrackerInput& in, const py::object& p) { in.pose = poseArg(p, "pose"); })
      .def_property(
          "delta", [](const tracking::TrackerInput& in) { return wheelsArray(in.delta); },
          [](tracking::TrackerInput& in, const py::object& v) { in.delta = wheelsArg(v, "delta"); })
      .def_property(
          "delta_rate", [](const tracking::TrackerInput& in) { return wheelsArray(in.delta_rate); },
          [](tracking::TrackerInput& in, const py::object& v) {
            in.delta_rate = wheelsArg(v, "delta_rate");
          })
      .def_property(
          "V", [](const tracking::TrackerInput& in) { return wheelsArray(in.V); },
          [](tracking::TrackerInput& in, const py::object& v) { in.V = wheelsArg(v, "V"); });

  py::class_<PyTrackerOutput>(m, "TrackerOutput", R"doc(
One control step's command: send `delta` and `V` to the wheels for the next period.
)doc")
      .def_property_readonly("status", [](const PyTrackerOutput& o) { return tracking::toString(o.status); },
                             "'working', 'finished', 'fallback_shifted', 'fallback_geometric' or "
                             "'error_invalid_input'")
      .def_property_readonly("delta", [](const PyTrackerOutput& o) { return wheelsArray(o.out.commands.delta); },
                             "commanded steering angles, rad (4,)")
      .def_property_readonly("V", [](const PyTrackerOutput& o) { return wheelsArray(o.out.commands.V); },
                             "commanded wheel speeds, m/s (4,)")
      .def_property_readonly("icr",
                             [](const PyTrackerOutput& o) {
                               return py::make_tuple(o.out.icr.R(), o.out.icr.beta(),
                                                     static_cast<int>(o.out.icr.direction()));
                             },
                             "target ICR (R, beta, d)")
      .def_property_readonly("twist", [](const PyTrackerOutput& o) { return twistTuple(o.out.twist); },
                             "target body twist (vx, vy, omega)")
      .def_property_readonly("mode", [](const PyTrackerOutput& o) { return modeName(o.out.mode); },
                             "'tracking' or 'resteering'")
      .def_property_readonly("reference_time", [](const PyTrackerOutput& o) { return o.out.reference_time; })
      .def_property_readonly("iterations", [](const PyTrackerOutput& o) { return o.out.iterations; })
      .def_property_readonly("limited", [](const PyTrackerOutput& o) { return o.out.limited; })
      .def_property_readonly("solver_ran", [](const PyTrackerOutput& o) { return o.out.solver_ran; })
      .def_property_readonly("step_seconds", [](const PyTrackerOutput& o) { return o.out.step_seconds; })
      .def("__repr__", [](const PyTrackerOutput& o) {
        return std::string("TrackerOutput(status='") + tracking::toString(o.status) + "', mode='" +
               modeName(o.out.mode) + "')";
      });

  py::class_<PyTracker>(m, "Tracker", R"doc(
A path tracker for the caller's own control loop (ruckig style): step(input) once every `dt`
seconds from the robot's measurements; it never raises in the loop (non-finite input gives
status 'error_invalid_input' and a stop command).

>>> trk = fourws.Tracker(ref, kind="ipopt")
>>> out = trk.step(fourws.TrackerInput(t=0.0, pose=(0, 0, 0)))
>>> out.delta, out.V
)doc")
      .def(py::init([](const PyReference& ref, const std::string& kind) {
             const tracking::TrackerConfig c = ref.robot.trackerConfig();
             return PyTracker{tracking::makeTracker(tracking::parseTrackerKind(kind), c, ref.reference),
                              ref.robot, c.dt};
           }),
           "reference"_a, "kind"_a = "ipopt",
           "kind: 'ipopt', 'nlopt', 'direct', 'swerve' or 'ipopt-rbeta'. Raises ValueError naming "
           "the value.")
      .def(
          "step",
          [](PyTracker& t, const tracking::TrackerInput& in) {
            PyTrackerOutput o;
            py::gil_scoped_release release;
            o.status = t.tracker->step(in, o.out);
            return o;
          },
          "input"_a, "One control step: the command for the next period.")
      .def("reset", [](PyTracker& t) { t.tracker->reset(); }, "Back to the state after construction.")
      .def(
          "set_reference",
          [](PyTracker& t, const PyReference& ref) { t.tracker->setReference(ref.reference); },
          "reference"_a, "Takes a new reference from the next step on, while the robot moves.")
      .def_property_readonly("name", [](const PyTracker& t) { return t.tracker->name(); })
      .def_property_readonly("dt", [](const PyTracker& t) { return t.dt; }, "control period, s")
      .def_property_readonly("stats", [](const PyTracker& t) {
        const tracking::TrackerStats& s = t.tracker->stats();
        return py::dict("steps"_a = s.steps, "fallbacks_shifted"_a = s.fallbacks_shifted,
                        "fallbacks_geometric"_a = s.fallbacks_geometric, "resteers"_a = s.resteers);
      });

  m.def("_track", &track, "reference"_a, "tracker"_a = "ipopt", "plant"_a = "mujoco",
        "sensors"_a = "default", "actuators"_a = "robot", "seed"_a = 0, "time_limit"_a = 0.0);
  m.def("_replay", &replay, "path"_a, "robot"_a = py::none(), "tracker"_a = "ipopt",
        "plant"_a = "kinematic", "sensors"_a = "ideal", "actuators"_a = "robot", "seed"_a = 0, "repair"_a = false,
        "speed_margin"_a = 0.1, "max_step"_a = 1.0, "max_yaw_step"_a = 0.7853981633974483,
        "time_limit"_a = 0.0);
}

}  // namespace fourws::python
