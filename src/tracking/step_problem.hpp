#pragma once
// The per-step nonlinear program of the optimizing tracker (internal).
//
// Chart: per horizon step k the variables are a chart point c_k = (c_x, c_y, c_w) and a signed
// speed s_k; the body twist is s_k (c_x, c_y, c_w / p). c_k is the direction of the motion, i.e.
// the ICR (C = p (-c_y, c_x) / c_w, R = inf at c_w = 0, R = 0 at c_x = c_y = 0) and stays
// defined when the robot stands still; a linear equation n_k . c_k = 1 (n_k the unit warm-start
// direction) fixes its scale (a gnomonic chart of the sphere of directions, smooth at R -> inf
// and R -> 0, unlike (R, beta_R)). Wheel i's velocity is s_k w_i(c_k) with
// w_i(c) = (c_x - c_w y_i / p, c_y + c_w x_i / p).
//
// Constraints per step k (21):
//   n_k . c_k = 1                                                    (chart)
//   cross(lo_ki, w_i) >= 0, cross(w_i, hi_ki) >= 0      (8, steering: branch_i w_i must lie in
//                    the arc [a_lo, a_hi] reachable at the rate limit, inside [-pi/2, pi/2])
//   s^2 |w_i|^2 / v_max^2 <= 1                                       (4, eq. 44/56 speed)
//   (s^2 |w_i| |c_w| / (p mu g))^2 <= 1                (4, friction: |V_i| |omega| <= mu g,
//                    i.e. |V_i| <= sqrt(mu g r_i) with r_i = |V_i| / |omega|, eq. 44/56)
//   |s_k b_i n_i(c_k) - V_i,k-1| <= a_max dt_k     (4, drive acceleration; n_i = sqrt(|w_i|^2 +
//                    eps^2), V_i,-1 the previous command)
// Soft drive rows (soft_drive): step 0's four drive-acceleration rows each get two slacks
// sigma+, sigma- >= 0 (after all steps' variables: 4 H + 2 i + j, j = 0 for sigma+), the row
// reading r + dv_0 (sigma- - sigma+) / kSlackUnit, and the objective adds
// slack_weight / kSlackUnit * sum sigma (an exact L1 penalty, as horizon_problem.hpp's). The
// program then equals the hard one wherever that is feasible (slack_weight above the rows'
// multipliers), and is feasible whenever step 0's steering arcs are and the later steps' arcs
// contain them (they grow with the elapsed time): s_0 = 0 meets the speed and friction rows,
// and every later step repeating step 0 meets its arcs and its drive rows. From a measured state near v_max at the friction limit, the hard
// program can have no point (the arcs force a direction whose speed limit lies more than one
// step's speed change below the previous command).
// Objective: predicted pose error against the timed reference after each step (midpoint rule
// of the SE(2) motion), cross-track and along-track in the reference's travel direction plus
// p * heading; twist error (speed tracking); distance of c_k to the reference direction;
// change of c between steps (steering motion).
// Steering lag (lag): the wheels follow their commands with a first-order lag tau, so the
// motion of step k is not c_k's but e_k = a_k + m_k (c_k - a_k), where a_k is the motion the
// wheels make at the step's start (a_0 = lag_chart, a_k+1 = a_k + g_k (c_k - a_k)),
// g_k = 1 - exp(-h_k / tau) and m_k = 1 - tau g_k / h_k its mean over the step (the lag of
// each wheel's velocity, which is linear in c). The pose, twist and reference-direction terms
// use e_k; the rows and the steering-motion term keep the commands c_k.
//
// The RadiusAzimuth chart (IcrChart, for the benchmark's comparison only) keeps the same
// layout, constraints and objective but reads step k's variables as (R, beta_R, z, V):
// c = sigma_k (sin beta, -cos beta, p / R), s = V (sigma_k = (-1)^d fixed per step), so the
// origin moves at V about C = R (cos beta, sin beta); z is an unused slot fixed by row 0
// (z = 0) so that both charts share one code path.

#include <array>
#include <vector>

#include <Eigen/Core>

#include "fourws/geometry.hpp"
#include "fourws/pose.hpp"
#include "fourws/tracking/tracker_config.hpp"
#include "program.hpp"

