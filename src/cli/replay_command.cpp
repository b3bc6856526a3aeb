// `fourws replay`: a recorded path or timed trajectory in, the wheel commands the robot would
// be sent out, with the predicted (simulated) motion and its metrics (docs/replay.md).
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include "cli_parse.hpp"
#include "commands.hpp"
#include "fourws/config/robot_config.hpp"
#include "fourws/eval/closed_loop.hpp"
#include "fourws/io/path_csv.hpp"
#include "fourws/io/recorded_path.hpp"
#include "fourws/tracking/reference_trajectory.hpp"
#include "progress_line.hpp"
#include "run_folder.hpp"
#include "track_run.hpp"

namespace fourws::cli {
namespace {

struct ReplayArgs {
  std::string path, tracker = "ipopt", robot, actuators = "robot", out;
  std::string max_yaw_step = "45deg";
  std::optional<double> dt, resample, resample_dt;
  double max_step = 1.0, speed_margin = 0.1;
  std::uint64_t seed = 0;
  bool repair = false, strict_columns = false;
  bool json = false, quiet = false, no_plot = false;
  std::string sensors = "ideal";  // the offline conversion runs on the controller's model
};

nlohmann::json repairsJson(const io::RecordedPathRepairs& r) {
  return {{"duplicate_rows", r.duplicate_rows},
          {"repeated_times", r.repeated_times},
          {"non_finite_rows", r.non_finite_rows},
          {"total", r.total()}};
}

int runReplay(const ReplayArgs& a) {
  keepFreedMemory();
  RobotConfig robot = a.robot.empty() ? RobotConfig::paper() : loadRobotConfig(a.robot);
  tracking::TrackerConfig config = robot.trackerConfig();
  if (a.dt) {
    config.dt = *a.dt;
    try {
      config.validate();
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("--dt: ") + e.what());
    }
  }
  const tracking::TrackerKind kind = tracking::parseTrackerKind(a.tracker);
  sim::ActuatorModel act = robot.actuators();
  if (a.actuators == "ideal") act = sim::ActuatorModel::ideal();
  else if (a.actuators == "default") act = sim::ActuatorModel::defaults();
  else if (a.actuators != "robot")
    throw std::invalid_argument("--actuators: '" + a.actuators + "' is not ideal, default or robot");
  if (!(a.max_step > 0.0)) throw std::invalid_argument("--max-step: must be > 0");

  io::RecordedPathOptions popt;
  try {
    popt = io::RecordedPathOptions::forRobot(config.geometry, config.limits, a.speed_margin);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("--speed-margin: ") + e.what());
  }
  popt.repair = a.repair;
  popt.allow_extra_columns = !a.strict_columns;  // cli-and-formats.md: columns may be added
  popt.max_step = a.max_step;
  popt.max_yaw_step = parseAngle(a.max_yaw_step, "--max-yaw-step");
  if (!(popt.max_yaw_step > 0.0)) throw std::invalid_argument("--max-yaw-step: must be > 0");

  const io::RecordedPath recorded = io::readRecordedPath(a.path, popt);
  for (const auto& w : recorded.warnings) std::cerr << "fourws replay: warning: " << w << "\n";
  const auto& rep = recorded.repairs;
  if (rep.total() > 0)
    std::cerr << "fourws replay: " << a.path << ": repaired: " << rep.duplicate_rows
              << " duplicate row(s) dropped, " << rep.repeated_times
              << " row(s) with a repeated time dropped, " << rep.non_finite_rows
              << " row(s) with NaN/inf dropped\n";

