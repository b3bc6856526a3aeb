#pragma once
// Solvers of the per-step program (internal): Ipopt (interior point, exact Hessian from the
// jets, one application reused with warm starts) and NLopt LD_SLSQP (SQP, exact gradients),
// of any Program.

#include <memory>

#include "fourws/tracking/tracker_config.hpp"
#include "program.hpp"

namespace fourws::tracking::detail {

struct StepSolveOutcome {
  bool converged = false;  ///< the solver reports (acceptable) success
  int iterations = 0;      ///< Ipopt iterations, NLopt objective evaluations
  int status = 0;          ///< the solver's own status code
  bool out_of_time = false;  ///< stopped by max_cpu_time
};

class StepSolver {
 public:
  virtual ~StepSolver() = default;
  /// Solves `problem` from the start `x` (variables() values); writes the solution into x.
  /// Never throws.
  virtual StepSolveOutcome solve(const Program& problem, double* x) = 0;
  /// Forgets the multipliers of the last solve (the next solve starts cold).
  virtual void forgetWarmStart() = 0;
};

std::unique_ptr<StepSolver> makeIpoptStepSolver(const SolverSettings& settings);
std::unique_ptr<StepSolver> makeNloptStepSolver(const SolverSettings& settings);

}  // namespace fourws::tracking::detail
