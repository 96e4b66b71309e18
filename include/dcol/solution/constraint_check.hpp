// Path constraints between the nodes: every path constraint (and every finite state or control
// bound) evaluated densely along the interpolated trajectory, with its smallest margin and where
// it occurs. A margin is the distance to the nearer bound, negative when violated. A trajectory
// that satisfies its constraints only at the nodes shows up here (refinement acts on it).
#pragma once

#include <string>
#include <vector>

#include "dcol/ocp/problem.hpp"
#include "dcol/solution/solution.hpp"

namespace dcol::solution {

std::vector<ConstraintMargin> check_constraints(const ocp::Problem& problem,
                                                const Solution& solution,
                                                int samples_per_interval = 20);

}  // namespace dcol::solution
