// `fourws bench plan`: planners x scenarios x seeded runs through ompl::tools::Benchmark.
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "actuator_preset.hpp"
#include "cli_parse.hpp"
#include "commands.hpp"
#include "fourws/maps/map_loader.hpp"
#include "fourws/maps/path_lower_bound.hpp"
#include "fourws/maps/scenarios.hpp"
#include "fourws/planning/benchmark_suite.hpp"
#include "fourws/plan_and_track/plan_and_track.hpp"
#include "fourws/planning/path_planner.hpp"
#include "fourws/tracking/reference_trajectory.hpp"
#include "planning_cli.hpp"

#ifndef FOURWS_SOURCE_DIR
#define FOURWS_SOURCE_DIR "."
#endif

namespace fourws::cli {
namespace {

struct BenchPlanArgs {
  bool json = false;
  unsigned runs = 2;
  double time = 1.0;
  std::uint32_t seed = 1;
  std::string planners, scenarios;
  std::string scenario_file = std::string(FOURWS_SOURCE_DIR) + "/maps/scenarios.yaml";
  std::string shared_maps = std::string(FOURWS_SOURCE_DIR) + "/../shared/maps";
  std::string logs = "planning-bench-logs";
  std::string robot;
  std::string heading = planning::toString(planning::PlanRequest{}.heading);
  bool motion_only = false, repeatable = false, time_given = false;
  std::string work;  // --work POLLS,EVALS
  double refine_share = 0.5;
};

// One default plan per scenario and seed, timed into the reference the trackers follow.
struct MotionRow {
  std::string scenario;
  std::uint32_t seed = 0;
  std::string status, heading;
  double length = NAN, lower_bound = NAN, plan_time = NAN, arrive = NAN, ideal = NAN;
  long stops = 0, flips = 0;
  bool repeatable = false;
};

// The default planner with --heading on every chosen scenario: length over the lower bound,
// the reference's re-steering stops (legs - 1), flips (stops where a wheel's drive branch
// changes) and duration (time to arrive under the limits at the reference margin) over
// lower bound / v_max.
std::vector<MotionRow> runMotion(const std::vector<maps::Scenario>& chosen, const BenchPlanArgs& a,
                                 const RobotConfig& robot) {
  std::vector<MotionRow> rows;
  const planning::HeadingMode mode = planning::parseHeadingMode(a.heading);
  const tracking::TrackerConfig tc = robot.trackerConfig();
  for (const maps::Scenario& sc : chosen) {
    const planning::PathPlanner planner(maps::loadMap(sc.map_yaml), robot.footprint);
    const maps::PathLowerBound lb = maps::pathLowerBound(planner.checker(), {sc.start.x, sc.start.y}, {sc.goal.x, sc.goal.y});
    for (unsigned k = 0; k < a.runs; ++k) {
      planning::PlanRequest rq;
      rq.start = sc.start;
      rq.goal = sc.goal;
      rq.work = planWorkFromArgs(a.repeatable, a.work);
      rq.time_budget = planningBudget(a.time_given, a.time, rq.work.has_value());
      rq.seed = a.seed + k;
      rq.heading = mode;
      rq.geometry = robot.geometry;
      rq.limits = robot.limits;
      const planning::PlanResult r = planForRobot(planner, rq, tc, {}, a.refine_share);  // as fourws plan and the demo do
      MotionRow row;
      row.scenario = sc.name;
      row.seed = rq.seed;
      row.status = planning::toString(r.status);
      row.heading = r.heading;
      row.plan_time = r.total_time;
      row.repeatable = r.repeatable;
      row.lower_bound = lb.connected ? lb.length : NAN;
      row.ideal = row.lower_bound / robot.limits.v_max;
      if (r.solved()) {
        row.length = r.length;
        const auto ref = tracking::ReferenceTrajectory::fromPath(r.path, tc);
        row.arrive = ref.duration();
        row.stops = static_cast<long>(ref.legs().size()) - 1;
        for (std::size_t l = 1; l < ref.legs().size(); ++l)
          if (ref.legs()[l].branch != ref.legs()[l - 1].branch) ++row.flips;
      }
      rows.push_back(row);
    }
  }
  return rows;
}

nlohmann::json num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

int runBenchPlan(const BenchPlanArgs& a) {
  std::vector<maps::Scenario> all = maps::loadScenarios(a.scenario_file, a.shared_maps);
  std::vector<maps::Scenario> chosen;
  const std::vector<std::string> wanted = splitList(a.scenarios);
  for (const std::string& w : wanted) {
    bool found = false;
    for (const auto& s : all) found = found || s.name == w || s.map == w;
    if (!found) throw std::invalid_argument("--scenarios: no scenario or map named '" + w + "' in " + a.scenario_file);
  }
  std::vector<std::string> skipped;
  for (const auto& s : all) {
    bool take = wanted.empty();
    for (const std::string& w : wanted) take = take || s.name == w || s.map == w;
    if (!take) continue;
    if (s.shared && !std::filesystem::exists(s.map_yaml)) {
      skipped.push_back(s.name);
      continue;
    }
    chosen.push_back(s);
  }
  for (const auto& s : skipped) {
    std::cerr << "fourws bench plan: skipping " << s << ": shared map not found under " << a.shared_maps << "\n";
  }
  const RobotConfig robot = robotFromOption(a.robot);
  const std::vector<MotionRow> motion = runMotion(chosen, a, robot);
  planning::PlanningBenchmarkConfig cfg;
  if (!a.planners.empty()) {
    cfg.planners.clear();
    for (const auto& p : splitList(a.planners)) cfg.planners.push_back(planning::parsePlannerType(p));
  }
  cfg.footprint = robot.footprint;
  cfg.runs = a.runs;
  cfg.time_budget = a.time;
  cfg.seed = a.seed;
  cfg.log_dir = a.logs;
  const planning::PlanningBenchmarkReport rep =
      a.motion_only ? planning::PlanningBenchmarkReport{} : planning::runPlanningBenchmark(chosen, cfg);

  // Best planner per scenario: the smallest median simplified length over the budget runs.
  std::map<std::string, const planning::PlanningBenchmarkRow*> best;
  for (const auto& r : rep.rows) {
    if (!std::isfinite(r.length_median)) continue;
    auto& b = best[r.scenario];
    if (!b || r.length_median < b->length_median) b = &r;
  }
  if (a.json) {
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& r : rep.rows) {
      rows.push_back({{"scenario", r.scenario}, {"map", r.map}, {"planner", r.planner}, {"runs", r.runs},
                      {"success_rate", r.successRate()}, {"first_solution_median", num(r.first_time_median)},
                      {"first_solution_p90", num(r.first_time_p90)}, {"budget_solved", r.budget_solved},
                      {"length_median", num(r.length_median)}, {"lower_bound", num(r.lower_bound)},
                      {"ratio", num(r.ratio())}, {"invalid_simplified", r.invalid_simplified}});
    }
    nlohmann::json bests = nlohmann::json::object();
    for (const auto& [sc, r] : best) bests[sc] = {{"planner", r->planner}, {"ratio", num(r->ratio())}};
    nlohmann::json mrows = nlohmann::json::array();
    for (const MotionRow& m : motion) {
      mrows.push_back({{"scenario", m.scenario}, {"seed", m.seed}, {"status", m.status}, {"heading", m.heading},
                       {"length", num(m.length)}, {"lower_bound", num(m.lower_bound)},
                       {"ratio", num(m.length / m.lower_bound)}, {"plan_time", num(m.plan_time)},
                       {"resteer_stops", m.stops}, {"flips", m.flips}, {"time_to_arrive", num(m.arrive)},
                       {"arrive_ratio", num(m.arrive / m.ideal)}, {"repeatable", m.repeatable}});
    }
    nlohmann::json logs = nlohmann::json::array();
    for (const auto& l : rep.log_files) logs.push_back(l.string());
    std::cout << nlohmann::json({{"rows", rows}, {"best", bests}, {"motion", mrows}, {"logs", logs}, {"skipped", skipped},
                                 {"runs", a.runs}, {"time_budget", a.time}, {"seed", a.seed},
                                 {"seconds", rep.seconds}})
                     .dump(2)
              << "\n";
    return kExitOk;
  }
  std::cout << "fourws bench plan: " << a.runs << " runs, " << a.time << " s budget, seed " << a.seed
            << " (first solution: planners stop at their first exact path; length: simplified, after the budget)\n";
  std::cout << std::left << std::setw(18) << "scenario" << std::setw(17) << "planner" << std::right << std::setw(8)
            << "success" << std::setw(11) << "first med" << std::setw(10) << "first p90" << std::setw(10) << "length"
            << std::setw(9) << "bound" << std::setw(8) << "ratio" << "\n";
  const auto ms = [](double s) {
    std::ostringstream os;
    if (std::isfinite(s)) {
      os << std::fixed << std::setprecision(1) << 1000.0 * s << "ms";
    } else {
      os << "-";
    }
    return os.str();
  };
  const auto fix = [](double v, int p) {
    std::ostringstream os;
    if (std::isfinite(v)) {
      os << std::fixed << std::setprecision(p) << v;
    } else {
      os << "-";
    }
    return os.str();
  };
  for (const auto& r : rep.rows) {
    std::ostringstream succ;
    succ << r.first_solved << "/" << r.runs;
    std::cout << std::left << std::setw(18) << r.scenario << std::setw(17) << r.planner << std::right << std::setw(8)
              << succ.str() << std::setw(11) << ms(r.first_time_median) << std::setw(10) << ms(r.first_time_p90)
              << std::setw(10) << fix(r.length_median, 2) << std::setw(9) << fix(r.lower_bound, 2) << std::setw(8)
              << fix(r.ratio(), 3) << (r.invalid_simplified ? "  (invalid simplified paths!)" : "") << "\n";
  }
  const std::optional<planning::PlanWork> work = planWorkFromArgs(a.repeatable, a.work);
  std::cout << "default plan timed into the reference (--heading " << a.heading
            << (work ? "; planned by work counts " + std::to_string(work->planner_polls) + "," +
                           std::to_string(work->refine_evaluations)
                     : std::string())
            << "; stops: re-steering stops, flips among them; arrive: the reference's duration, ratio to lower bound / v_max):\n"
            << std::left << std::setw(18) << "scenario" << std::right << std::setw(6) << "seed" << std::setw(9) << "heading"
            << std::setw(9) << "length" << std::setw(8) << "ratio" << std::setw(7) << "stops" << std::setw(7) << "flips"
            << std::setw(9) << "arrive" << std::setw(8) << "ratio" << std::setw(9) << "plan" << "\n";
  for (const MotionRow& m : motion) {
    std::cout << std::left << std::setw(18) << m.scenario << std::right << std::setw(6) << m.seed << std::setw(9)
              << (m.heading.empty() ? m.status : m.heading) << std::setw(9) << fix(m.length, 2) << std::setw(8)
              << fix(m.length / m.lower_bound, 3) << std::setw(7) << m.stops << std::setw(7) << m.flips << std::setw(9)
              << fix(m.arrive, 1) << std::setw(8) << fix(m.arrive / m.ideal, 3) << std::setw(9) << ms(m.plan_time)
              << (m.repeatable ? "  repeatable" : "") << "\n";
  }
  if (a.motion_only) return kExitOk;
  std::cout << "best planner per scenario (length / lower bound):\n";
  for (const auto& [sc, r] : best) std::cout << "  " << sc << ": " << r->planner << " " << fix(r->ratio(), 3) << "\n";
  std::cout << "OMPL logs (ompl_benchmark_statistics input):";
  for (const auto& l : rep.log_files) std::cout << " " << l.string();
  std::cout << "\n" << std::fixed << std::setprecision(1) << rep.seconds << " s\n";
  return kExitOk;
}

}  // namespace

