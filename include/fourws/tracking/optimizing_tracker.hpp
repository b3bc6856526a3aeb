#pragma once
/// @file optimizing_tracker.hpp
/// The optimizing tracker: at every control step a small nonlinear program picks the ICR and
/// speed over a short horizon (the first step is applied, the rest warm-start the next solve).
///
/// Chart: each step's motion is a direction c = (c_x, c_y, c_w) on a plane tangent to the sphere
/// of directions and a signed speed s, twist = s (c_x, c_y, c_w / p). This is smooth through
/// straight driving (R -> inf: c_w -> 0) and point turns (R -> 0: c_x, c_y -> 0), and keeps the
/// ICR defined when the robot stops or reverses; targets are reported as (R, beta_R, d).
/// Constraints: every wheel's constrained-algorithm angle within its reachable arc
/// (reachableArc: rate-reachable from the previous command, within the steering lag's lead of
/// the actual angle, inside the steering range [commandMin, commandMax]; in the first step
/// also within the steering acceleration of the previous command's rate (accelArc); over the horizon also
/// within the lag's lead of where the wheel can be, from its measured rate at steer_accel_max), |V_i| <= v_max, |V_i| <= sqrt(mu g r_i), the drive acceleration. Objective: the
/// predicted pose error against the timed reference (cross-track above along-track, plus
/// heading), the twist error (speed), the distance to the reference's ICR and the ICR's change.
/// The pose targets are the reference plus what is left of the current error when it is
/// removed along the switching curve of the deceleration the actuators can deliver (speed x
/// steering rate laterally and in heading, the drive acceleration along the path): a
/// correction the short horizon asks for can always be stopped in time, so large errors are
/// recovered without overshoot or a limit cycle of the rate-limited steering.
///
/// Receding horizon (SolverSettings::horizon_steps, nlopt_horizon_steps > 0): instead of the
/// short program, N steps (one control period, then horizon_dt each) with each step's chart
/// point, speed, pose and the constrained algorithm's four steering angles as variables;
/// constraints step to step: the steering range, rate and acceleration between consecutive
/// steps (step 0 within the arcs enforceLimits allows), |V_i| <= v_max, |V_i| <= sqrt(mu g
/// r_i), the drive acceleration; objective: the pose error along the horizon (a terminal
/// factor on the last), speed, the ICR's distance and change, the steering travel. The first
/// step is sent, the rest, shifted, is the next warm start (and the first fallback).
///
/// Flips are decided for the whole robot by the reference (ReferenceLeg): at a leg boundary the
/// robot is braked to a stop, every wheel turns to the next leg's angles, and the tracker's
/// reference clock waits until they are there. Singular wheels hold their angle
/// (SingularPolicy::Hold). On solver failure or timeout: the previous plan's next step if it is
/// still feasible, else the current ICR at reduced speed (both counted in stats()). Every
/// command finally passes enforceLimits().
///
/// setReference() while moving: the previous command, the plan (warm start) and the chart are
/// kept, and the robot drives on at once when every wheel can: its new leg's start angle within
/// resteer_angle of the previous command and, for a wheel that is rolling, the same drive
/// branch (the direction it rolls along its angle). The dwell before the new reference's first
/// leg is then skipped (its clock starts at that leg's t_begin). Otherwise (a flip, a cusp or
/// a larger jump) the robot is braked to a stop and re-steered as at a leg boundary.

#include <memory>

#include "fourws/tracking/command_limits.hpp"
#include "fourws/tracking/reference_clock.hpp"
#include "fourws/tracking/tracker.hpp"

namespace fourws::tracking {

namespace detail {
class StepSolver;
struct StepProblemData;
struct StepTarget;
struct StepPlan;
struct HorizonState;
class SlipCompensation;
}

class OptimizingTracker final : public Tracker {
 public:
  /// @throws std::invalid_argument from config.validate(), or for a reference built for a
  ///   different geometry.
  OptimizingTracker(SolverKind solver, const TrackerConfig& config,
                    const ReferenceTrajectory& reference);
  ~OptimizingTracker() override;
  OptimizingTracker(const OptimizingTracker&) = delete;
  OptimizingTracker& operator=(const OptimizingTracker&) = delete;

