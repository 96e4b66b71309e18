#include "dcol/seed/circle.hpp"

#include <cmath>

namespace dcol::seed {

Eigen::Vector2d Circle::boundary_point(double s) const {
  const double phi = s / radius;
  return centre + radius * Eigen::Vector2d(std::sin(phi), std::cos(phi));
}

State Circle::boundary_state(double s, double signed_speed) const {
  const double phi = s / radius;
  const double sn = std::sin(phi);
  const double cs = std::cos(phi);
  State out{VectorXd(2), VectorXd(2)};
  out.position << centre.x() + radius * sn, centre.y() + radius * cs;
  out.velocity << signed_speed * cs, -signed_speed * sn;
  return out;
}

double Circle::angle_of(const Eigen::Vector2d& q) const {
  return std::atan2(q.x() - centre.x(), q.y() - centre.y());
}

}  // namespace dcol::seed
