// Position of a body-fixed point in the inertial frame and its Jacobian with respect to the
// generalized velocity v (model.hpp): p_dot = J(q) v, J of size 3 x nv. Both read the placements
// of forward_kinematics(model, data, q), which must have been called for the same q.
#pragma once

#include <string>

#include "dcol/multibody/data.hpp"
#include "dcol/multibody/model.hpp"

namespace dcol::multibody {

// The inertial position of the point with coordinates `point` in body `body`'s frame.
template <class T>
Vector3<T> point_position(const Model& model, const Data<T>& data, int body,
                          const Eigen::Vector3d& point) {
  if (body < 0 || body >= model.num_bodies()) {
    throw InputError("point_position: no body " + std::to_string(body));
  }
  return data.placement[body].act(Vector3<T>(point.template cast<T>()));
}

// data.point_jacobian = d p_dot / d v for that point.
template <class T>
const Eigen::Matrix<T, 3, Eigen::Dynamic>& point_jacobian(const Model& model, Data<T>& data,
                                                          int body, const Eigen::Vector3d& point) {
  const Vector3<T> p = point_position(model, data, body, point);
  auto& jac = data.point_jacobian;
  jac.setZero();
  const SE3<T>& base = data.placement[0];
  jac.template leftCols<3>() = base.rotation;
  jac.template middleCols<3>(3) = -skew(Vector3<T>(p - base.translation)) * base.rotation;
  for (int i = body; i > 0; i = model.body(i).parent) {
    const SE3<T>& x = data.placement[i];
    const Vector3<T> axis = x.rotation * model.body(i).axis.template cast<T>();
    jac.col(5 + i) = cross(axis, Vector3<T>(p - x.translation));
  }
  return jac;
}

}  // namespace dcol::multibody