  void setReference(const ReferenceTrajectory& reference) override;
  std::string name() const override;

 private:
  TrackerStatus update(const TrackerInput& in, TrackerOutput& out) override;
  void restart() override;
  void start(const TrackerInput& in);
  bool drivesOnInto(const ReferenceLeg& leg) const;
  TrackerStatus resteer(const TrackerInput& in, double tau, TrackerOutput& out);
  TrackerStatus track(const TrackerInput& in, double tau, TrackerOutput& out);
  // The steps of track(), in order (prepareProblem runs the first four).
  void prepareProblem(const TrackerInput& in, double tau, bool from_plan,
                      detail::StepProblemData& d, double* x) const;
  void setUpProblem(const TrackerInput& in, detail::StepProblemData& d) const;
  void warmStart(detail::StepProblemData& d, double* x, bool from_plan) const;
  void setTargets(const TrackerInput& in, double tau, detail::StepProblemData& d) const;
  void setTargets(const TrackerInput& in, double tau, int steps, const double* step_dt,
                  const Eigen::Vector3d* plane, detail::StepTarget* target) const;
  void setSteeringArcs(const TrackerInput& in, detail::StepProblemData& d) const;
  /// Wheel i's steering arc at the end of horizon step k, `elapsed` s from now.
  SteeringArc steeringArc(const TrackerInput& in, std::size_t i, int k, double elapsed) const;
  double modelledLag() const;
  void updateSlipCompensation(const TrackerInput& in, double tau);
  /// Solves from x (equal to `start`, which the retry starts from again); out_of_time: the
  /// budget was spent.
  bool solve(const detail::StepProblemData& d, const double* start, double* x, TrackerOutput& out,
             bool& out_of_time);
  bool solveOnce(const detail::StepProblemData& d, double* x, int& iterations, bool& out_of_time);
  TrackerStatus fallBack(const detail::StepProblemData& d, const double* start, double* x);
  void geometricFallback(const PerWheel<double>& branch, double* x);
  // The receding horizon (horizon_tracking.cpp), instead of the short program's steps.
  TrackerStatus trackHorizon(const TrackerInput& in, double tau, TrackerOutput& out);
  void setUpHorizon(const TrackerInput& in);
  void warmStartHorizon(double* x);
  TrackerStatus command(const TrackerInput& in, double* x, TrackerStatus result,
                        TrackerOutput& out);
  void finishOutput(const TrackerInput& in, WheelCommands cmd, TrackerOutput& out);
  void remember(const WheelCommands& cmd);  ///< cmd becomes prev_ (and its rate prev_rate_)

  SolverKind kind_;
  TrackerConfig config_;
  ReferenceTrajectory ref_;
  std::unique_ptr<detail::StepSolver> solver_;
  std::unique_ptr<detail::StepPlan> plan_;  ///< the last solution (the next warm start)
  std::unique_ptr<detail::HorizonState> horizon_;  ///< the receding horizon's program and plan
  std::unique_ptr<detail::SlipCompensation> slip_;  ///< cornering slip (slip_compensation_time)
  bool initialized_ = false;
  TrackerMode mode_ = TrackerMode::Resteering;
  int leg_ = 0;
  ReferenceClock clock_;
  WheelCommands prev_;
  PerWheel<double> prev_rate_{};  ///< steering rate of prev_ (from the command before), rad/s
  Eigen::Vector3d prev_chart_{1.0, 0.0, 0.0};
  /// The motion the wheels make as they lag the commands (steer_lag_share): unit chart.
  Eigen::Vector3d lag_chart_{1.0, 0.0, 0.0};
};

}  // namespace fourws::tracking
