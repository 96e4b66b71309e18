// Solving an optimal control problem: transcribe, start, run Ipopt, rebuild the trajectories.
//
//   dcol::SolveOptions options;
//   options.grid = {dcol::transcription::Scheme::kHermiteSimpsonSeparated,
//                   dcol::transcription::Mesh::uniform(50)};
//   dcol::solution::Solution s = dcol::solve(problem, options);
//
// A solve that does not converge returns its status; bad input throws InputError.
#pragma once

#include <vector>

#include "dcol/nlp/solver.hpp"
#include "dcol/ocp/problem.hpp"
#include "dcol/solution/solution.hpp"
#include "dcol/transcription/transcription.hpp"

namespace dcol {

struct SolveOptions {
  transcription::PhaseGrid grid;                // used for every phase unless `grids` is given
  std::vector<transcription::PhaseGrid> grids;  // one per phase
  nlp::SolverOptions solver;
  nlp::IterationCallback callback;
  // Starting from a previous solution on another mesh: carry its multipliers over too.
  bool warm_start_multipliers = true;
  // Re-integrate the dynamics with the solved controls and record the deviation (simulation.hpp).
  bool verify_by_simulation = true;
  // Evaluate path constraints and bounds densely between the nodes (constraint_check.hpp).
  bool check_between_nodes = true;
  // Threads that evaluate the points' derivatives (Transcription::set_threads; 0: one per core).
  int threads = 1;
};

// Solves from the problem's own guesses.
solution::Solution solve(const ocp::Problem& problem, const SolveOptions& options);
// Solves starting from a previous solution's trajectories interpolated onto the new meshes; when
// the previous solution has the same layout its multipliers warm-start the solver too.
solution::Solution solve(const ocp::Problem& problem, const SolveOptions& options,
                         const solution::Solution& start);

// The pieces, for callers that manage transcriptions themselves.
std::vector<transcription::PhaseGrid> grids_for(const ocp::Problem& problem,
                                                const SolveOptions& options);
// The NLP vector that samples `start`'s trajectories (and parameters) on `nlp`'s meshes.
VectorXd interpolate_start(const transcription::Transcription& nlp,
                           const solution::Solution& start);
// The NLP start (primal values and, when `start` has them, multipliers mapped through their
// densities in time) that continues `start` on `nlp`'s meshes. `note`, when given, receives why
// the multipliers could not be mapped (the start then has values only) or which of them start
// at 0 for want of data in `start`; it is cleared when all were mapped.
nlp::StartPoint warm_start(const transcription::Transcription& nlp, const solution::Solution& start,
                           std::string* note = nullptr);
solution::Solution extract_solution(const transcription::Transcription& nlp,
                                    const nlp::SolveResult& result);

}  // namespace dcol
