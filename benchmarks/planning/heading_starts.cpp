// The heading search's junction charge and planForRobot's two refinement starts, compared on
// the same planned positions with a fixed number of timed references (planForRobot itself is
// time-limited, so its plans differ from run to run by more than what is compared here).
// Per scenario and seed: the default planner's positions (PathPlanner::plan, heading auto);
// the search's profile without the charge (HeadingProblem::resteer_angle = inf) and with it;
// then "before": the sooner of the uncharged profile and the planner's headings refined with
// E timed references; "after": the charged profile and the planner's headings, both refined
// with E / 2 each when the slower arrives within 1.25 times the sooner (else the sooner with
// E), the sooner result kept. Reference durations in seconds, re-steering stops in brackets.
//   fourws-heading-starts [--scenarios a,b] [--seeds N] [--evaluations E]
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <sstream>
#include <string>

#include "fourws/config/robot_config.hpp"
#include "fourws/maps/map_loader.hpp"
#include "fourws/maps/scenarios.hpp"
#include "fourws/plan_and_track/path_refinement.hpp"
#include "fourws/planning/heading_profile.hpp"
#include "fourws/planning/path_planner.hpp"
#include "fourws/tracking/reference_trajectory.hpp"

namespace {

using namespace fourws;

struct Timed {
  double seconds = std::numeric_limits<double>::infinity();
  std::size_t stops = 0;
};

Timed timed(const std::vector<Pose2>& path, const tracking::TrackerConfig& config) {
  if (path.size() < 2) return {};
  const auto ref = tracking::ReferenceTrajectory::fromPath(path, config);
  return {ref.duration(), ref.legs().size() - 1};
}

std::string cell(const Timed& t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%7.2f [%2zu]", t.seconds, t.stops);
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  std::string wanted;
  int seeds = 6, evaluations = 600;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i], v = argv[i + 1];
    if (a == "--scenarios") wanted = v;
    else if (a == "--seeds") seeds = std::atoi(v.c_str());
    else if (a == "--evaluations") evaluations = std::atoi(v.c_str());
    else {
      std::fprintf(stderr, "usage: %s [--scenarios a,b] [--seeds N] [--evaluations E]\n", argv[0]);
      return 2;
    }
  }
  if (seeds < 1 || evaluations < 2) {
    std::fprintf(stderr, "--seeds must be >= 1 and --evaluations >= 2\n");
    return 2;
  }
  const RobotConfig robot = RobotConfig::paper();
  const tracking::TrackerConfig config = robot.trackerConfig();
  const auto scenarios = maps::loadScenarios(FOURWS_PROJECT_MAPS_DIR "/scenarios.yaml", FOURWS_SHARED_MAPS_DIR);
  std::printf("%-17s %4s %12s %12s %12s | %12s %12s %s\n", "scenario", "seed", "planner", "search", "charged", "before",
              "after", "(after: both starts?)");
  std::map<std::string, std::pair<double, double>> sums;
  for (const maps::Scenario& sc : scenarios) {
    if (!wanted.empty() && ("," + wanted + ",").find("," + sc.name + ",") == std::string::npos) continue;
    const maps::OccupancyGrid grid = maps::loadMap(sc.map_yaml);
    const planning::PathPlanner planner(grid, robot.footprint);
    for (int seed = 1; seed <= seeds; ++seed) {
      planning::PlanRequest rq;
      rq.start = sc.start;
      rq.goal = sc.goal;
      rq.seed = static_cast<std::uint32_t>(seed);
      rq.heading_time = 0.5;
      rq.geometry = robot.geometry;
      rq.limits = robot.limits;
      rq.flip_hysteresis = config.flip_hysteresis;
      rq.resteer_angle = config.resteer_angle;
      const planning::PlanResult r = planner.plan(rq);
      if (!r.solved() || r.planner_path.empty()) {
        std::printf("%-17s %4d no search profile: %s\n", sc.name.c_str(), seed, r.message.c_str());
        continue;
      }
      planning::HeadingProblem hp;
      for (const Pose2& q : r.path)
        if (hp.positions.empty() || (hp.positions.back() - Eigen::Vector2d(q.x, q.y)).norm() > 1e-9)
          hp.positions.emplace_back(q.x, q.y);
      hp.start_yaw = sc.start.yaw;
      hp.goal_yaw = sc.goal.yaw;
      hp.geometry = robot.geometry;
      hp.limits = robot.limits;
      hp.flip_hysteresis = config.flip_hysteresis;
      hp.resteer_angle = std::numeric_limits<double>::infinity();
      const planning::HeadingProfile plain = planning::chooseHeadings(hp, planner.planningChecker(), planner.motionStep());
      hp.resteer_angle = config.resteer_angle;
      const planning::HeadingProfile charged = planning::chooseHeadings(hp, planner.planningChecker(), planner.motionStep());
      const Timed tp = timed(r.planner_path, config), ts = plain.ok ? timed(plain.poses, config) : Timed{},
                  tc = charged.ok ? timed(charged.poses, config) : Timed{};
      RefineOptions ro;
      ro.seed = rq.seed;
      ro.step = planner.motionStep();
      ro.spacing = rq.interpolation_spacing;
      const auto refined = [&](const std::vector<Pose2>& from, int n) {
        ro.max_evaluations = n;
        return timed(refinePath(from, config, planner.planningChecker(), ro).path, config);
      };
      const Timed before = refined(ts.seconds <= tp.seconds ? plain.poses : r.planner_path, evaluations);
      const bool c_first = tc.seconds <= tp.seconds;
      const Timed& first = c_first ? tc : tp;
      const Timed& second = c_first ? tp : tc;
      const bool both = second.seconds <= 1.25 * first.seconds;
      Timed after;
      if (both) {
        const Timed a = refined(charged.poses, evaluations / 2), b = refined(r.planner_path, evaluations / 2);
        after = a.seconds <= b.seconds ? a : b;
      } else {
        after = refined(c_first ? charged.poses : r.planner_path, evaluations);
      }
      std::printf("%-17s %4d %s %s %s | %s %s %s\n", sc.name.c_str(), seed, cell(tp).c_str(), cell(ts).c_str(),
                  cell(tc).c_str(), cell(before).c_str(), cell(after).c_str(), both ? "both" : "one");
      sums[sc.name].first += before.seconds;
      sums[sc.name].second += after.seconds;
      std::fflush(stdout);
    }
  }
  std::printf("sums of the refined durations (s), before -> after:\n");
  for (const auto& [name, s] : sums) std::printf("  %-17s %8.2f -> %8.2f\n", name.c_str(), s.first, s.second);
  return 0;
}
