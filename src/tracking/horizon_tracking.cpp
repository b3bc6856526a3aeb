// The optimizing tracker's receding-horizon step (horizon_problem.hpp): set up, warm start
// from the shifted plan, solve, fall back, command the first step.
#include <algorithm>
#include <cmath>

#include "fourws/tracking/command_limits.hpp"
#include "fourws/tracking/optimizing_tracker.hpp"
#include "chart.hpp"
#include "horizon_state.hpp"
#include "steering_lag.hpp"
#include "step_solver.hpp"

namespace fourws::tracking {
namespace {

// As in optimizing_tracker.cpp: limits with a relative margin, solutions feasible to this,
// the drive-acceleration slack of the program's smoothed wheel speed.
constexpr double kMargin = 1.0 - 1e-6;
constexpr double kFeasible = 1e-7;
constexpr double kDriveSlack = 1e-5;
// rad kept inside the first step's steering arcs: the alignment rows hold to the solver's
// tolerance (1e-7), so the command's angle (from the chart) may differ from delta_0 by that.
constexpr double kArcInset = 1e-6;
constexpr double kNoBound = 1e19;
constexpr double kShortSteps = 2.0;  // the short program steps weights.twist was tuned with

// A cold start (no plan: the first step, after a re-steer or a geometric fallback) at the
// reference's speed along each step's direction, ramped from the previous command's wheel
// speeds within the drive acceleration and capped by v_max, poses propagated. From rest at
// every step (the warm start's s = 0) Ipopt took 12-25 iterations on corner_90, point_turn_go
// and u_turn (kinematic plant, ideal sensors), one of them at the iteration limit.
void coldSpeeds(const detail::HorizonData& d, double* x) {
  double num = 0.0, den = 0.0, nmax = 1e-9;
  for (std::size_t i = 0; i < kWheels; ++i) {
    const Eigen::Vector2d& P = d.wheel[i];
    const double cw = x[2] / d.p;
    const double n = std::hypot(x[0] - cw * P.y(), x[1] + cw * P.x());
    num += d.branch[i] * d.V_prev[i] * n;
    den += n * n;
  }
  double s_prev = den > 1e-12 ? num / den : 0.0;
  for (int k = 0; k < d.steps; ++k) {
    double* xk = x + detail::horizonOffset(k);
    const Eigen::Vector3d c(xk[0], xk[1], xk[2]);
    nmax = 1e-9;
    for (std::size_t i = 0; i < kWheels; ++i) {
      const Eigen::Vector2d& P = d.wheel[i];
      const double cw = c.z() / d.p;
      nmax = std::max(nmax, std::hypot(c.x() - cw * P.y(), c.y() + cw * P.x()));
    }
    const detail::StepTarget& tg = d.target[static_cast<std::size_t>(k)];
    const double c2 = c.squaredNorm();
    const double s_ref = c2 > 1e-12 ? tg.twist.dot(c) / c2 : 0.0;
    const double ds = 0.9 * d.drive_accel * d.h[static_cast<std::size_t>(k)] / nmax;
    const double s_cap = 0.99 * d.v_max / nmax;
    const double sk = std::clamp(std::clamp(s_ref, s_prev - ds, s_prev + ds), -s_cap, s_cap);
    xk[3] = sk;
    s_prev = sk;
  }
  detail::propagatePoses(d, x);
}

}  // namespace

TrackerStatus OptimizingTracker::trackHorizon(const TrackerInput& in, double tau,
                                              TrackerOutput& out) {
  detail::HorizonState& H = *horizon_;
  detail::HorizonData& d = H.data;
  setUpHorizon(in);
  warmStartHorizon(H.x.data());
  setTargets(in, tau, d.steps, d.h.data(), d.plane.data(), d.target.data());
  if (!H.plan_valid) coldSpeeds(d, H.x.data());
  std::copy(H.x.begin(), H.x.end(), H.start.begin());
  const detail::HorizonProblem problem(d);
  out.solver_ran = true;
  const detail::StepSolveOutcome res = solver_->solve(problem, H.x.data());
  out.iterations = res.iterations;
  // (The solver's multipliers stay where they are: each step of the next warm start is close
  // to the same step of this plan.)
  TrackerStatus result = TrackerStatus::Working;
  if (!res.converged || problem.maxViolation(H.x.data()) > kFeasible) {
    if (H.plan_valid && problem.firstStepViolation(H.start.data()) <= kFeasible) {
      std::copy(H.start.begin(), H.start.end(), H.x.begin());  // the last plan, moved on
      ++stats_.fallbacks_shifted;
      result = TrackerStatus::FallbackShifted;
    } else {
      geometricFallback(d.branch, H.x.data());
      result = TrackerStatus::FallbackGeometric;
    }
  }
  const TrackerStatus r = command(in, H.x.data(), result, out);
  H.plan_valid = result != TrackerStatus::FallbackGeometric;
  if (H.plan_valid) std::copy(H.x.begin(), H.x.end(), H.plan.begin());
  return r;
}

void OptimizingTracker::setUpHorizon(const TrackerInput& in) {
  const RobotGeometry& geom = config_.geometry;
  const RobotLimits& lim = config_.limits;
  detail::HorizonData& d = horizon_->data;
  const int n = config_.solver.horizon_steps;
  d.resize(n);
  for (int k = 0; k < n; ++k)
    d.h[static_cast<std::size_t>(k)] = k == 0 ? config_.dt : config_.solver.horizon_dt;
  for (int i = 0; i < kWheels; ++i) d.wheel[static_cast<std::size_t>(i)] = geom.wheel(i);
  d.p = geom.p();
  d.v_max = lim.v_max * kMargin;
  d.mu_g = lim.mu * lim.g * kMargin;
  d.drive_accel = lim.drive_accel_max * kMargin;
  d.drive_slack = kDriveSlack;
  d.rate_max = lim.steer_rate_max * kMargin;
  d.accel_max = lim.steer_accel_max * kMargin;
  d.range_lo = lim.commandMin();
  d.range_hi = lim.commandMax();
  d.branch = ref_.legs()[static_cast<std::size_t>(leg_)].branch;
  d.V_prev = prev_.V;
  d.delta_prev = prev_.delta;
  d.rate_prev = prev_rate_;
  d.start = in.pose;
  d.chart_prev = prev_chart_;
  d.weights = config_.weights;
  // The twist (speed) error: weights.twist shared by the horizon's steps as by the short
  // program's two, so that it pulls no harder against the pose error over the horizon.
  // Measured (bench track, h11): with weights.twist on every step the speed term held a steady
  // offset (circle_1m, kinematic plant, ideal sensors: 0.18 mm against h0's 0.05 mm; with
  // twist 0 both 0.06 mm), and the horizon was worse than h0 on most analytic paths.
  d.weights.twist = config_.weights.twist * kShortSteps / n;
  d.speed_bound = 4.0 * lim.v_max;
  d.pose_bound = kNoBound;
  const double lag_tau = modelledLag();
  d.lag = lag_tau > 0.0;
  if (d.lag) {
    d.lag_first_end = detail::lagShares(d.h[0], lag_tau).end;
    for (int k = 0; k < n; ++k)
      d.lag_mean[static_cast<std::size_t>(k)] = detail::lagShares(d.h[static_cast<std::size_t>(k)], lag_tau).mean;
  }
  for (std::size_t i = 0; i < kWheels; ++i) {
    const SteeringArc arc = steeringArc(in, i, 0, config_.dt);
    const double inset = std::min(kArcInset, 0.25 * (arc.hi - arc.lo));
    d.first_lo[i] = arc.lo + inset;
    d.first_hi[i] = arc.hi - inset;
  }
}

// Start point: the last plan one control period on, or the previous chart at rest. One
// period on, every step ends dt later than the plan's step k did, a share f = dt / horizon_dt
// of the way to the end of its step k + 1: its motion (and so its angles) is (1 - f) times
// that of step k plus f times that of step k + 1 (the last step repeated). (Shifting by a
// whole step started every solve a step late and out of the first step's steering arcs.)
// Each step's chart plane is tangent at its start direction, its angles are those of the
// constrained algorithm for it (kept within the bounds), its pose is propagated.
void OptimizingTracker::warmStartHorizon(double* x) {
  detail::HorizonState& H = *horizon_;
  detail::HorizonData& d = H.data;
  auto& plane = d.plane;
  const int n = d.steps, V = detail::kHorizonVars;  // (a step's variables before its slacks)
  const double f = std::clamp(config_.dt / config_.solver.horizon_dt, 0.0, 1.0);
  for (int k = 0; k < n; ++k) {
    Eigen::Vector3d c = prev_chart_;
    double s = 0.0;
    const double* src = H.plan.data() + detail::horizonOffset(k);
    if (H.plan_valid) {
      const double* next = H.plan.data() + detail::horizonOffset(std::min(k + 1, n - 1));
      c = (1.0 - f) * Eigen::Vector3d(src[0], src[1], src[2]) +
          f * Eigen::Vector3d(next[0], next[1], next[2]);
      s = (1.0 - f) * src[3] + f * next[3];
    }
    const double norm = c.norm();
    if (!(norm > 1e-9)) c = prev_chart_.normalized(); else { s *= norm; c /= norm; }
    plane[static_cast<std::size_t>(k)] = c;
    double* xk = x + detail::horizonOffset(k);
    xk[0] = c.x();
    xk[1] = c.y();
    xk[2] = c.z();
    xk[3] = s;
    // Slacks at 0 (so that the shifted plan is checked against the hard rows).
    std::fill(xk + V, xk + V + detail::horizonSlacks(k), 0.0);
    for (int i = 0; i < kWheels; ++i) {
      const auto ii = static_cast<std::size_t>(i);
      const Eigen::Vector2d w = d.branch[ii] * detail::chartWheelVelocity(config_.geometry, i, c);
      const double lo = k == 0 ? d.first_lo[ii] : d.range_lo;
      const double hi = k == 0 ? d.first_hi[ii] : d.range_hi;
      const double held = H.plan_valid ? src[7 + i] : prev_.delta[ii];
      const double a = w.norm() > 1e-6 ? std::atan2(w.y(), w.x()) : held;
      xk[7 + i] = std::clamp(a, lo, hi);
    }
  }
  d.lag = d.lag && detail::lagOnPlane(plane[0], lag_chart_, d.lag_chart);  // as step 0's command
  detail::propagatePoses(d, x);
}

}  // namespace fourws::tracking