void addBenchPlanCommand(CLI::App& bench, int& exit_code) {
  auto a = std::make_shared<BenchPlanArgs>();
  CLI::App* sub = bench.add_subcommand("plan", "OMPL planners x maps x scenarios x seeded runs (ompl::tools::Benchmark)");
  sub->add_flag("--json", a->json, "one JSON document on stdout");
  sub->add_option("--robot", a->robot, kRobotHelp);
  sub->add_option("--runs", a->runs, "runs per planner and scenario")->capture_default_str();
  CLI::Option* time = sub->add_option("--time", a->time, "time budget per run (s)")->capture_default_str();
  sub->add_flag("--repeatable", a->repeatable,
                "the default plans (not the OMPL benchmark) by work counts instead of the clock: the same rows on "
                "any machine; --time becomes their guard, 10 s unless given");
  sub->add_option("--work", a->work, kWorkHelp);
  sub->add_option("--seed", a->seed, "OMPL seed (>= 1)")->capture_default_str();
  sub->add_option("--planners", a->planners, "comma-separated planner names (default: all seven)");
  sub->add_option("--scenarios", a->scenarios, "comma-separated scenario or map names (default: all)");
  sub->add_option("--scenario-file", a->scenario_file, "scenarios YAML")->capture_default_str();
  sub->add_option("--shared-maps", a->shared_maps, "folder that 'shared:' maps are relative to")->capture_default_str();
  sub->add_option("--logs", a->logs, "folder for OMPL's benchmark log files")->capture_default_str();
  sub->add_option("--heading", a->heading, "heading mode of the default plans timed into references: auto, tangent, fixed or free")
      ->capture_default_str();
  sub->add_option("--refine-share", a->refine_share,
                  "share of the budget for the refinement against the reference (heading auto; 0: none)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 0.9));
  sub->add_flag("--motion-only", a->motion_only, "only the default plans timed into references (no OMPL benchmark)");
  sub->callback([a, time, &exit_code] {
    a->time_given = time->count() > 0;
    exit_code = runBenchPlan(*a);
  });
}

}  // namespace fourws::cli
