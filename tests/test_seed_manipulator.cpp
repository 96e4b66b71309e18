// Manipulator seeding on a planar two-link arm defined here with its closed-form dynamics: the
// per-joint acceleration bounds keep the inertia torques within the reserve for any accelerations
// inside them, the rest-to-rest seeds keep the full inverse-dynamics torques M(q) q'' + c(q, q')
// within the limits when evaluated densely along the trajectory, the velocity terms do need the
// reserve (or the time scaling), and the seed starts a torque-limited minimum-time solve.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <variant>
#include <vector>

#include "dcol/core/error.hpp"
#include "dcol/models/validation.hpp"
#include "dcol/seed/guess.hpp"
#include "dcol/seed/joint_bounds.hpp"
#include "dcol/seed/projection.hpp"
#include "dcol/seed/rest_to_rest.hpp"
#include "dcol/solve.hpp"

namespace {

using dcol::MatrixXd;
using dcol::VectorXd;
using dcol::seed::JointAccelerationBounds;
using dcol::seed::JointBoundOptions;
using dcol::seed::JointSynchronisation;
using dcol::seed::ManipulatorLimits;
using dcol::seed::RestToRestOptions;
using dcol::seed::RestToRestSeed;

constexpr double kPi = 3.14159265358979323846;

// Two links in the horizontal plane (no gravity): masses m1, m2, lengths l1, centres of mass at
// lc1, lc2 from the joints, inertias I1, I2 about the centres. With q2 the relative angle:
//   M11 = a + 2 b cos q2,  M12 = d + b cos q2,  M22 = d,
//   a = I1 + I2 + m1 lc1^2 + m2 (l1^2 + lc2^2),  b = m2 l1 lc2,  d = I2 + m2 lc2^2,
//   c1 = -b sin q2 (2 q1' q2' + q2'^2),  c2 = b sin q2 q1'^2.
struct TwoLinkArm {
  double m1 = 2.0, m2 = 1.5, l1 = 1.0, lc1 = 0.5, lc2 = 0.45, I1 = 0.2, I2 = 0.1;
  double a() const { return I1 + I2 + m1 * lc1 * lc1 + m2 * (l1 * l1 + lc2 * lc2); }
  double b() const { return m2 * l1 * lc2; }
  double d() const { return I2 + m2 * lc2 * lc2; }

  MatrixXd mass(const VectorXd& q) const {
    MatrixXd m(2, 2);
    const double c = std::cos(q[1]);
    m << a() + 2 * b() * c, d() + b() * c, d() + b() * c, d();
    return m;
  }
  VectorXd bias(const VectorXd& q, const VectorXd& dq) const {
    const double h = b() * std::sin(q[1]);
    return Eigen::Vector2d(-h * (2 * dq[0] * dq[1] + dq[1] * dq[1]), h * dq[0] * dq[0]);
  }
  VectorXd torque(const VectorXd& q, const VectorXd& dq, const VectorXd& ddq) const {
    return mass(q) * ddq + bias(q, dq);
  }

