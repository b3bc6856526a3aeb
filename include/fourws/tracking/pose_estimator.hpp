#pragma once
/// @file pose_estimator.hpp
/// The robot's pose between and from localisation fixes: wheel odometry (the least-squares
/// twist of the measured wheel states, kinematics.md "Forward problem") integrated every
/// control step, corrected by pose fixes that arrive late (latency) and noisy. A fix taken at
/// time s is compared with the estimate the robot had at s; a share `fix_gain` of the
/// difference corrects that past estimate, and the correction is carried to now along the
/// odometry recorded since (exact SE(2) arcs). fix_gain = 1 takes every fix as the truth
/// (the fix brought forward by odometry); smaller gains average the fix noise over about
/// 1 / fix_gain fixes and let odometry carry the short-term motion (a complementary filter).
/// In a turn the tyres slip outwards at a speed odometry cannot see (the slip angle grows with
/// the lateral acceleration v omega, so the drift speed with v^2 omega): with
/// `slip_time_constant` > 0 the estimator adds a drift k v^2 omega outwards of the odometry's
/// travel direction and learns the one gain k from the fixes (docs/plant.md "Sensors").
/// What a robot runs in front of Tracker::step; the closed loop (eval::runTracking) runs it on
/// the simulated sensors.
/// @code
///   fourws::tracking::PoseEstimator est(geom, {.fix_gain = 0.1});
///   for (;;) {  // every control period
///     const fourws::Pose2& pose = est.update(t, wheel_angles, wheel_speeds,
///                                            fix_arrived ? &fix : nullptr, fix_time);
///     in.pose = pose;  ...  tracker->step(in, out);
///   }
/// @endcode

#include <vector>

#include "fourws/geometry.hpp"
#include "fourws/icr.hpp"
#include "fourws/pose.hpp"

namespace fourws::tracking {

struct PoseEstimatorOptions {
  /// (0, 1]: the share of a fix's difference from the estimate taken per fix.
  double fix_gain = 1.0;
  /// >= 2: control steps of odometry kept; a fix older than that is ignored (counted).
  int history_steps = 32;
  /// s, >= 0: how fast the cornering drift's gain is learnt from the fixes (a normalised
  /// gradient step per fix, about an integrator with this time constant); 0: no drift model.
  double slip_time_constant = 0.0;
  /// @throws std::invalid_argument naming the field and value.
  void validate() const;
};

class PoseEstimator {
 public:
  /// @throws std::invalid_argument from options.validate().
  explicit PoseEstimator(const RobotGeometry& geom, const PoseEstimatorOptions& options = {});

  /// Forgets every fix and the odometry (the next fix starts the estimate again).
  void reset();

  /// One control step at time t (non-decreasing): the wheel readings (steering angles, rad;
  /// wheel speeds, m/s) whose twist carries the estimate until the next step, and a fix of the
  /// pose taken at fix_t <= t, or none. Until the first fix the estimate is the origin and
  /// initialised() is false. Allocates nothing once the history is full. Non-finite readings
  /// leave the odometry at the previous step's; a non-finite fix is ignored.
  const Pose2& update(double t, const PerWheel<double>& delta, const PerWheel<double>& V,
                      const Pose2* fix = nullptr, double fix_t = 0.0);

  const Pose2& pose() const { return pose_; }
  bool initialised() const { return initialised_; }
  /// Fixes ignored because they were older than the history (or not finite).
  long ignoredFixes() const { return ignored_; }
  /// The learnt drift gain k (s^2/m): the drift speed is k v^2 |omega|, outwards.
  double slipGain() const { return slip_gain_; }
  const PoseEstimatorOptions& options() const { return options_; }

 private:
  struct Entry {
    double t;
    Pose2 pose;   ///< the estimate at t
    Twist twist;  ///< odometry held over [t, the next entry's t], with the drift
    double ux, uy;  ///< the drift per unit gain over that interval (body frame, m/s per s^2/m)
    double sx, sy;  ///< d(estimate at t)/d(gain), world frame (m per s^2/m)
    bool steady;    ///< the turn's v^2 omega near its recent mean (learning only then)
  };
  void applyFix(const Pose2& fix, double fix_t);
  /// Recomputes history_[k]'s pose and drift sensitivity from history_[k - 1]'s (k >= 1).
  void carry(std::size_t k);

  RobotGeometry geom_;
  PoseEstimatorOptions options_;
  std::vector<Entry> history_;  ///< oldest first
  Pose2 pose_;
  bool initialised_ = false;
  long ignored_ = 0;
  double slip_gain_ = 0.0;
  double last_learn_t_ = 0.0;
  double phi_mean_ = 0.0;  ///< v^2 omega of the odometry, its mean over about kSteadyWindow
};

}  // namespace fourws::tracking
