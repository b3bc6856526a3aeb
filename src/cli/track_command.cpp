// `fourws track`: track a path in the simulator and write the run folder
// (cli-and-formats.md: trajectory.csv, commands.csv, summary.json, a plot).
#include <malloc.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include "actuator_preset.hpp"
#include "cli_parse.hpp"
#include "commands.hpp"
#include "fourws/angles.hpp"
#include "fourws/eval/closed_loop.hpp"
#include "fourws/sim/faults.hpp"
#include "fourws/io/recorded_path.hpp"
#include "fourws/tracking/reference_trajectory.hpp"
#include "plant_options.hpp"
#include "progress_line.hpp"
#include "run_folder.hpp"
#include "track_run.hpp"

namespace fourws::cli {

io::RecordedPath readTrackPath(const std::string& file,
                                     const tracking::TrackerConfig& config, bool strict_columns) {
  io::RecordedPathOptions o = io::RecordedPathOptions::forRobot(config.geometry, config.limits);
  o.allow_extra_columns = !strict_columns;
  // A planned or hand-written path may be sparse: any step can be driven given time.
  o.max_step = std::numeric_limits<double>::infinity();
  o.max_yaw_step = std::numeric_limits<double>::infinity();
  return io::readRecordedPath(file, o);
}

void keepFreedMemory() {
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TOP_PAD, 64 << 20);
}

nlohmann::json auditJson(const eval::LimitAudit& a) {
  nlohmann::json count = nlohmann::json::object(), worst = nlohmann::json::object();
  for (int k = 0; k < eval::kLimitKinds; ++k) {
    const auto kind = static_cast<eval::LimitKind>(k);
    count[eval::limitKindName(kind)] = a.violations(kind);
    worst[eval::limitKindName(kind)] = a.worstExcess(kind);
  }
  return {{"steps", a.steps}, {"violating_steps", a.violating_steps},
          {"non_finite", a.non_finite}, {"violations", count}, {"worst_excess", worst}};
}

std::string auditText(const eval::LimitAudit& a) {
  std::ostringstream os;
  for (int k = 0; k < eval::kLimitKinds; ++k)
    os << (k ? ", " : "") << eval::limitKindName(static_cast<eval::LimitKind>(k)) << " "
       << a.count[static_cast<std::size_t>(k)];
  return os.str();
}

nlohmann::json metricsJson(const eval::RunMetrics& m) {
  const nlohmann::json audit = auditJson(m.audit);
  return {{"finished", m.finished},
          {"tracker_finished", m.tracker_finished},
          {"completion_time", m.completion_time},
          {"time_bound", m.time_bound},
          {"reference_duration", m.reference_duration},
          {"completion_ratio", m.completion_ratio},
          {"reference_ratio", m.reference_ratio},
          {"rms_cross_track", m.rms_cross_track},
          {"max_cross_track", m.max_cross_track},
          {"rms_heading", m.rms_heading},
          {"finish_position_error", m.finish_position_error},
          {"finish_heading_error", m.finish_heading_error},
          {"final_position_error", m.final_position_error},
          {"flips", m.flips},
          {"steering_travel", m.steering_travel},
          {"mean_slip", m.mean_slip},
          {"friction_utilization_max", m.friction_utilization_max},
          {"friction_utilization_p99", m.friction_utilization_p99},
          {"slip_speed_max", m.slip_speed_max},
          {"slip_angle_max", m.slip_angle_max},
          {"rms_pose_error", m.rms_pose_error},
          {"max_pose_error", m.max_pose_error},
          {"limit_violations", m.limit_violations},
          {"violations", audit["violations"]},
          {"violation_worst_excess", audit["worst_excess"]},
          {"clamped_share", m.clamped_share},
          {"clamped_steps", m.clamped_steps},
          {"clamped_converged", m.clamped_converged},
          {"clamped_all_steps", m.clamped_all_steps},
          {"clamp_max_delta_change", m.clamp_max_delta_change},
          {"clamp_max_speed_change", m.clamp_max_speed_change},
          {"solver_steps", m.solver_steps},
          {"solve_p50", m.solve_p50},
          {"solve_p99", m.solve_p99},
          {"solve_max", m.solve_max},
          {"step_max", m.step_max},
          {"fallbacks", m.fallbacks},
          {"cold_restarts", m.cold_restarts},
          {"mean_iterations", m.mean_iterations},
          {"max_iterations", m.max_iterations},
          {"resteers", m.resteers},
          {"steps", m.steps}};
}

