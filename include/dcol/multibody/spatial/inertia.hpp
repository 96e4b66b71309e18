// Spatial inertia of a rigid body in a frame F: its mass m, the position c of its centre of mass
// in F and its rotational inertia I_c about the centre of mass in F's axes (SI units: kg, m,
// kg m^2). Applied to a motion v = (v_O, omega) it gives the body's momentum at F's origin:
// linear m (v_O + omega x c), angular I_c omega + c x (linear).
//
// The helpers give the inertias of homogeneous solids about their centres (the textbook
// formulas); a cylinder's axis may point in any direction.
#pragma once

#include <string>

#include <Eigen/Core>

#include "dcol/core/error.hpp"
#include "dcol/multibody/spatial/force.hpp"
#include "dcol/multibody/spatial/motion.hpp"
#include "dcol/multibody/spatial/rotation.hpp"
#include "dcol/multibody/spatial/se3.hpp"

namespace dcol::multibody {

template <class T>
struct Inertia {
  T mass = T(0.0);
  Vector3<T> lever = Vector3<T>::Zero();       // centre of mass in F
  Matrix3<T> rotational = Matrix3<T>::Zero();  // about the centre of mass, F's axes

  Inertia() = default;
  Inertia(const T& m, const Vector3<T>& c, const Matrix3<T>& i_c)
      : mass(m), lever(c), rotational(i_c) {}

  static Inertia Zero() { return Inertia(); }

  // The same inertia in another scalar type.
  template <class S>
  Inertia<S> cast() const {
    return Inertia<S>(S(mass), lever.template cast<S>(), rotational.template cast<S>());
  }

  // First moment of mass m c about F's origin.
  Vector3<T> first_moment() const { return mass * lever; }

  // Rotational inertia about F's origin: I_c + m (|c|^2 1 - c c^T) (parallel axes).
  Matrix3<T> rotational_about_origin() const {
    return rotational +
           mass * (lever.squaredNorm() * Matrix3<T>::Identity() - lever * lever.transpose());
  }

  Force<T> operator*(const Motion<T>& v) const {
    const Vector3<T> lin = mass * (v.linear + cross(v.angular, lever));
    return Force<T>(lin, Vector3<T>(rotational * v.angular + cross(lever, lin)));
  }

  T kinetic_energy(const Motion<T>& v) const { return 0.5 * dot((*this) * v, v); }

  // The same body seen from frame A, for X = X_AF.
  Inertia transformed(const SE3<T>& x) const {
    return Inertia(mass, x.act(lever),
                   Matrix3<T>(x.rotation * rotational * x.rotation.transpose()));
  }

  // The 6 x 6 matrix with (I v).to_vector() = matrix() * v.to_vector().
  Eigen::Matrix<T, 6, 6> matrix() const {
    Eigen::Matrix<T, 6, 6> out;
    const Matrix3<T> c = skew(lever);
    out.template topLeftCorner<3, 3>() = mass * Matrix3<T>::Identity();
    out.template topRightCorner<3, 3>() = -mass * c;
    out.template bottomLeftCorner<3, 3>() = mass * c;
    out.template bottomRightCorner<3, 3>() = rotational - mass * c * c;
    return out;
  }

  // Two bodies rigidly joined, both given in F.
  Inertia& operator+=(const Inertia& b) {
    const T m = mass + b.mass;
    const Vector3<T> c = (mass * lever + b.mass * b.lever) / m;
    const Vector3<T> da = lever - c, db = b.lever - c;
    const Matrix3<T> one = Matrix3<T>::Identity();
    rotational += b.rotational + mass * (da.squaredNorm() * one - da * da.transpose()) +
                  b.mass * (db.squaredNorm() * one - db * db.transpose());
    mass = m;
    lever = c;
    return *this;
  }
};

template <class T>
Inertia<T> operator+(Inertia<T> a, const Inertia<T>& b) {
  return a += b;
}

using Inertiad = Inertia<double>;

namespace detail {
inline void require_positive(double value, const char* what, const char* where) {
  if (!(value > 0.0)) {
    throw InputError(std::string(where) + ": " + what + " must be positive, got " +
                     std::to_string(value));
  }
}
}  // namespace detail

// A homogeneous box with edge lengths size = (a, b, c) along F's axes, centred at `centre`:
// I_c = m/12 diag(b^2 + c^2, a^2 + c^2, a^2 + b^2).
inline Inertiad solid_cuboid_inertia(double mass, const Eigen::Vector3d& size,
                                     const Eigen::Vector3d& centre = Eigen::Vector3d::Zero()) {
  detail::require_positive(mass, "mass", "solid_cuboid_inertia");
  for (int i = 0; i < 3; ++i)
    detail::require_positive(size[i], "edge length", "solid_cuboid_inertia");
  const Eigen::Vector3d s = size.cwiseProduct(size);
  return Inertiad(
      mass, centre,
      (mass / 12.0 * Eigen::Vector3d(s[1] + s[2], s[0] + s[2], s[0] + s[1])).asDiagonal());
}

// A homogeneous cylinder of given radius and length whose axis has direction `axis` (normalized
// here): axial moment m r^2 / 2, transverse m (3 r^2 + l^2) / 12.
inline Inertiad solid_cylinder_inertia(double mass, double radius, double length,
                                       const Eigen::Vector3d& axis,
                                       const Eigen::Vector3d& centre = Eigen::Vector3d::Zero()) {
  detail::require_positive(mass, "mass", "solid_cylinder_inertia");
  detail::require_positive(radius, "radius", "solid_cylinder_inertia");
  detail::require_positive(length, "length", "solid_cylinder_inertia");
  detail::require_positive(axis.norm(), "axis length", "solid_cylinder_inertia");
  const Eigen::Vector3d a = axis.normalized();
  const double axial = 0.5 * mass * radius * radius;
  const double transverse = mass * (3.0 * radius * radius + length * length) / 12.0;
  const Eigen::Matrix3d aa = a * a.transpose();
  return Inertiad(mass, centre, axial * aa + transverse * (Eigen::Matrix3d::Identity() - aa));
}

// A homogeneous ball: I_c = 2/5 m r^2 1.
inline Inertiad solid_sphere_inertia(double mass, double radius,
                                     const Eigen::Vector3d& centre = Eigen::Vector3d::Zero()) {
  detail::require_positive(mass, "mass", "solid_sphere_inertia");
  detail::require_positive(radius, "radius", "solid_sphere_inertia");
  return Inertiad(mass, centre, 0.4 * mass * radius * radius * Eigen::Matrix3d::Identity());
}

}  // namespace dcol::multibody
