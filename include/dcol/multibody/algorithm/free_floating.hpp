// The free-floating reduction: a floating-base tree with no external force and zero linear
// momentum, in the coordinates (phi, theta) alone.
//
// With no external force the linear momentum is conserved; when it is zero the system's centre
// of mass stays at the inertial origin, so the base position follows from the configuration,
// r = -R_IB(phi) c_B(theta) (c_B the centre of mass in base coordinates), and the base velocity
// from the zero-momentum condition. What remains obeys
//   M(phi, theta) [phi_ddot; theta_ddot] = b(phi, theta, phi_dot, theta_dot) + [0; u],
// phi the base attitude as x-y-z Tait-Bryan angles (spatial/tait_bryan.hpp), u the joint torques.
// M is the Hessian of the kinetic energy in (phi_dot, theta_dot) with the translation eliminated:
// M = J^T S J, J = diag(E(phi), 1), S = M_rr - M_rv M_vr / m the Schur complement of the
// translational block of crba's matrix (r: the base rotation and joints, v: the base translation),
// and b = J^T (beta - S Jdot x_dot) with beta the velocity terms of the full system projected the
// same way. M is symmetric positive definite while E is regular (phi2 != +-pi/2).
//
// free_floating_forward_dynamics never forms M: it solves S [omega_dot; theta_ddot] = beta + [0; u]
// by L D L^T and maps omega_dot to phi_ddot, the cheaper route for automatic differentiation.
#pragma once

#include "dcol/multibody/algorithm/crba.hpp"
#include "dcol/multibody/algorithm/rnea.hpp"
#include "dcol/multibody/data.hpp"
#include "dcol/multibody/ldlt.hpp"
#include "dcol/multibody/model.hpp"
#include "dcol/multibody/spatial/tait_bryan.hpp"

namespace dcol::multibody {

namespace detail {

inline void check_reduced_sizes(const Model& model, Index phi, Index theta, Index dphi,
                                Index dtheta) {
  check_size("phi", 3, phi);
  check_size("theta", model.num_joints(), theta);
  check_size("phi_dot", 3, dphi);
  check_size("theta_dot", model.num_joints(), dtheta);
}

// The lower triangle of the mass matrix (with the composite inertias) and the base velocity v_B
// that makes the linear momentum zero: m v_B - h x omega + sum_j f_j theta_dot_j = 0, with f_j
// the linear part of joint j's column.
template <class T>
void zero_momentum_base_velocity(const Model& model, Data<T>& data, const ConstVectorRef<T>& theta,
                                 const Vector3<T>& omega, const ConstVectorRef<T>& dtheta,
                                 Vector3<T>& v_base) {
  compute_joint_trig(model, data, theta, true);
  composite_inertias(model, data);
  mass_matrix_from_composites(model, data, false);
  const MatrixX<T>& mm = data.mass_matrix;
  Vector3<T> p;
  cross_to(omega, data.composite_first_moment[0], p);
  for (int j = 0; j < model.num_joints(); ++j) {
    for (int k = 0; k < 3; ++k) add_mul(p[k], mm(6 + j, k), dtheta[j]);
  }
  const double inv_m = 1.0 / model.total_mass();
  for (int k = 0; k < 3; ++k) scale_to(v_base[k], -inv_m, p[k]);
}

// Everything but the solve: data.mass_matrix (lower triangle), data.nonlinear_effects at the
// zero-momentum state, the Schur complement S in the lower triangle of data.factor (size
// nv - 3, ordered omega, theta) and beta in data.reduced_rhs.
template <class T>
void free_floating_terms(const Model& model, Data<T>& data, const Vector3<T>& omega,
                         const ConstVectorRef<T>& theta, const ConstVectorRef<T>& dtheta) {
  const int n = model.num_joints();
  const double inv_m = 1.0 / model.total_mass();
  Vector3<T> v_base;
  zero_momentum_base_velocity(model, data, theta, omega, dtheta, v_base);
  newton_euler(model, data, Motion<T>(v_base, omega), static_cast<const Motion<T>*>(nullptr),
               dtheta, static_cast<const ConstVectorRef<T>*>(nullptr), data.nonlinear_effects);

  const MatrixX<T>& mm = data.mass_matrix;
  const VectorX<T>& c = data.nonlinear_effects;
  const Vector3<T>& h = data.composite_first_moment[0];
  MatrixX<T>& s = data.factor;
  VectorX<T>& rhs = data.reduced_rhs;
  T hh, dot;
  dot_to(h, h, hh);
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b <= a; ++b) {
      T& out = s(a, b);
      mul_to(out, h[a], h[b]);
      if (a == b) out -= hh;
      out *= inv_m;
      out += mm(3 + a, 3 + b);
    }
  }
  const Vector3<T> c_lin = c.template head<3>();
  Vector3<T> cross, f, g;
  cross_to(h, c_lin, cross);
  for (int a = 0; a < 3; ++a) {
    scale_to(rhs[a], inv_m, cross[a]);
    rhs[a] -= c[3 + a];
  }
  for (int j = 0; j < n; ++j) {
    for (int k = 0; k < 3; ++k) f[k] = mm(6 + j, k);
    cross_to(h, f, cross);
    for (int a = 0; a < 3; ++a) {
      T& out = s(3 + j, a);
      out = mm(6 + j, 3 + a);
      add_scaled(out, -inv_m, cross[a]);
    }
    for (int k = 0; k <= j; ++k) {
      for (int l = 0; l < 3; ++l) g[l] = mm(6 + k, l);
      dot_to(f, g, dot);
      T& out = s(3 + j, 3 + k);
      out = mm(6 + j, 6 + k);
      add_scaled(out, -inv_m, dot);
    }
    dot_to(f, c_lin, dot);
    scale_to(rhs[3 + j], inv_m, dot);
    rhs[3 + j] -= c[6 + j];
  }
}

}  // namespace detail