nlohmann::json faultJson(const eval::FaultReport& f) {
  nlohmann::json j;
  nlohmann::json specs = nlohmann::json::array();
  for (const sim::Fault& x : f.injected) specs.push_back(sim::toString(x));
  j["kind"] = f.injected.empty() ? "none" : sim::toString(f.injected.front().kind);
  j["t"] = f.t ? nlohmann::json(*f.t) : nlohmann::json(nullptr);
  j["faults"] = specs;
  j["detected"] = f.detected;
  j["detected_at"] = f.detected ? nlohmann::json(f.detected_at) : nlohmann::json(nullptr);
  j["stopped_at"] = f.stopped ? nlohmann::json(f.stopped_at) : nlohmann::json(nullptr);
  j["distance_after"] = f.distance_after;
  j["result"] = f.detected ? f.result : std::string("none");
  j["check"] = f.check;
  j["wheel"] = f.wheel >= 0 ? nlohmann::json(f.wheel + 1) : nlohmann::json(nullptr);
  j["value"] = f.detected ? nlohmann::json(f.value) : nlohmann::json(nullptr);
  j["bound"] = f.detected ? nlohmann::json(f.bound) : nlohmann::json(nullptr);
  return j;
}

nlohmann::json limitsJson(const tracking::TrackerConfig& c) {
  return {{"L", c.geometry.L()},
          {"W", c.geometry.W()},
          {"v_max", c.limits.v_max},
          {"mu", c.limits.mu},
          {"g", c.limits.g},
          {"steer_rate_max", c.limits.steer_rate_max},
          {"steer_accel_max", c.limits.steer_accel_max},
          {"steer_lag_tau", c.limits.steer_lag_tau},
          {"drive_accel_max", c.limits.drive_accel_max},
          {"dt", c.dt}};
}

