// The seeder with obstacles: exact clearance against dense sampling, the dynamic obstacle shadow
// and the tangent member, the constrained return function, the pseudo-return-function seeder on
// the paper's example and on random fields, and elliptic obstacles through the inertia
// transform. Every trajectory is checked densely (not only at nodes) for collisions, control
// bounds, continuity and the target. Tolerances are stated where they are used.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "dcol/core/error.hpp"
#include "dcol/seed/clearance.hpp"
#include "dcol/seed/constrained_return.hpp"
#include "dcol/seed/inertia_transform.hpp"
#include "dcol/seed/obstacle_shadow.hpp"
#include "dcol/seed/planar_example.hpp"
#include "dcol/seed/pseudo_return.hpp"
#include "dcol/seed/return_family.hpp"

namespace {

using dcol::InputError;
using dcol::VectorXd;
using dcol::seed::Circle;
using dcol::seed::ControlSegment;
using dcol::seed::Extremal;
using dcol::seed::PlanarProblem;
using dcol::seed::ReturnFamily;
using dcol::seed::SeedOptions;
using dcol::seed::SeedResult;
using dcol::seed::SeedStatus;
using dcol::seed::State;
using dcol::seed::Trajectory;
using Eigen::Vector2d;

constexpr double kPi = 3.14159265358979323846;

// Dense checks: collision depth > 1e-8 is a collision (the seeder's contact tolerance is 1e-9);
// controls may exceed their bound by 1e-9 relative; the target must be met to 1e-8; position and
// velocity must be continuous at every segment junction to 1e-9.
constexpr double kCollisionTolerance = 1e-8;
constexpr double kBoundTolerance = 1e-9;
constexpr double kTargetTolerance = 1e-8;
constexpr int kDenseSamples = 20000;

State planar(Vector2d p, Vector2d v) {
  return {p, v};
}

struct Dense {
  double min_clearance = std::numeric_limits<double>::infinity();
  double max_control_ratio = 0.0;
  double max_junction_gap = 0.0;
};

Dense dense_check(const Trajectory& t, const std::vector<Circle>& obstacles,
                  const Vector2d& bound) {
  Dense d;
  const auto visit = [&](double time) {
    const auto s = t.sample(time);
    for (const Circle& c : obstacles) {
      d.min_clearance = std::min(d.min_clearance, c.distance(s.position));
    }
    for (int i = 0; i < 2; ++i) {
      d.max_control_ratio = std::max(d.max_control_ratio, std::abs(s.control[i]) / bound[i]);
    }
  };
  for (int j = 0; j <= kDenseSamples; ++j) visit(t.duration() * j / kDenseSamples);
  for (Eigen::Index i = 0; i < t.segment_count(); ++i) {
    // Densely again inside every segment, whatever its length.
    const double t0 = t.segment_start_time(i);
    const double h = dcol::seed::segment_duration(t.segment(i));
    for (int j = 0; j <= 500; ++j) visit(t0 + h * j / 500.0);
    if (i + 1 < t.segment_count()) {
      const State e = dcol::seed::segment_end_state(t.segment(i));
      const State s = dcol::seed::segment_start_state(t.segment(i + 1));
      d.max_junction_gap = std::max(
          {d.max_junction_gap, (e.position - s.position).norm(), (e.velocity - s.velocity).norm()});
    }
  }
  return d;
}

void expect_valid(const PlanarProblem& p, const SeedResult& r, bool complete) {
  const Dense d = dense_check(r.trajectory, p.obstacles, p.accel_bound);
  EXPECT_GE(d.min_clearance, -kCollisionTolerance);
  EXPECT_LE(d.max_control_ratio, 1.0 + kBoundTolerance);
  EXPECT_LE(d.max_junction_gap, 1e-9);
  EXPECT_LT((r.trajectory.start_state().position - p.start.position).norm(), 1e-15);
  if (complete) {
    const State e = r.trajectory.end_state();
    EXPECT_LT((e.position - p.target.position).norm(), kTargetTolerance);
    EXPECT_LT((e.velocity - p.target.velocity).norm(), kTargetTolerance);
  }
}

// A random planar family member with a moving target, for the geometry checks.
ControlSegment random_member(std::mt19937& rng) {
  std::uniform_real_distribution<double> pos(-3.0, 3.0);
  std::uniform_real_distribution<double> vel(-1.5, 1.5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const State from = planar({pos(rng), pos(rng)}, {vel(rng), vel(rng)});
  const State to = planar({pos(rng), pos(rng)}, {vel(rng), vel(rng)});
  const ReturnFamily f(from, to, Vector2d(0.5 + unit(rng), 0.5 + unit(rng)));
  return f.member(unit(rng));
}

TEST(Clearance, ExactAgainstDenseSampling) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> pos(-3.0, 3.0);
  std::uniform_real_distribution<double> rad(0.2, 1.5);
  int entered = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const ControlSegment seg = random_member(rng);
    const dcol::seed::ParabolicPath path(seg);
    const Circle c{Vector2d(pos(rng), pos(rng)), rad(rng)};
    double sampled = std::numeric_limits<double>::infinity();
    double first_inside = -1.0;
    const int n = 20000;
    for (int j = 0; j <= n; ++j) {
      const double t = seg.duration() * j / n;
      const double d = c.distance(seg.sample(t).position);
      sampled = std::min(sampled, d);
      if (first_inside < 0.0 && d < -1e-6) first_inside = t;
    }
    const auto exact = path.clearance(c);
    // The exact minimum is never above a sample (1e-12), and samples 1/20000 of the motion apart
    // miss it by at most 1e-3 here.
    EXPECT_LE(exact.distance, sampled + 1e-12);
    EXPECT_GE(exact.distance, sampled - 1e-3);
    EXPECT_NEAR(c.distance(seg.sample(exact.time).position), exact.distance, 1e-9);
    const auto entry = path.first_entry(c, 1e-9);
    if (exact.distance > 1e-9) {
      EXPECT_FALSE(entry.has_value());
    }
    if (first_inside >= 0.0) {
      ++entered;
      ASSERT_TRUE(entry.has_value());
      // The entry is where the depth first reaches the tolerance (or t = 0 for a path that
      // starts inside), before any deeper sample.
      if (c.distance(seg.sample(0.0).position) < -1e-9) {
        EXPECT_EQ(*entry, 0.0);
      } else {
        EXPECT_NEAR(c.distance(seg.sample(*entry).position), -1e-9, 1e-8);
      }
      EXPECT_LE(*entry, first_inside + 1e-12);
    }
  }
  EXPECT_GT(entered, 20);
}

