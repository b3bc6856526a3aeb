// tracking::FaultMonitor (issue 15) on hand-made inputs, and the brake every tracker answers a
// fault with: each check trips on its own fault and not on the healthy motion next to it;
// the brake stops within the limits (checked by the independent audit's rules, written here).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "fourws/maneuver.hpp"
#include "fourws/tracking/fault_monitor.hpp"
#include "fourws/tracking/tracker.hpp"
#include "test_support/invalid_message.hpp"

using namespace fourws;
using namespace fourws::tracking;

namespace {

// A straight path along x, 3 m.
std::vector<Pose2> straightPath() {
  std::vector<Pose2> p;
  for (int i = 0; i <= 300; ++i) p.push_back({0.01 * i, 0.0, 0.0});
  return p;
}

// The robot driving along x at v with every wheel straight, at step k (dt 0.02 s), pose fresh,
// drive torques `torque` (NaN: not measured).
TrackerInput driving(int k, double v, double torque = std::numeric_limits<double>::quiet_NaN()) {
  TrackerInput in;
  in.t = 0.02 * k;
  in.pose = {v * in.t, 0.0, 0.0};
  in.V = {v, v, v, v};
  in.drive_torque = {torque, torque, torque, torque};
  return in;
}

WheelCommands straightCommand(double v) {
  WheelCommands c;
  c.V = {v, v, v, v};
  return c;
}

struct Monitor {
  TrackerConfig config;
  FaultMonitor monitor{config, straightPath()};
};

}  // namespace

TEST(FaultMonitor, HealthyDrivingTripsNothing) {
  Monitor m;
  for (int k = 0; k < 100; ++k)
    ASSERT_EQ(m.monitor.check(driving(k, 0.5, 1.0), straightCommand(0.5)), FaultCause::None) << k;
}

TEST(FaultMonitor, StalePoseIsALocalisationFault) {
  Monitor m;
  for (int k = 0; k < 30; ++k) {
    TrackerInput in = driving(k, 0.5);
    in.pose_age = k < 10 ? 0.02 : 0.02 * (k - 9);  // the fixes stop at step 10
    const FaultCause c = m.monitor.check(in, straightCommand(0.5));
    if (in.pose_age <= m.config.faults.pose_timeout) {
      ASSERT_EQ(c, FaultCause::None) << k;
    } else {
      ASSERT_EQ(c, FaultCause::Localization) << k;
      EXPECT_STREQ(m.monitor.diagnosis().check, "pose_age");
      return;
    }
  }
  FAIL() << "no localisation fault";
}

TEST(FaultMonitor, PoseJumpIsALocalisationFaultButEqualOdometryIsNot) {
  Monitor m;
  for (int k = 0; k < 10; ++k) ASSERT_EQ(m.monitor.check(driving(k, 0.5), straightCommand(0.5)), FaultCause::None);
  TrackerInput in = driving(10, 0.5);
  in.pose.y += 0.03;  // 3 cm sideways in one step: 1.5 m/s the wheels do not explain
  EXPECT_EQ(m.monitor.check(in, straightCommand(0.5)), FaultCause::Localization);
  EXPECT_STREQ(m.monitor.diagnosis().check, "pose_jump_speed");

  Monitor turn;
  for (int k = 0; k < 10; ++k) ASSERT_EQ(turn.monitor.check(driving(k, 0.5), straightCommand(0.5)), FaultCause::None);
  TrackerInput yawed = driving(10, 0.5);
  yawed.pose.yaw = 0.02;  // 1 rad/s of yaw with straight wheels
  EXPECT_EQ(turn.monitor.check(yawed, straightCommand(0.5)), FaultCause::Localization);
  EXPECT_STREQ(turn.monitor.diagnosis().check, "pose_jump_yaw_rate");
}

