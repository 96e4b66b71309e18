// The revolute joint between body i and its parent, as the algorithms apply it.
//
// X_parent,i(theta) = placement * Rot(axis, theta) takes body-i coordinates to parent ones. The
// joint's trigonometric values live in Data (joint_cos, joint_sin and, for the inertia rotation,
// joint_cos2 = cos 2 theta', joint_sin2 = sin 2 theta'). For an axis +-e_k, theta' = +-theta is the
// angle about +e_k, so only four entries of the rotation are not constant; a general axis uses
// Rodrigues' formula. These functions exploit that structure, skip the model's structural zeros
// and write into caller-provided results (kernels.hpp): with second-order dual scalars every
// product of two non-constant values and every temporary is expensive. Results must not alias
// inputs.
#pragma once

#include "dcol/multibody/kernels.hpp"
#include "dcol/multibody/model.hpp"
#include "dcol/multibody/spatial/force.hpp"
#include "dcol/multibody/spatial/motion.hpp"
#include "dcol/multibody/spatial/rotation.hpp"

namespace dcol::multibody::detail {

// out = Rot(axis, theta) v (kSign = 1) or Rot(axis, theta)^T v (kSign = -1), with c = cos theta',
// s = sin theta'.
template <int kSign, class T>
void joint_rotate_only(const Body& b, const T& c, const T& s, const Vector3<T>& v,
                       Vector3<T>& out) {
  if (b.axis_index >= 0) {
    const int k = b.axis_index, i = (k + 1) % 3, j = (k + 2) % 3;
    out[k] = v[k];
    mul_to(out[i], c, v[i]);
    mul_to(out[j], c, v[j]);
    if (kSign > 0) {
      sub_mul(out[i], s, v[j]);
      add_mul(out[j], s, v[i]);
    } else {
      add_mul(out[i], s, v[j]);
      sub_mul(out[j], s, v[i]);
    }
    return;
  }
  // Rodrigues: (a . v)(1 - c) a + c v +- s a x v.
  T along, one_minus_c(1.0);
  dot_const(b.axis, v, along);
  one_minus_c -= c;
  mul_to(along, along, one_minus_c);
  Vector3<T> axv;
  cross_const(b.axis, v, axv);
  for (int m = 0; m < 3; ++m) {
    mul_to(out[m], c, v[m]);
    if (b.axis[m] != 0.0) add_scaled(out[m], b.axis[m], along);
    if (kSign > 0) {
      add_mul(out[m], s, axv[m]);
    } else {
      sub_mul(out[m], s, axv[m]);
    }
  }
}

// out = R v with R = R_parent,i, the rotation of body i's frame in its parent's.
template <class T>
void rotate_to_parent(const Body& b, const T& c, const T& s, const Vector3<T>& v, Vector3<T>& out) {
  if (b.placement_rotation_is_identity) {
    joint_rotate_only<1>(b, c, s, v, out);
    return;
  }
  Vector3<T> rotated;
  joint_rotate_only<1>(b, c, s, v, rotated);
  mul_const(b.placement.rotation, rotated, out);
}

// out = R^T v.
template <class T>
void rotate_to_child(const Body& b, const T& c, const T& s, const Vector3<T>& v, Vector3<T>& out) {
  if (b.placement_rotation_is_identity) {
    joint_rotate_only<-1>(b, c, s, v, out);
    return;
  }
  Vector3<T> unrotated;
  mul_const(Eigen::Matrix3d(b.placement.rotation.transpose()), v, unrotated);
  joint_rotate_only<-1>(b, c, s, unrotated, out);
}

// out = R m R^T for a symmetric m given in body i's frame (only its lower triangle is read).
template <class T>
void rotate_symmetric_to_parent(const Body& b, const T& c, const T& s, const T& c2, const T& s2,
                                const Matrix3<T>& m, Matrix3<T>& out) {
  if (b.axis_index >= 0) {
    const int k = b.axis_index, i = (k + 1) % 3, j = (k + 2) % 3;
    const T& mii = m(i, i);
    const T& mjj = m(j, j);
    const T& mij = i > j ? m(i, j) : m(j, i);
    const T& mik = i > k ? m(i, k) : m(k, i);
    const T& mjk = j > k ? m(j, k) : m(k, j);
    T mean = mii, diff = mii, even;
    mean += mjj;
    mean *= 0.5;
    diff -= mjj;
    diff *= 0.5;
    mul_to(even, c2, diff);
    sub_mul(even, s2, mij);
    out(i, i) = mean;
    out(i, i) += even;
    out(j, j) = mean;
    out(j, j) -= even;
    mul_to(out(i, j), s2, diff);
    add_mul(out(i, j), c2, mij);
    mul_to(out(i, k), c, mik);
    sub_mul(out(i, k), s, mjk);
    mul_to(out(j, k), s, mik);
    add_mul(out(j, k), c, mjk);
    out(k, k) = m(k, k);
    out(j, i) = out(i, j);
    out(k, i) = out(i, k);
    out(k, j) = out(j, k);
  } else {
    const Matrix3<T> full = m.template selfadjointView<Eigen::Lower>();
    const Matrix3<T> rot = axis_rotation(b.axis, c, s);
    out = rot * full * rot.transpose();
  }
  if (!b.placement_rotation_is_identity) {
    const Eigen::Matrix3d& p = b.placement.rotation;
    Matrix3<T> half;
    Vector3<T> column, image;
    for (int col = 0; col < 3; ++col) {
      column = out.col(col);
      mul_const(p, column, image);
      half.col(col) = image;
    }
    for (int row = 0; row < 3; ++row) {
      column = half.row(row).transpose();
      mul_const(p, column, image);
      out.row(row) = image.transpose();
    }
  }
}

// out = X_i,parent m: body i's spatial velocity from its parent's, before the joint's own rate.
template <class T>
void motion_to_child(const Body& b, const T& c, const T& s, const Motion<T>& m, Motion<T>& out) {
  Vector3<T> shifted = m.linear;
  sub_cross_const(b.placement.translation, m.angular, shifted);
  rotate_to_child(b, c, s, shifted, out.linear);
  rotate_to_child(b, c, s, m.angular, out.angular);
}

// out += X_parent,i^* f: a force (or momentum) on body i added to one in its parent's frame.
template <class T>
void add_force_to_parent(const Body& b, const T& c, const T& s, const Force<T>& f, Force<T>& out) {
  Vector3<T> lin, ang;
  rotate_to_parent(b, c, s, f.linear, lin);
  rotate_to_parent(b, c, s, f.angular, ang);
  out.linear += lin;
  out.angular += ang;
  add_cross_const(b.placement.translation, lin, out.angular);
}

// out = X_parent,i^* f.
template <class T>
void force_to_parent(const Body& b, const T& c, const T& s, const Force<T>& f, Force<T>& out) {
  rotate_to_parent(b, c, s, f.linear, out.linear);
  rotate_to_parent(b, c, s, f.angular, out.angular);
  add_cross_const(b.placement.translation, out.linear, out.angular);
}

// out = S^T n: the component of a body-i torque along the joint axis.
template <class T>
void axis_component(const Body& b, const Vector3<T>& n, T& out) {
  if (b.axis_index >= 0) {
    out = n[b.axis_index];
    if (b.axis_sign < 0.0) out *= -1.0;
    return;
  }
  dot_const(b.axis, n, out);
}

// w += S rate on a body-i angular vector.
template <class T>
void add_along_axis(const Body& b, const T& rate, Vector3<T>& w) {
  if (b.axis_index >= 0) {
    if (b.axis_sign > 0.0) {
      w[b.axis_index] += rate;
    } else {
      w[b.axis_index] -= rate;
    }
    return;
  }
  for (int k = 0; k < 3; ++k) {
    if (b.axis[k] != 0.0) add_scaled(w[k], b.axis[k], rate);
  }
}

// out (+)= v x (S rate): with a = axis rate, (v.linear x a, v.angular x a).
template <bool kAccumulate, class T>
void cross_axis(const Body& b, const Motion<T>& v, const T& rate, Motion<T>& out) {
  if (b.axis_index >= 0) {
    // a has one nonzero entry a_k: x a costs two products per vector.
    const int k = b.axis_index, i = (k + 1) % 3, j = (k + 2) % 3;
    T ak = rate;
    if (b.axis_sign < 0.0) ak *= -1.0;
    if (kAccumulate) {
      add_mul(out.linear[i], v.linear[j], ak);
      sub_mul(out.linear[j], v.linear[i], ak);
      add_mul(out.angular[i], v.angular[j], ak);
      sub_mul(out.angular[j], v.angular[i], ak);
    } else {
      out.linear[k] = T(0.0);
      out.angular[k] = T(0.0);
      mul_to(out.linear[i], v.linear[j], ak);
      mul_to(out.linear[j], v.linear[i], ak);
      out.linear[j] *= -1.0;
      mul_to(out.angular[i], v.angular[j], ak);
      mul_to(out.angular[j], v.angular[i], ak);
      out.angular[j] *= -1.0;
    }
    return;
  }
  Vector3<T> a = Vector3<T>::Zero();
  add_along_axis(b, rate, a);
  if (!kAccumulate) {
    out.linear.setZero();
    out.angular.setZero();
  }
  add_cross(v.linear, a, out.linear);
  add_cross(v.angular, a, out.angular);
}

}  // namespace dcol::multibody::detail
