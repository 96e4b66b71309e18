// A rest-to-rest joint-space seed for a manipulator: every joint a double integrator within its
// acceleration bound (joint_bounds.hpp), all joints arriving together at the slowest joint's
// bang-bang time, checked against the torque limits with the velocity terms included.
//
// Synchronisation (RestToRestOptions::synchronisation):
//  - kScaledBangBang: joint j accelerates at 4 |D_j| / T^2 <= a_j for T/2 and brakes for T/2
//    (D_j = goal_j - start_j); all joints move in proportion, along the straight line in joint
//    space, each monotonically.
//  - kFamilyMember: the member lambda of the unconstrained return family (return_family.hpp):
//    the slowest joint bang-bang at a, the others on a blend of their two-switch extremals. It may
//    overshoot the goal (and the joint range: within_joint_limits reports it).
//
// The check. Over the box the motion sweeps, with its largest accelerations and speeds, the bound
// B_i of torque_bound() on |tau_i| is compared with tau_max_i. Acceleration bounds with enough
// velocity reserve give B_i <= tau_max_i at once; otherwise (allow_time_scaling) the motion is
// slowed by the time scale sigma = sqrt(max_i B_i / tau_max_i) >= 1, which divides accelerations
// and the velocity terms alike by sigma^2 (gravity-free dynamics are homogeneous in time), so the
// slowed motion meets every limit. With speed_up, a motion whose bound leaves room is shortened the
// same way until the bound meets the limit (sigma < 1; the per-joint bounds are then exceeded, the
// torque limits are not). Once time scaling has acted, the motion no longer depends on the
// velocity reserve: the reserve matters where a joint-space path is not checked this way (the
// obstacle seeder in joint space, or allow_time_scaling = false). The check samples M and its
// difference quotients like joint_bounds.hpp, so it is as rigorous as that sampling and margin.
// The joint-space trajectory reports q, q' and q'' (as control).
#pragma once

#include <functional>

#include "dcol/seed/joint_bounds.hpp"
#include "dcol/seed/state.hpp"
#include "dcol/seed/trajectory.hpp"

namespace dcol::seed {

enum class JointSynchronisation { kScaledBangBang, kFamilyMember };

struct RestToRestOptions {
  JointSynchronisation synchronisation = JointSynchronisation::kScaledBangBang;
  double lambda = 0.5;             // kFamilyMember: the member
  bool allow_time_scaling = true;  // slow down a motion whose torque bound exceeds a limit
  bool speed_up = false;           // also shorten a motion whose bound leaves room
  JointSampling sampling;          // for the torque check
};

struct RestToRestSeed {
  Trajectory trajectory;  // joint space: position q, velocity q', control q''
  double time = 0.0;      // the motion time (after time scaling)
  Index slowest_joint = 0;
  double time_scale = 1.0;  // sigma: the motion time over the slowest joint's bang-bang time at a
  VectorXd acceleration;    // the bounds used: a / sigma^2
  VectorXd peak_speed;      // max |q_j'| per joint
  // The bound B_i / tau_max_i per joint of the motion returned (<= 1 with time scaling), and its
  // velocity-term part.
  VectorXd torque_ratio;
  VectorXd velocity_term_ratio;
  bool within_joint_limits = true;
  bool torque_limits_met() const {
    return torque_ratio.size() == 0 || torque_ratio.maxCoeff() <= 1.0;
  }
};

// Throws InputError on sizes that do not match the limits or a start or goal outside the joint
// range. A start equal to the goal gives an empty trajectory (time 0).
RestToRestSeed rest_to_rest_seed(const ManipulatorLimits& limits,
                                 const JointAccelerationBounds& bounds, const VectorXd& start,
                                 const VectorXd& goal, const RestToRestOptions& options = {});

// The velocity terms c(q, q') of the dynamics, when the caller has them (e.g. from RNEA).
using BiasFunction = std::function<VectorXd(const VectorXd& q, const VectorXd& dq)>;

// Joint torques tau = M(q) q'' (+ c(q, q') when `bias` is given) from a joint-space sample: a
// GuessMap::control_function that seeds a torque-controlled phase.
std::function<VectorXd(const Sample&)> joint_torques(MassMatrixFunction mass_matrix,
                                                     BiasFunction bias = {});

}  // namespace dcol::seed
