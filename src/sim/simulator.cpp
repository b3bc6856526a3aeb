#include "fourws/sim/simulator.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "fourws/forward.hpp"
#include "sim_validation.hpp"

namespace fourws::sim {

Simulator::Simulator(const RobotGeometry& geom, const ActuatorModel& act,
                     const SimulatorOptions& opt, const Pose2& start,
                     const PerWheel<double>& start_delta)
    : geom_(geom), actuators_(act, opt.seed), opt_(opt) {
  detail::requireFinitePositive("internal_dt", opt_.internal_dt);
  detail::requireStart(start, start_delta, actuators_.model());
  state_.pose = {start.x, start.y, wrapToPi(start.yaw)};
  for (std::size_t k = 0; k < kWheels; ++k) state_.wheels[k].delta = start_delta[k];
}

void Simulator::step(const WheelCommands& cmd, double control_dt) {
  step(cmd.delta, cmd.V, control_dt);
}

void Simulator::step(const PerWheel<double>& delta_cmd, const PerWheel<double>& V_cmd,
                     double control_dt) {
  detail::requireFinitePositive("control_dt", control_dt);
  actuators_.setCommand(delta_cmd, V_cmd);  // targets: command + bias + noise, within limits

  // Internal steps of equal length h <= internal_dt covering control_dt exactly.
  const double n_real = std::ceil(control_dt / opt_.internal_dt * (1.0 - 1e-12));
  const long n = std::max(1L, static_cast<long>(n_real));
  const double h = control_dt / static_cast<double>(n);

  PerWheel<double> delta{}, V{};
  double slip_max = 0.0;
  for (long s = 0; s < n; ++s) {
    actuators_.advance(state_.wheels, h);
    for (std::size_t k = 0; k < kWheels; ++k) {
      if (faults_.steer_stuck[k]) state_.wheels[k] = {stuck_delta_[k], 0.0, state_.wheels[k].V};
      delta[k] = state_.wheels[k].delta;
      V[k] = state_.wheels[k].V;
    }
    // Body motion: least-squares twist of the actual wheel states; residual = slip.
    const TwistEstimate est = anyDriveLost() ? freeWheelTwist() : twistFromWheels(geom_, delta, V);
    state_.pose = integrate(state_.pose, est.twist, h);  // exact SE(2) arc
    state_.twist = est.twist;
    state_.slip_residual = est.residual;
    slip_max = std::max(slip_max, est.residual);
  }
  state_.slip_residual_max = slip_max;
  state_.t += control_dt;
}

bool Simulator::anyDriveLost() const {
  for (bool lost : faults_.drive_lost)
    if (lost) return true;
  return false;
}

void Simulator::setFaults(const PlantFaults& faults) {
  faults.validate();
  if (faults.friction_scale != 1.0)
    detail::invalid("friction_scale", faults.friction_scale,
                    "1 on the kinematic plant (it has no friction; slippery needs mujoco)");
  for (std::size_t k = 0; k < kWheels; ++k)
    if (faults.steer_stuck[k] && !faults_.steer_stuck[k]) stuck_delta_[k] = state_.wheels[k].delta;
  faults_ = faults;
}

TwistEstimate Simulator::freeWheelTwist() {
  // Rows per wheel in its own frame: along the heading V_i = u_i . v(P_i) (driven wheels only),
  // across it 0 = n_i . v(P_i), with v(P) = (vx - omega y, vy + omega x).
  Eigen::Matrix<double, 8, 3> A = Eigen::Matrix<double, 8, 3>::Zero();
  Eigen::Matrix<double, 8, 1> b = Eigen::Matrix<double, 8, 1>::Zero();
  for (std::size_t k = 0; k < kWheels; ++k) {
    const Eigen::Vector2d P = geom_.wheel(static_cast<int>(k));
    const double c = std::cos(state_.wheels[k].delta), s = std::sin(state_.wheels[k].delta);
    const auto r = static_cast<Eigen::Index>(2 * k);
    if (!faults_.drive_lost[k]) {
      A.row(r) << c, s, -c * P.y() + s * P.x();
      b(r) = state_.wheels[k].V;
    }
    A.row(r + 1) << -s, c, s * P.y() + c * P.x();
  }
  const Eigen::Vector3d x = A.colPivHouseholderQr().solve(b);
  TwistEstimate est;
  est.twist = Twist{x(0), x(1), x(2)};
  double sum = 0.0;
  for (std::size_t k = 0; k < kWheels; ++k) {
    const Eigen::Vector2d P = geom_.wheel(static_cast<int>(k));
    const double c = std::cos(state_.wheels[k].delta), s = std::sin(state_.wheels[k].delta);
    const double along = c * x(0) + s * x(1) + (-c * P.y() + s * P.x()) * x(2);
    const double across = -s * x(0) + c * x(1) + (s * P.y() + c * P.x()) * x(2);
    if (faults_.drive_lost[k]) state_.wheels[k].V = along;  // rolls with the body
    const double e_along = state_.wheels[k].V - along;
    sum += e_along * e_along + across * across;
  }
  est.residual = std::sqrt(sum / kWheels);
  return est;
}

}  // namespace fourws::sim
