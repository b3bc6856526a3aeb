// Where a planned path's reference time goes: plans one scenario as `fourws plan` does (the
// defaults, or --heading MODE), times both the chosen and the planner's headings into the
// reference and prints each leg (dwell, driving time, its length) and the time lost to the
// speed caps (driving time minus length / (margin v_max)).
//   fourws-motion-breakdown SCENARIO [--heading auto|free|...] [--seed N] [--time S] [--legs]
//                           [--planner NAME] [--refine S] [--direct] [--out P.csv]
// --direct: the heading search alone on the plan's waypoints, without a time limit (wall and
// CPU time, predicted flips); --planner RRTConnect stops at its first path (the same for a seed).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>

#include "fourws/config/robot_config.hpp"
#include "fourws/maps/map_loader.hpp"
#include "fourws/maps/path_lower_bound.hpp"
#include "fourws/maps/scenarios.hpp"
#include "fourws/plan_and_track/path_refinement.hpp"
#include "fourws/planning/corner_smoothing.hpp"
#include "fourws/planning/path_planner.hpp"
#include <chrono>
#include "fourws/tracking/reference_trajectory.hpp"

namespace {

void report(const char* what, const std::vector<fourws::Pose2>& path, const fourws::RobotConfig& robot,
            double ideal, bool legs) {
  using namespace fourws;
  if (path.empty()) return;
  const tracking::TrackerConfig tc = robot.trackerConfig();
  const auto ref = tracking::ReferenceTrajectory::fromPath(path, tc);
  const double vref = tc.reference_margin * robot.limits.v_max;
  double dwell = 0.0, drive = 0.0;
  for (const auto& l : ref.legs()) {
    dwell += l.t_begin - l.t_dwell;
    drive += l.t_end - l.t_begin;
  }
  std::printf("%-8s length %.2f m  duration %.2f s (%.3fx LB/v_max)  legs %zu  dwell %.2f s  driving %.2f s"
              "  (length / margin v_max %.2f s)\n",
              what, ref.length(), ref.duration(), ref.duration() / ideal, ref.legs().size(), dwell, drive,
              ref.length() / vref);
  if (!legs) return;
  for (std::size_t k = 0; k < ref.legs().size(); ++k) {
    const auto& l = ref.legs()[k];
    double len = 0.0;
    for (int j = l.first_segment; j <= l.last_segment; ++j) {
      const auto& xi = ref.segmentTwist(j);
      len += std::hypot(xi.vx, xi.vy);
    }
    const Pose2& p = ref.nodes()[static_cast<std::size_t>(l.first_segment)];
    std::printf("  leg %2zu at (%6.2f, %6.2f, %7.1f deg) segs %4d-%4d dwell %.2f drive %6.2f len %6.2f lost %5.2f"
                "  start_delta %6.1f %6.1f %6.1f %6.1f\n",
                k, p.x, p.y, p.yaw * 180 / M_PI, l.first_segment, l.last_segment, l.t_begin - l.t_dwell,
                l.t_end - l.t_begin, len, l.t_end - l.t_begin - len / vref, l.start_delta[0] * 180 / M_PI,
                l.start_delta[1] * 180 / M_PI, l.start_delta[2] * 180 / M_PI, l.start_delta[3] * 180 / M_PI);
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace fourws;
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s SCENARIO [--heading MODE] [--seed N] [--time S] [--legs] [--planner NAME] [--refine S] [--direct] [--out P.csv]\n", argv[0]);
    return 2;
  }
  const std::string name = argv[1];
  planning::PlanRequest rq;
  bool legs = false, direct = false;
  double refine = 0.0;
  std::string out_csv;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--legs") { legs = true; continue; }
    if (a == "--direct") { direct = true; continue; }
    if (i + 1 >= argc) return 2;
    const std::string v = argv[++i];
    if (a == "--heading") rq.heading = planning::parseHeadingMode(v);
    else if (a == "--planner") {
      rq.planner = planning::parsePlannerType(v);
      rq.stop_at_first_solution = v == "RRTConnect";  // then deterministic for a seed
    }
    else if (a == "--seed") rq.seed = static_cast<std::uint32_t>(std::stoul(v));
    else if (a == "--time") rq.time_budget = std::stod(v);
    else if (a == "--refine") refine = std::stod(v);
    else if (a == "--out") out_csv = v;
    else return 2;
  }
  const RobotConfig robot = loadRobotConfig(std::string(FOURWS_SOURCE_DIR) + "/robots/paper.yaml");
  const auto scenarios = maps::loadScenarios(std::string(FOURWS_SOURCE_DIR) + "/maps/scenarios.yaml",
                                             std::string(FOURWS_SOURCE_DIR) + "/../shared/maps");
  for (const auto& sc : scenarios) {
    if (sc.name != name) continue;
    const planning::PathPlanner planner(maps::loadMap(sc.map_yaml), robot.footprint);
    rq.start = sc.start;
    rq.goal = sc.goal;
    rq.geometry = robot.geometry;
    rq.limits = robot.limits;
    rq.flip_hysteresis = robot.trackerConfig().flip_hysteresis;
    rq.resteer_angle = robot.trackerConfig().resteer_angle;
    const auto lb = maps::pathLowerBound(planner.checker(), {sc.start.x, sc.start.y}, {sc.goal.x, sc.goal.y});
    const double ideal = lb.length / robot.limits.v_max;
    const planning::PlanResult r = planner.plan(rq);
    std::printf("%s seed %u: %s (%s), heading %s, LB %.2f m, plan %.3f s (heading stage %.3f s)\n", name.c_str(),
                rq.seed, planning::toString(r.status), r.message.c_str(), r.heading.c_str(), lb.length,
                r.total_time, r.heading_time);
    report(r.heading.c_str(), r.path, robot, ideal, legs);
    report("planner", r.planner_path, robot, ideal, legs);
    if (refine > 0.0) {
      RefineOptions ro;
      ro.time_limit = refine;
      ro.max_evaluations = 1000000;
      ro.step = planner.motionStep();
      ro.seed = rq.seed;
      const auto t0 = std::chrono::steady_clock::now();
      const RefineResult rr = refinePath(r.path, robot.trackerConfig(), planner.planningChecker(), ro);
      const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::printf("refine %.3f s: %d evaluations, %d accepted, objective %.2f -> %.2f, duration %.2f -> %.2f\n", dt,
                  rr.evaluations, rr.accepted, rr.objective_before, rr.objective_after, rr.duration_before,
                  rr.duration_after);
      report("refined", rr.path, robot, ideal, legs);
      if (!out_csv.empty()) {
        FILE* f = std::fopen(out_csv.c_str(), "w");
        std::fprintf(f, "x,y,yaw\n");
        for (const Pose2& p : rr.path) std::fprintf(f, "%.10g,%.10g,%.10g\n", p.x, p.y, p.yaw);
        std::fclose(f);
      }
    }
    if (direct) {
      // The heading stage on this plan's waypoints without a time limit (rounded corners).
      std::vector<Eigen::Vector2d> poly;
      for (const Pose2& p : r.waypoints) poly.emplace_back(p.x, p.y);
      planning::HeadingProblem hp;
      hp.start_yaw = sc.start.yaw;
      hp.goal_yaw = sc.goal.yaw;
      hp.mode = rq.heading == planning::HeadingMode::Free ? planning::HeadingMode::Auto : rq.heading;
      hp.geometry = robot.geometry;
      hp.limits = robot.limits;
      hp.flip_hysteresis = rq.flip_hysteresis;
      hp.resteer_angle = rq.resteer_angle;
      planning::CornerSmoothingOptions co;
      const auto t0 = std::chrono::steady_clock::now();
      const std::clock_t c0 = std::clock();
      hp.positions = planning::smoothCorners(poly, planner.planningChecker(), co);
      const auto prof = planning::chooseHeadings(hp, planner.planningChecker(), planner.motionStep());
      const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
      std::printf("direct %s: %s %s, %zu positions, %.3f s wall, %.3f s CPU, predicted flips %d\n",
                  planning::toString(hp.mode), prof.ok ? "ok" : "failed", prof.message.c_str(), hp.positions.size(),
                  dt, cpu, prof.flips);
      if (prof.ok) report("direct", prof.poses, robot, ideal, legs);
    }
    return 0;
  }
  std::fprintf(stderr, "no scenario %s\n", name.c_str());
  return 2;
}
