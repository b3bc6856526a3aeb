// `fourws bench faults`: faults x trackers x suite paths on a plant (default MuJoCo, default
// sensors). Each fault is injected at --at of the reference's duration; the table gives when
// the tracker detected it, when the robot stood (body speed < 1 cm/s) and how far it went
// after the fault; the same paths without a fault give the false alarms. Exit 1 when a goal
// of the table (docs/faults.md) is missed.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "actuator_preset.hpp"
#include "cli_parse.hpp"
#include "commands.hpp"
#include "fourws/eval/closed_loop.hpp"
#include "fourws/eval/suite_paths.hpp"
#include "fourws/sim/faults.hpp"
#include "plant_options.hpp"
#include "progress_line.hpp"
#include "run_folder.hpp"
#include "track_run.hpp"

namespace fourws::cli {

namespace {

struct FaultsArgs {
  std::string trackers = "ipopt,nlopt,direct,swerve";
  std::string paths = "figure_eight,spiral,random_1";
  std::string faults = "steer-stuck:1,drive-lost:1,pose-dropout,pose-jump,slippery";
  std::string robot, actuators = "default", runs;
  double at = 0.4;
  std::uint64_t seed = 1;
  PlantArgs plant;
  bool json = false, quiet = false;
};

struct Case {
  std::string path, tracker, fault;  // fault "" = none
  eval::FaultReport report;
  eval::RunMetrics metrics;
  double speed_at_fault = 0.0;       // m/s, true body speed at the fault
  bool true_alarm = false;  // a fault-free run stopped for a divergence the truth shows too
};

// "KIND[:WHEEL]" at time t, as the fault parseFault reads from "KIND@T[:WHEEL]".
sim::Fault faultAt(const std::string& kind_wheel, double t) {
  const auto colon = kind_wheel.find(':');
  std::ostringstream spec;
  spec.precision(17);
  spec << kind_wheel.substr(0, colon) << '@' << t
       << (colon == std::string::npos ? "" : kind_wheel.substr(colon));
  return sim::parseFault(spec.str());
}

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

int runFaults(const FaultsArgs& a) {
  keepFreedMemory();
  const RobotConfig robot = robotFromOption(a.robot);
  const tracking::TrackerConfig config = robot.trackerConfig();
  if (!(a.at > 0.0 && a.at < 1.0)) throw std::invalid_argument("--at: must be in (0, 1)");
  const std::vector<std::string> trackers = splitList(a.trackers);
  for (const std::string& t : trackers) tracking::parseTrackerKind(t);
  const std::vector<std::string> fault_specs = splitList(a.faults);
  for (const std::string& f : fault_specs) {
    try {
      faultAt(f, 0.0);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("--faults: ") + e.what());
    }
  }
  std::map<std::string, eval::SuitePath> suite;
  for (eval::SuitePath& p : eval::analyticSuite(a.seed, 3)) suite[p.name] = std::move(p);
  const std::vector<std::string> paths = splitList(a.paths);
  for (const std::string& p : paths)
    if (!suite.count(p)) throw std::invalid_argument("--paths: no suite path \"" + p + "\"");
  const sim::ActuatorModel act = actuatorPreset(a.actuators, robot);

