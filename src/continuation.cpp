#include "dcol/continuation.hpp"

#include <chrono>

#include "dcol/core/error.hpp"
#include "dcol/solution/simulation.hpp"

namespace dcol {

int ContinuationResult::total_iterations() const {
  int n = 0;
  for (const auto& s : stages) {
    if (s.refinement.empty()) {
      n += s.solution.iterations;
    } else {
      for (const auto& r : s.refinement) n += r.iterations;
    }
  }
  return n;
}

double ContinuationResult::total_seconds() const {
  double t = 0.0;
  for (const auto& s : stages) t += s.seconds;
  return t;
}

ContinuationResult solve_continuation(const std::vector<ContinuationStage>& stages,
                                      const solution::Solution* start) {
  if (stages.empty()) throw InputError("continuation: no stages");
  ContinuationResult result;
  result.stages.reserve(stages.size());  // `previous` points into it
  const solution::Solution* previous = start;
  for (std::size_t i = 0; i < stages.size(); ++i) {
    const ContinuationStage& stage = stages[i];
    SolveOptions options = stage.options;
    options.warm_start_multipliers = stage.warm_start_multipliers;
    const bool last = i + 1 == stages.size();
    options.verify_by_simulation = options.verify_by_simulation && last;
    options.check_between_nodes = options.check_between_nodes && last;
    const auto t0 = std::chrono::steady_clock::now();
    StageResult r;
    r.name = stage.name.empty() ? "stage " + std::to_string(i) : stage.name;
    if (stage.refinement) {
      refine::RefinementResult rr =
          previous
              ? refine::solve_with_refinement(stage.problem, options, *stage.refinement, *previous)
              : refine::solve_with_refinement(stage.problem, options, *stage.refinement);
      r.solution = std::move(rr.solution);
      r.refinement = std::move(rr.history);
      r.refinement_stop = rr.stop_reason;
      if (!last) r.solution.simulation = {};
    } else {
      r.solution =
          previous ? solve(stage.problem, options, *previous) : solve(stage.problem, options);
    }
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    result.stages.push_back(std::move(r));
    const solution::Solution& s = result.stages.back().solution;
    if (!s.succeeded()) {
      result.message = "stage '" + result.stages.back().name + "' failed: " + s.message;
      return result;
    }
    previous = &result.stages.back().solution;
  }
  result.succeeded = true;
  result.message = "all " + std::to_string(stages.size()) + " stages solved";
  return result;
}

}  // namespace dcol
