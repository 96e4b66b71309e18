// Solves every built-in validation problem with every scheme and prints the objective beside the
// analytic optimum. Exit code 0 when every solve converged.
#include <cmath>
#include <cstdio>
#include <functional>

#include "dcol/models/validation.hpp"
#include "dcol/solve.hpp"

int main() {
  using dcol::transcription::Scheme;
  struct Row {
    const char* name;
    std::function<dcol::ocp::Problem()> make;
    double optimum;
  };
  const Row rows[] = {
      {"double integrator, minimum time", dcol::models::double_integrator_min_time, 2.0},
      {"double integrator, minimum energy", dcol::models::double_integrator_min_energy, 6.0},
      {"Bryson-Denham, l = 1/9", [] { return dcol::models::bryson_denham(); }, 4.0},
      {"brachistochrone", [] { return dcol::models::brachistochrone(); },
       dcol::models::BrachistochroneOptimum{}.final_time()},
      {"two phases, free switch", dcol::models::two_phase_min_time, 2.0},
  };
  bool all_ok = true;
  std::printf("%-36s %-27s %14s %14s %10s %5s %9s\n", "problem", "scheme", "objective", "optimum",
              "error", "iter", "time [ms]");
  for (const Row& row : rows) {
    for (Scheme scheme : {Scheme::kTrapezoidal, Scheme::kHermiteSimpsonSeparated,
                          Scheme::kHermiteSimpsonCompressed}) {
      dcol::SolveOptions options;
      options.grid = {scheme, dcol::transcription::Mesh::uniform(40)};
      const auto s = dcol::solve(row.make(), options);
      all_ok = all_ok && s.succeeded();
      std::printf("%-36s %-27s %14.9f %14.9f %10.2e %5d %9.2f%s\n", row.name,
                  dcol::transcription::to_string(scheme), s.objective, row.optimum,
                  std::abs(s.objective - row.optimum), s.iterations,
                  1e3 * (s.setup_seconds + s.wall_seconds), s.succeeded() ? "" : "  NOT SOLVED");
    }
  }
  return all_ok ? 0 : 1;
}
