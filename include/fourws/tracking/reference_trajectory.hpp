#pragma once
/// @file reference_trajectory.hpp
/// A timed reference from a path of poses: the constant twist joining each pair of poses, and
/// the fastest speed profile that the robot's limits allow (the time-optimal bound).

#include <vector>

#include <Eigen/Core>

#include "fourws/geometry.hpp"
#include "fourws/icr.hpp"
#include "fourws/pose.hpp"
#include "fourws/tracking/tracker_config.hpp"

namespace fourws::tracking {

/// The reference at one instant.
struct ReferenceSample {
  Pose2 pose;
  Twist twist;  ///< body frame of `pose`
  /// Unit direction of the motion in the chart (vx, vy, omega * p): the ICR of the segment
  /// being driven (or, when stationary, of the segment about to be / last driven).
  Eigen::Vector3d chart{1.0, 0.0, 0.0};
  int segment = 0;
  int leg = 0;
  bool stationary = false;  ///< in a re-steering dwell or after the end
};

/// A stretch of the reference driven without stopping: every wheel keeps its drive branch
/// (forward or backward along its constrained angle). Before each leg the robot stands still
/// for [t_dwell, t_begin] while the wheels turn to `start_delta`.
struct ReferenceLeg {
  int first_segment = 0;
  int last_segment = 0;  ///< inclusive
  double t_dwell = 0.0;
  double t_begin = 0.0;
  double t_end = 0.0;
  PerWheel<double> branch{};       ///< +1 the wheel rolls along delta, -1 against it
  PerWheel<double> start_delta{};  ///< constrained angles of the first segment (kept branch)
};

/// Timed reference trajectory. Between consecutive path poses the body twist is constant (the
/// SE(2) logarithm of the relative pose), so each segment has a constant ICR. Untimed paths get
/// the fastest profile (forward-backward pass, each segment trapezoidal in the largest wheel
/// speed) under, scaled by reference_margin: |V_i| <= v_max, |V_i| |omega| <= mu g (the friction
/// limit V_i <= sqrt(mu g r_i) with r_i = V_i / |omega|, eqs. 44/56), the drive acceleration
/// limit on the largest wheel speed, the steering rate between consecutive segments
/// (each segment lasts at least max_i |delta change| / rate at either end), a stop wherever a
/// wheel's branch must change (a flip, or a cusp) or the angles jump by more than
/// resteer_angle, and a dwell there to re-steer (at a flip, every other wheel whose other
/// branch is in range and would keep it longer, looking up to 400 segments ahead, flips in
/// the same stop instead of stopping again later) (trapezoidal in rate and acceleration). The
/// duration is the time-optimal bound the benchmark compares completion times against.
/// @code
///   auto ref = ReferenceTrajectory::fromPath(poses, TrackerConfig{});
///   ReferenceSample s = ref.sample(1.5);
/// @endcode
class ReferenceTrajectory {
 public:
  /// @param start_delta the robot's steering angles at the start (the first dwell turns them).
  /// @throws std::invalid_argument naming the pose ("poses[3].yaw") for non-finite values, or
  ///   when fewer than two distinct poses remain; config.validate()'s errors.
  static ReferenceTrajectory fromPath(const std::vector<Pose2>& poses,
                                      const TrackerConfig& config,
                                      const PerWheel<double>& start_delta = {});

  /// Follows the given times (strictly increasing, one per pose); no dwells are inserted.
  /// @throws std::invalid_argument naming "times[k]".
  static ReferenceTrajectory fromTimedPath(const std::vector<Pose2>& poses,
                                           const std::vector<double>& times,
                                           const TrackerConfig& config,
                                           const PerWheel<double>& start_delta = {});

  double duration() const { return legs_.back().t_end; }
  ReferenceSample sample(double t) const;
  /// sample() with t clamped to the end of leg `leg` (never looks past a stop).
  ReferenceSample sampleWithinLeg(double t, int leg) const;
  int legAt(double t) const;

  /// The path's distinct poses (segment j joins nodes j and j+1).
  const std::vector<Pose2>& nodes() const { return nodes_; }
  const std::vector<ReferenceLeg>& legs() const { return legs_; }
  int segmentCount() const { return static_cast<int>(segments_.size()); }
  /// Unit-time twist of segment j (integrate(nodes[j], it, 1) = nodes[j+1]).
  const Twist& segmentTwist(int j) const { return segments_[static_cast<std::size_t>(j)].xi; }
  const Eigen::Vector3d& segmentChart(int j) const {
    return segments_[static_cast<std::size_t>(j)].chart;
  }
  int segmentLeg(int j) const { return segments_[static_cast<std::size_t>(j)].leg; }
  /// Largest wheel speed of segment j at time t (m/s), 0 outside the segment.
  double segmentWheelSpeed(int j, double t) const;
  /// Path length of the body origin, m (point turns add nothing).
  double length() const { return length_; }
  const RobotGeometry& geometry() const { return geom_; }

 private:
  struct Segment {
    Twist xi;                 // unit-time twist
    Eigen::Vector3d chart;    // normalised (vx, vy, omega p)
    double ell = 0.0;         // largest wheel travel, m
    double t0 = 0.0;          // start time
    double v0 = 0.0, vp = 0.0, v1 = 0.0, a = 0.0;  // trapezoid in the largest wheel speed
    double t_acc = 0.0, t_cruise = 0.0, t_dec = 0.0;
    int leg = 0;
    double duration() const { return t_acc + t_cruise + t_dec; }
    void progress(double tau, double& s, double& v) const;
  };
  explicit ReferenceTrajectory(const RobotGeometry& g) : geom_(g) {}
  static ReferenceTrajectory build(const std::vector<Pose2>& poses,
                                   const std::vector<double>* times, const TrackerConfig& config,
                                   const PerWheel<double>& start_delta);
  ReferenceSample sampleSegment(int j, double t) const;

  RobotGeometry geom_;
  std::vector<Pose2> nodes_;
  std::vector<Segment> segments_;
  std::vector<ReferenceLeg> legs_;
  double length_ = 0.0;
};

}  // namespace fourws::tracking
