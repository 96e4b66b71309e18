#include "dcol/ocp/evaluator.hpp"

namespace dcol::ocp {

PhaseEvaluator::PhaseEvaluator(const Phase& phase) : phase_(phase), z_(phase.point_inputs()) {
  dynamics_ws_ = phase.dynamics().make_workspace();
  if (phase.lagrange().valid()) lagrange_ws_ = phase.lagrange().make_workspace();
  for (const auto& c : phase.path_constraints()) {
    path_ws_.push_back(c.function.make_workspace());
    num_path_ += static_cast<int>(c.lower.size());
  }
  path_lower_.resize(num_path_);
  path_upper_.resize(num_path_);
  int row = 0;
  for (const auto& c : phase.path_constraints()) {
    path_lower_.segment(row, c.lower.size()) = c.lower;
    path_upper_.segment(row, c.upper.size()) = c.upper;
    row += static_cast<int>(c.lower.size());
  }
}

const VectorXd& PhaseEvaluator::pack(const VectorXd& x, const VectorXd& u, const VectorXd& p,
                                     double t) {
  const int nx = phase_.num_states(), nu = phase_.num_controls(), np = phase_.num_parameters();
  z_.head(nx) = x;
  z_.segment(nx, nu) = u;
  z_.segment(nx + nu, np) = p;
  z_[nx + nu + np] = t;
  return z_;
}

void PhaseEvaluator::dynamics(const VectorXd& x, const VectorXd& u, const VectorXd& p, double t,
                              Eigen::Ref<VectorXd> dx) {
  phase_.dynamics().eval(dynamics_ws_, pack(x, u, p, t).data(), dx.data());
}

double PhaseEvaluator::lagrange(const VectorXd& x, const VectorXd& u, const VectorXd& p, double t) {
  if (!phase_.lagrange().valid()) return 0.0;
  double out = 0.0;
  phase_.lagrange().eval(lagrange_ws_, pack(x, u, p, t).data(), &out);
  return out;
}

void PhaseEvaluator::path(const VectorXd& x, const VectorXd& u, const VectorXd& p, double t,
                          Eigen::Ref<VectorXd> out) {
  pack(x, u, p, t);
  int row = 0;
  for (std::size_t i = 0; i < path_ws_.size(); ++i) {
    const auto& c = phase_.path_constraints()[i];
    c.function.eval(path_ws_[i], z_.data(), out.data() + row);
    row += static_cast<int>(c.lower.size());
  }
}

}  // namespace dcol::ocp
