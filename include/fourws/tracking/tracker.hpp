#pragma once
/// @file tracker.hpp
/// The real-time tracker interface (ruckig style): validated configuration at construction,
/// then step(input, output) once per control period, which never throws and reports its
/// outcome as a TrackerStatus; setReference() swaps the reference while the robot moves,
/// reset() starts over. Which step() calls allocate: tests/tracking/test_tracker_allocation.cpp.
///
/// @code
///   auto tracker = makeTracker(TrackerKind::Ipopt, config, reference);
///   TrackerInput in;  TrackerOutput out;
///   for (;;) {                       // every config.dt, from the robot's measurements
///     in.t = now(); in.pose = pose(); in.delta = wheelAngles(); in.V = wheelSpeeds();
///     tracker->step(in, out);        // send out.commands.delta / .V
///     if (replanned) tracker->setReference(new_reference);  // no stop needed
///   }
/// @endcode

#include <limits>
#include <memory>
#include <optional>
#include <string>

#include "fourws/icr.hpp"
#include "fourws/maneuver.hpp"
#include "fourws/pose.hpp"
#include "fourws/tracking/fault_monitor.hpp"
#include "fourws/tracking/reference_trajectory.hpp"
#include "fourws/tracking/tracker_config.hpp"

namespace fourws::tracking {

enum class TrackerStatus {
  Working,            ///< a command was computed normally
  Finished,           ///< the reference has ended and the robot is at its end: stop command
  FallbackShifted,    ///< the solver failed; the previous plan's next step was used
  FallbackGeometric,  ///< the solver failed; the current ICR kept, speed reduced
  ErrorInvalidInput,  ///< non-finite input: a stop command holding the steering angles
  /// A fault (fault_monitor.hpp) stopped the run: from the step that found it on, every step
  /// brakes the robot to a stop within the limits holding the steering, until reset().
  ErrorDiverged,      ///< the pose left the reference path beyond the configured bounds
  ErrorActuator,      ///< a wheel's angle or speed stopped following its commands
  ErrorLocalization,  ///< the pose stopped arriving (stale fix) or jumped
};

/// ErrorDiverged, ErrorActuator, ErrorLocalization.
bool isFaultStatus(TrackerStatus r);

const char* toString(TrackerStatus r);

enum class TrackerMode {
  Tracking,   ///< driving a leg of the reference
  Resteering  ///< standing still while the wheels turn to the next leg's angles (a flip)
};

/// Measured state of the robot at the control instant.
struct TrackerInput {
  /// s, any origin, non-decreasing. The reference's time 0 is the t of the first step after
  /// construction, reset() or setReference(); the reference clock then follows t (a late or
  /// irregular control cycle does not drift it), and stands while the robot re-steers.
  double t = 0.0;
  Pose2 pose;
  PerWheel<double> delta{};  ///< actual steering angles, rad
  /// Actual steering rates, rad/s: with steer_accel_max they bound where each wheel can be
  /// within the optimizing tracker's horizon (a wheel turning one way cannot reverse at once).
  PerWheel<double> delta_rate{};
  PerWheel<double> V{};           ///< actual wheel speeds, m/s
  /// s, >= 0: how old the newest absolute fix (localisation) in `pose` is; the pose is dead
  /// reckoned since. 0 when the pose is fresh or the robot has no such notion.
  double pose_age = 0.0;
  /// Torque of each drive motor, N m (from its current), for the dead-drive check; NaN: not
  /// measured (the check is skipped).
  PerWheel<double> drive_torque{kNotMeasured, kNotMeasured, kNotMeasured, kNotMeasured};

