// tracking::PoseEstimator: late, noisy pose fixes fused with wheel odometry.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "fourws/angles.hpp"
#include "fourws/sim/random.hpp"
#include "fourws/tracking/pose_estimator.hpp"
#include "test_support/invalid_message.hpp"

namespace {

using fourws::PerWheel;
using fourws::Pose2;
using fourws::RobotGeometry;
using fourws::Twist;
using fourws::tracking::PoseEstimator;
using fourws::tracking::PoseEstimatorOptions;

const RobotGeometry kGeom = RobotGeometry::paper();
constexpr double kDt = 0.02;
const Pose2 kStart{1.0, -2.0, 0.3};

// Wheel states of a rigid body at twist `tw` (kinematics.md: V_i (cos d_i, sin d_i) is the
// contact point's velocity).
void wheelsOf(const Twist& tw, PerWheel<double>& delta, PerWheel<double>& V) {
  for (int i = 0; i < fourws::kWheels; ++i) {
    const Eigen::Vector2d p = kGeom.wheel(i);
    const double ux = tw.vx - tw.omega * p.y(), uy = tw.vy + tw.omega * p.x();
    delta[static_cast<std::size_t>(i)] = std::atan2(uy, ux);
    V[static_cast<std::size_t>(i)] = std::hypot(ux, uy);
  }
}

Pose2 truthAt(double t, const Twist& tw) { return fourws::integrate(kStart, tw, t); }

// Fixes `lag` steps late, exact: the estimate is the truth now, whatever the gain (the
// odometry of a rigid motion is exact, and the fixes agree with it).
TEST(PoseEstimator, LateExactFixesAreBroughtToNowByOdometry) {
  const Twist tw{0.8, 0.1, 0.5};
  for (double gain : {1.0, 0.1}) {
    for (int lag : {0, 1, 3}) {
      PoseEstimator est(kGeom, {.fix_gain = gain});
      PerWheel<double> d{}, V{};
      wheelsOf(tw, d, V);
      for (int k = 0; k < 200; ++k) {
        const double t = k * kDt;
        const int j = std::max(0, k - lag);
        const Pose2 fix = truthAt(j * kDt, tw);
        const Pose2& p = est.update(t, d, V, &fix, j * kDt);
        const Pose2 truth = truthAt(t, tw);
        if (k < lag) continue;  // the t = 0 fix is repeated until a late one arrives
        EXPECT_NEAR(p.x, truth.x, 1e-9) << gain << " " << lag << " " << k;
        EXPECT_NEAR(p.y, truth.y, 1e-9);
        EXPECT_NEAR(fourws::angleDiff(p.yaw, truth.yaw), 0.0, 1e-9);
      }
      EXPECT_TRUE(est.initialised());
    }
  }
}

// Noisy fixes at a standstill: gain 1 passes the noise through, a gain of 0.1 averages it
// down by about sqrt(gain / (2 - gain)) (an exponential average of white noise).
TEST(PoseEstimator, SmallGainAveragesTheFixNoise) {
  const double sigma = 0.003;
  auto spread = [&](double gain) {
    PoseEstimator est(kGeom, {.fix_gain = gain});
    fourws::sim::Random rng(3);
    PerWheel<double> d{}, V{};
    double sum2 = 0.0;
    const int n = 5000;
    for (int k = 0; k < n + 100; ++k) {
      Pose2 fix = kStart;
      fix.x += sigma * rng.normal();
      fix.y += sigma * rng.normal();
      const Pose2& p = est.update(k * kDt, d, V, &fix, k * kDt);
      if (k >= 100) sum2 += (p.x - kStart.x) * (p.x - kStart.x);
    }
    return std::sqrt(sum2 / n);
  };
  EXPECT_NEAR(spread(1.0), sigma, 0.05 * sigma);
  const double expected = sigma * std::sqrt(0.1 / 1.9);
  EXPECT_NEAR(spread(0.1), expected, 0.15 * expected);
}

// A constant fix offset (odometry drift, a relocalisation) is taken out geometrically: after n
// fixes a share (1 - gain)^n is left.
TEST(PoseEstimator, AnOffsetDecaysGeometrically) {
  PoseEstimator est(kGeom, {.fix_gain = 0.2});
  PerWheel<double> d{}, V{};
  const Pose2 a{0, 0, 0}, b{0.1, 0, 0};
  est.update(0.0, d, V, &a, 0.0);
  for (int k = 1; k <= 10; ++k) est.update(k * kDt, d, V, &b, k * kDt);
  EXPECT_NEAR(est.pose().x, 0.1 * (1.0 - std::pow(0.8, 10)), 1e-12);
}

TEST(PoseEstimator, OdometryCarriesTheEstimateBetweenFixes) {
  const Twist tw{0.5, 0.0, 0.2};
  PoseEstimator est(kGeom);
  PerWheel<double> d{}, V{};
  wheelsOf(tw, d, V);
  const Pose2 f0 = truthAt(0.0, tw);
  est.update(0.0, d, V, &f0, 0.0);
  for (int k = 1; k <= 50; ++k) est.update(k * kDt, d, V);  // no fixes: dead reckoning
  const Pose2 truth = truthAt(50 * kDt, tw);
  EXPECT_NEAR(est.pose().x, truth.x, 1e-9);
  EXPECT_NEAR(est.pose().y, truth.y, 1e-9);
}

// The body of a steady turn at twist `tw` that also drifts outwards at k v^2 |omega| (the
// tyres' slip, which wheel odometry does not see), with fixes `lag` steps late and noisy.
struct SlipRun {
  double rms_error = 0.0;  ///< m, of the estimated position over the last half
  double bias = 0.0;       ///< m, the mean error along the body's y axis over the last half
  double gain = 0.0;       ///< the estimator's learnt drift gain at the end
};
SlipRun runSlippingTurn(const Twist& tw, double k_true, double tau, std::uint64_t seed) {
  const double v = std::hypot(tw.vx, tw.vy), w = tw.omega * v;
  const Twist truth_tw{tw.vx + k_true * w * tw.vy, tw.vy - k_true * w * tw.vx, tw.omega};
  PoseEstimator est(kGeom, {.fix_gain = 0.1, .slip_time_constant = tau});
  fourws::sim::Random rng(seed);
  PerWheel<double> d{}, V{};
  wheelsOf(tw, d, V);
  const int n = 3000, lag = 1;
  double sum2 = 0.0, sum_y = 0.0;
  for (int k = 0; k < n; ++k) {
    const int j = std::max(0, k - lag);
    Pose2 fix = fourws::integrate(kStart, truth_tw, j * kDt);
    fix.x += 0.003 * rng.normal();
    fix.y += 0.003 * rng.normal();
    const Pose2& p = est.update(k * kDt, d, V, &fix, j * kDt);
    const Pose2 truth = fourws::integrate(kStart, truth_tw, k * kDt);
    if (k < n / 2) continue;
    const double ex = p.x - truth.x, ey = p.y - truth.y;
    sum2 += ex * ex + ey * ey;
    sum_y += -std::sin(truth.yaw) * ex + std::cos(truth.yaw) * ey;
  }
  return {std::sqrt(sum2 / (n - n / 2)), sum_y / (n - n / 2), est.slipGain()};
}

// A steady 1 m turn at 0.8 m/s drifting outwards at 4 mm/s: without the drift model the
// estimate lags the drift by about 1 / fix_gain fixes (an offset inwards, to the body's left);
// with it the gain is learnt and the offset goes. Seeded noise, several seeds.
TEST(PoseEstimator, SlipModelLearnsTheOutwardDriftOfATurn) {
  const Twist tw{0.8, 0.0, 0.8};
  const double k_true = 0.004 / (0.8 * 0.8 * 0.8);
  for (std::uint64_t seed : {1, 2, 3}) {
    const SlipRun off = runSlippingTurn(tw, k_true, 0.0, seed);
    const SlipRun on = runSlippingTurn(tw, k_true, 2.0, seed);
    EXPECT_EQ(off.gain, 0.0);
    EXPECT_NEAR(on.gain, k_true, 0.25 * k_true) << seed;
    EXPECT_GT(off.bias, 0.0005) << seed;
    EXPECT_LT(std::abs(on.bias), 0.25 * off.bias) << seed << ": " << on.bias << " vs " << off.bias;
    EXPECT_LT(on.rms_error, 0.85 * off.rms_error) << seed;
  }
  // Crabbing through the turn (travel direction 0.6 rad off the body's x): the drift is
  // outwards of the travel direction, not of the body.
  const Twist crab{0.8 * std::cos(0.6), 0.8 * std::sin(0.6), 0.8};
  EXPECT_NEAR(runSlippingTurn(crab, k_true, 2.0, 4).gain, k_true, 0.25 * k_true);
}

// Without slip the gain learnt from noisy fixes stays small and costs the estimate little;
// on a straight line (v^2 omega = 0) nothing is learnt at all.
TEST(PoseEstimator, SlipModelLearnsNothingWhereThereIsNoSlip) {
  const Twist tw{0.8, 0.0, 0.8};
  for (std::uint64_t seed : {1, 2, 3}) {
    const SlipRun off = runSlippingTurn(tw, 0.0, 0.0, seed);
    const SlipRun on = runSlippingTurn(tw, 0.0, 2.0, seed);
    EXPECT_LT(std::abs(on.gain), 0.001) << seed;
    EXPECT_LT(on.rms_error, 1.1 * off.rms_error) << seed;
  }
  EXPECT_EQ(runSlippingTurn({0.8, 0.1, 0.0}, 0.0, 2.0, 1).gain, 0.0);
}

TEST(PoseEstimator, BadInputIsIgnoredAndOptionsNameTheField) {
  PoseEstimator est(kGeom, {.fix_gain = 0.5, .history_steps = 4});
  PerWheel<double> d{}, V{};
  const Pose2 f{1, 2, 0.1};
  EXPECT_FALSE(est.initialised());
  est.update(0.0, d, V, &f, 0.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Pose2 bad{nan, 0, 0};
  est.update(kDt, d, V, &bad, kDt);
  EXPECT_EQ(est.ignoredFixes(), 1);
  est.update(2 * kDt, d, V, &f, -1.0);  // older than the history
  EXPECT_EQ(est.ignoredFixes(), 2);
  PerWheel<double> dn = d;
  dn[2] = nan;
  est.update(3 * kDt, dn, V);  // a NaN reading: the previous odometry goes on
  EXPECT_TRUE(std::isfinite(est.pose().x));
  EXPECT_DOUBLE_EQ(est.pose().x, 1.0);
  est.reset();
  EXPECT_FALSE(est.initialised());

  EXPECT_NE(invalidMessage([] { PoseEstimator e(kGeom, {.fix_gain = 0.0}); }).find("fix_gain"),
            std::string::npos);
  EXPECT_NE(invalidMessage([] { PoseEstimator e(kGeom, {.fix_gain = 1.5}); }).find("fix_gain"),
            std::string::npos);
  EXPECT_NE(invalidMessage([] { PoseEstimator e(kGeom, {.history_steps = 1}); })
                .find("history_steps"),
            std::string::npos);
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  for (double tau : {-1.0, kNaN, std::numeric_limits<double>::infinity()})
    EXPECT_NE(invalidMessage([tau] { PoseEstimator e(kGeom, {.slip_time_constant = tau}); })
                  .find("slip_time_constant"),
              std::string::npos);
}

}  // namespace
