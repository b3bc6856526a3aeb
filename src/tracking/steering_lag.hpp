#pragma once
// The steering lag as both optimizing programs predict it (internal; step_problem.hpp,
// horizon_problem.hpp): the wheels' motion, a unit chart, follows the commanded chart with a
// first-order lag tau (TrackerConfig::steer_lag_share * limits.steer_lag_tau).

#include <cmath>

#include <Eigen/Core>

namespace fourws::tracking::detail {

/// Of a step of h s: the share of the way to its command the lag covers by the step's end,
/// 1 - exp(-h / tau), and its mean over the step, 1 - tau (1 - exp(-h / tau)) / h.
struct LagShares {
  double end = 1.0, mean = 1.0;
};
inline LagShares lagShares(double h, double tau) {
  const double g = -std::expm1(-h / tau);
  return {g, 1.0 - tau * g / h};
}

/// The wheels' motion one step of share g on towards the command (unit charts; the command
/// taken in the motion's hemisphere, as c and -c with -s are one motion).
inline Eigen::Vector3d lagTowards(const Eigen::Vector3d& motion, const Eigen::Vector3d& command, double g) {
  const Eigen::Vector3d c = command.dot(motion) < 0.0 ? Eigen::Vector3d(-command) : command;
  const Eigen::Vector3d a = motion + g * (c - motion);
  return a.norm() > 1e-9 ? Eigen::Vector3d(a.normalized()) : motion;
}

/// The wheels' motion scaled onto a step's chart plane (plane . out = 1), as that step's
/// command is; false where the plane is too steep to it (the lag is then left out).
inline bool lagOnPlane(const Eigen::Vector3d& plane, const Eigen::Vector3d& motion, Eigen::Vector3d& out) {
  const double dn = plane.dot(motion);
  if (!(std::abs(dn) > 0.2)) return false;
  out = motion / dn;
  return true;
}

}  // namespace fourws::tracking::detail