  std::vector<Case> cases;
  for (const std::string& p : paths)
    for (const std::string& t : trackers) {
      cases.push_back({p, t, "", {}, {}});
      for (const std::string& f : fault_specs) cases.push_back({p, t, f, {}, {}});
    }
  ProgressLine bar("bench faults", a.quiet || a.json);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    Case& c = cases[i];
    const auto ref = tracking::ReferenceTrajectory::fromPath(suite.at(c.path).poses, config);
    eval::RunOptions opt;
    opt.actuators = act;
    opt.seed = a.seed;
    opt.sensors = sensorsFromArgs(a.plant);
    if (!c.fault.empty()) {
      opt.faults.push_back(faultAt(c.fault, a.at * ref.duration()));
    }
    const std::unique_ptr<sim::Plant> plant = makeRunPlant(a.plant, robot, act, a.seed);
    try {
      eval::FaultInjector(opt.faults).requireSupported(*plant);
    } catch (const std::invalid_argument&) {  // slippery on the kinematic plant
      c.report.injected = opt.faults;
      c.report.result = "skipped (the plant cannot model it)";
      continue;
    }
    auto tracker = tracking::makeTracker(tracking::parseTrackerKind(c.tracker), config, ref);
    const eval::TrackingRun run = eval::runTracking(*tracker, ref, config, *plant, opt);
    c.report = run.fault;
    c.metrics = run.metrics;
    if (c.fault.empty() && c.report.result == "error_diverged") {
      // A baseline may truly leave the path: then the true pose is beyond 90 % of a bound.
      double cross = 0.0, heading = 0.0;
      for (const eval::RunSample& s : run.samples) {
        if (s.t > c.report.detected_at) break;
        cross = std::max(cross, s.cross_track);
        heading = std::max(heading, std::abs(s.heading_error));
      }
      c.true_alarm = cross > 0.9 * config.faults.max_cross_track ||
                     heading > 0.9 * config.faults.max_heading_error;
    }
    if (!a.runs.empty()) {
      nlohmann::json summary = limitsJson(config);
      summary["tracker"] = c.tracker;
      summary["path"] = c.path;
      summary.update(plantJson(a.plant));
      summary["seed"] = a.seed;
      summary["metrics"] = metricsJson(run.metrics);
      summary["fault"] = faultJson(run.fault);
      std::string name = c.path + "_" + c.tracker + "_" + (c.fault.empty() ? "none" : c.fault);
      for (char& ch : name)
        if (ch == ':') ch = '-';
      writeRunFolder(std::filesystem::path(a.runs) / name, run, summary);
    }
    if (c.report.t)
      for (const eval::RunSample& s : run.samples)
        if (s.t >= *c.report.t - 1e-9) {
          c.speed_at_fault = std::hypot(s.twist.vx, s.twist.vy);
          break;
        }
    bar.update(static_cast<double>(i + 1) / static_cast<double>(cases.size()));
  }
  bar.clear();

  // Goals (issue 15): every fault detected and the robot at rest within 1 s of it, < 0.5 m
  // after it, for the optimizing trackers; no false alarm; no limit violation.
  long false_alarms = 0, violations = 0, undetected_opt = 0, late_opt = 0, far_opt = 0;
  long baseline_violations = 0;
  for (const Case& c : cases) {
    const bool optimizing = c.tracker == "ipopt" || c.tracker == "nlopt";
    (optimizing ? violations : baseline_violations) += c.metrics.limit_violations;
    if (c.fault.empty()) {
      false_alarms += c.report.detected && !c.true_alarm;
      continue;
    }
    if (c.report.result.rfind("skipped", 0) == 0) continue;
    if (!optimizing) continue;
    if (!c.report.detected) ++undetected_opt;
    if (!c.report.stopped || c.report.stopped_at - *c.report.t > 1.0) ++late_opt;
    if (c.report.distance_after >= 0.5) ++far_opt;
  }

