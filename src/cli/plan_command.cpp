// `fourws plan`: plan a footprint path on a map_server map with OMPL (fourws::planning).
#include <optional>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "actuator_preset.hpp"
#include "cli_parse.hpp"
#include "commands.hpp"
#include "fourws/io/path_csv.hpp"
#include "fourws/maps/map_loader.hpp"
#include "fourws/plan_and_track/plan_and_track.hpp"
#include "fourws/planning/path_planner.hpp"
#include "fourws/planning/turning_radius.hpp"
#include "planning_cli.hpp"

#ifndef FOURWS_SOURCE_DIR
#define FOURWS_SOURCE_DIR "."
#endif
#ifndef FOURWS_PYTHON
#define FOURWS_PYTHON "/usr/bin/python3"
#endif

namespace fourws::cli {

int runProgramNoShell(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    execv(args[0], args.data());
    _exit(127);
  }
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string part;
  while (std::getline(ss, part, ',')) {
    if (!part.empty()) out.push_back(part);
  }
  return out;
}

std::optional<planning::PlanWork> planWorkFromArgs(bool repeatable, const std::string& work) {
  if (work.empty()) return repeatable ? std::optional<planning::PlanWork>(planning::PlanWork{}) : std::nullopt;
  const std::vector<std::string> parts = splitList(work);
  const auto bad = [&](const char* why) {
    return std::invalid_argument("--work: '" + work + "': " + why + " (POLLS,EVALS, e.g. 50000,1000)");
  };
  if (parts.size() != 2 || work.find(",,") != std::string::npos) throw bad("two counts");
  planning::PlanWork w;
  const double polls = parseNumber(parts[0], "--work polls"), evals = parseNumber(parts[1], "--work evals");
  if (!(polls >= 1.0 && polls <= 1e15 && polls == std::floor(polls))) throw bad("POLLS must be a whole number >= 1");
  if (!(evals >= 0.0 && evals <= 1e9 && evals == std::floor(evals))) throw bad("EVALS must be a whole number >= 0");
  w.planner_polls = static_cast<long>(polls);
  w.refine_evaluations = static_cast<int>(evals);
  return w;
}

double planningBudget(bool time_given, double time, bool counted) {
  return time_given || !counted ? time : kRepeatableGuard;
}

