// The step problem's exact derivatives (forward-mode jets) against central finite differences,
// and Ipopt and NLopt solving the same program to the same optimum.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "fourws/angles.hpp"
#include "chart.hpp"
#include "fourws/sim/random.hpp"
#include "random_program.hpp"
#include "step_problem.hpp"
#include "step_solver.hpp"

using namespace fourws;
using namespace fourws::tracking;
using namespace fourws::tracking::detail;

namespace {

Eigen::Vector2d unit(double a) { return {std::cos(a), std::sin(a)}; }

// A random but well-formed step problem of `horizon` steps.
StepProblemData randomData(sim::Random& rng, int horizon) {
  const RobotGeometry g = RobotGeometry::paper();
  auto u = [&](double lo, double hi) { return lo + (hi - lo) * rng.uniform(); };
  StepProblemData d;
  d.horizon = horizon;
  d.p = g.p();
  for (int i = 0; i < kWheels; ++i) d.wheel[static_cast<std::size_t>(i)] = g.wheel(i);
  d.v_max = 1.0;
  d.mu_g = 0.6 * 9.81;
  d.start = {u(-1, 1), u(-1, 1), u(-3, 3)};
  d.chart_prev = Eigen::Vector3d(u(-1, 1), u(-1, 1), u(-1, 1)).normalized();
  for (std::size_t i = 0; i < kWheels; ++i) {
    d.branch[i] = rng.uniform() < 0.5 ? -1.0 : 1.0;
    d.V_prev[i] = u(-1, 1);
  }
  for (int k = 0; k < horizon; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    d.step_dt[kk] = k == 0 ? 0.02 : 0.1;
    d.dv_max[kk] = 1.5 * d.step_dt[kk];
    d.plane[kk] = Eigen::Vector3d(u(-1, 1), u(-1, 1), u(-1, 1)).normalized();
    for (std::size_t i = 0; i < kWheels; ++i) {
      const double c = u(-1.4, 1.4);
      d.cone_lo[kk][i] = d.branch[i] * unit(c - 0.1);
      d.cone_hi[kk][i] = d.branch[i] * unit(c + 0.1);
    }
    d.target[kk] = test::randomTarget(rng);
  }
  return d;
}

}  // namespace

