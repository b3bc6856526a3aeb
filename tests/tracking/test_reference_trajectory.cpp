#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "fourws/angles.hpp"
#include "fourws/tracking/reference_trajectory.hpp"
#include "fourws/eval/suite_paths.hpp"
#include "chart.hpp"  // src/tracking (internal)

#include "band_flip_path.hpp"

#include "test_support/invalid_message.hpp"

using namespace fourws;
using namespace fourws::tracking;
using namespace fourws::eval;

namespace {

std::vector<Pose2> line(double length, double heading, double travel, int n) {
  std::vector<Pose2> p;
  for (int k = 0; k <= n; ++k) {
    const double s = length * k / n;
    p.push_back({s * std::cos(travel), s * std::sin(travel), heading});
  }
  return p;
}

// A robot whose steering range is narrower than the constrained algorithm's.
TrackerConfig narrowRange(double half) {
  TrackerConfig c;
  c.limits.steer_min = -half;
  c.limits.steer_max = half;
  return c;
}

// How far `a` lies outside [lo, hi].
double outside(double a, double lo, double hi) { return std::max({lo - a, a - hi, 0.0}); }

// Checks every leg and segment of `ref` against the range [lo, hi] of `c`: the legs' start
// angles lie inside it, and wherever one of a wheel's two branches fits inside the range the
// leg's branch is within flip_hysteresis of it (the reference flipped where needed).
void expectAnglesWithinRange(const ReferenceTrajectory& ref, const TrackerConfig& c) {
  const double lo = c.limits.commandMin(), hi = c.limits.commandMax();
  for (const ReferenceLeg& leg : ref.legs())
    for (double d : leg.start_delta) {
      EXPECT_GE(d, lo);
      EXPECT_LE(d, hi);
    }
  for (int j = 0; j < ref.segmentCount(); ++j) {
    const ReferenceLeg& leg = ref.legs()[static_cast<std::size_t>(ref.segmentLeg(j))];
    for (int i = 0; i < kWheels; ++i) {
      const Eigen::Vector2d v = detail::chartWheelVelocity(ref.geometry(), i, ref.segmentChart(j));
      if (v.norm() < 1e-6) continue;  // (near) singular: holds its angle
      const double b = leg.branch[static_cast<std::size_t>(i)];
      const double a = std::atan2(b * v.y(), b * v.x());
      const double a_flip = std::atan2(-b * v.y(), -b * v.x());
      if (outside(a_flip, lo, hi) == 0.0) {
        EXPECT_LE(outside(a, lo, hi), c.flip_hysteresis + 1e-9)
            << "segment " << j << " wheel " << i + 1 << " angle " << a;
      }
    }
  }
}

}  // namespace

// Crabbing with the travel direction turning from 0 to 180 degrees, heading fixed: the wheels
// point along the travel. With the range [-1.2, 1.2] rad they follow it on the forward branch
// up to 1.2 rad, cannot follow between 1.2 and pi - 1.2 (clamped at the edge), then flip to
// the backward branch; with [-pi/2, pi/2] the flip is at 90 degrees.
TEST(ReferenceTrajectory, NarrowSteeringRangeFlipsToStayInside) {
  std::vector<Pose2> p{{0, 0, 0}};
  for (int k = 1; k <= 360; ++k) {
    const double a = kPi * k / 360.0;
    p.push_back({p.back().x + 0.01 * std::cos(a), p.back().y + 0.01 * std::sin(a), 0.0});
  }
  const TrackerConfig narrow = narrowRange(1.2);
  const auto ref = ReferenceTrajectory::fromPath(p, narrow);
  expectAnglesWithinRange(ref, narrow);
  ASSERT_GE(ref.legs().size(), 2u);
  const ReferenceLeg& first = ref.legs().front();
  const ReferenceLeg& last = ref.legs().back();
  for (std::size_t i = 0; i < kWheels; ++i) {
    EXPECT_EQ(first.branch[i], 1.0);
    EXPECT_EQ(last.branch[i], -1.0);
  }
  // The flip: where the travel passes pi - 1.2 + hysteresis (the backward branch reaches the
  // range), i.e. no later than travel 1.94 + 0.05 rad.
  const int flip_segment = last.first_segment;
  const double travel_at_flip = kPi * (flip_segment + 1) / 360.0;
  EXPECT_GT(travel_at_flip, 1.2 + narrow.flip_hysteresis);
  EXPECT_LT(travel_at_flip, kPi - 1.2 + narrow.flip_hysteresis + 0.02);

  const TrackerConfig wide;
  const auto ref_wide = ReferenceTrajectory::fromPath(p, wide);
  expectAnglesWithinRange(ref_wide, wide);
  ASSERT_EQ(ref_wide.legs().size(), 2u);
  const double travel_wide = kPi * (ref_wide.legs().back().first_segment + 1) / 360.0;
  EXPECT_NEAR(travel_wide, 0.5 * kPi + wide.flip_hysteresis, 0.02);
}

