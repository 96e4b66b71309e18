// Manipulators with a constant inertia matrix (spec section 5): M theta'' = u, |u_i| <= a_i, with M
// a constant symmetric positive-definite 2 x 2 matrix. The change of variables y = M theta gives
// y'' = u, the decoupled double integrators the seeder works with, under the same bounds.
//
// Circles in y are ellipses in theta: an EllipticObstacle is {theta : |M (theta - c)| <= r}, the
// image of the circle of radius r about M c, with its boundary parameterised like the spec's (18),
//   theta(s) = c + M^-1 r (sin(s/r), cos(s/r)),
// where s is the arc length of the circle in y (not in theta). A general ellipse
// (theta - c)^T Q (theta - c) <= 1 is a circle in y only if Q is a multiple of M^T M; otherwise it
// is replaced by the smallest obstacle of this shape that contains it (conservative, and reported).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "dcol/seed/circle.hpp"
#include "dcol/seed/pseudo_return.hpp"
#include "dcol/seed/state.hpp"

namespace dcol::seed {

class InertiaTransform {
 public:
  // Throws InputError unless `inertia` is symmetric (to 1e-12 relative) and positive definite.
  explicit InertiaTransform(const Eigen::Matrix2d& inertia);

  const Eigen::Matrix2d& inertia() const { return inertia_; }
  const Eigen::Matrix2d& inverse() const { return inverse_; }
  // theta-space state -> (M theta, M theta') and back.
  State to_seed(const State& theta) const;
  State from_seed(const State& y) const;

 private:
  Eigen::Matrix2d inertia_;
  Eigen::Matrix2d inverse_;
};

class EllipticObstacle {
 public:
  EllipticObstacle(const InertiaTransform& transform, const Eigen::Vector2d& centre, double radius);
  // The smallest obstacle of this transform's shape containing {theta : (theta - c)^T Q (theta - c)
  // <= 1}; Q must be symmetric positive definite. exact() tells whether the two sets coincide.
  static EllipticObstacle enclosing(const InertiaTransform& transform,
                                    const Eigen::Vector2d& centre, const Eigen::Matrix2d& shape);

  const Eigen::Vector2d& centre() const { return centre_; }
  double radius() const { return radius_; }
  bool exact() const { return exact_; }
  const Eigen::Matrix2d& inertia() const { return inertia_; }

  Eigen::Vector2d boundary_point(double s) const;
  // The theta-space state of a motion along the boundary with signed speed s' (in y units).
  State boundary_state(double s, double signed_speed) const;
  // |M (theta - c)| / r: < 1 inside, 1 on the boundary.
  double level(const Eigen::Vector2d& theta) const;
  // The obstacle in the seeder's coordinates.
  Circle transformed() const;

 private:
  Eigen::Matrix2d inertia_;
  Eigen::Matrix2d inverse_;
  Eigen::Vector2d centre_;
  double radius_;
  bool exact_ = true;
};

// Seeds M theta'' = u, |u_i| <= control_bound_i, from `start` to `target` (theta-space states)
// among elliptic obstacles made with the same transform (InputError otherwise). The trajectory
// reports theta and theta' (its output map is M^-1) and the control u = M theta''; the steps
// refer to the obstacles by index.
SeedResult inertia_seed(const InertiaTransform& transform, const State& start, const State& target,
                        const Eigen::Vector2d& control_bound,
                        const std::vector<EllipticObstacle>& obstacles,
                        const SeedOptions& options = {});

}  // namespace dcol::seed
