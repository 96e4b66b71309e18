// The seeder's unconstrained mathematics: the one-axis return function against a brute-force
// search over switch times, the arrival-time gaps, the two-switch extremals, the family between
// them, and the trajectory type. Tolerances are stated where they are used.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "dcol/core/error.hpp"
#include "dcol/seed/axis_return.hpp"
#include "dcol/seed/return_family.hpp"
#include "dcol/seed/trajectory.hpp"

namespace {

using dcol::InputError;
using dcol::VectorXd;
using dcol::seed::AxisCase;
using dcol::seed::AxisProfile;
using dcol::seed::ControlSegment;
using dcol::seed::Extremal;
using dcol::seed::ReturnFamily;
using dcol::seed::State;

constexpr double kInf = std::numeric_limits<double>::infinity();

// End state of a piecewise-constant control, integrated here rather than through AxisProfile.
struct End {
  double x;
  double v;
};
End integrate(double x, double v, const std::vector<std::pair<double, double>>& pieces) {
  for (const auto& [h, u] : pieces) {
    x += v * h + 0.5 * u * h * h;
    v += u * h;
  }
  return {x, v};
}

// Brute force: scan the first arc's length t1 on a fine grid for both sign orders; t2 follows
// from the end velocity; sign changes of the position residual are refined by bisection. The
// smallest t1 + t2 that reaches the target is the minimum time over one-switch controls.
double brute_force_min_time(double x, double v, double xf, double vf, double a, double t_max) {
  double best = kInf;
  for (double u1 : {a, -a}) {
    const auto t2_of = [&](double t1) { return (v + u1 * t1 - vf) / u1; };
    const auto residual = [&](double t1) {
      return integrate(x, v, {{t1, u1}, {t2_of(t1), -u1}}).x - xf;
    };
    const int n = 20000;
    double prev_t = 0.0;
    double prev_r = residual(0.0);
    if (t2_of(0.0) >= 0.0 && std::abs(prev_r) < 1e-13) best = std::min(best, t2_of(0.0));
    for (int i = 1; i <= n; ++i) {
      const double t = t_max * i / n;
      const double r = residual(t);
      if (t2_of(t) >= -1e-12 && t2_of(prev_t) >= -1e-12 && (prev_r < 0.0) != (r < 0.0)) {
        double lo = prev_t;
        double hi = t;
        for (int it = 0; it < 200; ++it) {
          const double mid = 0.5 * (lo + hi);
          if ((residual(mid) < 0.0) == (prev_r < 0.0)) {
            lo = mid;
          } else {
            hi = mid;
          }
        }
        const double t1 = 0.5 * (lo + hi);
        if (t2_of(t1) >= -1e-12) best = std::min(best, t1 + std::max(0.0, t2_of(t1)));
      }
      prev_t = t;
      prev_r = r;
    }
  }
  return best;
}

// The reachable end positions at exactly T with end velocity vf: [D(-a,+a), D(+a,-a)], from the
// two bang-bang controls, integrated here.
bool brute_force_feasible(double x, double v, double xf, double vf, double a, double time) {
  const double q = (vf - v) / a;
  if (std::abs(q) > time) return false;
  const double fast = 0.5 * (time + q);
  const double slow = 0.5 * (time - q);
  const double hi = integrate(x, v, {{fast, a}, {slow, -a}}).x;
  const double lo = integrate(x, v, {{slow, -a}, {fast, a}}).x;
  const double slack = 1e-9 * (1.0 + std::abs(hi) + std::abs(lo));
  return xf >= lo - slack && xf <= hi + slack;
}

State state(std::initializer_list<double> p, std::initializer_list<double> v) {
  State s{VectorXd(static_cast<Eigen::Index>(p.size())),
          VectorXd(static_cast<Eigen::Index>(v.size()))};
  Eigen::Index i = 0;
  for (double d : p) s.position[i++] = d;
  i = 0;
  for (double d : v) s.velocity[i++] = d;
  return s;
}

TEST(AxisReturn, KnownValues) {
  // Rest to rest over distance 1 with a = 1: 1 s up, 1 s down. Tolerance 1e-14 (closed form).
  const auto r = dcol::seed::axis_return(0.0, 0.0, 1.0, 0.0, 1.0);
  EXPECT_NEAR(r.time, 2.0, 1e-14);
  EXPECT_NEAR(r.switch_time, 1.0, 1e-14);
  EXPECT_EQ(r.arc_case, AxisCase::kAccelerateFirst);
  EXPECT_EQ(r.first_control, 1.0);
  // The paper example's y axis: 4 -> 0 from -0.2: decelerate first, w = -sqrt(4 + 0.02).
  const auto y = dcol::seed::axis_return(4.0, -0.2, 0.0, 0.0, 1.0);
  EXPECT_EQ(y.arc_case, AxisCase::kDecelerateFirst);
  EXPECT_NEAR(y.peak_velocity, -std::sqrt(4.02), 1e-14);
  EXPECT_NEAR(y.time, -0.2 + 2.0 * std::sqrt(4.02), 1e-14);
  // Already at the target.
  EXPECT_EQ(dcol::seed::axis_return_time(1.5, 0.3, 1.5, 0.3, 2.0), 0.0);
  // The cases the clamped radicand must not fake: from rest, 1 ahead, decelerating first would
  // report zero time if its negative radicand were simply clamped.
  EXPECT_NEAR(dcol::seed::axis_return_time(0.0, 0.0, 1.0, 0.0, 1.0), 2.0, 1e-14);
  EXPECT_THROW(dcol::seed::axis_return(0.0, 0.0, 1.0, 0.0, 0.0), InputError);
  EXPECT_THROW(dcol::seed::axis_return(0.0, NAN, 1.0, 0.0, 1.0), InputError);
}

TEST(AxisReturn, EqualsBruteForceOnRandomStates) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> pos(-3.0, 3.0);
  std::uniform_real_distribution<double> vel(-2.0, 2.0);
  std::uniform_real_distribution<double> acc(0.3, 3.0);
  int accelerate = 0;
  int decelerate = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const double x = pos(rng), v = vel(rng), xf = pos(rng), vf = vel(rng), a = acc(rng);
    const auto r = dcol::seed::axis_return(x, v, xf, vf, a);
    (r.arc_case == AxisCase::kAccelerateFirst ? accelerate : decelerate)++;
    const double brute = brute_force_min_time(x, v, xf, vf, a, 2.0 * r.time + 10.0);
    // Tolerance 1e-9 relative: the brute force bisects to rounding, the formula is closed form.
    ASSERT_NEAR(r.time, brute, 1e-9 * (1.0 + brute)) << "trial " << trial;
    // The profile reaches the target; tolerance 1e-12 relative to the state's size.
    const AxisProfile p = dcol::seed::axis_time_optimal_profile(x, v, xf, vf, a);
    const double scale = 1.0 + std::abs(xf) + std::abs(vf) + a * r.time * r.time;
    EXPECT_NEAR(p.end().position, xf, 1e-12 * scale);
    EXPECT_NEAR(p.end().velocity, vf, 1e-12 * scale);
    EXPECT_NEAR(p.duration(), r.time, 1e-14 * (1.0 + r.time));
    // The switching structure: one switch at switch_time, controls +-a.
    const std::vector<double> sw = p.switch_times();
    ASSERT_LE(sw.size(), 1u);
    if (!sw.empty()) {
      EXPECT_NEAR(sw[0], r.switch_time, 1e-14 * (1.0 + r.time));
    }
    EXPECT_EQ(p.sample(0.0).control, r.first_control);
    EXPECT_NEAR(p.sample(r.switch_time + 1e-9).velocity, r.peak_velocity, 1e-8 * a + 1e-12);
  }
  EXPECT_GT(accelerate, 50);
  EXPECT_GT(decelerate, 50);
}