TEST(Clearance, ArcAgainstDenseSampling) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> pos(-2.0, 2.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const double r = 0.3 + unit(rng);
    const double length = unit(rng) * 2.0 * kPi * r;
    const double v1 = 0.1 + unit(rng);
    const dcol::seed::ArcSegment arc(Vector2d(pos(rng), pos(rng)), r, pos(rng), v1, 0.1 + unit(rng),
                                     length, trial % 2 == 0 ? 1 : -1);
    const Circle c{Vector2d(pos(rng), pos(rng)), 0.2 + unit(rng)};
    double sampled = std::numeric_limits<double>::infinity();
    for (int j = 0; j <= 20000; ++j) {
      sampled = std::min(sampled, c.distance(arc.sample(arc.duration() * j / 20000).position));
    }
    const auto exact = dcol::seed::clearance(arc, c);
    EXPECT_LE(exact.distance, sampled + 1e-12);
    EXPECT_GE(exact.distance, sampled - 1e-3);
    EXPECT_NEAR(c.distance(arc.sample(exact.time).position), exact.distance, 1e-9);
  }
}

TEST(Shadow, ExampleObstaclesAndTangentMember) {
  const PlanarProblem p = dcol::seed::planar_example();
  const ReturnFamily family(p.start, p.target, p.accel_bound);
  // Obstacle 0 is centred on the straight path and in the shadow; a far one is not.
  EXPECT_TRUE(dcol::seed::in_dynamic_shadow(family, p.obstacles[0]));
  EXPECT_FALSE(dcol::seed::in_dynamic_shadow(family, Circle{Vector2d(5.0, 5.0), 1.0}));
  // Extremal 1 bulges to +x by a T^2 / 16 = 0.907 at T/2: a small circle there meets only it.
  const double t_half = 0.5 * family.time();
  const Vector2d bulge = family.extremal(Extremal::kPlusMinusPlus).sample(t_half).position;
  const Circle side{bulge + Vector2d(0.1, 0.0), 0.2};
  const auto hits1 =
      dcol::seed::intersected_obstacles(family.extremal(Extremal::kPlusMinusPlus), {side});
  const auto hits2 =
      dcol::seed::intersected_obstacles(family.extremal(Extremal::kMinusPlusMinus), {side});
  EXPECT_EQ(hits1.size(), 1u);
  EXPECT_TRUE(hits2.empty());
  EXPECT_FALSE(dcol::seed::in_dynamic_shadow(family, side));
  const auto tangent = dcol::seed::tangent_member(family, side);
  ASSERT_TRUE(tangent.has_value());
  EXPECT_GT(tangent->lambda, 0.0);
  EXPECT_LT(tangent->lambda, 1.0);
  // Just touches: the densely sampled minimum distance lies in [-1e-8, 1e-5].
  double closest = std::numeric_limits<double>::infinity();
  for (int j = 0; j <= 200000; ++j) {
    closest =
        std::min(closest, side.distance(tangent->path.sample(family.time() * j / 200000).position));
  }
  EXPECT_GE(closest, -kCollisionTolerance);
  EXPECT_LE(closest, 1e-5);
  EXPECT_LT(side.distance(tangent->path.sample(tangent->touch_time).position), 1e-8);
  // The grid version finds the same tangency (the single boundary between free and blocked).
  const auto all = dcol::seed::tangent_members(family, side);
  ASSERT_EQ(all.size(), 1u);
  EXPECT_NEAR(all[0].lambda, tangent->lambda, 1e-9);
  // A free member keeps away from the side circle and still arrives at T.
  const auto free = dcol::seed::free_member(family, {side});
  ASSERT_TRUE(free.has_value());
  EXPECT_LT(free->lambda, tangent->lambda);
  EXPECT_NEAR(free->path.duration(), family.time(), 1e-12);
}

