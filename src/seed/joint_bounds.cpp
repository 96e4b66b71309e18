#include "dcol/seed/joint_bounds.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "dcol/core/error.hpp"

namespace dcol::seed {

namespace {

void check_limits(const ManipulatorLimits& l) {
  const Index n = l.torque_limit.size();
  if (!l.mass_matrix) throw InputError("joint bounds: no mass matrix function");
  if (n == 0) throw InputError("joint bounds: no joints");
  if (l.joint_lower.size() != n || l.joint_upper.size() != n) {
    throw InputError("joint bounds: got " + std::to_string(l.joint_lower.size()) + " lower and " +
                     std::to_string(l.joint_upper.size()) + " upper joint limits for " +
                     std::to_string(n) + " torque limits");
  }
  for (Index j = 0; j < n; ++j) {
    const std::string joint = "joint " + std::to_string(j);
    if (!std::isfinite(l.joint_lower[j]) || !std::isfinite(l.joint_upper[j]) ||
        l.joint_lower[j] > l.joint_upper[j]) {
      throw InputError("joint bounds: " + joint + " needs a finite range, lower <= upper");
    }
    if (!(l.torque_limit[j] > 0.0) || !std::isfinite(l.torque_limit[j])) {
      throw InputError("joint bounds: " + joint + " needs a positive, finite torque limit");
    }
  }
}

void check_sampling(const JointSampling& s) {
  if (s.points_per_joint < 2 || s.max_points < 1 || !(s.margin >= 1.0)) {
    throw InputError(
        "joint bounds: sampling needs points_per_joint >= 2, max_points >= 1 and "
        "margin >= 1");
  }
}

MatrixXd mass_at(const ManipulatorLimits& l, const VectorXd& q) {
  const Index n = q.size();
  MatrixXd m = l.mass_matrix(q);
  if (m.rows() != n || m.cols() != n) {
    throw InputError("joint bounds: the mass matrix is " + std::to_string(m.rows()) + " x " +
                     std::to_string(m.cols()) + ", expected " + std::to_string(n) + " x " +
                     std::to_string(n));
  }
  if (!m.allFinite()) throw InputError("joint bounds: the mass matrix is not finite");
  return m;
}

// Calls f(q) at every point of a grid over [lower, upper]; degenerate directions get one point.
// Returns the number of points.
template <class F>
int for_each_grid_point(const VectorXd& lower, const VectorXd& upper, const JointSampling& s, F f) {
  const Index n = lower.size();
  int spread = 0;
  for (Index j = 0; j < n; ++j) spread += upper[j] > lower[j];
  int per = s.points_per_joint;
  if (spread > 0) {
    const int cap = static_cast<int>(std::floor(std::pow(s.max_points, 1.0 / spread) + 1e-9));
    per = std::max(2, std::min(per, cap));
  }
  std::vector<int> count(static_cast<std::size_t>(n));
  for (Index j = 0; j < n; ++j) count[j] = upper[j] > lower[j] ? per : 1;
  std::vector<int> index(static_cast<std::size_t>(n), 0);
  VectorXd q(n);
  int points = 0;
  while (true) {
    for (Index j = 0; j < n; ++j) {
      q[j] =
          count[j] == 1 ? lower[j] : lower[j] + (upper[j] - lower[j]) * index[j] / (count[j] - 1.0);
    }
    f(q);
    ++points;
    Index j = 0;
    while (j < n && ++index[j] == count[j]) index[j++] = 0;
    if (j == n) break;
  }
  return points;
}

}  // namespace

JointAccelerationBounds joint_acceleration_bounds(const ManipulatorLimits& limits,
                                                  const JointBoundOptions& options) {
  check_limits(limits);
  check_sampling(options.sampling);
  const double rho = options.velocity_reserve;
  if (!(rho >= 0.0 && rho < 1.0)) {
    throw InputError("joint bounds: the velocity reserve must lie in [0, 1)");
  }
  const Index n = limits.torque_limit.size();
  std::vector<MatrixXd> grid;
  VectorXd max_diag = VectorXd::Zero(n);
  JointAccelerationBounds b;
  b.grid_points = for_each_grid_point(limits.joint_lower, limits.joint_upper, options.sampling,
                                      [&](const VectorXd& q) {
                                        grid.push_back(mass_at(limits, q));
                                        max_diag = max_diag.cwiseMax(grid.back().diagonal());
                                      });
  if (!(max_diag.minCoeff() > 0.0)) {
    throw InputError("joint bounds: the mass matrix has a diagonal entry that is not positive");
  }
  const VectorXd w = limits.torque_limit.cwiseQuotient(max_diag);
  VectorXd row_load = VectorXd::Zero(n);  // max_q sum_j |M_ij| w_j
  for (const MatrixXd& m : grid) row_load = row_load.cwiseMax(m.cwiseAbs() * w);
  row_load *= options.sampling.margin;
  const double s = (1.0 - rho) * limits.torque_limit.cwiseQuotient(row_load).minCoeff();
  b.acceleration = s * w;
  b.velocity_reserve = rho;
  b.inertia_load = s * row_load.cwiseQuotient(limits.torque_limit);
  return b;
}

VectorXd torque_bound(const ManipulatorLimits& limits, const VectorXd& lower, const VectorXd& upper,
                      const VectorXd& accel, const VectorXd& speed, const JointSampling& sampling,
                      VectorXd* velocity_part) {
  check_limits(limits);
  check_sampling(sampling);
  const Index n = limits.torque_limit.size();
  if (lower.size() != n || upper.size() != n || accel.size() != n || speed.size() != n) {
    throw InputError("torque bound: box, accelerations and speeds need " + std::to_string(n) +
                     " entries");
  }
  VectorXd total = VectorXd::Zero(n);
  VectorXd velocity = VectorXd::Zero(n);
  const VectorXd a = accel.cwiseAbs();
  const VectorXd v = speed.cwiseAbs();
  std::vector<MatrixXd> dm(static_cast<std::size_t>(n));
  for_each_grid_point(lower, upper, sampling, [&](const VectorXd& q) {
    const MatrixXd m = mass_at(limits, q);
    for (Index k = 0; k < n; ++k) {
      const double h = 1e-5 * std::max(1.0, std::abs(q[k]));
      VectorXd qp = q, qm = q;
      qp[k] += h;
      qm[k] -= h;
      dm[k] = (mass_at(limits, qp) - mass_at(limits, qm)) / (2.0 * h);
    }
    for (Index i = 0; i < n; ++i) {
      double c = 0.0;
      for (Index j = 0; j < n; ++j) {
        for (Index k = 0; k < n; ++k) {
          const double gamma = 0.5 * (dm[k](i, j) + dm[j](i, k) - dm[i](j, k));
          c += std::abs(gamma) * v[j] * v[k];
        }
      }
      const double inertia = m.row(i).cwiseAbs().dot(a);
      total[i] = std::max(total[i], inertia + c);
      velocity[i] = std::max(velocity[i], c);
    }
  });
  if (velocity_part) *velocity_part = sampling.margin * velocity;
  return sampling.margin * total;
}

}  // namespace dcol::seed
