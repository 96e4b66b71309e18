// Rigid transforms (elements of SE(3)). SE3 X = X_AB = (R, p) places frame B in frame A: a point
// with coordinates x_B in B has coordinates x_A = R x_B + p in A (R = R_AB, p = origin of B in A).
// act() takes motions, forces and points from B to A; act_inverse() from A to B. Products compose
// as X_AC = X_AB * X_BC.
#pragma once

#include <Eigen/Core>

#include "dcol/multibody/spatial/force.hpp"
#include "dcol/multibody/spatial/motion.hpp"
#include "dcol/multibody/spatial/rotation.hpp"

namespace dcol::multibody {

template <class T>
struct SE3 {
  Matrix3<T> rotation = Matrix3<T>::Identity();
  Vector3<T> translation = Vector3<T>::Zero();

  SE3() = default;
  SE3(const Matrix3<T>& r, const Vector3<T>& p) : rotation(r), translation(p) {}

  static SE3 Identity() { return SE3(); }

  // The same transform in another scalar type (double placements mixed with AD scalars).
  template <class S>
  SE3<S> cast() const {
    return SE3<S>(rotation.template cast<S>(), translation.template cast<S>());
  }

  SE3 inverse() const {
    const Matrix3<T> rt = rotation.transpose();
    return SE3(rt, Vector3<T>(-(rt * translation)));
  }

  SE3 operator*(const SE3& b) const {
    return SE3(Matrix3<T>(rotation * b.rotation),
               Vector3<T>(rotation * b.translation + translation));
  }

  Vector3<T> act(const Vector3<T>& x) const { return rotation * x + translation; }
  Vector3<T> act_inverse(const Vector3<T>& x) const {
    return rotation.transpose() * (x - translation);
  }

  Motion<T> act(const Motion<T>& m) const {
    const Vector3<T> w = rotation * m.angular;
    return Motion<T>(Vector3<T>(rotation * m.linear + cross(translation, w)), w);
  }
  Motion<T> act_inverse(const Motion<T>& m) const {
    return Motion<T>(Vector3<T>(rotation.transpose() * (m.linear - cross(translation, m.angular))),
                     Vector3<T>(rotation.transpose() * m.angular));
  }

  Force<T> act(const Force<T>& f) const {
    const Vector3<T> lin = rotation * f.linear;
    return Force<T>(lin, Vector3<T>(rotation * f.angular + cross(translation, lin)));
  }
  Force<T> act_inverse(const Force<T>& f) const {
    return Force<T>(Vector3<T>(rotation.transpose() * f.linear),
                    Vector3<T>(rotation.transpose() * (f.angular - cross(translation, f.linear))));
  }

  // The 6 x 6 matrix of act() on motion 6-vectors (linear, angular).
  Eigen::Matrix<T, 6, 6> action_matrix() const {
    Eigen::Matrix<T, 6, 6> x = Eigen::Matrix<T, 6, 6>::Zero();
    x.template topLeftCorner<3, 3>() = rotation;
    x.template topRightCorner<3, 3>() = skew(translation) * rotation;
    x.template bottomRightCorner<3, 3>() = rotation;
    return x;
  }
};

using SE3d = SE3<double>;

}  // namespace dcol::multibody