TEST(StepProblem, DerivativesMatchFiniteDifferences) {
  sim::Random rng(11);
  const double h = 1e-6;
  for (int trial = 0; trial < 60; ++trial) {
    const int H = 1 + trial % 4;
    // Every third trial in the (R, beta_R) chart, R away from its singularity at 0.
    const bool rbeta = trial % 3 == 2;
    StepProblemData d = randomData(rng, H);
    d.soft_drive = trial % 2 == 1;  // step 0's drive rows with their slacks
    if (!rbeta && (trial / 3) % 2 == 1) {
      // The steering lag (its own draws: the other trials' data stay as they were).
      sim::Random lr(1000 + static_cast<std::uint64_t>(trial));
      d.lag = true;
      d.lag_chart = Eigen::Vector3d(lr.uniform() - 0.5, lr.uniform() - 0.5, lr.uniform() - 0.5).normalized();
      for (std::size_t k = 0; k < kMaxHorizon; ++k) {
        d.lag_end[k] = 0.1 + 0.9 * lr.uniform();
        d.lag_mean[k] = 0.1 + 0.9 * lr.uniform();
      }
    }
    if (rbeta) {
      d.chart = IcrChart::RadiusAzimuth;
      // Four draws (the cases as they were before kMaxHorizon grew to 6).
      for (std::size_t k = 0; k < 4; ++k) d.sigma[k] = rng.uniform() < 0.5 ? -1.0 : 1.0;
    }
    const StepProblem p(d);
    const int n = p.variables(), m = p.constraints();
    std::vector<double> x = test::randomPoint(rng, n);
    if (rbeta)
      for (int k = 0; k < H; ++k) x[static_cast<std::size_t>(4 * k)] = 0.5 + 2.5 * rng.uniform();
    // Gradient.
    std::vector<double> grad(static_cast<std::size_t>(n));
    p.gradient(x.data(), grad.data());
    for (int j = 0; j < n; ++j) {
      auto xp = x, xm = x;
      xp[static_cast<std::size_t>(j)] += h;
      xm[static_cast<std::size_t>(j)] -= h;
      const double fd = (p.objective(xp.data()) - p.objective(xm.data())) / (2 * h);
      EXPECT_NEAR(grad[static_cast<std::size_t>(j)], fd, 1e-5 * (1 + std::abs(fd)))
          << "trial " << trial << " var " << j;
    }
    // Jacobian (sparse, in structure order).
    const int nnz = p.jacobianNonzeros();
    std::vector<int> rows(static_cast<std::size_t>(nnz)), cols(static_cast<std::size_t>(nnz));
    std::vector<double> jac(static_cast<std::size_t>(nnz));
    p.jacobianStructure(rows.data(), cols.data());
    p.jacobianValues(x.data(), jac.data());
    std::vector<double> dense(static_cast<std::size_t>(n * m), 0.0);
    for (int k = 0; k < nnz; ++k)
      dense[static_cast<std::size_t>(rows[static_cast<std::size_t>(k)] * n + cols[static_cast<std::size_t>(k)])] =
          jac[static_cast<std::size_t>(k)];
    std::vector<double> gp(static_cast<std::size_t>(m)), gm(static_cast<std::size_t>(m));
    for (int j = 0; j < n; ++j) {
      auto xp = x, xm = x;
      xp[static_cast<std::size_t>(j)] += h;
      xm[static_cast<std::size_t>(j)] -= h;
      p.constraintValues(xp.data(), gp.data());
      p.constraintValues(xm.data(), gm.data());
      for (int c = 0; c < m; ++c) {
        const double fd = (gp[static_cast<std::size_t>(c)] - gm[static_cast<std::size_t>(c)]) / (2 * h);
        EXPECT_NEAR(dense[static_cast<std::size_t>(c * n + j)], fd, 1e-5 * (1 + std::abs(fd)))
            << "trial " << trial << " constraint " << c << " var " << j;
      }
    }
    // Hessian of the Lagrangian: finite differences of its gradient.
    std::vector<double> lambda = test::randomPoint(rng, m);
    const double sigma = 0.7;
    auto lagGrad = [&](const std::vector<double>& xx) {
      std::vector<double> g(static_cast<std::size_t>(n));
      p.gradient(xx.data(), g.data());
      std::vector<double> jv(static_cast<std::size_t>(nnz));
      p.jacobianValues(xx.data(), jv.data());
      for (auto& v : g) v *= sigma;
      for (int k = 0; k < nnz; ++k)
        g[static_cast<std::size_t>(cols[static_cast<std::size_t>(k)])] +=
            lambda[static_cast<std::size_t>(rows[static_cast<std::size_t>(k)])] * jv[static_cast<std::size_t>(k)];
      return g;
    };
    const int hn = p.hessianNonzeros();
    std::vector<int> hr(static_cast<std::size_t>(hn)), hc(static_cast<std::size_t>(hn));
    std::vector<double> hv(static_cast<std::size_t>(hn));
    p.hessianStructure(hr.data(), hc.data());
    p.hessianValues(x.data(), sigma, lambda.data(), hv.data());
    for (int k = 0; k < hn; ++k) {
      const int r = hr[static_cast<std::size_t>(k)], cc = hc[static_cast<std::size_t>(k)];
      ASSERT_GE(r, cc);  // lower triangle
      auto xp = x, xm = x;
      xp[static_cast<std::size_t>(cc)] += h;
      xm[static_cast<std::size_t>(cc)] -= h;
      const double fd = (lagGrad(xp)[static_cast<std::size_t>(r)] - lagGrad(xm)[static_cast<std::size_t>(r)]) / (2 * h);
      EXPECT_NEAR(hv[static_cast<std::size_t>(k)], fd, 2e-4 * (1 + std::abs(fd)))
          << "trial " << trial << " H(" << r << "," << cc << ")";
    }
    // The slacks enter linearly: the structure leaves them out, and so may it.
    for (int j = p.motionVariables(); j < n; ++j) {
      auto xp = x, xm = x;
      xp[static_cast<std::size_t>(j)] += h;
      xm[static_cast<std::size_t>(j)] -= h;
      const std::vector<double> gp2 = lagGrad(xp), gm2 = lagGrad(xm);
      for (int r = 0; r < n; ++r)
        EXPECT_NEAR((gp2[static_cast<std::size_t>(r)] - gm2[static_cast<std::size_t>(r)]) / (2 * h), 0.0, 1e-6)
            << "trial " << trial << " H(" << r << "," << j << ")";
    }
  }
}

