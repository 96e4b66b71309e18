#include "dcol/continuation.hpp"

#include <chrono>
#include <cmath>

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

bool secant_applies(const solution::Solution& older, double older_value,
                    const solution::Solution& newer, double newer_value, double value) {
  const nlp::StartPoint& a = older.nlp;
  const nlp::StartPoint& b = newer.nlp;
  if (a.x.size() != b.x.size() ||
      a.constraint_multipliers.size() != b.constraint_multipliers.size() ||
      a.bound_lower_multipliers.size() != b.bound_lower_multipliers.size() ||
      a.bound_upper_multipliers.size() != b.bound_upper_multipliers.size() ||
      older.phases.size() != newer.phases.size()) {
    return false;
  }
  for (std::size_t ph = 0; ph < older.phases.size(); ++ph) {
    const solution::PhaseTrajectory &p = older.phases[ph], &q = newer.phases[ph];
    if (p.scheme != q.scheme || p.mesh != q.mesh) return false;
  }
  const double step = newer_value - older_value;
  return step != 0.0 && std::isfinite((value - newer_value) / step);
}

solution::Solution secant_prediction(const solution::Solution& older, double older_value,
                                     const solution::Solution& newer, double newer_value,
                                     double value) {
  if (!secant_applies(older, older_value, newer, newer_value, value)) return newer;
  const nlp::StartPoint& a = older.nlp;
  const nlp::StartPoint& b = newer.nlp;
  const double theta = (value - newer_value) / (newer_value - older_value);
  auto ahead = [theta](const VectorXd& from, const VectorXd& to) -> VectorXd {
    return to + theta * (to - from);
  };
  solution::Solution predicted = newer;
  nlp::StartPoint& p = predicted.nlp;
  p.x = ahead(a.x, b.x);
  p.constraint_multipliers = ahead(a.constraint_multipliers, b.constraint_multipliers);
  p.bound_lower_multipliers =
      ahead(a.bound_lower_multipliers, b.bound_lower_multipliers).cwiseMax(0.0);
  p.bound_upper_multipliers =
      ahead(a.bound_upper_multipliers, b.bound_upper_multipliers).cwiseMax(0.0);
  return predicted;
}

nlp::SolverOptions neighbour_solver_options(nlp::SolverOptions base) {
  base.ipopt.insert_or_assign("mu_init", 1e-8);
  for (const char* name : {"warm_start_bound_push", "warm_start_bound_frac",
                           "warm_start_slack_bound_push", "warm_start_slack_bound_frac"}) {
    base.ipopt.insert_or_assign(name, 1e-5);
  }
  return base;
}

}  // namespace dcol
