// The shuttle hull constraint set (models/shuttle_hull.hpp): the hull box and its consistency with
// the spec's wall and mount point, the boundary configurations, a short minimum-energy solve with
// the constraints on (every collocation point off the hull to 1e-6), and a solve started deep
// inside the hull, which must return a status rather than throw or crash.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "dcol/core/error.hpp"
#include "dcol/geometry/body_distance.hpp"
#include "dcol/geometry/point_box_distance.hpp"
#include "dcol/models/shuttle_arm.hpp"
#include "dcol/models/shuttle_hull.hpp"
#include "dcol/models/shuttle_problems.hpp"
#include "dcol/solve.hpp"

namespace {

using dcol::MatrixXd;
using dcol::VectorXd;
using dcol::geometry::BodyDistance;
using dcol::models::ShuttleArm;
using Eigen::Vector3d;

const ShuttleArm& shuttle() {
  static const ShuttleArm arm;
  return arm;
}

VectorXd configuration(const Vector3d& theta) {
  VectorXd q = VectorXd::Zero(9);
  q.tail<3>() = theta;
  return q;
}

TEST(ShuttleHull, BoxContinuesTheWallAndCarriesTheMount) {
  const dcol::models::ShuttleArmParameters& p = shuttle().parameters();
  const dcol::models::ShuttleHullBox hull = dcol::models::shuttle_hull_box(p);
  EXPECT_TRUE(hull.lower.isApprox(Vector3d(-2.5, -18.595, -6.2), 1e-12));
  EXPECT_TRUE(hull.upper.isApprox(Vector3d(2.5, 18.595, 0.3), 1e-12));
  // The mount point lies on the top face; inside the spec's mass cuboid it would be buried.
  EXPECT_DOUBLE_EQ(p.mount_point[2], hull.upper[2]);
  EXPECT_LT(std::abs(p.mount_point[0]), hull.upper[0]);
}

// Beside the hull's side, below the sill, the satellite's row is the spec's wall distance.
TEST(ShuttleHull, SatelliteRowIsTheWallBesideTheSide) {
  dcol::models::ShuttleHullOptions options;
  const BodyDistance distance = dcol::models::shuttle_hull_distance(shuttle(), options);
  BodyDistance::Workspace ws = distance.make_workspace();
  const dcol::models::ShuttleWallDistance wall(shuttle());
  for (const double q3 : shuttle().parameters().table1_q3_initial) {
    const Vector3d q(0.9, 0.4683, q3);
    const Vector3d c = shuttle().satellite_centre(q);
    ASSERT_GT(c[0], 2.5);
    ASSERT_LT(c[2], 0.3);
    const double expected = dcol::geometry::sphere_box_signed_distance(wall.wall, c, 2.0, nullptr);
    EXPECT_NEAR(distance.evaluate(ws, configuration(q), 2).value, expected, 1e-12) << q3;
  }
  // The paper's first start touches the wall to within 0.007 m.
  EXPECT_NEAR(distance.evaluate(ws, configuration(Vector3d(0.9, 0.4683, 2.205)), 2).value, 0.007,
              2e-3);
}

TEST(ShuttleHull, BoundaryConfigurationsAreClear) {
  const BodyDistance distance = dcol::models::shuttle_hull_distance(shuttle());
  BodyDistance::Workspace ws = distance.make_workspace();
  const dcol::models::ShuttleArmParameters& p = shuttle().parameters();
  std::vector<Vector3d> ends = {p.q_final};
  for (const double q3 : p.table1_q3_initial) ends.emplace_back(p.q_initial[0], p.q_initial[1], q3);
  for (const Vector3d& q : ends) {
    for (int k = 0; k < distance.num_pairs(); ++k) {
      EXPECT_GE(distance.evaluate(ws, configuration(q), k).value, 0.0)
          << distance.pair(k).name << " at " << q.transpose();
    }
  }
  // Link 2's root cap is 0.4 m above the top whatever the joints: its row is at most 0.3.
  EXPECT_NEAR(distance.evaluate(ws, configuration(Vector3d(0.3, 0.5, 1.0)), 0).value, 0.3, 1e-12);
}

TEST(ShuttleHull, RejectsBadOptionsAndPhases) {
  dcol::models::ShuttleHullOptions none;
  none.link2 = none.link3 = none.satellite = false;
  EXPECT_THROW(dcol::models::shuttle_hull_distance(shuttle(), none), dcol::InputError);
  dcol::models::ShuttleHullOptions negative;
  negative.link_margin = -0.1;
  EXPECT_THROW(dcol::models::shuttle_hull_distance(shuttle(), negative), dcol::InputError);
  dcol::models::ShuttleHullOptions empty;
  empty.lower = Vector3d(0, 0, 0);
  empty.upper = Vector3d(1, 0, 1);
  EXPECT_THROW(dcol::models::shuttle_hull_distance(shuttle(), empty), dcol::InputError);
  dcol::ocp::Phase phase("p", {"x"}, {"u"}, 0);
  EXPECT_THROW(dcol::models::add_shuttle_hull_constraints(phase, shuttle()), dcol::InputError);
}

// The hull distances at every collocation point (nodes and Hermite-Simpson midpoints).
MatrixXd point_values(const BodyDistance& distance, const dcol::solution::PhaseTrajectory& t) {
  BodyDistance::Workspace ws = distance.make_workspace();
  const int n = static_cast<int>(t.states.cols() + t.mid_states.cols());
  MatrixXd values(distance.num_pairs(), n);
  for (int j = 0; j < n; ++j) {
    const VectorXd x = j < t.states.cols() ? VectorXd(t.states.col(j))
                                           : VectorXd(t.mid_states.col(j - t.states.cols()));
    for (int k = 0; k < distance.num_pairs(); ++k) {
      values(k, j) = distance.evaluate(ws, configuration(x.segment<3>(3)), k).value;
    }
  }
  return values;
}

dcol::SolveOptions short_solve(int intervals, int max_iterations) {
  dcol::SolveOptions options;
  options.grid.mesh = dcol::transcription::Mesh::uniform(intervals);
  options.solver.max_iterations = max_iterations;
  options.verify_by_simulation = false;
  return options;
}

TEST(ShuttleHull, MinimumEnergySolveKeepsTheArmOffTheHull) {
  dcol::models::ShuttleProblemOptions problem_options;
  dcol::ocp::Problem problem = dcol::models::shuttle_min_energy(shuttle(), problem_options);
  dcol::models::add_shuttle_hull_constraints(problem.phase(0), shuttle());
  const dcol::solution::Solution s = dcol::solve(problem, short_solve(10, 400));
  ASSERT_TRUE(s.succeeded()) << s.message;
  const BodyDistance distance = dcol::models::shuttle_hull_distance(shuttle());
  const MatrixXd values = point_values(distance, s.phases[0]);
  EXPECT_GE(values.minCoeff(), -1e-6) << values;
  // The constraint set is the phase's "hull" rows: the transcription's own margins agree.
  int rows = 0;
  for (const dcol::solution::ConstraintMargin& m : s.margins) {
    if (m.name.find("hull") == std::string::npos) continue;
    ++rows;
    EXPECT_GE(m.min_margin_nodes, -1e-6) << m.name;
  }
  EXPECT_EQ(rows, 3);
}

// A guess that drives link 2 below the hull's top, folds link 3 into the hull and buries the
// satellite 3.8 m deep, in the middle of the manoeuvre: evaluation must go on and the solve must
// end with a status.
TEST(ShuttleHull, PenetratingStartDoesNotCrash) {
  dcol::models::ShuttleProblemOptions problem_options;
  dcol::ocp::Problem problem = dcol::models::shuttle_min_energy(shuttle(), problem_options);
  dcol::ocp::Phase& phase = problem.phase(0);
  dcol::models::add_shuttle_hull_constraints(phase, shuttle());
  const dcol::models::ShuttleArmParameters& p = shuttle().parameters();
  const Vector3d buried(0.0, -0.1, 2.8);
  dcol::ocp::Guess guess;
  guess.time = Eigen::Vector3d(0.0, 50.0, 100.0);
  guess.states = MatrixXd::Zero(12, 3);
  guess.states.block<3, 1>(3, 0) = Vector3d(p.q_initial[0], p.q_initial[1], 1.9);
  guess.states.block<3, 1>(3, 1) = buried;
  guess.states.block<3, 1>(3, 2) = p.q_final;
  guess.controls = MatrixXd::Zero(3, 3);
  phase.set_guess(guess);

  const BodyDistance distance = dcol::models::shuttle_hull_distance(shuttle());
  BodyDistance::Workspace ws = distance.make_workspace();
  for (int k = 0; k < 3; ++k) {
    const double v = distance.evaluate(ws, configuration(buried), k).value;
    EXPECT_LT(v, k == 2 ? -3.5 : -0.3) << distance.pair(k).name;
  }
  dcol::solution::Solution s;
  EXPECT_NO_THROW(s = dcol::solve(problem, short_solve(10, 25)));
  EXPECT_NE(s.status, dcol::nlp::SolveStatus::kSolverError) << s.message;
  EXPECT_NE(s.status, dcol::nlp::SolveStatus::kEvaluationError) << s.message;
  EXPECT_GT(s.iterations, 0);
}

}  // namespace