TEST(FaultMonitor, StuckSteeringIsAnActuatorFaultAfterActuatorTime) {
  Monitor m;
  const double dt = 0.02;
  WheelCommands cmd = straightCommand(0.3);
  double first_off = -1.0;
  for (int k = 0; k < 100; ++k) {
    TrackerInput in = driving(k, 0.3);
    // Wheel 3's command turns at 1 rad/s from step 10 on; the wheel stays at 0.
    const FaultCause c = m.monitor.check(in, cmd);
    if (k >= 10) cmd.delta[2] = std::min(0.5, cmd.delta[2] + 1.0 * dt);
    if (c != FaultCause::None) {
      EXPECT_EQ(c, FaultCause::Actuator);
      EXPECT_STREQ(m.monitor.diagnosis().check, "steer_following");
      EXPECT_EQ(m.monitor.diagnosis().wheel, 2);
      first_off = in.t;
      break;
    }
  }
  ASSERT_GT(first_off, 0.0) << "the stuck wheel was not found";
  // Its error passes 3 deg about 0.05 s lag + 0.05 s after the command starts (0.2 s), then
  // must last actuator_time (0.1 s).
  EXPECT_GT(first_off, 0.2 + m.config.faults.actuator_time);
  EXPECT_LT(first_off, 0.6);
}

TEST(FaultMonitor, SteeringThatFollowsItsLimitedCommandIsHealthy) {
  // The command jumps by 1 rad; the wheel turns as the actuator model says (lag, rate,
  // acceleration): no fault, though the command is far ahead for 0.5 s.
  Monitor m;
  const RobotLimits& lim = m.config.limits;
  const double dt = 0.02;
  WheelCommands cmd = straightCommand(0.0);
  double angle = 0.0, rate = 0.0;
  for (int k = 0; k < 80; ++k) {
    TrackerInput in = driving(k, 0.0);
    in.delta = {angle, angle, angle, angle};
    ASSERT_EQ(m.monitor.check(in, cmd), FaultCause::None) << k;
    if (k == 5) cmd.delta = {1.0, 1.0, 1.0, 1.0};
    const double want = std::clamp((1.0 - std::exp(-dt / lim.steer_lag_tau)) *
                                       (cmd.delta[0] - angle) / dt,
                                   -lim.steer_rate_max, lim.steer_rate_max);
    rate += std::clamp(want - rate, -lim.steer_accel_max * dt, lim.steer_accel_max * dt);
    angle += rate * dt;
  }
}

TEST(FaultMonitor, IdleDriveWhileTheOthersPullIsAnActuatorFault) {
  Monitor m;
  int tripped = -1;
  for (int k = 0; k < 30; ++k) {
    TrackerInput in = driving(k, 0.5, 1.0);
    if (k >= 10) in.drive_torque[1] = 0.0;
    if (m.monitor.check(in, straightCommand(0.5)) != FaultCause::None) {
      tripped = k;
      break;
    }
  }
  ASSERT_GE(tripped, 10);
  EXPECT_STREQ(m.monitor.diagnosis().check, "drive_torque");
  EXPECT_EQ(m.monitor.diagnosis().wheel, 1);
  EXPECT_NEAR(0.02 * (tripped - 10), m.config.faults.drive_idle_time, 0.021);
  // Cruising with every drive at zero torque is no fault (nothing pulls).
  Monitor cruise;
  for (int k = 0; k < 30; ++k)
    ASSERT_EQ(cruise.monitor.check(driving(k, 0.5, 0.0), straightCommand(0.5)), FaultCause::None);
}

TEST(FaultMonitor, LeavingThePathIsADivergence) {
  Monitor m;
  for (int k = 0; k < 200; ++k) {
    TrackerInput in = driving(k, 0.5);
    in.pose.y = 0.002 * k;  // drifting off sideways at 0.1 m/s, explained by the wheels:
    in.delta = {std::atan2(0.1, 0.5), std::atan2(0.1, 0.5), std::atan2(0.1, 0.5), std::atan2(0.1, 0.5)};
    const double v = std::hypot(0.5, 0.1);
    in.V = {v, v, v, v};
    WheelCommands cmd;
    cmd.delta = in.delta;
    cmd.V = in.V;
    const FaultCause c = m.monitor.check(in, cmd);
    if (in.pose.y <= m.config.faults.max_cross_track) {
      ASSERT_EQ(c, FaultCause::None) << k;
    } else {
      EXPECT_EQ(c, FaultCause::Diverged);
      EXPECT_STREQ(m.monitor.diagnosis().check, "cross_track");
      return;
    }
  }
  FAIL() << "no divergence";
}

