// robotConfigToYaml writes a robot file that reads back to the same robot, field by field:
// the shipped robots, awkward names, and random valid robots built in code (seeded).
#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <sstream>
#include <string>

#include "fourws/config/robot_config.hpp"
#include "fourws/icr.hpp"
#include "robot_test_util.hpp"

namespace fourws {
namespace {

void expectRoundTrip(const RobotConfig& c) {
  const std::string text = robotConfigToYaml(c);
  RobotConfig back;
  ASSERT_NO_THROW(back = parseRobotConfig(text, "written.yaml")) << text;
  test::expectSameRobot(back, c);
  EXPECT_EQ(robotConfigToYaml(back), text);
}

TEST(RobotYamlWriter, ShippedRobotsRoundTrip) {
  for (const auto& e : std::filesystem::directory_iterator(FOURWS_ROBOTS_DIR)) {
    if (e.path().extension() != ".yaml") continue;
    SCOPED_TRACE(e.path().string());
    expectRoundTrip(loadRobotConfig(e.path().string()));
  }
  expectRoundTrip(RobotConfig::paper());
}

TEST(RobotYamlWriter, AwkwardNamesRoundTrip) {
  for (const char* name : {"a \"quoted\" name", "back\\slash", "key: value", "# not a comment",
                           " padded ", "123", "~", "- dash", "[x]", "ümlaut", "'single'"}) {
    SCOPED_TRACE(name);
    RobotConfig c = RobotConfig::paper();
    c.name = name;
    expectRoundTrip(c);
  }
}

TEST(RobotYamlWriter, InfiniteDriveSpeedRoundTrips) {
  RobotConfig c = RobotConfig::paper();
  c.motors.drive_speed_max = kInf;
  expectRoundTrip(c);
}

TEST(RobotYamlWriter, RandomValidRobotsRoundTrip) {
  std::mt19937_64 rng(42);
  auto uni = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  for (int n = 0; n < 300; ++n) {
    SCOPED_TRACE(n);
    RobotConfig c;
    std::ostringstream name;  // (not "r" + to_string: g++ 12's false -Wrestrict)
    name << "r" << n;
    c.name = name.str();
    c.geometry = RobotGeometry(uni(0.05, 20.0), uni(0.05, 20.0));
    c.footprint = maps::Footprint(c.geometry.L() * uni(1.0, 1.5), c.geometry.W() * uni(1.0, 1.5),
                                  uni(0.0, 0.5));
    auto& l = c.limits;
    l.steer_rate_max = uni(0.01, 20.0);
    l.steer_accel_max = uni(0.01, 200.0);
    l.steer_lag_tau = rng() % 4 == 0 ? 0.0 : uni(0.0, 0.5);
    l.drive_accel_max = uni(0.01, 10.0);
    l.steer_min = -uni(0.0, 3.14);
    l.steer_max = uni(1e-6, kPi);
    auto& m = c.motors;
    for (auto& b : m.steer_bias) b = uni(-0.1, 0.1);
    m.steer_bias_sigma = uni(0.0, 0.02);
    m.steer_noise_sigma = uni(0.0, 0.02);
    m.speed_noise_sigma = uni(0.0, 0.1);
    l.v_max = uni(0.01, 10.0);
    l.mu = uni(0.01, 2.0);
    l.g = uni(1.0, 30.0);
    m.drive_speed_max = rng() % 5 == 0 ? kInf : l.v_max * uni(1.0, 3.0);
    auto& t = c.tuning;
    t.dt = uni(1e-4, 1.0);
    t.weights.cross_track = uni(1e-3, 1e6);
    t.weights.along_track = uni(0.0, 1e6);
    t.weights.heading = uni(0.0, 1e6);
    t.weights.twist = uni(0.0, 1e3);
    t.weights.icr = uni(0.0, 1e2);
    t.weights.icr_change = uni(0.0, 1e3);
    t.weights.steering = uni(0.0, 10.0);
    t.weights.terminal = uni(0.0, 10.0);
    t.solver.horizon = 1 + static_cast<int>(rng() % 6);
    t.solver.horizon_step = uni(1e-3, 1.0);
    t.solver.horizon_steps = rng() % 2 == 0 ? 0 : 2 + static_cast<int>(rng() % 99);
    t.solver.nlopt_horizon_steps = rng() % 2 == 0 ? 0 : 2 + static_cast<int>(rng() % 99);
    t.solver.horizon_dt = uni(1e-3, 1.0);
    t.solver.max_iterations = 1 + static_cast<int>(rng() % 1000);
    t.solver.max_cpu_time = uni(1e-4, 1.0);
    t.flip_hysteresis = uni(0.0, 0.3);
    t.flip_drift = rng() % 4 == 0 ? kInf : uni(0.0, 0.1);
    t.resteer_angle = uni(1e-3, kPi);
    t.reference_margin = uni(1e-3, 1.0);
    t.recovery_time_constant = uni(0.0, 10.0);
    t.steer_lag_share = rng() % 4 == 0 ? 0.0 : uni(0.0, 1.0);
    t.slip_compensation_time = rng() % 4 == 0 ? 0.0 : uni(0.0, 100.0);
    t.align_tolerance = uni(1e-4, 0.5);
    t.finish_position_tolerance = uni(1e-4, 1.0);
    t.finish_heading_tolerance = uni(1e-4, 0.5);
    t.finish_timeout = uni(0.0, 10.0);
    auto& d = c.dynamics;
    d.body_mass = uni(0.1, 2000.0);
    d.body_height = uni(0.01, 2.0);
    d.com_height = d.body_height * uni(0.51, 3.0);
    if (rng() % 2 == 0) d.body_yaw_inertia = uni(1e-3, 1e3);
    d.wheel_radius = uni(0.01, 1.0);
    d.wheel_width = uni(0.01, 0.5);
    d.wheel_mass = uni(0.01, 100.0);
    d.steer_module_mass = uni(0.01, 100.0);
    d.steer_kp = uni(0.1, 1e4);
    d.steer_kv = uni(0.01, 1e3);
    d.steer_torque_max = uni(0.1, 1e3);
    d.drive_kv = uni(0.01, 1e3);
    d.drive_torque_max = uni(0.1, 1e3);
    d.mu_ground = uni(0.01, 2.0);
    ASSERT_NO_THROW(c.validate());
    expectRoundTrip(c);
  }
}

}  // namespace
}  // namespace fourws
