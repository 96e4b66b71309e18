// The state of n decoupled double integrators x_i'' = u_i, and one sample of a trajectory.
//
// Positions and velocities are two n-vectors (not the paper's interleaved (x, x', y, y')): axis i
// is (position[i], velocity[i]). Units are whatever the caller uses; time is in the same units as
// the acceleration bounds imply.
#pragma once

#include "dcol/core/types.hpp"

namespace dcol::seed {

struct State {
  VectorXd position;
  VectorXd velocity;
};

// A trajectory evaluated at one time: position, velocity and the control (acceleration) there.
struct Sample {
  VectorXd position;
  VectorXd velocity;
  VectorXd control;
};

}  // namespace dcol::seed
