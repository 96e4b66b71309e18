// Signed distance from a point, or a sphere, to a Box (box.hpp), templated on the scalar type so
// that automatic differentiation goes through it.
//
// Sign: positive outside, negative inside. Outside it is the Euclidean distance to the box;
// inside it is minus the distance to the boundary. For a sphere of radius r it is the point's
// value minus r, which is exactly minus the penetration depth when they overlap (the box is
// convex), and exactly the spec's Delta(W, p) for the bay wall (specs/shuttle_arm.md). Points and
// the result are in the box's parent frame; the box and the radius are constants (double).
//
// Smoothness and the generalized gradient at kinks. The function is continuous everywhere and
// 1-Lipschitz. Outside the box, and across a face, it is continuously differentiable: the gradient
// is the unit vector from the nearest box point, or the face's outward normal. It has kinks
//  - on the boundary's edges and corners, and
//  - inside, on the medial set where two faces are equally near.
// There the gradient returned is that of one adjacent piece, chosen by a fixed order: the nearest
// face is the first in (axis 0 lower, axis 0 upper, axis 1 lower, ..., axis 2 upper) among those
// tied, and a point on the boundary is treated as inside (gradient: the first touched face's
// outward normal). That is a one-sided derivative and an element of the Clarke generalized
// gradient. In the face and inside pieces the function is affine (zero Hessian); near edges and
// corners outside it is sqrt of a sum of squares.
#pragma once

#include <cmath>

#include <Eigen/Core>

#include "dcol/ad/dual.hpp"
#include "dcol/geometry/box.hpp"
#include "dcol/geometry/scalar.hpp"

namespace dcol::geometry {

namespace detail {

// p (parent frame) in the box's frame: R^T (p - t).
template <class T>
inline Vector3<T> to_box_frame(const Box& box, const Vector3<T>& p) {
  const Eigen::Matrix3d& r = box.rotation();
  const Eigen::Vector3d& t = box.translation();
  const T x = p[0] - t[0], y = p[1] - t[1], z = p[2] - t[2];
  // Slabs and walls are usually given in their own frame; skipping the identity matters for the
  // dual numbers, where each product costs as much as the derivatives it carries.
  if (box.axis_aligned()) return Vector3<T>(x, y, z);
  return Vector3<T>(r(0, 0) * x + r(1, 0) * y + r(2, 0) * z,
                    r(0, 1) * x + r(1, 1) * y + r(2, 1) * z,
                    r(0, 2) * x + r(1, 2) * y + r(2, 2) * z);
}

// Signed distance of q (box frame) to the axis-aligned box [lower, upper].
template <class T>
inline T aligned_box_signed_distance(const Eigen::Vector3d& lower, const Eigen::Vector3d& upper,
                                     const Vector3<T>& q) {
  using ad::value;
  using std::sqrt;
  T excess[3];
  int outside = 0;
  for (int i = 0; i < 3; ++i) {
    const double qi = value(q[i]);
    if (qi < lower[i]) {
      excess[outside++] = lower[i] - q[i];
    } else if (qi > upper[i]) {
      excess[outside++] = q[i] - upper[i];
    }
  }
  // A single excess is the distance itself; taking it directly keeps face regions affine.
  if (outside == 1) return excess[0];
  if (outside > 1) {
    T sum = excess[0] * excess[0];
    for (int k = 1; k < outside; ++k) sum += excess[k] * excess[k];
    return sqrt(sum);
  }
  T nearest(0.0);
  double nearest_value = kInfinity;
  for (int i = 0; i < 3; ++i) {
    if (std::isfinite(lower[i])) {
      const T depth = q[i] - lower[i];
      if (value(depth) < nearest_value) {
        nearest = depth;
        nearest_value = value(depth);
      }
    }
    if (std::isfinite(upper[i])) {
      const T depth = upper[i] - q[i];
      if (value(depth) < nearest_value) {
        nearest = depth;
        nearest_value = value(depth);
      }
    }
  }
  return -nearest;
}

}  // namespace detail

template <class T>
T point_box_signed_distance(const Box& box, const Vector3<T>& p) {
  T result =
      detail::aligned_box_signed_distance(box.lower(), box.upper(), detail::to_box_frame(box, p));
  detail::declare_dependence(result, p);
  return result;
}

template <class T>
T sphere_box_signed_distance(const Box& box, const Vector3<T>& center, double radius) {
  return point_box_signed_distance(box, center) - radius;
}

// Double versions that also return the gradient with respect to the point (or centre), by
// forward-mode differentiation of the functions above; gradient may be null.
inline double point_box_signed_distance(const Box& box, const Eigen::Vector3d& p,
                                        Eigen::Vector3d* gradient) {
  using D = ad::Dual<3>;
  const D d = point_box_signed_distance(box, Vector3<D>(D(p[0], 0), D(p[1], 1), D(p[2], 2)));
  if (gradient != nullptr) *gradient = Eigen::Vector3d(d.d[0], d.d[1], d.d[2]);
  return d.v;
}

inline double sphere_box_signed_distance(const Box& box, const Eigen::Vector3d& center,
                                         double radius, Eigen::Vector3d* gradient) {
  return point_box_signed_distance(box, center, gradient) - radius;
}

}  // namespace dcol::geometry