TEST(AxisArrivalTimes, GapMatchesTheDocumentedExample) {
  // From (0, 10) to (10, 10) with a = 1: feasible only on [0.976, 1.026] and from 38.97 on.
  const auto t = dcol::seed::axis_arrival_times(0.0, 10.0, 10.0, 10.0, 1.0);
  const double wa = std::sqrt(110.0);
  const double wd = std::sqrt(90.0);
  EXPECT_NEAR(t.min_time, 2.0 * wa - 20.0, 1e-12);
  ASSERT_EQ(t.gap_count, 1);
  EXPECT_NEAR(t.gap_lo[0], 20.0 - 2.0 * wd, 1e-12);
  EXPECT_NEAR(t.gap_hi[0], 20.0 + 2.0 * wd, 1e-12);
  EXPECT_TRUE(dcol::seed::axis_time_feasible(t, 1.0));
  EXPECT_FALSE(dcol::seed::axis_time_feasible(t, 2.0));
  EXPECT_TRUE(dcol::seed::axis_time_feasible(t, 40.0));
  EXPECT_THROW(
      dcol::seed::axis_extremal_arcs(0.0, 10.0, 10.0, 10.0, 1.0, 2.0, Extremal::kPlusMinusPlus),
      InputError);
}

TEST(AxisArrivalTimes, GapsAgreeWithReachableSets) {
  // Random states and times: the gap formula and the reachable interval from the two bang-bang
  // controls must agree (away from the gap ends, where both are within rounding of the edge).
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> pos(-3.0, 3.0);
  std::uniform_real_distribution<double> vel(-3.0, 3.0);
  std::uniform_real_distribution<double> acc(0.5, 2.0);
  std::uniform_real_distribution<double> when(0.0, 12.0);
  int infeasible = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const double x = pos(rng), v = vel(rng), xf = pos(rng), vf = vel(rng), a = acc(rng);
    const double time = when(rng);
    const auto t = dcol::seed::axis_arrival_times(x, v, xf, vf, a);
    bool near_edge = std::abs(time - t.min_time) < 1e-6;
    for (int g = 0; g < t.gap_count; ++g) {
      near_edge =
          near_edge || std::abs(time - t.gap_lo[g]) < 1e-6 || std::abs(time - t.gap_hi[g]) < 1e-6;
    }
    if (near_edge) continue;
    const bool feasible = dcol::seed::axis_time_feasible(t, time);
    ASSERT_EQ(feasible, brute_force_feasible(x, v, xf, vf, a, time)) << "trial " << trial;
    if (!feasible && time > t.min_time) ++infeasible;
  }
  EXPECT_GT(infeasible, 20);  // gaps above the minimum time do occur
}