// The steering lag moves only the predicted motion: with shares of 1 (no lag) the objective is
// the plain one, and with the wheels' motion equal to a constant command the prediction is
// that command's at any shares; a command away from the wheels' motion is seen to take effect
// only partly (the pose error of a lagging turn differs). The rows never change.
TEST(StepProblem, SteeringLagChangesOnlyThePredictedMotion) {
  sim::Random rng(23);
  for (int trial = 0; trial < 40; ++trial) {
    const int H = 1 + trial % 4;
    StepProblemData d = randomData(rng, H);
    std::vector<double> x = test::randomPoint(rng, StepProblem(d).variables());
    StepProblemData none = d, full = d, same = d;
    full.lag = true;
    full.lag_chart = Eigen::Vector3d(rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5);
    full.lag_end.fill(1.0);
    full.lag_mean.fill(1.0);
    EXPECT_NEAR(StepProblem(full).objective(x.data()), StepProblem(none).objective(x.data()),
                1e-9 * (1.0 + std::abs(StepProblem(none).objective(x.data()))));
    // Every step the same command, the wheels already making it.
    for (int k = 1; k < H; ++k)
      for (int j = 0; j < 4; ++j) x[static_cast<std::size_t>(4 * k + j)] = x[static_cast<std::size_t>(j)];
    same.lag = true;
    same.lag_chart = Eigen::Vector3d(x[0], x[1], x[2]);
    for (std::size_t k = 0; k < kMaxHorizon; ++k) {
      same.lag_end[k] = 0.2 + 0.6 * rng.uniform();
      same.lag_mean[k] = 0.1 + 0.6 * rng.uniform();
    }
    const double plain = StepProblem(none).objective(x.data());
    EXPECT_NEAR(StepProblem(same).objective(x.data()), plain, 1e-9 * (1.0 + std::abs(plain)));
    StepProblemData lagging = same;
    lagging.lag_chart = Eigen::Vector3d(x[0] + 0.3, x[1] - 0.2, x[2] + 0.5);
    EXPECT_GT(std::abs(StepProblem(lagging).objective(x.data()) - plain), 1e-9);
    const int m = StepProblem(none).constraints();
    std::vector<double> g0(static_cast<std::size_t>(m)), g1(static_cast<std::size_t>(m));
    StepProblem(none).constraintValues(x.data(), g0.data());
    StepProblem(lagging).constraintValues(x.data(), g1.data());
    EXPECT_EQ(g0, g1);
  }
}

TEST(StepProblem, ConstraintCountsAndBounds) {
  sim::Random rng(3);
  const StepProblem p(randomData(rng, 3));
  EXPECT_EQ(p.variables(), 12);
  EXPECT_EQ(p.constraints(), 63);
  std::vector<double> lo(63), hi(63);
  p.constraintBounds(lo.data(), hi.data());
  EXPECT_EQ(lo[0], 1.0);  // chart plane, an equality
  EXPECT_EQ(hi[0], 1.0);
  EXPECT_EQ(lo[1], 0.0);  // steering arc
  EXPECT_EQ(hi[9], 1.0);  // speed
  EXPECT_EQ(hi[13], 1.0);  // friction
  EXPECT_NEAR(hi[17], 1.5 * 0.02, 1e-15);  // acceleration, first step
  EXPECT_NEAR(lo[21 + 17], -1.5 * 0.1, 1e-15);
}

