// The step problem's exact derivatives (forward-mode jets) against central finite differences,
// and Ipopt and NLopt solving the same program to the same optimum.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "fourws/angles.hpp"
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
