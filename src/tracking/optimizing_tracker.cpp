#include "fourws/tracking/optimizing_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "fourws/angles.hpp"
#include "fourws/tracking/command_limits.hpp"
#include "chart.hpp"
#include "horizon_state.hpp"
#include "slip_compensation.hpp"
#include "step_problem.hpp"
#include "steering_lag.hpp"
#include "step_solver.hpp"
#include "tracker_common.hpp"

namespace fourws::tracking {
namespace {

using detail::chartWheelVelocity;
using detail::kMaxVars;
using detail::kVarsPerStep;
using Vars = std::array<double, kMaxVars>;

// A relative margin of 1e-6 on the limits: solutions within the solvers' tolerances still meet
// them exactly, so the final saturation never has to brake below the acceleration limit.
constexpr double kMargin = 1.0 - 1e-6;

// How far (rad) a wheel turning at `w` can turn within T, towards +: accelerating at a up to
// the rate r.
double steerReach(double w, double a, double r, double T) {
  w = std::clamp(w, -r, r);
  const double t1 = std::min(T, (r - w) / a);
  return w * t1 + 0.5 * a * t1 * t1 + r * (T - t1);
}

// A solution counts when the solver converged and it violates no constraint by more than this.
constexpr double kFeasible = 1e-7;

// m/s taken off the program's drive-acceleration bounds: its wheel speed
// s sqrt(|w|^2 + norm_eps^2) exceeds the command's s |w| by up to a few 1e-7 m/s, so a wheel
// braking at the limit in the program brakes slightly harder in the command, and the final
// clamp had to move it (measured: up to 6.6e-7 m/s on the analytic suite).
constexpr double kDriveSlack = 1e-5;

// The horizon's steering arcs reach at most this far from the previous command (rad), so that
// every arc stays shorter than pi (the cross-product constraints describe such arcs).
constexpr double kMaxReach = 0.5 * kPi - 0.05;

Eigen::Vector2d unit(double a) { return {std::cos(a), std::sin(a)}; }

// Rotates the (x, y) part of a chart point by `a`.
Eigen::Vector3d rotateChart(const Eigen::Vector3d& c, double a) {
  const double ca = std::cos(a), sa = std::sin(a);
  return {ca * c.x() - sa * c.y(), sa * c.x() + ca * c.y(), c.z()};
}

// Share of the actuators' deceleration the recovery targets plan with (the rest: margin for
// the steering lag and the other error axes). Measured (tests/tracking/
// test_tracker_recovery.cpp): with 1.0 the field platform (steering lag 0.15 s) still
// oscillates after offsets of decimetres; 0.5 converges on all three shipped robots.
constexpr double kRecoveryAuthority = 0.5;
constexpr double kFullRateTime = 0.1;  // s (see setTargets)

// Direction of travel (world) of a reference sample at `yaw`: that of its twist, or of its
// chart when it stands, or the heading in a point turn.
double travelAngle(const ReferenceSample& s, double yaw) {
  if (std::hypot(s.twist.vx, s.twist.vy) > 1e-9) return yaw + std::atan2(s.twist.vy, s.twist.vx);
  if (std::hypot(s.chart.x(), s.chart.y()) > 1e-6) return yaw + std::atan2(s.chart.y(), s.chart.x());
  return yaw;
}

// The pose's cross-track error from a reference sample (m, left of its travel direction
// positive) and the travel angle it is measured across.
double crossTrack(const ReferenceSample& now, const Pose2& pose, double chi) {
  return std::cos(chi) * (pose.y - now.pose.y) - std::sin(chi) * (pose.x - now.pose.x);
}

// What is left after time t of an error e0 whose part beyond `direct` is removed along the
// switching curve of a double integrator with deceleration `a` (the speed sqrt(2 a |e|) from
// which it can still stop at zero) and whose first `direct` at once:
// e(t) = sign(e0) max(0, sqrt(|e0| - direct) - t sqrt(a / 2))^2.
// With a time constant T > 0 the last 2 a T^2 of the error (where the curve's speed
// sqrt(2 a e) falls below e / T) decays as exp(-t / T) instead, and nothing goes at once.
double recoveredError(double e0, double a, double direct, double t, double T) {
  if (T > 0.0) {
    const double m = std::abs(e0);
    const double e_lin = 2.0 * a * T * T;
    if (!(m > e_lin)) return e0 * std::exp(-t / T);
    const double t_lin = (std::sqrt(m) - std::sqrt(e_lin)) / std::sqrt(0.5 * a);
    if (t >= t_lin) return std::copysign(e_lin * std::exp(-(t - t_lin) / T), e0);
    const double r = std::sqrt(m) - t * std::sqrt(0.5 * a);
    return std::copysign(r * r, e0);
  }
  const double m = std::abs(e0) - direct;
  if (!(m > 0.0)) return 0.0;
  const double r = std::max(0.0, std::sqrt(m) - t * std::sqrt(0.5 * a));
  return std::copysign(r * r, e0);
}

// The benchmark's RadiusAzimuth chart (IcrChart): the same program in (R, beta_R, V) with d
// fixed per step from the start point x (Direction chart); the ICR-distance terms are
// compared in that chart's scaling (|(c_x, c_y)| = 1). Solves from x and writes the solution
// back into x in the Direction chart. Returns whether it converged to a feasible point.
bool solveRadiusAzimuth(detail::StepSolver& solver, const SolverSettings& settings,
                        detail::StepProblemData d, double* x, int& iterations,
                        bool& out_of_time) {
  Vars start{};
  std::copy(x, x + kMaxVars, start.begin());
  d.chart = IcrChart::RadiusAzimuth;
  d.radius_min = settings.radius_min;
  d.radius_max = settings.radius_max;
  auto unitXy = [](const Eigen::Vector3d& c) {
    const double n = std::hypot(c.x(), c.y());
    return n > 1e-3 ? Eigen::Vector3d(c / n) : c;
  };
  d.chart_prev = unitXy(d.chart_prev);
  double beta_hint = 0.5 * kPi;
  for (int k = 0; k < d.horizon; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    d.target[kk].chart = unitXy(d.target[kk].chart);
    d.sigma[kk] = x[kVarsPerStep * k + 2] < 0.0 ? -1.0 : 1.0;
    detail::directionToRadiusAzimuth(d, d.sigma[kk], beta_hint, start.data() + kVarsPerStep * k,
                                     x + kVarsPerStep * k);
    beta_hint = x[kVarsPerStep * k + 1];
  }
  const detail::StepProblem problem(d);
  const detail::StepSolveOutcome res = solver.solve(problem, x);
  iterations = res.iterations;
  out_of_time = res.out_of_time;
  const bool ok = res.converged && problem.maxViolation(x) <= kFeasible;
  for (int k = 0; k < d.horizon; ++k) {
    std::array<double, kVarsPerStep> cs{};
    detail::radiusAzimuthToDirection(d, d.sigma[static_cast<std::size_t>(k)],
                                     x + kVarsPerStep * k, cs.data());
    std::copy(cs.begin(), cs.end(), x + kVarsPerStep * k);
  }
  return ok;
}

}  // namespace

OptimizingTracker::OptimizingTracker(SolverKind solver, const TrackerConfig& config,
                                     const ReferenceTrajectory& reference)
    : kind_(solver), config_(config), ref_(reference) {
  config_.validate();
  detail::checkSameGeometry(config_, ref_);
  monitorPath(config_, ref_);
  if (solver == SolverKind::Nlopt) config_.solver.horizon_steps = config_.solver.nlopt_horizon_steps;
  solver_ = solver == SolverKind::Ipopt ? detail::makeIpoptStepSolver(config_.solver)
                                        : detail::makeNloptStepSolver(config_.solver);
  plan_ = std::make_unique<detail::StepPlan>();
  horizon_ = std::make_unique<detail::HorizonState>(config_.solver.horizon_steps);
  slip_ = std::make_unique<detail::SlipCompensation>(config_.slip_compensation_time, config_.dt);
}

OptimizingTracker::~OptimizingTracker() = default;

std::string OptimizingTracker::name() const {
  const std::string base = kind_ == SolverKind::Ipopt ? "ipopt" : "nlopt";
  return config_.solver.chart == IcrChart::RadiusAzimuth ? base + "-rbeta" : base;
}

void OptimizingTracker::restart() {
  initialized_ = false;
  mode_ = TrackerMode::Resteering;
  leg_ = 0;
  clock_.restart();
  prev_ = WheelCommands{};
  prev_rate_ = {};
  prev_chart_ = {1.0, 0.0, 0.0};
  lag_chart_ = prev_chart_;
  slip_->reset();
  *plan_ = detail::StepPlan{};
  horizon_->plan_valid = false;
  solver_->forgetWarmStart();
}

void OptimizingTracker::setReference(const ReferenceTrajectory& reference) {
  detail::checkSameGeometry(config_, reference);
  ReferenceTrajectory ref = reference;
  ref_ = std::move(ref);
  monitorPath(config_, ref_);
  leg_ = 0;
  if (!initialized_) {  // the first step starts as after construction
    mode_ = TrackerMode::Resteering;
    clock_.restart();
    return;
  }
  const ReferenceLeg& first = ref_.legs().front();
  if (drivesOnInto(first)) {
    mode_ = TrackerMode::Tracking;
    clock_.restart(first.t_begin);  // no dwell: the wheels are there
  } else {
    mode_ = TrackerMode::Resteering;
    clock_.restart();
    ++stats_.resteers;
  }
}

bool OptimizingTracker::drivesOnInto(const ReferenceLeg& leg) const {
  const RobotLimits& lim = config_.limits;
  for (std::size_t i = 0; i < kWheels; ++i) {
    const double target = std::clamp(leg.start_delta[i], lim.commandMin(), lim.commandMax());
    if (std::abs(target - prev_.delta[i]) > config_.resteer_angle) return false;
    if (prev_.V[i] * leg.branch[i] < 0.0) return false;  // rolling the other way: a flip
  }
  return true;
}

void OptimizingTracker::start(const TrackerInput& in) {
  prev_.delta = in.delta;
  for (auto& d : prev_.delta) d = std::clamp(d, config_.limits.commandMin(), config_.limits.commandMax());
  prev_.V = in.V;
  prev_.r.fill(kInf);
  prev_rate_ = {};  // the wheels at rest
  initialized_ = true;
  mode_ = TrackerMode::Resteering;
  leg_ = 0;
  ++stats_.resteers;
}

TrackerStatus OptimizingTracker::update(const TrackerInput& in, TrackerOutput& out) {
  ++stats_.steps;
  out.iterations = 0;
  if (!detail::finiteInput(in)) {
    const PerWheel<double> hold = initialized_ ? prev_.delta : in.delta;
    out.commands = holdOnInvalidInput(config_, hold, initialized_ ? prev_.V : PerWheel<double>{},
                                      in.delta, initialized_ ? prev_rate_ : PerWheel<double>{});
    out.icr = Icr();
    out.twist = Twist{};
    out.limited = false;
    if (initialized_) remember(out.commands);
    return TrackerStatus::ErrorInvalidInput;
  }
  if (!initialized_) start(in);
  double tau = clock_.read(in.t);
  const auto& legs = ref_.legs();
  if (mode_ == TrackerMode::Tracking && tau >= legs[static_cast<std::size_t>(leg_)].t_end &&
      leg_ + 1 < static_cast<int>(legs.size())) {
    mode_ = TrackerMode::Resteering;
    ++leg_;
    ++stats_.resteers;
  }
  if (mode_ == TrackerMode::Resteering) {
    const TrackerStatus r = resteer(in, tau, out);
    if (mode_ == TrackerMode::Resteering) return r;
    tau = clock_.read(in.t);
  }
  return track(in, tau, out);
}

TrackerStatus OptimizingTracker::resteer(const TrackerInput& in, double tau, TrackerOutput& out) {
  const ReferenceLeg& leg = ref_.legs()[static_cast<std::size_t>(leg_)];
  const RobotLimits& lim = config_.limits;
  PerWheel<double> target{};
  for (std::size_t k = 0; k < kWheels; ++k)
    target[k] = std::clamp(leg.start_delta[k], lim.commandMin(), lim.commandMax());
  bool moving = false;
  for (double v : prev_.V) moving = moving || v != 0.0;
  bool aligned = !moving;
  const double tol = config_.align_tolerance;
  // The commands must have stopped turning too: a wheel still turning at the handover must go
  // on turning (the steering acceleration limit), past angles no ICR gives all four wheels
  // (measured on point_turn_go: the first programs were infeasible). The braked re-steer below
  // arrives turning at most steer_accel_max dt, so this only holds back a handover whose
  // wheels were already at their targets, still turning from the leg before.
  const double still = lim.steer_accel_max * config_.dt;
  for (std::size_t k = 0; k < kWheels; ++k)
    aligned = aligned && std::abs(prev_.delta[k] - target[k]) <= 1e-9 &&
              std::abs(in.delta[k] - target[k]) <= tol && std::abs(prev_rate_[k]) <= still;
  if (tau >= leg.t_begin) {
    const double held = clock_.hold(in.t);  // the reference waits for the wheels
    if (aligned) {
      clock_.release();
      mode_ = TrackerMode::Tracking;
      prev_chart_ = ref_.sample(leg.t_begin).chart;
      lag_chart_ = prev_chart_.normalized();  // the wheels are at the leg's start angles
      plan_->valid = false;
      horizon_->plan_valid = false;
      solver_->forgetWarmStart();
      return TrackerStatus::Working;
    }
    tau = held;
  }
  WheelCommands cmd = stopCommand(config_, prev_.delta, prev_.V);
  // At rest the wheels turn to their targets (enforceLimits: at most at the rate limit) and
  // arrive there at rest, so the handover never meets a wheel still turning, which the next
  // commands could not stop before it passed its target (the steering acceleration limit).
  if (!moving)
    for (std::size_t k = 0; k < kWheels; ++k)
      cmd.delta[k] = brakedSteerTowards(lim, prev_.delta[k], target[k], config_.dt);
  out.mode = TrackerMode::Resteering;
  out.icr = Icr();
  out.twist = Twist{};
  finishOutput(in, cmd, out);
  out.reference_time = tau;
  return TrackerStatus::Working;
}

void OptimizingTracker::finishOutput(const TrackerInput& in, WheelCommands cmd,
                                     TrackerOutput& out) {
  out.unclamped = cmd;
  out.limited = enforceLimits(config_, cmd, prev_.delta, prev_.V, in.delta, prev_rate_);
  out.commands = cmd;
  remember(cmd);
}

void OptimizingTracker::remember(const WheelCommands& cmd) {
  for (std::size_t i = 0; i < kWheels; ++i)
    prev_rate_[i] = (cmd.delta[i] - prev_.delta[i]) / config_.dt;
  prev_ = cmd;
}

TrackerStatus OptimizingTracker::track(const TrackerInput& in, double tau, TrackerOutput& out) {
  out.mode = TrackerMode::Tracking;
  out.reference_time = tau;
  // Finished: the reference has ended and the robot is there (or the grace time is over).
  if (leg_ + 1 == static_cast<int>(ref_.legs().size()) &&
      detail::finished(config_, ref_, tau, in.pose)) {
    out.icr = Icr();
    out.twist = Twist{};
    finishOutput(in, stopCommand(config_, prev_.delta, prev_.V), out);
    return TrackerStatus::Finished;
  }
  updateSlipCompensation(in, tau);
  if (config_.solver.horizon_steps > 0) return trackHorizon(in, tau, out);
  detail::StepProblemData d;
  Vars x{};
  prepareProblem(in, tau, plan_->valid, d, x.data());
  Vars start = x;
  bool out_of_time = false;
  bool ok = solve(d, start.data(), x.data(), out, out_of_time);
  // The warm start failed within the budget (Ipopt at its iteration limit, far from the last
  // plan's point): once more from a cold start (the previous command's ICR at rest, its
  // planes and targets), as the first step of a leg starts. Measured: the default plan of
  // yard_cross seed 1 fell back at 29.16 s after 40 iterations; from the cold start the step
  // converges in 14 (docs/metrics.md, "Cold restarts"). At worst the step takes twice the
  // solves it would (Ipopt: two budgets; NLopt: its hard and soft programs twice).
  if (!ok && plan_->valid && !out_of_time) {
    detail::StepProblemData cold;
    Vars y{};
    prepareProblem(in, tau, false, cold, y.data());
    const Vars cold_start = y;
    const int first = out.iterations;
    if (solve(cold, cold_start.data(), y.data(), out, out_of_time)) {
      x = y;
      ok = true;
      ++stats_.cold_restarts;
    }
    out.iterations += first;
  }
  const TrackerStatus result = ok ? TrackerStatus::Working : fallBack(d, start.data(), x.data());
  const TrackerStatus r = command(in, x.data(), result, out);
  std::copy(x.begin(), x.end(), plan_->x.begin());
  plan_->valid = true;
  return r;
}

// The short program of this step, from the last plan (from_plan) or cold, and its start x.
void OptimizingTracker::prepareProblem(const TrackerInput& in, double tau, bool from_plan,
                                       detail::StepProblemData& d, double* x) const {
  setUpProblem(in, d);
  warmStart(d, x, from_plan);
  d.lag = d.lag && detail::lagOnPlane(d.plane[0], lag_chart_, d.lag_chart);
  setTargets(in, tau, d);
  setSteeringArcs(in, d);
}

// What the program knows besides the targets: geometry, limits (with kMargin), the previous
// command and the horizon's step lengths.
void OptimizingTracker::setUpProblem(const TrackerInput& in, detail::StepProblemData& d) const {
  const RobotGeometry& geom = config_.geometry;
  const RobotLimits& lim = config_.limits;
  d.horizon = config_.solver.horizon;
  d.p = geom.p();
  for (int i = 0; i < kWheels; ++i) d.wheel[static_cast<std::size_t>(i)] = geom.wheel(i);
  d.v_max = lim.v_max * kMargin;
  d.mu_g = lim.mu * lim.g * kMargin;
  d.branch = ref_.legs()[static_cast<std::size_t>(leg_)].branch;
  d.V_prev = prev_.V;
  d.start = in.pose;
  d.chart_prev = prev_chart_;
  d.weights = config_.weights;
  d.speed_bound = 4.0 * lim.v_max;
  const double lag_tau = modelledLag();
  d.lag = lag_tau > 0.0 && config_.solver.chart == IcrChart::Direction;
  // Soft drive rows: feasible from any measured state whose first arcs are (step_problem.hpp).
  // With the hard rows random_1 (bench track, MuJoCo) fell back 16 times near v_max at the
  // friction limit and did not finish. Ipopt always solves the soft program (3 % more step
  // time); NLopt the hard one first, whose dense SLSQP step takes a third of the soft one's
  // time (0.10 against 0.30 ms p50), and the soft one only where that fails (solve()).
  d.soft_drive = kind_ == SolverKind::Ipopt;
  for (int k = 0; k < d.horizon; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    d.step_dt[kk] = k == 0 ? config_.dt : config_.solver.horizon_step;
    const double dv = lim.drive_accel_max * d.step_dt[kk] * kMargin;
    d.dv_max[kk] = std::max(0.5 * dv, dv - kDriveSlack);
    if (d.lag) {
      const detail::LagShares sh = detail::lagShares(d.step_dt[kk], lag_tau);
      d.lag_end[kk] = sh.end;
      d.lag_mean[kk] = sh.mean;
    }
  }
}

// Start point: the previous plan shifted by one step, or the previous chart at rest; each
// step's chart plane is tangent at its start direction.
void OptimizingTracker::warmStart(detail::StepProblemData& d, double* x, bool from_plan) const {
  const int H = d.horizon;
  for (int k = 0; k < H; ++k) {
    const int src = kVarsPerStep * std::min(k + 1, H - 1);
    Eigen::Vector3d c = prev_chart_;
    double s = 0.0;
    if (from_plan) {
      const auto& p = plan_->x;
      c = {p[static_cast<std::size_t>(src)], p[static_cast<std::size_t>(src + 1)],
           p[static_cast<std::size_t>(src + 2)]};
      s = p[static_cast<std::size_t>(src + 3)];
    }
    const double n = c.norm();
    if (!(n > 1e-9)) c = prev_chart_.normalized(); else { s *= n; c /= n; }
    d.plane[static_cast<std::size_t>(k)] = c;
    double* xk = x + kVarsPerStep * k;
    xk[0] = c.x();
    xk[1] = c.y();
    xk[2] = c.z();
    xk[3] = s;
  }
}

// Recovery targets. Aiming every step at the reference itself asks for a correction that
// removes an error within the horizon (a few tenths of a second), at a lateral or heading
// speed the steering cannot take back in time: the horizon does not see the rate limit
// beyond its end, and the correction overshoots (for errors of centimetres, a limit cycle
// of the steering at its rate limit). Instead each step aims at the reference plus what is
// left of the current error on the switching curve of the deceleration `a` the actuators
// can deliver (recoveredError). Laterally and in heading (p * yaw) that is the steering
// turning the wheels' velocities, v * steer_rate_max, so the error is removed as the robot
// drives (not by turning the wheels sideways while the reference pulls away: at the
// steering range's end the short horizon cannot see the way back), plus, once the
// reference has stopped, the drive acceleration. Along the path: the drive acceleration.
// kRecoveryAuthority keeps a margin for the steering lag and the other axes. Errors
// below the distance the actuators cover in two control periods, a (2 dt)^2 / 2 (with the
// drive acceleration laterally too), are still removed within the horizon as before.
// Each step also gets the reference's twist and ICR direction at its midpoint, in the
// robot's frame (needs the warm start's planes).
void OptimizingTracker::setTargets(const TrackerInput& in, double tau,
                                   detail::StepProblemData& d) const {
  setTargets(in, tau, d.horizon, d.step_dt.data(), d.plane.data(), d.target.data());
}

void OptimizingTracker::setTargets(const TrackerInput& in, double tau, int steps,
                                   const double* step_dt, const Eigen::Vector3d* plane,
                                   detail::StepTarget* target) const {
  const RobotGeometry& geom = config_.geometry;
  const RobotLimits& lim = config_.limits;
  const ReferenceSample now = ref_.sampleWithinLeg(tau, leg_);
  const double chi_now = travelAngle(now, now.pose.yaw);
  const double ex = in.pose.x - now.pose.x, ey = in.pose.y - now.pose.y;
  const double e_cross = crossTrack(now, in.pose, chi_now);
  const double e_along = std::cos(chi_now) * ex + std::sin(chi_now) * ey;
  const double e_heading = geom.p() * angleDiff(in.pose.yaw, now.pose.yaw);
  const double e_slip = e_cross - slip_->offset();  // aims beside the reference in a turn
  double wheel_speed = 0.0;  // the reference's mean wheel speed
  for (int i = 0; i < kWheels; ++i) {
    const Eigen::Vector2d& P = geom.wheel(i);
    wheel_speed += 0.25 * std::hypot(now.twist.vx - now.twist.omega * P.y(),
                                     now.twist.vy + now.twist.omega * P.x());
  }
  // The commands' steering takes steer_rate_max / steer_accel_max to reach its rate; beyond
  // kFullRateTime the lateral authority shrinks with the square of the ratio (measured: the
  // field platform, 0.2 s, oscillates by centimetres without it and by 7 mm with the plain
  // ratio; the paper robot and the Ranger, 0.1 s, keep the full authority).
  const double slow = std::min(1.0, kFullRateTime * lim.steer_accel_max / lim.steer_rate_max);
  const double steer_accel = kRecoveryAuthority * wheel_speed * lim.steer_rate_max * slow * slow;
  const double drive_accel = kRecoveryAuthority * lim.drive_accel_max;
  const double a_lateral = steer_accel + (now.stationary ? drive_accel : 0.0);
  const double direct_span = 2.0 * config_.dt * config_.dt;  // (2 dt)^2 / 2
  const double direct_lateral = (steer_accel + drive_accel) * direct_span;
  const double direct_along = drive_accel * direct_span;

  double t_end = tau, elapsed = 0.0;
  for (int k = 0; k < steps; ++k) {
    const double h = step_dt[k];
    const ReferenceSample mid = ref_.sampleWithinLeg(t_end + 0.5 * h, leg_);
    t_end += h;
    elapsed += h;
    const ReferenceSample end = ref_.sampleWithinLeg(t_end, leg_);
    detail::StepTarget& tg = target[k];
    const double chi = travelAngle(mid, end.pose.yaw);
    tg.cos_chi = std::cos(chi);
    tg.sin_chi = std::sin(chi);
    const double T = config_.recovery_time_constant;
    const double left_cross = recoveredError(e_slip, a_lateral, direct_lateral, elapsed, T);
    const double left_along = recoveredError(e_along, drive_accel, direct_along, elapsed, T);
    const double left_heading = recoveredError(e_heading, a_lateral, direct_lateral, elapsed, T);
    tg.x = end.pose.x + left_along * tg.cos_chi - left_cross * tg.sin_chi;
    tg.y = end.pose.y + left_along * tg.sin_chi + left_cross * tg.cos_chi;
    tg.yaw = in.pose.yaw + angleDiff(end.pose.yaw, in.pose.yaw) + left_heading / geom.p();
    const double heading_error = angleDiff(mid.pose.yaw, in.pose.yaw);
    tg.twist = rotateChart(detail::twistToChart(geom, mid.twist), heading_error);
    const Eigen::Vector3d rc = rotateChart(mid.chart, heading_error);
    const double dn = plane[k].dot(rc);
    tg.chart = dn > 0.2 ? Eigen::Vector3d(rc / dn) : plane[k];
  }
}

// The reference's phi = v^2 omega now and the measured cross-track error feed the cornering
// slip compensation (slip_compensation.hpp), whose offset setTargets aims beside the reference.
void OptimizingTracker::updateSlipCompensation(const TrackerInput& in, double tau) {
  const ReferenceSample now = ref_.sampleWithinLeg(tau, leg_);
  const double v2 = now.twist.vx * now.twist.vx + now.twist.vy * now.twist.vy;
  const double phi = now.stationary ? 0.0 : v2 * now.twist.omega;
  slip_->update(crossTrack(now, in.pose, travelAngle(now, now.pose.yaw)), phi);
}

// Each wheel's branch-oriented velocity must lie, at the end of each horizon step, in the
// steering arc reachable by then (reachableArc, the same arc enforceLimits applies), narrowed
// to the lag's lead of where the wheel can be by then from its measured rate (steerReach)
// when that leaves an arc.
void OptimizingTracker::setSteeringArcs(const TrackerInput& in,
                                        detail::StepProblemData& d) const {
  const PerWheel<double>& branch = ref_.legs()[static_cast<std::size_t>(leg_)].branch;
  double elapsed = 0.0;
  for (int k = 0; k < d.horizon; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    elapsed += d.step_dt[kk];
    for (std::size_t i = 0; i < kWheels; ++i) {
      const SteeringArc arc = steeringArc(in, i, k, elapsed);
      d.cone_lo[kk][i] = branch[i] * unit(arc.lo);
      d.cone_hi[kk][i] = branch[i] * unit(arc.hi);
    }
  }
}

// The steering lag the short program predicts (s; 0: none).
double OptimizingTracker::modelledLag() const {
  return config_.steer_lag_share * config_.limits.steer_lag_tau;
}

SteeringArc OptimizingTracker::steeringArc(const TrackerInput& in, std::size_t i, int k,
                                           double elapsed) const {
  const RobotLimits& lim = config_.limits;
  const double max_elapsed = kMaxReach / lim.steer_rate_max;
  SteeringArc arc =
      reachableArc(lim, prev_.delta[i], in.delta[i], std::min(elapsed, max_elapsed));
  // The measured rate: where the wheel can be by then, plus the lag's lead.
  const double lag = lim.steer_rate_max * lim.steer_lag_tau;
  const double up = in.delta[i] + steerReach(in.delta_rate[i], lim.steer_accel_max,
                                             lim.steer_rate_max, elapsed) + lag;
  const double down = in.delta[i] - steerReach(-in.delta_rate[i], lim.steer_accel_max,
                                               lim.steer_rate_max, elapsed) - lag;
  if (std::max(arc.lo, down) <= std::min(arc.hi, up))
    arc = {std::max(arc.lo, down), std::min(arc.hi, up)};
  // The steering acceleration of the commands from the previous command's rate: exactly
  // (enforceLimits' accelArc) in the first step, after it the continuous reach plus half
  // of what commands changing their rate once a control period gain on it (a dt T / 2).
  // Measured: with no gain Ipopt times out on random_1, with all of it the paper robot's
  // crab recovery settles 17 mm off; with half both pass.
  SteeringArc acc = accelArc(lim, prev_.delta[i], prev_rate_[i], config_.dt);
  if (k > 0) {
    const double gain = 0.25 * lim.steer_accel_max * config_.dt * elapsed;
    acc = {prev_.delta[i] - steerReach(-prev_rate_[i], lim.steer_accel_max,
                                       lim.steer_rate_max, elapsed) - gain,
           prev_.delta[i] + steerReach(prev_rate_[i], lim.steer_accel_max,
                                       lim.steer_rate_max, elapsed) + gain};
  }
  if (std::max(arc.lo, acc.lo) <= std::min(arc.hi, acc.hi))
    arc = {std::max(arc.lo, acc.lo), std::min(arc.hi, acc.hi)};
  return arc;
}

bool OptimizingTracker::solve(const detail::StepProblemData& d, const double* start, double* x,
                              TrackerOutput& out, bool& out_of_time) {
  out.solver_ran = true;
  out_of_time = false;
  bool ok = solveOnce(d, x, out.iterations, out_of_time);
  // The hard program failed (NLopt): the soft one from the same start, unless the budget is
  // spent. SLSQP can report convergence at a point that violates rows of the soft program (an
  // extreme case in test_step_problem.cpp); solveOnce checks feasibility, so that falls back.
  if (!ok && !d.soft_drive && !out_of_time) {
    detail::StepProblemData soft = d;
    soft.soft_drive = true;
    std::copy(start, start + kMaxVars, x);
    const int first = out.iterations;
    ok = solveOnce(soft, x, out.iterations, out_of_time);
    out.iterations += first;
  }
  return ok;
}

bool OptimizingTracker::solveOnce(const detail::StepProblemData& d, double* x, int& iterations,
                                  bool& out_of_time) {
  if (config_.solver.chart == IcrChart::RadiusAzimuth)
    return solveRadiusAzimuth(*solver_, config_.solver, d, x, iterations, out_of_time);
  const detail::StepProblem problem(d);
  const detail::StepSolveOutcome res = solver_->solve(problem, x);
  iterations = res.iterations;
  out_of_time = res.out_of_time;
  return res.converged && problem.maxViolation(x) <= kFeasible;
}

TrackerStatus OptimizingTracker::fallBack(const detail::StepProblemData& d, const double* start,
                                          double* x) {
  // Fallback 1: the previous plan's next step, if it still meets this step's constraints
  // (the hard ones: no slacks).
  detail::StepProblemData one = d;
  one.horizon = 1;
  one.soft_drive = false;
  if (plan_->valid && detail::StepProblem(one).maxViolation(start) <= kFeasible) {
    std::copy(start, start + kMaxVars, x);
    ++stats_.fallbacks_shifted;
    return TrackerStatus::FallbackShifted;
  }
  std::fill(x, x + kMaxVars, 0.0);
  geometricFallback(d.branch, x);
  return TrackerStatus::FallbackGeometric;
}

// Fallback 2: keep the previous command's ICR, brake at the acceleration limit.
void OptimizingTracker::geometricFallback(const PerWheel<double>& branch, double* x) {
  const RobotGeometry& geom = config_.geometry;
  const Eigen::Vector3d c = prev_chart_.normalized();
  double wmax = 1e-9;
  for (int i = 0; i < kWheels; ++i) wmax = std::max(wmax, chartWheelVelocity(geom, i, c).norm());
  double s = 0.0;
  for (std::size_t i = 0; i < kWheels; ++i) s = std::max(s, std::abs(prev_.V[i]));
  s = std::max(0.0, s - config_.limits.drive_accel_max * config_.dt) / wmax;
  // Sign of the motion along c: that of the previous wheel speeds along the branch.
  double dir = 0.0;
  for (std::size_t i = 0; i < kWheels; ++i) dir += prev_.V[i] * branch[i];
  x[0] = c.x();
  x[1] = c.y();
  x[2] = c.z();
  x[3] = dir < 0.0 ? -s : s;
  ++stats_.fallbacks_geometric;
  solver_->forgetWarmStart();
}

// The command of the first step: the constrained algorithm (paper eqs. 46-55) for the chosen
// ICR, then enforceLimits; x becomes the next warm start.
TrackerStatus OptimizingTracker::command(const TrackerInput& in, double* x, TrackerStatus result,
                                         TrackerOutput& out) {
  const RobotGeometry& geom = config_.geometry;
  const PerWheel<double>& branch = ref_.legs()[static_cast<std::size_t>(leg_)].branch;
  // A yaw rate at the solver's round-off level is a translation (R = inf rather than R ~ 1e14).
  if (std::abs(x[2]) < 1e-9 * std::hypot(x[0], x[1])) x[2] = 0.0;
  const Eigen::Vector3d c(x[0], x[1], x[2]);
  const double s = x[3];
  const Twist unit_twist{c.x(), c.y(), c.z() / geom.p()};
  const Twist twist{s * unit_twist.vx, s * unit_twist.vy, s * unit_twist.omega};
  const bool moving = std::abs(s) * c.norm() > 1e-12;
  IcrMotion motion = IcrMotion::fromTwist(moving ? twist : unit_twist);
  ManeuverOptions mo;
  mo.algorithm = Algorithm::Constrained;
  mo.singular = SingularPolicy::Hold;
  mo.current_delta = prev_.delta;
  WheelCommands cmd = maneuver(geom, motion, mo);
  for (std::size_t i = 0; i < kWheels; ++i) {
    if (!moving) cmd.V[i] = 0.0;
    if (cmd.singular[i]) continue;
    // Keep the leg's branch where the constrained algorithm's choice is ambiguous (a wheel
    // exactly sideways): the rolling direction must be branch * w_i.
    const int wi = static_cast<int>(i);
    const Eigen::Vector2d w = branch[i] * chartWheelVelocity(geom, wi, c);
    cmd.set(wi, cmd.setpoint(wi).alignedWith(w));
  }
  if (!moving) cmd.omega = 0.0;
  out.icr = motion.icr;
  out.twist = moving ? twist : Twist{};
  finishOutput(in, cmd, out);
  prev_chart_ = c.normalized();
  if (const double lag_tau = modelledLag(); lag_tau > 0.0)  // the wheels' motion one period on
    lag_chart_ = detail::lagTowards(lag_chart_, prev_chart_, detail::lagShares(config_.dt, lag_tau).end);
  return result;
}

}  // namespace fourws::tracking
