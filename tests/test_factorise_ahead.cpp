// Factorising the KKT systems Ipopt will ask for next on the problem's second thread
// (nlp::SolverOptions::factorise_ahead, linalg/kkt_forecast.hpp), seen from a whole solve. The
// other thread must be free to take that work, so ctest runs these tests alone.
#include <gtest/gtest.h>

#include <cmath>

#include "dcol/models/shuttle_arm.hpp"
#include "dcol/models/shuttle_problems.hpp"
#include "dcol/nlp/solver.hpp"
#include "dcol/transcription/transcription.hpp"

namespace {

// Minimum energy of the shuttle without the wall from the linear guess: most of its iterations
// need an inertia correction. Factorising the corrected systems ahead on the second thread must
// leave the solve as it is (the systems factorised are the same up to rounding in the shifted
// diagonal), and must be used; with one thread, or switched off, nothing is factorised ahead.
TEST(FactoriseAhead, LeavesTheSolveAsItIsAndIsUsed) {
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
  const auto ahead = solve(2, true);
  const auto single = solve(1, true);
  ASSERT_TRUE(dcol::nlp::succeeded(plain.status)) << plain.message;
  ASSERT_TRUE(dcol::nlp::succeeded(ahead.status)) << ahead.message;
  ASSERT_TRUE(dcol::nlp::succeeded(single.status)) << single.message;
  EXPECT_NEAR(ahead.objective, plain.objective, 1e-9 * std::abs(plain.objective));
  EXPECT_EQ(ahead.iterations, plain.iterations);
  EXPECT_EQ(plain.factorised_ahead, 0);
  EXPECT_EQ(single.factorised_ahead, 0);
  EXPECT_GT(ahead.factorised_ahead_used, 0);
  EXPECT_LE(ahead.factorised_ahead_used, ahead.factorised_ahead);
}

}  // namespace