namespace {

struct PlanArgs {
  std::string map, start, goal, planner = planning::toString(planning::PlanRequest{}.planner), out, plot;
  double time = 1.0;
  bool time_given = false, repeatable = false;
  std::string work;  // --work POLLS,EVALS
  std::uint32_t seed = 1;
  bool json = false, quiet = false, unknown_free = false, reeds_shepp = false, no_simplify = false;
  std::string heading = planning::toString(planning::PlanRequest{}.heading);
  bool sharp_corners = false;
  double turning_radius = 0.0;
  std::string max_steer = "30deg";
  double clearance_weight = 0.0, spacing = 0.05, range = planning::PlanRequest{}.range;
  std::string robot;  // --robot: footprint and geometry; the --footprint-* flags override
  std::optional<double> fp_length, fp_width, fp_margin;
  std::string python = FOURWS_PYTHON;
  std::string plot_script = std::string(FOURWS_SOURCE_DIR) + "/scripts/plot_path.py";
};

nlohmann::json poseJson(const Pose2& p) { return {p.x, p.y, p.yaw}; }

int runPlan(const PlanArgs& a) {
  const RobotConfig robot = robotFromOption(a.robot);
  const maps::Footprint footprint(a.fp_length.value_or(robot.footprint.length()),
                                  a.fp_width.value_or(robot.footprint.width()),
                                  a.fp_margin.value_or(robot.footprint.margin()));
  planning::PlanRequest rq;
  rq.start = parsePose(a.start, "--start");
  rq.goal = parsePose(a.goal, "--goal");
  rq.planner = planning::parsePlannerType(a.planner);
  rq.work = planWorkFromArgs(a.repeatable, a.work);
  rq.time_budget = planningBudget(a.time_given, a.time, rq.work.has_value());
  rq.seed = a.seed;
  rq.clearance_weight = a.clearance_weight;
  rq.simplify = !a.no_simplify;
  rq.interpolation_spacing = a.spacing;
  rq.range = a.range;
  rq.heading = planning::parseHeadingMode(a.heading);
  rq.smooth_corners = !a.sharp_corners;
  rq.geometry = robot.geometry;
  rq.limits = robot.limits;
  if (a.reeds_shepp) {
    rq.motion = planning::MotionModel::ReedsShepp;
    rq.min_turning_radius = a.turning_radius > 0.0
                                ? a.turning_radius
                                : planning::minTurningRadius(robot.geometry, parseAngle(a.max_steer, "--max-steer"));
  }
  maps::CollisionOptions opts;
  opts.unknown_is_free = a.unknown_free;
  const maps::OccupancyGrid grid = maps::loadMap(a.map);  // MapError is an invalid_argument: exit 2
  const planning::PathPlanner planner(grid, footprint, opts);
  const planning::PlanResult r = planForRobot(planner, rq, robot.trackerConfig());

  const bool have_path = !r.path.empty();
  if (have_path) {
    std::ofstream csv(a.out);
    if (!csv) throw std::invalid_argument("--out: cannot write '" + a.out + "'");
    io::writePathCsv(csv, r.path);  // yaw round-trips (a yaw of pi stays in (-pi, pi])
    if (!csv) throw std::invalid_argument("--out: cannot write '" + a.out + "'");
  }
  int plot_status = 0;
  if (have_path && !a.plot.empty()) {
    std::ostringstream l, w, m;
    l << footprint.length();
    w << footprint.width();
    m << footprint.margin();
    plot_status = runProgramNoShell({a.python, a.plot_script, "--map", a.map, "--path", a.out, "--out", a.plot,
                                     "--length", l.str(), "--width", w.str(), "--margin", m.str()});
    if (plot_status != 0) {
      std::cerr << "fourws plan: plotting with " << a.python << " " << a.plot_script << " failed (status "
                << plot_status << ")\n";
    }
  }
  const auto num = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  if (a.json) {
    nlohmann::json j = {
        {"status", planning::toString(r.status)},
        {"message", r.message},
        {"planner", r.planner},
        {"time_to_first_solution", num(r.first_solution_time)},
        {"solve_time", r.solve_time},
        {"total_time", r.total_time},
        {"length", num(have_path ? r.length : NAN)},
        {"min_clearance", num(r.min_clearance)},
        {"states", r.path.size()},
        {"waypoints", r.waypoints.size()},
        {"goal_distance", num(r.goal_distance)},
        {"simplified", r.simplified},
        {"heading", r.heading},
        {"corners_smoothed", r.corners_smoothed},
        {"heading_time", r.heading_time},
        {"refine_time", r.refine_time},
        {"planner_polls", r.planner_polls},
        {"refine_evaluations", r.refine_evaluations},
        {"repeatable", r.repeatable},
        {"footprint", {{"length", footprint.length()}, {"width", footprint.width()}, {"margin", footprint.margin()}}},
        {"motion_inflation", planner.motionInflation()},
        {"motion", a.reeds_shepp ? "reeds_shepp" : "omnidirectional"},
        {"map", a.map},
        {"start", poseJson(rq.start)},
        {"goal", poseJson(rq.goal)},
        {"seed", a.seed},
        {"time_budget", rq.time_budget},
        {"out", have_path ? nlohmann::json(a.out) : nlohmann::json(nullptr)},
    };
    if (a.reeds_shepp) j["min_turning_radius"] = rq.min_turning_radius;
    std::cout << j.dump(2) << "\n";
  } else if (!a.quiet) {
    std::cout << planning::toString(r.status) << ": " << r.message << "\n";
    if (have_path) {
      std::cout << std::fixed << std::setprecision(3) << "  planner " << r.planner << ", length " << r.length
                << " m, " << r.path.size() << " poses, min clearance " << r.min_clearance << " m, heading "
                << r.heading << (r.corners_smoothed ? " (corners rounded)" : "") << "\n"
                << "  first solution " << r.first_solution_time << " s, solve " << r.solve_time << " s, total "
                << r.total_time << " s" << (r.repeatable ? " (repeatable)" : rq.work ? " (the guard ended it)" : "")
                << "\n  wrote " << a.out << "\n";
    }
  }
  if (r.status == planning::PlanStatus::InvalidStart || r.status == planning::PlanStatus::InvalidGoal) {
    if (!a.json) std::cerr << "fourws plan: " << r.message << "\n";
    return kExitUsage;
  }
  if (!r.solved()) {
    if (!a.json) std::cerr << "fourws plan: " << r.message << "\n";
    return kExitFailed;
  }
  return plot_status == 0 ? kExitOk : kExitFailed;
}

}  // namespace

