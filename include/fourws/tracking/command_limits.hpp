#pragma once
/// @file command_limits.hpp
/// The limits every emitted wheel command must meet, how to check them and how to enforce them.
///
/// For wheel i, with the previous command (delta_p, V_p) and the actual angle delta_a:
///   range     delta_i in [commandMin, commandMax] (RobotLimits: the constrained algorithm's
///             [-pi/2, pi/2] within the mechanical steering range)
///   speed     |V_i| <= v_max                           (eq. 44/56)
///   friction  |V_i| <= sqrt(mu g r_i)                  (eq. 44/56; r_i of the command)
///   rate      |delta_i - delta_p| <= steer_rate_max dt
///   lead      |delta_i - delta_a| <= steer_rate_max (dt + steer_lag_tau)
///   accel     |V_i - V_p| <= drive_accel_max dt
///   steer_accel |(delta_i - delta_p) - w_p dt| <= steer_accel_max dt^2, w_p the previous
///             command's steering rate (delta_p minus the command before it, over dt)

#include "fourws/maneuver.hpp"
#include "fourws/tracking/tracker_config.hpp"

namespace fourws::tracking {

struct LimitCheck {
  bool range = true, speed = true, friction = true, rate = true, lead = true, accel = true;
  bool steer_accel = true;
  bool ok() const { return range && speed && friction && rate && lead && accel && steer_accel; }
};

/// An interval of steering angles, lo <= hi (rad).
struct SteeringArc {
  double lo = 0.0, hi = 0.0;
};

/// The angles a wheel may be commanded `elapsed` seconds (>= 0) after its previous command
/// `prev`, given its actual angle `actual` now: rate-reachable from prev
/// (|delta - prev| <= steer_rate_max elapsed), within the steering lag's lead of the actual
/// angle (|delta - actual| <= steer_rate_max (elapsed + steer_lag_tau)), inside
/// [commandMin, commandMax]. Total: when these do not meet (the actuator lags more than the
/// lead allows), the single angle of the lead window inside the range nearest to prev; when
/// even that is empty (the actual angle outside the range by more than the lead), the range's
/// end nearest to the actual angle. enforceLimits uses elapsed = dt, the optimizing tracker
/// the end of each horizon step.
SteeringArc reachableArc(const RobotLimits& limits, double prev, double actual, double elapsed);

/// The angles a wheel may be commanded after `prev` when the previous command turned at
/// `prev_rate` (rad/s): the steering acceleration limit, prev + (prev_rate +- steer_accel_max
/// dt) dt, narrowed to the steps from which the steering can still brake (at steer_accel_max)
/// to a stop inside [commandMin, commandMax] (otherwise a wheel arriving at a range end at
/// full rate would have to stop in one step). When the two do not meet (the stream did not
/// brake in time), the single angle of the hardest braking allowed.
SteeringArc accelArc(const RobotLimits& limits, double prev, double prev_rate, double dt);

/// The next angle to command when steering a wheel from `prev` (the previous command) to
/// `target` so that it arrives there at rest: the step towards target is at most the one from
/// which braking at steer_accel_max still stops it at target (u + u^2 / (2 b) <= D, b =
/// steer_accel_max dt^2, D the distance left), or the whole distance once it is under b (the
/// next step's stop then changes the rate by at most b). The rate, lead and acceleration limits
/// stay enforceLimits' business.
double brakedSteerTowards(const RobotLimits& limits, double prev, double target, double dt);

/// Checks `cmd` (relative tolerance 1e-9). prev_rate: the previous command's steering rates.
LimitCheck checkLimits(const TrackerConfig& config, const WheelCommands& cmd,
                       const PerWheel<double>& prev_delta, const PerWheel<double>& prev_V,
                       const PerWheel<double>& actual_delta, const PerWheel<double>& prev_rate);

/// Makes `cmd` meet the limits: each angle clamped into its reachable interval, then, where
/// that interval allows, into accelArc (the steering acceleration; otherwise the reachable
/// interval's end nearest to it: range, lead and rate come first); a clamped wheel keeps the
/// component of its wanted velocity along the angle it gets, V cos(change); speeds moved
/// towards prev_V by at most drive_accel_max dt, then fourws::saturate (speed and friction,
/// keeping the ICR). Speed and friction always hold afterwards; the drive acceleration can only
/// be exceeded when saturation must brake harder than the drive can, the steering acceleration
/// when the range, lead or rate leave no angle within it. Returns whether anything changed by
/// more than 1e-9.
bool enforceLimits(const TrackerConfig& config, WheelCommands& cmd,
                   const PerWheel<double>& prev_delta, const PerWheel<double>& prev_V,
                   const PerWheel<double>& actual_delta, const PerWheel<double>& prev_rate);

/// A command that holds the steering angles `delta` and brakes the wheels towards 0 at the
/// acceleration limit.
WheelCommands stopCommand(const TrackerConfig& config, const PerWheel<double>& delta,
                          const PerWheel<double>& prev_V);

/// The answer to a measurement the tracker cannot use (NaN): stopCommand(prev_delta, prev_V),
/// each angle moved on by the previous steering rate braked at steer_accel_max (holding at
/// once would break the steering acceleration), then into its reachable interval (rate and
/// lead limits) where the measured angle is finite. Non-finite previous values count as 0.
WheelCommands holdOnInvalidInput(const TrackerConfig& config, const PerWheel<double>& prev_delta,
                                 const PerWheel<double>& prev_V,
                                 const PerWheel<double>& measured_delta,
                                 const PerWheel<double>& prev_rate);

/// The command that stops a robot after a fault: the steering held as holdOnInvalidInput
/// holds it, the wheel speeds prev_V scaled down by one factor (the ICR kept) so that none
/// changes by more than drive_accel_max dt.
WheelCommands brakeCommand(const TrackerConfig& config, const PerWheel<double>& prev_delta,
                           const PerWheel<double>& prev_V, const PerWheel<double>& measured_delta,
                           const PerWheel<double>& prev_rate);

}  // namespace fourws::tracking
