#pragma once
// Cornering slip compensation of the optimizing tracker (internal).
//
// In a turn the tyres carry the lateral force m v omega with a slip angle, so the robot
// drifts outwards at a speed the kinematic program does not model. The recovery's correction
// balances that drift at a steady cross-track offset (circle_1m on MuJoCo, the paper robot:
// 1.3 mm outwards with the short program, 1.4 mm with the receding horizon). The slip speed is
// v times the slip angle, which grows with the lateral acceleration v omega, so the drift
// scales with phi = v^2 omega of the reference; the compensation learns one gain k online and
// aims the program k phi_mean beside the reference (the error it is given is e - k phi_mean),
// which in a steady turn leaves no offset. phi_mean is phi's mean over kSteadyWindow: the
// drift builds with the robot's own lateral acceleration, which follows a step of the
// reference's phi with the steering's lag (measured: aiming at k phi at once was worse at the
// planned paths' corners, docs/metrics.md). k adapts by a normalised gradient on the measured
// cross-track error while the turn is steady (phi within kSteadyShare of its 0.3 s mean:
// at a corner's entry and exit the error comes from the steering's motion, not from slip),
// about as fast as an integrator with time constant `time_constant` would. The gain is the
// robot's (tyres, mass), kept across legs and references; it stops growing where the offset
// reaches kMaxOffset, the offset never exceeds it, and each error counts at most kMaxError.

#include <algorithm>
#include <cmath>

namespace fourws::tracking::detail {

class SlipCompensation {
 public:
  static constexpr double kMaxError = 0.003;      ///< m, the largest error one step learns from
  static constexpr double kMaxOffset = 0.005;     ///< m, the largest aim offset
  static constexpr double kPhiScale = 0.1;        ///< m^2/s^3, phi below this learns slowly
  static constexpr double kSteadyShare = 0.1;     ///< phi within this share of its mean
  static constexpr double kSteadyWindow = 0.3;    ///< s, the mean's time constant

  /// time_constant 0: off (offset() stays 0). dt: the control period (s).
  SlipCompensation(double time_constant, double dt) : time_constant_(time_constant), dt_(dt) {}

  /// One control step: e_cross the measured cross-track error (m, left of the reference's
  /// travel direction positive), phi = v^2 omega of the reference now (m^2/s^3; 0 where it
  /// stands). Returns the aim offset k phi_mean (m; 0 where phi is 0).
  double update(double e_cross, double phi) {
    offset_ = 0.0;
    if (!(time_constant_ > 0.0) || !std::isfinite(e_cross) || !std::isfinite(phi)) return offset_;
    phi_mean_ += (phi - phi_mean_) * (1.0 - std::exp(-dt_ / kSteadyWindow));
    const double a = std::abs(phi);
    if (a <= 0.0) return offset_;
    if (std::abs(phi - phi_mean_) <= kSteadyShare * a) {
      const double e = std::clamp(e_cross, -kMaxError, kMaxError);
      gain_ += dt_ / time_constant_ * phi / (kPhiScale * kPhiScale + phi * phi) * e;
      gain_ = std::clamp(gain_, -kMaxOffset / a, kMaxOffset / a);  // no windup
    }
    offset_ = std::clamp(gain_ * phi_mean_, -kMaxOffset, kMaxOffset);
    return offset_;
  }
  double offset() const { return offset_; }
  double gain() const { return gain_; }
  void reset() { gain_ = phi_mean_ = offset_ = 0.0; }

 private:
  double time_constant_, dt_;
  double gain_ = 0.0, phi_mean_ = 0.0, offset_ = 0.0;
};

}  // namespace fourws::tracking::detail
