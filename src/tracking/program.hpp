#pragma once
// The interface the solvers see of a nonlinear program (internal): bounds, values and exact
// sparse derivatives. StepProblem (the short program) and HorizonProblem (the receding
// horizon) implement it; ipopt_step_solver.cpp and nlopt_step_solver.cpp solve it.

namespace fourws::tracking::detail {

class Program {
 public:
  virtual ~Program() = default;
  virtual int variables() const = 0;
  virtual int constraints() const = 0;
  virtual void variableBounds(double* lower, double* upper) const = 0;
  virtual void constraintBounds(double* lower, double* upper) const = 0;
  virtual double objective(const double* x) const = 0;
  virtual void gradient(const double* x, double* grad) const = 0;
  virtual void constraintValues(const double* x, double* g) const = 0;
  /// Sparse Jacobian: (row, col) pairs listed constraint by constraint (rows ascending), then
  /// values in that order.
  virtual int jacobianNonzeros() const = 0;
  virtual void jacobianStructure(int* rows, int* cols) const = 0;
  virtual void jacobianValues(const double* x, double* values) const = 0;
  /// Lower triangle (row >= col) of the Lagrangian's Hessian.
  virtual int hessianNonzeros() const = 0;
  virtual void hessianStructure(int* rows, int* cols) const = 0;
  virtual void hessianValues(const double* x, double obj_factor, const double* lambda,
                             double* values) const = 0;
  /// Largest violation of the constraints (and bounds) at x.
  virtual double maxViolation(const double* x) const = 0;
};

}  // namespace fourws::tracking::detail
