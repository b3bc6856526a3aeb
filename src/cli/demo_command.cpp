// `fourws demo`: the main job on the bundled default. The paper robot (robots/paper.yaml) on a
// bundled project map with narrow passages and turns (scenario warehouse_aisles of
// maps/scenarios.yaml: 1.1 m aisles between racks, too narrow to turn in): plan with OMPL, time
// the path, track it with the Ipopt tracker on the MuJoCo plant (default actuators and sensors),
// and write a report folder with plots and an animation.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli_parse.hpp"
#include "commands.hpp"
#include "fourws/angles.hpp"
#include "fourws/maneuver.hpp"
#include "fourws/io/path_csv.hpp"
#include "fourws/maps/map_loader.hpp"
#include "fourws/maps/path_lower_bound.hpp"
#include "fourws/maps/scenarios.hpp"
#include "fourws/plan_and_track/plan_and_track.hpp"
#include "fourws/saturation.hpp"
#include "planning_cli.hpp"
#include "plant_options.hpp"
#include "progress_line.hpp"
#include "run_folder.hpp"
#include "track_run.hpp"

namespace fourws::cli {
namespace {

namespace fs = std::filesystem;

struct DemoArgs {
  std::string out = "fourws-report";
  std::string scenario = "warehouse_aisles";
  std::string robot = std::string(FOURWS_SOURCE_DIR) + "/robots/paper.yaml";
  std::string scenarios = std::string(FOURWS_SOURCE_DIR) + "/maps/scenarios.yaml";
  std::string shared_maps = std::string(FOURWS_SOURCE_DIR) + "/../shared/maps";
  std::string tracker = "ipopt";
  std::string planner = planning::toString(planning::PlanRequest{}.planner);  // the library default
  double time = 1.0;
  bool time_given = false, clock = false;
  std::string work;  // --work POLLS,EVALS
  std::uint32_t seed = 1;
  bool quiet = false, no_plot = false, no_animation = false;
  PlantArgs plant;
};

std::string fixed(double v, int digits) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << v;
  return os.str();
}

// The paper's six Table 2 ICRs through the constrained algorithm (kinematics.md): a compact
// look at the maneuver algorithm under the plan-and-track run.
std::string table2Markdown(const RobotConfig& robot) {
  const RobotGeometry& g = robot.geometry;
  struct Case {
    const char* what;
    double R, beta;
  };
  const Case cases[] = {{"Ackermann-like, rear axle line", 0.733, degToRad(-110.7)},
                        {"double Ackermann", 0.50, degToRad(-90.0)},
                        {"pivot about wheel 4", g.p(), -kPi + g.gamma0()},
                        {"inside the support polygon", 0.196, degToRad(-131.4)},
                        {"behind the robot, outside", 0.50, degToRad(-170.0)},
                        {"far behind, centre line", 1.50, degToRad(-180.0)}};
  std::ostringstream md;
  md << "| ICR (R m, beta deg) | mode | delta1..4 (deg) | V1..4 (m/s) |\n|---|---|---|---|\n";
  for (const Case& c : cases) {
    const auto m = IcrMotion::withSpeed(Icr::polar(c.R, c.beta, Direction::Anticlockwise), 0.3);
    const WheelCommands w = saturate(constrainedManeuver(g, m), robot.limits);
    md << "| (" << fixed(c.R, 3) << ", " << fixed(radToDeg(c.beta), 1) << ") | " << c.what << " |";
    for (int i = 0; i < kWheels; ++i)
      md << " " << fixed(radToDeg(w.delta[static_cast<std::size_t>(i)]), 1);
    md << " |";
    for (int i = 0; i < kWheels; ++i) {
      md << " " << fixed(w.V[static_cast<std::size_t>(i)], 3);
      if (w.singular[static_cast<std::size_t>(i)]) md << " (singular)";
    }
    md << " |\n";
  }
  return md.str();
}

int runDemo(const DemoArgs& a) {
  keepFreedMemory();
  const RobotConfig robot = loadRobotConfig(a.robot);
  const auto scenarios = maps::loadScenarios(a.scenarios, a.shared_maps);
  const maps::Scenario* sc = nullptr;
  for (const auto& s : scenarios)
    if (s.name == a.scenario) sc = &s;
  if (!sc) throw std::invalid_argument("--scenario: no scenario '" + a.scenario + "' in " + a.scenarios);

  const PlanAndTrack pt(robot, maps::loadMap(sc->map_yaml));
  // The inscribed-disk lower bound of the path's length (maps/path_lower_bound.hpp): time to
  // arrive is compared with it over v_max.
  const maps::PathLowerBound lb = maps::pathLowerBound(pt.planner().checker(),
                                                       {sc->start.x, sc->start.y},
                                                       {sc->goal.x, sc->goal.y});
  const double ideal_time = lb.connected ? lb.length / robot.limits.v_max : 0.0;
  PlanAndTrackRequest rq;
  rq.plan.start = sc->start;
  rq.plan.goal = sc->goal;
  rq.plan.planner = planning::parsePlannerType(a.planner);
  // Repeatable by default: the report's figures are a command anyone can rerun.
  if (a.clock && !a.work.empty()) throw std::invalid_argument("--work and --clock: give one of them");
  if (!a.clock) rq.plan.work = planWorkFromArgs(true, a.work);
  rq.plan.time_budget = planningBudget(a.time_given, a.time, rq.plan.work.has_value());
  rq.plan.seed = a.seed;
  rq.tracker = tracking::parseTrackerKind(a.tracker);
  rq.sim_seed = a.seed;
  rq.plant = plantKindFromArgs(a.plant);
  rq.sensors = sensorsFromArgs(a.plant);
  ProgressLine bar("demo: tracking", a.quiet);
  rq.on_progress = [&bar](double f) { bar.update(f); };
  const PlanAndTrackResult r = pt.planAndSimulate(rq);
  bar.clear();

  const fs::path dir(a.out);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::invalid_argument("--out: cannot create '" + a.out + "': " + ec.message());
  const fs::path path_csv = fs::absolute(dir / "path.csv");
  if (!r.plan.path.empty()) io::writePathCsv(path_csv, r.plan.path);

  nlohmann::json summary = limitsJson(robot.trackerConfig());
  summary["robot"] = robot.name;
  summary["robot_file"] = a.robot;
  summary["scenario"] = sc->name;
  summary["map"] = sc->map_yaml.string();
  summary["status"] = toString(r.status);
  summary["message"] = r.message;
  summary["tracker"] = a.tracker;
  summary.update(plantJson(a.plant));
  summary["path"] = path_csv.string();
  summary["seed"] = a.seed;
  summary["plan"] = {{"status", planning::toString(r.plan.status)},
                     {"planner", r.plan.planner},
                     {"first_solution_time", r.plan.first_solution_time},
                     {"total_time", r.plan.total_time},
                     {"length", r.plan.length},
                     {"min_clearance", r.plan.min_clearance},
                     {"heading", r.plan.heading},
                     {"corners_smoothed", r.plan.corners_smoothed},
                     {"heading_time", r.plan.heading_time},
                     {"refine_time", r.plan.refine_time},
                     {"planner_polls", r.plan.planner_polls},
                     {"refine_evaluations", r.plan.refine_evaluations},
                     {"repeatable", r.plan.repeatable},
                     {"time_budget", rq.plan.time_budget},
                     {"lower_bound", lb.connected ? lb.length : 0.0},
                     {"states", r.plan.path.size()},
                     {"footprint",
                      {{"length", robot.footprint.length()},
                       {"width", robot.footprint.width()},
                       {"margin", robot.footprint.margin()}}}};
  const long stops = r.reference ? static_cast<long>(r.reference->legs().size()) - 1 : 0;
  if (r.reference) {
    summary["path_length"] = r.reference->length();
    summary["metrics"] = metricsJson(r.run.metrics);
    summary["reference_resteer_stops"] = stops;
    summary["arrival_over_lower_bound_time"] =
        ideal_time > 0.0 ? r.run.metrics.completion_time / ideal_time : 0.0;
  }
  writeRunFolder(dir, r.run, summary);

  bool plots = !a.no_plot && !r.plan.path.empty();
  if (plots) {
    std::ostringstream args;
    args << "--map \"" << sc->map_yaml.string() << "\" --path \"" << path_csv.string()
         << "\" --out \"" << (dir / "plan.png").string() << "\" --length "
         << robot.footprint.length() << " --width " << robot.footprint.width() << " --margin "
         << robot.footprint.margin();
    plots = runPlotScript("plot_path.py", args.str());
    if (r.reference) plots = runPlotScript("plot_run.py", "\"" + dir.string() + "\"") && plots;
    if (!plots) std::cerr << "fourws demo: a plot failed; the CSVs and summary are written\n";
  }
  bool animation = plots && r.reference && !a.no_animation;
  if (animation) {
    std::ostringstream args;
    args << "\"" << dir.string() << "\" --map \"" << sc->map_yaml.string() << "\" --length "
         << robot.footprint.length() << " --width " << robot.footprint.width() << " --L "
         << robot.geometry.L() << " --W " << robot.geometry.W();
    animation = runPlotScript("animate_run.py", args.str());
    if (!animation) {
      std::cerr << "fourws demo: the animation (scripts/animate_run.py) failed\n";
      plots = false;
    }
  }

  // report.md: what a person reads first.
  const auto& m = r.run.metrics;
  std::ofstream md(dir / "report.md");
  md << "# fourws demo: plan and track\n\n"
     << "Robot `" << robot.name << "` (" << a.robot << "): L = " << robot.geometry.L()
     << " m, W = " << robot.geometry.W() << " m, footprint " << robot.footprint.length() << " x "
     << robot.footprint.width() << " m + " << robot.footprint.margin() << " m margin, v_max "
     << robot.limits.v_max << " m/s, mu " << robot.limits.mu << ", steering "
     << robot.limits.steer_rate_max << " rad/s.\n\n"
     << "Scenario `" << sc->name << "` on `" << sc->map_yaml.filename().string() << "`: from ("
     << sc->start.x << ", " << sc->start.y << ", " << fixed(radToDeg(sc->start.yaw), 1)
     << "deg) to (" << sc->goal.x << ", " << sc->goal.y << ", "
     << fixed(radToDeg(sc->goal.yaw), 1) << "deg).\n\n"
     << "**Outcome: " << toString(r.status) << "**" << (r.message.empty() ? "" : " — " + r.message)
     << "\n\n## Plan (" << r.plan.planner << ", seed " << a.seed << ", "
     << (rq.plan.work ? "work " + std::to_string(rq.plan.work->planner_polls) + " polls and " +
                            std::to_string(rq.plan.work->refine_evaluations) + " references, guard "
                      : "budget ")
     << rq.plan.time_budget << " s" << (rq.plan.work && !r.plan.repeatable ? ", the guard ended it: not repeatable" : "")
     << ")\n\n"
     << "| status | first solution | total | length (lower bound) | min clearance | poses | headings | corners |\n|---|---|---|---|---|---|---|---|\n"
     << "| " << planning::toString(r.plan.status) << " | "
     << fixed(r.plan.first_solution_time * 1e3, 1) << " ms | " << fixed(r.plan.total_time * 1e3, 1)
     << " ms | " << fixed(r.plan.length, 2) << " m (" << fixed(lb.length, 2) << " m) | "
     << fixed(r.plan.min_clearance * 100, 1) << " cm | " << r.plan.path.size() << " | "
     << (r.plan.heading.empty() ? "-" : r.plan.heading) << " | "
     << (r.plan.corners_smoothed ? "rounded" : "sharp") << " |\n\n";
  if (plots) md << "![map, path and footprints](plan.png)\n\n";
  if (r.reference) {
    md << "## Tracking (" << a.tracker << " tracker on the " << a.plant.plant << " plant, "
       << "default actuators, " << a.plant.sensors << " sensors, seed " << a.seed << ")\n\n"
       << (a.plant.plant == "mujoco"
               ? "The robot is a MuJoCo rigid-body model generated from the robot file (mass, "
                 "servos, tyres on a floor); the tracker sees measurements, not the truth "
                 "(docs/plant.md).\n\n"
               : "The robot is the kinematic simulator, the tracker's own model "
                 "(docs/plant.md).\n\n")
       << "| metric | value |\n|---|---|\n"
       << "| finished | " << (m.finished ? "yes" : "no") << " |\n"
       << "| completion time / time-optimal bound (full limits) | " << fixed(m.completion_time, 2)
       << " s / " << fixed(m.time_bound, 2) << " s (x" << fixed(m.completion_ratio, 3) << ") |\n"
       << "| completion time / reference | " << fixed(m.completion_time, 2) << " s / "
       << fixed(m.reference_duration, 2) << " s (x" << fixed(m.reference_ratio, 3) << ") |\n"
       << "| cross-track error RMS / max | " << fixed(m.rms_cross_track * 1e3, 2) << " mm / "
       << fixed(m.max_cross_track * 1e3, 2) << " mm |\n"
       << "| heading error RMS | " << fixed(radToDeg(m.rms_heading), 3) << " deg |\n"
       << "| final position error | " << fixed(m.final_position_error * 1e3, 1) << " mm |\n"
       << "| limit violations (independent audit) | " << m.limit_violations << " ("
       << auditText(m.audit) << ") |\n"
       << "| solver steps changed by the final clamp | " << fixed(m.clamped_share * 100.0, 2)
       << " % of " << m.solver_steps << " (max change " << fixed(radToDeg(m.clamp_max_delta_change), 2)
       << " deg, " << fixed(m.clamp_max_speed_change * 1e3, 1) << " mm/s) |\n"
       << "| time to arrive / (lower bound / v_max) | " << fixed(m.completion_time, 2) << " s / "
       << fixed(ideal_time, 2) << " s (x" << fixed(ideal_time > 0 ? m.completion_time / ideal_time : 0.0, 3)
       << ") |\n"
       << "| re-steering stops in the reference / taken by the tracker | " << stops << " / "
       << m.resteers << " |\n"
       << "| wheel flips (commanded speed sign changes) | " << m.flips << " |\n"
       << "| steering travel | " << fixed(m.steering_travel, 2) << " rad |\n"
       << "| mean slip residual | " << fixed(m.mean_slip * 1e3, 2) << " mm/s |\n"
       << "| tyre friction utilization max / p99 | " << fixed(m.friction_utilization_max, 3)
       << " / " << fixed(m.friction_utilization_p99, 3) << " |\n"
       << "| tyre slip speed / slip angle max | " << fixed(m.slip_speed_max * 1e3, 1)
       << " mm/s / " << fixed(radToDeg(m.slip_angle_max), 2) << " deg |\n"
       << "| measured pose error RMS / max (what the sensors told the tracker) | "
       << fixed(m.rms_pose_error * 1e3, 2) << " mm / " << fixed(m.max_pose_error * 1e3, 2)
       << " mm |\n"
       << "| solver time per step p50 / p99 / max | " << fixed(m.solve_p50 * 1e3, 2) << " / "
       << fixed(m.solve_p99 * 1e3, 2) << " / " << fixed(m.solve_max * 1e3, 2) << " ms over "
       << m.solver_steps << " solver steps |\n"
       << "| fallbacks | " << m.fallbacks << " |\n\n";
    if (plots) md << "![driven trajectory over the reference, steering angles, wheel speeds](run.png)\n\n";
    if (animation)
      md << "![animation: footprint, wheels at their steering angles, ICR, path](run.gif)\n\n";
  }
  md << "## Files\n\n`path.csv` (the planned path), `trajectory.csv` (the simulated robot's "
        "true state), `measurements.csv` (what the tracker was given), `commands.csv` (the "
        "wheel commands sent), `summary.json` (all figures above and the robot's limits)"
     << (plots ? ", `plan.png`, `run.png`" : "") << (animation ? ", `run.gif`" : "") << ".\n\n"
     << "## The maneuver algorithm on the seed paper's Table 2 ICRs\n\n"
     << "Constrained algorithm, anticlockwise, V = 0.3 m/s, saturated to the robot's limits:\n\n"
     << table2Markdown(robot);
  if (!md) throw std::invalid_argument("--out: cannot write report.md in '" + a.out + "'");

  if (!a.quiet) {
    std::cout << "fourws demo: " << robot.name << " robot, scenario " << sc->name << " ("
              << sc->map_yaml.filename().string() << ")\n"
              << "  plan:  " << planning::toString(r.plan.status) << ", " << r.plan.planner
              << ", " << fixed(r.plan.length, 2) << " m in " << fixed(r.plan.total_time * 1e3, 0)
              << " ms" << (r.plan.repeatable ? " (repeatable)" : rq.plan.work ? " (the guard ended it)" : "")
              << ", min clearance " << fixed(r.plan.min_clearance * 100, 1) << " cm\n";
    if (r.reference)
      std::cout << "  track: " << a.tracker << " on " << a.plant.plant << ", "
                << (m.finished ? "finished" : "NOT finished")
                << " in " << fixed(m.completion_time, 2) << " s (bound " << fixed(m.time_bound, 2)
                << " s), cross-track RMS " << fixed(m.rms_cross_track * 1e3, 2) << " mm, max "
                << fixed(m.max_cross_track * 1e3, 2) << " mm, " << m.limit_violations
                << " limit violations\n";
    if (!r.ok()) std::cout << "  " << r.message << "\n";
    std::cout << "  report: " << (dir / "report.md").string() << "\n";
  }
  return r.ok() && (plots || a.no_plot) ? kExitOk : kExitFailed;
}

}  // namespace