  if (a.json) {
    nlohmann::json j = nlohmann::json::array();
    for (const Case& c : cases) {
      nlohmann::json row = faultJson(c.report);
      row["path"] = c.path;
      row["tracker"] = c.tracker;
      row["fault_spec"] = c.fault.empty() ? "none" : c.fault;
      row["speed_at_fault"] = c.speed_at_fault;
      row["true_alarm"] = c.true_alarm;
      row["limit_violations"] = c.metrics.limit_violations;
      row["violations"] = auditJson(c.metrics.audit)["violations"];
      row["finished"] = c.metrics.finished;
      row["max_cross_track"] = c.metrics.max_cross_track;
      j.push_back(row);
    }
    nlohmann::json doc = {{"plant", a.plant.plant},
                          {"sensors", a.plant.sensors},
                          {"seed", a.seed},
                          {"at", a.at},
                          {"cases", j},
                          {"false_alarms", false_alarms},
                          {"optimizing_limit_violations", violations},
                          {"baseline_limit_violations", baseline_violations},
                          {"optimizing_undetected", undetected_opt},
                          {"optimizing_not_stopped_within_1s", late_opt},
                          {"optimizing_distance_at_least_0_5m", far_opt}};
    std::cout << doc.dump(2) << "\n";
  } else if (!a.quiet) {
    std::ostringstream os;
    os.setf(std::ios::fixed);
    os.precision(2);
    os << "bench faults: " << cases.size() << " runs, " << a.plant.plant << " plant, "
       << a.plant.sensors << " sensors, seed " << a.seed << ", faults at " << a.at
       << " of each reference\n";
    os << "path            tracker  fault          t_fault  speed  detect  stop   dist  result               check             viol  maxCT  fin\n"
       << "                                        s        m/s    +s      +s     m                                                   mm\n";
    for (const Case& c : cases) {
      const eval::FaultReport& f = c.report;
      char line[256];
      const std::string detect = f.detected && f.t ? std::to_string(f.detected_at - *f.t).substr(0, 5)
                                 : f.detected      ? (c.true_alarm ? "true" : "alarm")
                                                   : "-";
      const std::string stop = f.stopped && f.t ? std::to_string(f.stopped_at - *f.t).substr(0, 5) : "-";
      std::snprintf(line, sizeof line, "%-15s %-8s %-14s %7s  %5.2f  %-6s  %-5s  %5.2f  %-20s %-17s %4ld  %5.1f  %s\n",
                    c.path.c_str(), c.tracker.c_str(), c.fault.empty() ? "none" : c.fault.c_str(),
                    f.t ? std::to_string(*f.t).substr(0, 5).c_str() : "-", c.speed_at_fault,
                    detect.c_str(), stop.c_str(), f.distance_after,
                    f.result.empty() ? (f.injected.empty() ? "ok" : "NOT detected") : f.result.c_str(),
                    f.check.c_str(), c.metrics.limit_violations, c.metrics.max_cross_track * 1e3,
                    c.metrics.finished ? "yes" : "no");
      os << line;
    }
    os << "false alarms " << false_alarms << " (of " << paths.size() * trackers.size()
       << " fault-free runs; detect 'true': the tracker truly left the path); limit violations: ipopt/nlopt " << violations << ", baselines "
       << baseline_violations << " (they do not enforce the limits)"
       << "\nipopt/nlopt: undetected " << undetected_opt << ", not at rest within 1 s "
       << late_opt << ", >= 0.5 m after the fault " << far_opt << "\n";
    std::cout << os.str();
  }
  const bool ok = false_alarms == 0 && violations == 0 && undetected_opt == 0 && late_opt == 0 &&
                  far_opt == 0;
  return ok ? kExitOk : kExitFailed;
}

}  // namespace

void addBenchFaultsCommand(CLI::App& bench, int& exit_code) {
  CLI::App* sub = bench.add_subcommand(
      "faults",
      "Inject each fault into each tracker's run on suite paths (at --at of the reference) and "
      "run the same paths without one: when the fault was detected, when the robot stood "
      "(body speed < 1 cm/s), the distance after the fault, the tracker's result, limit "
      "violations by the independent audit, max cross-track; false alarms. Exit 1 when an "
      "optimizing tracker misses a fault, stops later than 1 s or 0.5 m after it, or breaks a "
      "limit, or any run raises a false alarm.");
  auto a = std::make_shared<FaultsArgs>();
  sub->add_option("--trackers", a->trackers, "comma-separated: ipopt,nlopt,direct,swerve")
      ->capture_default_str();
  sub->add_option("--paths", a->paths, "comma-separated analytic suite paths")
      ->capture_default_str();
  sub->add_option("--faults", a->faults,
                  "comma-separated KIND[:WHEEL]: steer-stuck, drive-lost, pose-dropout, "
                  "pose-jump, slippery (mujoco only)")
      ->capture_default_str();
  sub->add_option("--at", a->at, "fault time as a share of the reference's duration, (0, 1)")
      ->capture_default_str();
  sub->add_option("--runs", a->runs,
                  "write each run's folder (trajectory.csv, measurements.csv, commands.csv, "
                  "summary.json) as RUNS/<path>_<tracker>_<fault>/");
  sub->add_option("--robot", a->robot, kRobotHelp);
  sub->add_option("--actuators", a->actuators, "ideal or default")
      ->check(CLI::IsMember({"ideal", "default"}))
      ->capture_default_str();
  addPlantOptions(sub, a->plant);
  sub->add_option("--seed", a->seed, "seed of the random paths and the noise")->capture_default_str();
  sub->add_flag("--json", a->json, "one JSON document on stdout");
  sub->add_flag("--quiet", a->quiet, "no output (the exit status only)");
  sub->callback([a, &exit_code]() { exit_code = runFaults(*a); });
}

}  // namespace fourws::cli