TEST(StepProblem, SoftDriveRowsAddEightSlacksOnTheFirstStepOnly) {
  sim::Random rng(3);
  StepProblemData d = randomData(rng, 3);
  d.soft_drive = true;
  const StepProblem p(d);
  EXPECT_EQ(p.motionVariables(), 12);
  EXPECT_EQ(p.variables(), 20);
  EXPECT_EQ(p.constraints(), 63);
  EXPECT_EQ(p.hessianNonzeros(), 12 * 13 / 2);
  std::vector<double> xl(20), xu(20);
  p.variableBounds(xl.data(), xu.data());
  for (int j = 12; j < 20; ++j) EXPECT_EQ(xl[static_cast<std::size_t>(j)], 0.0);
  std::array<int, 10> deps{};
  for (int c = 0; c < p.constraints(); ++c) {
    const int nd = p.dependencies(c, deps.data());
    const bool soft = c >= 17 && c <= 20;
    if (soft) {  // wheel c - 17: its sigma+ and sigma-, last
      EXPECT_EQ(deps[static_cast<std::size_t>(nd - 2)], 12 + 2 * (c - 17)) << c;
      EXPECT_EQ(deps[static_cast<std::size_t>(nd - 1)], 13 + 2 * (c - 17)) << c;
    }
    for (int a = 0; a < nd; ++a)
      if (!soft) {
        EXPECT_LT(deps[static_cast<std::size_t>(a)], 12) << c;
      }
  }
  // A slack moves its row by its bound / kSlackUnit per unit, and costs slack_weight / unit.
  std::vector<double> x = test::randomPoint(rng, 20), g0(63), g1(63);
  for (int j = 12; j < 20; ++j) x[static_cast<std::size_t>(j)] = 0.0;
  p.constraintValues(x.data(), g0.data());
  const double J0 = p.objective(x.data());
  EXPECT_EQ(p.maxSlack(x.data()), 0.0);
  x[14] = 2.0;  // wheel 1's sigma+
  p.constraintValues(x.data(), g1.data());
  EXPECT_NEAR(g1[18] - g0[18], -2.0 * d.dv_max[0] / kSlackUnit, 1e-15);
  for (int c = 0; c < 63; ++c)
    if (c != 18) {
      EXPECT_EQ(g1[static_cast<std::size_t>(c)], g0[static_cast<std::size_t>(c)]) << c;
    }
  EXPECT_NEAR(p.objective(x.data()) - J0, 2.0 * d.slack_weight / kSlackUnit, 1e-9);
  EXPECT_EQ(p.maxSlack(x.data()), 2.0);
}

// A feasible tracking problem: the robot driving straight at 0.5 m/s, reference a little ahead
// and to the left, wheels straight.
StepProblemData trackingData(int horizon) {
  const RobotGeometry g = RobotGeometry::paper();
  StepProblemData d;
  d.horizon = horizon;
  d.p = g.p();
  for (int i = 0; i < kWheels; ++i) d.wheel[static_cast<std::size_t>(i)] = g.wheel(i);
  d.v_max = 1.0;
  d.mu_g = 0.6 * 9.81;
  d.chart_prev = {1, 0, 0};
  d.branch = {1, 1, 1, 1};
  d.V_prev = {0.5, 0.5, 0.5, 0.5};
  double t = 0.0;
  for (int k = 0; k < horizon; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    d.step_dt[kk] = k == 0 ? 0.02 : 0.1;
    t += d.step_dt[kk];
    d.dv_max[kk] = 1.5 * d.step_dt[kk];
    d.plane[kk] = {1, 0, 0};
    const double reach = 2.0 * t;
    for (std::size_t i = 0; i < kWheels; ++i) {
      d.cone_lo[kk][i] = unit(-reach);
      d.cone_hi[kk][i] = unit(reach);
    }
    d.target[kk].x = 0.5 * t;
    d.target[kk].y = 0.01;
    d.target[kk].twist = {0.5, 0, 0};
    d.target[kk].chart = {1, 0, 0};
  }
  return d;
}

