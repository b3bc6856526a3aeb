// Writes a RobotConfig as a complete robot file (docs/robot-config.md).
#include <cmath>
#include <sstream>
#include <string>

#include "fourws/config/robot_config.hpp"
#include "yaml_fields.hpp"

namespace fourws {
namespace {

std::string num(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  return config::detail::formatNumber(v);  // shortest text that reads back exactly
}

// A YAML double-quoted scalar.
std::string quoted(const std::string& s) {
  std::ostringstream os;
  os << '"';
  for (const char c : s) {
    if (c == '"' || c == '\\') os << '\\';
    os << c;
  }
  os << '"';
  return os.str();
}

}  // namespace

std::string robotConfigToYaml(const RobotConfig& c) {
  const auto& l = c.limits;
  const auto& m = c.motors;
  const auto& t = c.tuning;
  std::ostringstream y;
  y << "# fourws robot file (docs/robot-config.md), written by robotConfigToYaml\n"
    << "name: " << quoted(c.name) << "\n"
    << "L: " << num(c.geometry.L()) << "\n"
    << "W: " << num(c.geometry.W()) << "\n"
    << "footprint:\n"
    << "  length: " << num(c.footprint.length()) << "\n"
    << "  width: " << num(c.footprint.width()) << "\n"
    << "  margin: " << num(c.footprint.margin()) << "\n"
    << "v_max: " << num(l.v_max) << "\n"
    << "mu: " << num(l.mu) << "\n"
    << "g: " << num(l.g) << "\n"
    << "steer_rate_max: " << num(l.steer_rate_max) << "\n"
    << "steer_accel_max: " << num(l.steer_accel_max) << "\n"
    << "drive_accel_max: " << num(l.drive_accel_max) << "\n"
    << "steer_range: [" << num(l.steer_min) << ", " << num(l.steer_max) << "]\n"
    << "actuators:\n"
    << "  preset: default  # every key below overrides it\n"
    << "  steer_lag_tau: " << num(l.steer_lag_tau) << "\n"
    << "  drive_speed_max: " << num(m.drive_speed_max) << "\n"
    << "  steer_bias: [" << num(m.steer_bias[0]) << ", " << num(m.steer_bias[1]) << ", "
    << num(m.steer_bias[2]) << ", " << num(m.steer_bias[3]) << "]\n"
    << "  steer_bias_sigma: " << num(m.steer_bias_sigma) << "\n"
    << "  steer_noise_sigma: " << num(m.steer_noise_sigma) << "\n"
    << "  speed_noise_sigma: " << num(m.speed_noise_sigma) << "\n"
    << "tracker:\n"
    << "  dt: " << num(t.dt) << "\n"
    << "  weights:\n"
    << "    cross_track: " << num(t.weights.cross_track) << "\n"
    << "    along_track: " << num(t.weights.along_track) << "\n"
    << "    heading: " << num(t.weights.heading) << "\n"
    << "    twist: " << num(t.weights.twist) << "\n"
    << "    icr: " << num(t.weights.icr) << "\n"
    << "    icr_change: " << num(t.weights.icr_change) << "\n"
    << "    steering: " << num(t.weights.steering) << "\n"
    << "    terminal: " << num(t.weights.terminal) << "\n"
    << "  solver:\n"
    << "    horizon: " << t.solver.horizon << "\n"
    << "    horizon_step: " << num(t.solver.horizon_step) << "\n"
    << "    horizon_steps: " << t.solver.horizon_steps << "\n"
    << "    horizon_dt: " << num(t.solver.horizon_dt) << "\n"
    << "    nlopt_horizon_steps: " << t.solver.nlopt_horizon_steps << "\n"
    << "    max_iterations: " << t.solver.max_iterations << "\n"
    << "    max_cpu_time: " << num(t.solver.max_cpu_time) << "\n"
    << "  flip_hysteresis: " << num(t.flip_hysteresis) << "\n"
    << "  flip_drift: " << num(t.flip_drift) << "\n"
    << "  resteer_angle: " << num(t.resteer_angle) << "\n"
    << "  reference_margin: " << num(t.reference_margin) << "\n"
    << "  recovery_time_constant: " << num(t.recovery_time_constant) << "\n"
    << "  steer_lag_share: " << num(t.steer_lag_share) << "\n"
    << "  slip_compensation_time: " << num(t.slip_compensation_time) << "\n"
    << "  align_tolerance: " << num(t.align_tolerance) << "\n"
    << "  finish_position_tolerance: " << num(t.finish_position_tolerance) << "\n"
    << "  finish_heading_tolerance: " << num(t.finish_heading_tolerance) << "\n"
    << "  finish_timeout: " << num(t.finish_timeout) << "\n"
    << "  faults:\n"
    << "    enabled: " << (t.faults.enabled ? "true" : "false") << "\n"
    << "    max_cross_track: " << num(t.faults.max_cross_track) << "\n"
    << "    max_heading_error: " << num(t.faults.max_heading_error) << "\n"
    << "    steer_tolerance: " << num(t.faults.steer_tolerance) << "\n"
    << "    steer_stall_rate: " << num(t.faults.steer_stall_rate) << "\n"
    << "    speed_tolerance: " << num(t.faults.speed_tolerance) << "\n"
    << "    actuator_time: " << num(t.faults.actuator_time) << "\n"
    << "    drive_response_time: " << num(t.faults.drive_response_time) << "\n"
    << "    drive_torque_min: " << num(t.faults.drive_torque_min) << "\n"
    << "    drive_torque_active: " << num(t.faults.drive_torque_active) << "\n"
    << "    drive_idle_time: " << num(t.faults.drive_idle_time) << "\n"
    << "    pose_timeout: " << num(t.faults.pose_timeout) << "\n"
    << "    pose_jump_speed: " << num(t.faults.pose_jump_speed) << "\n"
    << "    pose_jump_yaw_rate: " << num(t.faults.pose_jump_yaw_rate) << "\n"
    << "    slip_speed: " << num(t.faults.slip_speed) << "\n"
    << "    slip_time: " << num(t.faults.slip_time) << "\n";
  const auto& d = c.dynamics;
  y << "dynamics:\n"
    << "  body_mass: " << num(d.body_mass) << "\n"
    << "  body_height: " << num(d.body_height) << "\n"
    << "  com_height: " << num(d.com_height) << "\n";
  if (d.body_yaw_inertia) y << "  body_yaw_inertia: " << num(*d.body_yaw_inertia) << "\n";
  y << "  wheel_radius: " << num(d.wheel_radius) << "\n"
    << "  wheel_width: " << num(d.wheel_width) << "\n"
    << "  wheel_mass: " << num(d.wheel_mass) << "\n"
    << "  steer_module_mass: " << num(d.steer_module_mass) << "\n"
    << "  steer_kp: " << num(d.steer_kp) << "\n"
    << "  steer_kv: " << num(d.steer_kv) << "\n"
    << "  steer_torque_max: " << num(d.steer_torque_max) << "\n"
    << "  drive_kv: " << num(d.drive_kv) << "\n"
    << "  drive_torque_max: " << num(d.drive_torque_max) << "\n"
    << "  mu_ground: " << num(d.mu_ground) << "\n";
  return y.str();
}

}  // namespace fourws