TEST(ConstrainedReturn, ExampleFirstObstacle) {
  const PlanarProblem p = dcol::seed::planar_example();
  const Circle& ob = p.obstacles[0];
  const double t_free = dcol::seed::unconstrained_return_time(p.start, p.target, p.accel_bound);
  const auto right =
      dcol::seed::constrained_return_candidates(p.start, p.target, p.accel_bound, ob, 1);
  const auto left =
      dcol::seed::constrained_return_candidates(p.start, p.target, p.accel_bound, ob, -1);
  ASSERT_FALSE(right.empty());
  ASSERT_FALSE(left.empty());
  // Mirror detours: equal times (1e-7) and mirrored junctions.
  EXPECT_NEAR(right[0].time, left[0].time, 1e-7);
  EXPECT_NEAR(right[0].s1, -left[0].s1, 1e-4);
  const auto best = dcol::seed::constrained_return(p.start, p.target, p.accel_bound, ob);
  ASSERT_TRUE(best.has_value());
  EXPECT_GT(best->time, t_free);
  EXPECT_NEAR(best->time, best->tau1 + best->tau2 + best->tau3, 1e-12);
  // The cost function at the junctions is the time (1e-12).
  const double cost =
      dcol::seed::constrained_cost(p.start, p.target, p.accel_bound, best->arc_circle,
                                   best->direction, best->s1, best->speed1, best->s2, best->speed2);
  EXPECT_NEAR(cost, best->time, 1e-12);
  // Within the speed bound sqrt(a r).
  EXPECT_LE(std::max(best->speed1, best->speed2),
            dcol::seed::arc_speed_limit(p.accel_bound, ob.radius) * (1.0 + 1e-12));
  // The trajectory: collision-free, within bounds, at the target.
  SeedResult wrapped;
  wrapped.trajectory = best->trajectory();
  PlanarProblem alone = p;
  alone.obstacles = {ob};
  expect_valid(alone, wrapped, true);
  EXPECT_NEAR(wrapped.trajectory.duration(), best->time, 1e-12);
  // Local optimality: no random feasible perturbation of the junctions is better by > 1e-9.
  std::mt19937 rng(9);
  std::normal_distribution<double> step(0.0, 1.0);
  for (int k = 0; k < 2000; ++k) {
    const double scale = std::pow(10.0, -2.0 - 2.0 * (k % 3));
    const double c = dcol::seed::constrained_cost(
        p.start, p.target, p.accel_bound, best->arc_circle, best->direction,
        best->s1 + scale * step(rng), best->speed1 + scale * step(rng),
        best->s2 + scale * step(rng), best->speed2 + scale * step(rng));
    EXPECT_GE(c, best->time - 1e-9);
  }
  // A coarse brute-force grid over constant-speed arcs never beats the search (1e-9).
  const double v_max = dcol::seed::arc_speed_limit(p.accel_bound, ob.radius);
  double grid_best = std::numeric_limits<double>::infinity();
  for (int dir : {1, -1}) {
    for (int i = 0; i < 120; ++i) {
      const double s1 = ob.radius * 2.0 * kPi * i / 120;
      for (int j = 0; j <= 60; ++j) {
        const double s2 = s1 + dir * ob.radius * kPi * j / 60;
        for (double f : {0.25, 0.5, 0.75, 1.0}) {
          grid_best = std::min(
              grid_best, dcol::seed::constrained_cost(p.start, p.target, p.accel_bound, Circle{ob},
                                                      dir, s1, f * v_max, s2, f * v_max));
        }
      }
    }
  }
  EXPECT_GE(grid_best, best->time - 1e-9);
  // Infeasible junctions cost +infinity: too fast, or out of order.
  EXPECT_TRUE(std::isinf(dcol::seed::constrained_cost(p.start, p.target, p.accel_bound, ob, 1, 0.0,
                                                      2.0 * v_max, 0.5, 0.5)));
  EXPECT_TRUE(std::isinf(
      dcol::seed::constrained_cost(p.start, p.target, p.accel_bound, ob, 1, 0.5, 0.5, 0.0, 0.5)));
}

