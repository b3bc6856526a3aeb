#pragma once
/// @file fault_monitor.hpp
/// Tells a fault of the robot from ordinary tracking error, from what a tracker is given (its
/// input and its own previous commands), by the bounds of FaultDetectionSettings:
/// - localisation: the pose's newest fix older than pose_timeout, or the pose moving between
///   two steps in a way the wheel odometry of both steps cannot explain (a jump);
/// - actuators: a wheel's measured angle or speed off the expected response to its commands
///   (a first-order lag) beyond its tolerance for actuator_time, or its drive delivering no
///   torque while the others carry the load;
/// - wheel slip: the pose moving unlike the odometry for slip_time (a divergence);
/// - divergence: the pose off the reference path (nearest point, PathProgress) beyond
///   max_cross_track or max_heading_error.
/// Every Tracker runs one (Tracker::step): on a fault it brakes the robot to a stop within the
/// limits, holding the steering, and answers the fault's error result from then on.

#include <vector>

#include "fourws/geometry.hpp"
#include "fourws/maneuver.hpp"
#include "fourws/pose.hpp"
#include "fourws/tracking/path_progress.hpp"
#include "fourws/tracking/tracker_config.hpp"

namespace fourws::tracking {

struct TrackerInput;

enum class FaultCause { None, Localization, Actuator, Diverged };
const char* toString(FaultCause cause);

/// What tripped a monitor: which check, the wheel (0..3; -1 when not a wheel's), the measured
/// value and the bound it passed.
struct FaultDiagnosis {
  FaultCause cause = FaultCause::None;
  /// "pose_age", "pose_jump_speed", "pose_jump_yaw_rate", "steer_following",
  /// "speed_following", "drive_torque", "wheel_slip", "cross_track", "heading_error"; ""
  /// when none.
  const char* check = "";
  int wheel = -1;
  double value = 0.0, bound = 0.0;
  double t = 0.0;  ///< the input's t when it tripped
};

class FaultMonitor {
 public:
  /// @throws std::invalid_argument from config.faults.validate() or a path of < 2 poses.
  FaultMonitor(const TrackerConfig& config, std::vector<Pose2> path);

  /// A new reference path; the actuator and localisation state is kept.
  void setPath(std::vector<Pose2> path);
  /// Forgets everything (the next check starts over).
  void reset();

  /// Checks one control step's input (finite; the caller answers non-finite input itself)
  /// against the commands sent before it: `previous` is the command of the previous step
  /// (ignored on the first check). Returns the cause found this step, None if all is well;
  /// does not latch (the tracker does). Allocates nothing.
  FaultCause check(const TrackerInput& in, const WheelCommands& previous);
  const FaultDiagnosis& diagnosis() const { return diagnosis_; }
  const TrackerConfig& config() const { return config_; }

 private:
  FaultCause trip(FaultCause cause, const char* check, int wheel, double value, double bound,
                  double t);
  double distanceToPath(const Pose2& pose) const;

  TrackerConfig config_;
  PathProgress progress_;
  bool started_ = false;
  double t_prev_ = 0.0;
  Pose2 pose_prev_;
  Twist odometry_prev_;
  PerWheel<double> delta_expected_{}, rate_expected_{}, V_expected_{};
  PerWheel<double> steer_off_for_{}, speed_off_for_{}, torque_off_for_{};
  double slip_for_ = 0.0;
  FaultDiagnosis diagnosis_;
};

}  // namespace fourws::tracking
