// The timed reference through rounded corners (corner_smoothing.hpp): it steers through them
// without stopping, and never breaks a limit there. The limits are re-derived here from
// rigid-body kinematics (kinematics.md) on the sampled reference, sharing no formula with
// tracking::ReferenceTrajectory.
#include <cmath>
#include <map>
#include <random>

#include <gtest/gtest.h>

#include "fourws/planning/corner_smoothing.hpp"
#include "fourws/planning/heading_profile.hpp"
#include "fourws/tracking/reference_trajectory.hpp"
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

}  // namespace
}  // namespace fourws::planning