TEST(AxisExtremal, ReachTargetAtExactlyTWithinBound) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(-3.0, 3.0);
  std::uniform_real_distribution<double> vel(-2.0, 2.0);
  std::uniform_real_distribution<double> acc(0.3, 3.0);
  std::uniform_real_distribution<double> extra(0.0, 3.0);
  int tested = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const double x = pos(rng), v = vel(rng), xf = pos(rng), vf = vel(rng), a = acc(rng);
    const auto times = dcol::seed::axis_arrival_times(x, v, xf, vf, a);
    const double time = times.min_time + (trial % 5 == 0 ? 0.0 : extra(rng));
    if (!dcol::seed::axis_time_feasible(times, time)) continue;
    ++tested;
    for (Extremal which : {Extremal::kPlusMinusPlus, Extremal::kMinusPlusMinus}) {
      const auto arcs = dcol::seed::axis_extremal_arcs(x, v, xf, vf, a, time, which);
      // Closed-form arcs: all >= 0, summing to T (tolerance 1e-12 relative).
      EXPECT_GE(arcs.t1, 0.0);
      EXPECT_GE(arcs.t2, 0.0);
      EXPECT_GE(arcs.t3, 0.0);
      EXPECT_NEAR(arcs.t1 + arcs.t2 + arcs.t3, time, 1e-12 * (1.0 + time));
      EXPECT_EQ(arcs.first_control, which == Extremal::kPlusMinusPlus ? a : -a);
      // Integrated here, the end state is the target; tolerance 1e-9 relative to a T^2 (the
      // arcs are exact, the residual is rounding amplified by T - q near the degenerate case).
      const double u = arcs.first_control;
      const End e = integrate(x, v, {{arcs.t1, u}, {arcs.t2, -u}, {arcs.t3, u}});
      const double scale = 1.0 + std::abs(xf) + std::abs(vf) + a * time * time;
      EXPECT_NEAR(e.x, xf, 1e-9 * scale) << "trial " << trial;
      EXPECT_NEAR(e.v, vf, 1e-9 * scale) << "trial " << trial;
    }
  }
  EXPECT_GT(tested, 300);
}

