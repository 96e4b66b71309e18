// Continuation: a sequence of solves, each started from the one before (primal values and, where
// the problem's structure allows, multipliers mapped through their densities). Typical uses:
// minimum energy at a long final time stepped down to the required one, then minimum time; a
// blended objective moved from one cost to another; a neighbour-to-neighbour sweep along a
// family of boundary values. Every stage is a complete problem with its own options, optionally
// with grid refinement. The sequence stops at the first stage that fails, and says which.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "dcol/ocp/problem.hpp"
#include "dcol/refine/refinement.hpp"
#include "dcol/solve.hpp"

namespace dcol {

struct ContinuationStage {
  std::string name;
  ocp::Problem problem;
  SolveOptions options;
  std::optional<refine::RefinementOptions> refinement;
  // Use the previous stage's multipliers (off for stages whose costates differ in kind, e.g. a
  // change of objective, where stale multipliers mislead more than they help).
  bool warm_start_multipliers = true;
};

struct StageResult {
  std::string name;
  solution::Solution solution;
  std::vector<refine::RefinementRound> refinement;  // empty without refinement
  std::string refinement_stop;
  double seconds = 0.0;
  // How the stage's (first) solve started: its solution's record, or its first round's.
  solution::StartKind start() const {
    return refinement.empty() ? solution.start : refinement.front().start;
  }
  const std::string& start_note() const {
    return refinement.empty() ? solution.start_note : refinement.front().start_note;
  }
};

struct ContinuationResult {
  std::vector<StageResult> stages;
  bool succeeded = false;
  std::string message;
  const solution::Solution& final_solution() const { return stages.back().solution; }
  int total_iterations() const;
  double total_seconds() const;
};

// `start`, when given, seeds the first stage. Throws InputError for an empty sequence.
ContinuationResult solve_continuation(const std::vector<ContinuationStage>& stages,
                                      const solution::Solution* start = nullptr);

// Along a family of problems indexed by one value, the start for the member at `value` predicted
// from the two members solved before it (a secant, first-order predictor): their NLP points
// (values and multipliers) extrapolated linearly in the value,
//   z = z_newer + theta (z_newer - z_older),  theta = (value - newer_value) / (newer_value -
//   older_value),
// with the bound multipliers kept >= 0 (values outside their bounds are pushed in by the solver).
// Only the NLP point moves: a start on the same layout uses it, one on another mesh maps the
// newer member's trajectories. Returns `newer` unchanged when the two layouts differ or the
// values do not define a secant (equal, or not finite).
solution::Solution secant_prediction(const solution::Solution& older, double older_value,
                                     const solution::Solution& newer, double newer_value,
                                     double value);
// Whether secant_prediction moves anything: the two solutions share one NLP layout (sizes, phases'
// meshes and schemes) and the values define a secant.
bool secant_applies(const solution::Solution& older, double older_value,
                    const solution::Solution& newer, double newer_value, double value);

// Solver options for a start at a neighbouring member's solution on the same NLP (values and
// multipliers): a small initial barrier parameter (1e-8) and values kept 1e-5 inside their
// bounds. The default warm start (barrier 1e-6, values 1e-9 inside) suits starts mapped from
// another mesh; from a neighbour's exact optimum it spends its first iterations on steps cut
// short at bounds. These replace base's own values of the same options: those describe how the
// stage starts on its route (often a larger barrier, far from the optimum), not at a neighbour.
nlp::SolverOptions neighbour_solver_options(nlp::SolverOptions base = {});

}  // namespace dcol
