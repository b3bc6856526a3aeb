#include "fourws/tracking/tracker_config.hpp"

#include "tracking_validation.hpp"

namespace fourws::tracking {

void TrackerWeights::validate() const {
  detail::requireFiniteNonNegative("weights.cross_track", cross_track);
  detail::requireFiniteNonNegative("weights.along_track", along_track);
  detail::requireFiniteNonNegative("weights.heading", heading);
  detail::requireFiniteNonNegative("weights.twist", twist);
  detail::requireFiniteNonNegative("weights.icr", icr);
  detail::requireFiniteNonNegative("weights.icr_change", icr_change);
  detail::requireFiniteNonNegative("weights.steering", steering);
  detail::requireFiniteNonNegative("weights.terminal", terminal);
  if (cross_track + along_track + heading == 0.0)
    detail::invalid("weights.cross_track", cross_track,
                    "> 0 when along_track and heading are 0 (nothing would be tracked)");
}

void SolverSettings::validate() const {
  if (horizon < 1 || horizon > 6)
    detail::invalid("solver.horizon", static_cast<double>(horizon), "an integer in [1, 6]");
  detail::requireFinitePositive("solver.horizon_step", horizon_step);
  if (horizon_steps != 0 && (horizon_steps < 2 || horizon_steps > 100))
    detail::invalid("solver.horizon_steps", static_cast<double>(horizon_steps),
                    "0 (off) or an integer in [2, 100]");
  if (nlopt_horizon_steps != 0 && (nlopt_horizon_steps < 2 || nlopt_horizon_steps > 100))
    detail::invalid("solver.nlopt_horizon_steps", static_cast<double>(nlopt_horizon_steps),
                    "0 (off) or an integer in [2, 100]");
  detail::requireFinitePositive("solver.horizon_dt", horizon_dt);
  if (max_iterations < 1)
    detail::invalid("solver.max_iterations", static_cast<double>(max_iterations), ">= 1");
  detail::requireFinitePositive("solver.max_cpu_time", max_cpu_time);
  detail::requireFinitePositive("solver.radius_min", radius_min);
  detail::requireFinitePositive("solver.radius_max", radius_max);
  if (!(radius_max > radius_min))
    detail::invalid("solver.radius_max", radius_max, "> solver.radius_min");
}

namespace {
int recedingSteps(const TrackerConfig& c, SolverKind s) {
  return s == SolverKind::Nlopt ? c.solver.nlopt_horizon_steps : c.solver.horizon_steps;
}
}  // namespace

int horizonSteps(const TrackerConfig& c, SolverKind s) {
  const int n = recedingSteps(c, s);
  return n > 0 ? n : c.solver.horizon;
}

double horizonSeconds(const TrackerConfig& c, SolverKind s) {
  const double later = recedingSteps(c, s) > 0 ? c.solver.horizon_dt : c.solver.horizon_step;
  return c.dt + (horizonSteps(c, s) - 1) * later;
}

void TrackerConfig::validate() const {
  limits.validate();
  // A tracker plans with its limits: every one must be finite (RobotLimits allows +inf, "no
  // limit", for saturation and for ideal plants).
  detail::requireFinitePositive("limits.v_max", limits.v_max);
  detail::requireFinitePositive("limits.mu", limits.mu);
  detail::requireFinitePositive("limits.steer_rate_max", limits.steer_rate_max);
  detail::requireFinitePositive("limits.steer_accel_max", limits.steer_accel_max);
  detail::requireFinitePositive("limits.drive_accel_max", limits.drive_accel_max);
  detail::requireRange("dt", dt, 1e-4, 1.0, "in [1e-4, 1] s");
  weights.validate();
  solver.validate();
  detail::requireRange("flip_hysteresis", flip_hysteresis, 0.0, 0.3, "in [0, 0.3] rad");
  if (std::isnan(flip_drift) || flip_drift < 0.0) detail::invalid("flip_drift", flip_drift, ">= 0 m (+inf: off)");
  if (!std::isfinite(resteer_angle) || !(resteer_angle > 0.0) || resteer_angle > kPi)
    detail::invalid("resteer_angle", resteer_angle, "in (0, pi] rad");
  if (!std::isfinite(reference_margin) || !(reference_margin > 0.0) || reference_margin > 1.0)
    detail::invalid("reference_margin", reference_margin, "in (0, 1]");
  detail::requireRange("recovery_time_constant", recovery_time_constant, 0.0, 10.0,
                       "in [0, 10] s");
  detail::requireRange("steer_lag_share", steer_lag_share, 0.0, 1.0, "in [0, 1]");
  detail::requireRange("slip_compensation_time", slip_compensation_time, 0.0, 100.0,
                       "in [0, 100] s (0: off)");
  detail::requireFinitePositive("align_tolerance", align_tolerance);
  detail::requireFinitePositive("finish_position_tolerance", finish_position_tolerance);
  detail::requireFinitePositive("finish_heading_tolerance", finish_heading_tolerance);
  detail::requireFiniteNonNegative("finish_timeout", finish_timeout);
  faults.validate();
}

}  // namespace fourws::tracking