  // Forward dynamics for the collocation: states (q1, dq1, q2, dq2), controls (tau1, tau2).
  struct Dynamics {
    double a, b, d;
    template <class T>
    void operator()(const dcol::VecIn<T>& x, const dcol::VecIn<T>& u, const dcol::VecIn<T>&,
                    const T&, dcol::VecOut<T>& dx) const {
      using std::cos;
      using std::sin;
      const T c = cos(x[2]);
      const T h = b * sin(x[2]);
      const T m11 = a + 2.0 * b * c, m12 = d + b * c;
      const T r1 = u[0] + h * (2.0 * x[1] * x[3] + x[3] * x[3]);
      const T r2 = u[1] - h * x[1] * x[1];
      const T det = m11 * d - m12 * m12;
      dx[0] = x[1];
      dx[1] = (d * r1 - m12 * r2) / det;
      dx[2] = x[3];
      dx[3] = (m11 * r2 - m12 * r1) / det;
    }
  };
  Dynamics dynamics() const { return {a(), b(), d()}; }
};

ManipulatorLimits limits(const TwoLinkArm& arm) {
  ManipulatorLimits l;
  l.mass_matrix = [arm](const VectorXd& q) { return arm.mass(q); };
  l.joint_lower = Eigen::Vector2d(-kPi, -2.5);
  l.joint_upper = Eigen::Vector2d(kPi, 2.5);
  l.torque_limit = Eigen::Vector2d(10.0, 4.0);
  return l;
}

// The largest |tau_i| / tau_max_i along a trajectory, densely in time (and at every switch).
double peak_torque_ratio(const TwoLinkArm& arm, const ManipulatorLimits& l,
                         const dcol::seed::Trajectory& t) {
  double worst = 0.0;
  std::vector<double> times;
  constexpr int kDense = 4000;
  for (int j = 0; j <= kDense; ++j) times.push_back(t.duration() * j / kDense);
  const auto& seg = std::get<dcol::seed::ControlSegment>(t.segment(0));
  for (double b : seg.breakpoints()) {
    times.push_back(std::max(0.0, b - 1e-12));
    times.push_back(b);
  }
  for (double time : times) {
    const dcol::seed::Sample s = t.sample(time);
    const VectorXd tau = arm.torque(s.position, s.velocity, s.control);
    worst = std::max(worst, tau.cwiseAbs().cwiseQuotient(l.torque_limit).maxCoeff());
  }
  return worst;
}

TEST(JointBounds, AnyAccelerationWithinTheBoundsKeepsTheInertiaTorquesWithinTheReserve) {
  const TwoLinkArm arm;
  const ManipulatorLimits l = limits(arm);
  const JointAccelerationBounds b = dcol::seed::joint_acceleration_bounds(l);
  ASSERT_EQ(b.acceleration.size(), 2);
  EXPECT_GT(b.acceleration.minCoeff(), 0.0);
  const double rho = JointBoundOptions{}.velocity_reserve;
  EXPECT_NEAR(b.inertia_load.maxCoeff(), 1.0 - rho, 1e-12);
  // The worst acceleration for row i is a_j sign(M_ij): the row sum of |M_ij| a_j. Sampled far
  // more densely than the bound's own 17 x 17 grid, at random points of the joint box.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> q1(l.joint_lower[0], l.joint_upper[0]);
  std::uniform_real_distribution<double> q2(l.joint_lower[1], l.joint_upper[1]);
  double worst = 0.0;
  const Eigen::Matrix2d per_torque = l.torque_limit.cwiseInverse().asDiagonal();
  for (int k = 0; k < 20000; ++k) {
    const Eigen::Matrix2d m = arm.mass(Eigen::Vector2d(q1(rng), q2(rng)));
    const Eigen::Vector2d a = b.acceleration;
    worst = std::max(worst, (per_torque * m.cwiseAbs() * a).maxCoeff());
  }
  std::printf(
      "[ bounds ] a = (%.4f, %.4f) rad/s^2; worst inertia torque %.4f of the limit "
      "(allowed %.2f)\n",
      b.acceleration[0], b.acceleration[1], worst, 1.0 - rho);
  EXPECT_LE(worst, 1.0 - rho);
  // Not vacuous: the bound is reached up to the sampling margin.
  EXPECT_GE(worst, (1.0 - rho) / JointBoundOptions{}.sampling.margin * (1.0 - 1e-3));

  // The row-by-row bound a_i = tau_i / max_q sum_j |M_ij| is not enough for this arm: joint 1's
  // row sees joint 2's larger acceleration (M does not depend on q1).
  VectorXd row = VectorXd::Zero(2);
  for (int i = 0; i <= 200; ++i) {
    const VectorXd q = Eigen::Vector2d(0.0, l.joint_lower[1] + 5.0 * i / 200.0);
    row = row.cwiseMax(arm.mass(q).cwiseAbs().rowwise().sum());
  }
  const VectorXd naive = l.torque_limit.cwiseQuotient(row);
  double naive_worst = 0.0;
  for (int i = 0; i <= 200; ++i) {
    const VectorXd q = Eigen::Vector2d(0.0, l.joint_lower[1] + 5.0 * i / 200.0);
    naive_worst = std::max(
        naive_worst, (arm.mass(q).cwiseAbs() * naive).cwiseQuotient(l.torque_limit).maxCoeff());
  }
  EXPECT_GT(naive_worst, 1.05);
}

TEST(JointBounds, RestToRestTorquesStayWithinTheLimitsWithTheVelocityTerms) {
  const TwoLinkArm arm;
  const ManipulatorLimits l = limits(arm);
  const JointAccelerationBounds b = dcol::seed::joint_acceleration_bounds(l);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> q1(l.joint_lower[0], l.joint_upper[0]);
  std::uniform_real_distribution<double> q2(l.joint_lower[1], l.joint_upper[1]);
  double overall = 0.0;
  double fastest = 1.0;
  int scaled = 0;
  for (JointSynchronisation sync :
       {JointSynchronisation::kScaledBangBang, JointSynchronisation::kFamilyMember}) {
    for (int k = 0; k < 40; ++k) {
      SCOPED_TRACE(k);
      const VectorXd start = Eigen::Vector2d(q1(rng), q2(rng));
      const VectorXd goal = Eigen::Vector2d(q1(rng), q2(rng));
      RestToRestOptions o;
      o.synchronisation = sync;
      const RestToRestSeed s = dcol::seed::rest_to_rest_seed(l, b, start, goal, o);
      const dcol::seed::State end = s.trajectory.end_state();
      EXPECT_LT((s.trajectory.start_state().position - start).norm(), 1e-15);
      EXPECT_LT((end.position - goal).norm(), 1e-9);
      EXPECT_LT(end.velocity.norm(), 1e-9);
      EXPECT_NEAR(s.trajectory.duration(), s.time, 1e-12);
      // The slowest joint's bang-bang time at the bounds used.
      const VectorXd d = (goal - start).cwiseAbs();
      const double bang_bang = (2.0 * d.cwiseQuotient(s.acceleration).cwiseSqrt()).maxCoeff();
      EXPECT_NEAR(s.time, bang_bang, 1e-9 * bang_bang);
      EXPECT_LE(s.acceleration[0], b.acceleration[0]);
      EXPECT_TRUE(s.torque_limits_met());
      scaled += s.time_scale > 1.0;
      const double peak = peak_torque_ratio(arm, l, s.trajectory);
      EXPECT_LE(peak, 1.0 + 1e-9);
      // The bound the seeder reports covers what the dynamics do.
      EXPECT_LE(peak, s.torque_ratio.maxCoeff() + 1e-9);
      overall = std::max(overall, peak);
      // Shortened until the bound meets the limit: faster, and still within the limits.
      o.speed_up = true;
      const RestToRestSeed quick = dcol::seed::rest_to_rest_seed(l, b, start, goal, o);
      EXPECT_LE(quick.time, s.time * (1.0 + 1e-12));
      EXPECT_NEAR(quick.torque_ratio.maxCoeff(), 1.0, 1e-6);
      EXPECT_LE(peak_torque_ratio(arm, l, quick.trajectory), 1.0 + 1e-9);
      fastest = std::max(fastest, s.time / quick.time);
    }
  }
  std::printf(
      "[ rest to rest ] 80 motions: peak |tau_i| / tau_max_i = %.4f; %d slowed by the "
      "time scale; speed_up shortens them by up to a factor %.3f\n",
      overall, scaled, fastest);
  EXPECT_GT(overall, 0.6);  // the bounds are used, not squandered
}

TEST(JointBounds, TheVelocityTermsNeedTheReserveOrTheTimeScale) {
  const TwoLinkArm arm;
  const ManipulatorLimits l = limits(arm);
  JointBoundOptions none;
  none.velocity_reserve = 0.0;
  const JointAccelerationBounds b = dcol::seed::joint_acceleration_bounds(l, none);
  // Without a reserve and without time scaling, the inertia torques alone respect the limits, but
  // the Coriolis and centrifugal torques in mid-motion break them on some motions.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> q1(l.joint_lower[0], l.joint_upper[0]);
  std::uniform_real_distribution<double> q2(l.joint_lower[1], l.joint_upper[1]);
  RestToRestOptions unscaled;
  unscaled.allow_time_scaling = false;
  double worst = 0.0;
  VectorXd start, goal;
  int flagged = 0, violating = 0;
  for (int k = 0; k < 300; ++k) {
    const VectorXd s = Eigen::Vector2d(q1(rng), q2(rng));
    const VectorXd g = Eigen::Vector2d(q1(rng), q2(rng));
    const RestToRestSeed fast = dcol::seed::rest_to_rest_seed(l, b, s, g, unscaled);
    const double peak = peak_torque_ratio(arm, l, fast.trajectory);
    violating += peak > 1.0;
    // Every violation is flagged by the seeder's own bound.
    if (peak > 1.0) {
      EXPECT_FALSE(fast.torque_limits_met());
      flagged += !fast.torque_limits_met();
    }
    if (peak > worst) {
      worst = peak;
      start = s;
      goal = g;
    }
  }
  EXPECT_GT(worst, 1.2);
  EXPECT_EQ(flagged, violating);

  const RestToRestSeed fast = dcol::seed::rest_to_rest_seed(l, b, start, goal, unscaled);
  const RestToRestSeed slowed = dcol::seed::rest_to_rest_seed(l, b, start, goal);
  EXPECT_GT(slowed.time_scale, 1.0);
  EXPECT_NEAR(slowed.time, fast.time * slowed.time_scale, 1e-9 * slowed.time);
  const double slowed_peak = peak_torque_ratio(arm, l, slowed.trajectory);
  EXPECT_LE(slowed_peak, 1.0 + 1e-9);
  const RestToRestSeed reserved =
      dcol::seed::rest_to_rest_seed(l, dcol::seed::joint_acceleration_bounds(l), start, goal);
  const double reserved_peak = peak_torque_ratio(arm, l, reserved.trajectory);
  EXPECT_LE(reserved_peak, 1.0 + 1e-9);
  std::printf(
      "[ velocity terms ] no reserve, no time scale: %d of 300 motions break a limit, "
      "worst peak %.3f in %.3f s; time-scaled by %.3f: peak %.3f in %.3f s; default "
      "reserve: peak %.3f in %.3f s (time scale %.3f)\n",
      violating, worst, fast.time, slowed.time_scale, slowed_peak, slowed.time, reserved_peak,
      reserved.time, reserved.time_scale);
}

TEST(JointBounds, BadInputThrows) {
  const TwoLinkArm arm;
  ManipulatorLimits l = limits(arm);
  JointBoundOptions o;
  o.velocity_reserve = 1.0;
  EXPECT_THROW(dcol::seed::joint_acceleration_bounds(l, o), dcol::InputError);
  ManipulatorLimits open = l;
  open.joint_upper[0] = dcol::ocp::kInf;
  EXPECT_THROW(dcol::seed::joint_acceleration_bounds(open), dcol::InputError);
  ManipulatorLimits weak = l;
  weak.torque_limit[1] = 0.0;
  EXPECT_THROW(dcol::seed::joint_acceleration_bounds(weak), dcol::InputError);
  ManipulatorLimits wrong = l;
  wrong.mass_matrix = [](const VectorXd&) { return MatrixXd::Identity(3, 3); };
  EXPECT_THROW(dcol::seed::joint_acceleration_bounds(wrong), dcol::InputError);
  const JointAccelerationBounds b = dcol::seed::joint_acceleration_bounds(l);
  EXPECT_THROW(dcol::seed::rest_to_rest_seed(l, b, Eigen::Vector2d(0, 3.0), Eigen::Vector2d(0, 0)),
               dcol::InputError);
  EXPECT_THROW(dcol::seed::rest_to_rest_seed(l, b, VectorXd::Zero(3), VectorXd::Zero(3)),
               dcol::InputError);
  const RestToRestSeed idle =
      dcol::seed::rest_to_rest_seed(l, b, Eigen::Vector2d(0.5, 0.5), Eigen::Vector2d(0.5, 0.5));
  EXPECT_EQ(idle.time, 0.0);
  EXPECT_EQ(idle.trajectory.segment_count(), 0);
}

// The seed as the start of the torque-limited minimum-time problem: states (q1, dq1, q2, dq2),
// controls the torques, seeded through joint_torques(). The seed is a feasible motion of the true
// dynamics within the limits, so the optimum is no slower.
TEST(JointBounds, TheSeedStartsATorqueLimitedMinimumTimeSolve) {
  const TwoLinkArm arm;
  const ManipulatorLimits l = limits(arm);
  const VectorXd start = Eigen::Vector2d(-1.2, 0.4);
  const VectorXd goal = Eigen::Vector2d(1.0, -0.8);
  const RestToRestSeed s =
      dcol::seed::rest_to_rest_seed(l, dcol::seed::joint_acceleration_bounds(l), start, goal);
  ASSERT_GT(s.time, 0.0);

  auto make_problem = [&] {
    dcol::ocp::Problem problem;
    auto& phase = problem.add_phase("move", {"q1", "dq1", "q2", "dq2"}, {"tau1", "tau2"});
    phase.set_dynamics(arm.dynamics())
        .set_mayer(dcol::models::FinalTime{})
        .set_control_bounds(-l.torque_limit, l.torque_limit)
        .fix_initial_state(Eigen::Vector4d(start[0], 0, start[1], 0))
        .fix_final_state(Eigen::Vector4d(goal[0], 0, goal[1], 0))
        .set_initial_time(0.0)
        .set_final_time_bounds(0.05, 20.0, 2.0);
    return problem;
  };
  dcol::SolveOptions options;
  options.grid = {dcol::transcription::Scheme::kHermiteSimpsonSeparated,
                  dcol::transcription::Mesh::uniform(40)};
  options.solver = dcol::seed::seeded_solver_options();
  options.verify_by_simulation = false;
  options.check_between_nodes = false;

  dcol::ocp::Problem seeded = make_problem();
  dcol::seed::GuessMap map;
  map.states = {"q1", "dq1", "q2", "dq2"};
  map.controls = {"tau1", "tau2"};
  map.control_function = dcol::seed::joint_torques(
      [arm](const VectorXd& q) { return arm.mass(q); },
      [arm](const VectorXd& q, const VectorXd& dq) { return arm.bias(q, dq); });
  dcol::seed::GuessSampling sampling;
  sampling.mesh = options.grid.mesh;
  const dcol::ocp::Guess g = dcol::seed::apply_seed(seeded.phase(0), s.trajectory, map, sampling);
  // The guessed torques are the inverse dynamics of the seed: within the limits.
  for (Eigen::Index j = 0; j < g.time.size(); ++j) {
    const dcol::seed::Sample smp = s.trajectory.sample(g.time[j]);
    EXPECT_LT((g.controls.col(j) - arm.torque(smp.position, smp.velocity, smp.control)).norm(),
              1e-12);
    EXPECT_LE(g.controls.col(j).cwiseAbs().cwiseQuotient(l.torque_limit).maxCoeff(), 1.0 + 1e-9);
  }
  const auto from_seed = dcol::solve(seeded, options);
  ASSERT_TRUE(from_seed.succeeded()) << from_seed.message;
  const auto from_line = dcol::solve(make_problem(), options);
  std::printf(
      "[ arm ] seed %.4f s (time scale %.3f); optimum %.4f s, %d iterations from the seed, "
      "%d from a straight line (%s)\n",
      s.time, s.time_scale, from_seed.objective, from_seed.iterations, from_line.iterations,
      dcol::nlp::to_string(from_line.status));
  RestToRestOptions quick;
  quick.speed_up = true;
  const RestToRestSeed fast = dcol::seed::rest_to_rest_seed(
      l, dcol::seed::joint_acceleration_bounds(l), start, goal, quick);
  std::printf("[ arm ] with speed_up the seed takes %.4f s\n", fast.time);
  EXPECT_LE(from_seed.objective, fast.time * (1.0 + 1e-6));
  EXPECT_LE(from_seed.objective, s.time * (1.0 + 1e-6));
  // The conservative bounds cost time: the optimum uses the torques fully.
  EXPECT_LT(from_seed.objective, s.time);
}

}  // namespace
