// Error estimates and grid refinement: the tolerance is met on the brachistochrone,
// Bryson-Denham and the hypersensitive problem, with points clustered where the solution changes
// fast; warm starts beat cold starts; budgets stop the loop and say so; verification by
// simulation is part of the result.
#include <gtest/gtest.h>

#include <cmath>

#include "dcol/models/validation.hpp"
#include "dcol/refine/refinement.hpp"

namespace {

using dcol::SolveOptions;
using dcol::VectorXd;
using dcol::refine::RefinementOptions;
using dcol::transcription::Mesh;
using dcol::transcription::Scheme;

SolveOptions start(Scheme s, int n) {
  SolveOptions o;
  o.grid = {s, Mesh::uniform(n)};
  return o;
}

// Mean interval width (normalised) of the intervals whose midpoint lies in [a, b].
double mean_width(const Mesh& mesh, double a, double b) {
  double sum = 0.0;
  int count = 0;
  for (int k = 0; k < mesh.intervals(); ++k) {
    if (mesh.midpoint(k) >= a && mesh.midpoint(k) <= b) {
      sum += mesh.width(k);
      ++count;
    }
  }
  return count ? sum / count : 1.0;
}

TEST(ErrorEstimates, FourthOrderDefectsShrinkSixteenfoldAndVanishAtCollocationPoints) {
  std::vector<double> relative;
  for (int n : {10, 20}) {
    const auto s =
        dcol::solve(dcol::models::brachistochrone(), start(Scheme::kHermiteSimpsonSeparated, n));
    ASSERT_TRUE(s.succeeded());
    const auto est = dcol::refine::estimate_errors(dcol::models::brachistochrone(), s);
    ASSERT_EQ(est[0].intervals.size(), static_cast<std::size_t>(n));
    relative.push_back(est[0].max_relative());
    EXPECT_GT(est[0].max_defect(), 0.0);
    EXPECT_LE(est[0].max_violation(), 1e-9);
    for (const auto& e : est[0].intervals) {
      EXPECT_LE(e.optimality, e.optimality_bound + 1e-15);
      EXPECT_GE(e.optimality_bound, 0.0);
    }
  }
  // The local error integrates h^4 defects over h: O(h^5) per interval, 32x per halving; the
  // largest interval's ratio measured 28.
  EXPECT_GT(relative[0] / relative[1], 16.0);
}

TEST(Refinement, BrachistochroneMeetsTheTolerance) {
  RefinementOptions r;
  r.tolerance = 1e-8;
  const auto res = dcol::refine::solve_with_refinement(
      dcol::models::brachistochrone(), start(Scheme::kHermiteSimpsonSeparated, 8), r);
  ASSERT_TRUE(res.converged) << res.stop_reason;
  EXPECT_EQ(res.stop_reason, "tolerance met");
  EXPECT_LE(res.estimates[0].max_relative(), 1e-8);
  EXPECT_GE(res.history.size(), 2u);
  // Up to Ipopt's tolerance (1e-8 on the scaled problem).
  EXPECT_NEAR(res.solution.objective, dcol::models::BrachistochroneOptimum{}.final_time(), 5e-8);
  // Each round adds points; its record carries the round's numbers.
  for (std::size_t i = 1; i < res.history.size(); ++i) {
    EXPECT_GT(res.history[i].intervals, res.history[i - 1].intervals);
    EXPECT_LT(res.history[i].max_error, res.history[i - 1].max_error);
    EXPECT_GT(res.history[i].seconds, 0.0);
  }
  EXPECT_TRUE(res.solution.simulation.done);
  EXPECT_LT(res.solution.simulation.max_deviation, 1e-6);
}

TEST(Refinement, BrysonDenhamClustersPointsAtTheJunctions) {
  RefinementOptions r;
  r.tolerance = 1e-9;
  const auto res = dcol::refine::solve_with_refinement(
      dcol::models::bryson_denham(), start(Scheme::kHermiteSimpsonSeparated, 10), r);
  ASSERT_TRUE(res.converged) << res.stop_reason;
  EXPECT_NEAR(res.solution.objective, 4.0, 1e-6);
  const Mesh& mesh = res.solution.phases[0].mesh;
  // Around the junctions at 1/3 and 2/3 the mesh is finer than on the arc's middle.
  const double near_junction = 0.5 * (mean_width(mesh, 0.28, 0.38) + mean_width(mesh, 0.62, 0.72));
  const double middle = mean_width(mesh, 0.45, 0.55);
  EXPECT_LT(near_junction, 0.5 * middle) << "junction " << near_junction << ", middle " << middle;
}

TEST(Refinement, HypersensitiveResolvesBothBoundaryLayers) {
  RefinementOptions r;
  r.tolerance = 1e-6;
  r.max_rounds = 15;
  const auto res = dcol::refine::solve_with_refinement(
      dcol::models::hypersensitive(10000.0), start(Scheme::kHermiteSimpsonSeparated, 20), r);
  ASSERT_TRUE(res.converged) << res.stop_reason;
  EXPECT_LE(res.estimates[0].max_relative(), 1e-6);
  const Mesh& mesh = res.solution.phases[0].mesh;
  // Boundary layers of O(1) width at both ends of a 10000-long interval: the first and last
  // 0.1 % of the time hold far finer intervals than the middle (measured: 180 times finer).
  const double ends = std::max(mean_width(mesh, 0.0, 1e-3), mean_width(mesh, 1 - 1e-3, 1.0));
  const double middle = mean_width(mesh, 0.2, 0.8);
  EXPECT_LT(ends, 1e-2 * middle) << "ends " << ends << ", middle " << middle;
  // The boundary-layer value of the cost (HJB: V(1) + W(1.5) = 3.3564 for an infinite horizon).
  EXPECT_NEAR(res.solution.objective, 3.3564, 0.01);
}

TEST(Refinement, MinimumTimeRefinesAroundTheSwitch) {
  RefinementOptions r;
  r.tolerance = 1e-7;
  // The ODE error alone is small on the switching interval (a linear ramp is a consistent, if
  // suboptimal, trajectory); the optimality estimate's complementarity term sees the switch.
  r.optimality_tolerance = 1e-6;
  auto o = start(Scheme::kHermiteSimpsonSeparated, 15);  // odd: the switch is not on a node
  const auto res =
      dcol::refine::solve_with_refinement(dcol::models::double_integrator_min_time(), o, r);
  ASSERT_TRUE(res.converged) << res.stop_reason;
  EXPECT_NEAR(res.solution.objective, 2.0, 1e-6);
  const Mesh& mesh = res.solution.phases[0].mesh;
  EXPECT_LT(mean_width(mesh, 0.45, 0.55), 0.5 * mean_width(mesh, 0.0, 0.3));
}

TEST(Refinement, CoarseToFineStartsTrapezoidal) {
  RefinementOptions r;
  r.tolerance = 1e-8;
  r.trapezoidal_first = true;
  const auto res = dcol::refine::solve_with_refinement(
      dcol::models::brachistochrone(), start(Scheme::kHermiteSimpsonSeparated, 10), r);
  ASSERT_TRUE(res.converged) << res.stop_reason;
  ASSERT_GE(res.history.size(), 2u);
  EXPECT_EQ(res.history[0].scheme, Scheme::kTrapezoidal);
  EXPECT_EQ(res.history[1].scheme, Scheme::kHermiteSimpsonSeparated);
  EXPECT_EQ(res.history[1].intervals, res.history[0].intervals);
  EXPECT_EQ(res.solution.phases[0].scheme, Scheme::kHermiteSimpsonSeparated);
}

TEST(Refinement, BudgetsStopTheLoopAndSaySo) {
  RefinementOptions r;
  r.tolerance = 1e-12;
  r.max_rounds = 2;
  auto res = dcol::refine::solve_with_refinement(dcol::models::hypersensitive(10000.0),
                                                 start(Scheme::kHermiteSimpsonSeparated, 20), r);
  EXPECT_FALSE(res.converged);
  EXPECT_EQ(res.stop_reason, "round budget");
  EXPECT_EQ(res.history.size(), 2u);
  r.max_rounds = 10;
  r.max_intervals = 100;
  res = dcol::refine::solve_with_refinement(dcol::models::hypersensitive(10000.0),
                                            start(Scheme::kHermiteSimpsonSeparated, 20), r);
  EXPECT_FALSE(res.converged);
  EXPECT_EQ(res.stop_reason, "point budget");
}

// Warm starts (primal and multipliers interpolated onto the new mesh) against a cold start on
// the same mesh.
TEST(Refinement, WarmStartedResolveNeedsFewerIterationsThanColdStart) {
  for (auto make : {+[] { return dcol::models::brachistochrone(); },
                    +[] { return dcol::models::bryson_denham(); },
                    +[] { return dcol::models::hypersensitive(100.0); }}) {
    const auto problem = make();
    const auto coarse = dcol::solve(problem, start(Scheme::kHermiteSimpsonSeparated, 20));
    ASSERT_TRUE(coarse.succeeded());
    auto fine = start(Scheme::kHermiteSimpsonSeparated, 60);
    const auto cold = dcol::solve(problem, fine);
    const auto warm = dcol::solve(problem, fine, coarse);
    ASSERT_TRUE(cold.succeeded());
    ASSERT_TRUE(warm.succeeded());
    EXPECT_LT(warm.iterations, cold.iterations);
    EXPECT_NEAR(warm.objective, cold.objective, 1e-7 * std::max(1.0, std::abs(cold.objective)));
    fine.warm_start_multipliers = false;
    const auto primal_only = dcol::solve(problem, fine, coarse);
    EXPECT_TRUE(primal_only.succeeded());
  }
}

TEST(Refinement, RejectsNonsensicalOptions) {
  RefinementOptions r;
  r.tolerance = 0.0;
  EXPECT_THROW(dcol::refine::solve_with_refinement(dcol::models::brachistochrone(),
                                                   start(Scheme::kTrapezoidal, 5), r),
               dcol::InputError);
}

TEST(Simulation, DeviationIsSmallForAccurateSolutionsAndLargeForCoarseOnes) {
  auto o = start(Scheme::kHermiteSimpsonSeparated, 40);
  const auto fine = dcol::solve(dcol::models::brachistochrone(), o);
  ASSERT_TRUE(fine.simulation.done);
  EXPECT_TRUE(fine.simulation.integrated) << fine.simulation.message;
  EXPECT_LT(fine.simulation.max_deviation, 1e-5);
  o.grid = {Scheme::kTrapezoidal, Mesh::uniform(5)};
  const auto coarse = dcol::solve(dcol::models::brachistochrone(), o);
  EXPECT_GT(coarse.simulation.max_deviation, 10 * fine.simulation.max_deviation);
}

}  // namespace
