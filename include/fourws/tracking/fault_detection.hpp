#pragma once
/// @file fault_detection.hpp
/// The bounds by which every tracker tells a fault of the robot from ordinary tracking error
/// (FaultMonitor, fault_monitor.hpp); TrackerConfig::faults, the robot file's `tracker.faults`.

#include "fourws/angles.hpp"

namespace fourws::tracking {

struct FaultDetectionSettings {
  bool enabled = true;
  /// Divergence: the measured pose farther than this from the reference path (m, > 0), or its
  /// heading off the path's by more than max_heading_error (rad, in (0, pi]).
  double max_cross_track = 0.25;
  double max_heading_error = degToRad(25.0);
  /// Actuators: a wheel whose measured angle is behind the expected response to its commands
  /// by more than steer_tolerance (rad, > 0) while it turns towards it slower than
  /// steer_stall_rate (rad/s, > 0: a lagging servo still turns, a stuck one does not), or its
  /// measured speed behind by more than speed_tolerance (m/s, > 0), for actuator_time (s, > 0) on
  /// end. The expected steering response is the robot's actuator model (limits.steer_lag_tau,
  /// steer_rate_max, steer_accel_max, the steering range); the expected speed a first-order
  /// lag of drive_response_time (s, > 0) within drive_accel_max.
  double steer_tolerance = degToRad(5.0);
  double steer_stall_rate = 0.3;
  double speed_tolerance = 0.15;
  double actuator_time = 0.1;
  double drive_response_time = 0.05;
  /// A dead drive: a wheel whose measured drive torque (TrackerInput::drive_torque, when
  /// measured) stays below drive_torque_min (N m, > 0) for drive_idle_time (s, > 0) while
  /// another wheel's is above drive_torque_active (N m, > drive_torque_min): the others carry
  /// the load. (A healthy wheel's torque crosses zero too, but not for that long.)
  double drive_torque_min = 0.02;
  double drive_torque_active = 0.5;
  double drive_idle_time = 0.15;
  /// Localisation: no fix in the pose for pose_timeout (s, > 0: TrackerInput::pose_age), or
  /// the pose moving between two steps faster than the wheel odometry explains by more than
  /// pose_jump_speed (m/s, > 0) or pose_jump_yaw_rate (rad/s, > 0).
  double pose_timeout = 0.2;
  double pose_jump_speed = 0.5;
  double pose_jump_yaw_rate = 0.4;
  /// Wheel slip: the pose moving unlike the wheel odometry by more than slip_speed (m/s, > 0,
  /// below pose_jump_speed) for slip_time (s, > 0) on end: the wheels spin or slide on the
  /// ground (answered as a divergence).
  double slip_speed = 0.15;
  double slip_time = 0.2;
  /// @throws std::invalid_argument naming the field (faults.NAME) and value.
  void validate() const;
};

}  // namespace fourws::tracking
