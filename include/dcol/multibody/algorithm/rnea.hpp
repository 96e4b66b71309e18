// Inverse dynamics of a floating-base tree by the recursive Newton-Euler algorithm, without
// gravity: tau = M(q) a + c(q, v) for the velocity v and its time derivative a (model.hpp's
// coordinates). tau's base part is the wrench (force, moment about the base origin, base axes)
// that would have to act on the base; its joint part the joint torques. c = nonlinear_effects
// holds the centrifugal and Coriolis terms.
#pragma once

#include "dcol/multibody/algorithm/kinematics.hpp"
#include "dcol/multibody/data.hpp"
#include "dcol/multibody/joint.hpp"
#include "dcol/multibody/model.hpp"

namespace dcol::multibody {

namespace detail {

// out = the net force on a rigid body with constant inertia, from its velocity and acceleration:
// m a_c at the centre of mass and I_c alpha + omega x I_c omega about it, moved to the origin.
template <class T>
void body_net_force(const Inertiad& inertia, const Motion<T>& v, const Motion<T>& a,
                    bool has_acceleration, Force<T>& out) {
  const Eigen::Vector3d& c = inertia.lever;
  const Vector3<T>& w = v.angular;
  Vector3<T> v_com = v.linear, iw;
  sub_cross_const(c, w, v_com);
  cross_to(w, v_com, out.linear);
  mul_const(inertia.rotational, w, iw);
  cross_to(w, iw, out.angular);
  if (has_acceleration) {
    out.linear += a.linear;
    sub_cross_const(c, a.angular, out.linear);
    add_mul_const(inertia.rotational, a.angular, out.angular);
  }
  for (int k = 0; k < 3; ++k) out.linear[k] *= inertia.mass;
  add_cross_const(c, out.linear, out.angular);
}

// Both passes of the recursion for base velocity v0, base acceleration a0 (nullptr: zero), joint
// rates dtheta and joint accelerations ddtheta (nullptr: zero); joint trig must be in data.
// Writes tau (size nv).
template <class T, class Rates, class Accelerations>
void newton_euler(const Model& model, Data<T>& data, const Motion<T>& v0, const Motion<T>* a0,
                  const Rates& dtheta, const Accelerations* ddtheta, VectorX<T>& tau) {
  const int nb = model.num_bodies();
  data.velocity[0] = v0;
  if (a0 != nullptr) data.acceleration[0] = *a0;
  body_net_force(model.body(0).inertia, v0, data.acceleration[0], a0 != nullptr, data.force[0]);
  for (int i = 1; i < nb; ++i) {
    const Body& b = model.body(i);
    const T &c = data.joint_cos[i], &s = data.joint_sin[i];
    const T& rate = dtheta[i - 1];
    Motion<T>& v = data.velocity[i];
    motion_to_child(b, c, s, data.velocity[b.parent], v);
    add_along_axis(b, rate, v.angular);
    Motion<T>& a = data.acceleration[i];
    if (b.parent != 0 || a0 != nullptr) {
      motion_to_child(b, c, s, data.acceleration[b.parent], a);
      cross_axis<true>(b, v, rate, a);
    } else {
      cross_axis<false>(b, v, rate, a);
    }
    if (ddtheta != nullptr) add_along_axis(b, T((*ddtheta)[i - 1]), a.angular);
    body_net_force(b.inertia, v, a, true, data.force[i]);
  }
  for (int i = nb - 1; i > 0; --i) {
    const Body& b = model.body(i);
    axis_component(b, data.force[i].angular, tau[5 + i]);
    add_force_to_parent(b, data.joint_cos[i], data.joint_sin[i], data.force[i],
                        data.force[b.parent]);
  }
  for (int k = 0; k < 3; ++k) {
    tau[k] = data.force[0].linear[k];
    tau[3 + k] = data.force[0].angular[k];
  }
}

}  // namespace detail

// data.tau = M(q) a + c(q, v); q of size nq, v and a of size nv.
template <class T>
const VectorX<T>& rnea(const Model& model, Data<T>& data, const ConstVectorRef<T>& q,
                       const ConstVectorRef<T>& v, const ConstVectorRef<T>& a) {
  detail::check_size("q", model.nq(), q.size());
  detail::check_size("v", model.nv(), v.size());
  detail::check_size("a", model.nv(), a.size());
  const int n = model.num_joints();
  detail::compute_joint_trig(model, data, q.tail(n), false);
  const Motion<T> v0(v.template head<3>(), v.template segment<3>(3));
  const Motion<T> a0(a.template head<3>(), a.template segment<3>(3));
  const auto ddtheta = a.tail(n);
  detail::newton_euler(model, data, v0, &a0, v.tail(n), &ddtheta, data.tau);
  return data.tau;
}

// data.nonlinear_effects = c(q, v) = rnea(q, v, 0).
template <class T>
const VectorX<T>& nonlinear_effects(const Model& model, Data<T>& data, const ConstVectorRef<T>& q,
                                    const ConstVectorRef<T>& v) {
  detail::check_size("q", model.nq(), q.size());
  detail::check_size("v", model.nv(), v.size());
  const int n = model.num_joints();
  detail::compute_joint_trig(model, data, q.tail(n), false);
  const Motion<T> v0(v.template head<3>(), v.template segment<3>(3));
  using Rates = decltype(v.tail(n));
  detail::newton_euler<T, Rates, Rates>(model, data, v0, nullptr, v.tail(n), nullptr,
                                        data.nonlinear_effects);
  return data.nonlinear_effects;
}

}  // namespace dcol::multibody
