// Rotations of 3-D space for any scalar type T (double or an automatic-differentiation scalar).
//
// A rotation matrix R = R_AB maps coordinates in frame B to coordinates in frame A: x_A = R x_B.
// Angles are in radians, rotations right-handed: rot_z(a) turns e1 toward e2. Math is called
// unqualified after `using std::sin;` so that the AD overloads are found; nothing branches on a
// scalar's value.
#pragma once

#include <cmath>
#include <utility>

#include <Eigen/Core>

namespace dcol::multibody {

template <class T>
using Vector3 = Eigen::Matrix<T, 3, 1>;
template <class T>
using Matrix3 = Eigen::Matrix<T, 3, 3>;

// The scalar type of a product of an A and a B (double * Dual<N> is Dual<N>).
template <class A, class B>
using ProductScalar = decltype(std::declval<A>() * std::declval<B>());

// a x b for any mix of scalar types.
template <class A, class B>
Vector3<ProductScalar<A, B>> cross(const Vector3<A>& a, const Vector3<B>& b) {
  return Vector3<ProductScalar<A, B>>(a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                                      a[0] * b[1] - a[1] * b[0]);
}

// The matrix [v]x with [v]x w = v x w.
template <class T>
Matrix3<T> skew(const Vector3<T>& v) {
  Matrix3<T> m;
  m << T(0.0), -v[2], v[1], v[2], T(0.0), -v[0], -v[1], v[0], T(0.0);
  return m;
}

// The rotation by `angle` about coordinate axis `axis` (0, 1, 2 for e1, e2, e3).
template <class T>
Matrix3<T> rot_axis(int axis, const T& angle) {
  using std::cos;
  using std::sin;
  const T c = cos(angle), s = sin(angle);
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;
  Matrix3<T> r = Matrix3<T>::Identity();
  r(i, i) = c;
  r(i, j) = -s;
  r(j, i) = s;
  r(j, j) = c;
  return r;
}

template <class T>
Matrix3<T> rot_x(const T& angle) {
  return rot_axis(0, angle);
}
template <class T>
Matrix3<T> rot_y(const T& angle) {
  return rot_axis(1, angle);
}
template <class T>
Matrix3<T> rot_z(const T& angle) {
  return rot_axis(2, angle);
}

// The rotation by an angle with cosine c and sine s about the unit vector `axis` (Rodrigues).
template <class T>
Matrix3<T> axis_rotation(const Eigen::Vector3d& axis, const T& c, const T& s) {
  Matrix3<T> r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const double outer = axis[i] * axis[j];
      r(i, j) = c * ((i == j ? 1.0 : 0.0) - outer) + outer;
    }
  }
  r(0, 1) -= s * axis[2];
  r(0, 2) += s * axis[1];
  r(1, 0) += s * axis[2];
  r(1, 2) -= s * axis[0];
  r(2, 0) -= s * axis[1];
  r(2, 1) += s * axis[0];
  return r;
}

template <class T>
Matrix3<T> axis_rotation(const Eigen::Vector3d& axis, const T& angle) {
  using std::cos;
  using std::sin;
  return axis_rotation(axis, T(cos(angle)), T(sin(angle)));
}

}  // namespace dcol::multibody
