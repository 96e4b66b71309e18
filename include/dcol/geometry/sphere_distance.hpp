// Signed distance between two spheres, templated on the scalar type so that automatic
// differentiation goes through it: |c2 - c1| - r1 - r2, positive when separated, minus the
// penetration depth when they overlap (exact on both sides). Centres and the result are in any
// common frame; the radii are constants (double).
//
// The function is smooth except where the centres coincide, where the direction between them is
// undefined. There the value is -(r1 + r2) and the gradient is taken along axis 0 by a fixed
// tie-break (d/dc2 = e0, d/dc1 = -e0): a one-sided derivative, an element of the generalized
// gradient.
#pragma once

#include <cmath>

#include <Eigen/Core>

#include "dcol/ad/dual.hpp"
#include "dcol/geometry/scalar.hpp"

namespace dcol::geometry {

template <class T>
T sphere_sphere_signed_distance(const Vector3<T>& c1, double r1, const Vector3<T>& c2, double r2) {
  using ad::value;
  using std::sqrt;
  const T dx = c2[0] - c1[0], dy = c2[1] - c1[1], dz = c2[2] - c1[2];
  const T d2 = dx * dx + dy * dy + dz * dz;
  // sqrt has no derivative at 0; the tie-break direction keeps derivatives finite there.
  T result = value(d2) > 0.0 ? sqrt(d2) - (r1 + r2) : dx - (r1 + r2);
  detail::declare_dependence(result, c1, c2);
  return result;
}

// Double version that also returns the gradients with respect to both centres, by forward-mode
// differentiation of the function above; either gradient may be null.
inline double sphere_sphere_signed_distance(const Eigen::Vector3d& c1, double r1,
                                            const Eigen::Vector3d& c2, double r2,
                                            Eigen::Vector3d* gradient_1,
                                            Eigen::Vector3d* gradient_2) {
  using D = ad::Dual<6>;
  const D d = sphere_sphere_signed_distance(Vector3<D>(D(c1[0], 0), D(c1[1], 1), D(c1[2], 2)), r1,
                                            Vector3<D>(D(c2[0], 3), D(c2[1], 4), D(c2[2], 5)), r2);
  if (gradient_1 != nullptr) *gradient_1 = Eigen::Vector3d(d.d[0], d.d[1], d.d[2]);
  if (gradient_2 != nullptr) *gradient_2 = Eigen::Vector3d(d.d[3], d.d[4], d.d[5]);
  return d.v;
}

}  // namespace dcol::geometry
