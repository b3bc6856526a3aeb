// Planning on the project's maps: every planner by name, independent re-validation of the
// output, the inscribed-disk lower bound, determinism, Reeds-Shepp versus crabbing.
#include <atomic>
#include <cmath>
#include <filesystem>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "test_support/time_scale.hpp"
#include "fourws/maps/path_lower_bound.hpp"
#include "fourws/maps/scenarios.hpp"
#include "planning_test_util.hpp"

namespace fourws::planning {
namespace {

using test::pathIsFree;
using test::projectMap;

class EveryPlanner : public ::testing::TestWithParam<PlannerType> {};

// The warehouse demo problem: from one aisle to the next, turned round (goal yaw pi).
PlanRequest warehouseProblem() {
  PlanRequest rq;
  rq.start = {4.0, 3.35, 0.0};
  rq.goal = {20.0, 10.95, kPi};
  return rq;
}

// Start and goal headings differ by 2.5 rad: OMPL 1.5.2's BIT* failed such SE(2) goals with
// direct informed sampling (see ompl_setup.cpp); every planner must solve it.
TEST_P(EveryPlanner, SolvesTheYardWithANonzeroGoalYaw) {
  const maps::OccupancyGrid grid = projectMap("yard");
  const PathPlanner planner(grid, maps::Footprint::paperRobot());
  PlanRequest rq;
  rq.start = {1.5, 1.5, 0.0};
  rq.goal = {18.5, 18.5, 2.5};
  rq.planner = GetParam();
  rq.time_budget = 5.0 * testTimeScale();
  rq.stop_at_first_solution = true;
  const PlanResult r = planner.plan(rq);
  ASSERT_EQ(r.status, PlanStatus::Exact) << r.message;
  EXPECT_EQ(r.planner, toString(GetParam()));
  EXPECT_TRUE(std::isfinite(r.first_solution_time));
  EXPECT_LE(r.first_solution_time, r.solve_time + 1e-9);
  EXPECT_TRUE(pathIsFree(planner.checker(), r, rq.start, rq.goal, rq.interpolation_spacing));
  EXPECT_GT(r.min_clearance, 0.0);
  const maps::PathLowerBound lb = maps::pathLowerBound(planner.checker(), {1.5, 1.5}, {18.5, 18.5});
  ASSERT_TRUE(lb.connected);
  EXPECT_LE(lb.length, r.length * (1.0 + 1e-12));
}

TEST_P(EveryPlanner, UsesTheBudgetAndImprovesOnTheOpenField) {
  const maps::OccupancyGrid grid = projectMap("open_field");
  const PathPlanner planner(grid, maps::Footprint::paperRobot());
  PlanRequest rq;
  rq.start = {1.5, 1.5, 0.0};
  rq.goal = {18.5, 13.5, -2.0};
  rq.planner = GetParam();
  rq.time_budget = 0.2 * testTimeScale();
  const PlanResult r = planner.plan(rq);
  ASSERT_EQ(r.status, PlanStatus::Exact) << r.message;
  EXPECT_TRUE(pathIsFree(planner.checker(), r, rq.start, rq.goal, rq.interpolation_spacing));
  // Nothing in the way: the simplified path is the straight line.
  EXPECT_NEAR(r.length, std::hypot(17.0, 12.0), 0.05 * std::hypot(17.0, 12.0));
}

INSTANTIATE_TEST_SUITE_P(Planners, EveryPlanner, ::testing::ValuesIn(allPlannerTypes()),
                         [](const ::testing::TestParamInfo<PlannerType>& i) { return toString(i.param); });

// Plans every scenario of maps/scenarios.yaml (the shared Nav2 maps when present) with seed 3
// and checks what every planner must give: an exact path, collision-free by the independent
// check, not shorter than the inscribed-disk lower bound. Returns each scenario with its
// length / bound.
std::vector<std::pair<maps::Scenario, double>> planEveryScenario(PlannerType type, double budget) {
  const auto scenarios = maps::loadScenarios(std::filesystem::path(FOURWS_PROJECT_MAPS_DIR) / "scenarios.yaml",
                                             FOURWS_SHARED_MAPS_DIR);
  std::vector<std::pair<maps::Scenario, double>> out;
  for (const maps::Scenario& s : scenarios) {
    if (s.shared && !std::filesystem::exists(s.map_yaml)) continue;
    const PathPlanner planner(maps::loadMap(s.map_yaml), maps::Footprint::paperRobot());
    PlanRequest rq;
    rq.start = s.start;
    rq.goal = s.goal;
    rq.planner = type;
    rq.time_budget = budget;
    rq.seed = 3;
    const PlanResult r = planner.plan(rq);
    EXPECT_EQ(r.status, PlanStatus::Exact) << s.name << ": " << r.message;
    if (!r.solved()) continue;
    EXPECT_TRUE(std::isfinite(r.first_solution_time)) << s.name;
    EXPECT_TRUE(pathIsFree(planner.checker(), r, s.start, s.goal, rq.interpolation_spacing)) << s.name;
    const maps::PathLowerBound lb = maps::pathLowerBound(planner.checker(), {s.start.x, s.start.y}, {s.goal.x, s.goal.y});
    EXPECT_TRUE(lb.connected) << s.name;
    EXPECT_LE(lb.length, r.length * (1.0 + 1e-12)) << s.name;
    out.emplace_back(s, r.length / lb.length);
  }
  return out;
}

// The default planner with a 1 s budget: within 1.10x of the lower bound. Two exceptions
// (docs/planning.md): the maze, where no planner reached 1.10 (BIT* 1.155 and
// RRTConnectRestarts 1.18 after 20 s), held to 1.25; the doorway, 1.06-1.11 from run to run
// (this seed: 1.063 and 1.091 at 0.3 s and 1 s), held to 1.15 so the test does not turn on timing.
TEST(PathPlanner, DefaultPlannerIsNearShortestOnEveryScenario) {
  const auto planned = planEveryScenario(PlanRequest{}.planner, 1.0 * testTimeScale());
  EXPECT_GE(planned.size(), 5u);
  for (const auto& [s, ratio] : planned) {
    const double limit = s.map == "maze" ? 1.25 : s.map == "doorway" ? 1.15 : 1.10;
    EXPECT_LE(ratio, limit) << s.name;
  }
}

// RRTConnect (first solution, then simplification) on every scenario.
TEST(PathPlanner, RRTConnectPathsAreFreeOnEveryScenario) {
  EXPECT_GE(planEveryScenario(PlannerType::RRTConnect, 5.0 * testTimeScale()).size(), 5u);
}

// Yaw pi is inside the project's (-pi, pi] but outside OMPL's SO(2) interval [-pi, pi): a goal
// turned exactly round (or started so) must still be planned, and end at that heading.
TEST(PathPlanner, GoalAndStartAtYawPiArePlanned) {
  const maps::OccupancyGrid grid = projectMap("warehouse");
  const PathPlanner planner(grid, maps::Footprint::paperRobot());
  PlanRequest rq = warehouseProblem();
  const PlanResult a = planner.plan(rq);
  ASSERT_TRUE(a.solved()) << a.message;
  EXPECT_TRUE(pathIsFree(planner.checker(), a, rq.start, rq.goal, rq.interpolation_spacing));
  std::swap(rq.start, rq.goal);
  const PlanResult b = planner.plan(rq);
  ASSERT_TRUE(b.solved()) << b.message;
  EXPECT_TRUE(pathIsFree(planner.checker(), b, rq.start, rq.goal, rq.interpolation_spacing));
}

TEST(PathPlanner, SameSeedSamePath) {
  const maps::OccupancyGrid grid = projectMap("yard");
  const PathPlanner planner(grid, maps::Footprint::paperRobot());
  PlanRequest rq;
  rq.start = {1.5, 1.5, 0.7};
  rq.goal = {18.5, 18.5, -1.0};
  rq.planner = PlannerType::RRTConnect;  // stopped by its solution, not by time
  rq.seed = 7;
  const PlanResult a = planner.plan(rq), b = planner.plan(rq);
  rq.seed = 8;
  const PlanResult c = planner.plan(rq);
  ASSERT_TRUE(a.solved() && b.solved() && c.solved());
  ASSERT_EQ(a.path.size(), b.path.size());
  for (std::size_t i = 0; i < a.path.size(); ++i) {
    EXPECT_EQ(a.path[i].x, b.path[i].x);
    EXPECT_EQ(a.path[i].y, b.path[i].y);
    EXPECT_EQ(a.path[i].yaw, b.path[i].yaw);
  }
  bool differs = a.path.size() != c.path.size();
  for (std::size_t i = 0; !differs && i < a.path.size(); ++i) differs = a.path[i].x != c.path[i].x;
  EXPECT_TRUE(differs) << "seed has no effect";
}

// With counted work the default planner (RRTConnect restarted, otherwise stopped by the clock)
// gives the same path for a seed however busy the machine is; the budget is only the guard,
// and a result the guard cut is not called repeatable.
TEST(PathPlanner, CountedWorkIsRepeatableAndTheGuardSaysWhenItCut) {
  const maps::OccupancyGrid grid = projectMap("warehouse");
  const PathPlanner planner(grid, maps::Footprint::paperRobot());
  PlanRequest rq = warehouseProblem();
  rq.time_budget = 30.0;
  rq.work = PlanWork{20000, 0};
  const PlanResult a = planner.plan(rq);
  PlanResult b;
  {
    // Two busy threads while the second plan runs: the clock has no say in it.
    std::atomic<bool> stop{false};
    std::vector<std::thread> busy;
    for (int k = 0; k < 2; ++k)
      busy.emplace_back([&stop] {
        volatile double x = 0.0;
        while (!stop.load()) x = x + 1.0;
      });
    b = planner.plan(rq);
    stop = true;
    for (std::thread& t : busy) t.join();
  }
  ASSERT_TRUE(a.solved() && b.solved()) << a.message;
  EXPECT_TRUE(a.repeatable && b.repeatable);
  // The polls that said stop count too (the planner and its caller may each ask once).
  EXPECT_GE(a.planner_polls, rq.work->planner_polls + 1);
  EXPECT_LE(a.planner_polls, rq.work->planner_polls + 3);
  EXPECT_EQ(a.planner_polls, b.planner_polls);
  ASSERT_EQ(a.path.size(), b.path.size());
  for (std::size_t i = 0; i < a.path.size(); ++i) {
    EXPECT_EQ(a.path[i].x, b.path[i].x) << i;
    EXPECT_EQ(a.path[i].y, b.path[i].y) << i;
    EXPECT_EQ(a.path[i].yaw, b.path[i].yaw) << i;
  }
  // More work than the guard lets it do: a path, but not a repeatable one.
  rq.work = PlanWork{1'000'000'000'000L, 0};
  rq.time_budget = 0.3;
  const PlanResult cut = planner.plan(rq);
  EXPECT_TRUE(cut.solved()) << cut.message;
  EXPECT_FALSE(cut.repeatable);
  EXPECT_LT(cut.planner_polls, rq.work->planner_polls);
  // Too little work for a path: no path, and the message names the count.
  rq.work = PlanWork{1, 0};
  rq.time_budget = 5.0;
  const PlanResult none = planner.plan(rq);
  EXPECT_EQ(none.status, PlanStatus::NoPath);
  EXPECT_NE(none.message.find("work.planner_polls"), std::string::npos) << none.message;
  // PRM* grows its roadmap in a thread of its own: counted, but not repeatable.
  rq.planner = PlannerType::PRMstar;
  rq.work = PlanWork{5000, 0};
  EXPECT_FALSE(planner.plan(rq).repeatable);
  rq.planner = PlannerType::RRTConnectRestarts;
  // Without counted work nothing is called repeatable.
  rq.work.reset();
  rq.time_budget = 0.5;
  EXPECT_FALSE(planner.plan(rq).repeatable);
}

TEST(PathPlanner, DoorwayNeedsCrabbing) {
  const maps::OccupancyGrid grid = projectMap("doorway");
  const PathPlanner planner(grid, maps::Footprint::paperRobot());
  PlanRequest rq;
  rq.start = {2.0, 1.5, 0.0};
  rq.goal = {12.0, 8.0, 0.0};
  rq.time_budget = 10.0 * testTimeScale();
  const PlanResult crab = planner.plan(rq);
  ASSERT_EQ(crab.status, PlanStatus::Exact) << crab.message;
  EXPECT_TRUE(pathIsFree(planner.checker(), crab, rq.start, rq.goal, rq.interpolation_spacing));
  // Between the rooms (corridors and door, x in [4, 10], y in [3.0, 5.3]) the robot turns
  // neither way, yet it travels along x and then along y: somewhere it moves sideways (crabs).
  bool crabbed = false;
  for (std::size_t i = 1; i < crab.path.size(); ++i) {
    const Pose2& p = crab.path[i];
    const double dx = p.x - crab.path[i - 1].x, dy = p.y - crab.path[i - 1].y;
    if (p.x > 4.0 && p.x < 10.0 && p.y > 3.0 && p.y < 5.3 && std::hypot(dx, dy) > 1e-4) {
      const double lateral = std::abs(-std::sin(p.yaw) * dx + std::cos(p.yaw) * dy) / std::hypot(dx, dy);
      crabbed = crabbed || lateral > 0.9;
    }
  }
  EXPECT_TRUE(crabbed);
  // No claim about a car (Reeds-Shepp, 0.8 m radius): it gets through by manoeuvring, only
  // later (RRTConnect's first solution took 7.1 s, measured; see maps/README.md), so whether
  // it succeeds within a budget depends on the machine's speed.
}

TEST(PathPlanner, ReedsSheppPathsDriveAlongTheHeading) {
  const maps::OccupancyGrid grid = projectMap("open_field");
  const PathPlanner planner(grid, maps::Footprint::paperRobot());
  PlanRequest rq;
  rq.start = {3.0, 3.0, 0.0};
  rq.goal = {10.0, 9.0, 3.0};
  rq.motion = MotionModel::ReedsShepp;
  rq.min_turning_radius = 1.2;
  rq.time_budget = 0.5 * testTimeScale();
  const PlanResult r = planner.plan(rq);
  ASSERT_EQ(r.status, PlanStatus::Exact) << r.message;
  EXPECT_TRUE(pathIsFree(planner.checker(), r, rq.start, rq.goal, rq.interpolation_spacing));
  for (std::size_t i = 1; i < r.path.size(); ++i) {
    const Pose2& a = r.path[i - 1];
    const Pose2& b = r.path[i];
    const double dx = b.x - a.x, dy = b.y - a.y, d = std::hypot(dx, dy);
    if (d < 1e-6) continue;
    const double mid = a.yaw + 0.5 * angleDiff(b.yaw, a.yaw);
    // Along an arc the chord points along the mid heading; 1 mm allows a step across a junction
    // or a cusp of two Reeds-Shepp segments (a crab step would move ~d sideways).
    EXPECT_LT(std::abs(-std::sin(mid) * dx + std::cos(mid) * dy), 0.02 * rq.interpolation_spacing) << "sideways at " << i;
    // Each step is at most `spacing` of arc, turning at most spacing / rho.
    EXPECT_LE(std::abs(angleDiff(b.yaw, a.yaw)), rq.interpolation_spacing / rq.min_turning_radius + 1e-9);
  }
}

TEST(PathPlanner, ClearanceObjectiveAndRawPaths) {
  const maps::OccupancyGrid grid = projectMap("yard");
  const PathPlanner planner(grid, maps::Footprint::paperRobot());
  PlanRequest rq;
  rq.start = {1.5, 1.5, 0.0};
  rq.goal = {18.5, 18.5, 0.0};
  rq.planner = PlannerType::RRTstar;
  rq.clearance_weight = 1.0;
  rq.time_budget = 1.0 * testTimeScale();
  const PlanResult r = planner.plan(rq);
  ASSERT_EQ(r.status, PlanStatus::Exact) << r.message;
  EXPECT_TRUE(pathIsFree(planner.checker(), r, rq.start, rq.goal, rq.interpolation_spacing));
  rq.planner = PlannerType::RRTConnect;
  rq.clearance_weight = 0.0;
  rq.simplify = false;
  rq.interpolation_spacing = 0.2;
  const PlanResult raw = planner.plan(rq);
  ASSERT_EQ(raw.status, PlanStatus::Exact) << raw.message;
  EXPECT_FALSE(raw.simplified);
  EXPECT_TRUE(pathIsFree(planner.checker(), raw, rq.start, rq.goal, 0.2));
}

}  // namespace
}  // namespace fourws::planning
