// Attitude by x-y-z Tait-Bryan angles phi = (phi1, phi2, phi3): R_IB = Rx(phi1) Ry(phi2) Rz(phi3)
// maps body coordinates to inertial ones, and the body angular velocity (in body coordinates) is
// omega_B = E(phi) phi_dot with
//   E = [ c2 c3   s3  0 ]
//       [ -c2 s3  c3  0 ]      (ck = cos phik, sk = sin phik),
//       [ s2      0   1 ]
// det E = c2: the angles are singular at phi2 = +-pi/2 (gimbal lock). E does not depend on phi1.
#pragma once

#include <cmath>

#include "dcol/multibody/kernels.hpp"
#include "dcol/multibody/spatial/rotation.hpp"

namespace dcol::multibody {

template <class T>
class TaitBryanXyz {
 public:
  explicit TaitBryanXyz(const Vector3<T>& phi) : phi1_(phi[0]) {
    using std::cos;
    using std::sin;
    c2_ = cos(phi[1]);
    s2_ = sin(phi[1]);
    c3_ = cos(phi[2]);
    s3_ = sin(phi[2]);
  }

  Matrix3<T> rotation() const {
    Matrix3<T> ry = Matrix3<T>::Identity(), rz = Matrix3<T>::Identity();
    ry(0, 0) = c2_;
    ry(0, 2) = s2_;
    ry(2, 0) = -s2_;
    ry(2, 2) = c2_;
    rz(0, 0) = c3_;
    rz(0, 1) = -s3_;
    rz(1, 0) = s3_;
    rz(1, 1) = c3_;
    return rot_x(phi1_) * ry * rz;
  }

  // E(phi): omega_B = E phi_dot.
  Matrix3<T> rate_matrix() const {
    Matrix3<T> e;
    e << c2_ * c3_, s3_, T(0.0), -c2_ * s3_, c3_, T(0.0), s2_, T(0.0), T(1.0);
    return e;
  }

  Vector3<T> angular_velocity(const Vector3<T>& dphi) const {
    using detail::add_mul;
    using detail::mul_to;
    using detail::sub_mul;
    T w;
    mul_to(w, c2_, dphi[0]);
    Vector3<T> out;
    mul_to(out[0], c3_, w);
    add_mul(out[0], s3_, dphi[1]);
    mul_to(out[1], c3_, dphi[1]);
    sub_mul(out[1], s3_, w);
    mul_to(out[2], s2_, dphi[0]);
    out[2] += dphi[2];
    return out;
  }

  // (dE/dt) phi_dot, given omega = E phi_dot: the part of the body angular acceleration that the
  // angle rates cause without angle accelerations.
  Vector3<T> angular_acceleration_bias(const Vector3<T>& dphi, const Vector3<T>& omega) const {
    using detail::mul_to;
    using detail::sub_mul;
    T p, sp;
    mul_to(p, dphi[0], dphi[1]);
    mul_to(sp, s2_, p);
    Vector3<T> out;
    mul_to(out[0], dphi[2], omega[1]);
    sub_mul(out[0], c3_, sp);
    mul_to(out[1], s3_, sp);
    sub_mul(out[1], dphi[2], omega[0]);
    mul_to(out[2], c2_, p);
    return out;
  }

  // E^-1 y.
  Vector3<T> solve(const Vector3<T>& y) const {
    using detail::add_mul;
    using detail::mul_to;
    using detail::sub_mul;
    Vector3<T> out;
    T a;
    mul_to(a, c3_, y[0]);
    sub_mul(a, s3_, y[1]);
    const T inv = 1.0 / c2_;
    mul_to(out[0], a, inv);
    mul_to(out[1], s3_, y[0]);
    add_mul(out[1], c3_, y[1]);
    out[2] = y[2];
    sub_mul(out[2], s2_, out[0]);
    return out;
  }

  // phi_ddot from the body angular acceleration domega and omega = E phi_dot.
  Vector3<T> angle_acceleration(const Vector3<T>& dphi, const Vector3<T>& omega,
                                const Vector3<T>& domega) const {
    Vector3<T> y = angular_acceleration_bias(dphi, omega);
    for (int k = 0; k < 3; ++k) {
      y[k] *= -1.0;
      y[k] += domega[k];
    }
    return solve(y);
  }

 private:
  T phi1_;
  T c2_, s2_, c3_, s3_;
};

}  // namespace dcol::multibody