void addPlanCommand(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<PlanArgs>();
  CLI::App* sub = app.add_subcommand("plan", "plan a path on a map with OMPL and write it (x,y,yaw CSV)");
  sub->add_option("--map", a->map, "map_server YAML (PGM P2/P5 image)")->required();
  sub->add_option("--start", a->start, "start pose x,y,yaw (yaw in rad, or with deg)")->required();
  sub->add_option("--goal", a->goal, "goal pose x,y,yaw")->required();
  sub->add_option("--planner", a->planner,
                  "RRTConnectRestarts (RRTConnect restarted over the budget, shortest kept), RRTConnect, RRTstar, "
                  "InformedRRTstar, PRMstar, LazyPRMstar, AITstar or BITstar")
      ->capture_default_str();
  CLI::Option* time = sub->add_option("--time", a->time, "time budget (s)")->capture_default_str();
  sub->add_flag("--repeatable", a->repeatable, kRepeatableHelp);
  sub->add_option("--work", a->work, kWorkHelp);
  sub->add_option("--seed", a->seed, "OMPL seed (>= 1)")->capture_default_str();
  sub->add_option("--out", a->out, "path CSV to write (x,y,yaw)")->required();
  sub->add_flag("--json", a->json, "print a JSON summary on stdout");
  sub->add_option("--plot", a->plot, "draw the map, path and footprints into this PNG");
  sub->add_flag("--quiet", a->quiet, "no human-readable summary");
  sub->add_flag("--unknown-free", a->unknown_free, "unknown cells count as free (default: occupied)");
  sub->add_flag("--reeds-shepp", a->reeds_shepp, "Ackermann-only: plan Reeds-Shepp curves (no crabbing, no point turns)");
  sub->add_option("--turning-radius", a->turning_radius, "Reeds-Shepp radius (m); default from --max-steer");
  sub->add_option("--max-steer", a->max_steer, "steering limit for the Reeds-Shepp radius (double Ackermann)")
      ->capture_default_str();
  sub->add_option("--clearance-weight", a->clearance_weight, "weight of the clearance term in the objective")
      ->capture_default_str();
  sub->add_flag("--no-simplify", a->no_simplify, "keep the planner's raw path");
  sub->add_option("--heading", a->heading,
                  "headings along the planned positions: auto (fewest flips and least time), tangent (face the "
                  "travel direction), fixed (the start heading, crab; positions searched for it), free (the SE(2) planner's own)")
      ->capture_default_str();
  sub->add_flag("--sharp-corners", a->sharp_corners, "do not round the position path's corners into arcs");
  sub->add_option("--spacing", a->spacing, "output pose spacing (m)")->capture_default_str();
  sub->add_option("--range", a->range, "steering range of RRTConnect and RRTConnectRestarts (m, 0 = OMPL's default)")
      ->capture_default_str();
  sub->add_option("--robot", a->robot, kRobotHelp);
  sub->add_option("--footprint-length", a->fp_length, "body length (m, along x; default: the robot's)");
  sub->add_option("--footprint-width", a->fp_width, "body width (m, along y; default: the robot's)");
  sub->add_option("--margin", a->fp_margin, "safety margin around the body (m; default: the robot's)");
  sub->add_option("--python", a->python, "Python with matplotlib for --plot")->capture_default_str();
  sub->add_option("--plot-script", a->plot_script, "plotting script for --plot")->capture_default_str();
  sub->callback([a, time, &exit_code] {
    a->time_given = time->count() > 0;
    exit_code = runPlan(*a);
  });
}

void addPlanningCommands(CLI::App& app, CLI::App& bench, int& exit_code) {
  addPlanCommand(app, exit_code);
  addBenchPlanCommand(bench, exit_code);
}

}  // namespace fourws::cli
