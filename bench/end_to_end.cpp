// End-to-end table: every validation problem at N = 50, 200 and 1000 intervals (separated
// Hermite-Simpson, exact Hessian, tolerance 1e-8): set-up time, solve wall time, iterations,
// the share of the wall time spent in evaluations, and the time per call of each evaluation kind.
// `--json` prints one JSON object per row instead of the table (for bench/peers/); `--mumps`
// solves the KKT systems with MUMPS instead of dcol's SparseLdlt.
#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "dcol/models/validation.hpp"
#include "dcol/solve.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Mean seconds per call of `f`, alternating two points so that nothing is served from cache.
double per_call(const std::function<void(const double*)>& f, const dcol::VectorXd& a,
                const dcol::VectorXd& b) {
  int calls = 0;
  const auto t0 = Clock::now();
  do {
    f(a.data());
    f(b.data());
    calls += 2;
  } while (since(t0) < 0.2);
  return since(t0) / calls;
}

}  // namespace

int main(int argc, char** argv) {
  bool json = false, mumps = false;
  for (int i = 1; i < argc; ++i) {
    json = json || std::strcmp(argv[i], "--json") == 0;
    mumps = mumps || std::strcmp(argv[i], "--mumps") == 0;
  }
  struct Problem {
    const char* name;
    std::function<dcol::ocp::Problem()> make;
  };
  const std::vector<Problem> problems = {
      {"brachistochrone", [] { return dcol::models::brachistochrone(); }},
      {"bryson_denham", [] { return dcol::models::bryson_denham(); }},
      {"double_integrator_min_time", dcol::models::double_integrator_min_time},
      {"double_integrator_min_energy", dcol::models::double_integrator_min_energy},
      {"two_phase_min_time", dcol::models::two_phase_min_time},
  };
  if (!json) {
    std::printf(
        "| problem | N | setup ms | solve ms | iter | objective | eval share | "
        "g µs/call | J µs/call | H µs/call |\n|---|---|---|---|---|---|---|---|---|---|\n");
  }
  for (const Problem& p : problems) {
    for (int n : {50, 200, 1000}) {
      const dcol::ocp::Problem problem = p.make();
      dcol::SolveOptions options;
      if (mumps) options.solver.linear_solver = dcol::nlp::LinearSolver::kMumps;
      options.grid = {dcol::transcription::Scheme::kHermiteSimpsonSeparated,
                      dcol::transcription::Mesh::uniform(n)};
      const auto t0 = Clock::now();
      dcol::transcription::Transcription nlp(problem, dcol::grids_for(problem, options));
      dcol::nlp::StartPoint start;
      start.x = nlp.initial_point();
      const double setup = since(t0);
      const dcol::nlp::SolveResult r = dcol::nlp::IpoptSolver(options.solver).solve(nlp, start);

      const dcol::VectorXd a = r.solution.x, b = a.array() + 1e-9;
      std::vector<double> g(nlp.num_constraints()), jac(nlp.jacobian_pattern().size()),
          hess(nlp.hessian_pattern().size());
      const dcol::VectorXd lambda = r.solution.constraint_multipliers;
      const double tg = per_call([&](const double* x) { nlp.constraints(x, g.data()); }, a, b);
      const double tj = per_call([&](const double* x) { nlp.jacobian(x, jac.data()); }, a, b);
      const double th =
          per_call([&](const double* x) { nlp.hessian(x, 1.0, lambda.data(), hess.data()); }, a, b);
      const double total = setup + r.wall_seconds;
      if (json) {
        std::printf(
            "{\"problem\": \"%s\", \"N\": %d, \"status\": \"%s\", \"objective\": %.12g, "
            "\"iterations\": %d, \"setup_s\": %.6g, \"solve_s\": %.6g, \"eval_s\": %.6g}\n",
            p.name, n, dcol::nlp::to_string(r.status), r.objective, r.iterations, setup,
            r.wall_seconds, r.evaluation_seconds);
      } else {
        std::printf(
            "| %s | %d | %.2f | %.1f | %d | %.9g | %.0f %% (setup %.1f %%) | %.1f | %.1f | "
            "%.1f |\n",
            p.name, n, 1e3 * setup, 1e3 * r.wall_seconds, r.iterations, r.objective,
            100.0 * r.evaluation_seconds / total, 100.0 * setup / total, 1e6 * tg, 1e6 * tj,
            1e6 * th);
      }
      std::fflush(stdout);
    }
  }
  return 0;
}
