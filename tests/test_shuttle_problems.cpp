// The shuttle problems end to end: the bay-wall constraint's derivatives, Table 1's family of
// minimum-energy problems (all converge; objectives against stored references), and the
// minimum-time manoeuvre (below 100 s, the wall active on one interior arc, the attitude
// restored, the re-simulated controls ending near the target).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "dcol/continuation.hpp"
#include "dcol/models/shuttle_problems.hpp"
#include "table1_optima.hpp"

namespace {

using dcol::ContinuationStage;
using dcol::VectorXd;
using dcol::models::ShuttleArm;
using dcol::models::ShuttleProblemOptions;
using dcol::transcription::Mesh;
using dcol::transcription::Scheme;

dcol::SolveOptions grid(int intervals) {
  dcol::SolveOptions o;
  o.grid = {Scheme::kHermiteSimpsonSeparated, Mesh::uniform(intervals)};
  o.solver.max_iterations = 1500;
  return o;
}

// Delta(W, p_cs(q)) through the automatic differentiation of the model's kinematics, against
// central differences, away from the kinks of the distance (the planes x1 = 2.3, 2.5, x3 = 0.3
// through which the nearest-point region changes).
TEST(ShuttleWall, DerivativesMatchFiniteDifferences) {
  const ShuttleArm arm;
  const auto fn =
      dcol::ocp::make_point_function("wall", 12, 3, 0, 1, dcol::models::ShuttleWallDistance(arm));
  auto ws = fn.make_workspace();
  std::mt19937 rng(5);
  const auto& p = arm.parameters();
  int checked = 0;
  for (int trial = 0; trial < 400 && checked < 60; ++trial) {
    VectorXd z = VectorXd::Zero(16);
    for (int i = 0; i < 3; ++i) {
      z[3 + i] = std::uniform_real_distribution<double>(p.joint_lower[i], p.joint_upper[i])(rng);
    }
    const Eigen::Vector3d c = arm.satellite_centre(z.segment<3>(3));
    const double kink =
        std::min({std::abs(c[0] - 2.3), std::abs(c[0] - 2.5), std::abs(c[2] - 0.3)});
    if (kink < 1e-3) continue;
    ++checked;
    double value = 0;
    std::vector<double> jac(fn.jacobian_pattern().size()), hess(fn.hessian_pattern().size());
    fn.jacobian(ws, z.data(), &value, jac.data());
    const double w = 1.0;
    fn.hessian(ws, z.data(), &w, hess.data());
    auto f = [&](const VectorXd& at) {
      double v = 0;
      fn.eval(ws, at.data(), &v);
      return v;
    };
    const double h = 1e-6;
    for (std::size_t k = 0; k < jac.size(); ++k) {
      const int col = fn.jacobian_pattern()[k].col;
      ASSERT_GE(col, 3);  // q only
      ASSERT_LE(col, 5);
      VectorXd a = z, b = z;
      a[col] += h;
      b[col] -= h;
      EXPECT_NEAR(jac[k], (f(a) - f(b)) / (2 * h), 1e-6);
    }
    const double hh = 1e-4;
    for (std::size_t k = 0; k < hess.size(); ++k) {
      const auto [r, col] = fn.hessian_pattern()[k];
      auto at = [&](double dr, double dc) {
        VectorXd y = z;
        y[r] += dr;
        y[col] += dc;
        return f(y);
      };
      const double fd = (at(hh, hh) - at(hh, -hh) - at(-hh, hh) + at(-hh, -hh)) / (4 * hh * hh);
      EXPECT_NEAR(hess[k], fd, 1e-4 * std::max(1.0, std::abs(fd)));
    }
  }
  EXPECT_GE(checked, 60);
}

// Table 1: minimum energy at t_f = 100 s on 23 intervals (24 grid points), q3(0) from 2.205 down
// to 1.9, as table1_direct.yaml runs it: the second member from the first's solution, every later
// one from the secant through the two before it, with the neighbour solver options. The cold
// first member (the wall on from the linear guess, 241 iterations) is sensitive to the last bits
// of the arithmetic, here of the BLAS that Ipopt's vector operations use: with OpenBLAS's kernels
// for AVX2, AVX or SSE3 (or reference BLAS) the members reach the stored optima to 1e-8, with
// those for AVX-512 optima 0.17 to 1.75 % higher (the last member the same); the warm starts carry
// the first member's optimum down the family. What every host reproduces: all converge, near the
// stored optima (3 %), on a branch at least 20 % above the one the continuation route of
// table1.yaml reaches (its optima, to 1e-6, are the regression check of
// CliShuttle.Table1FileReachesTheStoredOptima).
TEST(ShuttleTable1, DirectRouteConvergesOnTheHigherBranch) {
  const ShuttleArm arm;
  const auto& reference = dcol::test::kTable1DirectOptima;
  const auto& continuation_route = dcol::test::kTable1ContinuationOptima;
  const auto& q3 = dcol::models::shuttle_arm::kTable1InitialQ3;
  dcol::solution::Solution older, newer;
  auto cold = grid(23);
  cold.verify_by_simulation = false;
  auto warm = cold;
  warm.solver = dcol::neighbour_solver_options(warm.solver);
  for (int i = 0; i < 11; ++i) {
    ShuttleProblemOptions po;
    po.q3_initial = q3[i];
    const auto problem = dcol::models::shuttle_min_energy(arm, po);
    const auto s =
        i == 0   ? dcol::solve(problem, cold)
        : i == 1 ? dcol::solve(problem, warm, newer)
                 : dcol::solve(problem, warm,
                               dcol::secant_prediction(older, q3[i - 2], newer, q3[i - 1], q3[i]));
    ASSERT_TRUE(s.succeeded()) << "q3(0) = " << po.q3_initial << ": " << s.message;
    EXPECT_NEAR(s.objective / reference[i], 1.0, 3e-2) << "q3(0) = " << po.q3_initial;
    EXPECT_GT(s.objective, 1.2 * continuation_route[i]) << "q3(0) = " << po.q3_initial;
    // Constraints hold at the nodes; the wall is active somewhere for the first members, whose
    // satellite starts touching it.
    EXPECT_GE(s.margins.empty() ? 0.0 : s.margins[0].min_margin_nodes, -1e-6);
    older = std::move(newer);
    newer = s;
  }
}

// Minimum time from the linear guess: energy and time without the wall, then time with it and
// one round of refinement. The reconstruction's independent optimum is about 83.8 s.
TEST(ShuttleMinimumTime, RouteReachesTheReconstructionsOptimum) {
  const ShuttleArm arm;
  ShuttleProblemOptions po;
  po.q3_initial = 1.9;
  ShuttleProblemOptions free_space = po;
  free_space.wall = false;
  dcol::refine::RefinementOptions refinement;
  refinement.tolerance = 1e-3;
  refinement.max_rounds = 2;
  const std::vector<ContinuationStage> stages = {
      {"energy, no wall", dcol::models::shuttle_min_energy(arm, free_space), grid(23), {}, true},
      {"time, no wall", dcol::models::shuttle_min_time(arm, free_space), grid(23), {}, false},
      {"time", dcol::models::shuttle_min_time(arm, po), grid(23), refinement, false}};
  const auto r = dcol::solve_continuation(stages);
  ASSERT_TRUE(r.succeeded) << r.message;
  const auto& s = r.final_solution();
  const auto& p = s.phases[0];
  EXPECT_LT(p.tf, 100.0);
  EXPECT_NEAR(p.tf, 83.8, 0.5);
  // The attitude is restored.
  EXPECT_LT(p.states.col(p.states.cols() - 1).head<3>().cwiseAbs().maxCoeff(), 1e-9);
  // The wall is active (within 1 mm) on one contiguous interval inside the manoeuvre.
  const dcol::models::ShuttleWallDistance wall(arm);
  int arcs = 0;
  bool active = false;
  double first = -1, last = -1;
  for (int k = 0; k <= 4000; ++k) {
    const double t = p.tf * k / 4000.0;
    VectorXd x = p.state(t), u = p.control(t), none(0), g(1);
    dcol::VecIn<double> xi(x.data(), 12), ui(u.data(), 3), pi(none.data(), 0);
    dcol::VecOut<double> go(g.data(), 1);
    wall(xi, ui, pi, t, go);
    const bool now = g[0] < 1e-3;
    if (now && !active) ++arcs;
    if (now && first < 0) first = t;
    if (now) last = t;
    active = now;
  }
  EXPECT_EQ(arcs, 1);
  EXPECT_GT(first, 0.05 * p.tf);
  EXPECT_LT(last, 0.95 * p.tf);
  // Re-simulation from x(0) with the solved controls. At this resolution (one refinement round,
  // 80 intervals, Betts' relative error about 6e-3) each bang-bang switch inside an interval
  // misplaces about h u / I of joint rate, and the neutrally stable free-floating system carries
  // it to the end: the integrated final state lies within 0.6 (rad, rad/s) of the target
  // (measured 0.43; a solution that ignored the dynamics would be off by radians). The README's
  // table gives the deviation after full refinement.
  ASSERT_TRUE(s.simulation.done);
  EXPECT_TRUE(s.simulation.integrated) << s.simulation.message;
  EXPECT_LT(s.simulation.final_deviation, 0.6);
  // The Hamiltonian of the Mayer minimum-time problem: about -1.
  EXPECT_NEAR(p.hamiltonian.mean(), -1.0, 0.02);
}

// The paper's route: minimum energy at 100 s, then minimum time, from the linear guess. It
// converges, to another local optimum (about 88 s on 23 intervals).
TEST(ShuttleMinimumTime, PapersRouteConvergesFromTheLinearGuess) {
  const ShuttleArm arm;
  ShuttleProblemOptions po;
  po.q3_initial = 1.9;
  auto options = grid(23);
  options.verify_by_simulation = false;
  const std::vector<ContinuationStage> stages = {
      {"energy", dcol::models::shuttle_min_energy(arm, po), options, {}, true},
      {"time", dcol::models::shuttle_min_time(arm, po), options, {}, false}};
  const auto r = dcol::solve_continuation(stages);
  ASSERT_TRUE(r.succeeded) << r.message;
  EXPECT_LT(r.final_solution().objective, 100.0);
  EXPECT_GT(r.final_solution().objective, 83.0);
}

}  // namespace
