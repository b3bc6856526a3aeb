#pragma once
// An independent audit of a timed reference: the limits re-derived from rigid-body kinematics
// (kinematics.md) on the sampled reference, sharing no formula with
// tracking::ReferenceTrajectory.
#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include "fourws/angles.hpp"
#include "fourws/tracking/reference_trajectory.hpp"

namespace fourws::planning::test {

struct Audit {
  double speed = 0.0, friction = 0.0, accel = 0.0, steer_rate = 0.0;  // worst ratio to the limit
};

// Samples every 2 ms. Wheel velocities from the sampled body twist: V_i = v + omega x P_i.
// Speed |V_i| <= v_max; friction |V_i| |omega| <= mu g (V_i <= sqrt(mu g r_i), r_i = |V_i| / |omega|);
// drive acceleration of the largest wheel speed; steering: each segment's angles (the wheel
// velocity's heading folded into [-pi/2, pi/2]) change at most steer_rate_max times the time
// between the middles of consecutive segments of one leg.
inline Audit audit(const tracking::ReferenceTrajectory& ref, const tracking::TrackerConfig& cfg) {
  using Vec = Eigen::Vector2d;
  const RobotLimits& lim = cfg.limits;
  const double dt = 0.002;
  Audit a;
  std::map<int, std::pair<double, double>> span;  // segment -> first, last moving time
  std::map<int, PerWheel<double>> angle;
  std::map<int, int> leg;
  double prev_top = 0.0;
  for (double t = 0.0; t <= ref.duration(); t += dt) {
    const tracking::ReferenceSample s = ref.sample(t);
    double top = 0.0;
    if (!s.stationary) {
      PerWheel<double> ang{};
      for (int i = 0; i < kWheels; ++i) {
        const Vec& P = cfg.geometry.wheel(i);
        const Vec v(s.twist.vx - s.twist.omega * P.y(), s.twist.vy + s.twist.omega * P.x());
        const double V = v.norm();
        top = std::max(top, V);
        a.speed = std::max(a.speed, V / lim.v_max);
        a.friction = std::max(a.friction, V * std::abs(s.twist.omega) / (lim.mu * lim.g));
        double d = std::atan2(v.y(), v.x());
        if (std::cos(d) < 0.0) d = wrapToPi(d + kPi);
        ang[static_cast<std::size_t>(i)] = d;
      }
      auto it = span.find(s.segment);
      if (it == span.end()) {
        span[s.segment] = {t, t};
        angle[s.segment] = ang;
        leg[s.segment] = s.leg;
      } else {
        it->second.second = t;
      }
    }
    if (t > 0.0) a.accel = std::max(a.accel, std::abs(top - prev_top) / dt / lim.drive_accel_max);
    prev_top = top;
  }
  for (auto it = span.begin(); std::next(it) != span.end(); ++it) {
    const auto nx = std::next(it);
    if (nx->first != it->first + 1 || leg[nx->first] != leg[it->first]) continue;
    const double gap = 0.5 * (nx->second.first + nx->second.second) - 0.5 * (it->second.first + it->second.second);
    for (std::size_t i = 0; i < kWheels; ++i) {
      // Within a leg a wheel keeps its drive branch (the fold above may turn it over near
      // +-pi/2, where the reference's hysteresis does not): the nearer of the two folds.
      double change = std::abs(angle[nx->first][i] - angle[it->first][i]);
      change = std::min(change, kPi - change);
      a.steer_rate = std::max(a.steer_rate, change / (gap + 2.0 * dt) / lim.steer_rate_max);
    }
  }
  return a;
}

inline void expectWithinLimits(const Audit& a, const char* what) {
  EXPECT_LE(a.speed, 1.0 + 1e-6) << what;
  EXPECT_LE(a.friction, 1.0 + 1e-6) << what;
  EXPECT_LE(a.accel, 1.0 + 0.02) << what;  // 2 ms finite differences
  EXPECT_LE(a.steer_rate, 1.0 + 1e-6) << what;
}

}  // namespace fourws::planning::test