TEST(StepSolvers, IpoptAndNloptAgree) {
  for (int H = 1; H <= 4; ++H) {
    const StepProblem p(trackingData(H));
    SolverSettings s;
    s.max_iterations = 200;
    s.max_cpu_time = 10.0;
    auto ipopt = makeIpoptStepSolver(s);
    auto nlopt = makeNloptStepSolver(s);
    std::array<double, 16> xi{}, xn{};
    for (int k = 0; k < H; ++k) {
      xi[static_cast<std::size_t>(4 * k)] = xn[static_cast<std::size_t>(4 * k)] = 1.0;
      xi[static_cast<std::size_t>(4 * k + 3)] = xn[static_cast<std::size_t>(4 * k + 3)] = 0.5;
    }
    const StepSolveOutcome oi = ipopt->solve(p, xi.data());
    const StepSolveOutcome on = nlopt->solve(p, xn.data());
    ASSERT_TRUE(oi.converged) << "H " << H << " ipopt status " << oi.status;
    ASSERT_TRUE(on.converged) << "H " << H << " nlopt status " << on.status;
    EXPECT_LE(p.maxViolation(xi.data()), 1e-7);
    EXPECT_LE(p.maxViolation(xn.data()), 1e-7);
    EXPECT_NEAR(p.objective(xi.data()), p.objective(xn.data()),
                1e-6 * (1 + std::abs(p.objective(xi.data()))));
    for (int j = 0; j < 4 * H; ++j)
      EXPECT_NEAR(xi[static_cast<std::size_t>(j)], xn[static_cast<std::size_t>(j)], 1e-3)
          << "H " << H << " var " << j;
    // The left offset makes the robot steer left (omega > 0 or vy > 0) in the first step.
    EXPECT_GT(xi[1] + xi[2], 0.0);
    // A warm start from the solution converges again (Ipopt with its saved multipliers).
    const StepSolveOutcome again = ipopt->solve(p, xi.data());
    EXPECT_TRUE(again.converged);
  }
}

TEST(StepSolvers, IterationLimitIsReported) {
  const StepProblem p(trackingData(3));
  SolverSettings s;
  s.max_iterations = 1;
  auto ipopt = makeIpoptStepSolver(s);
  std::array<double, 16> x{};
  for (int k = 0; k < 3; ++k) x[static_cast<std::size_t>(4 * k)] = 1.0;
  const StepSolveOutcome o = ipopt->solve(p, x.data());
  EXPECT_FALSE(o.converged);
  EXPECT_LE(o.iterations, 1);
}

// The (R, beta_R) chart describes the same motions: the conversions are inverse to each other
// (away from the clamps), and the constraints agree at corresponding points.
TEST(StepProblem, RadiusAzimuthChartIsTheSameProgram) {
  sim::Random rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    StepProblemData d = randomData(rng, 1);
    // A direction with a turn radius in [0.05, 50] m, scaled onto a plane, and a speed.
    const double R = std::exp(std::log(0.05) + (std::log(50.0) - std::log(0.05)) * rng.uniform());
    const double beta = -kPi + 2 * kPi * rng.uniform(), sg = rng.uniform() < 0.5 ? -1.0 : 1.0;
    const double scale = 0.5 + rng.uniform(), V = -1.0 + 2.0 * rng.uniform();
    const std::array<double, 4> rb{R, beta, 0.0, V};
    std::array<double, 4> cs{};
    radiusAzimuthToDirection(d, sg, rb.data(), cs.data());
    for (int j = 0; j < 3; ++j) cs[static_cast<std::size_t>(j)] *= scale;
    cs[3] /= scale;
    d.plane[0] = Eigen::Vector3d(cs[0], cs[1], cs[2]) / Eigen::Vector3d(cs[0], cs[1], cs[2]).squaredNorm();
    std::array<double, 4> back{};
    directionToRadiusAzimuth(d, sg, 0.0, cs.data(), back.data());
    EXPECT_NEAR(back[0], R, 1e-9 * R) << trial;
    EXPECT_NEAR(angleDiff(back[1], beta), 0.0, 1e-9) << trial;
    EXPECT_NEAR(back[3], V, 1e-9) << trial;
    const StepProblem direction(d);
    StepProblemData dr = d;
    dr.chart = IcrChart::RadiusAzimuth;
    dr.sigma[0] = sg;
    const StepProblem radius(dr);
    std::array<double, kConstraintsPerStep> gd{}, gr{};
    direction.constraintValues(cs.data(), gd.data());
    radius.constraintValues(rb.data(), gr.data());
    EXPECT_NEAR(gd[0], 1.0, 1e-12);  // on the plane
    EXPECT_EQ(gr[0], 0.0);           // the unused slot
    for (int c = 1; c < kConstraintsPerStep; ++c) {
      const auto cc = static_cast<std::size_t>(c);
      if (c <= 8) {  // arcs: homogeneous in c, so equal up to the scale
        EXPECT_NEAR(gd[cc], scale * gr[cc], 1e-9) << trial << " row " << c;
      } else if (c <= 16) {  // speed and friction: invariant under the scale
        EXPECT_NEAR(gd[cc], gr[cc], 1e-9 * (1 + std::abs(gd[cc]))) << trial << " row " << c;
      } else {  // acceleration: up to the regularisation norm_eps^2 of the wheel speed norm
        EXPECT_NEAR(gd[cc], gr[cc], 1e-5) << trial << " row " << c;
      }
    }
  }
}