TEST(ConstrainedReturn, UnequalBoundsUseTheSmaller) {
  PlanarProblem p = dcol::seed::planar_example();
  p.accel_bound = Vector2d(1.0, 0.6);
  const Circle& ob = p.obstacles[0];
  EXPECT_NEAR(dcol::seed::arc_speed_limit(p.accel_bound, ob.radius), std::sqrt(0.6 * ob.radius),
              1e-15);
  const auto best = dcol::seed::constrained_return(p.start, p.target, p.accel_bound, ob);
  ASSERT_TRUE(best.has_value());
  // The whole acceleration on the arc stays within the smaller bound (1e-12).
  EXPECT_LE(best->arc.peak_acceleration(), 0.6 * (1.0 + 1e-12));
  SeedResult wrapped;
  wrapped.trajectory = best->trajectory();
  PlanarProblem alone = p;
  alone.obstacles = {ob};
  expect_valid(alone, wrapped, true);
}

TEST(Seeder, NoObstaclesGivesTheAnalyticMinimumTime) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> pos(-4.0, 4.0);
  std::uniform_real_distribution<double> vel(-1.0, 1.0);
  std::uniform_real_distribution<double> acc(0.5, 2.0);
  for (int trial = 0; trial < 50; ++trial) {
    PlanarProblem p;
    p.start = planar({pos(rng), pos(rng)}, {vel(rng), vel(rng)});
    p.target =
        planar({pos(rng), pos(rng)}, trial % 2 ? Vector2d(vel(rng), vel(rng)) : Vector2d::Zero());
    p.accel_bound = Vector2d(acc(rng), acc(rng));
    const double analytic = dcol::seed::unconstrained_return_time(p.start, p.target, p.accel_bound);
    const SeedResult r = dcol::seed::pseudo_return_seed(p);
    ASSERT_TRUE(r.ok());
    // Tolerance 1e-12: the seeder returns one family member, which lasts exactly T.
    EXPECT_NEAR(r.motion_time(), analytic, 1e-12 * (1.0 + analytic));
    ASSERT_EQ(r.steps.size(), 1u);
    EXPECT_EQ(r.steps[0].kind, dcol::seed::SeedStepKind::kFinal);
    // A far obstacle changes nothing.
    p.obstacles = {Circle{Vector2d(50.0, 50.0), 1.0}};
    EXPECT_NEAR(dcol::seed::pseudo_return_seed(p).motion_time(), analytic,
                1e-12 * (1.0 + analytic));
  }
}