  std::vector<Pose2> poses = recorded.poses;
  std::vector<double> times = recorded.times;
  if (recorded.timed() && a.resample)
    throw std::invalid_argument("--resample: " + a.path +
                                " is timed (has t); resample it in time with --resample-dt");
  if (!recorded.timed() && a.resample_dt)
    throw std::invalid_argument("--resample-dt: " + a.path +
                                " has no t column; resample it in length with --resample");
  try {
    if (a.resample) poses = io::resamplePath(poses, *a.resample, config.geometry.p());
    if (a.resample_dt) io::resampleTimedPath(poses, times, *a.resample_dt);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string(a.resample ? "--resample: " : "--resample-dt: ") +
                                e.what());
  }
  const double t0 = times.empty() ? 0.0 : times.front();
  for (double& t : times) t -= t0;  // the run starts at the first row

  std::optional<tracking::ReferenceTrajectory> ref;
  try {
    ref = times.empty() ? tracking::ReferenceTrajectory::fromPath(poses, config)
                        : tracking::ReferenceTrajectory::fromTimedPath(poses, times, config);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(a.path + ": " + e.what());
  }
  auto tracker = tracking::makeTracker(kind, config, *ref);
  eval::RunOptions opt;
  opt.actuators = act;
  opt.seed = a.seed;
  try {
    opt.sensors = sim::sensorOptions(sim::parseSensorPreset(a.sensors));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("--sensors: ") + e.what());
  }
  ProgressLine bar("replay", a.quiet || a.json);
  opt.on_progress = [&bar](double f) { bar.update(f); };
  const eval::TrackingRun run = eval::runTracking(*tracker, *ref, config, opt);
  bar.clear();

  nlohmann::json summary = limitsJson(config);
  summary["command"] = "replay";
  summary["tracker"] = a.tracker;
  summary["path"] = a.path;
  summary["robot"] = {{"name", robot.name}, {"file", a.robot.empty() ? "(built-in paper robot)" : a.robot}};
  summary["actuators"] = a.actuators;
  summary["plant"] = "kinematic";
  summary["sensors"] = a.sensors;
  summary["seed"] = a.seed;
  summary["input"] = {{"rows", recorded.poses.size()},
                      {"timed", recorded.timed()},
                      {"wrapped_yaws", recorded.wrapped_yaws},
                      {"first_line", recorded.lines.front()},
                      {"last_line", recorded.lines.back()},
                      {"t0", t0}};
  summary["checks"] = {{"max_speed", popt.max_speed},
                       {"max_yaw_rate", popt.max_yaw_rate},
                       {"speed_margin", a.speed_margin},
                       {"max_step", popt.max_step},
                       {"max_yaw_step", popt.max_yaw_step}};
  summary["repair"] = a.repair;
  summary["repairs"] = repairsJson(rep);
  summary["warnings"] = recorded.warnings;
  summary["resample"] = a.resample ? nlohmann::json{{"spacing", *a.resample}}
                        : a.resample_dt ? nlohmann::json{{"dt", *a.resample_dt}}
                                        : nlohmann::json(nullptr);
  summary["reference"] = {{"poses", poses.size()},
                          {"length", ref->length()},
                          {"duration", ref->duration()},
                          {"file", "reference.csv"}};
  summary["path_length"] = ref->length();
  summary["metrics"] = metricsJson(run.metrics);

  const std::filesystem::path dir(a.out);
  try {
    writeRunFolder(dir, run, summary);
    io::writePathCsv(dir / "reference.csv", poses);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("--out: ") + e.what());
  }
  const auto& m = run.metrics;
  int code = m.finished ? kExitOk : kExitFailed;
  if (!a.no_plot) {
    const std::string args =
        "\"" + dir.string() + "\" \"" + (dir / "reference.csv").string() + "\"";
    if (!runPlotScript("plot_run.py", args)) {
      std::cerr << "fourws replay: the plot failed (scripts/plot_run.py " << args << ")\n";
      code = kExitFailed;
    }
  }
  if (a.json) {
    std::cout << summary.dump(2) << "\n";
  } else if (!a.quiet) {
    std::ostringstream os;
    os.precision(4);
    os << "replay of " << a.path << " (" << recorded.poses.size() << " rows"
       << (recorded.timed() ? ", timed" : "") << ", " << rep.total() << " repairs) with "
       << a.tracker << " on " << robot.name << " (" << a.actuators << " actuators, seed "
       << a.seed << "): " << (m.finished ? "finished" : "NOT finished (time limit)") << " in "
       << m.completion_time << " s, reference " << ref->duration() << " s\n"
       << "cross-track RMS " << m.rms_cross_track * 1e3 << " mm, max "
       << m.max_cross_track * 1e3 << " mm; heading RMS " << radToDeg(m.rms_heading)
       << " deg; final position error " << m.final_position_error * 1e3 << " mm\n"
       << "commands: " << run.samples.size() << " steps of " << config.dt
       << " s, limit violations " << m.limit_violations << ", fallbacks " << m.fallbacks
       << ", flips " << m.flips << "\n"
       << "run folder: " << a.out << " (commands.csv, trajectory.csv, summary.json"
       << (a.no_plot ? "" : ", run.png") << ")\n";
    std::cout << os.str();
  }
  return code;
}

}  // namespace

