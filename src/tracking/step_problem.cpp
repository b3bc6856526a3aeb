#include "step_problem.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fourws/angles.hpp"
#include "jet.hpp"

namespace fourws::tracking::detail {
namespace {

constexpr double kInfBound = 1e19;  // Ipopt's "no bound"

using std::cos;
using std::sin;
using std::sqrt;

// Step k's direction c and speed s from its variables v (4 of them) in the data's chart.
template <class T>
void stepMotion(const StepProblemData& d, int k, const T* v, T& cx, T& cy, T& cw, T& s) {
  if (d.chart == IcrChart::Direction) {
    cx = v[0];
    cy = v[1];
    cw = v[2];
  } else {
    const double sg = d.sigma[static_cast<std::size_t>(k)];
    cx = sg * sin(v[1]);
    cy = (-sg) * cos(v[1]);
    cw = (sg * d.p) * reciprocal(v[0]);
  }
  s = v[3];
}

template <class T>
T objectiveT(const StepProblemData& d, const T* x) {
  T px(d.start.x), py(d.start.y), yaw(d.start.yaw);
  T J(0.0);
  T cx_prev(d.chart_prev.x()), cy_prev(d.chart_prev.y()), cw_prev(d.chart_prev.z());
  T ax(d.lag_chart.x()), ay(d.lag_chart.y()), aw(d.lag_chart.z());  // the wheels' motion (lag)
  const TrackerWeights& w = d.weights;
  for (int k = 0; k < d.horizon; ++k) {
    T cx, cy, cw, s;
    stepMotion(d, k, x + 4 * k, cx, cy, cw, s);
    const StepTarget& r = d.target[static_cast<std::size_t>(k)];
    const double h = d.step_dt[static_cast<std::size_t>(k)];
    T ex = cx, ey = cy, ew = cw;  // the motion made: the command's, or its lag
    if (d.lag) {
      const double m = d.lag_mean[static_cast<std::size_t>(k)], g = d.lag_end[static_cast<std::size_t>(k)];
      ex = ax + m * (cx - ax);
      ey = ay + m * (cy - ay);
      ew = aw + m * (cw - aw);
      ax = ax + g * (cx - ax);
      ay = ay + g * (cy - ay);
      aw = aw + g * (cw - aw);
    }
    const T vx = s * ex, vy = s * ey, wp = s * ew;  // twist in the chart: (vx, vy, omega p)
    const T om = wp * (1.0 / d.p);
    const T mid = yaw + om * (0.5 * h);  // midpoint rule of the SE(2) arc
    const T cm = cos(mid), sm = sin(mid);
    px = px + h * (cm * vx - sm * vy);
    py = py + h * (sm * vx + cm * vy);
    yaw = yaw + h * om;
    const T ox = px - r.x, oy = py - r.y;
    const T ea = r.cos_chi * ox + r.sin_chi * oy;
    const T ec = r.cos_chi * oy - r.sin_chi * ox;
    const T eh = (yaw - r.yaw) * d.p;
    J += w.cross_track * (ec * ec) + w.along_track * (ea * ea) + w.heading * (eh * eh);
    const T tx = vx - r.twist.x(), ty = vy - r.twist.y(), tw = wp - r.twist.z();
    J += w.twist * (tx * tx + ty * ty + tw * tw);
    const T qx = ex - r.chart.x(), qy = ey - r.chart.y(), qw = ew - r.chart.z();
    J += w.icr * (qx * qx + qy * qy + qw * qw);
    const T dx = cx - cx_prev, dy = cy - cy_prev, dw = cw - cw_prev;
    J += w.icr_change * (dx * dx + dy * dy + dw * dw);
    cx_prev = cx;
    cy_prev = cy;
    cw_prev = cw;
  }
  return J;
}

// Constraint `c` (global index) of the variables of its step (`cur`) and, for the
// acceleration of steps k >= 1, of the previous step (`prev`).
template <class T>
T constraintT(const StepProblemData& d, int c, const T* cur, const T* prev) {
  const int k = c / kConstraintsPerStep;
  const int m = c % kConstraintsPerStep;
  const auto kk = static_cast<std::size_t>(k);
  if (m == 0) {
    if (d.chart == IcrChart::RadiusAzimuth) return cur[2];
    const Eigen::Vector3d& n = d.plane[kk];
    const T& cx = cur[0];
    const T& cy = cur[1];
    const T& cw = cur[2];
    return n.x() * cx + n.y() * cy + n.z() * cw;
  }
  T cx, cy, cw, s;
  stepMotion(d, k, cur, cx, cy, cw, s);
  auto wheelVel = [&](int i, const T& ax, const T& ay, const T& aw, T& wx, T& wy) {
    const Eigen::Vector2d& P = d.wheel[static_cast<std::size_t>(i)];
    const T r = aw * (1.0 / d.p);
    wx = ax - r * P.y();
    wy = ay + r * P.x();
  };
  if (m <= 8) {
    const int i = (m - 1) / 2;
    T wx, wy;
    wheelVel(i, cx, cy, cw, wx, wy);
    const auto ii = static_cast<std::size_t>(i);
    if ((m - 1) % 2 == 0) {
      const Eigen::Vector2d& lo = d.cone_lo[kk][ii];
      return lo.x() * wy - lo.y() * wx;
    }
    const Eigen::Vector2d& hi = d.cone_hi[kk][ii];
    return hi.y() * wx - hi.x() * wy;
  }
  if (m <= 12) {
    T wx, wy;
    wheelVel(m - 9, cx, cy, cw, wx, wy);
    const T n2 = wx * wx + wy * wy;
    return (s * s) * n2 * (1.0 / (d.v_max * d.v_max));
  }
  if (m <= 16) {
    T wx, wy;
    wheelVel(m - 13, cx, cy, cw, wx, wy);
    const T n2 = wx * wx + wy * wy;
    const T s2 = s * s;
    const double scale = 1.0 / (d.p * d.mu_g);
    const T cws = cw * scale;
    return (s2 * s2) * n2 * (cws * cws);
  }
  const int i = m - 17;
  const double b = d.branch[static_cast<std::size_t>(i)];
  const double e2 = d.norm_eps * d.norm_eps;
  T wx, wy;
  wheelVel(i, cx, cy, cw, wx, wy);
  const T v = b * (s * sqrt(wx * wx + wy * wy + e2));
  if (k == 0) return v - d.V_prev[static_cast<std::size_t>(i)];
  T qx, qy, qw, qs, px, py;
  stepMotion(d, k - 1, prev, qx, qy, qw, qs);
  wheelVel(i, qx, qy, qw, px, py);
  return v - b * (qs * sqrt(px * px + py * py + e2));
}

template <int N, bool H>
void seed(const double* x, int n, Jet<N, H>* jx) {
  for (int j = 0; j < n; ++j) jx[j] = Jet<N, H>::variable(x[j], j);
}

// Rows whose value is linear in the variables (constant Jacobian, no Hessian): the chart row,
// and in the Direction chart the steering arcs too.
bool linearRow(const StepProblemData& d, int c) {
  const int m = c % kConstraintsPerStep;
  return m == 0 || (m <= 8 && d.chart == IcrChart::Direction);
}

bool coupled(int c) { return c >= kConstraintsPerStep && c % kConstraintsPerStep >= 17; }

// Step 0's drive rows, soft with soft_drive: wheel (c - 17)'s slacks follow the steps' variables.
constexpr int kFirstDriveRow = 17;
bool softRow(const StepProblemData& d, int c) {
  return d.soft_drive && c >= kFirstDriveRow && c < kConstraintsPerStep;
}
int slackVar(const StepProblemData& d, int c, bool minus) {
  return kVarsPerStep * d.horizon + 2 * (c - kFirstDriveRow) + (minus ? 1 : 0);
}
// A soft row's slack term dv_0 (sigma- - sigma+) / kSlackUnit: the coefficient of sigma+.
double slackCoefficient(const StepProblemData& d) { return -d.dv_max[0] / kSlackUnit; }
// The exact L1 penalty on the slacks (linear: no Hessian).
double slackGradient(const StepProblemData& d) { return d.slack_weight / kSlackUnit; }

// Constraint c as a jet of its local variables: prev step's 4 (coupled only) then its step's 4.
template <int L, bool H>
Jet<L, H> localJet(const StepProblemData& d, int c, const double* x) {
  const int k = c / kConstraintsPerStep;
  std::array<Jet<L, H>, 8> loc;
  int off = 0;
  if constexpr (L == 8) {
    for (int j = 0; j < 4; ++j) loc[static_cast<std::size_t>(j)] = Jet<L, H>::variable(x[4 * (k - 1) + j], j);
    off = 4;
  }
  for (int j = 0; j < 4; ++j)
    loc[static_cast<std::size_t>(off + j)] = Jet<L, H>::variable(x[4 * k + j], off + j);
  return constraintT(d, c, loc.data() + off, loc.data());
}

template <int N>
void objectiveGradientN(const StepProblemData& d, const double* x, double* grad) {
  std::array<Jet<N, false>, N> jx;
  seed(x, N, jx.data());
  const Jet<N, false> J = objectiveT(d, jx.data());
  for (int i = 0; i < N; ++i) grad[i] = J.g[static_cast<std::size_t>(i)];
}

// Adds factor * the objective's Hessian to `lower` (lower triangle, tri() order).
template <int N>
void objectiveHessianN(const StepProblemData& d, const double* x, double factor, double* lower) {
  std::array<Jet<N, true>, N> jx;
  seed(x, N, jx.data());
  const Jet<N, true> J = objectiveT(d, jx.data());
  for (int i = 0; i < N * (N + 1) / 2; ++i) lower[i] += factor * J.h[static_cast<std::size_t>(i)];
}

}  // namespace

void directionToRadiusAzimuth(const StepProblemData& d, double sigma, double beta_hint,
                              const double* c_s, double* rb) {
  const double cx = c_s[0], cy = c_s[1], cw = c_s[2], s = c_s[3];
  const double nxy = std::hypot(cx, cy);
  // sigma (sin beta, -cos beta) is the direction of (c_x, c_y).
  rb[1] = nxy > 1e-12 ? std::atan2(sigma * cx, -sigma * cy) : beta_hint;
  const double R = std::abs(cw) > 0.0 ? d.p * nxy / std::abs(cw) : d.radius_max;
  rb[0] = std::clamp(R, d.radius_min, d.radius_max);
  rb[2] = 0.0;
  rb[3] = s * nxy;
}

void radiusAzimuthToDirection(const StepProblemData& d, double sigma, const double* rb,
                              double* c_s) {
  c_s[0] = sigma * std::sin(rb[1]);
  c_s[1] = -sigma * std::cos(rb[1]);
  c_s[2] = sigma * d.p / rb[0];
  c_s[3] = rb[3];
}

int StepProblem::dependencies(int c, int* vars) const {
  const int k = c / kConstraintsPerStep;
  const int m = c % kConstraintsPerStep;
  int n = 0;
  if (m >= 17 && k > 0)
    for (int j = 0; j < kVarsPerStep; ++j) vars[n++] = 4 * (k - 1) + j;
  const int count = (m >= 1 && m <= 8) || m == 0 ? 3 : 4;  // chart and cones: not s
  for (int j = 0; j < count; ++j) vars[n++] = 4 * k + j;
  if (softRow(d_, c)) {
    vars[n++] = slackVar(d_, c, false);
    vars[n++] = slackVar(d_, c, true);
  }
  return n;
}

double StepProblem::maxSlack(const double* x) const {
  double v = 0.0;
  for (int j = motionVariables(); j < variables(); ++j) v = std::max(v, x[j]);
  return v;
}

void StepProblem::variableBounds(double* lower, double* upper) const {
  for (int k = 0; k < d_.horizon; ++k) {
    if (d_.chart == IcrChart::RadiusAzimuth) {
      lower[4 * k] = d_.radius_min;
      upper[4 * k] = d_.radius_max;
      lower[4 * k + 1] = -2.0 * kPi;  // beta: unwrapped around the warm start
      upper[4 * k + 1] = 2.0 * kPi;
      lower[4 * k + 2] = -d_.chart_bound;
      upper[4 * k + 2] = d_.chart_bound;
      lower[4 * k + 3] = -d_.speed_bound;
      upper[4 * k + 3] = d_.speed_bound;
      continue;
    }
    for (int j = 0; j < 3; ++j) {
      lower[4 * k + j] = -d_.chart_bound;
      upper[4 * k + j] = d_.chart_bound;
    }
    lower[4 * k + 3] = -d_.speed_bound;
    upper[4 * k + 3] = d_.speed_bound;
  }
  for (int j = motionVariables(); j < variables(); ++j) {
    lower[j] = 0.0;
    upper[j] = kInfBound;
  }
}

void StepProblem::constraintBounds(double* lower, double* upper) const {
  for (int c = 0; c < constraints(); ++c) {
    const int k = c / kConstraintsPerStep;
    const int m = c % kConstraintsPerStep;
    if (m == 0) {
      lower[c] = upper[c] = d_.chart == IcrChart::Direction ? 1.0 : 0.0;
    } else if (m <= 8) {
      lower[c] = 0.0;
      upper[c] = kInfBound;
    } else if (m <= 16) {
      lower[c] = -kInfBound;
      upper[c] = 1.0;
    } else {
      const double dv = d_.dv_max[static_cast<std::size_t>(k)];
      lower[c] = -dv;
      upper[c] = dv;
    }
  }
}

double StepProblem::objective(const double* x) const {
  double J = objectiveT(d_, x);
  for (int j = motionVariables(); j < variables(); ++j) J += slackGradient(d_) * x[j];
  return J;
}

void StepProblem::gradient(const double* x, double* grad) const {
  switch (d_.horizon) {
    case 1: objectiveGradientN<4>(d_, x, grad); break;
    case 2: objectiveGradientN<8>(d_, x, grad); break;
    case 3: objectiveGradientN<12>(d_, x, grad); break;
    case 4: objectiveGradientN<16>(d_, x, grad); break;
    case 5: objectiveGradientN<20>(d_, x, grad); break;
    default: objectiveGradientN<24>(d_, x, grad); break;
  }
  for (int j = motionVariables(); j < variables(); ++j) grad[j] = slackGradient(d_);
}

void StepProblem::constraintValues(const double* x, double* g) const {
  for (int c = 0; c < constraints(); ++c) {
    const int k = c / kConstraintsPerStep;
    g[c] = constraintT(d_, c, x + 4 * k, k > 0 ? x + 4 * (k - 1) : nullptr);
    if (softRow(d_, c))
      g[c] += slackCoefficient(d_) * (x[slackVar(d_, c, false)] - x[slackVar(d_, c, true)]);
  }
}

int StepProblem::jacobianNonzeros() const {
  int n = 0;
  int deps[kMaxDependencies];
  for (int c = 0; c < constraints(); ++c) n += dependencies(c, deps);
  return n;
}

void StepProblem::jacobianStructure(int* rows, int* cols) const {
  int n = 0;
  int deps[kMaxDependencies];
  for (int c = 0; c < constraints(); ++c) {
    const int nd = dependencies(c, deps);
    for (int a = 0; a < nd; ++a) {
      rows[n] = c;
      cols[n] = deps[a];
      ++n;
    }
  }
}

void StepProblem::jacobianValues(const double* x, double* values) const {
  int deps[kMaxDependencies];
  int n = 0;
  for (int c = 0; c < constraints(); ++c) {
    const int nd = dependencies(c, deps);
    const int m = c % kConstraintsPerStep;
    if (linearRow(d_, c)) {  // the chart row and the Direction chart's arcs: constant rows
      const auto k = static_cast<std::size_t>(c / kConstraintsPerStep);
      if (m == 0) {
        for (int a = 0; a < 3; ++a)
          values[n++] = d_.chart == IcrChart::Direction ? d_.plane[k][a] : (a == 2 ? 1.0 : 0.0);
        continue;
      }
      const auto i = static_cast<std::size_t>((m - 1) / 2);
      const Eigen::Vector2d& P = d_.wheel[i];
      // w = (c_x - c_w y_i / p, c_y + c_w x_i / p)
      if ((m - 1) % 2 == 0) {  // lo.x w_y - lo.y w_x
        const Eigen::Vector2d& lo = d_.cone_lo[k][i];
        values[n++] = -lo.y();
        values[n++] = lo.x();
        values[n++] = (lo.x() * P.x() + lo.y() * P.y()) / d_.p;
      } else {  // hi.y w_x - hi.x w_y
        const Eigen::Vector2d& hi = d_.cone_hi[k][i];
        values[n++] = hi.y();
        values[n++] = -hi.x();
        values[n++] = -(hi.y() * P.y() + hi.x() * P.x()) / d_.p;
      }
      continue;
    }
    const bool soft = softRow(d_, c);
    const int nm = soft ? nd - 2 : nd;  // the steps' variables among the dependencies
    if (coupled(c)) {
      const Jet<8, false> g = localJet<8, false>(d_, c, x);
      for (int a = 0; a < nm; ++a) values[n++] = g.g[static_cast<std::size_t>(a)];
    } else {
      const Jet<4, false> g = localJet<4, false>(d_, c, x);
      for (int a = 0; a < nm; ++a) values[n++] = g.g[static_cast<std::size_t>(a)];
    }
    if (soft) {
      values[n++] = slackCoefficient(d_);
      values[n++] = -slackCoefficient(d_);
    }
  }
}

void StepProblem::hessianStructure(int* rows, int* cols) const {
  int n = 0;
  for (int i = 0; i < motionVariables(); ++i)
    for (int j = 0; j <= i; ++j) {
      rows[n] = i;
      cols[n] = j;
      ++n;
    }
}

void StepProblem::hessianValues(const double* x, double obj_factor, const double* lambda,
                                double* values) const {
  const int N = motionVariables();
  std::array<double, kMaxMotionVars * (kMaxMotionVars + 1) / 2> lower{};
  if (obj_factor != 0.0) {
    switch (d_.horizon) {
      case 1: objectiveHessianN<4>(d_, x, obj_factor, lower.data()); break;
      case 2: objectiveHessianN<8>(d_, x, obj_factor, lower.data()); break;
      case 3: objectiveHessianN<12>(d_, x, obj_factor, lower.data()); break;
      case 4: objectiveHessianN<16>(d_, x, obj_factor, lower.data()); break;
      case 5: objectiveHessianN<20>(d_, x, obj_factor, lower.data()); break;
      default: objectiveHessianN<24>(d_, x, obj_factor, lower.data()); break;
    }
  }
  int deps[kMaxDependencies];
  for (int c = 0; c < constraints(); ++c) {
    if (linearRow(d_, c) || lambda[c] == 0.0) continue;
    // The slacks (last among the dependencies) enter linearly.
    const int nd = dependencies(c, deps) - (softRow(d_, c) ? 2 : 0);
    auto add = [&](const auto& g) {
      for (int a = 0; a < nd; ++a)
        for (int b = 0; b <= a; ++b)  // deps ascend: (deps[a], deps[b]) is in the lower triangle
          lower[static_cast<std::size_t>(tri(deps[a], deps[b]))] +=
              lambda[c] * g.h[static_cast<std::size_t>(tri(a, b))];
    };
    if (coupled(c)) add(localJet<8, true>(d_, c, x));
    else add(localJet<4, true>(d_, c, x));
  }
  std::copy(lower.begin(), lower.begin() + N * (N + 1) / 2, values);
}

double StepProblem::maxViolation(const double* x) const {
  std::array<double, kMaxConstraints> g{}, lo{}, hi{};
  std::array<double, kMaxVars> xl{}, xu{};
  constraintValues(x, g.data());
  constraintBounds(lo.data(), hi.data());
  variableBounds(xl.data(), xu.data());
  double v = 0.0;
  for (int c = 0; c < constraints(); ++c) {
    const auto cc = static_cast<std::size_t>(c);
    if (!std::isfinite(g[cc])) return std::numeric_limits<double>::infinity();
    v = std::max({v, lo[cc] - g[cc], g[cc] - hi[cc]});
  }
  for (int j = 0; j < variables(); ++j) {
    const auto jj = static_cast<std::size_t>(j);
    if (!std::isfinite(x[j])) return std::numeric_limits<double>::infinity();
    v = std::max({v, xl[jj] - x[j], x[j] - xu[jj]});
  }
  return v;
}

}  // namespace fourws::tracking::detail
