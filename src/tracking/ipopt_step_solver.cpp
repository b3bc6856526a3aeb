// Ipopt behind the StepSolver interface. Ipopt 3.11 is not thread-safe (two solves at once
// crash inside MUMPS, toolchain.md): every Ipopt call of the process holds ipoptMutex().
#include <algorithm>
#include <array>
#include <mutex>
#include <vector>

#include <IpIpoptApplication.hpp>
#include <IpIpoptData.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <IpUtils.hpp>

#include "step_solver.hpp"

namespace fourws::tracking::detail {
namespace {

std::mutex& ipoptMutex() {
  static std::mutex m;
  return m;
}

using Ipopt::Index;
using Ipopt::Number;

// The TNLP view of one Program, with the iterate of the last solve kept for warm starts.
class StepTnlp : public Ipopt::TNLP {
 public:
  const Program* problem = nullptr;
  std::vector<double> x, z_l, z_u, lambda;  // start (in) and solution (out)
  bool warm = false;
  bool finalized = false;

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = problem->variables();
    m = problem->constraints();
    nnz_jac = problem->jacobianNonzeros();
    nnz_h = problem->hessianNonzeros();
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index, Number* xl, Number* xu, Index, Number* gl, Number* gu) override {
    problem->variableBounds(xl, xu);
    problem->constraintBounds(gl, gu);
    return true;
  }
  bool get_starting_point(Index n, bool init_x, Number* x0, bool init_z, Number* zl, Number* zu,
                          Index m, bool init_lambda, Number* lam) override {
    if (init_x) std::copy(x.begin(), x.begin() + n, x0);
    if (init_z) {
      std::copy(z_l.begin(), z_l.begin() + n, zl);
      std::copy(z_u.begin(), z_u.begin() + n, zu);
    }
    if (init_lambda) std::copy(lambda.begin(), lambda.begin() + m, lam);
    return true;
  }
  bool eval_f(Index, const Number* xx, bool, Number& f) override {
    f = problem->objective(xx);
    return std::isfinite(f);
  }
  bool eval_grad_f(Index, const Number* xx, bool, Number* g) override {
    problem->gradient(xx, g);
    return true;
  }
  bool eval_g(Index, const Number* xx, bool, Index, Number* g) override {
    problem->constraintValues(xx, g);
    return true;
  }
  bool eval_jac_g(Index, const Number* xx, bool, Index, Index, Index* rows, Index* cols,
                  Number* values) override {
    if (values == nullptr) problem->jacobianStructure(rows, cols);
    else problem->jacobianValues(xx, values);
    return true;
  }
  bool eval_h(Index, const Number* xx, bool, Number obj_factor, Index, const Number* lam, bool,
              Index, Index* rows, Index* cols, Number* values) override {
    if (values == nullptr) problem->hessianStructure(rows, cols);
    else problem->hessianValues(xx, obj_factor, lam, values);
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* xs, const Number* zl,
                         const Number* zu, Index m, const Number*, const Number* lam, Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    std::copy(xs, xs + n, x.begin());
    std::copy(zl, zl + n, z_l.begin());
    std::copy(zu, zu + n, z_u.begin());
    std::copy(lam, lam + m, lambda.begin());
    finalized = true;
  }
};

class IpoptStepSolver final : public StepSolver {
 public:
  explicit IpoptStepSolver(const SolverSettings& s) : max_cpu_time_(s.max_cpu_time) {
    std::lock_guard<std::mutex> lock(ipoptMutex());
    app_ = IpoptApplicationFactory();
    auto opt = app_->Options();
    opt->SetStringValue("sb", "yes");  // no banner
    opt->SetIntegerValue("print_level", 0);
    opt->SetStringValue("linear_solver", "mumps");  // the only one that works (toolchain.md)
    opt->SetStringValue("hessian_approximation", "exact");
    opt->SetIntegerValue("max_iter", s.max_iterations);
    opt->SetNumericValue("max_cpu_time", s.max_cpu_time);
    // Measured with `fourws bench track --trackers ipopt --planned "" --jobs 1`: iterations per
    // step 5-10 % fewer (e.g. circle_1m 3.51 -> 3.26, s_curve_heading 5.60 -> 5.13), same errors,
    // no fallbacks; the step time is unchanged within this machine's noise (process CPU 9.5 s
    // vs 9.6 s and 8.8 s vs 9.0 s over the analytic suite; -20 % on a 5-path subset, not
    // reproduced on the whole suite). Optimality to 1e-6 (the step is re-solved 20 ms later);
    // an iterate is accepted as soon as it is acceptable, but only with the full constraint
    // tolerance and tight complementarity:
    opt->SetNumericValue("tol", 1e-6);
    opt->SetNumericValue("constr_viol_tol", 1e-8);
    opt->SetNumericValue("acceptable_tol", 1e-4);
    opt->SetIntegerValue("acceptable_iter", 1);
    opt->SetNumericValue("acceptable_constr_viol_tol", 1e-8);
    opt->SetNumericValue("acceptable_compl_inf_tol", 1e-6);
    // The short program's KKT matrix has under 100 rows: AMD ordering and no scaling instead of MUMPS's automatic
    // choices (which analyse the matrix at every factorisation).
    opt->SetIntegerValue("mumps_scaling", 0);
    opt->SetIntegerValue("mumps_pivot_order", 0);
    opt->SetNumericValue("bound_relax_factor", 0.0);  // never accept bound violations
    opt->SetNumericValue("warm_start_bound_push", 1e-6);
    opt->SetNumericValue("warm_start_mult_bound_push", 1e-6);
    opt->SetNumericValue("warm_start_slack_bound_push", 1e-6);
    if (s.horizon_steps > 0) {
      // The receding horizon, re-solved every control period from the last plan: an iterate
      // within the feasibility the tracker checks (1e-7) and the coarser acceptable level is
      // taken. Measured (s_curve_heading, point_turn_go, N = 11): 6.1 -> 3.6 and 3.3 -> 2.2
      // iterations a step, the same errors and steering travel to 0.01 mm and 0.01 rad.
      opt->SetNumericValue("constr_viol_tol", 1e-7);
      opt->SetNumericValue("acceptable_constr_viol_tol", 1e-7);
      opt->SetNumericValue("acceptable_tol", 1e-3);
      opt->SetNumericValue("acceptable_compl_inf_tol", 1e-5);
      // No forced iterative refinement: MUMPS's direct solve meets Ipopt's residual test on
      // this program, and each extra back-solve cost 16 % of a step's instructions (callgrind,
      // circle_1m, N = 10: 7.58e9 -> 6.34e9 instructions with ReOptimizeTNLP, same iterations).
      opt->SetIntegerValue("min_refinement_steps", 0);
      // Its cold starts (horizon_tracking.cpp: at the reference's speed) are close to the
      // solution: measured on corner_90, point_turn_go and u_turn (kinematic, ideal sensors),
      // mu_init 1e-3 instead of 0.1 takes their largest iteration counts from 11-12 to 8-10
      // (1e-4 and 1e-5: no better).
      cold_mu_ = 1e-3;
    }
    ok_ = app_->Initialize("") == Ipopt::Solve_Succeeded;  // "": never read ./ipopt.opt
    tnlp_ = new StepTnlp();
  }
  ~IpoptStepSolver() override {
    std::lock_guard<std::mutex> lock(ipoptMutex());
    tnlp_ = nullptr;
    app_ = nullptr;
  }

