// Spatial force vectors (wrenches) and momenta: the resultant force and the moment about a frame's
// origin, both in that frame's coordinates. As a 6-vector the order is (linear, angular), matching
// Motion, so that the power of a force f on a motion v is dot(f, v) = f.linear . v.linear +
// f.angular . v.angular.
#pragma once

#include <Eigen/Core>

#include "dcol/multibody/spatial/motion.hpp"

namespace dcol::multibody {

template <class T>
struct Force {
  Vector3<T> linear = Vector3<T>::Zero();
  Vector3<T> angular = Vector3<T>::Zero();

  Force() = default;
  Force(const Vector3<T>& lin, const Vector3<T>& ang) : linear(lin), angular(ang) {}

  static Force Zero() { return Force(); }

  Eigen::Matrix<T, 6, 1> to_vector() const {
    Eigen::Matrix<T, 6, 1> out;
    out << linear, angular;
    return out;
  }

  Force& operator+=(const Force& b) {
    linear += b.linear;
    angular += b.angular;
    return *this;
  }
  Force& operator-=(const Force& b) {
    linear -= b.linear;
    angular -= b.angular;
    return *this;
  }
};

template <class T>
Force<T> operator+(Force<T> a, const Force<T>& b) {
  return a += b;
}
template <class T>
Force<T> operator-(Force<T> a, const Force<T>& b) {
  return a -= b;
}

// The dual cross product v x* f: the rate of change of the momentum f carried along by the motion
// v. It satisfies dot(v x* f, m) = -dot(f, v x m).
template <class T>
Force<T> cross(const Motion<T>& v, const Force<T>& f) {
  return Force<T>(cross(v.angular, f.linear),
                  Vector3<T>(cross(v.angular, f.angular) + cross(v.linear, f.linear)));
}

template <class T>
T dot(const Force<T>& f, const Motion<T>& v) {
  return f.linear.dot(v.linear) + f.angular.dot(v.angular);
}

}  // namespace dcol::multibody
