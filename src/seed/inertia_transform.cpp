#include "dcol/seed/inertia_transform.hpp"

#include <cmath>
#include <string>

#include <Eigen/LU>

#include "dcol/core/error.hpp"

namespace dcol::seed {

namespace {

// Eigenvalues (lo, hi) of a symmetric 2 x 2 matrix, in closed form.
Eigen::Vector2d symmetric_eigenvalues(const Eigen::Matrix2d& m) {
  const double mean = 0.5 * (m(0, 0) + m(1, 1));
  const double half_gap = std::hypot(0.5 * (m(0, 0) - m(1, 1)), 0.5 * (m(0, 1) + m(1, 0)));
  return {mean - half_gap, mean + half_gap};
}

void require_spd(const Eigen::Matrix2d& m, const char* what) {
  if (!m.allFinite() || std::abs(m(0, 1) - m(1, 0)) > 1e-12 * m.cwiseAbs().maxCoeff()) {
    throw InputError(std::string("seed: ") + what + " must be finite and symmetric");
  }
  if (!(symmetric_eigenvalues(m)[0] > 0.0)) {
    throw InputError(std::string("seed: ") + what + " must be positive definite");
  }
}

}  // namespace

InertiaTransform::InertiaTransform(const Eigen::Matrix2d& inertia) : inertia_(inertia) {
  require_spd(inertia, "the inertia matrix");
  inverse_ = inertia_.inverse();
}

State InertiaTransform::to_seed(const State& theta) const {
  if (theta.position.size() != 2 || theta.velocity.size() != 2) {
    throw InputError("seed: the inertia transform is planar (2 joints)");
  }
  return {inertia_ * theta.position, inertia_ * theta.velocity};
}

State InertiaTransform::from_seed(const State& y) const {
  if (y.position.size() != 2 || y.velocity.size() != 2) {
    throw InputError("seed: the inertia transform is planar (2 joints)");
  }
  return {inverse_ * y.position, inverse_ * y.velocity};
}

EllipticObstacle::EllipticObstacle(const InertiaTransform& transform, const Eigen::Vector2d& centre,
                                   double radius)
    : inertia_(transform.inertia()),
      inverse_(transform.inverse()),
      centre_(centre),
      radius_(radius) {
  if (!(radius > 0.0) || !std::isfinite(radius) || !centre.allFinite()) {
    throw InputError("seed: an elliptic obstacle needs a finite centre and radius > 0");
  }
}

EllipticObstacle EllipticObstacle::enclosing(const InertiaTransform& transform,
                                             const Eigen::Vector2d& centre,
                                             const Eigen::Matrix2d& shape) {
  require_spd(shape, "the ellipse's shape matrix");
  // In y the ellipse is (y - M c)^T B (y - M c) <= 1 with B = M^-T Q M^-1; the circle about M c
  // through its farthest points has radius 1 / sqrt(lambda_min(B)).
  const Eigen::Matrix2d b = transform.inverse().transpose() * shape * transform.inverse();
  const Eigen::Vector2d eig = symmetric_eigenvalues(b);
  const double lo = eig[0];
  const double hi = eig[1];
  EllipticObstacle out(transform, centre, 1.0 / std::sqrt(lo));
  out.exact_ = hi - lo <= 1e-9 * hi;
  return out;
}

Eigen::Vector2d EllipticObstacle::boundary_point(double s) const {
  const double phi = s / radius_;
  return centre_ + inverse_ * (radius_ * Eigen::Vector2d(std::sin(phi), std::cos(phi)));
}

State EllipticObstacle::boundary_state(double s, double signed_speed) const {
  const double phi = s / radius_;
  return {centre_ + inverse_ * (radius_ * Eigen::Vector2d(std::sin(phi), std::cos(phi))),
          inverse_ * (signed_speed * Eigen::Vector2d(std::cos(phi), -std::sin(phi)))};
}

double EllipticObstacle::level(const Eigen::Vector2d& theta) const {
  return (inertia_ * (theta - centre_)).norm() / radius_;
}

Circle EllipticObstacle::transformed() const {
  return {inertia_ * centre_, radius_};
}

SeedResult inertia_seed(const InertiaTransform& transform, const State& start, const State& target,
                        const Eigen::Vector2d& control_bound,
                        const std::vector<EllipticObstacle>& obstacles,
                        const SeedOptions& options) {
  PlanarProblem problem;
  problem.start = transform.to_seed(start);
  problem.target = transform.to_seed(target);
  problem.accel_bound = control_bound;
  for (std::size_t j = 0; j < obstacles.size(); ++j) {
    if (!obstacles[j].inertia().isApprox(transform.inertia(), 1e-12)) {
      throw InputError("seed: elliptic obstacle " + std::to_string(j) +
                       " was made with a different inertia matrix");
    }
    problem.obstacles.push_back(obstacles[j].transformed());
  }
  SeedResult result = pseudo_return_seed(problem, options);
  result.trajectory.set_output_map(transform.inverse());
  return result;
}

}  // namespace dcol::seed
