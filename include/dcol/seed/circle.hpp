// A circular obstacle in the plane (the seeder's y coordinates) and the spec's parameterisation
// of its boundary, (18)-(22): arc length s measured clockwise from the top,
//   h(s) = c + r (sin(s/r), cos(s/r)),  h'(s) = (cos(s/r), -sin(s/r)),
// and the state of a motion along the boundary with signed tangential speed s',
//   p(s, s') = position h(s), velocity s' h'(s).
// The angle phi = s/r of a point q is atan2(q_x - c_x, q_y - c_y) in this convention.
#pragma once

#include <Eigen/Core>

#include "dcol/seed/state.hpp"

namespace dcol::seed {

struct Circle {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius = 1.0;

  Eigen::Vector2d boundary_point(double s) const;
  State boundary_state(double s, double signed_speed) const;
  // phi in (-pi, pi] of the direction from the centre to q.
  double angle_of(const Eigen::Vector2d& q) const;
  // |q - c| - r: negative inside.
  double distance(const Eigen::Vector2d& q) const { return (q - centre).norm() - radius; }
};

}  // namespace dcol::seed
