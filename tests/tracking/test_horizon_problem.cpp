// The receding-horizon program (horizon_problem.hpp): exact derivatives against central finite
// differences (slacks included), the banded sparsity pattern, Ipopt and NLopt solving it
// feasibly, and its soft rows keeping it solvable from a state beyond the limits.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <set>
#include <utility>
#include <vector>

#include "fourws/angles.hpp"
#include "fourws/sim/random.hpp"
#include "random_program.hpp"
#include "horizon_problem.hpp"
#include "step_solver.hpp"

using namespace fourws;
using namespace fourws::tracking;
using namespace fourws::tracking::detail;

namespace {

// The paper robot's geometry and limits in a program of `steps` steps (0.02 s, then 0.1 s).
HorizonData paperData(int steps, double rate_max, double accel_max) {
  const RobotGeometry g = RobotGeometry::paper();
  HorizonData d;
  d.resize(steps);
  d.p = g.p();
  for (int i = 0; i < kWheels; ++i) d.wheel[static_cast<std::size_t>(i)] = g.wheel(i);
  d.v_max = 1.0;
  d.mu_g = 0.6 * 9.81;
  d.drive_accel = 1.5;
  d.rate_max = rate_max;
  d.accel_max = accel_max;
  d.range_lo = -0.5 * kPi;
  d.range_hi = 0.5 * kPi;
  for (int k = 0; k < steps; ++k) d.h[static_cast<std::size_t>(k)] = k == 0 ? 0.02 : 0.1;
  return d;
}

// A random but well-formed program of `steps` steps.
HorizonData randomData(sim::Random& rng, int steps) {
  auto u = [&](double lo, double hi) { return lo + (hi - lo) * rng.uniform(); };
  HorizonData d = paperData(steps, 2.0, 20.0);
  d.start = {u(-1, 1), u(-1, 1), u(-3, 3)};
  d.chart_prev = Eigen::Vector3d(u(-1, 1), u(-1, 1), u(-1, 1)).normalized();
  d.weights.steering = u(0.0, 1.0);
  d.weights.terminal = u(1.0, 10.0);
  for (std::size_t i = 0; i < kWheels; ++i) {
    d.branch[i] = rng.uniform() < 0.5 ? -1.0 : 1.0;
    d.V_prev[i] = u(-1, 1);
    d.delta_prev[i] = u(-1.4, 1.4);
    d.rate_prev[i] = u(-1, 1);
    d.first_lo[i] = d.delta_prev[i] - 0.05;
    d.first_hi[i] = d.delta_prev[i] + 0.05;
  }
  for (int k = 0; k < steps; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    d.plane[kk] = Eigen::Vector3d(u(-1, 1), u(-1, 1), u(-1, 1)).normalized();
    d.target[kk] = test::randomTarget(rng);
  }
  return d;
}

using Dense = std::vector<std::vector<double>>;

Dense denseJacobian(const HorizonProblem& p, const std::vector<double>& x) {
  const int m = p.constraints(), nnz = p.jacobianNonzeros();
  std::vector<int> r(static_cast<std::size_t>(nnz)), c(r);
  std::vector<double> v(static_cast<std::size_t>(nnz));
  p.jacobianStructure(r.data(), c.data());
  p.jacobianValues(x.data(), v.data());
  Dense J(static_cast<std::size_t>(m), std::vector<double>(x.size(), 0.0));
  for (int k = 0; k < nnz; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    J[static_cast<std::size_t>(r[kk])][static_cast<std::size_t>(c[kk])] += v[kk];
  }
  return J;
}

// Gradient of the Lagrangian f_factor f + lambda . g, exact.
std::vector<double> lagrangianGradient(const HorizonProblem& p, const std::vector<double>& x,
                                       double f_factor, const std::vector<double>& lambda) {
  std::vector<double> g(x.size());
  p.gradient(x.data(), g.data());
  for (auto& v : g) v *= f_factor;
  const Dense J = denseJacobian(p, x);
  for (std::size_t c = 0; c < J.size(); ++c)
    for (std::size_t j = 0; j < x.size(); ++j) g[j] += lambda[c] * J[c][j];
  return g;
}

double tolerance(double a, double b) { return 1e-5 * (1.0 + std::max(std::abs(a), std::abs(b))); }

}  // namespace

