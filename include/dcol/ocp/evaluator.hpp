// Evaluates a phase's functions in double precision at any (x, u, p, t): dynamics, Lagrange
// integrand, path constraints, and the dynamics' Jacobian. For work off the NLP's grid:
// estimates between nodes, costates, simulation. Holds its own workspaces: one per thread.
#pragma once

#include <vector>

#include "dcol/ocp/phase.hpp"

namespace dcol::ocp {

class PhaseEvaluator {
 public:
  explicit PhaseEvaluator(const Phase& phase);

  int num_path_outputs() const { return num_path_; }
  // dx = f(x, u, p, t).
  void dynamics(const VectorXd& x, const VectorXd& u, const VectorXd& p, double t,
                Eigen::Ref<VectorXd> dx);
  // L(x, u, p, t); 0 without a Lagrange term.
  double lagrange(const VectorXd& x, const VectorXd& u, const VectorXd& p, double t);
  // All path constraints stacked, in declaration order.
  void path(const VectorXd& x, const VectorXd& u, const VectorXd& p, double t,
            Eigen::Ref<VectorXd> out);
  // The path constraints' stacked bounds.
  const VectorXd& path_lower() const { return path_lower_; }
  const VectorXd& path_upper() const { return path_upper_; }

 private:
  const VectorXd& pack(const VectorXd& x, const VectorXd& u, const VectorXd& p, double t);

  const Phase& phase_;
  ad::VectorFunction::Workspace dynamics_ws_;
  ad::VectorFunction::Workspace lagrange_ws_;
  std::vector<ad::VectorFunction::Workspace> path_ws_;
  int num_path_ = 0;
  VectorXd z_;
  VectorXd path_lower_, path_upper_;
};

}  // namespace dcol::ocp
