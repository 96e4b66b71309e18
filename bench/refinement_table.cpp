// Refinement against uniform meshes: the points that grid refinement needs to bring the largest
// relative local error (Betts) below 1e-6, against the smallest uniform mesh (found by doubling,
// then bisection) that reaches the same error, with the total times. Problems: the hypersensitive
// problem (boundary layers at both ends) and the double integrator in minimum time (a bang-bang
// switch, here between nodes), separated Hermite-Simpson. On the bang-bang problem the ODE error
// alone misses the switch (a linear ramp is a consistent, suboptimal trajectory), so there the
// measure is the larger of it and the optimality estimate relative to 1 + |J|, for both.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>

#include "dcol/models/validation.hpp"
#include "dcol/refine/refinement.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using dcol::transcription::Mesh;
using dcol::transcription::Scheme;

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

struct Uniform {
  int intervals = 0;
  double error = 0.0;
  double seconds = 0.0;  // of all the solves of the search
  double objective = 0.0;
};

double max_error(const dcol::ocp::Problem& problem, const dcol::solution::Solution& s,
                 bool optimality) {
  double e = 0.0;
  for (const auto& p : dcol::refine::estimate_errors(problem, s)) {
    e = std::max(e, p.max_relative());
    if (!optimality) continue;
    for (const auto& i : p.intervals)
      e = std::max(e, i.optimality_bound / (1 + std::abs(s.objective)));
  }
  return e;
}

// The smallest uniform mesh with error <= tol, up to `cap` intervals.
Uniform smallest_uniform(const dcol::ocp::Problem& problem, double tol, int cap, bool optimality) {
  Uniform best;
  const auto t0 = Clock::now();
  dcol::SolveOptions o;
  o.verify_by_simulation = false;
  o.check_between_nodes = false;
  auto error_at = [&](int n, double* objective) {
    o.grid = {Scheme::kHermiteSimpsonSeparated, Mesh::uniform(n)};
    const auto s = dcol::solve(problem, o);
    if (objective) *objective = s.objective;
    return s.succeeded() ? max_error(problem, s, optimality) : 1e300;
  };
  int lo = 0, hi = 10;
  double objective = 0.0;
  while (hi <= cap && error_at(hi, &objective) > tol) {
    lo = hi;
    hi *= 2;
  }
  if (hi > cap) {
    best.intervals = -cap;
    best.seconds = since(t0);
    return best;
  }
  while (hi - lo > std::max(1, hi / 50)) {
    const int mid = (lo + hi) / 2;
    double obj = 0.0;
    if (error_at(mid, &obj) <= tol) {
      hi = mid;
      objective = obj;
    } else {
      lo = mid;
    }
  }
  best.intervals = hi;
  best.error = error_at(hi, &best.objective);
  best.seconds = since(t0);
  return best;
}

}  // namespace

int main() {
  const double tol = 1e-6;
  struct Row {
    const char* name;
    std::function<dcol::ocp::Problem()> make;
    int start;
    int cap;
    bool optimality;
  };
  const Row rows[] = {
      {"hypersensitive (tf = 10000)", [] { return dcol::models::hypersensitive(10000.0); }, 20,
       40000, false},
      {"double integrator, minimum time", dcol::models::double_integrator_min_time, 15, 5000, true},
  };
  std::printf(
      "| problem | refined points | rounds | max error | refine s | uniform points | "
      "uniform error | uniform s (search) | ratio |\n|---|---|---|---|---|---|---|---|---|\n");
  for (const Row& row : rows) {
    const auto problem = row.make();
    dcol::SolveOptions o;
    o.grid = {Scheme::kHermiteSimpsonSeparated, Mesh::uniform(row.start)};
    dcol::refine::RefinementOptions r;
    r.tolerance = tol;
    r.max_rounds = 20;
    if (row.optimality) r.optimality_tolerance = tol;
    const auto t0 = Clock::now();
    const auto res = dcol::refine::solve_with_refinement(problem, o, r);
    const double refine_seconds = since(t0);
    const Uniform u = smallest_uniform(problem, tol, row.cap, row.optimality);
    const int refined = res.solution.phases[0].intervals() + 1;
    std::printf("| %s | %d | %zu | %.1e | %.2f | %s%d | %.1e | %.2f | %.2f |\n", row.name, refined,
                res.history.size(),
                std::max(res.history.back().max_error,
                         row.optimality ? res.history.back().max_optimality : 0.0),
                refine_seconds, u.intervals < 0 ? "> " : "", std::abs(u.intervals) + 1, u.error,
                u.seconds,
                u.intervals > 0 ? static_cast<double>(refined) / (u.intervals + 1) : 0.0);
    std::fflush(stdout);
  }
  return 0;
}
