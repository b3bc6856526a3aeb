#pragma once
// Helpers of the robot configuration tests: field-by-field comparison, temp files.

#include <unistd.h>

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "fourws/config/robot_config.hpp"

namespace fourws::test {

/// Every field of the two robots, compared exactly (doubles with ==, NaN never equal).
inline void expectSameRobot(const RobotConfig& a, const RobotConfig& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.geometry.L(), b.geometry.L());
  EXPECT_EQ(a.geometry.W(), b.geometry.W());
  EXPECT_EQ(a.footprint.length(), b.footprint.length());
  EXPECT_EQ(a.footprint.width(), b.footprint.width());
  EXPECT_EQ(a.footprint.margin(), b.footprint.margin());
  const RobotLimits& k = a.limits;
  const RobotLimits& l = b.limits;
  EXPECT_EQ(k.v_max, l.v_max);
  EXPECT_EQ(k.mu, l.mu);
  EXPECT_EQ(k.g, l.g);
  EXPECT_EQ(k.steer_min, l.steer_min);
  EXPECT_EQ(k.steer_max, l.steer_max);
  EXPECT_EQ(k.steer_rate_max, l.steer_rate_max);
  EXPECT_EQ(k.steer_accel_max, l.steer_accel_max);
  EXPECT_EQ(k.steer_lag_tau, l.steer_lag_tau);
  EXPECT_EQ(k.drive_accel_max, l.drive_accel_max);
  const auto& x = a.motors;
  const auto& y = b.motors;
  EXPECT_EQ(x.drive_speed_max, y.drive_speed_max);
  for (int i = 0; i < kWheels; ++i)
    EXPECT_EQ(x.steer_bias[static_cast<std::size_t>(i)], y.steer_bias[static_cast<std::size_t>(i)])
        << "steer_bias " << i;
  EXPECT_EQ(x.steer_bias_sigma, y.steer_bias_sigma);
  EXPECT_EQ(x.steer_noise_sigma, y.steer_noise_sigma);
  EXPECT_EQ(x.speed_noise_sigma, y.speed_noise_sigma);
  const auto& s = a.tuning;
  const auto& t = b.tuning;
  EXPECT_EQ(s.dt, t.dt);
  EXPECT_EQ(s.weights.cross_track, t.weights.cross_track);
  EXPECT_EQ(s.weights.along_track, t.weights.along_track);
  EXPECT_EQ(s.weights.heading, t.weights.heading);
  EXPECT_EQ(s.weights.twist, t.weights.twist);
  EXPECT_EQ(s.weights.icr, t.weights.icr);
  EXPECT_EQ(s.weights.icr_change, t.weights.icr_change);
  EXPECT_EQ(s.weights.steering, t.weights.steering);
  EXPECT_EQ(s.weights.terminal, t.weights.terminal);
  EXPECT_EQ(s.solver.horizon, t.solver.horizon);
  EXPECT_EQ(s.solver.horizon_step, t.solver.horizon_step);
  EXPECT_EQ(s.solver.horizon_steps, t.solver.horizon_steps);
  EXPECT_EQ(s.solver.nlopt_horizon_steps, t.solver.nlopt_horizon_steps);
  EXPECT_EQ(s.solver.horizon_dt, t.solver.horizon_dt);
  EXPECT_EQ(s.solver.max_iterations, t.solver.max_iterations);
  EXPECT_EQ(s.solver.max_cpu_time, t.solver.max_cpu_time);
  EXPECT_EQ(s.flip_hysteresis, t.flip_hysteresis);
  EXPECT_EQ(s.flip_drift, t.flip_drift);
  EXPECT_EQ(s.resteer_angle, t.resteer_angle);
  EXPECT_EQ(s.reference_margin, t.reference_margin);
  EXPECT_EQ(s.recovery_time_constant, t.recovery_time_constant);
  EXPECT_EQ(s.steer_lag_share, t.steer_lag_share);
  EXPECT_EQ(s.slip_compensation_time, t.slip_compensation_time);
  EXPECT_EQ(s.align_tolerance, t.align_tolerance);
  EXPECT_EQ(s.finish_position_tolerance, t.finish_position_tolerance);
  EXPECT_EQ(s.finish_heading_tolerance, t.finish_heading_tolerance);
  EXPECT_EQ(s.finish_timeout, t.finish_timeout);
  const sim::Dynamics& d = a.dynamics;
  const sim::Dynamics& e = b.dynamics;
  EXPECT_EQ(d.body_mass, e.body_mass);
  EXPECT_EQ(d.body_height, e.body_height);
  EXPECT_EQ(d.com_height, e.com_height);
  EXPECT_EQ(d.body_yaw_inertia, e.body_yaw_inertia);
  EXPECT_EQ(d.wheel_radius, e.wheel_radius);
  EXPECT_EQ(d.wheel_width, e.wheel_width);
  EXPECT_EQ(d.wheel_mass, e.wheel_mass);
  EXPECT_EQ(d.steer_module_mass, e.steer_module_mass);
  EXPECT_EQ(d.steer_kp, e.steer_kp);
  EXPECT_EQ(d.steer_kv, e.steer_kv);
  EXPECT_EQ(d.steer_torque_max, e.steer_torque_max);
  EXPECT_EQ(d.drive_kv, e.drive_kv);
  EXPECT_EQ(d.drive_torque_max, e.drive_torque_max);
  EXPECT_EQ(d.mu_ground, e.mu_ground);
}

inline std::string readText(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

/// Writes `text` to a fresh file in the test temp dir and returns its path. The name carries
/// the process id: CTest runs each test in its own process, in parallel.
inline std::string writeTemp(const std::string& text, const std::string& stem = "robot") {
  static std::atomic<int> counter{0};
  std::ostringstream name;
  name << stem << "_" << ::getpid() << "_" << counter++ << ".yaml";
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "fourws_config_tests";
  std::filesystem::create_directories(dir);
  const auto p = dir / name.str();
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

}  // namespace fourws::test
