// Seeding the collocation solver: the seeder's trajectory sampled onto a phase's guess through an
// explicit name map, and solves of the planar obstacle problem from the seed against solves from a
// straight-line guess, on the paper's example and on random obstacle fields. Paths are checked
// densely (not only at the nodes) for collisions, bounds and the target.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "dcol/core/error.hpp"
#include "dcol/models/planar_obstacles.hpp"
#include "dcol/seed/guess.hpp"
#include "dcol/seed/planar_example.hpp"
#include "dcol/seed/projection.hpp"
#include "dcol/seed/pseudo_return.hpp"
#include "dcol/solve.hpp"
#include "dcol/transcription/transcription.hpp"

namespace {

using dcol::InputError;
using dcol::VectorXd;
using dcol::seed::Circle;
using dcol::seed::GuessMap;
using dcol::seed::GuessSampling;
using dcol::seed::PlanarProblem;
using dcol::seed::SeedResult;
using dcol::transcription::Mesh;
using dcol::transcription::PhaseGrid;
using dcol::transcription::Scheme;

double min_clearance(const std::vector<Circle>& obstacles, const Eigen::Vector2d& p) {
  double d = std::numeric_limits<double>::infinity();
  for (const Circle& c : obstacles) d = std::min(d, c.distance(p));
  return d;
}

dcol::SolveOptions solve_options(int intervals) {
  dcol::SolveOptions o;
  o.grid = {Scheme::kHermiteSimpsonSeparated, Mesh::uniform(intervals)};
  o.solver = dcol::seed::seeded_solver_options();
  o.solver.max_iterations = 500;
  o.verify_by_simulation = false;
  o.check_between_nodes = false;
  return o;
}

// The planar problem seeded from `seed` on the grid's nodes and midpoints.
dcol::ocp::Problem seeded_problem(const PlanarProblem& p, const SeedResult& seed,
                                  const PhaseGrid& grid) {
  dcol::ocp::Problem problem = dcol::models::planar_obstacles(p);
  GuessSampling sampling;
  sampling.mesh = grid.mesh;
  dcol::seed::apply_seed(problem.phase(0), seed, dcol::models::planar_obstacles_guess_map(),
                         sampling);
  return problem;
}

TEST(SeedGuess, SamplesLandOnTheMeshAndTheFinalTimeIsTheMotionTime) {
  const PlanarProblem p = dcol::seed::planar_example();
  const SeedResult seed = dcol::seed::pseudo_return_seed(p);
  ASSERT_TRUE(seed.ok()) << seed.message;
  const PhaseGrid grid{Scheme::kHermiteSimpsonSeparated, Mesh::uniform(37)};
  const dcol::ocp::Problem problem = seeded_problem(p, seed, grid);
  const double T = seed.motion_time();
  EXPECT_DOUBLE_EQ(problem.phase(0).final_time().guess, T);

  const dcol::ocp::Guess& g = problem.phase(0).guess();
  for (Eigen::Index j = 1; j < g.time.size(); ++j) EXPECT_GT(g.time[j], g.time[j - 1]);
  EXPECT_EQ(g.time[0], 0.0);
  EXPECT_EQ(g.time[g.time.size() - 1], T);

  // The transcription's start reproduces the seed at every node and midpoint.
  dcol::transcription::Transcription nlp(problem, grid);
  const VectorXd x = nlp.initial_point();
  const auto& pl = nlp.layout().phases[0];
  EXPECT_DOUBLE_EQ(x[pl.tf], T);
  double worst = 0.0;
  auto compare = [&](int var, double tau) {
    const dcol::seed::Sample s = seed.trajectory.sample(tau * T);
    const Eigen::Vector4d expected(s.position[0], s.velocity[0], s.position[1], s.velocity[1]);
    worst = std::max(worst, (x.segment(var, 4) - expected).cwiseAbs().maxCoeff());
    worst = std::max(worst, (x.segment(var + 4, 2) - s.control).cwiseAbs().maxCoeff());
  };
  for (int k = 0; k <= pl.mesh.intervals(); ++k) compare(pl.node[k], pl.mesh.node(k));
  for (int k = 0; k < pl.mesh.intervals(); ++k) compare(pl.midpoint[k], pl.mesh.midpoint(k));
  // Linear interpolation between guess samples at exactly the sample times: rounding only (the
  // controls jump at switches, where the sample is the new piece's control in both).
  EXPECT_LT(worst, 1e-12);
}

TEST(SeedGuess, TheMapRoutesStatesAndControlsByName) {
  // A phase with the states in another order, an extra state and an extra control.
  dcol::ocp::Problem problem;
  auto& phase = problem.add_phase("p", {"vy", "energy", "y", "x", "vx"}, {"uy", "spare", "ux"});
  VectorXd lower(5), upper(5);
  lower << -9, 2, -9, -9, -9;
  upper << 9, 5, 9, 9, 9;
  phase.set_state_bounds(lower, upper);
  phase.set_control_bounds(Eigen::Vector3d(-1, -3, -1), Eigen::Vector3d(1, -0.5, 1));
  phase.set_initial_time_bounds(1.5, 1.5, 1.5);
  phase.set_final_time_bounds(2.0, 30.0, 10.0);
  const SeedResult seed = dcol::seed::pseudo_return_seed(dcol::seed::planar_example());
  ASSERT_TRUE(seed.ok());
  GuessMap map;
  map.states = {"x", "vx", "y", "vy"};
  map.controls = {"ux", "uy"};
  GuessSampling sampling;
  sampling.samples = 11;
  const VectorXd times = dcol::seed::guess_times(seed.trajectory, sampling);
  const dcol::ocp::Guess g = dcol::seed::apply_seed(phase, seed, map, sampling);
  EXPECT_DOUBLE_EQ(phase.final_time().guess, 1.5 + seed.motion_time());
  ASSERT_EQ(g.time.size(), times.size());
  for (Eigen::Index j = 0; j < g.time.size(); ++j) {
    EXPECT_EQ(g.time[j], times[j] + 1.5);
    const dcol::seed::Sample s = seed.trajectory.sample(times[j]);
    EXPECT_EQ(g.states(3, j), s.position[0]);
    EXPECT_EQ(g.states(4, j), s.velocity[0]);
    EXPECT_EQ(g.states(2, j), s.position[1]);
    EXPECT_EQ(g.states(0, j), s.velocity[1]);
    EXPECT_EQ(g.states(1, j), 2.0);  // unmapped: 0 clamped into [2, 5]
    EXPECT_EQ(g.controls(2, j), s.control[0]);
    EXPECT_EQ(g.controls(0, j), s.control[1]);
    EXPECT_EQ(g.controls(1, j), -0.5);  // unmapped: 0 clamped into [-3, -0.5]
  }
  // Dropping an entry leaves the row at its default.
  map.states = {"x", "", "y", "vy"};
  const dcol::ocp::Guess dropped = dcol::seed::seed_guess(seed.trajectory, phase, map, times);
  EXPECT_TRUE((dropped.states.row(4).array() == 0.0).all());
  EXPECT_FALSE((g.states.row(4).array() == 0.0).all());

  // A control function replaces the copy: here the control's squared norm into "spare".
  GuessMap with_function;
  with_function.states = {"x", "vx", "y", "vy"};
  with_function.controls = {"spare"};
  with_function.control_function = [](const dcol::seed::Sample& s) {
    return VectorXd::Constant(1, -s.control.squaredNorm());
  };
  const dcol::ocp::Guess f = dcol::seed::seed_guess(seed.trajectory, phase, with_function, times);
  for (Eigen::Index j = 0; j < f.time.size(); ++j) {
    EXPECT_EQ(f.controls(1, j), -seed.trajectory.sample(times[j]).control.squaredNorm());
    EXPECT_EQ(f.controls(0, j), 0.0);
  }
}

TEST(SeedGuess, BadMapsAndFailedSeedsThrow) {
  dcol::ocp::Problem problem = dcol::models::planar_obstacles_example();
  auto& phase = problem.phase(0);
  const SeedResult seed = dcol::seed::pseudo_return_seed(dcol::seed::planar_example());
  ASSERT_TRUE(seed.ok());
  const VectorXd times = dcol::seed::guess_times(seed.trajectory);
  GuessMap map = dcol::models::planar_obstacles_guess_map();
  map.states[1] = "speed";
  EXPECT_THROW(dcol::seed::seed_guess(seed.trajectory, phase, map, times), InputError);
  map = dcol::models::planar_obstacles_guess_map();
  map.states[1] = "x";
  EXPECT_THROW(dcol::seed::seed_guess(seed.trajectory, phase, map, times), InputError);
  map = dcol::models::planar_obstacles_guess_map();
  map.states.pop_back();
  EXPECT_THROW(dcol::seed::seed_guess(seed.trajectory, phase, map, times), InputError);
  map = dcol::models::planar_obstacles_guess_map();
  map.controls = {"ux"};
  EXPECT_THROW(dcol::seed::seed_guess(seed.trajectory, phase, map, times), InputError);
  map = dcol::models::planar_obstacles_guess_map();
  map.control_function = [](const dcol::seed::Sample&) { return VectorXd::Zero(3); };
  EXPECT_THROW(dcol::seed::seed_guess(seed.trajectory, phase, map, times), InputError);
  EXPECT_THROW(
      dcol::seed::seed_guess(seed.trajectory, phase, dcol::models::planar_obstacles_guess_map(),
                             Eigen::Vector2d(1.0, 1.0)),
      InputError);
  GuessSampling one;
  one.samples = 1;
  EXPECT_THROW(dcol::seed::guess_times(seed.trajectory, one), InputError);
  EXPECT_THROW(dcol::seed::guess_times(dcol::seed::Trajectory(seed.trajectory.start_state())),
               InputError);
  SeedResult failed = seed;
  failed.status = dcol::seed::SeedStatus::kBlocked;
  failed.message = "no verified piece";
  EXPECT_THROW(dcol::seed::apply_seed(phase, failed, dcol::models::planar_obstacles_guess_map()),
               InputError);
}

TEST(SeedGuess, SampleTimesIncludeSwitchesAndMeshPoints) {
  const SeedResult seed = dcol::seed::pseudo_return_seed(dcol::seed::planar_example());
  ASSERT_TRUE(seed.ok());
  GuessSampling s;
  s.samples = 3;
  s.mesh = Mesh::uniform(4);
  const VectorXd t = dcol::seed::guess_times(seed.trajectory, s);
  const double T = seed.motion_time();
  auto contains = [&](double v) {
    for (Eigen::Index j = 0; j < t.size(); ++j) {
      if (std::abs(t[j] - v) <= 1e-12 * T) return true;
    }
    return false;
  };
  for (int k = 0; k <= 8; ++k) EXPECT_TRUE(contains(T * k / 8.0)) << k;
  for (Eigen::Index i = 0; i < seed.trajectory.segment_count(); ++i) {
    const double t0 = seed.trajectory.segment_start_time(i);
    EXPECT_TRUE(contains(t0));
    if (const auto* c = std::get_if<dcol::seed::ControlSegment>(&seed.trajectory.segment(i))) {
      for (double b : c->breakpoints()) EXPECT_TRUE(contains(t0 + b));
    }
  }
}

// The seeded path on the example: collision-free, within the control bounds and at the target,
// densely; then the collocation optimum from it (separated Hermite-Simpson, 80 intervals) is no
// slower than the seed, and the seed is within 15 % of it.
TEST(SeedGuess, TheExampleSeedIsCleanAndNearTheCollocationOptimum) {
  const PlanarProblem p = dcol::seed::planar_example();
  const SeedResult seed = dcol::seed::pseudo_return_seed(p);
  ASSERT_TRUE(seed.ok()) << seed.message;
  const double T = seed.motion_time();
  double clearance = std::numeric_limits<double>::infinity();
  double control = 0.0;
  constexpr int kDense = 20000;
  for (int j = 0; j <= kDense; ++j) {
    const dcol::seed::Sample s = seed.trajectory.sample(T * j / kDense);
    clearance = std::min(clearance, min_clearance(p.obstacles, s.position));
    control = std::max(control, s.control.cwiseAbs().maxCoeff());
  }
  EXPECT_GE(clearance, -1e-8);
  EXPECT_LE(control, 1.0 + 1e-9);
  const dcol::seed::State end = seed.trajectory.end_state();
  EXPECT_LT(end.position.norm(), 1e-8);
  EXPECT_LT(end.velocity.norm(), 1e-8);

  const dcol::SolveOptions options = solve_options(80);
  const dcol::solution::Solution sol = dcol::solve(seeded_problem(p, seed, options.grid), options);
  ASSERT_TRUE(sol.succeeded()) << sol.message;
  std::printf(
      "[ example ] seed %.4f s, collocation optimum from it %.4f s (%+.1f %%), %d "
      "iterations\n",
      T, sol.objective, 100.0 * (T / sol.objective - 1.0), sol.iterations);
  EXPECT_GE(T, sol.objective);
  EXPECT_LE(T, 1.15 * sol.objective);

  // The solution's path between the nodes: its cubic Hermite interpolant, densely. Constraints
  // hold at nodes and midpoints; in between, the interpolant may cut a corner of an active arc by
  // the scheme's interpolation error (measured -1.9e-6 in distance at 80 intervals).
  const auto& ph = sol.phases[0];
  double path_clearance = std::numeric_limits<double>::infinity();
  const int dense = 40 * ph.intervals();
  for (int j = 0; j <= dense; ++j) {
    const double t = ph.t0 + (ph.tf - ph.t0) * j / dense;
    const VectorXd x = ph.state(t);
    path_clearance = std::min(path_clearance, min_clearance(p.obstacles, {x[0], x[2]}));
  }
  std::printf("[ example ] the solution's smallest clearance between the nodes: %.2e\n",
              path_clearance);
  EXPECT_GE(path_clearance, -2e-5);
  const VectorXd xf = ph.state(ph.tf);
  EXPECT_LT(xf.cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LE(ph.controls.cwiseAbs().maxCoeff(), 1.0 + 1e-7);
}

// Seeding helps: on the example and on 20 random fields, the solve from the seed succeeds at least
// as often as from a straight line and needs fewer iterations on average (both with the same
// solver options, seeded_solver_options()). A seeder failure counts as a failed seeded solve;
// the means are over the problems the seeder solved, for both starts.
TEST(SeedGuess, SeedingBeatsTheStraightLineOnTheExampleAndRandomFields) {
  std::vector<PlanarProblem> problems = {dcol::seed::planar_example()};
  for (int f = 0; f < 20; ++f) {
    problems.push_back(dcol::models::planar_obstacles_field(1000 + f, 4 + f % 4));
  }
  int straight_successes = 0, seeded_successes = 0, compared = 0;
  double straight_iterations = 0.0, seeded_iterations = 0.0;
  for (std::size_t i = 0; i < problems.size(); ++i) {
    SCOPED_TRACE("problem " + std::to_string(i));
    const PlanarProblem& p = problems[i];
    const dcol::SolveOptions options = solve_options(i == 0 ? 80 : 60);
    const auto from_line = dcol::solve(dcol::models::planar_obstacles(p), options);
    straight_successes += from_line.succeeded();
    const SeedResult seed = dcol::seed::pseudo_return_seed(p);
    if (!seed.ok()) continue;
    const auto from_seed = dcol::solve(seeded_problem(p, seed, options.grid), options);
    seeded_successes += from_seed.succeeded();
    ++compared;
    straight_iterations += from_line.iterations;
    seeded_iterations += from_seed.iterations;
    if (from_seed.succeeded()) {
      EXPECT_GE(seed.motion_time(), from_seed.objective - 1e-6);
    }
  }
  ASSERT_GT(compared, 0);
  straight_iterations /= compared;
  seeded_iterations /= compared;
  std::printf(
      "[ seeding ] %zu problems, %d seeded: straight line %d solved, %.1f iterations on "
      "average; seeded %d solved, %.1f iterations on average\n",
      problems.size(), compared, straight_successes, straight_iterations, seeded_successes,
      seeded_iterations);
  RecordProperty("straight_successes", straight_successes);
  RecordProperty("straight_mean_iterations", std::to_string(straight_iterations));
  RecordProperty("seeded_successes", seeded_successes);
  RecordProperty("seeded_mean_iterations", std::to_string(seeded_iterations));
  EXPECT_GE(seeded_successes, straight_successes);
  EXPECT_LT(seeded_iterations, straight_iterations);
}

}  // namespace