namespace {

struct TrackArgs {
  std::string path, tracker = "ipopt", actuators = "default", out, start, robot;
  std::uint64_t seed = 0;
  PlantArgs plant;
  std::optional<double> dt;  // default: the robot's tracker.dt (0.02 s for the paper robot)
  std::vector<std::string> faults;  // --fault KIND@T[:WHEEL]
  bool json = false, quiet = false, no_plot = false, strict_columns = false;
};

int runTrack(const TrackArgs& a) {
  keepFreedMemory();
  const RobotConfig robot = robotFromOption(a.robot);
  tracking::TrackerConfig config = robot.trackerConfig();
  if (a.dt) config.dt = *a.dt;
  try {
    config.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("--dt: ") + e.what());
  }
  const tracking::TrackerKind kind = tracking::parseTrackerKind(a.tracker);
  const io::RecordedPath path = readTrackPath(a.path, config, a.strict_columns);
  if (!a.quiet)
    for (const auto& w : path.warnings) std::cerr << "fourws track: warning: " << w << "\n";
  const sim::ActuatorModel act = actuatorPreset(a.actuators, robot);
  eval::RunOptions opt;
  opt.actuators = act;
  opt.seed = a.seed;
  opt.sensors = sensorsFromArgs(a.plant);
  for (const std::string& f : a.faults) {
    try {
      opt.faults.push_back(sim::parseFault(f));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("--fault: ") + e.what());
    }
  }
  const std::unique_ptr<sim::Plant> plant = makeRunPlant(a.plant, robot, act, a.seed);
  try {
    eval::FaultInjector(opt.faults).requireSupported(*plant);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("--fault: ") + e.what());
  }
  if (!a.start.empty()) opt.start = parsePose(a.start, "--start");
  std::optional<tracking::ReferenceTrajectory> ref;
  try {
    std::vector<double> times = path.times;  // followed from its first row (as replay)
    for (double& t : times) t -= path.times.empty() ? 0.0 : path.times.front();
    ref = times.empty() ? tracking::ReferenceTrajectory::fromPath(path.poses, config)
                        : tracking::ReferenceTrajectory::fromTimedPath(path.poses, times, config);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(a.path + ": " + e.what());
  }
  auto tracker = tracking::makeTracker(kind, config, *ref);
  ProgressLine bar("track", a.quiet || a.json);
  opt.on_progress = [&bar](double f) { bar.update(f); };
  const eval::TrackingRun run = eval::runTracking(*tracker, *ref, config, *plant, opt);
  bar.clear();

  const std::filesystem::path dir(a.out);
  nlohmann::json summary = limitsJson(config);
  summary["tracker"] = a.tracker;
  summary["path"] = a.path;
  summary["actuators"] = a.actuators;
  summary.update(plantJson(a.plant));
  summary["robot"] = robot.name;
  summary["robot_file"] = a.robot.empty() ? std::string("(paper robot, built in)") : a.robot;
  summary["seed"] = a.seed;
  summary["path_length"] = ref->length();
  const auto solver = a.tracker == "nlopt" ? tracking::SolverKind::Nlopt : tracking::SolverKind::Ipopt;
  summary["horizon_steps"] = tracking::horizonSteps(config, solver);
  summary["horizon_s"] = tracking::horizonSeconds(config, solver);
  summary["metrics"] = metricsJson(run.metrics);
  summary["fault"] = faultJson(run.fault);
  try {
    writeRunFolder(dir, run, summary);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("--out: ") + e.what());
  }
  // A fault that stopped the run (or a false alarm) fails it, as not finishing does.
  int code = run.metrics.finished && !run.fault.detected ? kExitOk : kExitFailed;
  if (!a.no_plot) {
    if (!runPlotScript("plot_run.py", "\"" + a.out + "\"")) {
      std::cerr << "fourws track: the plot (scripts/plot_run.py) failed\n";
      code = kExitFailed;
    }
  }
  const auto& m = run.metrics;
  if (a.json) {
    std::cout << summary.dump(2) << "\n";
  } else if (!a.quiet) {
    std::ostringstream os;
    os.precision(4);
    os << a.tracker << " on " << a.path << " (" << a.plant.plant << " plant, " << a.actuators
       << " actuators, " << a.plant.sensors << " sensors, seed " << a.seed << "): "
       << (m.finished             ? "finished"
           : run.fault.detected ? "STOPPED by a fault (" + run.fault.result + ")"
           : m.tracker_finished ? "NOT finished (gave up away from the end)"
                                : "NOT finished (time limit)")
       << " in " << m.completion_time << " s, bound " << m.time_bound << " s (x"
       << m.completion_ratio << "), reference " << m.reference_duration << " s (x"
       << m.reference_ratio << ")\n"
       << "cross-track RMS " << m.rms_cross_track * 1e3 << " mm, max "
       << m.max_cross_track * 1e3 << " mm; heading RMS " << m.rms_heading * 180.0 / kPi
       << " deg; final position error " << m.final_position_error * 1e3 << " mm\n"
       << "limit violations " << m.limit_violations << " (audit: " << auditText(m.audit);
    os << "), clamped " << m.clamped_share * 100.0 << " % of " << m.solver_steps
       << " solver steps (" << m.clamped_converged << " converged; max change "
       << m.clamp_max_delta_change << " rad, " << m.clamp_max_speed_change << " m/s)\n"
       << "fallbacks " << m.fallbacks << ", flips " << m.flips << ", steering travel "
       << m.steering_travel << " rad\n";
    if (a.plant.plant == "mujoco")
      os << "tyres: friction utilization max " << m.friction_utilization_max << ", p99 "
         << m.friction_utilization_p99 << "; slip speed max " << m.slip_speed_max * 1e3
         << " mm/s, slip angle max " << m.slip_angle_max * 180.0 / kPi << " deg\n";
    os << "measured pose error RMS " << m.rms_pose_error * 1e3 << " mm, max "
       << m.max_pose_error * 1e3 << " mm\n"
       << "solver step time p50 " << m.solve_p50 * 1e6 << " us, p99 " << m.solve_p99 * 1e6
       << " us, max " << m.solve_max * 1e6 << " us over " << m.solver_steps << " steps\n"
       << "run folder: " << a.out << "\n";
    const eval::FaultReport& f = run.fault;
    if (!f.injected.empty() || f.detected) {
      os << "fault";
      for (const sim::Fault& x : f.injected) os << " " << sim::toString(x);
      if (f.detected) {
        os << ": detected at " << f.detected_at << " s (" << f.result << ", " << f.check;
        if (f.wheel >= 0) os << ", wheel " << f.wheel + 1;
        os << "), ";
        if (f.stopped)
          os << "stopped at " << f.stopped_at << " s";
        else
          os << "NOT stopped";
      } else {
        os << ": NOT detected";
      }
      os << ", " << f.distance_after << " m after the fault\n";
    }
    std::cout << os.str();
  }
  return code;
}

}  // namespace