TEST(Seeder, PaperExample) {
  const PlanarProblem p = dcol::seed::planar_example();
  ASSERT_EQ(p.obstacles.size(), 3u);
  // The three obstacles do not overlap and keep clear of both end points.
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_GT(p.obstacles[i].distance(p.start.position), 0.0);
    EXPECT_GT(p.obstacles[i].distance(p.target.position), 0.0);
    for (std::size_t j = i + 1; j < 3; ++j) {
      EXPECT_GT((p.obstacles[i].centre - p.obstacles[j].centre).norm(),
                p.obstacles[i].radius + p.obstacles[j].radius);
    }
  }
  const double t_free = dcol::seed::unconstrained_return_time(p.start, p.target, p.accel_bound);
  const SeedResult r = dcol::seed::pseudo_return_seed(p);
  ASSERT_TRUE(r.ok()) << r.message;
  expect_valid(p, r, true);
  EXPECT_TRUE(r.message.empty());
  // The first switching point goes around obstacle 0 (its shadow contains the start).
  ASSERT_GE(r.steps.size(), 2u);
  EXPECT_EQ(r.steps[0].kind, dcol::seed::SeedStepKind::kConstrained);
  EXPECT_EQ(r.steps[0].obstacle, 0);
  EXPECT_EQ(r.steps.back().kind, dcol::seed::SeedStepKind::kFinal);
  // Its motion time: above the obstacle-free 3.81 s, and equal to the single-obstacle
  // constrained return function of obstacle 0 (4.1736 s; tolerance 1e-6), since the right
  // detour then needs only a tangent to obstacle 2 that stays time-optimal.
  const auto alone =
      dcol::seed::constrained_return(p.start, p.target, p.accel_bound, p.obstacles[0]);
  ASSERT_TRUE(alone.has_value());
  EXPECT_GT(r.motion_time(), t_free);
  EXPECT_NEAR(r.motion_time(), alone->time, 1e-6);
  EXPECT_NEAR(r.motion_time(), 4.1736, 1e-3);
  EXPECT_EQ(r.steps[0].direction, 1);  // the right detour
  // Without the look-ahead the tie between the mirror detours goes to the worse one, as in the
  // paper; the look-ahead is never worse.
  SeedOptions greedy;
  greedy.max_lookahead = 0;
  const SeedResult g = dcol::seed::pseudo_return_seed(p, greedy);
  ASSERT_TRUE(g.ok()) << g.message;
  expect_valid(p, g, true);
  EXPECT_GE(g.motion_time(), r.motion_time() - 1e-9);
  EXPECT_NEAR(g.motion_time(), 4.864, 1e-2);
}

PlanarProblem random_field(std::mt19937& rng, int count) {
  std::uniform_real_distribution<double> ux(-3.0, 3.0);
  std::uniform_real_distribution<double> uy(0.6, 7.4);
  std::uniform_real_distribution<double> ur(0.2, 0.7);
  PlanarProblem q;
  q.start = planar({0.0, 8.0}, {0.0, 0.0});
  q.target = planar({0.0, 0.0}, {0.0, 0.0});
  for (int tries = 0; static_cast<int>(q.obstacles.size()) < count && tries < 20000; ++tries) {
    const Circle c{Vector2d(ux(rng), uy(rng)), ur(rng)};
    bool ok = c.distance(q.start.position) > 0.1 && c.distance(q.target.position) > 0.1;
    for (const Circle& o : q.obstacles) {
      ok = ok && (o.centre - c.centre).norm() > o.radius + c.radius + 0.05;
    }
    if (ok) q.obstacles.push_back(c);
  }
  return q;
}

