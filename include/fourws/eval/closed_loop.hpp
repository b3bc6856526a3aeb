#pragma once
/// @file closed_loop.hpp
/// A tracker driving the simulated robot along a reference, and the metrics of the run.

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "fourws/sim/actuator_model.hpp"
#include "fourws/sim/plant.hpp"
#include "fourws/sim/sensors.hpp"
#include "fourws/sim/simulator.hpp"
#include "fourws/eval/fault_injector.hpp"
#include "fourws/eval/limit_audit.hpp"
#include "fourws/eval/measured_robot.hpp"
#include "fourws/tracking/pose_estimator.hpp"
#include "fourws/tracking/tracker.hpp"

namespace fourws::eval {

struct RunOptions {
  /// The kinematic plant runTracking builds when it is given no plant: its actuators, its
  /// internal step (s); `seed` seeds it and the sensors.
  sim::ActuatorModel actuators = sim::ActuatorModel::defaults();
  std::uint64_t seed = 0;
  double internal_dt = 1e-3;
  /// What the tracker sees of the plant (sensors.hpp); ideal: the true state.
  sim::SensorOptions sensors = sim::SensorOptions::ideal();
  /// The robot's pose estimate from the sensors' fixes and wheel readings (the tracker's
  /// in.pose); empty: estimatorFor(sensors).
  std::optional<tracking::PoseEstimatorOptions> estimator{};
  std::optional<Pose2> start{};    ///< default: the path's first pose
  PerWheel<double> start_delta{};  ///< default: wheels straight
  /// Give up after this long (s); 0: 2 * duration + 10 s.
  double time_limit = 0.0;
  /// After Finished, keep sending the stop command until the wheels stand (at most this, s);
  /// after a fault result, keep stepping the tracker (which brakes) until the body stands
  /// (FaultReport::stopped) or this long.
  double stop_time = 2.0;
  /// Faults injected into the plant and the sensors at their times (fault_injector.hpp).
  std::vector<sim::Fault> faults{};
  /// Called after every control step with the run's progress in [0, 1]: the simulated time
  /// over the reference's duration, held below 1 until the run ends, then 1 once. For a
  /// progress display; it must not throw. Empty: not called.
  std::function<void(double)> on_progress{};
};

/// One control step of a run.
struct RunSample {
  double t = 0.0;  ///< time at which the command was computed
  Pose2 pose;      ///< true pose at t
  Twist twist;     ///< true body twist at t
  PerWheel<double> delta{};  ///< actual (true) steering angles at t
  PerWheel<double> V{};      ///< actual (true) wheel speeds at t
  /// What the tracker was given at t: the sensors' measurements (sim::Sensors).
  tracking::TrackerInput measured;
  Twist measured_twist;         ///< the odometry twist of the measured wheel states
  double measured_slip = 0.0;   ///< its least-squares residual, m/s
  double measured_cross_track = 0.0, measured_heading_error = 0.0;  ///< of the measured pose
  /// Tyre contact at t (all zero on the kinematic plant).
  PerWheel<sim::WheelContact> contact{};
  tracking::TrackerOutput output;      ///< the command for [t, t + dt]
  tracking::TrackerStatus result = tracking::TrackerStatus::Working;
  double slip = 0.0;  ///< slip residual the wheel states force on the body after the step, m/s
  double solve_seconds = 0.0;  ///< wall time of tracking::Tracker::step (output.step_seconds)
  double cross_track = 0.0;    ///< distance to the path, m
  double heading_error = 0.0;  ///< rad
  /// The command against the limits, audited independently of the tracker's clamp
  /// (limit_audit.hpp), relative to the previous commands sent and the measured angles at t
  /// (what the command was computed from).
  CommandAudit audit;
};

/// Metrics of a run (the benchmark's columns).
struct RunMetrics {
  /// The tracker reported Finished and the robot was then within the finish tolerances
  /// (TrackerConfig::finish_position_tolerance, finish_heading_tolerance) of the path's end.
  /// A tracker also reports Finished finish_timeout after the reference ended, wherever the
  /// robot is: such a run, and one that hits the time limit, is not finished.
  bool finished = false;
  bool tracker_finished = false;  ///< the tracker reported Finished (before the time limit)
  double completion_time = 0.0;   ///< s: when the tracker reported Finished, else the time limit
  /// The time-optimal bound: the duration of the reference built from the same path at the
  /// full limits (reference_margin = 1), s.
  double time_bound = 0.0;
  double reference_duration = 0.0;  ///< the tracked reference's duration (at reference_margin), s
  double completion_ratio = 0.0;    ///< completion_time / time_bound
  double reference_ratio = 0.0;     ///< completion_time / reference_duration
  double rms_cross_track = 0.0, max_cross_track = 0.0;  ///< m, over the steps until completion
  double rms_heading = 0.0;                             ///< rad
  /// m and rad from the path's end when the tracker reported Finished (or at the time limit).
  double finish_position_error = 0.0, finish_heading_error = 0.0;
  double final_position_error = 0.0;  ///< m, after stopping
  long flips = 0;  ///< sign changes of a wheel's commanded speed (|V| > 0.02 m/s both sides)
  double steering_travel = 0.0;  ///< sum over wheels of the actual steering path, rad
  double mean_slip = 0.0;        ///< m/s
  /// Tyre figures from a plant with contacts (MuJoCo; 0 on the kinematic plant), over wheels
  /// and steps until the stop: the largest |tangential| / (mu_ground normal) force and the 99th
  /// percentile of each step's largest; the largest |longitudinal slip speed| (m/s) and
  /// |slip angle| (rad) of a wheel in contact.
  double friction_utilization_max = 0.0, friction_utilization_p99 = 0.0;
  double slip_speed_max = 0.0, slip_angle_max = 0.0;
  /// Measurement error the tracker saw: RMS and max of |measured - true| position, m.
  double rms_pose_error = 0.0, max_pose_error = 0.0;
  /// The independent audit of every command sent (limit_audit.hpp), all steps of the run.
  LimitAudit audit;
  long limit_violations = 0;  ///< audit.violating_steps: steps whose command breaks any limit
  /// The final clamp (tracking::enforceLimits) on the steps that ran the solver: how many it
  /// changed (clampChanged), of those how many had converged, their share of solver_steps, and the largest
  /// change of an angle (rad) and of a wheel speed (m/s). clamped_all_steps also counts the
  /// re-steering and stop commands (which the clamp rate-limits by design).
  long clamped_steps = 0, clamped_converged = 0, clamped_all_steps = 0;
  double clamped_share = 0.0;
  double clamp_max_delta_change = 0.0, clamp_max_speed_change = 0.0;
  /// Wall time of Tracker::step over the steps that ran the solver (solver_steps of them;
  /// all 0 when none did, as for the baselines), s; step_max over every step.
  long solver_steps = 0;
  double solve_p50 = 0.0, solve_p99 = 0.0, solve_max = 0.0;
  double step_max = 0.0;
  long fallbacks = 0;
  long cold_restarts = 0;  ///< TrackerStats::cold_restarts
  /// Solver iterations per solver step (0 for the baselines).
  double mean_iterations = 0.0;
  long max_iterations = 0;
  long resteers = 0;
  long steps = 0;  ///< control steps until completion
};

/// Whether the final clamp changed the command by more than solver round-off: an angle by more
/// than 1e-6 rad or a speed by more than 1e-6 m/s (the limit audit's tolerance). A solver that
/// converged to within its own tolerance of a bound is not clamped.
bool clampChanged(const tracking::TrackerOutput& out);

/// What computeMetrics needs besides the samples.
struct RunOutcome {
  std::size_t completion_index = 0;  ///< the sample of completion (Finished, or the last)
  bool tracker_finished = false;
  bool finished = false;             ///< tracker_finished and within the finish tolerances
  double time_bound = 0.0;           ///< s (RunMetrics::time_bound)
  double finish_position_error = 0.0, finish_heading_error = 0.0, final_position_error = 0.0;
};

struct TrackingRun {
  std::vector<RunSample> samples;
  RunMetrics metrics;
  /// The injected faults and the tracker's answer (a detection without a fault: a false alarm).
  FaultReport fault;
};

/// The tracker's input at time t from the simulator's state (exact measurements).
tracking::TrackerInput measuredInput(const sim::SimState& state, double t);

/// Runs `tracker` on `plant` (reset to options.start, or the path's first pose, at rest with
/// the steering at options.start_delta), seeing it through options.sensors seeded with
/// options.seed and a tracking::PoseEstimator (options.estimator), with options.faults injected,
/// until it reports Finished (then stops the robot), a fault result (then lets it brake to a
/// stop) or the time limit. The
/// plant's own actuators and seed stay as built (options.actuators, internal_dt are not used).
/// @throws std::invalid_argument for invalid options or config (naming the field).
TrackingRun runTracking(tracking::Tracker& tracker, const tracking::ReferenceTrajectory& reference,
                        const tracking::TrackerConfig& config, sim::Plant& plant,
                        const RunOptions& options = {});
/// The same on a kinematic plant built from config.geometry, options.actuators,
/// options.internal_dt and options.seed.
TrackingRun runTracking(tracking::Tracker& tracker, const tracking::ReferenceTrajectory& reference,
                        const tracking::TrackerConfig& config, const RunOptions& options = {});

/// The time-optimal bound of `reference`'s path: the duration of the reference built from its
/// nodes with reference_margin = 1 (the full limits) from `start_delta`, s.
double timeOptimalBound(const tracking::ReferenceTrajectory& reference,
                        const tracking::TrackerConfig& config, const PerWheel<double>& start_delta);

/// The metrics of recorded samples (used by runTracking).
RunMetrics computeMetrics(const std::vector<RunSample>& samples, const RunOutcome& outcome,
                          const tracking::ReferenceTrajectory& reference,
                          const tracking::TrackerStats& stats);

}  // namespace fourws::eval