// Property over the analytic suite (seeded random paths included): every reference on the
// narrow robot keeps its legs' angles inside the range and flips where a branch fits.
TEST(ReferenceTrajectory, NarrowSteeringRangeOnTheSuite) {
  for (double half : {1.2, 0.8}) {
    const TrackerConfig c = narrowRange(half);
    for (const auto& path : eval::analyticSuite(7, 3)) {
      SCOPED_TRACE(path.name + " half range " + std::to_string(half));
      const auto ref = ReferenceTrajectory::fromPath(path.poses, c);
      expectAnglesWithinRange(ref, c);
    }
  }
}

// The robot's wheels start where its mechanical range allows, not beyond.
TEST(ReferenceTrajectory, StartAnglesOutsideTheRangeAreRejected) {
  const TrackerConfig c = narrowRange(1.2);
  const auto q = line(1.0, 0.0, 0.0, 3);
  EXPECT_NO_THROW(ReferenceTrajectory::fromPath(q, c, {1.2, -1.2, 0.0, 0.0}));
  EXPECT_EQ(invalidMessage([&] { ReferenceTrajectory::fromPath(q, c, {0.0, 0.0, 1.3, 0.0}); })
                .rfind("start_delta = 1.3", 0),
            0u);
}

TEST(ReferenceTrajectory, StraightLineIsTheTrapezoid) {
  const TrackerConfig c;
  const auto ref = ReferenceTrajectory::fromPath(line(3.0, 0.0, 0.0, 300), c);
  // Every wheel moves at the body speed: v = margin v_max, a = margin a_max.
  const double v = c.reference_margin * c.limits.v_max;
  const double a = c.reference_margin * c.limits.drive_accel_max;
  EXPECT_NEAR(ref.duration(), 3.0 / v + v / a, 1e-9);
  ASSERT_EQ(ref.legs().size(), 1u);
  EXPECT_DOUBLE_EQ(ref.legs()[0].t_begin, 0.0);  // wheels already straight: no dwell
  EXPECT_NEAR(ref.sample(0.5 * ref.duration()).pose.x, 1.5, 1e-9);
  EXPECT_NEAR(ref.sample(ref.duration()).pose.x, 3.0, 1e-12);
  EXPECT_NEAR(ref.sample(1e3).pose.x, 3.0, 1e-12);
  EXPECT_TRUE(ref.sample(1e3).stationary);
}

TEST(ReferenceTrajectory, SamplesAreContinuousAndWithinTheLimits) {
  const TrackerConfig c;
  const double mug = c.limits.mu * c.limits.g;
  for (const SuitePath& sp : analyticSuite(3, 2)) {
    const auto ref = ReferenceTrajectory::fromPath(sp.poses, c);
    EXPECT_NEAR(ref.sample(0.0).pose.x, sp.poses.front().x, 1e-9) << sp.name;
    EXPECT_NEAR(ref.sample(ref.duration()).pose.x, sp.poses.back().x, 1e-9) << sp.name;
    EXPECT_NEAR(ref.sample(ref.duration()).pose.y, sp.poses.back().y, 1e-9) << sp.name;
    Pose2 prev = ref.sample(0.0).pose;
    const double h = 1e-3;
    for (double t = h; t <= ref.duration(); t += h) {
      const ReferenceSample s = ref.sample(t);
      // Continuity: no jumps larger than what v_max allows in h.
      EXPECT_LE(std::hypot(s.pose.x - prev.x, s.pose.y - prev.y), c.limits.v_max * h * 1.0001)
          << sp.name << " t " << t;
      prev = s.pose;
      for (int i = 0; i < kWheels; ++i) {
        const Eigen::Vector2d w =
            detail::chartWheelVelocity(c.geometry, i, detail::twistToChart(c.geometry, s.twist));
        EXPECT_LE(w.norm(), c.reference_margin * c.limits.v_max * (1 + 1e-9)) << sp.name;
        EXPECT_LE(w.norm() * std::abs(s.twist.omega), mug * (1 + 1e-9)) << sp.name;
      }
    }
  }
}

