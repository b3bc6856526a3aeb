// `fourws bench track`: every tracker on every suite path in the simulator; a table on stdout
// or --json; --jobs N spreads the cases over N forked processes (Ipopt is not thread-safe).
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "actuator_preset.hpp"
#include "cli_parse.hpp"
#include "commands.hpp"
#include "fourws/angles.hpp"
#include "fourws/maps/footprint.hpp"
#include "fourws/maps/map_loader.hpp"
#include "fourws/maps/scenarios.hpp"
#include "fourws/plan_and_track/plan_and_track.hpp"
#include "fourws/planning/path_planner.hpp"
#include "fourws/eval/closed_loop.hpp"
#include "fourws/eval/suite_paths.hpp"
#include "plant_options.hpp"
#include "progress_line.hpp"
#include "run_folder.hpp"
#include "track_run.hpp"

namespace fourws::cli {
namespace {

struct BenchArgs {
  std::string trackers = "ipopt,nlopt,direct,swerve", paths, actuators = "default", robot;
  /// Receding-horizon steps of the optimizing trackers, comma-separated (0 = the short
  /// program); empty: the robot file's. More than one: each run labelled <tracker>-h<N>.
  std::string horizon_steps;
  std::uint64_t seed = 1;
  int random = 3, jobs = 1;
  bool json = false;
  PlantArgs plant;
  std::string runs;  // folder of per-case run folders ("" for none)
  /// Scenarios of the scenario file planned with RRTConnect and tracked as plan_<name>.
  std::string planned = "warehouse_aisles,doorway_crab,yard_cross,maze_corners,depot_across";
  std::string scenario_file = std::string(FOURWS_SOURCE_DIR) + "/maps/scenarios.yaml";
  std::string shared_maps = std::string(FOURWS_SOURCE_DIR) + "/../shared/maps";
};

struct Case {
  std::size_t path;
  tracking::TrackerKind tracker;
  int horizon = -1;  ///< solver.horizon_steps, or -1: the robot file's
  std::string label;
};

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::string item;
  std::istringstream is(s);
  while (std::getline(is, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

// The planned part of the suite: each named scenario planned with RRTConnect (seed `seed`,
// simplified, 0.05 m spacing, the paper robot's footprint, headings as `fourws plan` chooses
// them: auto, and of those and the planner's own the sooner arrival), deterministic for the seed. A
// scenario whose shared map is absent, or that does not plan, is skipped with a note on stderr.
std::vector<eval::SuitePath> plannedSuite(const BenchArgs& a, const RobotConfig& robot) {
  std::vector<eval::SuitePath> out;
  const auto wanted = splitList(a.planned);
  if (wanted.empty()) return out;
  const std::vector<maps::Scenario> all = maps::loadScenarios(a.scenario_file, a.shared_maps);
  for (const auto& name : wanted) {
    auto it = std::find_if(all.begin(), all.end(), [&](const auto& s) { return s.name == name; });
    if (it == all.end())
      throw std::invalid_argument("--planned: no scenario '" + name + "' in " + a.scenario_file);
    if (!std::filesystem::exists(it->map_yaml)) {
      std::cerr << "fourws bench track: skipping " << name << ": map " << it->map_yaml.string()
                << " not found\n";
      continue;
    }
    const maps::OccupancyGrid grid = maps::loadMap(it->map_yaml);
    const planning::PathPlanner planner(grid, maps::Footprint::paperRobot());
    planning::PlanRequest rq;
    rq.start = it->start;
    rq.goal = it->goal;
    rq.planner = planning::PlannerType::RRTConnect;
    rq.seed = static_cast<std::uint32_t>(std::max<std::uint64_t>(1, a.seed));
    rq.time_budget = 5.0;
    rq.simplify = true;
    rq.compute_clearance = false;
    rq.geometry = robot.geometry;
    rq.limits = robot.limits;
    rq.flip_hysteresis = robot.trackerConfig().flip_hysteresis;
    rq.resteer_angle = robot.trackerConfig().resteer_angle;
    planning::PlanResult res = planner.plan(rq);
    keepFasterHeadings(res, robot.trackerConfig());  // the path fourws plan would write
    if (!res.solved()) {
      std::cerr << "fourws bench track: skipping " << name << ": "
                << planning::toString(res.status) << " " << res.message << "\n";
      continue;
    }
    out.push_back({"plan_" + name, res.path});
  }
  return out;
}

nlohmann::json runCase(const eval::SuitePath& p, const Case& c, const RobotConfig& robot,
                       tracking::TrackerConfig config, const sim::ActuatorModel& act,
                       const PlantArgs& plant_args, std::uint64_t seed, const std::string& runs) {
  const tracking::TrackerKind kind = c.tracker;
  if (c.horizon >= 0) config.solver.horizon_steps = config.solver.nlopt_horizon_steps = c.horizon;
  const auto ref = tracking::ReferenceTrajectory::fromPath(p.poses, config);
  auto tracker = tracking::makeTracker(kind, config, ref);
  eval::RunOptions opt;
  opt.actuators = act;
  opt.seed = seed;
  opt.sensors = sensorsFromArgs(plant_args);
  const std::unique_ptr<sim::Plant> plant = makeRunPlant(plant_args, robot, act, seed);
  const auto run = eval::runTracking(*tracker, ref, config, *plant, opt);
  nlohmann::json j = metricsJson(run.metrics);
  j["path"] = p.name;
  // No fault is injected here: a fault result is a false alarm (issue 15).
  j["fault_result"] = run.fault.detected ? run.fault.result + " (" + run.fault.check + ")" : "none";
  j["tracker"] = c.label;
  const auto solver =
      kind == tracking::TrackerKind::Nlopt ? tracking::SolverKind::Nlopt : tracking::SolverKind::Ipopt;
  j["horizon_steps"] = tracking::horizonSteps(config, solver);
  j["horizon_s"] = tracking::horizonSeconds(config, solver);
  if (!runs.empty()) {
    nlohmann::json summary = limitsJson(config);
    summary["tracker"] = j["tracker"];
    summary["path"] = p.name;
    summary.update(plantJson(plant_args));
    summary["seed"] = seed;
    summary["metrics"] = j;
    writeRunFolder(std::filesystem::path(runs) / (p.name + "_" + c.label), run, summary);
  }
  return j;
}

std::string fixed(double v, int digits) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << v;
  return os.str();
}

void printTable(const std::vector<nlohmann::json>& rows) {
  std::ostringstream os;
  os << std::left << std::setw(24) << "path" << std::setw(12) << "tracker" << std::right
     << std::setw(8) << "rmsCT" << std::setw(8) << "maxCT" << std::setw(8) << "rmsHd"
     << std::setw(7) << "T/T*" << std::setw(7) << "T/Tref" << std::setw(6) << "flips"
     << std::setw(8) << "travel" << std::setw(8) << "slip" << std::setw(6) << "util"
     << std::setw(6) << "viol"
     << std::setw(6) << "sAcc" << std::setw(7) << "clamp" << std::setw(7) << "nSolv"
     << std::setw(8) << "p50" << std::setw(8) << "p99" << std::setw(8) << "max" << std::setw(5)
     << "fb" << std::setw(6) << "iter" << std::setw(5) << "fin" << "\n";
  os << std::left << std::setw(24) << "" << std::setw(12) << "" << std::right << std::setw(8)
     << "mm" << std::setw(8) << "mm" << std::setw(8) << "deg" << std::setw(7) << ""
     << std::setw(7) << "" << std::setw(6) << "" << std::setw(8) << "rad" << std::setw(8)
     << "mm/s" << std::setw(6) << "" << std::setw(6) << "" << std::setw(6) << ""
     << std::setw(7) << "%"
     << std::setw(7) << "" << std::setw(8) << "us" << std::setw(8) << "us" << std::setw(8)
     << "us" << "\n";
  for (const auto& r : rows) {
    os << std::left << std::setw(24) << r["path"].get<std::string>() << std::setw(12)
       << r["tracker"].get<std::string>() << std::right << std::setw(8)
       << fixed(r["rms_cross_track"].get<double>() * 1e3, 2) << std::setw(8)
       << fixed(r["max_cross_track"].get<double>() * 1e3, 2) << std::setw(8)
       << fixed(r["rms_heading"].get<double>() * 180.0 / kPi, 2) << std::setw(7)
       << fixed(r["completion_ratio"].get<double>(), 3) << std::setw(7)
       << fixed(r["reference_ratio"].get<double>(), 3) << std::setw(6) << r["flips"].get<long>()
       << std::setw(8) << fixed(r["steering_travel"].get<double>(), 2) << std::setw(8)
       << fixed(r["mean_slip"].get<double>() * 1e3, 2) << std::setw(6)
       << fixed(r["friction_utilization_max"].get<double>(), 2) << std::setw(6)
       << r["limit_violations"].get<long>() << std::setw(6)
       << r["violations"]["steer_accel"].get<long>() << std::setw(7)
       << fixed(r["clamped_share"].get<double>() * 100.0, 2) << std::setw(7)
       << r["solver_steps"].get<long>() << std::setw(8)
       << fixed(r["solve_p50"].get<double>() * 1e6, 0) << std::setw(8)
       << fixed(r["solve_p99"].get<double>() * 1e6, 0) << std::setw(8)
       << fixed(r["solve_max"].get<double>() * 1e6, 0) << std::setw(5)
       << r["fallbacks"].get<long>() << std::setw(6)
       << fixed(r["mean_iterations"].get<double>(), 1) << std::setw(5)
       << (r["finished"].get<bool>() ? "yes" : "NO") << "\n";
  }
  std::cout << os.str();
}

// The goals, checked on the rows (measured, not tuned): per goal a verdict and the
// paths that miss it.
nlohmann::json checkGoals(const std::vector<nlohmann::json>& rows) {
  auto find = [&](const std::string& path, const std::string& tracker) -> const nlohmann::json* {
    for (const auto& r : rows)
      if (r["path"] == path && r["tracker"] == tracker) return &r;
    return nullptr;
  };
  nlohmann::json goals = nlohmann::json::object();
  // The accuracy goals are the "on every analytic path"; planned paths (plan_*) are
  // reported in the table and checked for violations and solver time only.
  auto planned = [](const nlohmann::json& r) {
    return r["path"].get<std::string>().rfind("plan_", 0) == 0;
  };
  auto goal = [&](const std::string& name, const std::string& tracker, auto pred,
                  bool analytic_only = false) {
    nlohmann::json misses = nlohmann::json::array();
    int n = 0;
    for (const auto& r : rows) {
      if (r["tracker"] != tracker || (analytic_only && planned(r))) continue;
      ++n;
      if (!pred(r)) misses.push_back(r["path"]);
    }
    if (n > 0) goals[name] = {{"met", misses.empty()}, {"missed_on", misses}};
  };
  // Issue 15: no fault detected on a fault-free run, for every tracker.
  for (const char* t : {"ipopt", "nlopt", "direct", "swerve"})
    goal(std::string(t) + "_no_false_alarm", t,
         [](const nlohmann::json& r) { return r["fault_result"] == "none"; });
  // Issue 10's goals, on every analytic and planned path, for both optimizing trackers.
  for (const char* t : {"ipopt", "nlopt"}) {
    const std::string n = t;
    goal(n + "_zero_violations", t,
         [](const nlohmann::json& r) { return r["limit_violations"].get<long>() == 0; });
    // Issue 11: every step solved (no shifted or geometric fallback).
    goal(n + "_zero_fallbacks", t,
         [](const nlohmann::json& r) { return r["fallbacks"].get<long>() == 0; });
    // A run that does not end within the finish tolerance is a failed run.
    goal(n + "_all_finished", t,
         [](const nlohmann::json& r) { return r["finished"].get<bool>(); });
    // The final clamp should be a safety net, not the controller.
    goal(n + "_clamped_share_at_most_1pct", t,
         [](const nlohmann::json& r) { return r["clamped_share"].get<double>() <= 0.01; });
    goal(n + "_rms_cross_track_below_1cm", t,
         [](const nlohmann::json& r) { return r["rms_cross_track"].get<double>() < 0.01; });
    goal(n + "_max_cross_track_below_3cm", t,
         [](const nlohmann::json& r) { return r["max_cross_track"].get<double>() < 0.03; });
    goal(n + "_friction_utilization_at_most_1", t, [](const nlohmann::json& r) {
      return r["friction_utilization_max"].get<double>() <= 1.0;
    });
    for (const char* base : {"direct", "swerve"}) {
      const std::string b = base;
      goal(n + "_better_rms_cross_track_than_" + b, t, [&, b](const nlohmann::json& r) {
        const auto* o = find(r["path"].get<std::string>(), b);
        return !o || r["rms_cross_track"].get<double>() < (*o)["rms_cross_track"].get<double>();
      });
    }
  }
  goal(
      "ipopt_completion_within_1.10", "ipopt",
      [](const nlohmann::json& r) {
        return r["finished"].get<bool>() && r["completion_ratio"].get<double>() <= 1.10;
      },
      true);
  for (const char* base : {"direct", "swerve"}) {
    const std::string b = base;
    goal("ipopt_less_steering_travel_than_" + b, "ipopt", [&](const nlohmann::json& r) {
      const auto* o = find(r["path"].get<std::string>(), b);
      return !o || r["steering_travel"].get<double>() < (*o)["steering_travel"].get<double>();
    }, true);
  }
  goal("ipopt_p50_below_2ms", "ipopt",
       [](const nlohmann::json& r) { return r["solve_p50"].get<double>() < 2e-3; });
  goal("ipopt_p99_below_5ms", "ipopt",
       [](const nlohmann::json& r) { return r["solve_p99"].get<double>() < 5e-3; });
  goal("nlopt_p50_below_100us", "nlopt",
       [](const nlohmann::json& r) { return r["solve_p50"].get<double>() < 100e-6; });
  goal("nlopt_p99_below_500us", "nlopt",
       [](const nlohmann::json& r) { return r["solve_p99"].get<double>() < 500e-6; });
  return goals;
}

int runBench(const BenchArgs& a) {
  keepFreedMemory();
  const RobotConfig robot = robotFromOption(a.robot);
  const tracking::TrackerConfig config = robot.trackerConfig();
  const sim::ActuatorModel act = actuatorPreset(a.actuators, robot);
  if (a.jobs < 1) throw std::invalid_argument("--jobs: must be >= 1");
  if (a.random < 0) throw std::invalid_argument("--random: must be >= 0");
  std::vector<eval::SuitePath> suite = eval::analyticSuite(a.seed, a.random);
  for (auto& p : plannedSuite(a, robot)) suite.push_back(std::move(p));
  if (!a.paths.empty()) {
    const auto want = splitList(a.paths);
    std::vector<eval::SuitePath> kept;
    for (const auto& name : want) {
      auto it = std::find_if(suite.begin(), suite.end(), [&](const auto& p) { return p.name == name; });
      if (it == suite.end()) throw std::invalid_argument("--paths: no suite path '" + name + "'");
      kept.push_back(*it);
    }
    suite = kept;
  }
  std::vector<tracking::TrackerKind> kinds;
  for (const auto& t : splitList(a.trackers)) kinds.push_back(tracking::parseTrackerKind(t));
  if (kinds.empty()) throw std::invalid_argument("--trackers: empty list");
  std::vector<int> horizons;
  for (const auto& h : splitList(a.horizon_steps)) horizons.push_back(std::stoi(h));
  std::vector<Case> cases;
  for (std::size_t p = 0; p < suite.size(); ++p)
    for (auto k : kinds) {
      const std::string name = tracking::toString(k);
      const bool optimizing = k == tracking::TrackerKind::Ipopt ||
                              k == tracking::TrackerKind::Nlopt ||
                              k == tracking::TrackerKind::IpoptRBeta;
      if (!optimizing || horizons.empty()) {
        cases.push_back({p, k, -1, name});
        continue;
      }
      for (int h : horizons)
        cases.push_back({p, k, h, horizons.size() > 1 ? name + "-h" + std::to_string(h) : name});
    }

  std::vector<nlohmann::json> rows(cases.size());
  std::size_t done = 0;
  ProgressLine bar("bench track", a.json);
  auto progress = [&](std::size_t i) {
    ++done;
    std::ostringstream detail;
    detail << "[" << done << "/" << cases.size() << "] " << suite[cases[i].path].name << " "
           << cases[i].label;
    bar.update(static_cast<double>(done) / static_cast<double>(cases.size()), detail.str());
  };
  const int jobs = std::min<int>(a.jobs, static_cast<int>(cases.size()));
  if (jobs <= 1) {
    for (std::size_t i = 0; i < cases.size(); ++i) {
      rows[i] = runCase(suite[cases[i].path], cases[i], robot, config, act, a.plant, a.seed, a.runs);
      progress(i);
    }
  } else {
    // Child j runs cases j, j + jobs, ... and writes "index json" lines to its pipe.
    std::vector<int> fds;
    std::vector<pid_t> pids;
    std::cout.flush();
    std::cerr.flush();
    for (int j = 0; j < jobs; ++j) {
      int fd[2];
      if (pipe(fd) != 0) throw std::runtime_error("bench track: pipe() failed");
      const pid_t pid = fork();
      if (pid < 0) throw std::runtime_error("bench track: fork() failed");
      if (pid == 0) {
        close(fd[0]);
        int status = 0;
        for (std::size_t i = static_cast<std::size_t>(j); i < cases.size();
             i += static_cast<std::size_t>(jobs)) {
          std::string line;
          try {
            line = std::to_string(i) + " " +
                   runCase(suite[cases[i].path], cases[i], robot, config, act, a.plant, a.seed,
                           a.runs).dump() +
                   "\n";
          } catch (const std::exception&) {
            status = 1;
            continue;
          }
          std::size_t off = 0;
          while (off < line.size()) {
            const ssize_t w = write(fd[1], line.data() + off, line.size() - off);
            if (w <= 0) _exit(1);
            off += static_cast<std::size_t>(w);
          }
        }
        close(fd[1]);
        _exit(status);
      }
      close(fd[1]);
      fds.push_back(fd[0]);
      pids.push_back(pid);
    }
    std::vector<std::string> buf(fds.size());
    std::vector<pollfd> pf;
    for (int fd : fds) pf.push_back({fd, POLLIN, 0});
    std::size_t open_count = fds.size();
    while (open_count > 0) {
      if (poll(pf.data(), pf.size(), -1) < 0) break;
      for (std::size_t j = 0; j < pf.size(); ++j) {
        if (pf[j].fd < 0 || !(pf[j].revents & (POLLIN | POLLHUP))) continue;
        char chunk[4096];
        const ssize_t r = read(pf[j].fd, chunk, sizeof chunk);
        if (r <= 0) {
          close(pf[j].fd);
          pf[j].fd = -1;
          --open_count;
          continue;
        }
        buf[j].append(chunk, static_cast<std::size_t>(r));
        std::size_t nl;
        while ((nl = buf[j].find('\n')) != std::string::npos) {
          const std::string line = buf[j].substr(0, nl);
          buf[j].erase(0, nl + 1);
          const std::size_t sp = line.find(' ');
          const std::size_t i = std::stoul(line.substr(0, sp));
          rows[i] = nlohmann::json::parse(line.substr(sp + 1));
          progress(i);
        }
      }
    }
    bool child_failed = false;
    for (pid_t pid : pids) {
      int st = 0;
      waitpid(pid, &st, 0);
      child_failed = child_failed || !WIFEXITED(st) || WEXITSTATUS(st) != 0;
    }
    if (child_failed) std::cerr << "fourws bench track: a worker process failed\n";
  }
  bar.clear();
  std::vector<nlohmann::json> got;
  for (const auto& r : rows)
    if (!r.is_null()) got.push_back(r);
  const nlohmann::json goals = checkGoals(got);
  if (a.json) {
    nlohmann::json j;
    j["config"] = limitsJson(config);
    j["config"]["actuators"] = a.actuators;
    j["config"].update(plantJson(a.plant));
    j["config"]["seed"] = a.seed;
    j["config"]["horizon"] = config.solver.horizon;
    j["config"]["horizon_steps"] = tracking::horizonSteps(config);
    j["config"]["horizon_s"] = tracking::horizonSeconds(config);
    j["config"]["nlopt_horizon_steps"] =
        tracking::horizonSteps(config, tracking::SolverKind::Nlopt);
    j["cases"] = got;
    j["goals"] = goals;
    std::cout << j.dump(2) << "\n";
  } else {
    std::ostringstream os;
    os << "bench track: " << got.size() << " runs, " << a.plant.plant << " plant, "
       << a.plant.sensors << " sensors, " << a.actuators << " actuators, seed "
       << a.seed << ", robot " << robot.name << " L " << config.geometry.L() << " m W " << config.geometry.W()
       << " m, v_max " << config.limits.v_max << " m/s, mu " << config.limits.mu
       << ", steer rate " << config.limits.steer_rate_max << " rad/s, dt " << config.dt
       << " s\n";
    std::cout << os.str();
    printTable(got);
    std::cout << "goals:\n";
    for (auto it = goals.begin(); it != goals.end(); ++it) {
      std::cout << "  " << (it.value()["met"].get<bool>() ? "met     " : "NOT met ") << it.key();
      if (!it.value()["met"].get<bool>()) std::cout << "  (missed on " << it.value()["missed_on"].dump() << ")";
      std::cout << "\n";
    }
  }
  return got.size() == cases.size() ? kExitOk : kExitFailed;
}

}  // namespace

void addBenchTrackCommand(CLI::App& bench, int& exit_code) {
  CLI::App* sub = bench.add_subcommand(
      "track",
      "Every tracker on the analytic path suite and on paths planned on the maps (plan_*) on a "
      "plant (default MuJoCo, default sensors): RMS/max cross-track, RMS heading, completion over the time-optimal bound "
      "(T/T*, full limits) and over the reference (T/Tref), flips, steering travel, slip, tyre friction utilization (util, MuJoCo), limit "
      "violations by the independent audit (sAcc: steering acceleration), the share of solver "
      "steps the final clamp changed, solver step time p50/p99/max over the nSolv steps that "
      "ran the solver, fallbacks, mean solver iterations, finished within the tolerance; then "
      "the goals met or not.");
  auto a = std::make_shared<BenchArgs>();
  sub->add_option("--trackers", a->trackers, "comma-separated: ipopt,nlopt,direct,swerve,ipopt-rbeta")
      ->capture_default_str();
  sub->add_option("--paths", a->paths, "comma-separated suite path names (default: all)");
  sub->add_option("--horizon-steps", a->horizon_steps,
                  "comma-separated receding-horizon steps of ipopt/nlopt, 0 = the short program "
                  "(default: the robot file's); several: runs labelled <tracker>-h<N>");
  sub->add_option("--robot", a->robot, kRobotHelp);
  sub->add_option("--actuators", a->actuators, "ideal or default")
      ->check(CLI::IsMember({"ideal", "default"}))
      ->capture_default_str();
  sub->add_option("--seed", a->seed, "seed of the random paths, the actuator and sensor noise")
      ->capture_default_str();
  addPlantOptions(sub, a->plant);
  sub->add_option("--random", a->random, "number of seeded random paths")->capture_default_str();
  sub->add_option("--jobs", a->jobs, "worker processes (fork)")->capture_default_str();
  sub->add_option("--planned", a->planned,
                  "comma-separated scenarios planned with RRTConnect (seed --seed) and tracked "
                  "as plan_<name>; '' for none; absent shared maps are skipped")
      ->capture_default_str();
  sub->add_option("--scenario-file", a->scenario_file, "scenarios YAML")->capture_default_str();
  sub->add_option("--shared-maps", a->shared_maps, "folder that 'shared:' maps are relative to")
      ->capture_default_str();
  sub->add_option("--runs", a->runs,
                  "write each case's run folder (trajectory.csv, measurements.csv, "
                  "commands.csv, summary.json) as RUNS/<path>_<tracker>/");
  sub->add_flag("--json", a->json, "one JSON document on stdout");
  sub->callback([a, &exit_code]() { exit_code = runBench(*a); });
}

}  // namespace fourws::cli