TEST(HorizonProblem, DerivativesMatchFiniteDifferences) {
  sim::Random rng(21);
  const double h = 1e-6;
  for (int trial = 0; trial < 12; ++trial) {
    const int N = 2 + trial % 4;
    HorizonData d = randomData(rng, N);
    if (trial % 2 == 1) {
      // The steering lag (its own draws: the other trials' data stay as they were).
      sim::Random lr(500 + static_cast<std::uint64_t>(trial));
      d.lag = true;
      d.lag_chart = Eigen::Vector3d(lr.uniform() - 0.5, lr.uniform() - 0.5, lr.uniform() - 0.5).normalized();
      d.lag_first_end = 0.2 + 0.7 * lr.uniform();
      for (auto& m : d.lag_mean) m = 0.1 + 0.8 * lr.uniform();
    }
    const HorizonProblem p(d);
    const std::vector<double> x = test::randomPoint(rng, p.variables());
    const int n = p.variables(), m = p.constraints();
    std::vector<double> grad(static_cast<std::size_t>(n));
    p.gradient(x.data(), grad.data());
    const Dense J = denseJacobian(p, x);
    std::vector<double> lambda = test::randomPoint(rng, m);
    const double f_factor = 0.5 + rng.uniform();
    const std::vector<double> lg = lagrangianGradient(p, x, f_factor, lambda);
    // Dense Hessian of the Lagrangian from the sparse lower triangle.
    const int hn = p.hessianNonzeros();
    std::vector<int> hr(static_cast<std::size_t>(hn)), hc(hr);
    std::vector<double> hv(static_cast<std::size_t>(hn));
    p.hessianStructure(hr.data(), hc.data());
    p.hessianValues(x.data(), f_factor, lambda.data(), hv.data());
    Dense Hd(static_cast<std::size_t>(n), std::vector<double>(static_cast<std::size_t>(n), 0.0));
    for (int k = 0; k < hn; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      Hd[static_cast<std::size_t>(hr[kk])][static_cast<std::size_t>(hc[kk])] = hv[kk];
      Hd[static_cast<std::size_t>(hc[kk])][static_cast<std::size_t>(hr[kk])] = hv[kk];
    }
    // The slacks: the L1 penalty's gradient, and each soft row's two slacks with the row's
    // bound / kSlackUnit, opposite signs (the finite differences below check the values).
    std::vector<double> lo(static_cast<std::size_t>(m)), hi(lo);
    p.constraintBounds(lo.data(), hi.data());
    EXPECT_EQ(n, kHorizonVars * N + 32);  // 8 slacks at step 0, 24 at step 1
    for (int k = 0; k < std::min(N, kSoftSteps); ++k) {
      EXPECT_EQ(horizonOffset(k + 1) - horizonOffset(k), kHorizonVars + horizonSlacks(k));
      for (int j = 0; j < horizonSlacks(k); ++j)
        EXPECT_DOUBLE_EQ(grad[static_cast<std::size_t>(horizonOffset(k) + kHorizonVars + j)],
                         d.slack_weight / kSlackUnit);
      for (int r = 20; r < (k == 0 ? 24 : kHorizonRows); ++r) {
        const auto c = static_cast<std::size_t>(kHorizonRows * k + r);
        const int g = (r - 20) / 4, i = (r - 20) % 4;
        const auto plus =
            static_cast<std::size_t>(horizonOffset(k) + kHorizonVars + 8 * g + i);
        const double b = hi[c] / kSlackUnit;
        EXPECT_GT(b, 0.0);
        EXPECT_DOUBLE_EQ(J[c][plus], -b) << "trial " << trial << " row " << c;
        EXPECT_DOUBLE_EQ(J[c][plus + 4], b) << "trial " << trial << " row " << c;
      }
    }
    std::vector<double> gp(static_cast<std::size_t>(m)), gm(gp);
    for (int j = 0; j < n; ++j) {
      const auto jj = static_cast<std::size_t>(j);
      std::vector<double> xp = x, xm = x;
      xp[jj] += h;
      xm[jj] -= h;
      const double fd = (p.objective(xp.data()) - p.objective(xm.data())) / (2 * h);
      // The objective reaches 1e5 (weights 4e4 on errors of order 1): round-off eps |f| / h.
      const double roundoff = 1e-15 * std::abs(p.objective(x.data())) / h;
      EXPECT_NEAR(grad[jj], fd, tolerance(grad[jj], fd) + roundoff)
          << "trial " << trial << " var " << j;
      p.constraintValues(xp.data(), gp.data());
      p.constraintValues(xm.data(), gm.data());
      for (int c = 0; c < m; ++c) {
        const auto cc = static_cast<std::size_t>(c);
        const double fdj = (gp[cc] - gm[cc]) / (2 * h);
        EXPECT_NEAR(J[cc][jj], fdj, tolerance(J[cc][jj], fdj))
            << "trial " << trial << " row " << c << " (" << c % kHorizonRows << ") var " << j;
      }
      const std::vector<double> lp = lagrangianGradient(p, xp, f_factor, lambda);
      const std::vector<double> lm = lagrangianGradient(p, xm, f_factor, lambda);
      for (int i = 0; i < n; ++i) {
        const auto ii = static_cast<std::size_t>(i);
        const double fdh = (lp[ii] - lm[ii]) / (2 * h);
        EXPECT_NEAR(Hd[ii][jj], fdh, 1e-4 * (1.0 + std::abs(fdh)))
            << "trial " << trial << " H(" << i << ", " << j << ")";
      }
    }
  }
}

