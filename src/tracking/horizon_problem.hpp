#pragma once
// The receding-horizon program of the optimizing tracker (internal).
//
// N steps; step 0 lasts one control period, the others horizon_dt each. Multiple shooting:
// step k's variables (kHorizonVars of them, then its slacks; from horizonOffset(k)) are its
// motion in the chart
// of step_problem.hpp (c_x, c_y, c_w, s: twist s (c_x, c_y, c_w / p)), the pose at its end
// (X, Y, Theta), the constrained algorithm's steering angle of each wheel at it (delta_1..4),
// and the slacks of its soft rows (below), so that every constraint and every objective term
// depends on the variables of at most three consecutive steps and the Jacobian and the
// Hessian are banded by step.
//
// Rows of step k (kHorizonRows of them, at kHorizonRows * k), with w_i = w_i(c_k) the wheel
// velocities per unit speed (chart.hpp) and b_i the leg's drive branch:
//   0       n_k . c_k = 1                                   (chart plane)
//   1..3    pose_k = pose_{k-1} + h_k (R(mid) (s c_x, s c_y), s c_w / p),
//           mid = Theta_{k-1} + h_k s c_w / (2 p)          (midpoint rule; pose_{-1} = start)
//   4..7    sin(delta_i) w_x - cos(delta_i) w_y = 0         (delta_i on w_i's line)
//   8..11   b_i (cos(delta_i) w_x + sin(delta_i) w_y) >= 0  (and along b_i w_i: eqs. 46-49)
//   12..15  s^2 |w_i|^2 / v_max^2 <= 1                      (eq. 44/56 speed)
//   16..19  (s^2 |w_i| |c_w| / (p mu g))^2 <= 1             (eq. 44/56 friction)
//   20..23  |b_i s n_i(c_k) - (same at k-1)| <= a_drive h_k (n_i = sqrt(|w_i|^2 + eps^2);
//           at k = 0 the previous command's V_i)
//   24..27  |delta_k - delta_{k-1}| <= rate_max h_k         (steering rate; delta_{-1} the
//           previous command)
//   28..31  |(delta_k - delta_{k-1}) / h_k - (delta_{k-1} - delta_{k-2}) / h_{k-1}|
//             <= accel_max (h_k + h_{k-1}) / 2              (steering acceleration; at k = 0
//           against the previous command's rate, over h_0; at k = 0 both unbounded: the
//           arcs of step 0 hold them)
// Soft rows: in the first kSoftSteps steps, the bounded rows of 20..31 (drive acceleration;
// steering rate and acceleration from step 1) each get two slacks sigma+, sigma- >= 0 (after
// the step's kHorizonVars: 8 g + 4 j + i for group g = drive, rate, acceleration, j = 0 for
// sigma+ and 1 for sigma-, wheel i): the row reads r + b (sigma- - sigma+) / kSlackUnit with b
// its bound (a slack is an excess relative to the bound, in units of 1 / kSlackUnit), and the
// objective adds slack_weight / kSlackUnit * sum sigma, an exact L1 penalty: the program
// equals the hard one wherever that is feasible and slack_weight exceeds its multipliers, and
// is feasible from any previous command and measured angles for which step 0's hard rows are
// (its alignment in the steering arcs): standing at step 0's ICR from step 1 on then meets
// every hard row. Two soft steps are the fewest that do: step 1's acceleration row holds step
// 0's rate, which the arcs may force beyond what one step can take back. The speed and
// friction rows stay hard (with the drive rows soft, s = 0 meets them).
// Bounds: delta_i in the steering range; at k = 0 in the arc enforceLimits allows (rate,
// lead, acceleration: command_limits.hpp), so that the first step is sent unclamped.
// Objective: per step the pose error against the timed target (cross-track, along-track,
// p * heading; the last step times `terminal`), the twist error (speed), the chart's distance
// to the reference's direction, its change, and the steering travel
// steering * sum_i (delta_k - delta_{k-1})^2 / h_k (the integral of the squared rate).
// Steering lag (lag, as in step_problem.hpp): the dynamics rows, the twist error and the
// distance to the reference's direction use the motion the lagging wheels make,
// e_k = a_k + m_k (c_k - a_k), with a_0 = lag_chart, a_1 = a_0 + g_0 (c_0 - a_0) and a_k =
// c_{k-1} from step 2 on (the lag done within a step of horizon_dt: exp(-horizon_dt / tau),
// 2 % at 0.1 s and the paper robot's modelled 0.025 s, is left out), so that every row still
// reads at most two consecutive steps; the steering rows stay on the commands.

#include <vector>

#include <Eigen/Core>