namespace fourws::tracking::detail {

inline constexpr int kMaxHorizon = 6;
inline constexpr int kVarsPerStep = 4;
inline constexpr int kConstraintsPerStep = 21;
inline constexpr int kDriveSlacks = 8;  ///< soft_drive: two per wheel, after the steps' variables
inline constexpr int kMaxMotionVars = kMaxHorizon * kVarsPerStep;
inline constexpr int kMaxVars = kMaxMotionVars + kDriveSlacks;
/// A slack of 1 is an excess of 1 / kSlackUnit of its row's bound (keeps the objective's
/// gradient in the slacks at slack_weight / kSlackUnit, within Ipopt's gradient scaling); the
/// short program's and the horizon's soft rows alike.
inline constexpr double kSlackUnit = 100.0;
/// Objective per unit of a soft row's excess relative to its bound (exact L1 penalty), both
/// programs' default.
inline constexpr double kSlackWeight = 1e4;
inline constexpr int kMaxConstraints = kMaxHorizon * kConstraintsPerStep;

struct StepTarget {
  double x = 0.0, y = 0.0, yaw = 0.0;  ///< reference pose at the step's end (yaw unwrapped)
  double cos_chi = 1.0, sin_chi = 0.0;  ///< reference travel direction (world)
  Eigen::Vector3d twist{0.0, 0.0, 0.0};  ///< reference twist in the chart, robot body frame
  Eigen::Vector3d chart{1.0, 0.0, 0.0};  ///< reference direction scaled onto the step's plane
};

/// A solution of the program: the variables of every horizon step (the next warm start).
struct StepPlan {
  std::array<double, kMaxVars> x{};
  bool valid = false;
};

struct StepProblemData {
  int horizon = 1;
  std::array<double, kMaxHorizon> step_dt{};
  PerWheel<Eigen::Vector2d> wheel{};  ///< contact points
  double p = 1.0;
  double v_max = 1.0;
  double mu_g = 1.0;
  std::array<double, kMaxHorizon> dv_max{};  ///< drive speed change allowed per step
  std::array<PerWheel<Eigen::Vector2d>, kMaxHorizon> cone_lo{}, cone_hi{};
  PerWheel<double> branch{};
  PerWheel<double> V_prev{};
  std::array<Eigen::Vector3d, kMaxHorizon> plane{};
  Pose2 start;  ///< current pose (yaw as is; targets are unwrapped around it)
  std::array<StepTarget, kMaxHorizon> target{};
  Eigen::Vector3d chart_prev{1.0, 0.0, 0.0};  ///< chart of the previous command
  TrackerWeights weights{};
  double speed_bound = 3.0;  ///< |s| bound
  double chart_bound = 10.0;  ///< |c_j| bound
  double norm_eps = 1e-3;
  IcrChart chart = IcrChart::Direction;
  std::array<double, kMaxHorizon> sigma{};  ///< RadiusAzimuth: (-1)^d of each step
  double radius_min = 1e-3, radius_max = 1e3;  ///< RadiusAzimuth: bounds on R
  bool soft_drive = false;  ///< step 0's drive rows soft (header comment)
  /// Steering lag (header comment): the motion the wheels make at the start, on step 0's
  /// plane, and per step the lag's mean and end shares of the way to the step's command.
  bool lag = false;
  Eigen::Vector3d lag_chart{1.0, 0.0, 0.0};
  std::array<double, kMaxHorizon> lag_mean{}, lag_end{};
  double slack_weight = kSlackWeight;  ///< objective per unit of a soft row's excess over its bound
};

/// RadiusAzimuth: step variables (R, beta, 0, V) of a Direction-chart step (c, s), for the
/// rotation direction `sigma`; R clamped to [radius_min, radius_max], beta kept at
/// `beta_hint` when c has no translation part.
void directionToRadiusAzimuth(const StepProblemData& d, double sigma, double beta_hint,
                              const double* c_s, double* rb);
/// RadiusAzimuth -> Direction: (c, s) of step variables (R, beta, z, V).
void radiusAzimuthToDirection(const StepProblemData& d, double sigma, const double* rb,
                              double* c_s);

class StepProblem final : public Program {
 public:
  explicit StepProblem(const StepProblemData& data) : d_(data) {}
  const StepProblemData& data() const { return d_; }
  int variables() const override { return motionVariables() + (d_.soft_drive ? kDriveSlacks : 0); }
  /// The steps' variables (the slacks follow them).
  int motionVariables() const { return kVarsPerStep * d_.horizon; }
  int constraints() const override { return kConstraintsPerStep * d_.horizon; }

  void variableBounds(double* lower, double* upper) const override;
  void constraintBounds(double* lower, double* upper) const override;

  double objective(const double* x) const override;
  void gradient(const double* x, double* grad) const override;
  void constraintValues(const double* x, double* g) const override;

  /// Sparse Jacobian: (row, col) pairs in a fixed order, then values in that order.
  int jacobianNonzeros() const override;
  void jacobianStructure(int* rows, int* cols) const override;
  void jacobianValues(const double* x, double* values) const override;

  /// Lower triangle (row >= col) of the Lagrangian's Hessian, dense in the steps' variables
  /// (the slacks enter linearly).
  int hessianNonzeros() const override { return motionVariables() * (motionVariables() + 1) / 2; }
  void hessianStructure(int* rows, int* cols) const override;
  void hessianValues(const double* x, double obj_factor, const double* lambda,
                     double* values) const override;

  /// Largest violation of the constraints (and bounds) at x.
  double maxViolation(const double* x) const override;

  /// Variables a constraint depends on (global indices, at most kMaxDependencies): its steps'
  /// variables, then its slacks (sigma+, sigma-) if it has any.
  int dependencies(int constraint, int* vars) const;
  /// A coupled row's two steps (8), or a soft row's step and slacks (6).
  static constexpr int kMaxDependencies = 8;
  /// The largest slack of x (0: x meets the hard program's rows).
  double maxSlack(const double* x) const;

 private:
  StepProblemData d_;
};

}  // namespace fourws::tracking::detail
