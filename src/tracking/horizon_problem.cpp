#include "horizon_problem.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "jet.hpp"

namespace fourws::tracking::detail {
namespace {

constexpr double kInfBound = 1e19;  // Ipopt's "no bound"
constexpr int V = kHorizonVars;  // a step's variables before its slacks
constexpr int kSlots = 10;
constexpr int kTerms = 4;  // objective terms per step (see termValue)

using std::cos;
using std::sin;
using std::sqrt;

// Offsets of a step's variables.
constexpr int kC = 0, kS = 3, kPose = 4, kDelta = 7;
constexpr int kFirstSoftRow = 20;  // rows 20..31 are soft (horizon_problem.hpp)

// Slack variable of soft row m (20..31) of step k: sigma+ (minus = false) or sigma-.
int slackVar(int k, int m, bool minus) {
  const int g = (m - kFirstSoftRow) / 4, i = (m - kFirstSoftRow) % 4;
  return horizonOffset(k) + V + 8 * g + (minus ? 4 : 0) + i;
}

// The values a row or an objective term reads, in its own order: variable `var[j]`, or the
// constant val[j] where var[j] < 0 (quantities before step 0).
struct Slots {
  int n = 0;
  std::array<int, kSlots> var{};
  std::array<double, kSlots> val{};
  void add(int v) { var[static_cast<std::size_t>(n++)] = v; }
  void constant(double x) {
    var[static_cast<std::size_t>(n)] = -1;
    val[static_cast<std::size_t>(n++)] = x;
  }
};

int at(int k, int offset) { return horizonOffset(k) + offset; }

void rowBounds(const HorizonData& d, int c, double& lower, double& upper);
int rowSlacks(const HorizonData& d, int c, int* var, double* coef);

void addChart(Slots& s, int k) {
  for (int j = 0; j < 3; ++j) s.add(at(k, kC + j));
}
void addMotion(Slots& s, int k) {
  addChart(s, k);
  s.add(at(k, kS));
}

// With the lag: what step k's wheels' motion a_k is made of (lagMotion), components
// [first, first + n): step k - 1's chart from step 1 on, else the constants of lag_chart.
void addLagSource(const HorizonData& d, Slots& s, int k, int first, int n) {
  if (!d.lag) return;
  for (int j = first; j < first + n; ++j) {
    if (k > 0) s.add(at(k - 1, kC + j)); else s.constant(d.lag_chart[j]);
  }
}

// Component j of e_k = a_k + m_k (c_k - a_k) (horizon_problem.hpp) from c_k's component and
// its lag source (addLagSource); c itself without the lag.
template <class T>
T lagMotion(const HorizonData& d, int k, int j, const T& c, const T* src) {
  if (!d.lag) return c;
  const auto kk = static_cast<std::size_t>(k);
  const T a = k == 1 ? (1.0 - d.lag_first_end) * d.lag_chart[j] + d.lag_first_end * src[0] : src[0];
  return a + d.lag_mean[kk] * (c - a);
}

void rowSlots(const HorizonData& d, int c, Slots& s) {
  const int k = c / kHorizonRows, m = c % kHorizonRows;
  s.n = 0;
  if (m == 0) return addChart(s, k);
  if (m <= 3) {
    const int j = m - 1;
    const double start[3] = {d.start.x, d.start.y, d.start.yaw};
    s.add(at(k, kPose + j));
    if (k > 0) s.add(at(k - 1, kPose + j)); else s.constant(start[j]);
    if (j < 2) {
      if (k > 0) s.add(at(k - 1, kPose + 2)); else s.constant(d.start.yaw);
      addMotion(s, k);
      addLagSource(d, s, k, 0, 3);
    } else {
      s.add(at(k, kC + 2));
      s.add(at(k, kS));
      addLagSource(d, s, k, 2, 1);
    }
    return;
  }
  if (m <= 11) {
    addChart(s, k);
    s.add(at(k, kDelta + (m - 4) % 4));
    return;
  }
  if (m <= 23) {
    addMotion(s, k);
    if (m >= 20 && k > 0) addMotion(s, k - 1);
    return;
  }
  const int i = (m - 24) % 4;
  const double dp = d.delta_prev[static_cast<std::size_t>(i)];
  s.add(at(k, kDelta + i));
  if (k > 0) s.add(at(k - 1, kDelta + i)); else s.constant(dp);
  if (m >= 28 && k > 0) {
    if (k > 1) s.add(at(k - 2, kDelta + i)); else s.constant(dp);
  }
}

template <class T>
void wheelVelocity(const HorizonData& d, int i, const T* c, T& wx, T& wy) {
  const Eigen::Vector2d& P = d.wheel[static_cast<std::size_t>(i)];
  const T r = c[2] * (1.0 / d.p);
  wx = c[0] - r * P.y();
  wy = c[1] + r * P.x();
}

// b_i s n_i(c): the signed wheel speed of the program (chart + speed slots).
template <class T>
T driveSpeed(const HorizonData& d, int i, const T* cs) {
  T wx, wy;
  wheelVelocity(d, i, cs, wx, wy);
  const double e2 = d.norm_eps * d.norm_eps;
  return d.branch[static_cast<std::size_t>(i)] * (cs[3] * sqrt(wx * wx + wy * wy + e2));
}

template <class T>
T rowValue(const HorizonData& d, int c, const T* s) {
  const int k = c / kHorizonRows, m = c % kHorizonRows;
  const auto kk = static_cast<std::size_t>(k);
  const double h = d.h[kk];
  if (m == 0) {
    const Eigen::Vector3d& n = d.plane[kk];
    return n.x() * s[0] + n.y() * s[1] + n.z() * s[2];
  }
  if (m <= 2) {  // X, Y: slots pose_k, pose_{k-1}, Theta_{k-1}, cx, cy, cw, s (, lag sources)
    const T ex = lagMotion(d, k, 0, s[3], s + 7), ey = lagMotion(d, k, 1, s[4], s + 8);
    const T ew = lagMotion(d, k, 2, s[5], s + 9);
    const T mid = s[2] + ew * s[6] * (0.5 * h / d.p);
    const T vx = s[6] * ex, vy = s[6] * ey;
    const T step = m == 1 ? cos(mid) * vx - sin(mid) * vy : sin(mid) * vx + cos(mid) * vy;
    return s[0] - s[1] - h * step;
  }
  if (m == 3)  // Theta: slots Th_k, Th_k-1, cw, s (, lag source)
    return s[0] - s[1] - lagMotion(d, k, 2, s[2], s + 4) * s[3] * (h / d.p);
  if (m <= 11) {
    const int i = (m - 4) % 4;
    T wx, wy;
    wheelVelocity(d, i, s, wx, wy);
    const T cd = cos(s[3]), sd = sin(s[3]);
    if (m <= 7) return sd * wx - cd * wy;
    return d.branch[static_cast<std::size_t>(i)] * (cd * wx + sd * wy);
  }
  if (m <= 19) {
    T wx, wy;
    wheelVelocity(d, (m - 12) % 4, s, wx, wy);
    const T n2 = wx * wx + wy * wy;
    if (m <= 15) return (s[3] * s[3]) * n2 * (1.0 / (d.v_max * d.v_max));
    const T s2 = s[3] * s[3];
    const T cws = s[2] * (1.0 / (d.p * d.mu_g));
    return (s2 * s2) * n2 * (cws * cws);
  }
  if (m <= 23) {
    const int i = m - 20;
    const T v = driveSpeed(d, i, s);
    if (k == 0) return v - d.V_prev[static_cast<std::size_t>(i)];
    return v - driveSpeed(d, i, s + 4);
  }
  if (m <= 27) return s[0] - s[1];
  const T rate = (s[0] - s[1]) * (1.0 / h);
  if (k == 0) return rate - d.rate_prev[static_cast<std::size_t>(m - 28)];
  return rate - (s[1] - s[2]) * (1.0 / d.h[kk - 1]);
}

bool linearRow(int c) {
  const int m = c % kHorizonRows;
  return m == 0 || m >= 24;
}

void termSlots(const HorizonData& d, int k, int t, Slots& s) {
  s.n = 0;
  if (t == 0) {
    for (int j = 0; j < 3; ++j) s.add(at(k, kPose + j));
  } else if (t == 1) {
    addMotion(s, k);
    addLagSource(d, s, k, 0, 3);
  } else if (t == 2) {
    addChart(s, k);
    for (int j = 0; j < 3; ++j) {
      if (k > 0) s.add(at(k - 1, kC + j)); else s.constant(d.chart_prev[j]);
    }
  } else {
    for (int i = 0; i < 4; ++i) s.add(at(k, kDelta + i));
    for (int i = 0; i < 4; ++i) {
      if (k > 0) s.add(at(k - 1, kDelta + i));
      else s.constant(d.delta_prev[static_cast<std::size_t>(i)]);
    }
  }
}

template <class T>
T termValue(const HorizonData& d, int k, int t, const T* s) {
  const auto kk = static_cast<std::size_t>(k);
  const TrackerWeights& w = d.weights;
  const StepTarget& r = d.target[kk];
  if (t == 0) {  // pose error
    const T ex = s[0] - r.x, ey = s[1] - r.y;
    const T ea = r.cos_chi * ex + r.sin_chi * ey;
    const T ec = r.cos_chi * ey - r.sin_chi * ex;
    const T eh = (s[2] - r.yaw) * d.p;
    const double f = k + 1 == d.steps ? w.terminal : 1.0;
    return f * (w.cross_track * (ec * ec) + w.along_track * (ea * ea) + w.heading * (eh * eh));
  }
  if (t == 1) {  // twist error and distance to the reference's direction (the motion made)
    const T ex = lagMotion(d, k, 0, s[0], s + 4), ey = lagMotion(d, k, 1, s[1], s + 5),
            ew = lagMotion(d, k, 2, s[2], s + 6);
    const T tx = s[3] * ex - r.twist.x(), ty = s[3] * ey - r.twist.y(), tw = s[3] * ew - r.twist.z();
    const T qx = ex - r.chart.x(), qy = ey - r.chart.y(), qw = ew - r.chart.z();
    return w.twist * (tx * tx + ty * ty + tw * tw) + w.icr * (qx * qx + qy * qy + qw * qw);
  }
  if (t == 2) {
    const T dx = s[0] - s[3], dy = s[1] - s[4], dw = s[2] - s[5];
    return w.icr_change * (dx * dx + dy * dy + dw * dw);
  }
  T sum(0.0);
  for (int i = 0; i < 4; ++i) {
    const T dd = s[i] - s[i + 4];
    sum += dd * dd;
  }
  return (w.steering / d.h[kk]) * sum;
}

double slotValue(const Slots& s, int j, const double* x) {
  const auto jj = static_cast<std::size_t>(j);
  return s.var[jj] >= 0 ? x[s.var[jj]] : s.val[jj];
}

template <int L, bool H, class F>
Jet<L, H> jetOf(const Slots& s, const double* x, F f) {
  std::array<Jet<L, H>, kSlots> a{};  // withJet: s.n <= L
  for (int j = 0; j < s.n && j < L; ++j) {
    const double v = slotValue(s, j, x);
    a[static_cast<std::size_t>(j)] =
        s.var[static_cast<std::size_t>(j)] >= 0 ? Jet<L, H>::variable(v, j) : Jet<L, H>(v);
  }
  return f(a.data());
}

// sink(jet) with the jet of f over the slots: 4 or 8 of them (the cost of a jet grows with the
// square of its size, and most rows read 4 values).
template <bool H, class F, class Sink>
void withJet(const Slots& s, const double* x, F f, Sink sink) {
  if (s.n <= 4) sink(jetOf<4, H>(s, x, f));
  else if (s.n <= 8) sink(jetOf<8, H>(s, x, f));
  else sink(jetOf<kSlots, H>(s, x, f));
}

template <class F>
double valueOf(const Slots& s, const double* x, F f) {
  std::array<double, kSlots> a{};
  for (int j = 0; j < s.n; ++j) a[static_cast<std::size_t>(j)] = slotValue(s, j, x);
  return f(a.data());
}

// The Hessian's pattern of one step (local variables li >= lj) and of step k's rows with step
// k - 1's columns (li, lj): where a term or a row couples the two variables.
//   within a step: (c, s) with (c, s) (speed, friction, drive, dynamics, twist), delta_i with
//   c and itself (alignment, direction), the pose with itself (pose error; Theta also from the
//   next step's dynamics);
//   across steps: (c, s)_k with (c, s)_{k-1} (drive, chart change), (c, s)_k with
//   Theta_{k-1} (dynamics), delta_k,i with delta_k-1,i (steering travel).
bool isMotion(int l) { return l < kPose; }
bool isPose(int l) { return l >= kPose && l < kDelta; }
bool diagonalCoupled(int li, int lj) {
  if (isMotion(li) && isMotion(lj)) return true;
  if (isPose(li) && isPose(lj)) return true;
  if (li == kPose + 2 && lj < kS) return true;  // the lag: step k + 1's dynamics read c_k
  if (li >= kDelta) return lj == li || (lj < kS);
  return false;
}
bool offCoupled(int li, int lj) {
  if (isMotion(li)) return isMotion(lj) || lj == kPose + 2;
  return li >= kDelta && lj == li;
}

// Offsets of the entries of a step's block in hessianStructure's order (-1: not in the
// pattern): [0] within the step (li >= lj), [1] step k's rows with step k - 1's columns.
struct HessianLayout {
  std::array<std::array<std::array<int, V>, V>, 2> at{};
  int diagonal = 0, off = 0;  // entries of each part
  HessianLayout() {
    for (auto& part : at)
      for (auto& row : part) row.fill(-1);
    for (int li = 0; li < V; ++li)
      for (int lj = 0; lj <= li; ++lj)
        if (diagonalCoupled(li, lj)) at[0][static_cast<std::size_t>(li)][static_cast<std::size_t>(lj)] = diagonal++;
    for (int li = 0; li < V; ++li)
      for (int lj = 0; lj < V; ++lj)
        if (offCoupled(li, lj)) at[1][static_cast<std::size_t>(li)][static_cast<std::size_t>(lj)] = diagonal + off++;
  }
};
const HessianLayout kLayout;

// Position of the Hessian entry (i, j), i >= j, in hessianStructure's order (-1: outside the
// pattern, a structural zero).
int hessianIndex(int i, int j) {
  const int ki = horizonStepOf(i), kj = horizonStepOf(j);
  const auto li = static_cast<std::size_t>(i - horizonOffset(ki));
  const auto lj = static_cast<std::size_t>(j - horizonOffset(kj));
  const int base = ki == 0 ? 0 : kLayout.diagonal + (ki - 1) * (kLayout.diagonal + kLayout.off);
  const int at = ki == kj ? kLayout.at[0][li][lj] : kLayout.at[1][li][lj];
  return at < 0 ? -1 : base + at;
}

// Adds factor * the Hessian of a jet over slots `s` to `values`.
template <class J>
void scatterHessian(const Slots& s, const J& jet, double factor, double* values) {
  for (int a = 0; a < s.n; ++a) {
    const int va = s.var[static_cast<std::size_t>(a)];
    if (va < 0) continue;
    for (int b = 0; b <= a; ++b) {
      const int vb = s.var[static_cast<std::size_t>(b)];
      if (vb < 0) continue;
      const double hv = jet.h[static_cast<std::size_t>(tri(a, b))];
      if (hv == 0.0) continue;
      const int at = hessianIndex(std::max(va, vb), std::min(va, vb));
      if (at >= 0) values[at] += factor * hv;  // else a structural zero (checked in the tests)
    }
  }
}

}  // namespace

void HorizonData::resize(int n) {
  steps = n;
  const auto nn = static_cast<std::size_t>(n);
  h.resize(nn);
  plane.resize(nn);
  target.resize(nn);
  lag_mean.resize(nn, 1.0);
}

int HorizonProblem::dependencies(int c, int* vars) const {
  Slots s;
  rowSlots(d_, c, s);
  int n = 0;
  for (int j = 0; j < s.n; ++j)
    if (s.var[static_cast<std::size_t>(j)] >= 0) vars[n++] = s.var[static_cast<std::size_t>(j)];
  double coef[2];
  return n + rowSlacks(d_, c, vars + n, coef);
}

double HorizonProblem::maxSlack(const double* x) const {
  double m = 0.0;
  for (int k = 0; k < d_.steps; ++k)
    for (int j = 0; j < horizonSlacks(k); ++j) m = std::max(m, x[at(k, V + j)]);
  return m;
}

void HorizonProblem::variableBounds(double* lower, double* upper) const {
  for (int k = 0; k < d_.steps; ++k) {
    double* lo = lower + horizonOffset(k);
    double* hi = upper + horizonOffset(k);
    for (int j = 0; j < 3; ++j) {
      lo[kC + j] = -d_.chart_bound;
      hi[kC + j] = d_.chart_bound;
      lo[kPose + j] = -d_.pose_bound;
      hi[kPose + j] = d_.pose_bound;
    }
    lo[kS] = -d_.speed_bound;
    hi[kS] = d_.speed_bound;
    for (int j = V; j < V + horizonSlacks(k); ++j) {
      lo[j] = 0.0;
      hi[j] = kInfBound;
    }
    for (std::size_t i = 0; i < kWheels; ++i) {
      lo[kDelta + static_cast<int>(i)] = k == 0 ? d_.first_lo[i] : d_.range_lo;
      hi[kDelta + static_cast<int>(i)] = k == 0 ? d_.first_hi[i] : d_.range_hi;
    }
  }
}

void HorizonProblem::constraintBounds(double* lower, double* upper) const {
  for (int c = 0; c < constraints(); ++c) rowBounds(d_, c, lower[c], upper[c]);
}

namespace {

void rowBounds(const HorizonData& d, int c, double& lower, double& upper) {
  const int k = c / kHorizonRows, m = c % kHorizonRows;
  const double h = d.h[static_cast<std::size_t>(k)];
  double lo = 0.0, hi = 0.0;
  if (m == 0) {
    lo = hi = 1.0;
  } else if (m <= 7) {
    lo = hi = 0.0;
  } else if (m <= 11) {
    hi = kInfBound;
  } else if (m <= 19) {
    lo = -kInfBound;
    hi = 1.0;
  } else if (m <= 23) {
    const double dv = d.drive_accel * h;
    hi = std::max(0.5 * dv, dv - d.drive_slack);
    lo = -hi;
  } else if (k == 0) {
    // Step 0's rate and acceleration are in its steering arcs (the variable bounds, as
    // enforceLimits checks them): a second, parallel active constraint would make the
    // program degenerate (measured: Ipopt then ran into its iteration limit on figure_eight).
    lo = -kInfBound;
    hi = kInfBound;
  } else if (m <= 27) {
    hi = d.rate_max * h;
    lo = -hi;
  } else {
    hi = d.accel_max * (k == 0 ? h : 0.5 * (h + d.h[static_cast<std::size_t>(k - 1)]));
    lo = -hi;
  }
  lower = lo;
  upper = hi;
}

// The slacks of row c (var, coefficient in the row), 0 or 2 of them: b (sigma- - sigma+) /
// kSlackUnit with b the row's bound. None where the row is unbounded (step 0's rate and
// acceleration rows).
int rowSlacks(const HorizonData& d, int c, int* var, double* coef) {
  const int k = c / kHorizonRows, m = c % kHorizonRows;
  if (m < kFirstSoftRow || k >= kSoftSteps || (k == 0 && m >= 24)) return 0;
  double lo = 0.0, hi = 0.0;
  rowBounds(d, c, lo, hi);
  var[0] = slackVar(k, m, false);
  coef[0] = -hi / kSlackUnit;
  var[1] = slackVar(k, m, true);
  coef[1] = hi / kSlackUnit;
  return 2;
}

// The exact L1 penalty on the slacks (linear: no Hessian).
double slackGradient(const HorizonData& d) { return d.slack_weight / kSlackUnit; }

}  // namespace

double HorizonProblem::objective(const double* x) const {
  double J = 0.0;
  for (int k = 0; k < d_.steps; ++k)
    for (int j = 0; j < horizonSlacks(k); ++j) J += slackGradient(d_) * x[at(k, V + j)];
  Slots s;
  for (int k = 0; k < d_.steps; ++k)
    for (int t = 0; t < kTerms; ++t) {
      termSlots(d_, k, t, s);
      J += valueOf(s, x, [&](const double* v) { return termValue(d_, k, t, v); });
    }
  return J;
}

void HorizonProblem::gradient(const double* x, double* grad) const {
  std::fill(grad, grad + variables(), 0.0);
  for (int k = 0; k < d_.steps; ++k)
    for (int j = 0; j < horizonSlacks(k); ++j) grad[at(k, V + j)] = slackGradient(d_);
  Slots s;
  for (int k = 0; k < d_.steps; ++k)
    for (int t = 0; t < kTerms; ++t) {
      termSlots(d_, k, t, s);
      withJet<false>(s, x, [&](const auto* v) { return termValue(d_, k, t, v); },
                     [&](const auto& j) {
                       for (int a = 0; a < s.n; ++a)
                         if (s.var[static_cast<std::size_t>(a)] >= 0)
                           grad[s.var[static_cast<std::size_t>(a)]] += j.g[static_cast<std::size_t>(a)];
                     });
    }
}

void HorizonProblem::constraintValues(const double* x, double* g) const {
  Slots s;
  for (int c = 0; c < constraints(); ++c) {
    rowSlots(d_, c, s);
    g[c] = valueOf(s, x, [&](const double* v) { return rowValue(d_, c, v); });
    int var[2];
    double coef[2];
    const int ns = rowSlacks(d_, c, var, coef);
    for (int j = 0; j < ns; ++j) g[c] += coef[j] * x[var[j]];
  }
}

int HorizonProblem::jacobianNonzeros() const {
  int n = 0;
  std::array<int, kMaxDependencies> deps{};
  for (int c = 0; c < constraints(); ++c) n += dependencies(c, deps.data());
  return n;
}

void HorizonProblem::jacobianStructure(int* rows, int* cols) const {
  std::array<int, kMaxDependencies> deps{};
  int n = 0;
  for (int c = 0; c < constraints(); ++c) {
    const int nd = dependencies(c, deps.data());
    for (int a = 0; a < nd; ++a, ++n) {
      rows[n] = c;
      cols[n] = deps[static_cast<std::size_t>(a)];
    }
  }
}

void HorizonProblem::jacobianValues(const double* x, double* values) const {
  Slots s;
  int n = 0;
  for (int c = 0; c < constraints(); ++c) {
    rowSlots(d_, c, s);
    withJet<false>(s, x, [&](const auto* v) { return rowValue(d_, c, v); }, [&](const auto& j) {
      for (int a = 0; a < s.n; ++a)
        if (s.var[static_cast<std::size_t>(a)] >= 0) values[n++] = j.g[static_cast<std::size_t>(a)];
    });
    int var[2];
    double coef[2];
    const int ns = rowSlacks(d_, c, var, coef);
    for (int a = 0; a < ns; ++a) values[n++] = coef[a];
  }
}

int HorizonProblem::hessianNonzeros() const {
  return d_.steps == 0 ? 0 : kLayout.diagonal + (d_.steps - 1) * (kLayout.diagonal + kLayout.off);
}

void HorizonProblem::hessianStructure(int* rows, int* cols) const {
  int n = 0;
  for (int k = 0; k < d_.steps; ++k) {
    for (int i = 0; i < V; ++i)
      for (int j = 0; j <= i; ++j)
        if (diagonalCoupled(i, j)) {
          rows[n] = at(k, i);
          cols[n++] = at(k, j);
        }
    if (k == 0) continue;
    for (int i = 0; i < V; ++i)
      for (int j = 0; j < V; ++j)
        if (offCoupled(i, j)) {
          rows[n] = at(k, i);
          cols[n++] = at(k - 1, j);
        }
  }
}

void HorizonProblem::hessianValues(const double* x, double obj_factor, const double* lambda,
                                   double* values) const {
  std::fill(values, values + hessianNonzeros(), 0.0);
  Slots s;
  if (obj_factor != 0.0) {
    for (int k = 0; k < d_.steps; ++k)
      for (int t = 0; t < kTerms; ++t) {
        termSlots(d_, k, t, s);
        withJet<true>(s, x, [&](const auto* v) { return termValue(d_, k, t, v); },
                      [&](const auto& j) { scatterHessian(s, j, obj_factor, values); });
      }
  }
  for (int c = 0; c < constraints(); ++c) {
    if (linearRow(c) || lambda[c] == 0.0) continue;
    rowSlots(d_, c, s);
    withJet<true>(s, x, [&](const auto* v) { return rowValue(d_, c, v); },
                  [&](const auto& j) { scatterHessian(s, j, lambda[c], values); });
  }
}

namespace {

double violation(const HorizonProblem& p, const double* x, int rows, int vars) {
  const auto m = static_cast<std::size_t>(p.constraints());
  const auto n = static_cast<std::size_t>(p.variables());
  std::vector<double>& buf = p.data().scratch;
  if (buf.size() < 3 * m + 2 * n) buf.resize(3 * m + 2 * n);
  double* g = buf.data();
  double* lo = g + m;
  double* hi = lo + m;
  double* xl = hi + m;
  double* xu = xl + n;
  p.constraintValues(x, g);
  p.constraintBounds(lo, hi);
  p.variableBounds(xl, xu);
  double v = 0.0;
  for (int c = 0; c < rows; ++c) {
    const auto cc = static_cast<std::size_t>(c);
    if (!std::isfinite(g[cc])) return std::numeric_limits<double>::infinity();
    v = std::max({v, lo[cc] - g[cc], g[cc] - hi[cc]});
  }
  for (int j = 0; j < vars; ++j) {
    const auto jj = static_cast<std::size_t>(j);
    if (!std::isfinite(x[j])) return std::numeric_limits<double>::infinity();
    v = std::max({v, xl[jj] - x[j], x[j] - xu[jj]});
  }
  return v;
}

}  // namespace

double HorizonProblem::maxViolation(const double* x) const {
  return violation(*this, x, constraints(), variables());
}

double HorizonProblem::firstStepViolation(const double* x) const {
  return violation(*this, x, kHorizonRows, horizonOffset(1));
}

void propagatePoses(const HorizonData& d, double* x) {
  double px = d.start.x, py = d.start.y, yaw = d.start.yaw;
  for (int k = 0; k < d.steps; ++k) {
    double* v = x + horizonOffset(k);
    const double h = d.h[static_cast<std::size_t>(k)];
    double e[3];
    for (int j = 0; j < 3; ++j) {
      const double src = k > 0 ? x[horizonOffset(k - 1) + kC + j] : d.lag_chart[j];
      e[j] = lagMotion(d, k, j, v[kC + j], &src);
    }
    const double om = v[kS] * e[2] / d.p;
    const double mid = yaw + 0.5 * h * om;
    const double vx = v[kS] * e[0], vy = v[kS] * e[1];
    px += h * (std::cos(mid) * vx - std::sin(mid) * vy);
    py += h * (std::sin(mid) * vx + std::cos(mid) * vy);
    yaw += h * om;
    v[kPose] = px;
    v[kPose + 1] = py;
    v[kPose + 2] = yaw;
  }
}

}  // namespace fourws::tracking::detail