TEST(ReferenceTrajectory, PointTurnThenGoStopsToResteer) {
  const TrackerConfig c;
  std::vector<Pose2> p;
  for (int k = 0; k <= 90; ++k) p.push_back({0.0, 0.0, degToRad(k)});
  for (int k = 1; k <= 100; ++k) p.push_back({0.0, 0.01 * k, 0.5 * kPi});
  const auto ref = ReferenceTrajectory::fromPath(p, c);
  ASSERT_EQ(ref.legs().size(), 2u);
  // Leg 0: point turn; wheels 1 and 3 (left, velocity backwards) drive backwards.
  const ReferenceLeg& turn = ref.legs()[0];
  EXPECT_EQ(turn.branch[0], -1.0);
  EXPECT_EQ(turn.branch[1], 1.0);
  EXPECT_EQ(turn.branch[2], -1.0);
  EXPECT_EQ(turn.branch[3], 1.0);
  EXPECT_NEAR(std::abs(turn.start_delta[0]), 0.5 * kPi - c.geometry.gamma0(), 1e-9);
  EXPECT_GT(turn.t_begin, 0.0);  // the start dwell turns the wheels from 0
  const ReferenceLeg& go = ref.legs()[1];
  for (int i = 0; i < kWheels; ++i) {
    EXPECT_EQ(go.branch[static_cast<std::size_t>(i)], 1.0);
    EXPECT_NEAR(go.start_delta[static_cast<std::size_t>(i)], 0.0, 1e-9);
  }
  EXPECT_GT(go.t_begin, go.t_dwell);  // a dwell to turn the wheels back
  EXPECT_TRUE(ref.sample(0.5 * (go.t_dwell + go.t_begin)).stationary);
}

TEST(ReferenceTrajectory, SidewaysCrabDoesNotChatter) {
  // Heading 0, travel exactly +y, with 1e-7 m zig-zag: the wheels sit at the range's edge and
  // the branch hysteresis keeps one leg.
  const TrackerConfig c;
  std::vector<Pose2> p;
  for (int k = 0; k <= 200; ++k) p.push_back({(k % 2 ? 1e-7 : -1e-7), 0.01 * k, 0.0});
  const auto ref = ReferenceTrajectory::fromPath(p, c);
  EXPECT_EQ(ref.legs().size(), 1u);
}

TEST(ReferenceTrajectory, CrabPastSidewaysIsAFlip) {
  // Travel direction turning from 60 to 120 degrees with the heading fixed: every wheel must
  // pass +90 degrees, which the constrained range allows only through a flip.
  const TrackerConfig c;
  std::vector<Pose2> p{{0, 0, 0}};
  for (int k = 1; k <= 300; ++k) {
    const double a = degToRad(60.0 + 60.0 * k / 300.0);
    p.push_back({p.back().x + 0.01 * std::cos(a), p.back().y + 0.01 * std::sin(a), 0.0});
  }
  const auto ref = ReferenceTrajectory::fromPath(p, c);
  ASSERT_EQ(ref.legs().size(), 2u);
  for (int i = 0; i < kWheels; ++i)
    EXPECT_EQ(ref.legs()[0].branch[static_cast<std::size_t>(i)],
              -ref.legs()[1].branch[static_cast<std::size_t>(i)]);
}

// Crabbing 2 deg past sideways, inside the flip hysteresis (3 deg): the wheels would be held at
// the range's end and the path drift by sin(2 deg) = 35 mm a metre. The reference flips them once
// the drift passes flip_drift (3 mm: about 9 cm past the range's end), not at all without it.
TEST(ReferenceTrajectory, CrabHeldAtTheRangesEndFlipsOnceItsDriftIsSpent) {
  // Heading 0, the travel direction (every wheel's angle) turning from 85 to 92 deg over the
  // first 0.3 m, then 92 deg for 1.5 m.
  std::vector<Pose2> p{{0.0, 0.0, 0.0}};
  std::vector<double> s_of{0.0};
  for (int k = 1; k <= 180; ++k) {
    const double s = 0.01 * k;
    const double a = degToRad(std::min(92.0, 85.0 + 7.0 * (s - 0.005) / 0.3));
    p.push_back({p.back().x + 0.01 * std::cos(a), p.back().y + 0.01 * std::sin(a), 0.0});
    s_of.push_back(s);
  }
  const double leaves = 0.3 * 5.0 / 7.0;  // where the travel passes 90 deg
  TrackerConfig c;
  ASSERT_LT(degToRad(2.0), c.flip_hysteresis);
  c.flip_drift = kInf;
  EXPECT_EQ(ReferenceTrajectory::fromPath(p, c).legs().size(), 1u);
  for (double budget : {0.0, 0.003, 0.01}) {
    c.flip_drift = budget;
    const auto ref = ReferenceTrajectory::fromPath(p, c);
    ASSERT_EQ(ref.legs().size(), 2u) << budget;
    const double at = s_of[static_cast<std::size_t>(ref.legs()[1].first_segment)];
    // Before the flip the wheels lack at most 2 deg: the drift spent is at least the budget.
    EXPECT_GE(at, leaves + budget / std::sin(degToRad(2.0)) - 0.03) << budget;
    EXPECT_LE(at, leaves + budget / std::sin(degToRad(1.0)) + 0.03) << budget;
    for (std::size_t k = 0; k < kWheels; ++k)
      EXPECT_EQ(ref.legs()[1].branch[k], -ref.legs()[0].branch[k]) << budget << " wheel " << k + 1;
  }
}