#include "fourws/geometry.hpp"
#include "fourws/pose.hpp"
#include "fourws/tracking/tracker_config.hpp"
#include "program.hpp"
#include "step_problem.hpp"

namespace fourws::tracking::detail {

inline constexpr int kHorizonVars = 11;  ///< a step's variables before its slacks
/// Steps with slacks: 8 at step 0 (drive rows), 24 at step 1.
inline constexpr int kSoftSteps = 2;
constexpr int horizonSlacks(int k) { return k == 0 ? 8 : k < kSoftSteps ? 24 : 0; }
/// Index of step k's first variable (k = steps: the number of variables).
constexpr int horizonOffset(int k) {
  int n = kHorizonVars * k;
  for (int i = 0; i < k && i < kSoftSteps; ++i) n += horizonSlacks(i);
  return n;
}
/// The step whose block holds variable j.
constexpr int horizonStepOf(int j) {
  for (int k = 0; k < kSoftSteps; ++k)
    if (j < horizonOffset(k + 1)) return k;
  return kSoftSteps + (j - horizonOffset(kSoftSteps)) / kHorizonVars;
}
inline constexpr int kHorizonRows = 32;

struct HorizonData {
  int steps = 0;
  std::vector<double> h;  ///< step lengths, s
  PerWheel<Eigen::Vector2d> wheel{};
  double p = 1.0, v_max = 1.0, mu_g = 1.0;
  double drive_accel = 1.0;  ///< m/s^2 (the speed change per step: times h_k)
  double drive_slack = 0.0;  ///< m/s taken off each step's drive-acceleration bound
  double rate_max = 1.0, accel_max = 1.0;  ///< steering, rad/s and rad/s^2
  double range_lo = -1.5, range_hi = 1.5;  ///< steering range, rad
  PerWheel<double> first_lo{}, first_hi{};  ///< step 0's steering arcs
  PerWheel<double> branch{};
  PerWheel<double> V_prev{}, delta_prev{}, rate_prev{};  ///< the previous command
  std::vector<Eigen::Vector3d> plane;
  Pose2 start;
  std::vector<StepTarget> target;
  Eigen::Vector3d chart_prev{1.0, 0.0, 0.0};
  TrackerWeights weights{};
  double speed_bound = 3.0, chart_bound = 10.0, pose_bound = 1e6;
  double norm_eps = 1e-3;
  /// Objective per unit of a soft row's excess relative to its bound (exact L1 penalty).
  double slack_weight = kSlackWeight;
  /// Steering lag (header comment): the motion the wheels make at the start (on step 0's
  /// plane), the lag's share of step 0 done by its end, and each step's mean share.
  bool lag = false;
  Eigen::Vector3d lag_chart{1.0, 0.0, 0.0};
  double lag_first_end = 1.0;
  std::vector<double> lag_mean;
  mutable std::vector<double> scratch;  ///< maxViolation's buffers (no allocation per step)
  /// Sizes the step vectors for `n` steps (keeps their capacity).
  void resize(int n);
};

class HorizonProblem final : public Program {
 public:
  /// `data` must outlive the problem.
  explicit HorizonProblem(const HorizonData& data) : d_(data) {}
  const HorizonData& data() const { return d_; }
  int variables() const override { return horizonOffset(d_.steps); }
  int constraints() const override { return kHorizonRows * d_.steps; }
  void variableBounds(double* lower, double* upper) const override;
  void constraintBounds(double* lower, double* upper) const override;
  double objective(const double* x) const override;
  void gradient(const double* x, double* grad) const override;
  void constraintValues(const double* x, double* g) const override;
  int jacobianNonzeros() const override;
  void jacobianStructure(int* rows, int* cols) const override;
  void jacobianValues(const double* x, double* values) const override;
  /// Block tridiagonal: the couplings within each step and between step k's and step k - 1's
  /// variables (horizon_problem.cpp lists them); a fixed count per step.
  int hessianNonzeros() const override;
  void hessianStructure(int* rows, int* cols) const override;
  void hessianValues(const double* x, double obj_factor, const double* lambda,
                     double* values) const override;
  double maxViolation(const double* x) const override;
  /// maxViolation restricted to step 0's rows and variables.
  double firstStepViolation(const double* x) const;

  /// Variables row `c` depends on (global indices, at most kMaxDependencies): those of its
  /// slots in their order, then its slacks.
  int dependencies(int c, int* vars) const;
  static constexpr int kMaxDependencies = 10;
  /// The largest slack of x (0: x meets the hard program's rows).
  double maxSlack(const double* x) const;

 private:
  const HorizonData& d_;
};

/// Poses of the steps of x from their motions, by the dynamics rows (a consistent warm start).
void propagatePoses(const HorizonData& d, double* x);

}  // namespace fourws::tracking::detail