void addDemoCommand(CLI::App& app, int& exit_code) {
  CLI::App* sub = app.add_subcommand(
      "demo",
      "The main job on the bundled default: the paper robot in a bundled warehouse with narrow "
      "aisles and turns; plan (OMPL), track (Ipopt) on the MuJoCo plant, write a report folder.");
  auto a = std::make_shared<DemoArgs>();
  sub->add_option("--out", a->out, "report folder")->capture_default_str();
  sub->add_option("--scenario", a->scenario, "scenario name in --scenarios")->capture_default_str();
  sub->add_option("--scenarios", a->scenarios, "scenarios file")->capture_default_str();
  sub->add_option("--shared-maps", a->shared_maps, "folder of the shared maps (shared: entries)");
  sub->add_option("--robot", a->robot, "robot YAML")->capture_default_str();
  sub->add_option("--tracker", a->tracker, "ipopt, nlopt, direct or swerve")
      ->check(CLI::IsMember({"ipopt", "nlopt", "direct", "swerve"}))
      ->capture_default_str();
  sub->add_option("--planner", a->planner, "OMPL planner name")->capture_default_str();
  CLI::Option* time = sub->add_option("--time", a->time,
                                      "planning budget with --clock (default 1 s), else the guard of the "
                                      "work counts (default 10 s), s");
  sub->add_flag("--clock", a->clock,
                "plan by the clock within --time (1 s unless given) instead of the default work counts: "
                "the path then varies with the machine and its load");
  const planning::PlanWork work;
  sub->add_option("--work", a->work,
                  "POLLS,EVALS: the plan's work counts (planner polls, refinement references; default " +
                      std::to_string(work.planner_polls) + "," + std::to_string(work.refine_evaluations) +
                      "); --time is their guard, 10 s unless given");
  sub->add_option("--seed", a->seed, "seed of planning and actuator noise (>= 1)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  sub->add_flag("--quiet", a->quiet, "no summary on stdout");
  addPlantOptions(sub, a->plant);
  sub->add_flag("--no-plot", a->no_plot, "skip the PNG plots and the animation");
  sub->add_flag("--no-animation", a->no_animation, "skip run.gif");
  sub->callback([a, time, &exit_code] {
    a->time_given = time->count() > 0;
    exit_code = runDemo(*a);
  });
}

}  // namespace fourws::cli
