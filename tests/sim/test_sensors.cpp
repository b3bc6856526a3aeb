// The sensor model (sim/sensors.hpp): ideal sensors are the truth; the default ones add what
// they document (latency, noise, quantisation) and nothing they do not; seeded.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "fourws/angles.hpp"
#include "fourws/maneuver.hpp"
#include "fourws/sim/plant.hpp"
#include "fourws/sim/sensors.hpp"
#include "test_support/invalid_message.hpp"

namespace {

using fourws::PerWheel;
using fourws::Pose2;
using fourws::RobotGeometry;
using fourws::sim::Measurement;
using fourws::sim::PlantState;
using fourws::sim::SensorOptions;
using fourws::sim::Sensors;

const RobotGeometry kGeom = RobotGeometry::paper();
constexpr double kDt = 0.02;

// A body turning at a constant twist with wheel states consistent with it (the rigid-body
// wheel velocities of kinematics.md), sampled at k * kDt.
PlantState movingTruth(long k, double vx = 0.8, double vy = 0.1, double omega = 0.5) {
  PlantState s;
  s.t = static_cast<double>(k) * kDt;
  const fourws::Twist tw{vx, vy, omega};
  s.pose = fourws::integrate(Pose2{1.0, -2.0, 0.3}, tw, s.t);
  s.twist = tw;
  for (int i = 0; i < fourws::kWheels; ++i) {
    const Eigen::Vector2d p = kGeom.wheel(i);
    const double ux = vx - omega * p.y(), uy = vy + omega * p.x();
    s.wheels[static_cast<std::size_t>(i)].delta = std::atan2(uy, ux);
    s.wheels[static_cast<std::size_t>(i)].V = std::hypot(ux, uy);
    s.wheels[static_cast<std::size_t>(i)].delta_rate = 0.01 * (i + 1);
  }
  return s;
}

TEST(Sensors, IdealSensorsReturnTheTruth) {
  Sensors sensors(kGeom, SensorOptions::ideal(), 3);
  for (long k = 0; k < 50; ++k) {
    const PlantState truth = movingTruth(k);
    const Measurement& m = sensors.measure(truth);
    EXPECT_EQ(m.pose_fix.x, truth.pose.x);
    EXPECT_EQ(m.pose_fix.y, truth.pose.y);
    EXPECT_EQ(m.pose_fix.yaw, truth.pose.yaw);
    EXPECT_EQ(m.pose_fix_t, truth.t);
    for (std::size_t i = 0; i < fourws::kWheels; ++i) {
      EXPECT_EQ(m.delta[i], truth.wheels[i].delta);
      EXPECT_EQ(m.delta_rate[i], truth.wheels[i].delta_rate);
      EXPECT_EQ(m.V[i], truth.wheels[i].V);
    }
    EXPECT_NEAR(m.odometry.vx, truth.twist.vx, 1e-12);
    EXPECT_NEAR(m.odometry.omega, truth.twist.omega, 1e-12);
  }
}

// Latency alone: the fix is exactly the pose 20 ms ago (bringing it to now is the estimator's
// business: tests/tracking/test_pose_estimator.cpp).
TEST(Sensors, LatencyDelaysTheFix) {
  SensorOptions o;
  o.pose_latency = 0.02;
  Sensors sensors(kGeom, o, 1);
  for (long k = 0; k < 100; ++k) {
    const PlantState truth = movingTruth(k);
    const Measurement& m = sensors.measure(truth);
    if (k == 0) {
      EXPECT_EQ(m.pose_fix_t, 0.0);  // nothing older yet: the first fix
      continue;
    }
    EXPECT_NEAR(m.pose_fix_t, truth.t - 0.02, 1e-12);
    const PlantState earlier = movingTruth(k - 1);
    EXPECT_NEAR(m.pose_fix.x, earlier.pose.x, 1e-12);
    EXPECT_NEAR(m.pose_fix.y, earlier.pose.y, 1e-12);
    EXPECT_NEAR(m.pose_fix.yaw, earlier.pose.yaw, 1e-12);
  }
}

// A latency of several control periods: the fix is the newest at least that old.
TEST(Sensors, LongLatencyUsesTheNewestFixOldEnough) {
  SensorOptions o;
  o.pose_latency = 0.05;  // 2.5 periods: the fix 3 periods old
  Sensors sensors(kGeom, o, 1);
  for (long k = 0; k < 40; ++k) {
    const Measurement& m = sensors.measure(movingTruth(k));
    const double expected = k >= 3 ? (static_cast<double>(k) - 3.0) * kDt : 0.0;
    EXPECT_NEAR(m.pose_fix_t, expected, 1e-12) << k;
  }
}

// The default noise has the documented spread (4000 samples: the sample standard deviation is
// within 5 % of sigma with overwhelming probability), zero mean, and the encoders read in
// their steps.
TEST(Sensors, DefaultNoiseHasTheDocumentedSpread) {
  const SensorOptions o = SensorOptions::defaults();
  EXPECT_DOUBLE_EQ(o.pose_latency, 0.020);
  EXPECT_DOUBLE_EQ(o.pose_noise_xy, 0.003);
  SensorOptions fix_only = o;
  fix_only.pose_latency = 0.0;  // the fix is of the pose now: its error is the noise alone
  Sensors sensors(kGeom, fix_only, 11);
  const int n = 4000;
  double sx = 0, sxx = 0, syaw = 0, syy = 0;
  for (long k = 0; k < n; ++k) {
    const PlantState truth = movingTruth(k, 0.0, 0.0, 0.0);
    const Measurement& m = sensors.measure(truth);
    const double ex = m.pose_fix.x - truth.pose.x;
    const double ey = fourws::angleDiff(m.pose_fix.yaw, truth.pose.yaw);
    sx += ex;
    sxx += ex * ex;
    syaw += ey;
    syy += ey * ey;
    for (std::size_t i = 0; i < fourws::kWheels; ++i) {
      EXPECT_LT(std::abs(m.delta[i] - truth.wheels[i].delta),
                o.steer_resolution / 2 + 6 * o.steer_noise);
      EXPECT_LT(std::abs(m.V[i] - truth.wheels[i].V),
                o.wheel_speed_resolution / 2 + 6 * o.wheel_speed_noise);
    }
  }
  EXPECT_NEAR(std::sqrt(sxx / n), o.pose_noise_xy, 0.05 * o.pose_noise_xy);
  EXPECT_NEAR(sx / n, 0.0, 4 * o.pose_noise_xy / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(syy / n), o.pose_noise_yaw, 0.05 * o.pose_noise_yaw);
  EXPECT_NEAR(syaw / n, 0.0, 4 * o.pose_noise_yaw / std::sqrt(n));
}

TEST(Sensors, QuantisationWithoutNoiseRoundsToTheStep) {
  SensorOptions o;
  o.steer_resolution = 0.01;
  o.wheel_speed_resolution = 0.05;
  Sensors sensors(kGeom, o, 1);
  PlantState s = movingTruth(0);
  s.wheels[0].delta = 0.1234;
  s.wheels[0].V = 0.5260;
  const Measurement& m = sensors.measure(s);
  EXPECT_NEAR(m.delta[0], 0.12, 1e-12);
  EXPECT_NEAR(m.V[0], 0.55, 1e-12);
  // The rate is the difference of readings over the step (0 on the first).
  EXPECT_EQ(m.delta_rate[0], 0.0);
  PlantState s2 = s;
  s2.t = kDt;
  s2.wheels[0].delta = 0.1434;
  EXPECT_NEAR(sensors.measure(s2).delta_rate[0], (0.14 - 0.12) / kDt, 1e-9);
}

TEST(Sensors, SeededAndResetRestartsTheStream) {
  Sensors a(kGeom, SensorOptions::defaults(), 5), b(kGeom, SensorOptions::defaults(), 5),
      c(kGeom, SensorOptions::defaults(), 6);
  double first_x = 0.0;
  bool differs = false;
  for (long k = 0; k < 30; ++k) {
    const PlantState t = movingTruth(k);
    const Measurement ma = a.measure(t);
    const Measurement mb = b.measure(t);
    const Measurement mc = c.measure(t);
    EXPECT_EQ(ma.pose_fix.x, mb.pose_fix.x);
    EXPECT_EQ(ma.delta[2], mb.delta[2]);
    differs = differs || ma.pose_fix.x != mc.pose_fix.x;
    if (k == 0) first_x = ma.pose_fix.x;
  }
  EXPECT_TRUE(differs);
  a.reset();
  EXPECT_EQ(a.measure(movingTruth(0)).pose_fix.x, first_x);
}

TEST(Sensors, InvalidOptionsNameTheField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto bad = [](auto mutate) {
    SensorOptions o = SensorOptions::defaults();
    mutate(o);
    return invalidMessage([&] { Sensors s(kGeom, o, 1); });
  };
  EXPECT_NE(bad([](SensorOptions& o) { o.pose_latency = -0.01; }).find("pose_latency"),
            std::string::npos);
  EXPECT_NE(bad([&](SensorOptions& o) { o.pose_noise_xy = nan; }).find("pose_noise_xy"),
            std::string::npos);
  EXPECT_NE(bad([](SensorOptions& o) { o.steer_resolution = -1; }).find("steer_resolution"),
            std::string::npos);
  EXPECT_NE(bad([](SensorOptions& o) { o.wheel_speed_noise = -1; }).find("wheel_speed_noise"),
            std::string::npos);
  EXPECT_EQ(fourws::sim::parseSensorPreset("ideal"), fourws::sim::SensorPreset::Ideal);
  EXPECT_STREQ(fourws::sim::toString(fourws::sim::parseSensorPreset("default")), "default");
  EXPECT_NE(invalidMessage([] { fourws::sim::parseSensorPreset("perfect"); })
                .find("sensors = 'perfect'"),
            std::string::npos);
}

}  // namespace