  StepSolveOutcome solve(const Program& problem, double* x) override {
    StepSolveOutcome out;
    if (!ok_) return out;
    const int n = problem.variables(), m = problem.constraints();
    StepTnlp& t = *tnlp_;
    const std::array<int, 4> shape{n, m, problem.jacobianNonzeros(), problem.hessianNonzeros()};
    if (shape != shape_) {
      shape_ = shape;
      t.x.assign(static_cast<std::size_t>(n), 0.0);
      t.z_l.assign(static_cast<std::size_t>(n), 0.0);
      t.z_u.assign(static_cast<std::size_t>(n), 0.0);
      t.lambda.assign(static_cast<std::size_t>(m), 0.0);
      t.warm = false;
      reusable_ = false;
    }
    std::copy(x, x + n, t.x.begin());
    t.problem = &problem;
    t.finalized = false;
    std::lock_guard<std::mutex> lock(ipoptMutex());
    auto opt = app_->Options();
    opt->SetStringValue("warm_start_init_point", t.warm ? "yes" : "no");
    opt->SetNumericValue("mu_init", t.warm ? 1e-6 : cold_mu_);
    Ipopt::ApplicationReturnStatus st;
    try {
      // Every program of one solver has the same structure: after the first solve,
      // ReOptimizeTNLP keeps Ipopt's data structures (measured with callgrind on circle_1m,
      // N = 10: about 3 % of the instructions; MUMPS still analyses the matrix every solve, 20 %,
      // and its factorisations and back-solves are 55 %). Ipopt 3.11 then counts max_cpu_time
      // from the first solve of its data, so the budget is moved on by the CPU time used since.
      if (reusable_) {
        const double used = Ipopt::CpuTime() - app_->IpoptDataObject()->cpu_time_start();
        opt->SetNumericValue("max_cpu_time", used + max_cpu_time_);
        st = app_->ReOptimizeTNLP(tnlp_);
      } else {
        opt->SetNumericValue("max_cpu_time", max_cpu_time_);
        st = app_->OptimizeTNLP(tnlp_);
      }
    } catch (...) {
      st = Ipopt::NonIpopt_Exception_Thrown;
    }
    out.status = static_cast<int>(st);
    out.converged = st == Ipopt::Solve_Succeeded || st == Ipopt::Solved_To_Acceptable_Level;
    out.out_of_time = st == Ipopt::Maximum_CpuTime_Exceeded;
    if (Ipopt::IsValid(app_->Statistics())) out.iterations = app_->Statistics()->IterationCount();
    if (t.finalized) std::copy(t.x.begin(), t.x.begin() + n, x);
    t.warm = out.converged && t.finalized;
    reusable_ = t.finalized;
    t.problem = nullptr;
    return out;
  }

  void forgetWarmStart() override { tnlp_->warm = false; }


 private:
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app_;
  Ipopt::SmartPtr<StepTnlp> tnlp_;
  double max_cpu_time_;
  double cold_mu_ = 0.1;  ///< mu_init without a warm start
  bool ok_ = false;
  bool reusable_ = false;
  std::array<int, 4> shape_{};  ///< variables, constraints, Jacobian and Hessian entries  ///< ReOptimizeTNLP may be used (a solve of this structure ran)
};

}  // namespace

std::unique_ptr<StepSolver> makeIpoptStepSolver(const SolverSettings& settings) {
  return std::make_unique<IpoptStepSolver>(settings);
}

}  // namespace fourws::tracking::detail
