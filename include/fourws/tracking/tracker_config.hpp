#pragma once
/// @file tracker_config.hpp
/// Limits, objective weights and solver settings of the path trackers, validated once.

#include "fourws/angles.hpp"
#include "fourws/geometry.hpp"
#include "fourws/limits.hpp"
#include "fourws/tracking/fault_detection.hpp"

namespace fourws::tracking {

/// Weights of the per-step objective (all >= 0). Errors are predicted over the horizon against
/// the timed reference; twist errors are in (vx, vy, omega * p), m/s.
struct TrackerWeights {
  double cross_track = 4.0e4;  ///< 1/m^2, lateral to the reference's travel direction
  double along_track = 1.0e4;  ///< 1/m^2
  double heading = 1.0e4;      ///< 1/(rad m)^2 on p * heading error
  double twist = 10.0;         ///< (s/m)^2 on the twist error against the reference (speed)
  double icr = 1.0;            ///< on the chart distance to the reference's ICR direction
  double icr_change = 20.0;    ///< on the chart change per step (steering motion)
  /// Receding horizon only: (s/rad)^2 on the steering travel, sum_i (delta_i change)^2 / step
  /// length (the integral of the squared steering rate).
  double steering = 0.05;
  /// Receding horizon only: factor (>= 1 is usual) on the last step's pose error.
  double terminal = 5.0;
  /// @throws std::invalid_argument naming the field.
  void validate() const;
};

enum class SolverKind { Ipopt, Nlopt };

/// How the per-step program parametrises each step's ICR.
enum class IcrChart {
  /// The default: the motion's direction c = (c_x, c_y, c_w) on a tangent plane of the sphere of
  /// directions plus a signed speed; smooth through R -> inf and R -> 0.
  Direction,
  /// The paper's polar ICR directly: (R, beta_R) with the rotation direction d fixed per step
  /// from the warm start, and the signed body-origin speed V (omega = (-1)^d V / R). Singular
  /// at R -> inf (R bounded by radius_max) and R -> 0 (a point turn needs V -> 0); kept only to
  /// measure what the Direction chart buys (`fourws bench track --trackers ipopt-rbeta`).
  RadiusAzimuth,
};

/// Settings of the per-step nonlinear program.
struct SolverSettings {
  /// The short program's steps (1..6, used when horizon_steps is 0): the first lasts one
  /// control period, the others horizon_step each. 3 (0.22 s) since 2026-12-24: against 2
  /// (0.12 s), bench track's sum of RMS cross-track 17.65 -> 15.47 mm (MuJoCo) and 13.62 ->
  /// 11.10 mm (kinematic), and the default plans' maze max 14-69 -> 7.5-19 mm; worse on the
  /// curved analytic paths by up to 0.11 mm (docs/metrics.md, "The short program's steps").
  int horizon = 3;
  double horizon_step = 0.1;   ///< s, > 0
  /// The receding-horizon program (horizon_problem.hpp): 0 = off (the short program above),
  /// else its steps (2..100): one control period, then horizon_dt each.
  int horizon_steps = 0;
  double horizon_dt = 0.1;  ///< s, > 0
  /// The same for the NLopt tracker (0: its short program). SLSQP works on dense matrices, so
  /// its step time grows steeply with the steps (docs/metrics.md has the measurements).
  int nlopt_horizon_steps = 0;
  /// >= 1 (Ipopt iterations / NLopt evaluations / 4). 40: with 25 the receding horizon's
  /// one step left that did not converge (bench track, MuJoCo plan_maze_corners, two wheels of
  /// one side at the range's end, 46 ms) fell back; with 40 it converges (49 ms, within
  /// max_cpu_time on a quiet machine). The short program needs at most 25 on the suite.
  int max_iterations = 40;
  /// s, > 0, per step. A step that hits it falls back; since CPU time depends on the machine,
  /// a run is deterministic per seed only when no step hits this limit.
  double max_cpu_time = 0.05;
  IcrChart chart = IcrChart::Direction;
  /// m: the RadiusAzimuth chart's bounds on R (straight driving is R = radius_max); unused by
  /// the Direction chart. 0 < radius_min < radius_max.
  double radius_min = 1e-3;
  double radius_max = 1e3;
  /// @throws std::invalid_argument naming the field.
  void validate() const;
};

struct TrackerConfig;
/// Seconds the program of the `solver` tracker looks ahead, and its steps (either program).
double horizonSeconds(const TrackerConfig& config, SolverKind solver = SolverKind::Ipopt);
int horizonSteps(const TrackerConfig& config, SolverKind solver = SolverKind::Ipopt);

/// Everything a tracker needs besides the reference.
struct TrackerConfig {
  RobotGeometry geometry = RobotGeometry::paper();
  RobotLimits limits{};  ///< the robot's limits (core: fourws/limits.hpp)
  double dt = 0.02;  ///< control period, s
  TrackerWeights weights{};
  SolverSettings solver{};
  /// A leg's wheel branch (forward/backward) is kept until its wheel needs an angle more than
  /// flip_hysteresis outside [limits.commandMin(), limits.commandMax()] (+-pi/2 for the paper
  /// robot) and its other branch is nearer to that range; then the whole robot stops and
  /// re-steers (rad, in [0, 0.3]). In that stop every wheel already outside the range (within
  /// the hysteresis) whose other branch is inside it flips too, so that the leg starts at one
  /// ICR's angles.
  double flip_hysteresis = degToRad(3.0);
  /// A wheel inside the hysteresis but outside the range is held at the range's end, and the
  /// path drifts by its travel times the sine of the angle it lacks; once that drift, summed
  /// since the wheel left the range, passes flip_drift the reference flips it as above (m, >=
  /// 0; +inf: the hysteresis alone). Measured: with the hysteresis alone a planned maze path
  /// that crabbed at the range's end for 4 m was not tracked (docs/metrics.md).
  double flip_drift = 0.003;
  /// A junction of the reference whose steering angles jump by more than this stops the robot
  /// to re-steer (rad, in (0, pi]).
  double resteer_angle = degToRad(30.0);
  /// Fraction of the limits the reference speed profile uses (in (0, 1]); the rest is margin
  /// for feedback.
  double reference_margin = 0.9;
  /// s, >= 0: errors the recovery removes exponentially with this time constant rather than
  /// along the actuators' switching curve (which corrects small errors with a gain that grows
  /// without bound as they vanish, so measurement noise drives the steering into a limit
  /// cycle). The linear zone ends where both give the same correction speed, 2 a T^2. 0: the
  /// switching curve down to zero, with errors below two control periods' reach removed at
  /// once (for exact measurements). The default 0.1 s was chosen on the suite with the default
  /// sensors (docs/metrics.md).
  double recovery_time_constant = 0.1;
  /// In [0, 1]: both programs predict the motion the wheels make as they lag their commands,
  /// a first-order lag of steer_lag_share * limits.steer_lag_tau from the commands sent, so
  /// that they command ahead of a steering motion instead of letting the pose error build
  /// (step_problem.hpp, horizon_problem.hpp); 0: they take the commanded angles as the
  /// wheels'. Less than the whole lag: the short program saw 0.12 s ahead when this was measured
  /// (2 steps), not the end of the lag's motion past it, and asked too much lead with all of
  /// it (docs/metrics.md).
  double steer_lag_share = 0.5;
  /// s, >= 0 (0: off): cornering slip compensation. In a turn the tyres drift outwards, which
  /// the kinematic program does not model, and the recovery leaves a steady cross-track
  /// offset. Both programs aim beside the reference by k times the 0.3 s mean of the
  /// reference's v^2 omega, with the gain k learned online from the measured cross-track
  /// error in steady turns, about as fast as an integrator with this time constant
  /// (src/tracking/slip_compensation.hpp; chosen on the suite, docs/metrics.md "Cornering
  /// slip").
  double slip_compensation_time = 1.0;
  /// Re-steering is done when every wheel is within this of its target (rad, > 0).
  double align_tolerance = degToRad(1.5);
  /// The run is finished when the reference has ended and the robot is within these
  /// (m, rad), or finish_timeout seconds after the reference ended.
  double finish_position_tolerance = 0.01;
  double finish_heading_tolerance = degToRad(1.0);
  double finish_timeout = 1.0;
  /// When a tracker stops the robot for a fault (fault_monitor.hpp).
  FaultDetectionSettings faults{};
  /// @throws std::invalid_argument naming the field and value.
  void validate() const;
};

}  // namespace fourws::tracking