 private:
  static constexpr double kNotMeasured = std::numeric_limits<double>::quiet_NaN();
};

/// The command for the next control period and diagnostics.
struct TrackerOutput {
  WheelCommands commands;  ///< send commands.delta and commands.V
  Icr icr;                 ///< the target ICR (R, beta_R, d)
  Twist twist;             ///< the target body twist
  TrackerMode mode = TrackerMode::Tracking;
  double reference_time = 0.0;  ///< the tracker's reference clock (it waits during re-steering)
  int iterations = 0;           ///< solver iterations (0 for the baselines)
  bool limited = false;         ///< the final limit enforcement changed the command
  /// The command before the final limit enforcement (enforceLimits): equal to `commands`
  /// when it changed nothing or the tracker has no final clamp (the baselines).
  WheelCommands unclamped;
  /// This step ran the per-step solver (the optimizing trackers while tracking); with the
  /// result Working it converged to a feasible point, otherwise it fell back.
  bool solver_ran = false;
  /// Wall time this step() took (std::chrono::steady_clock), s.
  double step_seconds = 0.0;
  /// The command of the previous step() (all zero before the first one since construction or
  /// reset()): the state the limits of this step's command are relative to.
  WheelCommands previous_commands;
};

struct TrackerStats {
  long steps = 0;
  long fallbacks_shifted = 0;
  long fallbacks_geometric = 0;
  /// Steps whose warm-started program failed within the budget and converged from a cold
  /// start (the optimizing tracker's short program; not fallbacks).
  long cold_restarts = 0;
  long resteers = 0;  ///< re-steering stops (flips and angle jumps), including the start
};

/// A path tracker. Implementations: OptimizingTracker (Ipopt or NLopt), DirectTracker,
/// SwerveTracker.
class Tracker {
 public:
  virtual ~Tracker() = default;
  /// One control step: the command for the next control period. Never throws. Non-finite
  /// input answers ErrorInvalidInput with a stop command holding the steering angles.
  TrackerStatus step(const TrackerInput& in, TrackerOutput& out);
  /// Takes a new reference (copied) from the next step on, while the robot moves: the tracker
  /// keeps its previous command and its controller state, the new reference's time 0 is the
  /// next step's in.t, and the robot goes on from where it is. Each tracker documents when it
  /// still has to stop first (the optimizing tracker: when a wheel needs a flip or a jump).
  /// Allocates (the copy); not for the control loop's hot path.
  /// @throws std::invalid_argument when the reference was built for another robot geometry;
  ///   the tracker is then unchanged.
  virtual void setReference(const ReferenceTrajectory& reference) = 0;
  /// Back to the state right after construction (same reference, stats() zero).
  void reset();
  virtual std::string name() const = 0;
  const TrackerStats& stats() const { return stats_; }
  /// The fault that stopped the tracker (cause None while there is none).
  const FaultDiagnosis& fault() const { return fault_; }

 protected:
  /// Every implementation calls this with its config and reference, at construction and from
  /// setReference(): the fault monitor watches that path (config.faults).
  void monitorPath(const TrackerConfig& config, const ReferenceTrajectory& reference);
  /// step() without the timing and the previous command (which step() fills in).
  virtual TrackerStatus update(const TrackerInput& in, TrackerOutput& out) = 0;
  /// reset() of the implementation's own state.
  virtual void restart() = 0;
  TrackerStats stats_;

 private:
  /// The command after a fault: the steering held (its previous rate braked at
  /// steer_accel_max), all wheel speeds scaled down together at drive_accel_max.
  void brake(const TrackerInput& in, TrackerOutput& out);

  WheelCommands last_{}, before_last_{};
  long commands_ = 0;  ///< step() calls since construction or reset()
  std::optional<FaultMonitor> monitor_;  ///< holds the config it was given
  FaultDiagnosis fault_;
};

/// IpoptRBeta: the Ipopt tracker optimizing in (R, beta_R) directly (IcrChart::RadiusAzimuth),
/// for the benchmark's chart comparison.
enum class TrackerKind { Ipopt, Nlopt, Direct, Swerve, IpoptRBeta };

/// "ipopt", "nlopt", "direct", "swerve", "ipopt-rbeta". @throws std::invalid_argument naming
/// the value.
TrackerKind parseTrackerKind(const std::string& name);
const char* toString(TrackerKind kind);

/// Creates a tracker of `kind` for `reference` (copied). @throws std::invalid_argument from
/// config.validate() or when the reference was built for another robot geometry.
std::unique_ptr<Tracker> makeTracker(TrackerKind kind, const TrackerConfig& config,
                                     const ReferenceTrajectory& reference);

}  // namespace fourws::tracking
