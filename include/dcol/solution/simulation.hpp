// Verification by simulation: each phase is re-integrated from its collocated x(t0) with the
// solution's interpolated controls by an adaptive Dormand-Prince integrator (restarted at every
// mesh node, where the control interpolant may kink), and compared with the collocated state on
// a dense grid. A small deviation says the trajectory obeys the true dynamics between the nodes;
// an unstable system magnifies even tiny defects, so read the number with the dynamics in mind.
#pragma once

#include <string>

#include "dcol/ocp/problem.hpp"
#include "dcol/solution/solution.hpp"

namespace dcol::solution {

struct SimulationOptions {
  double relative_tolerance = 1e-10;
  double absolute_tolerance = 1e-10;
  int samples_per_interval = 4;
};

// Fills solution.simulation.
void verify_by_simulation(const ocp::Problem& problem, Solution& solution,
                          const SimulationOptions& options = {});

}  // namespace dcol::solution