TEST(HorizonProblem, SparsityIsBandedByStepAndLinearInTheSteps) {
  sim::Random rng(5);
  std::vector<int> jac, hess;
  for (int N = 2; N <= 8; ++N) {
    const HorizonData d = randomData(rng, N);
    const HorizonProblem p(d);
    const int nnz = p.jacobianNonzeros();
    std::vector<int> r(static_cast<std::size_t>(nnz)), c(r);
    p.jacobianStructure(r.data(), c.data());
    std::set<std::pair<int, int>> seen;
    for (int k = 0; k < nnz; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      EXPECT_TRUE(seen.insert({r[kk], c[kk]}).second) << "duplicate Jacobian entry";
      if (k > 0) {
        EXPECT_LE(r[kk - 1], r[kk]) << "rows listed in order";
      }
      const int row_step = r[kk] / kHorizonRows, col_step = horizonStepOf(c[kk]);
      EXPECT_LE(col_step, row_step);
      EXPECT_GE(col_step, row_step - 2);  // the steering acceleration reaches two steps back
    }
    const int hn = p.hessianNonzeros();
    std::vector<int> hr(static_cast<std::size_t>(hn)), hc(hr);
    p.hessianStructure(hr.data(), hc.data());
    std::set<std::pair<int, int>> hseen;
    for (int k = 0; k < hn; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      EXPECT_GE(hr[kk], hc[kk]) << "lower triangle";
      EXPECT_TRUE(hseen.insert({hr[kk], hc[kk]}).second) << "duplicate Hessian entry";
      EXPECT_LE(horizonStepOf(hr[kk]) - horizonStepOf(hc[kk]), 1);
      EXPECT_LT(hr[kk] - horizonOffset(horizonStepOf(hr[kk])), kHorizonVars)
          << "the slacks enter linearly";
      EXPECT_LT(hc[kk] - horizonOffset(horizonStepOf(hc[kk])), kHorizonVars)
          << "the slacks enter linearly";
    }
    // Slacks: only in their own step's soft rows, two a row (none in step 0's unbounded rate
    // and acceleration rows, none after step 1); every soft row has both of its own.
    for (int k = 0; k < nnz; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      const int step = horizonStepOf(c[kk]), row = r[kk] % kHorizonRows;
      const int lc = c[kk] - horizonOffset(step);
      if (lc < kHorizonVars) continue;
      EXPECT_LT(step, kSoftSteps);
      EXPECT_EQ(step, r[kk] / kHorizonRows);
      const int g = (lc - kHorizonVars) / 8, i = (lc - kHorizonVars) % 4;
      EXPECT_EQ(row, 20 + 4 * g + i) << "slack " << lc << " in row " << row;
      EXPECT_FALSE(step == 0 && row >= 24);
    }
    for (int k = 0; k < kSoftSteps; ++k)
      for (int row = 20; row < kHorizonRows; ++row) {
        if (k == 0 && row >= 24) continue;
        const int g = (row - 20) / 4, i = (row - 20) % 4;
        const int plus = horizonOffset(k) + kHorizonVars + 8 * g + i;
        EXPECT_TRUE(seen.count({kHorizonRows * k + row, plus}));
        EXPECT_TRUE(seen.count({kHorizonRows * k + row, plus + 4}));
      }
    // Every structural zero is a zero: the dense Jacobian at a random point has no entry
    // outside the pattern (the finite-difference test compares the values).
    const std::vector<double> x = test::randomPoint(rng, p.variables());
    std::vector<double> gp(static_cast<std::size_t>(p.constraints())), gm(gp);
    for (int j = 0; j < p.variables(); ++j) {
      std::vector<double> xp = x, xm = x;
      xp[static_cast<std::size_t>(j)] += 1e-6;
      xm[static_cast<std::size_t>(j)] -= 1e-6;
      p.constraintValues(xp.data(), gp.data());
      p.constraintValues(xm.data(), gm.data());
      for (int cr = 0; cr < p.constraints(); ++cr)
        if (std::abs(gp[static_cast<std::size_t>(cr)] - gm[static_cast<std::size_t>(cr)]) > 1e-12) {
          EXPECT_TRUE(seen.count({cr, j})) << "row " << cr << " depends on var " << j;
        }
    }
    jac.push_back(nnz);
    hess.push_back(hn);
  }
  // Both grow by the same count per step: linear in N.
  for (std::size_t k = 2; k < jac.size(); ++k) {
    EXPECT_EQ(jac[k] - jac[k - 1], jac[k - 1] - jac[k - 2]);
    EXPECT_EQ(hess[k] - hess[k - 1], hess[k - 1] - hess[k - 2]);
  }
}

