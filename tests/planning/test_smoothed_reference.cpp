// The timed reference through rounded corners (corner_smoothing.hpp): it steers through them
// without stopping, and never breaks a limit there. The limits are re-derived here from
// rigid-body kinematics (kinematics.md) on the sampled reference, sharing no formula with
// tracking::ReferenceTrajectory.
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <random>

#include <gtest/gtest.h>

#include "fourws/planning/corner_smoothing.hpp"
#include "fourws/planning/heading_profile.hpp"
#include "fourws/tracking/reference_trajectory.hpp"
#include "planning/planning_test_util.hpp"
#include "planning/reference_audit.hpp"

namespace fourws::planning {
namespace {

using Vec = Eigen::Vector2d;
using test::audit;
using test::expectWithinLimits;

maps::OccupancyGrid emptyMap(double size) {
  const int n = static_cast<int>(std::lround(size / 0.05));
  return maps::OccupancyGrid(n, n, 0.05, {0.0, 0.0}, std::vector<std::int8_t>(static_cast<std::size_t>(n * n), 0));
}

std::vector<Pose2> crab(const std::vector<Vec>& pts, double yaw) {
  std::vector<Pose2> out;
  for (const Vec& p : pts) out.push_back({p.x(), p.y(), yaw});
  return out;
}

// A 90 deg corner crabbed at a fixed heading: sharp, the wheels' angles jump by 90 deg and the
// robot stops to re-steer; rounded, it slows, steers through and is faster overall.
TEST(SmoothedReference, RoundedCornerIsDrivenWithoutStoppingWithinTheLimits) {
  const maps::OccupancyGrid g = emptyMap(12.0);
  const maps::FootprintChecker c(g, maps::Footprint::paperRobot());
  const std::vector<Vec> corner{{2.0, 2.0}, {6.0, 2.0}, {6.0, 6.0}};
  CornerSmoothingOptions sharp_options;
  sharp_options.max_radius = 0.5 * sharp_options.min_radius;
  const tracking::TrackerConfig cfg;
  const double yaw = 0.7;  // wheels at -0.7 and +0.87 rad before and after: no flip
  const auto sharp = tracking::ReferenceTrajectory::fromPath(crab(smoothCorners(corner, c, sharp_options), yaw), cfg);
  const auto round = tracking::ReferenceTrajectory::fromPath(crab(smoothCorners(corner, c), yaw), cfg);
  EXPECT_EQ(sharp.legs().size(), 2u);
  EXPECT_EQ(round.legs().size(), 1u);
  EXPECT_LT(round.duration(), sharp.duration());
  EXPECT_LT(round.length(), sharp.length());
  expectWithinLimits(audit(round, cfg), "rounded corner");
  expectWithinLimits(audit(sharp, cfg), "sharp corner");
}

// A taut corner round the corner of a block, crabbed at heading 0 (a held-heading path touches
// the block's configuration-space corner at its vertex): inside the corner there is room only
// for a small arc, and the reference slows far down for the wheels' 53 deg swing. With
// wide_radius the vertex moves outward so that a 0.5 m arc passes through it: every point is
// free at the held heading by the brute-force test, the path stays within 2 cm of the old
// vertex and is a little longer, and the reference is faster and within the limits.
TEST(SmoothedReference, TautCornerMovedOutwardTakesTheWideArc) {
  const int n = 240;  // 12 m x 12 m; the block: x in [5, 10], y in [0, 4]
  std::vector<std::int8_t> cells(static_cast<std::size_t>(n * n), 0);
  for (int j = 0; j < 80; ++j)
    for (int i = 100; i < 200; ++i) cells[static_cast<std::size_t>(j * n + i)] = 100;
  const maps::OccupancyGrid g(n, n, 0.05, {0.0, 0.0}, cells);
  const maps::Footprint fp = maps::Footprint::paperRobot();  // 0.375 x 0.40 m half extents
  // Checked grown by 2.5 cm at points 1 cm apart, so that the brute-force test of the motions
  // between the points (the real footprint) must pass where the smoothing's checks did.
  const maps::FootprintChecker c(g, fp.inflated(0.025));
  const Vec vertex(4.585, 4.425);  // 1.5 and 2.5 cm off the block's corner grown by the checked footprint, (4.60, 4.40)
  const std::vector<Vec> corner{{3.5, 1.0}, vertex, {9.0, 6.0}};
  CornerSmoothingOptions tight;
  tight.spacing = 0.01;
  tight.held_heading = 0.0;
  CornerSmoothingOptions wide = tight;
  wide.wide_radius = 0.5;
  const RoundedPath inside = roundCorners(corner, c, tight, {});
  const RoundedPath moved = roundCorners(corner, c, wide, {});
  ASSERT_EQ(inside.radius.size(), 3u);
  ASSERT_EQ(moved.radius.size(), 3u);
  EXPECT_LT(inside.radius[1], 0.25);
  EXPECT_NEAR(moved.radius[1], 0.5, 1e-12);
  const std::vector<Pose2> a = crab(inside.points, 0.0), b = crab(moved.points, 0.0);
  EXPECT_TRUE(test::posesFreeBruteForce(g, fp, a));
  EXPECT_TRUE(test::posesFreeBruteForce(g, fp, b));
  double nearest = 1e9;
  for (const Vec& p : moved.points) nearest = std::min(nearest, (p - vertex).norm());
  EXPECT_LT(nearest, 0.02);
  const tracking::TrackerConfig cfg;
  const auto slow = tracking::ReferenceTrajectory::fromPath(a, cfg);
  const auto fast = tracking::ReferenceTrajectory::fromPath(b, cfg);
  EXPECT_GT(fast.length(), slow.length());
  EXPECT_LT(fast.length(), slow.length() + 0.05);
  EXPECT_LT(fast.duration(), slow.duration() - 0.2) << slow.duration() << " s; radius " << inside.radius[1];
  expectWithinLimits(audit(fast, cfg), "taut corner moved outward");
}

// Seeded random polylines in an open field, rounded, with headings from the search: the
// reference never breaks a limit.
TEST(SmoothedReference, RandomRoundedPathsStayWithinTheLimits) {
  const maps::OccupancyGrid g = emptyMap(20.0);
  const maps::FootprintChecker c(g, maps::Footprint::paperRobot().inflated(0.025));
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  const tracking::TrackerConfig cfg;
  for (int trial = 0; trial < 6; ++trial) {
    std::vector<Vec> pts{{2.0, 2.0}};
    for (int k = 0; k < 3; ++k) pts.push_back({2.0 + 16.0 * U(rng), 2.0 + 16.0 * U(rng)});
    HeadingProblem p;
    p.positions = smoothCorners(pts, c);
    p.start_yaw = kPi * (2.0 * U(rng) - 1.0);
    p.goal_yaw = kPi * (2.0 * U(rng) - 1.0);
    const HeadingProfile h = chooseHeadings(p, c, 0.05);
    ASSERT_TRUE(h.ok) << h.message;
    const auto ref = tracking::ReferenceTrajectory::fromPath(h.poses, cfg);
    expectWithinLimits(audit(ref, cfg), "random rounded path");
  }
}

// The heading search charges a junction whose wheel directions jump by more than
// resteer_angle with the stop and re-steer the reference makes there (heading_profile.hpp).
// On the warehouse's positions (RRTConnect, deterministic for a seed) the search without the
// charge let the body's turning rate jump, and the reference stopped at each jump; with it,
// on the same positions, the profiles are free by brute force and arrive sooner with fewer
// re-steering stops over the seeds (measured when it was added: 12 -> 7 stops, 116.2 -> 97.2 s
// over seeds 1-3).
TEST(SmoothedReference, HeadingSearchChargesTheJumpsWhereTheReferenceStops) {
  const maps::OccupancyGrid grid = test::projectMap("warehouse");
  const PathPlanner planner(grid, maps::Footprint::paperRobot());
  const tracking::TrackerConfig config;
  double seconds_before = 0.0, seconds_after = 0.0;
  std::size_t stops_before = 0, stops_after = 0;
  for (std::uint32_t seed : {1u, 2u, 3u}) {
    PlanRequest rq;
    rq.start = {4.0, 3.35, 0.0};
    rq.goal = {20.0, 10.95, kPi};
    rq.planner = PlannerType::RRTConnect;  // stopped by its solution, not by time
    rq.seed = seed;
    rq.time_budget = 5.0;
    rq.heading_time = 2.0;
    const PlanResult r = planner.plan(rq);
    ASSERT_TRUE(r.solved()) << r.message;
    HeadingProblem hp;
    for (const Pose2& q : r.path)
      if (hp.positions.empty() || (hp.positions.back() - Vec(q.x, q.y)).norm() > 1e-9) hp.positions.emplace_back(q.x, q.y);
    hp.start_yaw = rq.start.yaw;
    hp.goal_yaw = rq.goal.yaw;
    for (const bool charged : {false, true}) {
      hp.resteer_angle = charged ? config.resteer_angle : std::numeric_limits<double>::infinity();
      const HeadingProfile prof = chooseHeadings(hp, planner.planningChecker(), planner.motionStep());
      ASSERT_TRUE(prof.ok) << prof.message;
      EXPECT_TRUE(test::posesFreeBruteForce(grid, planner.checker().footprint(), prof.poses)) << seed;
      const auto ref = tracking::ReferenceTrajectory::fromPath(prof.poses, config);
      (charged ? seconds_after : seconds_before) += ref.duration();
      (charged ? stops_after : stops_before) += ref.legs().size() - 1;
    }
  }
  EXPECT_LT(stops_after, stops_before);
  EXPECT_LT(seconds_after, seconds_before);
  // Bad input: a re-steer angle that is not positive names the field.
  HeadingProblem bad;
  bad.positions = {{4.0, 3.35}, {4.05, 3.35}};
  bad.resteer_angle = 0.0;
  try {
    chooseHeadings(bad, planner.planningChecker(), planner.motionStep());
    ADD_FAILURE() << "resteer_angle 0 accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("resteer_angle"), std::string::npos) << e.what();
  }
  bad.resteer_angle = NAN;
  EXPECT_THROW(chooseHeadings(bad, planner.planningChecker(), planner.motionStep()), std::invalid_argument);
  std::printf("[ measured ] stops %zu -> %zu, reference %.2f -> %.2f s over seeds 1-3\n", stops_before, stops_after,
              seconds_before, seconds_after);
}

}  // namespace
}  // namespace fourws::planning
