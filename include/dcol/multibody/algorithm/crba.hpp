// The joint-space mass matrix of a floating-base tree by the composite rigid body algorithm:
// M(q) of size nv x nv in the velocity coordinates v = (v_B, omega_B, theta_dot) of model.hpp,
// so that the kinetic energy is v^T M v / 2. In these coordinates M does not depend on the base
// pose. Its base block is the whole system as one rigid body seen from the base origin:
//   [ m 1       -[h]x ]      m the total mass, h the first moment of mass and
//   [ [h]x       J    ]      J the rotational inertia about the base origin, in base axes.
#pragma once

#include <utility>

#include "dcol/multibody/algorithm/kinematics.hpp"
#include "dcol/multibody/data.hpp"
#include "dcol/multibody/joint.hpp"
#include "dcol/multibody/model.hpp"

namespace dcol::multibody {

namespace detail {

// data.composite_* = every subtree as one rigid body in its root body's frame. Needs the joint
// trig with double angles.
template <class T>
void composite_inertias(const Model& model, Data<T>& data) {
  for (int i = 0; i < model.num_bodies(); ++i) {
    const Inertiad& inertia = model.body(i).inertia;
    data.composite_first_moment[i] = inertia.first_moment().template cast<T>();
    data.composite_rotational[i] = inertia.rotational_about_origin().template cast<T>();
  }
  Vector3<T> h;
  Matrix3<T> rotated;
  T ph;
  for (int i = model.num_bodies() - 1; i > 0; --i) {
    const Body& b = model.body(i);
    const double m = b.subtree_mass;
    const Eigen::Vector3d& p = b.placement.translation;
    const T &c = data.joint_cos[i], &s = data.joint_sin[i];
    rotate_to_parent(b, c, s, data.composite_first_moment[i], h);
    rotate_symmetric_to_parent(b, c, s, data.joint_cos2[i], data.joint_sin2[i],
                               data.composite_rotational[i], rotated);
    Vector3<T>& hp = data.composite_first_moment[b.parent];
    Matrix3<T>& jp = data.composite_rotational[b.parent];
    // Moving the origin by p: J += m (|p|^2 1 - p p^T) + 2 (p . h) 1 - h p^T - p h^T.
    const Eigen::Matrix3d shift =
        m * (p.squaredNorm() * Eigen::Matrix3d::Identity() - p * p.transpose());
    dot_const(p, h, ph);
    ph *= 2.0;
    for (int r = 0; r < 3; ++r) {
      hp[r] += h[r];
      if (p[r] != 0.0) hp[r] += m * p[r];
      for (int col = 0; col <= r; ++col) {
        T& value = jp(r, col);
        value += rotated(r, col);
        if (shift(r, col) != 0.0) value += shift(r, col);
        if (r == col) value += ph;
        if (p[col] != 0.0) add_scaled(value, -p[col], h[r]);
        if (p[r] != 0.0) add_scaled(value, -p[r], h[col]);
        if (col != r) jp(col, r) = value;
      }
    }
  }
}

// The lower triangle of data.mass_matrix from the composite inertias; the upper triangle too
// when `mirror`.
template <class T>
void mass_matrix_from_composites(const Model& model, Data<T>& data, bool mirror) {
  MatrixX<T>& mm = data.mass_matrix;
  const double total = model.total_mass();
  const Vector3<T>& h = data.composite_first_moment[0];
  for (int r = 0; r < 3; ++r) {
    for (int col = 0; col <= r; ++col) {
      mm(r, col) = T(r == col ? total : 0.0);
      mm(3 + r, 3 + col) = data.composite_rotational[0](r, col);
    }
  }
  // The block [h]x below the translational one.
  for (int r = 0; r < 3; ++r) {
    mm(3 + r, r) = T(0.0);
    const int i = (r + 1) % 3, j = (r + 2) % 3;
    mm(3 + r, j) = h[i];
    mm(3 + r, i) = h[j];
    mm(3 + r, i) *= -1.0;
  }
  for (int i = 1; i < model.num_bodies(); ++i) {
    Force<T>* f = &data.column[0];
    Force<T>* parent = &data.column[1];
    const Body& b = model.body(i);
    const int col = 5 + i;
    // The momentum of subtree i moving with its joint alone at unit rate, in body i's frame.
    const Matrix3<T>& ji = data.composite_rotational[i];
    if (b.axis_index >= 0) {
      f->angular = ji.col(b.axis_index);
      if (b.axis_sign < 0.0) {
        for (int k = 0; k < 3; ++k) f->angular[k] *= -1.0;
      }
    } else {
      for (int r = 0; r < 3; ++r) {
        f->angular[r] = T(0.0);
        for (int k = 0; k < 3; ++k) add_scaled(f->angular[r], b.axis[k], ji(r, k));
      }
    }
    cross_const(b.axis, data.composite_first_moment[i], f->linear);
    axis_component(b, f->angular, mm(col, col));
    for (int j = i; j > 0;) {
      const Body& bj = model.body(j);
      force_to_parent(bj, data.joint_cos[j], data.joint_sin[j], *f, *parent);
      std::swap(f, parent);
      j = bj.parent;
      if (j > 0) axis_component(model.body(j), f->angular, mm(col, 5 + j));
    }
    for (int k = 0; k < 3; ++k) {
      mm(col, k) = f->linear[k];
      mm(col, 3 + k) = f->angular[k];
    }
  }
  // Joints on different branches do not couple.
  for (int i = 1; i < model.num_bodies(); ++i) {
    for (int k = 1; k < i; ++k) {
      bool ancestor = false;
      for (int j = model.body(i).parent; j > 0; j = model.body(j).parent) ancestor |= j == k;
      if (!ancestor) mm(5 + i, 5 + k) = T(0.0);
    }
  }
  if (mirror) {
    for (Index r = 0; r < mm.rows(); ++r) {
      for (Index col = 0; col < r; ++col) mm(col, r) = mm(r, col);
    }
  }
}

}  // namespace detail

// data.mass_matrix = M(q); q of size nq (only the joint angles matter).
template <class T>
const MatrixX<T>& crba(const Model& model, Data<T>& data, const ConstVectorRef<T>& q) {
  detail::check_size("q", model.nq(), q.size());
  detail::compute_joint_trig(model, data, q.tail(model.num_joints()), true);
  detail::composite_inertias(model, data);
  detail::mass_matrix_from_composites(model, data, true);
  return data.mass_matrix;
}

}  // namespace dcol::multibody