TEST(AxisExtremal, DegenerateCases) {
  // Rest to rest at the same point over T: (+a, -a, +a) with arcs T/4, T/2, T/4 (closed form,
  // tolerance 1e-14).
  const auto e =
      dcol::seed::axis_extremal_arcs(1.0, 0.0, 1.0, 0.0, 2.0, 4.0, Extremal::kPlusMinusPlus);
  EXPECT_NEAR(e.t1, 1.0, 1e-14);
  EXPECT_NEAR(e.t2, 2.0, 1e-14);
  EXPECT_NEAR(e.t3, 1.0, 1e-14);
  // T equal to the minimum time: one arc vanishes and both extremals are the bang-bang control.
  const double t_min = dcol::seed::axis_return_time(0.0, 0.0, 1.0, 0.0, 1.0);
  const auto p =
      dcol::seed::axis_extremal_arcs(0.0, 0.0, 1.0, 0.0, 1.0, t_min, Extremal::kPlusMinusPlus);
  const auto m =
      dcol::seed::axis_extremal_arcs(0.0, 0.0, 1.0, 0.0, 1.0, t_min, Extremal::kMinusPlusMinus);
  EXPECT_NEAR(p.t1, 1.0, 1e-12);
  EXPECT_NEAR(p.t3, 0.0, 1e-12);
  EXPECT_NEAR(m.t1, 0.0, 1e-12);
  EXPECT_NEAR(m.t2, 1.0, 1e-12);
  EXPECT_NEAR(m.t3, 1.0, 1e-12);
  // T = q: only u = +a reaches the end velocity (the middle arc has zero length).
  const auto q =
      dcol::seed::axis_extremal_arcs(0.0, 0.0, 0.5, 1.0, 1.0, 1.0, Extremal::kPlusMinusPlus);
  EXPECT_NEAR(q.t2, 0.0, 1e-14);
  EXPECT_NEAR(q.t1 + q.t3, 1.0, 1e-14);
  // T = 0 at the target.
  const auto z =
      dcol::seed::axis_extremal_arcs(2.0, 1.0, 2.0, 1.0, 1.0, 0.0, Extremal::kMinusPlusMinus);
  EXPECT_EQ(z.t1 + z.t2 + z.t3, 0.0);
  // Below the minimum time there is no extremal.
  EXPECT_THROW(
      dcol::seed::axis_extremal_arcs(0.0, 0.0, 1.0, 0.0, 1.0, 1.9, Extremal::kPlusMinusPlus),
      InputError);
}

// Checks that a segment starts at `from`, ends at `to` at `time`, and keeps |u_i| <= a_i.
void expect_reaches(const ControlSegment& s, const State& from, const State& to,
                    const VectorXd& bound, double time) {
  // Tolerance 1e-9 relative to the motion's size: the arcs are closed form.
  const double scale = 1.0 + to.position.cwiseAbs().maxCoeff() + bound.maxCoeff() * time * time;
  EXPECT_NEAR(s.duration(), time, 1e-12 * (1.0 + time));
  EXPECT_LT((s.start_state().position - from.position).norm(), 1e-14 * scale);
  const State e = s.end_state();
  EXPECT_LT((e.position - to.position).lpNorm<Eigen::Infinity>(), 1e-9 * scale);
  EXPECT_LT((e.velocity - to.velocity).lpNorm<Eigen::Infinity>(), 1e-9 * scale);
  for (const auto& axis : s.axes()) {
    for (const auto& piece : axis.pieces()) EXPECT_GE(piece.duration, 0.0);
  }
  for (Eigen::Index i = 0; i < s.dimension(); ++i) {
    for (const auto& piece : s.axis(i).pieces()) {
      EXPECT_LE(std::abs(piece.control), bound[i] * (1.0 + 1e-15));
    }
  }
}