namespace {

// Driving straight ahead at 0.5 m/s on a reference that turns left: a well-posed program
// whose steering must move within the rate and acceleration limits.
HorizonData turningCase(int steps) {
  const RobotGeometry g = RobotGeometry::paper();
  HorizonData d = paperData(steps, 1.0, 5.0);
  d.chart_prev = {1.0, 0.0, 0.0};
  for (std::size_t i = 0; i < kWheels; ++i) {
    d.branch[i] = 1.0;
    d.V_prev[i] = 0.5;
    d.first_lo[i] = -0.02;
    d.first_hi[i] = 0.02;
  }
  double t = 0.0;
  const double omega = 0.5, v = 0.5;
  for (int k = 0; k < steps; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    t += d.h[kk];
    d.plane[kk] = {1.0, 0.0, 0.0};
    StepTarget& tg = d.target[kk];
    const double a = omega * t;
    tg.x = v / omega * std::sin(a);
    tg.y = v / omega * (1.0 - std::cos(a));
    tg.yaw = a;
    tg.cos_chi = std::cos(a);
    tg.sin_chi = std::sin(a);
    tg.twist = {v, 0.0, omega * g.p()};
    tg.chart = {1.0, 0.0, omega * g.p() / v};
  }
  return d;
}

std::vector<double> straightStart(const HorizonData& d) {
  std::vector<double> x(static_cast<std::size_t>(horizonOffset(d.steps)), 0.0);
  for (int k = 0; k < d.steps; ++k) {
    x[static_cast<std::size_t>(horizonOffset(k))] = 1.0;
    x[static_cast<std::size_t>(horizonOffset(k) + 3)] = 0.5;
  }
  propagatePoses(d, x.data());
  return x;
}

}  // namespace