// The (R, beta_R) program solves the simple tracking case to the same motion as the default
// chart.
TEST(StepSolvers, RadiusAzimuthChartSolvesASimpleCase) {
  for (int H = 1; H <= 3; ++H) {
    const StepProblemData d = trackingData(H);
    StepProblemData dr = d;
    dr.chart = IcrChart::RadiusAzimuth;
    SolverSettings s;
    s.max_iterations = 200;
    s.max_cpu_time = 10.0;
    auto ipopt = makeIpoptStepSolver(s);
    std::array<double, 16> xd{}, xr{};
    for (int k = 0; k < H; ++k) {
      const auto kk = static_cast<std::size_t>(4 * k);
      xd[kk] = 1.0;
      xd[kk + 3] = 0.5;
      dr.sigma[static_cast<std::size_t>(k)] = 1.0;  // the solution turns left
      directionToRadiusAzimuth(dr, 1.0, 0.0, xd.data() + kk, xr.data() + kk);
    }
    EXPECT_EQ(xr[0], dr.radius_max);  // straight: R at its bound
    const StepProblem pd(d), pr(dr);
    ASSERT_TRUE(ipopt->solve(pd, xd.data()).converged);
    ipopt->forgetWarmStart();
    const StepSolveOutcome o = ipopt->solve(pr, xr.data());
    ASSERT_TRUE(o.converged) << "H " << H << " status " << o.status;
    EXPECT_LE(pr.maxViolation(xr.data()), 1e-7);
    std::array<double, 4> cs{};
    radiusAzimuthToDirection(dr, 1.0, xr.data(), cs.data());
    // Same first-step twist (chart point times speed) as the default chart's solution.
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR(cs[static_cast<std::size_t>(j)] * cs[3],
                  xd[static_cast<std::size_t>(j)] * xd[3], 2e-3)
          << "H " << H << " component " << j;
  }
}

// Solver limits no test case here reaches.
SolverSettings unhurried() {
  SolverSettings s;
  s.max_iterations = 200;
  s.max_cpu_time = 10.0;
  return s;
}

// Where the hard program is feasible the soft one has the same optimum, with no slack.
TEST(StepSolvers, SoftDriveRowsKeepTheHardOptimumWhereItIsFeasible) {
  for (int H = 1; H <= 4; ++H) {
    const StepProblemData hard = trackingData(H);
    StepProblemData soft = hard;
    soft.soft_drive = true;
    const StepProblem ph(hard), ps(soft);
    const SolverSettings s = unhurried();
    for (auto make : {makeIpoptStepSolver, makeNloptStepSolver}) {
      auto solver = make(s);
      std::array<double, kMaxVars> xh{}, xs{};
      for (int k = 0; k < H; ++k) {
        xh[static_cast<std::size_t>(4 * k)] = xs[static_cast<std::size_t>(4 * k)] = 1.0;
        xh[static_cast<std::size_t>(4 * k + 3)] = xs[static_cast<std::size_t>(4 * k + 3)] = 0.5;
      }
      ASSERT_TRUE(solver->solve(ph, xh.data()).converged) << H;
      solver->forgetWarmStart();
      ASSERT_TRUE(solver->solve(ps, xs.data()).converged) << H;
      EXPECT_LE(ps.maxViolation(xs.data()), 1e-7);
      EXPECT_LE(ps.maxSlack(xs.data()), 1e-6) << H;
      EXPECT_NEAR(ps.objective(xs.data()), ph.objective(xh.data()),
                  1e-6 * (1 + std::abs(ph.objective(xh.data()))));
      for (int j = 0; j < 4 * H; ++j)
        EXPECT_NEAR(xs[static_cast<std::size_t>(j)], xh[static_cast<std::size_t>(j)], 1e-3)
            << "H " << H << " var " << j;
    }
  }
}

