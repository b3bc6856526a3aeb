#pragma once
// Random pieces of the optimizing tracker's programs for the derivative tests
// (test_step_problem.cpp, test_horizon_problem.cpp).

#include <cmath>
#include <vector>

#include "fourws/sim/random.hpp"
#include "step_problem.hpp"

namespace fourws::tracking::detail::test {

/// A target with every value drawn uniformly (pose, travel direction, twist, chart).
inline StepTarget randomTarget(sim::Random& rng) {
  auto u = [&](double lo, double hi) { return lo + (hi - lo) * rng.uniform(); };
  StepTarget t;
  t.x = u(-1, 1);
  t.y = u(-1, 1);
  t.yaw = u(-3, 3);
  const double chi = u(-3, 3);
  t.cos_chi = std::cos(chi);
  t.sin_chi = std::sin(chi);
  t.twist = {u(-1, 1), u(-1, 1), u(-1, 1)};
  t.chart = {u(-1, 1), u(-1, 1), u(-1, 1)};
  return t;
}

/// n values uniform in [-1, 1].
inline std::vector<double> randomPoint(sim::Random& rng, int n) {
  std::vector<double> x(static_cast<std::size_t>(n));
  for (auto& v : x) v = -1.0 + 2.0 * rng.uniform();
  return x;
}

}  // namespace fourws::tracking::detail::test
