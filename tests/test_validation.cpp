// Solves of the validation problems against their analytic optima, by every scheme that can
// represent them; and the schemes' convergence orders.
#include <gtest/gtest.h>

#include <cmath>

#include "dcol/models/validation.hpp"
#include "dcol/solve.hpp"

namespace {

using dcol::SolveOptions;
using dcol::VectorXd;
using dcol::models::kPi;
using dcol::transcription::Mesh;
using dcol::transcription::Scheme;

const Scheme kSchemes[] = {Scheme::kTrapezoidal, Scheme::kHermiteSimpsonSeparated,
                           Scheme::kHermiteSimpsonCompressed};

SolveOptions options(Scheme scheme, int intervals) {
  SolveOptions o;
  o.grid = {scheme, Mesh::uniform(intervals)};
  o.solver.tolerance = 1e-10;
  o.solver.constraint_tolerance = 1e-10;
  return o;
}

std::string name(Scheme s) {
  return dcol::transcription::to_string(s);
}

TEST(Validation, DoubleIntegratorMinimumTimeIsTwo) {
  for (Scheme s : kSchemes) {
    SCOPED_TRACE(name(s));
    const auto sol = dcol::solve(dcol::models::double_integrator_min_time(), options(s, 20));
    ASSERT_TRUE(sol.succeeded()) << sol.message;
    // The switch at t = 1 falls on a node of the even uniform mesh: separated Hermite-Simpson's
    // quadratic controls represent the bang-bang control, and its optimum is exact (up to
    // Ipopt's bound relaxation). Trapezoidal and compressed Hermite-Simpson have linear controls
    // that need an interval to switch: their error is O(h^2) (measured 5.0e-3 and 3.3e-3).
    if (s == Scheme::kHermiteSimpsonSeparated) {
      EXPECT_NEAR(sol.objective, 2.0, 1e-7);
      EXPECT_NEAR(sol.phases[0].control(0.5)[0], 1.0, 1e-6);
      EXPECT_NEAR(sol.phases[0].control(1.5)[0], -1.0, 1e-6);
    } else {
      EXPECT_GT(sol.objective, 2.0 - 1e-7);
      EXPECT_LT(sol.objective, 2.0 + 1e-2);
    }
  }
}

TEST(Validation, MinimumEnergyMatchesTheClosedForm) {
  for (Scheme s : kSchemes) {
    SCOPED_TRACE(name(s));
    const auto sol = dcol::solve(dcol::models::double_integrator_min_energy(), options(s, 16));
    ASSERT_TRUE(sol.succeeded()) << sol.message;
    // Hermite-Simpson represents the cubic state and linear control exactly; trapezoidal's
    // objective error is O(h^2) (measured 0.091 at h = 1/16).
    const bool trapezoidal = s == Scheme::kTrapezoidal;
    EXPECT_NEAR(sol.objective, 6.0, trapezoidal ? 0.12 : 1e-8);
    for (double t : {0.1, 0.37, 0.5, 0.81}) {
      EXPECT_NEAR(sol.phases[0].state(t)[0], 3 * t * t - 2 * t * t * t, trapezoidal ? 1e-2 : 1e-8);
      EXPECT_NEAR(sol.phases[0].control(t)[0], 6 - 12 * t, trapezoidal ? 0.2 : 1e-6);
    }
  }
}

TEST(Validation, BrysonDenhamCostIsFourWithTheArcActiveOnTheMiddleThird) {
  const double l = 1.0 / 9.0;
  for (Scheme s : kSchemes) {
    SCOPED_TRACE(name(s));
    const auto sol = dcol::solve(dcol::models::bryson_denham(l), options(s, 30));
    ASSERT_TRUE(sol.succeeded()) << sol.message;
    // Hermite-Simpson: exact up to Ipopt's bound relaxation (1e-8 relative, dJ/dl = -36); on
    // the arc the interior point stays within 1e-6 of the bound.
    // Trapezoidal: O(h^2), measured 0.038 at h = 1/30.
    const bool trapezoidal = s == Scheme::kTrapezoidal;
    EXPECT_NEAR(sol.objective, 4.0, trapezoidal ? 0.05 : 1e-6);
    const auto& ph = sol.phases[0];
    for (int k = 0; k <= 30; ++k) {
      const double t = ph.node_times()[k];
      const bool inside = t > 1.0 / 3.0 + 1e-9 && t < 2.0 / 3.0 - 1e-9;
      const bool outside = t < 1.0 / 3.0 - 0.05 || t > 2.0 / 3.0 + 0.05;
      if (inside) {
        EXPECT_NEAR(ph.states(0, k), l, trapezoidal ? 1e-3 : 1e-6) << "t = " << t;
      }
      if (outside) {
        EXPECT_LT(ph.states(0, k), l - 1e-4) << "t = " << t;
      }
    }
  }
}

TEST(Validation, BrachistochroneFollowsTheCycloid) {
  const dcol::models::BrachistochroneOptimum opt{1.0, 1.0};
  const double r = opt.radius();
  for (Scheme s : kSchemes) {
    SCOPED_TRACE(name(s));
    const auto sol = dcol::solve(dcol::models::brachistochrone(), options(s, 40));
    ASSERT_TRUE(sol.succeeded()) << sol.message;
    EXPECT_NEAR(sol.objective, opt.final_time(), s == Scheme::kTrapezoidal ? 1e-3 : 1e-7);
    const double tol = s == Scheme::kTrapezoidal ? 2e-3 : 1e-5;
    for (double frac : {0.2, 0.5, 0.9}) {
      const double t = frac * sol.objective;
      const double phi = t * std::sqrt(1.0 / r);
      const VectorXd x = sol.phases[0].state(t);
      EXPECT_NEAR(x[0], r * (phi - std::sin(phi)), tol);
      EXPECT_NEAR(x[1], r * (1 - std::cos(phi)), tol);
      EXPECT_NEAR(sol.phases[0].control(t)[0], kPi / 2 - phi / 2, 50 * tol);
    }
  }
}

TEST(Validation, TwoPhaseProblemFindsTheFreeSwitchingTime) {
  for (Scheme s : kSchemes) {
    SCOPED_TRACE(name(s));
    const auto sol = dcol::solve(dcol::models::two_phase_min_time(), options(s, 10));
    ASSERT_TRUE(sol.succeeded()) << sol.message;
    if (s != Scheme::kHermiteSimpsonSeparated) {
      EXPECT_NEAR(sol.objective, 2.0, 1e-7);
      EXPECT_NEAR(sol.phases[0].tf, 1.0, 1e-6);
      EXPECT_NEAR(sol.phases[1].t0, 1.0, 1e-6);
      EXPECT_NEAR(sol.phases[0].states(0, 10), 0.5, 1e-6);
      continue;
    }
    // Separated Hermite-Simpson lets the last node's control of the first phase drop to its
    // bound 0 while the midpoint stays at 1; the interpolation defect's h/8 (f_k - f_k+1) term
    // then gains a little: the discrete optimum lies O(h^2) below 2 (measured 7.1e-5, 1.8e-5,
    // 4.4e-6 for 10, 20, 40 intervals) and the switch O(h) late.
    EXPECT_NEAR(sol.objective, 2.0, 1e-4);
    EXPECT_NEAR(sol.phases[0].tf, 1.0, 1e-2);
    const auto finer = dcol::solve(dcol::models::two_phase_min_time(), options(s, 20));
    ASSERT_TRUE(finer.succeeded()) << finer.message;
    EXPECT_GT(std::abs(sol.objective - 2.0) / std::abs(finer.objective - 2.0), 3.0);
  }
}

// Objective errors on the brachistochrone when the mesh is halved: about 16x for the fourth-order
// Hermite-Simpson schemes and 4x for trapezoidal.
TEST(Validation, SchemesConvergeAtTheirOrder) {
  const double exact = dcol::models::BrachistochroneOptimum{1.0, 1.0}.final_time();
  for (Scheme s : kSchemes) {
    SCOPED_TRACE(name(s));
    std::vector<double> errors;
    for (int n : {8, 16, 32}) {
      const auto sol = dcol::solve(dcol::models::brachistochrone(), options(s, n));
      ASSERT_TRUE(sol.succeeded()) << sol.message;
      errors.push_back(std::abs(sol.objective - exact));
    }
    const double expected = s == Scheme::kTrapezoidal ? 4.0 : 16.0;
    for (std::size_t i = 1; i < errors.size(); ++i) {
      const double ratio = errors[i - 1] / errors[i];
      EXPECT_GT(ratio, 0.75 * expected) << "errors " << errors[i - 1] << " -> " << errors[i];
      EXPECT_LT(ratio, 1.35 * expected) << "errors " << errors[i - 1] << " -> " << errors[i];
    }
  }
}

TEST(Validation, WarmStartFromTheSameLayoutConvergesAtOnce) {
  const auto problem = dcol::models::brachistochrone();
  const auto opts = options(Scheme::kHermiteSimpsonSeparated, 20);
  const auto cold = dcol::solve(problem, opts);
  ASSERT_TRUE(cold.succeeded());
  const auto warm = dcol::solve(problem, opts, cold);
  ASSERT_TRUE(warm.succeeded());
  EXPECT_LT(warm.iterations, std::max(3, cold.iterations / 3));
  EXPECT_NEAR(warm.objective, cold.objective, 1e-9);
}

}  // namespace
