// Costate (adjoint) estimates from the NLP multipliers, and the Hamiltonian.
//
// The defects are in integrated form (x_k+1 - x_k - h (...)), so their multipliers nu estimate
// -lambda without a factor 1/h, on any mesh. Trapezoidal and compressed Hermite-Simpson: nu_k
// estimates -lambda at interval k's midpoint; a node's costate interpolates its two intervals
// linearly in time (extrapolates at the ends). Separated Hermite-Simpson: the node's stationarity
// gives lambda_k ~ -(nu^S_k + nu^I_k / 2) from the right and -(nu^S_k-1 - nu^I_k-1 / 2) from the
// left (S: Simpson, I: interpolation defects); interior nodes average the two, and the end
// nodes (one-sided, first order) are extrapolated quadratically from their three neighbours.
// Path-constraint multiplier densities are the NLP multipliers divided by the point's quadrature
// weight T w (separated Hermite-Simpson: Simpson weights; otherwise trapezoidal). Signs follow
// Ipopt: positive at an active upper bound, negative at an active lower bound.
// The Hamiltonian is H = L + lambda^T f; for an autonomous problem it is constant, and in Mayer
// minimum-time form it equals -1.
#pragma once

#include <vector>

#include "dcol/nlp/solver.hpp"
#include "dcol/solution/trajectory.hpp"
#include "dcol/transcription/transcription.hpp"

namespace dcol::solution {

// The quadrature weight of node k in normalised time: the one that turns multipliers of
// per-point constraints into densities (separated Hermite-Simpson: Simpson's; otherwise the
// trapezoidal rule's, since only nodes carry constraints).
double node_weight(const transcription::PhaseLayout& layout, int k);

// Fills costates, hamiltonian and path_multipliers of `phases` (as extracted from `point`).
void estimate_adjoints(const transcription::Transcription& nlp, const nlp::StartPoint& point,
                       const VectorXd& parameters, std::vector<PhaseTrajectory>& phases);

// max H - min H over the nodes, and the mean of H; both NaN when H is not finite at some nodes.
struct HamiltonianSummary {
  double mean = 0.0;
  double spread = 0.0;
  int points = 0;
  int not_finite = 0;  // nodes where H is NaN or infinite
};
HamiltonianSummary summarize_hamiltonian(const PhaseTrajectory& phase);

}  // namespace dcol::solution
