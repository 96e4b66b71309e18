// Costate estimates from the NLP multipliers against analytic costates, and the Hamiltonian's
// constancy (-1 in Mayer minimum-time form), per scheme, on uniform and non-uniform meshes.
#include <gtest/gtest.h>

#include <cmath>

#include "dcol/models/validation.hpp"
#include "dcol/solution/adjoints.hpp"
#include "dcol/solve.hpp"

namespace {

using dcol::VectorXd;
using dcol::transcription::Mesh;
using dcol::transcription::Scheme;

Mesh uneven(int n) {
  VectorXd nodes(n + 1);
  for (int k = 0; k <= n; ++k) {
    const double s = static_cast<double>(k) / n;
    nodes[k] = s + 0.15 * std::sin(2 * dcol::models::kPi * s) / (2 * dcol::models::kPi);
  }
  nodes[0] = 0.0;
  nodes[n] = 1.0;
  return Mesh(nodes);
}

dcol::solution::Solution run(const dcol::ocp::Problem& p, Scheme s, const Mesh& mesh) {
  dcol::SolveOptions o;
  o.grid = {s, mesh};
  o.solver.tolerance = 1e-10;
  auto sol = dcol::solve(p, o);
  EXPECT_TRUE(sol.succeeded()) << sol.message;
  EXPECT_EQ(sol.phases[0].costates.cols(), mesh.intervals() + 1);
  return sol;
}

// Max over nodes of |lambda - exact(t)|.
template <class Exact>
double costate_error(const dcol::solution::PhaseTrajectory& p, Exact exact) {
  double e = 0.0;
  const VectorXd t = p.node_times();
  for (int k = 0; k < t.size(); ++k)
    e = std::max(e, (p.costates.col(k) - exact(t[k])).cwiseAbs().maxCoeff());
  return e;
}

// The linear-quadratic problem: min 1/2 int u^2, x'' = u, rest to rest: lambda_x = -12,
// lambda_v = 12 t - 6, H = -18. Hermite-Simpson is exact here; trapezoidal is second order
// (measured 0.12 at h = 1/20).
TEST(Adjoints, LinearQuadraticCostatesAndHamiltonian) {
  for (Scheme s : {Scheme::kTrapezoidal, Scheme::kHermiteSimpsonSeparated,
                   Scheme::kHermiteSimpsonCompressed}) {
    for (bool non_uniform : {false, true}) {
      SCOPED_TRACE(std::string(dcol::transcription::to_string(s)) + (non_uniform ? " uneven" : ""));
      const Mesh mesh = non_uniform ? uneven(20) : Mesh::uniform(20);
      const auto sol = run(dcol::models::double_integrator_min_energy(), s, mesh);
      const auto& p = sol.phases[0];
      const double e =
          costate_error(p, [](double t) { return Eigen::Vector2d(-12.0, 12.0 * t - 6.0); });
      const bool trapezoidal = s == Scheme::kTrapezoidal;
      EXPECT_LT(e, trapezoidal ? 0.3 : 1e-6);
      const auto h = dcol::solution::summarize_hamiltonian(p);
      EXPECT_NEAR(h.mean, -18.0, trapezoidal ? 0.5 : 1e-6);
      EXPECT_LT(h.spread, trapezoidal ? 0.1 : 1e-6);
    }
  }
}

// Minimum time, Mayer form: lambda_x = -1, lambda_v = t - 1, H = -1. The switch lies on a node.
TEST(Adjoints, DoubleIntegratorMinimumTimeCostatesAndHamiltonian) {
  const auto sol = run(dcol::models::double_integrator_min_time(), Scheme::kHermiteSimpsonSeparated,
                       Mesh::uniform(20));
  const auto& p = sol.phases[0];
  EXPECT_LT(costate_error(p, [](double t) { return Eigen::Vector2d(-1.0, t - 1.0); }), 1e-6);
  // H = lambda_x v + lambda_v u = -1. At the switching node (t = 1, node 10) lambda_v = 0 and
  // the node's control is singular: the discrete solution takes u = 0 there and v(1) = 0.983
  // (so H = -0.983). Every other node: -1.
  for (int k = 0; k < p.hamiltonian.size(); ++k) {
    if (k == 10) continue;
    EXPECT_NEAR(p.hamiltonian[k], -1.0, 1e-6) << k;
  }
}

// The brachistochrone: lambda_x = -1 / (2 sqrt(g r)), lambda_y = 0, lambda_v = -cos(phi / 2) / g
// with phi = t sqrt(g / r); H = -1.
TEST(Adjoints, BrachistochroneCostatesAndHamiltonian) {
  const double r = 1.0 / dcol::models::kPi;
  auto exact = [&](double t) {
    const double phi = t / std::sqrt(r);
    return Eigen::Vector3d(-1.0 / (2.0 * std::sqrt(r)), 0.0, -std::cos(phi / 2));
  };
  for (Scheme s : {Scheme::kTrapezoidal, Scheme::kHermiteSimpsonSeparated,
                   Scheme::kHermiteSimpsonCompressed}) {
    for (bool non_uniform : {false, true}) {
      SCOPED_TRACE(std::string(dcol::transcription::to_string(s)) + (non_uniform ? " uneven" : ""));
      const Mesh mesh = non_uniform ? uneven(40) : Mesh::uniform(40);
      const auto sol = run(dcol::models::brachistochrone(), s, mesh);
      const auto& p = sol.phases[0];
      // Measured: trapezoidal 5e-3; Hermite-Simpson 2e-4 (the extrapolated end nodes).
      EXPECT_LT(costate_error(p, exact), s == Scheme::kTrapezoidal ? 1e-2 : 1e-3);
      const auto h = dcol::solution::summarize_hamiltonian(p);
      EXPECT_NEAR(h.mean, -1.0, 2e-3);
      EXPECT_LT(h.spread, 5e-3);
    }
  }
}

// Bryson-Denham's state constraint x <= l is a variable bound; its multiplier is reported by
// Ipopt's bound multipliers. The costates there: lambda_v = -u outside the arc.
TEST(Adjoints, BrysonDenhamControlEqualsMinusLambdaV) {
  const auto sol =
      run(dcol::models::bryson_denham(), Scheme::kHermiteSimpsonSeparated, Mesh::uniform(30));
  const auto& p = sol.phases[0];
  // Stationarity of H = u^2 / 2 + lambda_x v + lambda_v u in u: u = -lambda_v, off the arc
  // [1/3, 2/3] and its junctions (where the bound's multiplier enters the costates).
  for (int k = 1; k < 30; ++k) {
    const double t = p.node_times()[k];
    if (t > 0.3 && t < 0.7) continue;
    EXPECT_NEAR(p.controls(0, k), -p.costates(1, k), 1e-6) << "t = " << t;
  }
}

}  // namespace