TEST(Seeder, RandomFieldsSucceedOrReportCleanly) {
  std::mt19937 rng(2024);
  int successes = 0;
  int total = 0;
  for (int count : {3, 10, 25}) {
    for (int field = 0; field < 20; ++field) {
      const PlanarProblem q = random_field(rng, count);
      const SeedResult r = dcol::seed::pseudo_return_seed(q);
      ++total;
      SCOPED_TRACE("count " + std::to_string(count) + " field " + std::to_string(field));
      if (r.ok()) {
        ++successes;
        expect_valid(q, r, true);
        EXPECT_GE(r.motion_time(),
                  dcol::seed::unconstrained_return_time(q.start, q.target, q.accel_bound) - 1e-12);
      } else {
        EXPECT_TRUE(r.status == SeedStatus::kBlocked || r.status == SeedStatus::kStepLimit);
        EXPECT_FALSE(r.message.empty());
        expect_valid(q, r, false);  // the part found so far is still clean
      }
      EXPECT_LE(r.steps_used, SeedOptions{}.max_steps);
      EXPECT_LE(r.backtracks, SeedOptions{}.max_backtracks);
    }
  }
  // Measured: all 60 succeed; 90% keeps the test meaningful without pinning one number.
  EXPECT_GE(successes, total * 9 / 10);
}

TEST(Seeder, BoundedWorkAndCleanFailure) {
  const PlanarProblem p = dcol::seed::planar_example();
  SeedOptions tight;
  tight.max_steps = 1;
  tight.max_backtracks = 0;
  const SeedResult r = dcol::seed::pseudo_return_seed(p, tight);
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.status, SeedStatus::kStepLimit);
  EXPECT_FALSE(r.message.empty());
  EXPECT_EQ(r.steps_used, 1);
  expect_valid(p, r, false);
  // A target walled in by a closed ring of (overlapping) obstacles has no path at all: the
  // seeder must give up within its budget with a clean partial result.
  PlanarProblem ring;
  ring.start = planar({0.0, 6.0}, {0.0, 0.0});
  ring.target = planar({0.0, 0.0}, {0.0, 0.0});
  for (int k = 0; k < 16; ++k) {
    const double phi = 2.0 * kPi * k / 16;
    ring.obstacles.push_back({Vector2d(2.0 * std::sin(phi), 2.0 * std::cos(phi)), 0.45});
  }
  const SeedResult w = dcol::seed::pseudo_return_seed(ring);
  EXPECT_FALSE(w.ok());
  EXPECT_FALSE(w.message.empty());
  EXPECT_LE(w.steps_used, SeedOptions{}.max_steps);
  EXPECT_LE(w.backtracks, SeedOptions{}.max_backtracks);
  expect_valid(ring, w, false);
}

TEST(Seeder, InvalidInputThrows) {
  PlanarProblem p = dcol::seed::planar_example();
  PlanarProblem bad = p;
  bad.start.position = Vector2d(0.0, 2.4);  // inside obstacle 0
  EXPECT_THROW(dcol::seed::pseudo_return_seed(bad), InputError);
  bad = p;
  bad.target.position = Vector2d(-0.35, 0.6);  // inside obstacle 1
  EXPECT_THROW(dcol::seed::pseudo_return_seed(bad), InputError);
  bad = p;
  bad.accel_bound = Vector2d(1.0, 0.0);
  EXPECT_THROW(dcol::seed::pseudo_return_seed(bad), InputError);
  bad = p;
  bad.obstacles[1].radius = -1.0;
  EXPECT_THROW(dcol::seed::pseudo_return_seed(bad), InputError);
  bad = p;
  bad.start.velocity = VectorXd::Zero(3);
  EXPECT_THROW(dcol::seed::pseudo_return_seed(bad), InputError);
  SeedOptions o;
  o.member_grid = 1;
  EXPECT_THROW(dcol::seed::pseudo_return_seed(p, o), InputError);
}

