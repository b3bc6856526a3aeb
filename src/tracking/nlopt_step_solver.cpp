// NLopt LD_SLSQP behind the StepSolver interface: the same program as Ipopt, with the jets'
// exact gradients; ranged and lower-bounded constraints become "<= 0" rows.
#include <algorithm>
#include <array>
#include <memory>
#include <limits>
#include <vector>

#include <nlopt.hpp>

#include "step_solver.hpp"

namespace fourws::tracking::detail {
namespace {

// SLSQP's quasi-Newton model starts from the identity each solve; the objective's curvature is
// of order 100 (cross-track weight times the squared horizon step), so it is scaled by 1/100:
// measured, this halves the evaluations per step (about 30 -> 13) at the same optimum.
constexpr double kObjectiveScale = 0.01;

class NloptStepSolver final : public StepSolver {
 public:
  explicit NloptStepSolver(const SolverSettings& s) : settings_(s) {}

  StepSolveOutcome solve(const Program& problem, double* x) override {
    StepSolveOutcome out;
    problem_ = &problem;
    const int n = problem.variables(), m = problem.constraints();
    reserve(n, m, problem.jacobianNonzeros());
    problem.constraintBounds(lo_.data(), hi_.data());
    problem.jacobianStructure(jrow_.data(), jcol_.data());
    nnz_ = problem.jacobianNonzeros();
    // jacobianStructure lists the entries constraint by constraint: index the first of each.
    std::fill(jstart_.begin(), jstart_.end(), nnz_);
    for (int k = nnz_; k-- > 0;) jstart_[static_cast<std::size_t>(jrow_[static_cast<std::size_t>(k)])] = k;
    jstart_[static_cast<std::size_t>(m)] = nnz_;
    // Rows: equalities (lo == hi) and inequalities (one per finite side).
    eq_.clear();
    ineq_.clear();
    for (int c = 0; c < m; ++c) {
      const auto cc = static_cast<std::size_t>(c);
      if (lo_[cc] == hi_[cc]) {
        eq_.push_back({c, 1.0});
        continue;
      }
      if (hi_[cc] < 1e19) ineq_.push_back({c, 1.0});
      if (lo_[cc] > -1e19) ineq_.push_back({c, -1.0});
    }
    evaluations_ = 0;
    std::fill(cache_x_.begin(), cache_x_.end(), std::numeric_limits<double>::quiet_NaN());  // never equal: first call evaluates
    have_jac_ = false;
    try {
      // One nlopt::opt per row layout (the same at every step), reused.
      if (!opt_ || opt_->get_dimension() != static_cast<unsigned>(n) || rows_eq_ != eq_.size() ||
          rows_ineq_ != ineq_.size()) {
        opt_ = std::make_unique<nlopt::opt>(nlopt::LD_SLSQP, static_cast<unsigned>(n));
        opt_->set_min_objective(&NloptStepSolver::objective, this);
        opt_->add_inequality_mconstraint(&NloptStepSolver::inequalities, this,
                                         std::vector<double>(ineq_.size(), 1e-9));
        opt_->add_equality_mconstraint(&NloptStepSolver::equalities, this,
                                       std::vector<double>(eq_.size(), 1e-10));
        opt_->set_xtol_rel(1e-7);
        opt_->set_ftol_rel(1e-10);
        opt_->set_maxeval(4 * settings_.max_iterations);
        opt_->set_maxtime(settings_.max_cpu_time);
        rows_eq_ = eq_.size();
        rows_ineq_ = ineq_.size();
      }
      nlopt::opt& opt = *opt_;
      // Every solve: the receding horizon's first-step steering arcs move.
      xl_.resize(static_cast<std::size_t>(n));
      xu_.resize(static_cast<std::size_t>(n));
      problem.variableBounds(xl_.data(), xu_.data());
      opt.set_lower_bounds(xl_);
      opt.set_upper_bounds(xu_);
      xv_.assign(x, x + n);  // keeps its capacity: no allocation after the first step
      double f = 0.0;
      const nlopt::result r = opt.optimize(xv_, f);
      out.status = static_cast<int>(r);
      out.converged = r == nlopt::SUCCESS || r == nlopt::FTOL_REACHED || r == nlopt::XTOL_REACHED;
      out.out_of_time = r == nlopt::MAXTIME_REACHED;
      std::copy(xv_.begin(), xv_.end(), x);
    } catch (const std::exception&) {
      out.status = -100;  // nlopt reports roundoff, forced stops and failures as exceptions
      out.converged = false;
    }
    out.iterations = evaluations_;
    problem_ = nullptr;
    return out;
  }

