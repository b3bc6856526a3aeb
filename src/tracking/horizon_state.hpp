#pragma once
// What the optimizing tracker keeps of the receding horizon between steps (internal): the
// program's data, the iterate, its start and the last plan (the next warm start, shifted).

#include <vector>

#include "horizon_problem.hpp"

namespace fourws::tracking::detail {

struct HorizonState {
  explicit HorizonState(int steps) {
    data.resize(steps);
    const auto n = static_cast<std::size_t>(horizonOffset(steps));
    x.assign(n, 0.0);
    start.assign(n, 0.0);
    plan.assign(n, 0.0);
  }
  HorizonData data;
  std::vector<double> x, start, plan;
  bool plan_valid = false;
};

}  // namespace fourws::tracking::detail