TEST(ReturnFamily, ExtremalsAndConvexCombinationsReachTargetAtT) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> pos(-3.0, 3.0);
  std::uniform_real_distribution<double> vel(-1.5, 1.5);
  std::uniform_real_distribution<double> acc(0.4, 2.5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int above_max = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 2 + trial % 3;
    State from{VectorXd(n), VectorXd(n)};
    State to{VectorXd(n), VectorXd(n)};
    VectorXd bound(n);
    for (int i = 0; i < n; ++i) {
      from.position[i] = pos(rng);
      from.velocity[i] = vel(rng);
      to.position[i] = pos(rng);
      // Half the trials go to rest, half to a moving target (where arrival gaps occur).
      to.velocity[i] = trial % 2 == 0 ? 0.0 : vel(rng);
      bound[i] = acc(rng);
    }
    const auto ur = dcol::seed::unconstrained_return(from, to, bound);
    const ReturnFamily family(from, to, bound);
    ASSERT_EQ(family.time(), ur.time);
    EXPECT_GE(ur.time, ur.axis_times.maxCoeff());
    if (ur.time > ur.axis_times.maxCoeff() * (1.0 + 1e-9)) ++above_max;
    // Minimality of T: every axis can arrive at T, and just before T (when T is not the largest
    // axis time) some axis cannot.
    for (int i = 0; i < n; ++i) {
      EXPECT_TRUE(brute_force_feasible(from.position[i], from.velocity[i], to.position[i],
                                       to.velocity[i], bound[i], ur.time));
    }
    if (ur.time > ur.axis_times.maxCoeff() + 1e-6) {
      bool someone_cannot = false;
      for (int i = 0; i < n; ++i) {
        someone_cannot = someone_cannot ||
                         !brute_force_feasible(from.position[i], from.velocity[i], to.position[i],
                                               to.velocity[i], bound[i], ur.time - 1e-6);
      }
      EXPECT_TRUE(someone_cannot);
    }
    expect_reaches(family.extremal(Extremal::kPlusMinusPlus), from, to, bound, family.time());
    expect_reaches(family.extremal(Extremal::kMinusPlusMinus), from, to, bound, family.time());
    for (int k = 0; k < 3; ++k) {
      const double lambda = unit(rng);
      const ControlSegment m = family.member(lambda);
      expect_reaches(m, from, to, bound, family.time());
      // The member's state is the convex combination of the extremals' states at every time.
      const double t = unit(rng) * family.time();
      const auto s1 = family.extremal(Extremal::kPlusMinusPlus).sample(t);
      const auto s2 = family.extremal(Extremal::kMinusPlusMinus).sample(t);
      const auto sm = m.sample(t);
      EXPECT_LT((sm.position - (lambda * s1.position + (1 - lambda) * s2.position)).norm(),
                1e-10 * (1.0 + family.time() * family.time()));
    }
    // The axis that sets T: both extremals coincide there; other axes have at most 2 switches.
    const Eigen::Index k = family.slowest_axis();
    const auto a1 = family.arcs(k, Extremal::kPlusMinusPlus);
    const auto a2 = family.arcs(k, Extremal::kMinusPlusMinus);
    const auto& p1 = family.extremal(Extremal::kPlusMinusPlus).axis(k);
    const auto& p2 = family.extremal(Extremal::kMinusPlusMinus).axis(k);
    EXPECT_NEAR(p1.sample(0.5 * family.time()).position, p2.sample(0.5 * family.time()).position,
                1e-9 * (1.0 + family.time() * family.time()));
    EXPECT_NEAR(a1.t1 + a1.t2 + a1.t3, family.time(), 1e-12 * (1.0 + family.time()));
    EXPECT_NEAR(a2.t1 + a2.t2 + a2.t3, family.time(), 1e-12 * (1.0 + family.time()));
    for (int i = 0; i < n; ++i) {
      EXPECT_LE(family.extremal(Extremal::kPlusMinusPlus).axis(i).switch_times().size(), 2u);
    }
  }
  EXPECT_GT(above_max, 3);  // the gap correction to paper (17) was exercised
}

