// Spatial motion vectors (twists): the velocity of a rigid body as the linear velocity of the
// point at a frame's origin and the angular velocity, both in that frame's coordinates. As a
// 6-vector the order is (linear, angular). Spatial accelerations are the time derivatives of
// these coordinates (Featherstone's convention, as in Pinocchio's local frame).
#pragma once

#include <Eigen/Core>

#include "dcol/multibody/spatial/rotation.hpp"

namespace dcol::multibody {

template <class T>
struct Motion {
  Vector3<T> linear = Vector3<T>::Zero();
  Vector3<T> angular = Vector3<T>::Zero();

  Motion() = default;
  Motion(const Vector3<T>& lin, const Vector3<T>& ang) : linear(lin), angular(ang) {}

  static Motion Zero() { return Motion(); }

  Eigen::Matrix<T, 6, 1> to_vector() const {
    Eigen::Matrix<T, 6, 1> out;
    out << linear, angular;
    return out;
  }

  Motion& operator+=(const Motion& b) {
    linear += b.linear;
    angular += b.angular;
    return *this;
  }
  Motion& operator-=(const Motion& b) {
    linear -= b.linear;
    angular -= b.angular;
    return *this;
  }
};

template <class T>
Motion<T> operator+(Motion<T> a, const Motion<T>& b) {
  return a += b;
}
template <class T>
Motion<T> operator-(Motion<T> a, const Motion<T>& b) {
  return a -= b;
}

// The motion cross product a x b: the rate of change of b carried along by the motion a.
template <class T>
Motion<T> cross(const Motion<T>& a, const Motion<T>& b) {
  return Motion<T>(cross(a.angular, b.linear) + cross(a.linear, b.angular),
                   cross(a.angular, b.angular));
}

}  // namespace dcol::multibody