TEST(HorizonSolvers, IpoptAndNloptSolveFeasibly) {
  SolverSettings s;
  s.max_iterations = 200;
  s.max_cpu_time = 10.0;
  for (int N : {3, 10}) {
    const HorizonData d = turningCase(N);
    const HorizonProblem p(d);
    auto ipopt = makeIpoptStepSolver(s);
    auto nlopt = makeNloptStepSolver(s);
    std::vector<double> xi = straightStart(d), xn = xi;
    EXPECT_TRUE(ipopt->solve(p, xi.data()).converged) << N;
    EXPECT_LE(p.maxViolation(xi.data()), 1e-7) << N;
    nlopt->solve(p, xn.data());
    EXPECT_LE(p.maxViolation(xn.data()), 1e-6) << N;
    EXPECT_NEAR(p.objective(xi.data()), p.objective(xn.data()),
                1e-3 * (1.0 + std::abs(p.objective(xi.data()))))
        << N;
    // The steering turns left, by no more than the rate allows.
    const double d1 = xi[static_cast<std::size_t>(horizonOffset(N - 1) + 7)];
    EXPECT_GT(d1, 0.05) << N;
    EXPECT_LE(d1, 0.02 + d.rate_max * 0.1 * (N - 1) + 1e-6) << N;
  }
}

TEST(HorizonProblem, FirstStepViolationSeesOnlyStepZero) {
  const HorizonData d = turningCase(4);
  const HorizonProblem p(d);
  std::vector<double> x = straightStart(d);
  EXPECT_LE(p.firstStepViolation(x.data()), 1e-12);
  x[static_cast<std::size_t>(horizonOffset(3) + 7)] = 3.0;  // last step out of the range
  EXPECT_LE(p.firstStepViolation(x.data()), 1e-12);
  EXPECT_GT(p.maxViolation(x.data()), 1.0);
  x[7] = 0.1;  // step 0 outside its arc (and off its wheel's line, beyond rate and accel)
  EXPECT_GE(p.firstStepViolation(x.data()), 0.08);
}

// A solver re-solves programs of one structure with ReOptimizeTNLP (ipopt_step_solver.cpp): it
// must read each program's own bounds, targets and start, and keep honouring its CPU-time
// budget, so that its second solve equals a fresh solver's on the same program.
TEST(HorizonSolvers, IpoptReusedOnANewProgramSolvesItAsAFreshSolver) {
  SolverSettings s;
  s.max_iterations = 200;
  // Less than the solves below take together, far more than one: a solve takes about 15 ms of
  // CPU, but beside other tests on 2 cores one took 101 ms (0.1 s here made the test fail in 8
  // of 30 such runs).
  s.max_cpu_time = 0.3;
  const int N = 10;
  const HorizonData first = turningCase(N);
  HorizonData second = turningCase(N);
  for (std::size_t i = 0; i < kWheels; ++i) {  // other steering arcs and a sharper turn
    second.first_lo[i] = 0.01;
    second.first_hi[i] = 0.03;
  }
  for (int k = 0; k < N; ++k) {
    StepTarget& tg = second.target[static_cast<std::size_t>(k)];
    tg.y *= 1.5;
    tg.yaw *= 1.5;
  }
  const HorizonProblem p1(first), p2(second);
  auto reused = makeIpoptStepSolver(s);
  auto fresh = makeIpoptStepSolver(s);
  const std::clock_t begin = std::clock();
  for (int round = 0; std::clock() - begin < 2.0 * s.max_cpu_time * CLOCKS_PER_SEC; ++round) {
    ASSERT_LT(round, 2000) << "the solves took no CPU time";
    std::vector<double> x = straightStart(first);
    ASSERT_TRUE(reused->solve(p1, x.data()).converged) << round;  // more CPU time than one budget
  }
  reused->forgetWarmStart();  // both start cold from the same point
  std::vector<double> xr = straightStart(second), xf = xr;
  EXPECT_TRUE(reused->solve(p2, xr.data()).converged);
  EXPECT_TRUE(fresh->solve(p2, xf.data()).converged);
  EXPECT_LE(p2.maxViolation(xr.data()), 1e-7);
  for (std::size_t j = 0; j < xr.size(); ++j) EXPECT_NEAR(xr[j], xf[j], 1e-9) << j;
  EXPECT_GE(xr[7], 0.01 - 1e-9);  // step 0 in the second program's arcs
}