void addTrackCommand(CLI::App& app, int& exit_code) {
  CLI::App* sub = app.add_subcommand(
      "track",
      "Track a path (CSV x,y,yaw[,t]) with the simulated robot (default: the paper robot on "
      "the MuJoCo plant, default sensors) and write the run folder: trajectory.csv (the true "
      "state), measurements.csv (what the tracker saw), commands.csv, summary.json, run.png. "
      "Exit 1 when the run does not finish.");
  auto a = std::make_shared<TrackArgs>();
  sub->add_option("--path", a->path, "path CSV: x,y,yaw (m, m, rad), optional t (s)")->required();
  sub->add_option("--tracker", a->tracker,
                  "ipopt, nlopt, direct, swerve, or ipopt-rbeta (Ipopt in (R, beta_R) directly, "
                  "for comparison)")
      ->check(CLI::IsMember({"ipopt", "nlopt", "direct", "swerve", "ipopt-rbeta"}))
      ->capture_default_str();
  sub->add_option("--actuators", a->actuators, "actuator preset: ideal or default")
      ->check(CLI::IsMember({"ideal", "default"}))
      ->capture_default_str();
  sub->add_option("--seed", a->seed, "seed of the actuator and sensor noise")->capture_default_str();
  addPlantOptions(sub, a->plant);
  sub->add_option("--dt", a->dt, "control period, s (default: the robot's, 0.02 s for the paper robot)");
  sub->add_option("--robot", a->robot, kRobotHelp);
  sub->add_option("--start", a->start, "start pose x,y,yaw (default: the path's first pose)");
  sub->add_option("--fault", a->faults,
                  "inject a fault, repeatable: KIND@T[:WHEEL] with KIND steer-stuck, drive-lost, "
                  "pose-dropout, pose-jump or slippery (mujoco only), T in s, WHEEL 1-4 "
                  "(default 1; steer-stuck and drive-lost only); exit 1 when it stops the run");
  sub->add_option("--out", a->out, "run folder")->required();
  sub->add_flag("--strict-columns", a->strict_columns,
                "columns other than x, y, yaw, t are an error (default: ignored, with a warning)");
  sub->add_flag("--json", a->json, "print summary.json on stdout");
  sub->add_flag("--quiet", a->quiet, "no summary or warnings on stdout/stderr");
  sub->add_flag("--no-plot", a->no_plot, "skip run.png");
  sub->callback([a, &exit_code]() { exit_code = runTrack(*a); });
}

}  // namespace fourws::cli

namespace fourws::cli {

void addTrackingCommands(CLI::App& app, CLI::App& bench, int& exit_code) {
  addTrackCommand(app, exit_code);
  addBenchTrackCommand(bench, exit_code);
}

}  // namespace fourws::cli