void addReplayCommand(CLI::App& app, int& exit_code) {
  CLI::App* sub = app.add_subcommand(
      "replay",
      "Replay a recorded path (CSV x,y,yaw, optional t; docs/replay.md): checks the file, "
      "simulates the tracker on the robot and writes the wheel commands it would send "
      "(commands.csv), the predicted motion (trajectory.csv), summary.json and run.png. "
      "Exit 1 when the run does not finish, 2 for a bad file or option.");
  auto a = std::make_shared<ReplayArgs>();
  sub->add_option("--path", a->path, "recorded path CSV: x,y,yaw (m, m, rad), optional t (s)")
      ->required();
  sub->add_option("--tracker", a->tracker, "ipopt, nlopt, direct or swerve")
      ->check(CLI::IsMember({"ipopt", "nlopt", "direct", "swerve"}))
      ->capture_default_str();
  sub->add_option("--robot", a->robot, "robot YAML (default: the paper robot)");
  sub->add_option("--dt", a->dt, "control period, s (default: the robot's)");
  sub->add_option("--resample", a->resample,
                  "untimed path: resample to steps of at most SPACING (m) along its length");
  sub->add_option("--resample-dt", a->resample_dt,
                  "timed path: resample to steps of at most DT (s)");
  sub->add_option("--actuators", a->actuators,
                  "simulated actuators: ideal, default, or robot (the robot file's)")
      ->check(CLI::IsMember({"ideal", "default", "robot"}))
      ->capture_default_str();
  sub->add_option("--seed", a->seed, "seed of the actuator and sensor noise")->capture_default_str();
  sub->add_option("--sensors", a->sensors,
                  "what the tracker measures of the kinematic plant: ideal (the truth) or "
                  "default (docs/plant.md)")
      ->check(CLI::IsMember({"ideal", "default"}))
      ->capture_default_str();
  sub->add_flag("--repair", a->repair,
                "fix the repairable problems (docs/replay.md), count and report each");
  sub->add_flag("--strict-columns", a->strict_columns,
                "columns other than x, y, yaw, t are an error (default: ignored, with a "
                "warning, so a trajectory.csv of an earlier run replays as it is)");
  sub->add_option("--max-step", a->max_step,
                  "untimed path: longest step between rows, m (longer is a glitch)")
      ->capture_default_str();
  sub->add_option("--max-yaw-step", a->max_yaw_step,
                  "untimed path: largest yaw change between rows (rad, or with deg)")
      ->capture_default_str();
  sub->add_option("--speed-margin", a->speed_margin,
                  "timed path: rows may move at most (1 + margin) times the robot's speed and "
                  "yaw-rate limits")
      ->capture_default_str();
  sub->add_option("--out", a->out, "run folder")->required();
  sub->add_flag("--json", a->json, "print summary.json on stdout");
  sub->add_flag("--quiet", a->quiet, "no summary on stdout");
  sub->add_flag("--no-plot", a->no_plot, "skip run.png");
  sub->callback([a, &exit_code]() { exit_code = runReplay(*a); });
}

}  // namespace fourws::cli
