// Per-joint acceleration bounds of a manipulator, derived conservatively from its torque limits
// and mass matrix over the joint range (spec section 5), so that joint space can be seeded as
// decoupled double integrators |q_j''| <= a_j.
//
// Dynamics, gravity-free: tau = M(q) q'' + c(q, q'), where the velocity terms are
//   c_i = sum_jk Gamma_ijk(q) q_j' q_k',  Gamma_ijk = (dM_ij/dq_k + dM_ik/dq_j - dM_jk/dq_i) / 2
// (Christoffel symbols of M). They vanish at rest, not in mid-motion.
//
// The bound. For any accelerations with |q_j''| <= a_j, at any q,
//   |(M(q) q'')_i| <= sum_j |M_ij(q)| a_j.
// With a_j = s w_j, w_j = tau_max_j / max_q M_jj(q) (what joint j reaches alone against its largest
// own inertia) and the common factor
//   s = (1 - rho) min_i tau_max_i / max_q sum_j |M_ij(q)| w_j,
// every such acceleration keeps |(M q'')_i| <= (1 - rho) tau_max_i: the fraction rho of each limit
// (velocity_reserve) is left for the velocity terms. A common factor is needed: the tempting
// a_i = tau_max_i / max_q sum_j |M_ij(q)|, row by row, does not bound row i's torque when another
// joint's a_j is larger than a_i.
//
// The velocity terms depend on the motion, not only on the configuration: with speeds |q_j'| <=
// V_j, |c_i| <= sum_jk |Gamma_ijk(q)| V_j V_k. torque_bound() evaluates both parts for a given
// motion, and rest_to_rest.hpp uses it to check (and time-scale) its seeds; the reserve rho is the
// safety factor for paths that are not checked that way.
//
// Maxima over q are taken on a grid over the box (JointSampling) and multiplied by a margin, since
// the true maximum may lie between grid points; the Christoffel symbols come from central
// differences of the mass matrix. Both are sampling estimates, not interval bounds: the margin is
// what covers them (5 % by default, generous for the trigonometric entries of serial arms at 17
// points per joint).
#pragma once

#include <functional>

#include "dcol/core/types.hpp"

namespace dcol::seed {

// M(q), n x n, symmetric positive definite.
using MassMatrixFunction = std::function<MatrixXd(const VectorXd& q)>;

struct ManipulatorLimits {
  MassMatrixFunction mass_matrix;
  VectorXd joint_lower;   // finite
  VectorXd joint_upper;   // finite, >= joint_lower
  VectorXd torque_limit;  // |tau_i| <= torque_limit_i, > 0
};

struct JointSampling {
  int points_per_joint = 17;  // >= 2, fewer when the total would exceed max_points
  int max_points = 20000;
  double margin = 1.05;  // the grid maxima are multiplied by this, >= 1
};

struct JointBoundOptions {
  double velocity_reserve = 0.25;  // rho in [0, 1): fraction of each torque limit kept back
  JointSampling sampling;
};

struct JointAccelerationBounds {
  VectorXd acceleration;  // a_j
  double velocity_reserve = 0.0;
  // margin * max_q sum_j |M_ij(q)| a_j / tau_max_i per joint i: <= 1 - rho, equal at the binding
  // joint.
  VectorXd inertia_load;
  int grid_points = 0;
};

// Throws InputError on inconsistent sizes, infinite or empty joint ranges, limits that are not
// positive, a reserve outside [0, 1), or a mass matrix of the wrong size, not finite or with a
// diagonal that is not positive.
JointAccelerationBounds joint_acceleration_bounds(const ManipulatorLimits& limits,
                                                  const JointBoundOptions& options = {});

// The bound, per joint i, on |tau_i| over motions within the box [lower, upper] whose accelerations
// satisfy |q_j''| <= accel_j and speeds |q_j'| <= speed_j:
//   margin * max_q [ sum_j |M_ij(q)| accel_j + sum_jk |Gamma_ijk(q)| speed_j speed_k ].
// `velocity_part` (optional) receives the second sum alone (with the margin), per joint.
VectorXd torque_bound(const ManipulatorLimits& limits, const VectorXd& lower, const VectorXd& upper,
                      const VectorXd& accel, const VectorXd& speed,
                      const JointSampling& sampling = {}, VectorXd* velocity_part = nullptr);

}  // namespace dcol::seed
