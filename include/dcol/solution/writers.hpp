// Writers of solutions: a CSV of a phase's trajectory sampled on given times (one column per
// state and control, named), and a JSON document of the whole solution (status, statistics,
// each phase's nodes, states, controls and midpoints, parameters, and the multiplier estimates
// when the solve has them) that read_json reads back, so that a saved result can start another
// solve, multipliers included.
#pragma once

#include <ostream>
#include <string>

#include "dcol/solution/solution.hpp"

namespace dcol::solution {

void write_csv(std::ostream& out, const PhaseTrajectory& phase, const VectorXd& times);
void write_json(std::ostream& out, const Solution& solution);
// Reads what write_json wrote; throws InputError naming the file and the field on malformed input
// (a non-finite value among the trajectories, parameters or multipliers included). Without
// `multipliers` the file's multipliers are not read: the solution starts a solve from its values.
Solution read_json(const std::string& path, bool multipliers = true);

}  // namespace dcol::solution