TEST(InertiaTransform, EllipticObstacles) {
  Eigen::Matrix2d m;
  m << 1.5, 0.4, 0.4, 0.8;
  const dcol::seed::InertiaTransform transform(m);
  const Vector2d bound(1.0, 1.0);
  // theta-space problem: from (0, 4) at (0, -0.2) to rest at the origin, ellipses on the way.
  const State start = planar({0.0, 4.0}, {0.0, -0.2});
  const State target = planar({0.0, 0.0}, {0.0, 0.0});
  std::vector<dcol::seed::EllipticObstacle> obstacles = {
      {transform, Vector2d(0.0, 2.4), 0.7},
      {transform, Vector2d(-0.9, 0.9), 0.3},
  };
  // The boundary parameterisation lies on the ellipse (level 1, 1e-12), and its state's velocity
  // is d/dt of the point for s' = 0.3 (central differences, 1e-7).
  for (double s : {0.0, 0.4, 1.3, -2.0}) {
    EXPECT_NEAR(obstacles[0].level(obstacles[0].boundary_point(s)), 1.0, 1e-12);
    const double h = 1e-6;
    const Vector2d fd =
        0.3 * (obstacles[0].boundary_point(s + h) - obstacles[0].boundary_point(s - h)) / (2 * h);
    EXPECT_LT((fd - obstacles[0].boundary_state(s, 0.3).velocity).norm(), 1e-7);
  }
  const SeedResult r = dcol::seed::inertia_seed(transform, start, target, bound, obstacles);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_FALSE(r.steps.empty());
  // In theta: outside every ellipse (level >= 1 - 1e-8), u = M theta'' (central differences of
  // the reported theta', tolerance 1e-5), |u_i| <= a_i, and the target reached (1e-8).
  const double T = r.motion_time();
  double min_level = std::numeric_limits<double>::infinity();
  for (int j = 0; j <= kDenseSamples; ++j) {
    const double t = T * j / kDenseSamples;
    const auto s = r.trajectory.sample(t);
    for (const auto& e : obstacles) min_level = std::min(min_level, e.level(s.position));
    EXPECT_LE(s.control.cwiseAbs().maxCoeff(), 1.0 + kBoundTolerance);
  }
  EXPECT_GE(min_level, 1.0 - 1e-8);
  for (double f : {0.13, 0.37, 0.61, 0.89}) {
    const double t = f * T;
    const double h = 1e-6;
    const auto s = r.trajectory.sample(t);
    const Vector2d acc =
        (r.trajectory.sample(t + h).velocity - r.trajectory.sample(t - h).velocity) / (2 * h);
    const Vector2d pos_rate =
        (r.trajectory.sample(t + h).position - r.trajectory.sample(t - h).position) / (2 * h);
    EXPECT_LT((m * acc - s.control).norm(), 1e-5);
    EXPECT_LT((pos_rate - s.velocity).norm(), 1e-5);
  }
  const auto end = r.trajectory.sample(T);
  EXPECT_LT((end.position - target.position).norm(), kTargetTolerance);
  EXPECT_LT((end.velocity - target.velocity).norm(), kTargetTolerance);
  // Without obstacles the time is the unconstrained return time in y (1e-12).
  const SeedResult free = dcol::seed::inertia_seed(transform, start, target, bound, {});
  EXPECT_NEAR(free.motion_time(),
              dcol::seed::unconstrained_return_time(transform.to_seed(start),
                                                    transform.to_seed(target), bound),
              1e-12);
  // A general ellipse is replaced by the smallest enclosing one of this shape: exact for
  // Q = M^T M / r^2, enclosing (level <= 1 + 1e-12 on its boundary, touching somewhere) otherwise.
  const auto same = dcol::seed::EllipticObstacle::enclosing(transform, Vector2d(1.0, 1.0),
                                                            m.transpose() * m / 0.25);
  EXPECT_TRUE(same.exact());
  EXPECT_NEAR(same.radius(), 0.5, 1e-12);
  Eigen::Matrix2d q;
  q << 4.0, 0.0, 0.0, 1.0;
  const auto cover = dcol::seed::EllipticObstacle::enclosing(transform, Vector2d(1.0, 1.0), q);
  EXPECT_FALSE(cover.exact());
  double max_level = 0.0;
  for (int k = 0; k < 3600; ++k) {
    const double phi = 2.0 * kPi * k / 3600;
    const Vector2d onq = Vector2d(1.0, 1.0) + Vector2d(0.5 * std::cos(phi), std::sin(phi));
    max_level = std::max(max_level, cover.level(onq));
  }
  EXPECT_LE(max_level, 1.0 + 1e-12);
  EXPECT_GE(max_level, 1.0 - 1e-5);
  // Obstacles must share the transform; the inertia must be symmetric positive definite.
  const dcol::seed::InertiaTransform other(Eigen::Matrix2d::Identity());
  EXPECT_THROW(dcol::seed::inertia_seed(other, start, target, bound, obstacles), InputError);
  Eigen::Matrix2d not_pd;
  not_pd << 1.0, 2.0, 2.0, 1.0;
  EXPECT_THROW(dcol::seed::InertiaTransform{not_pd}, InputError);
}

}  // namespace