TEST(ReturnFamily, ExtremalPathsAndDegenerateFamilies) {
  // The paper example: y is slowest; x goes out and back, symmetric between the extremals.
  const State from = state({0.0, 4.0}, {0.0, -0.2});
  const State to = state({0.0, 0.0}, {0.0, 0.0});
  const VectorXd bound = VectorXd::Ones(2);
  const ReturnFamily family(from, to, bound);
  EXPECT_EQ(family.slowest_axis(), 1);
  EXPECT_NEAR(family.time(), 2.0 * std::sqrt(4.02) - 0.2, 1e-14);
  const auto x = family.arcs(0, Extremal::kPlusMinusPlus);
  EXPECT_NEAR(x.t1, family.time() / 4.0, 1e-14);  // rest to rest at 0: T/4, T/2, T/4
  const dcol::MatrixXd g1 = family.extremal_path(Extremal::kPlusMinusPlus, 101);
  const dcol::MatrixXd g2 = family.extremal_path(Extremal::kMinusPlusMinus, 101);
  ASSERT_EQ(g1.cols(), 101);
  EXPECT_LT((g1.col(0) - from.position).norm(), 1e-15);
  EXPECT_LT((g1.col(100) - to.position).norm(), 1e-12);
  // Mirror images in x (tolerance 1e-12), at a peak deviation of a T^2 / 16 at T/2.
  EXPECT_LT((g1.row(0) + g2.row(0)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_NEAR(g1(0, 50), family.time() * family.time() / 16.0, 1e-12);
  // Equal axis times: the extremals are the same control.
  const ReturnFamily tie(state({0.0, 0.0}, {0.0, 0.0}), state({1.0, 1.0}, {0.0, 0.0}), bound);
  EXPECT_LT((tie.extremal(Extremal::kPlusMinusPlus).sample(0.7).position -
             tie.extremal(Extremal::kMinusPlusMinus).sample(0.7).position)
                .norm(),
            1e-12);
  // At the target: an empty motion.
  const ReturnFamily none(to, to, bound);
  EXPECT_EQ(none.time(), 0.0);
  EXPECT_EQ(none.member(0.3).duration(), 0.0);
  EXPECT_THROW(ReturnFamily(from, state({0.0}, {0.0}), bound), InputError);
}

TEST(Trajectory, SamplingAndContinuity) {
  const State from = state({0.0, 4.0}, {0.0, -0.2});
  const State to = state({0.0, 0.0}, {0.0, 0.0});
  const ReturnFamily family(from, to, VectorXd::Ones(2));
  const ControlSegment whole = family.member(0.25);
  const double t_cut = 1.3;
  const ControlSegment first = whole.truncated(t_cut);
  const State mid = first.end_state();
  const ReturnFamily rest(mid, to, VectorXd::Ones(2));
  dcol::seed::Trajectory traj(from);
  traj.append(first);
  traj.append(rest.member(0.5));
  EXPECT_EQ(traj.segment_count(), 2);
  EXPECT_NEAR(traj.duration(), t_cut + rest.time(), 1e-14);
  EXPECT_NEAR(traj.segment_start_time(1), t_cut, 1e-15);
  // Sampling at segment starts and inside; out of range clamps (exact up to 1e-12).
  EXPECT_LT((traj.sample(0.0).position - from.position).norm(), 1e-15);
  EXPECT_LT((traj.sample(traj.duration() + 1.0).position - to.position).norm(), 1e-12);
  EXPECT_LT((traj.sample(t_cut).position - mid.position).norm(), 1e-12);
  // Sampling onto a vector of times: one column per time.
  const VectorXd times = VectorXd::LinSpaced(7, 0.0, traj.duration());
  const auto s = traj.sample(times);
  ASSERT_EQ(s.position.rows(), 2);
  ASSERT_EQ(s.position.cols(), 7);
  for (Eigen::Index j = 0; j < 7; ++j) {
    EXPECT_LT((s.position.col(j) - traj.sample(times[j]).position).norm(), 1e-15);
    EXPECT_LT((s.control.col(j) - traj.sample(times[j]).control).norm(), 1e-15);
  }
  EXPECT_EQ(traj.sample_uniform(5).time.size(), 5);
  // Position and velocity continuous through the junction (tolerance 1e-9 over 1e-9 s).
  const auto before = traj.sample(t_cut - 1e-9);
  const auto after = traj.sample(t_cut + 1e-9);
  EXPECT_LT((before.position - after.position).norm(), 1e-8);
  EXPECT_LT((before.velocity - after.velocity).norm(), 1e-8);
  // A segment that does not start where the trajectory ends is refused.
  EXPECT_THROW(traj.append(family.member(0.5)), InputError);
  // The output map scales position and velocity, not the control.
  dcol::MatrixXd map = 2.0 * dcol::MatrixXd::Identity(2, 2);
  traj.set_output_map(map);
  EXPECT_LT((traj.sample(0.0).position - 2.0 * from.position).norm(), 1e-15);
  EXPECT_LT((traj.sample(0.1).control - whole.sample(0.1).control).norm(), 1e-15);
  EXPECT_THROW(traj.set_output_map(dcol::MatrixXd::Identity(3, 3)), InputError);
  // An empty trajectory stays at its start.
  const dcol::seed::Trajectory empty(from);
  EXPECT_EQ(empty.duration(), 0.0);
  EXPECT_LT((empty.sample(1.0).position - from.position).norm(), 1e-15);
}

TEST(ArcSegment, LinearSpeedProfile) {
  // Clockwise from the top of a unit circle at (1, 2), speed 0.5 -> 0.7 over length 1.2.
  const dcol::seed::ArcSegment arc(Eigen::Vector2d(1.0, 2.0), 1.0, 0.0, 0.5, 0.7, 1.2, 1);
  EXPECT_NEAR(arc.duration(), 2.0 * 1.2 / 1.2, 1e-15);
  EXPECT_NEAR(arc.tangential_acceleration(), 0.2 / arc.duration(), 1e-15);
  const auto s0 = arc.sample(0.0);
  EXPECT_LT((s0.position - Eigen::Vector2d(1.0, 3.0)).norm(), 1e-15);
  EXPECT_LT((s0.velocity - Eigen::Vector2d(0.5, 0.0)).norm(), 1e-15);
  // Velocity and control are the derivatives of position and velocity: central differences,
  // tolerance 1e-6 for a step of 1e-5.
  for (double t : {0.1, 0.5, 0.9}) {
    const double h = 1e-5;
    const auto p = arc.sample(t + h);
    const auto m = arc.sample(t - h);
    const auto c = arc.sample(t);
    EXPECT_LT(((p.position - m.position) / (2 * h) - c.velocity).norm(), 1e-6);
    EXPECT_LT(((p.velocity - m.velocity) / (2 * h) - c.control).norm(), 1e-6);
    EXPECT_NEAR((c.position - Eigen::Vector2d(1.0, 2.0)).norm(), 1.0, 1e-14);
  }
  EXPECT_NEAR(arc.s_at(arc.duration()), 1.2, 1e-14);
  EXPECT_NEAR(arc.time_at_length(1.2), arc.duration(), 1e-14);
  EXPECT_THROW(dcol::seed::ArcSegment(Eigen::Vector2d::Zero(), 1.0, 0.0, 0.5, 0.7, 0.0, 1),
               InputError);
  EXPECT_THROW(dcol::seed::ArcSegment(Eigen::Vector2d::Zero(), -1.0, 0.0, 0.5, 0.5, 1.0, 1),
               InputError);
}

}  // namespace