// The whole-system state that a reduced state stands for: data.full_q = (r, phi, theta) with the
// centre of mass at the origin, data.full_v = (v_B, omega_B, theta_dot) with zero momentum.
template <class T>
void free_floating_state(const Model& model, Data<T>& data, const ConstVectorRef<T>& phi,
                         const ConstVectorRef<T>& theta, const ConstVectorRef<T>& dphi,
                         const ConstVectorRef<T>& dtheta) {
  detail::check_reduced_sizes(model, phi.size(), theta.size(), dphi.size(), dtheta.size());
  const TaitBryanXyz<T> attitude{Vector3<T>(phi)};
  const Vector3<T> omega = attitude.angular_velocity(Vector3<T>(dphi));
  Vector3<T> v_base;
  detail::zero_momentum_base_velocity(model, data, theta, omega, dtheta, v_base);
  const Vector3<T> com_in_base = data.composite_first_moment[0] * (1.0 / model.total_mass());
  const int n = model.num_joints();
  data.full_q.template head<3>() = -(attitude.rotation() * com_in_base);
  data.full_q.template segment<3>(3) = phi;
  data.full_q.tail(n) = theta;
  data.full_v.template head<3>() = v_base;
  data.full_v.template segment<3>(3) = omega;
  data.full_v.tail(n) = dtheta;
}

// data.reduced_mass_matrix = M(phi, theta) and data.reduced_bias = b(phi, theta, phi_dot,
// theta_dot), both of size 3 + num_joints.
template <class T>
void free_floating_dynamics_terms(const Model& model, Data<T>& data, const ConstVectorRef<T>& phi,
                                  const ConstVectorRef<T>& theta, const ConstVectorRef<T>& dphi,
                                  const ConstVectorRef<T>& dtheta) {
  detail::check_reduced_sizes(model, phi.size(), theta.size(), dphi.size(), dtheta.size());
  const TaitBryanXyz<T> attitude{Vector3<T>(phi)};
  const Vector3<T> dphi3 = dphi;
  const Vector3<T> omega = attitude.angular_velocity(dphi3);
  detail::free_floating_terms(model, data, omega, theta, dtheta);
  const Index r = model.nv() - 3;
  MatrixX<T>& mm = data.reduced_mass_matrix;
  for (Index i = 0; i < r; ++i) {
    for (Index j = 0; j <= i; ++j) mm(i, j) = mm(j, i) = data.factor(i, j);
  }
  // b = J^T (beta - S Jdot x_dot), Jdot x_dot = (Edot phi_dot, 0).
  const Vector3<T> bias = attitude.angular_acceleration_bias(dphi3, omega);
  VectorX<T>& b = data.reduced_bias;
  for (Index i = 0; i < r; ++i) {
    b[i] = data.reduced_rhs[i];
    for (int a = 0; a < 3; ++a) b[i] -= mm(i, a) * bias[a];
  }
  const Matrix3<T> e = attitude.rate_matrix();
  const Matrix3<T> et = e.transpose();
  b.template head<3>() = Vector3<T>(et * Vector3<T>(b.template head<3>()));
  const Matrix3<T> rotational = et * Matrix3<T>(mm.template topLeftCorner<3, 3>()) * e;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j <= i; ++j) mm(i, j) = mm(j, i) = rotational(i, j);
  }
  for (Index j = 3; j < r; ++j) {
    const Vector3<T> column = et * Vector3<T>(mm.template block<3, 1>(0, j));
    mm.template block<3, 1>(0, j) = column;
    mm.template block<1, 3>(j, 0) = column.transpose();
  }
}

// data.reduced_acceleration = (phi_ddot, theta_ddot) under joint torques u (size num_joints).
template <class T>
const VectorX<T>& free_floating_forward_dynamics(
    const Model& model, Data<T>& data, const ConstVectorRef<T>& phi, const ConstVectorRef<T>& theta,
    const ConstVectorRef<T>& dphi, const ConstVectorRef<T>& dtheta, const ConstVectorRef<T>& u) {
  detail::check_reduced_sizes(model, phi.size(), theta.size(), dphi.size(), dtheta.size());
  detail::check_size("u", model.num_joints(), u.size());
  const TaitBryanXyz<T> attitude{Vector3<T>(phi)};
  const Vector3<T> dphi3 = dphi;
  const Vector3<T> omega = attitude.angular_velocity(dphi3);
  detail::free_floating_terms(model, data, omega, theta, dtheta);
  const Index r = model.nv() - 3;
  VectorX<T>& rhs = data.reduced_rhs;
  rhs.tail(r - 3) += u;
  detail::ldlt_factor(data.factor, data.factor_inverse_diagonal, r);
  detail::ldlt_solve(data.factor, data.factor_inverse_diagonal, r, rhs);
  VectorX<T>& out = data.reduced_acceleration;
  out.template head<3>() =
      attitude.angle_acceleration(dphi3, omega, Vector3<T>(rhs.template head<3>()));
  out.tail(r - 3) = rhs.tail(r - 3);
  return out;
}

}  // namespace dcol::multibody
