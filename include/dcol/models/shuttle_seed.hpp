// A joint-space seed for the shuttle problems: the arm moves rest to rest along the straight
// line in joint space as a time-scaled bang-bang motion whose accelerations keep every torque
// within its bound (seed/rest_to_rest.hpp), under the free-floating inertia the arm feels, the
// Schur complement H*(q) = M_qq - M_qphi M_phiphi^-1 M_phiq of the reduced mass matrix (zero
// angular momentum). The shuttle's attitude follows from the zero-momentum condition,
// phi_dot = -M_phiphi^-1 M_phiq q_dot, integrated by the trapezoidal rule; the torques from the
// dynamics, u = (M [phi_ddot; q_ddot] - b)_q. The seed ignores the bay wall (its straight path
// goes through it) and does not restore the attitude: the solver mends both.
#pragma once

#include "dcol/models/shuttle_arm.hpp"
#include "dcol/ocp/phase.hpp"

namespace dcol::models {

struct ShuttleSeed {
  ocp::Guess guess;                // states (phi, q, phi_dot, q_dot) and torques at `samples` times
  double time = 0.0;               // the rest-to-rest motion time
  double peak_torque_ratio = 0.0;  // max |u_i| / torque bound along the seed
};

// With motion_time > 0 the motion is stretched to that duration: without gravity the dynamics
// scale exactly (time by k, rates by 1/k, torques by 1/k^2), so the seed stays consistent; this
// seeds fixed-time problems such as minimum energy at 100 s.
ShuttleSeed shuttle_rest_to_rest_seed(const ShuttleArm& arm, double q3_initial, int samples = 201,
                                      double motion_time = 0.0);

}  // namespace dcol::models
