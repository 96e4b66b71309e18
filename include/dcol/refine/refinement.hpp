// Grid refinement: solve, estimate local errors, insert points where they exceed the tolerance,
// re-solve warm-started from the previous solution (primal values and multipliers), until every
// interval meets the tolerance or a budget of rounds or points runs out.
//
// Points per interval follow Betts: an interval with error e and local order q - r (q = p + 1 for
// a scheme of order p: 3 trapezoidal, 5 Hermite-Simpson; r the order reduction observed when the
// interval was last split, 0 <= r < q) is split into 1 + I pieces with
// I = ceil((e / (safety * tol))^(1 / (q - r))) - 1, 1 <= I <= max_insert.
// Intervals whose constraint violation between the nodes exceeds `violation_tolerance`, or whose
// optimality estimate exceeds `optimality_tolerance` (1 + |J|), are split too (by one point, or
// by the order formula applied to the optimality estimate). Coarse-to-fine across schemes: with
// `trapezoidal_first`, round 0 uses the trapezoidal scheme on the initial mesh, and the rounds
// after it the requested scheme.
#pragma once

#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "dcol/refine/error_estimates.hpp"
#include "dcol/solve.hpp"

namespace dcol::refine {

enum class Criterion {
  kRelativeError,  // Betts' relative local error
  kDefect,         // the paper's maximum ODE defect at the check points
};

struct RefinementRound;

struct RefinementOptions {
  double tolerance = 1e-6;
  Criterion criterion = Criterion::kRelativeError;
  double violation_tolerance = 1e-6;
  // Relative to 1 + |J|. Off by default: near bang-bang switches the estimate, a product of
  // multiplier densities and slacks between the nodes, need not fall as the mesh is refined.
  double optimality_tolerance = std::numeric_limits<double>::infinity();
  int max_rounds = 10;
  int max_intervals = 5000;  // per phase
  int max_insert = 5;        // per interval and round
  double safety = 0.1;
  bool trapezoidal_first = false;
  // Optional: called with each round's record as soon as it is complete (for progress reports).
  std::function<void(const RefinementRound&)> on_round;
};

struct RefinementRound {
  int round = 0;
  transcription::Scheme scheme = transcription::Scheme::kHermiteSimpsonSeparated;
  int intervals = 0;  // over all phases
  double max_error = 0.0;
  double max_violation = 0.0;
  double max_optimality = 0.0;  // the largest interval's optimality bound / (1 + |J|)
  int iterations = 0;
  double seconds = 0.0;  // set-up plus solve
  nlp::SolveStatus status = nlp::SolveStatus::kSolverError;
  solution::StartKind start = solution::StartKind::kGuess;  // how the round's solve started
  std::string start_note;                                   // Solution::start_note
};

struct RefinementResult {
  solution::Solution solution;            // the last round's
  std::vector<PhaseEstimates> estimates;  // of the last round's solution
  std::vector<RefinementRound> history;
  bool converged = false;
  std::string stop_reason;  // "tolerance met", "round budget", "point budget", or the failure
};

// `options.grid`/`grids` give the initial meshes and the scheme.
RefinementResult solve_with_refinement(const ocp::Problem& problem, const SolveOptions& options,
                                       const RefinementOptions& refinement);
// Continues from a solution (its meshes are the first round's).
RefinementResult solve_with_refinement(const ocp::Problem& problem, const SolveOptions& options,
                                       const RefinementOptions& refinement,
                                       const solution::Solution& start);

// One refinement step on one phase: the new mesh for the given estimates, or the same mesh when
// every interval meets the tolerance. `parent` and `inserted` carry, per interval, where it came
// from in the previous step and how many points were inserted there (for the order reduction).
struct MeshHistory {
  std::vector<int> parent;    // per interval: index in the previous mesh, -1 for the first
  std::vector<int> inserted;  // per interval: points inserted into its parent
  std::vector<double> parent_error;
};
transcription::Mesh refine_mesh(const transcription::Mesh& mesh, const PhaseEstimates& estimates,
                                transcription::Scheme scheme, const RefinementOptions& options,
                                const MeshHistory& history, MeshHistory& next,
                                double objective_scale = 1.0);

}  // namespace dcol::refine