// Driving at 0.9 m/s while the steering arcs force a 1 m turn whose friction limit is about
// 0.3 m/s (mu g = 0.1): no command within one step's speed change meets it, so the hard
// program has no point; the soft one brakes beyond the drive rows' bound and meets every
// other row.
TEST(StepSolvers, SoftDriveRowsAreFeasibleWhereTheHardProgramIsNot) {
  const RobotGeometry g = RobotGeometry::paper();
  for (int H = 1; H <= 3; ++H) {
    StepProblemData hard = trackingData(H);
    hard.mu_g = 0.1;
    hard.V_prev = {0.9, 0.9, 0.9, 0.9};
    const Eigen::Vector3d turn(1.0, 0.0, g.p() / 1.0);  // R = 1 m to the left
    for (int k = 0; k < H; ++k)
      for (std::size_t i = 0; i < kWheels; ++i) {
        const Eigen::Vector2d w = chartWheelVelocity(g, static_cast<int>(i), turn);
        const double a = std::atan2(w.y(), w.x());
        hard.cone_lo[static_cast<std::size_t>(k)][i] = unit(a - 0.01);
        hard.cone_hi[static_cast<std::size_t>(k)][i] = unit(a + 0.01);
      }
    StepProblemData soft = hard;
    soft.soft_drive = true;
    const StepProblem ph(hard), ps(soft);
    const SolverSettings s = unhurried();
    // Ipopt only: SLSQP (NLopt) reports convergence at points that violate rows by 1e-3 to 8
    // in this extreme case (from 0.9 m/s to under 0.3 in one step); the tracker checks every
    // solution's feasibility, so there it would fall back.
    {
      auto solver = makeIpoptStepSolver(s);
      const char* name = "ipopt";
      // Started from the turn at the previous speed (a warm start in the arcs, as the tracker's).
      std::array<double, kMaxVars> xh{}, xs{};
      for (int k = 0; k < H; ++k)
        for (int j = 0; j < 3; ++j)
          xh[static_cast<std::size_t>(4 * k + j)] = xs[static_cast<std::size_t>(4 * k + j)] = turn[j];
      for (int k = 0; k < H; ++k)
        xh[static_cast<std::size_t>(4 * k + 3)] = xs[static_cast<std::size_t>(4 * k + 3)] = 0.9;
      const StepSolveOutcome oh = solver->solve(ph, xh.data());
      EXPECT_FALSE(oh.converged && ph.maxViolation(xh.data()) <= 1e-7) << name << " H " << H;
      solver->forgetWarmStart();
      const StepSolveOutcome os = solver->solve(ps, xs.data());
      ASSERT_TRUE(os.converged) << name << " H " << H << " status " << os.status;
      EXPECT_LE(ps.maxViolation(xs.data()), 1e-7) << name << " H " << H;
      EXPECT_GT(ps.maxSlack(xs.data()), 1.0) << name << " H " << H;
      // Step 0's wheels within the friction limit, V_i |omega| <= mu g (computed here, not by
      // the program's rows), so below 0.9 m/s by more than a step's speed change.
      const Eigen::Vector3d c(xs[0], xs[1], xs[2]);
      const double omega = std::abs(xs[3] * c.z() / g.p());
      for (int i = 0; i < kWheels; ++i) {
        const double V = std::abs(xs[3]) * chartWheelVelocity(g, i, c).norm();
        EXPECT_LE(V * omega, soft.mu_g * (1 + 1e-6)) << name << " H " << H << " wheel " << i;
        EXPECT_LT(V, 0.9 - soft.dv_max[0]) << name << " H " << H << " wheel " << i;
      }
    }
  }
}
