// The abstract nonlinear program the solvers see:
//   min f(x)  subject to  x_l <= x <= x_u,  g_l <= g(x) <= g_u,
// with a fixed sparse Jacobian pattern of g and a fixed lower-triangle pattern of the Hessian of
// the Lagrangian sigma f(x) + lambda^T g(x). Evaluations write values in pattern order.
// Nothing here knows any solver; infinite bounds are +-infinity.
#pragma once

#include "dcol/core/sparsity.hpp"
#include "dcol/core/types.hpp"

namespace dcol {
class ThreadPool;
}

namespace dcol::nlp {

class Problem {
 public:
  virtual ~Problem() = default;

  virtual int num_variables() const = 0;
  virtual int num_constraints() const = 0;
  virtual void bounds(Eigen::Ref<VectorXd> x_lower, Eigen::Ref<VectorXd> x_upper,
                      Eigen::Ref<VectorXd> g_lower, Eigen::Ref<VectorXd> g_upper) const = 0;
  virtual const SparsityPattern& jacobian_pattern() const = 0;
  // Lower triangle: row >= col.
  virtual const SparsityPattern& hessian_pattern() const = 0;

  // Evaluations return false where a value is not finite; last_error() then says where.
  virtual bool objective(const double* x, double& f) = 0;
  virtual bool gradient(const double* x, double* grad) = 0;
  virtual bool constraints(const double* x, double* g) = 0;
  virtual bool jacobian(const double* x, double* values) = 0;
  virtual bool hessian(const double* x, double objective_factor, const double* lambda,
                       double* values) = 0;
  virtual const std::string& last_error() const = 0;

  // Optional scale factors (the solver multiplies f, x and g by them); false when there are none.
  virtual bool scaling(double& objective_scale, Eigen::Ref<VectorXd> x_scale,
                       Eigen::Ref<VectorXd> g_scale) const {
    (void)objective_scale;
    (void)x_scale;
    (void)g_scale;
    return false;
  }

  // The threads the problem evaluates in, if it has more than its caller's; the solver may use
  // them between evaluations (never during one).
  virtual ThreadPool* thread_pool() { return nullptr; }
};

}  // namespace dcol::nlp
