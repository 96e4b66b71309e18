// The planar obstacle model: its layout and the paper's example set-up, the obstacle rows' values,
// exact derivatives of the dynamics and the obstacle rows against finite differences, the random
// fields, and the obstacle-free solve against the analytic minimum time.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "dcol/core/error.hpp"
#include "dcol/models/planar_obstacles.hpp"
#include "dcol/seed/clearance.hpp"
#include "dcol/seed/planar_example.hpp"
#include "dcol/seed/return_family.hpp"
#include "dcol/solve.hpp"

namespace {

using dcol::MatrixXd;
using dcol::VectorXd;
using dcol::seed::Circle;

VectorXd eval(const dcol::ad::VectorFunction& f, dcol::ad::VectorFunction::Workspace& ws,
              const VectorXd& z) {
  VectorXd out(f.num_outputs());
  f.eval(ws, z.data(), out.data());
  return out;
}

// Jacobian and the Hessian of a random weighting of the outputs against central differences.
void check_derivatives(const dcol::ad::VectorFunction& f, const VectorXd& z, std::mt19937& rng) {
  const int n = f.num_inputs(), m = f.num_outputs();
  auto ws = f.make_workspace();
  VectorXd out(m), jac(static_cast<Eigen::Index>(f.jacobian_pattern().size()));
  f.jacobian(ws, z.data(), out.data(), jac.data());
  EXPECT_LT((out - eval(f, ws, z)).norm(), 1e-14 * (1 + out.norm()));
  MatrixXd dense = MatrixXd::Zero(m, n);
  for (Eigen::Index k = 0; k < jac.size(); ++k) {
    dense(f.jacobian_pattern()[k].row, f.jacobian_pattern()[k].col) = jac[k];
  }
  for (int j = 0; j < n; ++j) {
    const double h = 1e-6 * std::max(1.0, std::abs(z[j]));
    VectorXd zp = z, zm = z;
    zp[j] += h;
    zm[j] -= h;
    const VectorXd fd = (eval(f, ws, zp) - eval(f, ws, zm)) / (2 * h);
    EXPECT_LT((dense.col(j) - fd).norm(), 1e-7 * (1.0 + fd.norm())) << "column " << j;
  }
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  VectorXd lambda(m);
  for (int i = 0; i < m; ++i) lambda[i] = unit(rng);
  VectorXd hess(static_cast<Eigen::Index>(f.hessian_pattern().size()));
  f.hessian(ws, z.data(), lambda.data(), hess.data());
  MatrixXd h_ad = MatrixXd::Zero(n, n);
  for (Eigen::Index k = 0; k < hess.size(); ++k) {
    const auto& e = f.hessian_pattern()[k];
    h_ad(e.row, e.col) = h_ad(e.col, e.row) = hess[k];
  }
  auto gradient = [&](const VectorXd& at) {
    VectorXd o(m), values(jac.size());
    f.jacobian(ws, at.data(), o.data(), values.data());
    VectorXd g = VectorXd::Zero(n);
    for (Eigen::Index k = 0; k < values.size(); ++k) {
      const auto& e = f.jacobian_pattern()[k];
      g[e.col] += lambda[e.row] * values[k];
    }
    return g;
  };
  for (int j = 0; j < n; ++j) {
    const double h = 1e-6 * std::max(1.0, std::abs(z[j]));
    VectorXd zp = z, zm = z;
    zp[j] += h;
    zm[j] -= h;
    const VectorXd fd = (gradient(zp) - gradient(zm)) / (2 * h);
    EXPECT_LT((h_ad.col(j) - fd).norm(), 1e-6 * (1.0 + fd.norm())) << "Hessian column " << j;
  }
}

TEST(PlanarObstacles, TheExampleHasThePapersSetUp) {
  const dcol::ocp::Problem problem = dcol::models::planar_obstacles_example();
  ASSERT_EQ(problem.num_phases(), 1);
  const dcol::ocp::Phase& phase = problem.phase(0);
  EXPECT_EQ(phase.state_names(), (std::vector<std::string>{"x", "vx", "y", "vy"}));
  EXPECT_EQ(phase.control_names(), (std::vector<std::string>{"ux", "uy"}));
  EXPECT_EQ(phase.initial_state_lower(), Eigen::Vector4d(0.0, 0.0, 4.0, -0.2));
  EXPECT_EQ(phase.initial_state_upper(), Eigen::Vector4d(0.0, 0.0, 4.0, -0.2));
  EXPECT_EQ(phase.final_state_lower(), Eigen::Vector4d::Zero());
  EXPECT_EQ(phase.final_state_upper(), Eigen::Vector4d::Zero());
  EXPECT_EQ(phase.control_lower(), Eigen::Vector2d(-1.0, -1.0));
  EXPECT_EQ(phase.control_upper(), Eigen::Vector2d(1.0, 1.0));
  EXPECT_FALSE(phase.final_time().fixed());
  EXPECT_TRUE(phase.initial_time().fixed());
  ASSERT_EQ(phase.path_constraints().size(), 1u);
  EXPECT_EQ(phase.path_constraints()[0].function.num_outputs(), 3);
  EXPECT_TRUE(phase.mayer().valid());
  EXPECT_FALSE(phase.lagrange().valid());
  // The obstacle-free minimum time from the spec's return function is the final time's guess.
  const dcol::seed::PlanarProblem p = dcol::seed::planar_example();
  EXPECT_DOUBLE_EQ(phase.final_time().guess,
                   dcol::seed::unconstrained_return_time(p.start, p.target, p.accel_bound));
  EXPECT_NO_THROW(problem.validate());
}

TEST(PlanarObstacles, ObstacleRowsAreZeroOnTheCirclesAndNegativeInside) {
  const dcol::seed::PlanarProblem p = dcol::seed::planar_example();
  const dcol::ocp::Problem problem = dcol::models::planar_obstacles(p);
  const auto& f = problem.phase(0).path_constraints()[0].function;
  auto ws = f.make_workspace();
  for (std::size_t i = 0; i < p.obstacles.size(); ++i) {
    const Circle& c = p.obstacles[i];
    for (double s : {0.0, 0.7, 2.1, 4.0}) {
      const Eigen::Vector2d q = c.boundary_point(s * c.radius);
      VectorXd z = VectorXd::Zero(7);
      z[0] = q.x();
      z[2] = q.y();
      EXPECT_NEAR(eval(f, ws, z)[static_cast<Eigen::Index>(i)], 0.0, 1e-12);
    }
    VectorXd centre = VectorXd::Zero(7);
    centre[0] = c.centre.x();
    centre[2] = c.centre.y();
    EXPECT_DOUBLE_EQ(eval(f, ws, centre)[static_cast<Eigen::Index>(i)], -1.0);
    // Outside at twice the radius: (2r)^2 / r^2 - 1 = 3.
    VectorXd far = centre;
    far[0] += 2.0 * c.radius;
    EXPECT_NEAR(eval(f, ws, far)[static_cast<Eigen::Index>(i)], 3.0, 1e-12);
  }
}

TEST(PlanarObstacles, DerivativesMatchFiniteDifferences) {
  const dcol::seed::PlanarProblem p = dcol::models::planar_obstacles_field(5, 6);
  const dcol::ocp::Problem problem = dcol::models::planar_obstacles(p);
  const dcol::ocp::Phase& phase = problem.phase(0);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> pos(-3.0, 8.0);
  std::uniform_real_distribution<double> small(-2.0, 2.0);
  for (int trial = 0; trial < 4; ++trial) {
    VectorXd z(7);
    z << pos(rng), small(rng), pos(rng), small(rng), small(rng), small(rng), 1.3;
    check_derivatives(phase.dynamics(), z, rng);
    check_derivatives(phase.path_constraints()[0].function, z, rng);
  }
}

TEST(PlanarObstacles, BadInputThrows) {
  std::vector<Circle> obstacles = {{Eigen::Vector2d(0.0, 2.0), 0.0}};
  EXPECT_THROW(dcol::models::planar_obstacles(obstacles, Eigen::Vector4d(0, 0, 4, 0),
                                              Eigen::Vector4d::Zero()),
               dcol::InputError);
  dcol::models::PlanarObstaclesOptions o;
  o.control_bound = Eigen::Vector2d(1.0, -1.0);
  EXPECT_THROW(
      dcol::models::planar_obstacles({}, Eigen::Vector4d(0, 0, 4, 0), Eigen::Vector4d::Zero(), o),
      dcol::InputError);
}

TEST(PlanarObstacles, RandomFieldsAreReproducibleAndBlockTheStraightLine) {
  for (std::uint32_t seed = 0; seed < 30; ++seed) {
    SCOPED_TRACE(seed);
    const int count = 4 + static_cast<int>(seed % 4);
    const dcol::seed::PlanarProblem a = dcol::models::planar_obstacles_field(seed, count);
    const dcol::seed::PlanarProblem b = dcol::models::planar_obstacles_field(seed, count);
    ASSERT_EQ(a.obstacles.size(), static_cast<std::size_t>(count));
    ASSERT_EQ(b.obstacles.size(), a.obstacles.size());
    for (std::size_t i = 0; i < a.obstacles.size(); ++i) {
      EXPECT_EQ(a.obstacles[i].centre, b.obstacles[i].centre);
      EXPECT_EQ(a.obstacles[i].radius, b.obstacles[i].radius);
      EXPECT_GT(a.obstacles[i].distance(a.start.position), 0.2);
      EXPECT_GT(a.obstacles[i].distance(a.target.position), 0.2);
      for (std::size_t j = 0; j < i; ++j) {
        EXPECT_GT((a.obstacles[i].centre - a.obstacles[j].centre).norm(),
                  a.obstacles[i].radius + a.obstacles[j].radius + 0.1);
      }
    }
    // The straight segment from start to target enters an obstacle.
    bool blocked = false;
    for (int k = 0; k <= 1000; ++k) {
      const Eigen::Vector2d q =
          a.start.position + (a.target.position - a.start.position) * k / 1000.0;
      for (const Circle& c : a.obstacles) blocked = blocked || c.distance(q) < 0.0;
    }
    EXPECT_TRUE(blocked);
  }
}

// Without obstacles the model is the two-axis minimum-time problem: its optimum is the
// unconstrained return function (spec section 2), 3.81 s from the example's start.
TEST(PlanarObstacles, WithoutObstaclesTheOptimumIsTheReturnFunction) {
  const dcol::seed::PlanarProblem p = dcol::seed::planar_example();
  const Eigen::Vector4d start(0.0, 0.0, 4.0, -0.2);
  const dcol::ocp::Problem problem =
      dcol::models::planar_obstacles({}, start, Eigen::Vector4d::Zero());
  dcol::SolveOptions o;
  o.grid = {dcol::transcription::Scheme::kHermiteSimpsonSeparated,
            dcol::transcription::Mesh::uniform(40)};
  o.solver.tolerance = 1e-10;
  o.solver.constraint_tolerance = 1e-10;
  const auto sol = dcol::solve(problem, o);
  ASSERT_TRUE(sol.succeeded()) << sol.message;
  const double exact = dcol::seed::unconstrained_return_time(p.start, p.target, p.accel_bound);
  EXPECT_NEAR(exact, 3.81, 5e-3);
  // The y axis switches inside an interval, which separated Hermite-Simpson's quadratic controls
  // cannot follow exactly: the discrete optimum lies a little off (measured 1.1e-5 below at 40
  // intervals).
  std::printf("[ obstacle-free ] optimum %.8f s, return function %.8f s\n", sol.objective, exact);
  EXPECT_NEAR(sol.objective, exact, 1e-4);
}

}  // namespace