// The soft rows: from a previous command above v_max (the drive rows cannot brake it to v_max
// in one step) and step-0 arcs that force a steering rate of 10 rad/s (limit 1: the next
// step's acceleration row cannot take it back), the hard program is infeasible; the soft one
// is solved by Ipopt, with the slacks taking up the excess and the hard speed, friction and
// range bounds met. From a feasible state (turningCase) the slacks are zero. (NLopt's SLSQP,
// not a default for the horizon, ended 0.006 off feasible here.)
TEST(HorizonSolvers, SoftRowsSolveFromAStateBeyondTheLimits) {
  SolverSettings s;
  s.max_iterations = 200;
  s.max_cpu_time = 10.0;
  for (int N : {3, 11}) {
    HorizonData d = turningCase(N);
    for (std::size_t i = 0; i < kWheels; ++i) {
      d.V_prev[i] = 1.5;  // v_max 1
      d.delta_prev[i] = 0.0;
      d.first_lo[i] = 0.2 - 1e-3;  // 10 rad/s over the 0.02 s of step 0
      d.first_hi[i] = 0.2 + 1e-3;
    }
    const HorizonProblem p(d);
    auto ipopt = makeIpoptStepSolver(s);
    std::vector<double> x = straightStart(d);
    EXPECT_TRUE(ipopt->solve(p, x.data()).converged) << N;
    EXPECT_LE(p.maxViolation(x.data()), 1e-7) << N;
    EXPECT_GT(p.maxSlack(x.data()), 1.0) << N;
    // Without its slacks the solution breaks the hard rows: braking 0.5 m/s in step 0
    // (0.03 m/s allowed) and turning at 10 rad/s.
    std::vector<double> hard = x;
    for (int k = 0; k < kSoftSteps; ++k)
      for (int j = 0; j < horizonSlacks(k); ++j)
        hard[static_cast<std::size_t>(horizonOffset(k) + kHorizonVars + j)] = 0.0;
    EXPECT_GT(p.maxViolation(hard.data()), 0.1) << N;
    // The hard rows hold: the speed (rows 12..15) and friction (16..19) of every step.
    std::vector<double> g(static_cast<std::size_t>(p.constraints()));
    p.constraintValues(x.data(), g.data());
    for (int k = 0; k < N; ++k)
      for (int r = 12; r < 20; ++r)
        EXPECT_LE(g[static_cast<std::size_t>(kHorizonRows * k + r)], 1.0 + 1e-6) << N;
  }
  for (int N : {3, 11}) {  // feasible: the slacks vanish
    const HorizonData d = turningCase(N);
    const HorizonProblem p(d);
    auto ipopt = makeIpoptStepSolver(s);
    std::vector<double> x = straightStart(d);
    EXPECT_TRUE(ipopt->solve(p, x.data()).converged) << N;
    EXPECT_LE(p.maxSlack(x.data()), 1e-6) << N;
  }
}
