#include "fourws/tracking/fault_monitor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fourws/forward.hpp"
#include "fourws/tracking/tracker.hpp"
#include "tracking_validation.hpp"

namespace fourws::tracking {

void FaultDetectionSettings::validate() const {
  detail::requireFinitePositive("faults.max_cross_track", max_cross_track);
  if (!std::isfinite(max_heading_error) || !(max_heading_error > 0.0) || max_heading_error > kPi)
    detail::invalid("faults.max_heading_error", max_heading_error, "in (0, pi] rad");
  detail::requireFinitePositive("faults.steer_tolerance", steer_tolerance);
  detail::requireFinitePositive("faults.steer_stall_rate", steer_stall_rate);
  detail::requireFinitePositive("faults.speed_tolerance", speed_tolerance);
  detail::requireFinitePositive("faults.actuator_time", actuator_time);
  detail::requireFinitePositive("faults.drive_response_time", drive_response_time);
  detail::requireFinitePositive("faults.pose_timeout", pose_timeout);
  detail::requireFinitePositive("faults.pose_jump_speed", pose_jump_speed);
  detail::requireFinitePositive("faults.pose_jump_yaw_rate", pose_jump_yaw_rate);
  detail::requireFinitePositive("faults.drive_torque_min", drive_torque_min);
  detail::requireFinitePositive("faults.drive_idle_time", drive_idle_time);
  if (!std::isfinite(drive_torque_active) || !(drive_torque_active > drive_torque_min))
    detail::invalid("faults.drive_torque_active", drive_torque_active,
                    "finite and > faults.drive_torque_min");
  if (!std::isfinite(slip_speed) || !(slip_speed > 0.0) || !(slip_speed < pose_jump_speed))
    detail::invalid("faults.slip_speed", slip_speed, "> 0 and < faults.pose_jump_speed");
  detail::requireFinitePositive("faults.slip_time", slip_time);
}

const char* toString(FaultCause cause) {
  switch (cause) {
    case FaultCause::None: return "none";
    case FaultCause::Localization: return "localization";
    case FaultCause::Actuator: return "actuator";
    case FaultCause::Diverged: return "diverged";
  }
  return "unknown";
}

FaultMonitor::FaultMonitor(const TrackerConfig& config, std::vector<Pose2> path)
    : config_(config), progress_(std::move(path), config.geometry.p()) {
  config_.faults.validate();
}

void FaultMonitor::setPath(std::vector<Pose2> path) {
  progress_ = PathProgress(std::move(path), config_.geometry.p());
}

void FaultMonitor::reset() {
  progress_ = PathProgress(progress_.nodes(), config_.geometry.p());
  started_ = false;
  steer_off_for_ = {};
  speed_off_for_ = {};
  torque_off_for_ = {};
  slip_for_ = 0.0;
  diagnosis_ = {};
}

double FaultMonitor::distanceToPath(const Pose2& pose) const {
  const std::vector<Pose2>& n = progress_.nodes();
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < n.size(); ++i) {
    const double dx = n[i + 1].x - n[i].x, dy = n[i + 1].y - n[i].y;
    const double l2 = dx * dx + dy * dy;
    const double u =
        l2 > 0.0 ? std::clamp(((pose.x - n[i].x) * dx + (pose.y - n[i].y) * dy) / l2, 0.0, 1.0) : 0.0;
    best = std::min(best, std::hypot(pose.x - n[i].x - u * dx, pose.y - n[i].y - u * dy));
  }
  return best;
}

FaultCause FaultMonitor::trip(FaultCause cause, const char* check, int wheel, double value,
                              double bound, double t) {
  diagnosis_ = {cause, check, wheel, value, bound, t};
  return cause;
}

