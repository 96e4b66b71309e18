// Forward kinematics of a floating-base tree (conventions in model.hpp): the placement of every
// body in the inertial frame and, given velocities, every body's spatial velocity in its own
// frame; and the cheap position of a body-fixed point in the base frame from the joint angles.
#pragma once

#include <cmath>

#include "dcol/multibody/data.hpp"
#include "dcol/multibody/joint.hpp"
#include "dcol/multibody/model.hpp"
#include "dcol/multibody/spatial/tait_bryan.hpp"

namespace dcol::multibody {

namespace detail {

// Fills data.joint_cos/joint_sin (and the double-angle values for axis-aligned joints when asked)
// from the joint angles theta (size num_joints).
template <class T, class Vec>
void compute_joint_trig(const Model& model, Data<T>& data, const Vec& theta, bool double_angle) {
  using std::cos;
  using std::sin;
  for (int i = 1; i < model.num_bodies(); ++i) {
    const Body& b = model.body(i);
    const T& q = theta[i - 1];
    data.joint_cos[i] = cos(q);
    data.joint_sin[i] = sin(q);
    if (b.axis_sign < 0.0) data.joint_sin[i] *= -1.0;
    if (double_angle && b.axis_index >= 0) {
      T q2 = q;
      q2 *= 2.0;
      data.joint_cos2[i] = cos(q2);
      data.joint_sin2[i] = sin(q2);
      if (b.axis_sign < 0.0) data.joint_sin2[i] *= -1.0;
    }
  }
}

// X_parent,i as an SE3 (joint trig already computed).
template <class T>
SE3<T> joint_placement(const Body& b, const T& c, const T& s) {
  Matrix3<T> r;
  Vector3<T> column;
  for (int col = 0; col < 3; ++col) {
    rotate_to_parent(b, c, s, Vector3<T>(Vector3<T>::Unit(col)), column);
    r.col(col) = column;
  }
  return SE3<T>(r, b.placement.translation.template cast<T>());
}

template <class T>
SE3<T> base_placement(const ConstVectorRef<T>& q) {
  const Vector3<T> phi = q.template segment<3>(3);
  return SE3<T>(TaitBryanXyz<T>(phi).rotation(), q.template head<3>());
}

}  // namespace detail

// data.placement[i] = X_I,i for every body, from the configuration q (size nq).
template <class T>
void forward_kinematics(const Model& model, Data<T>& data, const ConstVectorRef<T>& q) {
  detail::check_size("q", model.nq(), q.size());
  detail::compute_joint_trig(model, data, q.tail(model.num_joints()), false);
  data.placement[0] = detail::base_placement<T>(q);
  for (int i = 1; i < model.num_bodies(); ++i) {
    const Body& b = model.body(i);
    data.placement[i] =
        data.placement[b.parent] * detail::joint_placement(b, data.joint_cos[i], data.joint_sin[i]);
  }
}

// As above, and data.velocity[i] = the spatial velocity of body i in its own frame, from the
// velocity v (size nv).
template <class T>
void forward_kinematics(const Model& model, Data<T>& data, const ConstVectorRef<T>& q,
                        const ConstVectorRef<T>& v) {
  detail::check_size("v", model.nv(), v.size());
  forward_kinematics(model, data, q);
  data.velocity[0] = Motion<T>(v.template head<3>(), v.template segment<3>(3));
  for (int i = 1; i < model.num_bodies(); ++i) {
    const Body& b = model.body(i);
    detail::motion_to_child(b, data.joint_cos[i], data.joint_sin[i], data.velocity[b.parent],
                            data.velocity[i]);
    detail::add_along_axis(b, T(v[5 + i]), data.velocity[i].angular);
  }
}

// The position in the base frame of the point with coordinates `point` in body `body`'s frame,
// from the joint angles theta (size num_joints) alone. Needs no Data: it walks up the chain once.
template <class T>
Vector3<T> point_position_in_base(const Model& model, const ConstVectorRef<T>& theta, int body,
                                  const Eigen::Vector3d& point) {
  using std::cos;
  using std::sin;
  detail::check_size("theta", model.num_joints(), theta.size());
  if (body < 0 || body >= model.num_bodies()) {
    throw InputError("point_position_in_base: no body " + std::to_string(body));
  }
  Vector3<T> x = point.template cast<T>(), rotated;
  for (int i = body; i > 0; i = model.body(i).parent) {
    const Body& b = model.body(i);
    const T& q = theta[i - 1];
    const T c = cos(q);
    T s = sin(q);
    if (b.axis_sign < 0.0) s *= -1.0;
    detail::rotate_to_parent(b, c, s, x, rotated);
    for (int k = 0; k < 3; ++k) {
      x[k] = rotated[k];
      if (b.placement.translation[k] != 0.0) x[k] += b.placement.translation[k];
    }
  }
  return x;
}

}  // namespace dcol::multibody
