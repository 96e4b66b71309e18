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

}  // namespace dcol
