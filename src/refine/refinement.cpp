#include "dcol/refine/refinement.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "dcol/solution/constraint_check.hpp"
#include "dcol/solution/simulation.hpp"

namespace dcol::refine {

using transcription::Mesh;
using transcription::Scheme;

namespace {

double error_of(const IntervalEstimate& e, Criterion c) {
  return c == Criterion::kRelativeError ? e.relative : e.defect;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void finish(const ocp::Problem& problem, const SolveOptions& options, solution::Solution& s) {
  if (options.verify_by_simulation) solution::verify_by_simulation(problem, s);
  if (options.check_between_nodes) s.margins = solution::check_constraints(problem, s);
}

}  // namespace

Mesh refine_mesh(const Mesh& mesh, const PhaseEstimates& estimates, Scheme scheme,
                 const RefinementOptions& options, const MeshHistory& history, MeshHistory& next,
                 double objective_scale) {
  const int n = mesh.intervals();
  const double q = transcription::scheme_order(scheme) + 1.0;
  std::vector<int> insert(n, 0);
  for (int k = 0; k < n; ++k) {
    const IntervalEstimate& e = estimates.intervals[k];
    const double err = error_of(e, options.criterion);
    const bool too_large = err > options.tolerance;
    const bool violated = e.violation > options.violation_tolerance;
    const double optimality_limit = options.optimality_tolerance * objective_scale;
    const bool suboptimal = e.optimality_bound > optimality_limit;
    if (!too_large && !violated && !suboptimal) continue;
    // Order reduction observed since the parent was split.
    double r = 0.0;
    if (static_cast<int>(history.parent.size()) == n && history.parent[k] >= 0 &&
        history.inserted[k] > 0 && err > 0.0) {
      const double observed =
          std::log(history.parent_error[k] / err) / std::log(1.0 + history.inserted[k]);
      r = std::clamp(q - observed, 0.0, q - 1.0);
    }
    int add = 1;
    if (too_large) {
      const double ratio = err / (options.safety * options.tolerance);
      add = static_cast<int>(std::ceil(std::pow(ratio, 1.0 / (q - r)))) - 1;
    }
    if (suboptimal) {
      const double ratio = e.optimality_bound / (options.safety * optimality_limit);
      add = std::max(add, static_cast<int>(std::ceil(std::pow(ratio, 1.0 / (q - r)))) - 1);
    }
    insert[k] = std::clamp(add, 1, options.max_insert);
  }
  std::vector<double> nodes{0.0};
  next = MeshHistory{};
  for (int k = 0; k < n; ++k) {
    const int pieces = 1 + insert[k];
    for (int j = 1; j <= pieces; ++j) {
      nodes.push_back(j == pieces ? mesh.node(k + 1) : mesh.node(k) + mesh.width(k) * j / pieces);
      next.parent.push_back(k);
      next.inserted.push_back(insert[k]);
      next.parent_error.push_back(error_of(estimates.intervals[k], options.criterion));
    }
  }
  nodes.back() = 1.0;
  return Mesh(Eigen::Map<VectorXd>(nodes.data(), static_cast<Index>(nodes.size())));
}

RefinementResult solve_with_refinement(const ocp::Problem& problem, const SolveOptions& options,
                                       const RefinementOptions& refinement) {
  return solve_with_refinement(problem, options, refinement, solution::Solution{});
}

RefinementResult solve_with_refinement(const ocp::Problem& problem, const SolveOptions& options,
                                       const RefinementOptions& refinement,
                                       const solution::Solution& start) {
  if (!(refinement.tolerance > 0) || refinement.max_rounds < 1 || refinement.max_insert < 1 ||
      !(refinement.safety > 0 && refinement.safety <= 1)) {
    throw InputError(
        "refinement: tolerance must be positive, rounds and insertions at least 1, "
        "safety in (0, 1]");
  }
  RefinementResult result;
  std::vector<transcription::PhaseGrid> grids = grids_for(problem, options);
  if (!start.phases.empty()) {
    for (std::size_t ph = 0; ph < grids.size() && ph < start.phases.size(); ++ph) {
      grids[ph].mesh = start.phases[ph].mesh;
    }
  }
  const std::vector<Scheme> target = [&] {
    std::vector<Scheme> s;
    for (const auto& g : grids) s.push_back(g.scheme);
    return s;
  }();
  std::vector<MeshHistory> histories(grids.size());
  solution::Solution previous = start;
  for (int round = 0; round < refinement.max_rounds; ++round) {
    SolveOptions o = options;
    o.grids = grids;
    o.verify_by_simulation = false;  // once, for the final solution
    // Later rounds continue the same problem: its multipliers always carry over.
    if (round > 0) o.warm_start_multipliers = true;
    o.check_between_nodes = false;
    for (std::size_t ph = 0; ph < grids.size(); ++ph) {
      o.grids[ph].scheme =
          refinement.trapezoidal_first && round == 0 ? Scheme::kTrapezoidal : target[ph];
    }
    const auto t0 = std::chrono::steady_clock::now();
    solution::Solution s =
        previous.phases.empty() ? solve(problem, o) : solve(problem, o, previous);
    RefinementRound r;
    r.round = round;
    r.scheme = o.grids.front().scheme;
    r.iterations = s.iterations;
    r.status = s.status;
    r.start = s.start;
    r.start_note = s.start_note;
    r.seconds = seconds_since(t0);
    for (const auto& g : o.grids) r.intervals += g.mesh.intervals();
    if (!s.succeeded()) {
      result.history.push_back(r);
      if (refinement.on_round) refinement.on_round(r);
      result.solution = std::move(s);
      result.stop_reason =
          "round " + std::to_string(round) + " did not converge: " + result.solution.message;
      return result;
    }
    result.estimates = estimate_errors(problem, s);
    const double objective_scale = 1.0 + std::abs(s.objective);
    for (const auto& e : result.estimates) {
      r.max_error =
          std::max(r.max_error, refinement.criterion == Criterion::kRelativeError ? e.max_relative()
                                                                                  : e.max_defect());
      r.max_violation = std::max(r.max_violation, e.max_violation());
      for (const auto& i : e.intervals) {
        r.max_optimality = std::max(r.max_optimality, i.optimality_bound / objective_scale);
      }
    }
    result.history.push_back(r);
    if (refinement.on_round) refinement.on_round(r);
    result.solution = s;
    const bool scheme_pending = refinement.trapezoidal_first && round == 0 &&
                                std::any_of(target.begin(), target.end(),
                                            [](Scheme sc) { return sc != Scheme::kTrapezoidal; });
    if (!scheme_pending && r.max_error <= refinement.tolerance &&
        r.max_violation <= refinement.violation_tolerance &&
        r.max_optimality <= refinement.optimality_tolerance) {
      result.converged = true;
      result.stop_reason = "tolerance met";
      finish(problem, options, result.solution);
      return result;
    }
    if (round + 1 == refinement.max_rounds) break;
    // New meshes; the scheme change of coarse-to-fine keeps the mesh for the first
    // Hermite-Simpson solve when the trapezoidal errors are what refinement would act on.
    bool over_budget = false;
    std::vector<transcription::PhaseGrid> next = grids;
    for (std::size_t ph = 0; ph < grids.size(); ++ph) {
      if (scheme_pending) continue;
      MeshHistory h;
      next[ph].mesh = refine_mesh(grids[ph].mesh, result.estimates[ph], target[ph], refinement,
                                  histories[ph], h, objective_scale);
      if (next[ph].mesh.intervals() > refinement.max_intervals) over_budget = true;
      histories[ph] = std::move(h);
    }
    if (over_budget) {
      result.stop_reason = "point budget";
      finish(problem, options, result.solution);
      return result;
    }
    grids = std::move(next);
    previous = std::move(s);
  }
  result.stop_reason = "round budget";
  finish(problem, options, result.solution);
  return result;
}

}  // namespace dcol::refine
