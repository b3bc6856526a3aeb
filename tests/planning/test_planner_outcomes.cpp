// Outcomes are values: invalid start/goal, no path within the budget, bad requests; OMPL silent.
#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "test_support/time_scale.hpp"
#include "planning_test_util.hpp"

namespace fourws::planning {
namespace {

using test::boxMap;
using test::projectMap;

PlanRequest request(Pose2 s, Pose2 g) {
  PlanRequest rq;
  rq.start = s;
  rq.goal = g;
  rq.time_budget = 0.3 * testTimeScale();
  return rq;
}

TEST(PlannerOutcomes, InvalidStartAndGoalSayWhy) {
  const PathPlanner p(boxMap(), maps::Footprint::paperRobot());
  const Pose2 ok{2.0, 2.0, 0.0};
  struct Case {
    Pose2 start, goal;
    PlanStatus status;
    const char* says;
  } cases[] = {
      {{-1.0, 2.0, 0.0}, ok, PlanStatus::InvalidStart, "off the map"},
      {{0.2, 2.0, 0.0}, ok, PlanStatus::InvalidStart, "map edge"},
      {{5.6, 7.0, 0.0}, ok, PlanStatus::InvalidStart, "occupied"},
      {{7.0, 5.5 - 0.4 - 0.01, 0.0}, ok, PlanStatus::InvalidStart, "motion-check inflation"},
      {ok, {20.0, 2.0, 0.0}, PlanStatus::InvalidGoal, "off the map"},
      {ok, {5.55, 2.0, 1.0}, PlanStatus::Exact, ""},  // sanity: a free goal works
      {ok, {8.4, 7.0, 0.0}, PlanStatus::InvalidGoal, "occupied"},
  };
  for (const Case& c : cases) {
    const PlanResult r = p.plan(request(c.start, c.goal));
    EXPECT_EQ(r.status, c.status) << r.message;
    EXPECT_NE(r.message.find(c.says), std::string::npos) << r.message;
    if (c.status != PlanStatus::Exact) {
      EXPECT_TRUE(r.path.empty());
    }
  }
}

TEST(PlannerOutcomes, EnclosedGoalGivesNoPathWithinTheBudget) {
  const PathPlanner p(boxMap(), maps::Footprint::paperRobot());
  for (PlannerType t : allPlannerTypes()) {
    PlanRequest rq = request({2.0, 2.0, 0.0}, {7.0, 7.0, 0.0});
    rq.planner = t;
    rq.time_budget = 0.2;  // not scaled: there is no path, and the message names the budget
    const PlanResult r = p.plan(rq);
    EXPECT_TRUE(r.status == PlanStatus::NoPath || r.status == PlanStatus::Approximate)
        << toString(t) << ": " << toString(r.status) << " " << r.message;
    if (r.status == PlanStatus::Approximate) {
      EXPECT_GT(r.goal_distance, 0.0);
      EXPECT_NE(r.message.find("from the goal"), std::string::npos);
    } else {
      EXPECT_NE(r.message.find("within 0.2 s"), std::string::npos) << r.message;
    }
    EXPECT_FALSE(r.solved());
  }
}

TEST(PlannerOutcomes, MalformedRequestsThrowNamingTheField) {
  const PathPlanner p(boxMap(), maps::Footprint::paperRobot());
  const auto msg = [&](PlanRequest rq) {
    try {
      (void)p.plan(rq);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const PlanRequest base = request({2.0, 2.0, 0.0}, {3.0, 3.0, 0.0});
  PlanRequest r = base;
  r.time_budget = 0.0;
  EXPECT_NE(msg(r).find("time_budget"), std::string::npos);
  r = base;
  r.time_budget = std::numeric_limits<double>::infinity();
  EXPECT_NE(msg(r).find("time_budget"), std::string::npos);
  r = base;
  r.seed = 0;
  EXPECT_NE(msg(r).find("seed"), std::string::npos);
  r = base;
  r.motion = MotionModel::ReedsShepp;
  EXPECT_NE(msg(r).find("min_turning_radius"), std::string::npos);
  r = base;
  r.goal.yaw = std::nan("");
  EXPECT_NE(msg(r).find("goal"), std::string::npos);
  r = base;
  r.interpolation_spacing = 0.0;
  EXPECT_NE(msg(r).find("interpolation_spacing"), std::string::npos);
  r = base;
  r.range = -1.0;
  EXPECT_NE(msg(r).find("range"), std::string::npos);
  r = base;
  r.clearance_weight = -1.0;
  EXPECT_NE(msg(r).find("clearance_weight"), std::string::npos);
  for (double bad : {-0.1, 1.0, 2.0, std::nan("")}) {  // the budget is 1 s
    r = base;
    r.time_budget = 1.0;
    r.heading_time = bad;
    EXPECT_NE(msg(r).find("heading_time"), std::string::npos) << bad;
  }
  for (double bad : {-0.1, std::nan(""), std::numeric_limits<double>::infinity()}) {
    r = base;
    r.flip_hysteresis = bad;
    EXPECT_NE(msg(r).find("flip_hysteresis"), std::string::npos) << bad;
  }
  for (double bad : {0.0, -1.0, std::nan("")}) {
    r = base;
    r.resteer_angle = bad;
    EXPECT_NE(msg(r).find("resteer_angle"), std::string::npos) << bad;
  }
  r = base;
  r.work = PlanWork{0, 10};
  EXPECT_NE(msg(r).find("work.planner_polls"), std::string::npos);
  r.work = PlanWork{10, -1};
  EXPECT_NE(msg(r).find("work.refine_evaluations"), std::string::npos);
}

TEST(PlannerOutcomes, OmplPrintsNothing) {
  const PathPlanner p(boxMap(), maps::Footprint::paperRobot());
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  for (PlannerType t : allPlannerTypes()) {
    PlanRequest rq = request({2.0, 2.0, 0.0}, {4.0, 8.0, 1.0});
    rq.planner = t;
    rq.time_budget = 0.05 * testTimeScale();
    rq.seed = 5;  // reseeding makes OMPL 1.5.2 log an error, which must not show
    (void)p.plan(rq);
  }
  EXPECT_EQ(::testing::internal::GetCapturedStdout(), "");
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
}

}  // namespace
}  // namespace fourws::planning