FaultCause FaultMonitor::check(const TrackerInput& in, const WheelCommands& previous) {
  const FaultDetectionSettings& s = config_.faults;
  const Twist odometry = twistFromWheels(config_.geometry, in.delta, in.V).twist;
  const PathProgress::Projection pr = progress_.update(in.pose);
  if (!started_) {
    started_ = true;
    t_prev_ = in.t;
    pose_prev_ = in.pose;
    odometry_prev_ = odometry;
    delta_expected_ = in.delta;
    rate_expected_ = {};
    V_expected_ = in.V;
    return FaultCause::None;
  }
  const double dt = in.t - t_prev_;
  FaultCause found = FaultCause::None;

  // Localisation: a stale fix, or motion the odometry of both ends of the step cannot explain.
  if (in.pose_age > s.pose_timeout) {
    found = trip(FaultCause::Localization, "pose_age", -1, in.pose_age, s.pose_timeout, in.t);
  } else if (dt > 1e-6) {
    const double vx = 0.5 * (odometry.vx + odometry_prev_.vx);
    const double vy = 0.5 * (odometry.vy + odometry_prev_.vy);
    const double w = 0.5 * (odometry.omega + odometry_prev_.omega);
    const double yaw_mid = pose_prev_.yaw + 0.5 * w * dt;
    const double px = (std::cos(yaw_mid) * vx - std::sin(yaw_mid) * vy) * dt;
    const double py = (std::sin(yaw_mid) * vx + std::cos(yaw_mid) * vy) * dt;
    const double speed =
        std::hypot(in.pose.x - pose_prev_.x - px, in.pose.y - pose_prev_.y - py) / dt;
    const double yaw_rate = std::abs(angleDiff(in.pose.yaw, pose_prev_.yaw) - w * dt) / dt;
    slip_for_ = speed > s.slip_speed ? slip_for_ + dt : 0.0;
    if (speed > s.pose_jump_speed)
      found = trip(FaultCause::Localization, "pose_jump_speed", -1, speed, s.pose_jump_speed, in.t);
    else if (yaw_rate > s.pose_jump_yaw_rate)
      found = trip(FaultCause::Localization, "pose_jump_yaw_rate", -1, yaw_rate,
                   s.pose_jump_yaw_rate, in.t);
  }

  // Actuators: each wheel against the first-order response to the commands sent so far.
  if (dt > 0.0) {
    const RobotLimits& lim = config_.limits;
    const int substeps = std::max(1, static_cast<int>(std::ceil(dt / 1e-3 - 1e-9)));
    const double h = dt / substeps;
    // The lag's exact rate over a sub-step: (1 - exp(-h / tau)) / h per unit of error.
    const double lag_rate =
        lim.steer_lag_tau > 0.0 ? -std::expm1(-h / lim.steer_lag_tau) / h : 1.0 / h;
    const double a_drive = 1.0 - std::exp(-dt / s.drive_response_time);
    const double dv = lim.drive_accel_max * dt;
    for (std::size_t k = 0; k < kWheels; ++k) {
      // The steering as the robot's actuator model moves it (sim::ActuatorModel's documented
      // behaviour, at the control period): towards the command inside the mechanical range
      // with the first-order lag, capped by the rate limit and by the rate from which it can
      // still brake to the target, then within the acceleration limit.
      // Sub-steps of at most 1 ms, as the simulated motors move.
      const double target = std::clamp(previous.delta[k], lim.steer_min, lim.steer_max);
      const double a = lim.steer_accel_max;
      for (int j = 0; j < substeps; ++j) {
        const double e = target - delta_expected_[k];
        const double brake = -0.5 * a * h + std::sqrt(0.25 * a * a * h * h + 2.0 * a * std::abs(e));
        const double want =
            std::copysign(std::min({lag_rate * std::abs(e), lim.steer_rate_max, brake}), e);
        rate_expected_[k] += std::clamp(want - rate_expected_[k], -a * h, a * h);
        delta_expected_[k] = std::clamp(delta_expected_[k] + rate_expected_[k] * h,
                                        lim.steer_min, lim.steer_max);
      }
      V_expected_[k] += std::clamp(a_drive * (previous.V[k] - V_expected_[k]), -dv, dv);
      const double steer_off = std::abs(angleDiff(in.delta[k], delta_expected_[k]));
      const double speed_off = std::abs(in.V[k] - V_expected_[k]);
      // Behind the expected response (not ahead: faster motors are no fault) and not catching
      // up: a wheel that lags its command (a servo short of torque) still turns towards it, a
      // stuck one does not.
      const double behind = angleDiff(delta_expected_[k], in.delta[k]);
      const bool steer_behind = behind * angleDiff(previous.delta[k], in.delta[k]) > 0.0;
      const double towards = in.delta_rate[k] * (behind >= 0.0 ? 1.0 : -1.0);
      const bool steer_stalled =
          steer_off > s.steer_tolerance && steer_behind && towards < s.steer_stall_rate;
      steer_off_for_[k] = steer_stalled ? steer_off_for_[k] + dt : 0.0;
      const bool speed_behind =
          (V_expected_[k] - in.V[k]) * (previous.V[k] - in.V[k]) > 0.0;
      speed_off_for_[k] =
          speed_off > s.speed_tolerance && speed_behind ? speed_off_for_[k] + dt : 0.0;
      if (found != FaultCause::None) continue;
      if (steer_off_for_[k] >= s.actuator_time - 1e-9)
        found = trip(FaultCause::Actuator, "steer_following", static_cast<int>(k), steer_off,
                     s.steer_tolerance, in.t);
      else if (speed_off_for_[k] >= s.actuator_time - 1e-9)
        found = trip(FaultCause::Actuator, "speed_following", static_cast<int>(k), speed_off,
                     s.speed_tolerance, in.t);
    }
  }

  // A dead drive: no torque while another wheel carries load (skipped when not measured).
  bool torques = true;
  double busiest = 0.0;
  for (double tq : in.drive_torque) {
    torques = torques && std::isfinite(tq);
    busiest = std::max(busiest, std::abs(tq));
  }
  if (torques && dt > 0.0)
    for (std::size_t k = 0; k < kWheels; ++k) {
      const bool idle = std::abs(in.drive_torque[k]) < s.drive_torque_min &&
                        busiest > s.drive_torque_active;
      torque_off_for_[k] = idle ? torque_off_for_[k] + dt : 0.0;
      if (found == FaultCause::None && torque_off_for_[k] >= s.drive_idle_time - 1e-9)
        found = trip(FaultCause::Actuator, "drive_torque", static_cast<int>(k),
                     std::abs(in.drive_torque[k]), s.drive_torque_min, in.t);
    }

  // Divergence: wheel slip, then the path.
  if (found == FaultCause::None && slip_for_ >= s.slip_time - 1e-9)
    found = trip(FaultCause::Diverged, "wheel_slip", -1, slip_for_, s.slip_time, in.t);
  if (found == FaultCause::None) {
    // Off the path: the distance to its nearest point anywhere (the windowed progress can fall
    // behind a robot that started off the path; searched only when the window finds none near,
    // since it can only be nearer); the heading against the progress's point.
    const double off =
        pr.distance > s.max_cross_track ? std::min(pr.distance, distanceToPath(in.pose)) : pr.distance;
    if (off > s.max_cross_track)
      found = trip(FaultCause::Diverged, "cross_track", -1, off, s.max_cross_track, in.t);
    else if (pr.distance <= s.max_cross_track &&
             std::abs(pr.heading_error) > s.max_heading_error)
      found = trip(FaultCause::Diverged, "heading_error", -1, std::abs(pr.heading_error),
                   s.max_heading_error, in.t);
  }

  t_prev_ = in.t;
  pose_prev_ = in.pose;
  odometry_prev_ = odometry;
  return found;
}

}  // namespace fourws::tracking
