// Solves the minimum-energy double integrator through an installed dcol; exits 0 when the
// optimum 6 is reached.
#include <cmath>
#include <cstdio>

#include "dcol/models/validation.hpp"
#include "dcol/solve.hpp"

int main() {
  dcol::SolveOptions options;
  options.grid = {dcol::transcription::Scheme::kHermiteSimpsonSeparated,
                  dcol::transcription::Mesh::uniform(10)};
  const auto s = dcol::solve(dcol::models::double_integrator_min_energy(), options);
  std::printf("downstream: %s, J = %.12f\n", s.message.c_str(), s.objective);
  return s.succeeded() && std::abs(s.objective - 6.0) < 1e-8 ? 0 : 1;
}
