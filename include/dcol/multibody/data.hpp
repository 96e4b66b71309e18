// Scratch space of the multibody algorithms for one Model and one scalar type T.
//
// A Data<T> is sized for a model once, at construction (the only allocation); the algorithms then
// overwrite its members and allocate nothing. Results are read from the members each algorithm
// names (mass_matrix, nonlinear_effects, ddq, ...). A Data fits any model with the same number of
// bodies; it is not shared between threads. thread_data<T>(model) hands out one per thread and
// scalar type, for callers whose signature cannot carry one (the optimal-control dynamics).
#pragma once

#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

#include "dcol/core/error.hpp"
#include "dcol/core/types.hpp"
#include "dcol/multibody/model.hpp"
#include "dcol/multibody/spatial/force.hpp"
#include "dcol/multibody/spatial/motion.hpp"
#include "dcol/multibody/spatial/se3.hpp"

namespace dcol::multibody {

template <class T>
struct Data {
  explicit Data(const Model& model)
      : num_bodies(model.num_bodies()),
        nv(model.nv()),
        joint_cos(num_bodies, T(1.0)),
        joint_sin(num_bodies, T(0.0)),
        joint_cos2(num_bodies, T(1.0)),
        joint_sin2(num_bodies, T(0.0)),
        placement(num_bodies),
        velocity(num_bodies),
        acceleration(num_bodies),
        force(num_bodies),
        composite_first_moment(num_bodies, Vector3<T>::Zero()),
        composite_rotational(num_bodies, Matrix3<T>::Zero()),
        mass_matrix(MatrixX<T>::Zero(nv, nv)),
        nonlinear_effects(VectorX<T>::Zero(nv)),
        tau(VectorX<T>::Zero(nv)),
        ddq(VectorX<T>::Zero(nv)),
        point_jacobian(Eigen::Matrix<T, 3, Eigen::Dynamic>::Zero(3, nv)),
        full_q(VectorX<T>::Zero(nv)),
        full_v(VectorX<T>::Zero(nv)),
        factor(MatrixX<T>::Zero(nv, nv)),
        factor_inverse_diagonal(VectorX<T>::Zero(nv)),
        reduced_mass_matrix(MatrixX<T>::Zero(nv - 3, nv - 3)),
        reduced_bias(VectorX<T>::Zero(nv - 3)),
        reduced_acceleration(VectorX<T>::Zero(nv - 3)),
        reduced_rhs(VectorX<T>::Zero(nv - 3)) {}

  bool fits(const Model& model) const { return num_bodies == model.num_bodies(); }

  int num_bodies;
  int nv;

  // Per body i >= 1: cos and sin of the joint angle (signed as in joint.hpp) and of twice it.
  std::vector<T> joint_cos, joint_sin, joint_cos2, joint_sin2;

  // Placement of every body in the inertial frame, X_I,i (forward_kinematics).
  std::vector<SE3<T>> placement;
  // Spatial velocity, acceleration and the net (or joint) force of every body, in its own frame.
  std::vector<Motion<T>> velocity;
  std::vector<Motion<T>> acceleration;
  std::vector<Force<T>> force;

  // Composite rigid body of each subtree in the body's frame: first moment of mass and
  // rotational inertia about the body's origin (its mass is the model's subtree_mass).
  std::vector<Vector3<T>> composite_first_moment;
  std::vector<Matrix3<T>> composite_rotational;
  Force<T> column[2];  // scratch of crba

  MatrixX<T> mass_matrix;        // crba: nv x nv in the velocity coordinates v (the
                                 // free-floating functions fill only its lower triangle)
  VectorX<T> nonlinear_effects;  // nonlinear_effects: c(q, v)
  VectorX<T> tau;                // rnea: M a + c
  VectorX<T> ddq;                // forward_dynamics: dv/dt
  Eigen::Matrix<T, 3, Eigen::Dynamic> point_jacobian;  // point_jacobian: 3 x nv

  // Free-floating reduction (free_floating.hpp): the whole-system state that a reduced state
  // stands for, the factor of the reduced matrix, and the results, of size nv - 3.
  VectorX<T> full_q;
  VectorX<T> full_v;
  MatrixX<T> factor;
  VectorX<T> factor_inverse_diagonal;
  MatrixX<T> reduced_mass_matrix;
  VectorX<T> reduced_bias;
  VectorX<T> reduced_acceleration;
  VectorX<T> reduced_rhs;
};

// One Data<T> per thread and scalar type, rebuilt only when a model of another size comes. The
// reference stays valid until the next call on this thread for a model of another size.
template <class T>
Data<T>& thread_data(const Model& model) {
  thread_local std::unique_ptr<Data<T>> data;
  if (!data || !data->fits(model)) data = std::make_unique<Data<T>>(model);
  return *data;
}

// The vector arguments of the algorithms: any contiguous vector of T (a VectorX, a Map such as
// VecIn, or a segment of one) binds without a copy. T is deduced from the Data argument only.
template <class T>
using ConstVectorRef = Eigen::Ref<const VectorX<typename std::enable_if<true, T>::type>>;

namespace detail {
inline void check_size(const char* what, Index expected, Index got) {
  if (expected != got) {
    throw InputError(std::string("check size of ") + what + ": expected " +
                     std::to_string(expected) + ", got " + std::to_string(got));
  }
}
}  // namespace detail

}  // namespace dcol::multibody