TEST(FaultMonitor, InvalidSettingsNameTheField) {
  TrackerConfig c;
  c.faults.max_cross_track = -1.0;
  EXPECT_NE(invalidMessage([&] { c.validate(); }).find("faults.max_cross_track"), std::string::npos);
  c = TrackerConfig{};
  c.faults.steer_tolerance = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(invalidMessage([&] { c.validate(); }).find("faults.steer_tolerance"), std::string::npos);
  c = TrackerConfig{};
  c.faults.drive_torque_active = 0.01;  // below drive_torque_min
  EXPECT_NE(invalidMessage([&] { c.validate(); }).find("faults.drive_torque_active"), std::string::npos);
  c = TrackerConfig{};
  c.faults.slip_speed = 1.0;  // above pose_jump_speed
  EXPECT_NE(invalidMessage([&] { c.validate(); }).find("faults.slip_speed"), std::string::npos);
  c = TrackerConfig{};
  c.faults.max_heading_error = 4.0;
  EXPECT_NE(invalidMessage([&] { c.validate(); }).find("faults.max_heading_error"), std::string::npos);
}

// Every tracker, driving along the straight path, answers a stale pose with
// ErrorLocalization from then on and brakes: speeds fall together by at most
// drive_accel_max dt a step to 0, the steering held (rate and acceleration within limits).
TEST(FaultMonitor, EveryTrackerBrakesWithinTheLimitsAndLatches) {
  for (TrackerKind kind : {TrackerKind::Ipopt, TrackerKind::Nlopt, TrackerKind::Direct,
                           TrackerKind::Swerve}) {
    TrackerConfig config;
    const auto ref = ReferenceTrajectory::fromPath(straightPath(), config);
    auto tracker = makeTracker(kind, config, ref);
    TrackerOutput out;
    WheelCommands prev, before;
    TrackerInput in;
    int fault_step = -1;
    for (int k = 0; k < 200; ++k) {
      in.t = 0.02 * k;
      // The robot does what it was told (an exact plant in one line): pose along x.
      in.delta = prev.delta;
      in.V = prev.V;
      in.pose.x += 0.02 * 0.25 * (prev.V[0] + prev.V[1] + prev.V[2] + prev.V[3]);
      in.pose_age = k >= 60 ? 0.02 * (k - 59) : 0.0;
      const TrackerStatus r = tracker->step(in, out);
      if (fault_step < 0 && r == TrackerStatus::ErrorLocalization) fault_step = k;
      if (fault_step >= 0) {
        ASSERT_EQ(r, TrackerStatus::ErrorLocalization) << toString(kind) << " step " << k;
        double fastest_prev = 0.0;
        for (double v : prev.V) fastest_prev = std::max(fastest_prev, std::abs(v));
        for (std::size_t i = 0; i < kWheels; ++i) {
          EXPECT_LE(std::abs(out.commands.V[i] - prev.V[i]),
                    config.limits.drive_accel_max * config.dt + 1e-9);
          EXPECT_LE(std::abs(out.commands.V[i]), std::abs(prev.V[i]) + 1e-12);
          EXPECT_LE(std::abs(out.commands.delta[i] - prev.delta[i]),
                    config.limits.steer_rate_max * config.dt + 1e-9);
          EXPECT_LE(std::abs(out.commands.delta[i] - 2 * prev.delta[i] + before.delta[i]),
                    config.limits.steer_accel_max * config.dt * config.dt + 1e-9);
        }
      }
      before = prev;
      prev = out.commands;
    }
    ASSERT_GT(fault_step, 60) << toString(kind);
    EXPECT_EQ(tracker->fault().cause, FaultCause::Localization);
    for (double v : out.commands.V) EXPECT_EQ(v, 0.0) << toString(kind);  // stopped
    tracker->reset();  // reset() forgets the fault
    EXPECT_EQ(tracker->fault().cause, FaultCause::None);
  }
}

TEST(FaultMonitor, DisabledDetectionNeverTrips) {
  TrackerConfig config;
  config.faults.enabled = false;
  const auto ref = ReferenceTrajectory::fromPath(straightPath(), config);
  auto tracker = makeTracker(TrackerKind::Direct, config, ref);
  TrackerOutput out;
  TrackerInput in;
  for (int k = 0; k < 50; ++k) {
    in.t = 0.02 * k;
    in.pose_age = 10.0;
    EXPECT_FALSE(isFaultStatus(tracker->step(in, out)));
  }
}