  void forgetWarmStart() override {}

 private:
  // Grows the buffers (never shrinks them: no allocation once the largest program was seen).
  void reserve(int n, int m, int nnz) {
    auto grow = [](auto& v, std::size_t size) {
      if (v.size() < size) v.resize(size);
    };
    const auto nn = static_cast<std::size_t>(n), mm = static_cast<std::size_t>(m);
    grow(lo_, mm);
    grow(hi_, mm);
    grow(g_, mm);
    grow(jstart_, mm + 1);
    grow(jrow_, static_cast<std::size_t>(nnz));
    grow(jcol_, static_cast<std::size_t>(nnz));
    grow(jac_, static_cast<std::size_t>(nnz));
    grow(cache_x_, nn);
  }

  struct Row {
    int constraint;
    double sign;
  };

  static double objective(unsigned n, const double* x, double* grad, void* data) {
    auto* self = static_cast<NloptStepSolver*>(data);
    ++self->evaluations_;
    const double k = kObjectiveScale;
    if (grad) {
      self->problem_->gradient(x, grad);
      for (unsigned j = 0; j < n; ++j) grad[j] *= k;
    }
    return k * self->problem_->objective(x);
  }

  // Fills rows of `rows` as sign * (g - bound) <= 0 (inequalities) or g - bound = 0.
  void fill(const std::vector<Row>& rows, unsigned n, double* result, const double* x,
            double* grad) {
    // SLSQP asks for the inequalities and the equalities at the same x: evaluate once.
    const auto nn = static_cast<std::size_t>(n);
    const bool same = std::equal(x, x + nn, cache_x_.begin());
    if (!same) {
      std::copy(x, x + nn, cache_x_.begin());
      problem_->constraintValues(x, g_.data());
      have_jac_ = false;
    }
    if (grad && !have_jac_) {
      problem_->jacobianValues(x, jac_.data());
      have_jac_ = true;
    }
    for (std::size_t r = 0; r < rows.size(); ++r) {
      const auto c = static_cast<std::size_t>(rows[r].constraint);
      const double bound = rows[r].sign > 0.0 ? hi_[c] : lo_[c];
      result[r] = rows[r].sign * (g_[c] - bound);
    }
    if (!grad) return;
    std::fill(grad, grad + rows.size() * n, 0.0);
    for (std::size_t r = 0; r < rows.size(); ++r) {
      const auto c = static_cast<std::size_t>(rows[r].constraint);
      for (int k = jstart_[c]; k < jstart_[c + 1]; ++k) {
        const auto kk = static_cast<std::size_t>(k);
        grad[r * n + static_cast<std::size_t>(jcol_[kk])] = rows[r].sign * jac_[kk];
      }
    }
  }

  static void inequalities(unsigned, double* result, unsigned n, const double* x, double* grad,
                           void* data) {
    auto* self = static_cast<NloptStepSolver*>(data);
    self->fill(self->ineq_, n, result, x, grad);
  }
  static void equalities(unsigned, double* result, unsigned n, const double* x, double* grad,
                         void* data) {
    auto* self = static_cast<NloptStepSolver*>(data);
    self->fill(self->eq_, n, result, x, grad);
  }

  SolverSettings settings_;
  const Program* problem_ = nullptr;
  std::vector<double> lo_, hi_, g_;
  std::vector<int> jrow_, jcol_;
  std::vector<double> jac_;
  std::vector<int> jstart_;
  int nnz_ = 0;
  std::vector<Row> eq_, ineq_;
  std::vector<double> xv_;  // the variables handed to nlopt
  std::vector<double> xl_, xu_;  // their bounds
  int evaluations_ = 0;
  std::unique_ptr<nlopt::opt> opt_;
  std::size_t rows_eq_ = 0, rows_ineq_ = 0;
  std::vector<double> cache_x_;
  bool have_jac_ = false;
};

}  // namespace

std::unique_ptr<StepSolver> makeNloptStepSolver(const SolverSettings& settings) {
  return std::make_unique<NloptStepSolver>(settings);
}

}  // namespace fourws::tracking::detail