// A forced flip where a second wheel of the same side is only within the hysteresis past the
// range's end: kept on its branch, its angle was clamped at the end, and the leg started at
// angles no ICR gives all four wheels; from rest the tracker then found no feasible step and
// stood still for the whole leg (bench track's plan_yard_cross: 19-22 fallbacks). It flips in
// the same stop now, and every wheel starts the leg at its angle for the leg's first motion.
TEST(ReferenceTrajectory, ForcedFlipLeavesNoWheelClampedAtTheLegStart) {
  const TrackerConfig c;
  const RobotGeometry& g = c.geometry;
  const auto ref = ReferenceTrajectory::fromPath(test::bandFlipPath(g), c);
  ASSERT_EQ(ref.legs().size(), 2u);
  const double lo = c.limits.commandMin(), hi = c.limits.commandMax();
  const ReferenceLeg& leg = ref.legs()[1];
  const Eigen::Vector3d chart = ref.segmentChart(leg.first_segment);
  int left_flipped = 0;
  for (int i = 0; i < kWheels; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Eigen::Vector2d v = leg.branch[k] * detail::chartWheelVelocity(g, i, chart);
    ASSERT_GT(v.norm(), 1e-6);
    const double angle = std::atan2(v.y(), v.x());
    EXPECT_LE(outside(angle, lo, hi), 1e-9) << "wheel " << i + 1 << " at " << angle;
    EXPECT_NEAR(leg.start_delta[k], angle, 1e-9) << "wheel " << i + 1;
    if (g.wheel(i).y() > 0.0) left_flipped += leg.branch[k] != ref.legs()[0].branch[k];
  }
  EXPECT_EQ(left_flipped, 2);
}

TEST(ReferenceTrajectory, TimedPathIsFollowedInTime) {
  const TrackerConfig c;
  const auto poses = line(1.0, 0.0, 0.0, 10);
  std::vector<double> t;
  for (int k = 0; k <= 10; ++k) t.push_back(2.0 + 0.5 * k);
  const auto ref = ReferenceTrajectory::fromTimedPath(poses, t, c);
  EXPECT_NEAR(ref.duration(), 5.0, 1e-12);
  EXPECT_NEAR(ref.sample(2.5).pose.x, 0.5, 1e-12);
  EXPECT_NEAR(ref.sample(2.5).twist.vx, 0.2, 1e-12);
}

TEST(ReferenceTrajectory, BadInputIsNamed) {
  const TrackerConfig c;
  auto p = line(1.0, 0.0, 0.0, 5);
  p[2].yaw = NAN;
  EXPECT_EQ(invalidMessage([&] { ReferenceTrajectory::fromPath(p, c); }).rfind("poses[2].yaw", 0), 0u);
  const std::vector<Pose2> one{{1, 2, 3}, {1, 2, 3}};
  EXPECT_NE(invalidMessage([&] { ReferenceTrajectory::fromPath(one, c); }).find("two distinct"),
            std::string::npos);
  const auto q = line(1.0, 0.0, 0.0, 3);
  EXPECT_EQ(invalidMessage([&] { ReferenceTrajectory::fromTimedPath(q, {0, 1, 1, 2}, c); }).rfind("times[2]", 0), 0u);
  EXPECT_EQ(invalidMessage([&] { ReferenceTrajectory::fromTimedPath(q, {0, 1}, c); }).rfind("times.size", 0), 0u);
  TrackerConfig bad;
  bad.limits.v_max = -1.0;
  EXPECT_EQ(invalidMessage([&] { ReferenceTrajectory::fromPath(q, bad); }).rfind("limits.v_max", 0), 0u);
  EXPECT_EQ(invalidMessage([&] { ReferenceTrajectory::fromPath(q, c, {2.0, 0, 0, 0}); }).rfind("start_delta", 0), 0u);
}
