// Predicting the KKT systems Ipopt will ask for next and factorising them on the problem's second
// thread (nlp::SolverOptions::factorise_ahead, linalg/kkt_forecast.hpp), seen from a whole solve.
#include <gtest/gtest.h>

#include <cmath>

#include "dcol/models/shuttle_arm.hpp"
#include "dcol/models/shuttle_problems.hpp"
#include "dcol/nlp/solver.hpp"
#include "dcol/transcription/transcription.hpp"

namespace {

// Minimum energy of the shuttle without the wall from the linear guess: most of its iterations
// need an inertia correction. With factorise_ahead the predicted systems are used, and the solve
// is the same bit for bit whether it ran in two threads (the other one free to factorise ahead
// or not) or in one; switched off, the exact values are factorised, which differ from the
// predictions by rounding only.
TEST(FactoriseAhead, TheSolveDependsNeitherOnTimingNorOnThreads) {
  using dcol::transcription::Mesh;
  using dcol::transcription::Scheme;
  const dcol::models::ShuttleArm arm;
  dcol::models::ShuttleProblemOptions po;
  po.wall = false;
  const auto problem = dcol::models::shuttle_min_energy(arm, po);
  auto solve = [&](int threads, bool ahead) {
    dcol::transcription::Transcription nlp(problem,
                                           {Scheme::kHermiteSimpsonSeparated, Mesh::uniform(23)});
    nlp.set_threads(threads);
    dcol::nlp::SolverOptions o;
    o.linear_solver = dcol::nlp::LinearSolver::kLdlt;
    o.factorise_ahead = ahead;
    dcol::nlp::StartPoint start;
    start.x = nlp.initial_point();
    return dcol::nlp::IpoptSolver(o).solve(nlp, start);
  };
  const auto plain = solve(2, false);
  const auto first = solve(2, true);
  const auto second = solve(2, true);
  const auto single = solve(1, true);
  for (const auto* r : {&plain, &first, &second, &single}) {
    ASSERT_TRUE(dcol::nlp::succeeded(r->status)) << r->message;
  }
  for (const auto* r : {&second, &single}) {
    EXPECT_EQ(r->objective, first.objective);
    EXPECT_EQ(r->iterations, first.iterations);
    EXPECT_EQ((r->solution.x - first.solution.x).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ(r->kkt_forecast.predicted, first.kkt_forecast.predicted);
    EXPECT_EQ(r->kkt_forecast.used, first.kkt_forecast.used);
  }
  EXPECT_GT(first.kkt_forecast.used, 0);
  EXPECT_LE(first.kkt_forecast.used, first.kkt_forecast.predicted);
  EXPECT_LE(first.kkt_forecast.factorised_ahead, first.kkt_forecast.predicted);
  EXPECT_EQ(single.kkt_forecast.factorised_ahead, 0);
  EXPECT_EQ(plain.kkt_forecast.predicted, 0);
  EXPECT_EQ(plain.kkt_forecast.factorised_ahead, 0);
  EXPECT_NEAR(plain.objective, first.objective, 1e-9 * std::abs(first.objective));
}

}  // namespace
