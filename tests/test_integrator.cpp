// The Dormand-Prince integrator against problems with closed-form solutions. With relative and
// absolute tolerances 1e-10 and 1e-12 the global error over a few hundred steps stays below
// 1e-8 on states of order one (local errors add up); piecewise-constant right-hand sides are
// polynomial inside each segment, which the method integrates exactly, so with breakpoints the
// error is round-off, 1e-12.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "dcol/core/error.hpp"
#include "dcol/sim/integrator.hpp"

namespace {

using dcol::VecIn;
using dcol::VecOut;
using dcol::sim::integrate;
using dcol::sim::IntegrationStatus;
using dcol::sim::IntegratorOptions;
using Eigen::VectorXd;

IntegratorOptions tight() {
  IntegratorOptions options;
  options.relative_tolerance = 1e-10;
  options.absolute_tolerance = 1e-12;
  return options;
}

TEST(Integrator, ExponentialDecayAtOutputTimes) {
  IntegratorOptions options = tight();
  for (int k = 0; k <= 500; ++k) options.output_times.push_back(0.01 * k);
  auto rhs = [](double, const VecIn<double>& x, VecOut<double>& dx) { dx[0] = -1.3 * x[0]; };
  const auto result = integrate(rhs, VectorXd::Constant(1, 2.0), 0.0, 5.0, options);
  ASSERT_EQ(result.status, IntegrationStatus::kSuccess);
  ASSERT_EQ(result.times.size(), options.output_times.size());
  ASSERT_EQ(result.states.cols(), 501);
  for (int k = 0; k <= 500; ++k) {
    EXPECT_EQ(result.times[k], options.output_times[k]);
    EXPECT_NEAR(result.states(0, k), 2.0 * std::exp(-1.3 * result.times[k]), 1e-8);
  }
  EXPECT_EQ(result.final_time, 5.0);
  // Dense output: fewer steps than output times.
  EXPECT_LT(result.stats.accepted_steps, 250);
  EXPECT_GT(result.stats.accepted_steps, 20);
}

TEST(Integrator, HarmonicOscillatorOverTenPeriods) {
  IntegratorOptions options = tight();
  const double tf = 20 * M_PI;
  for (int k = 0; k <= 400; ++k) options.output_times.push_back(tf * k / 400.0);
  auto rhs = [](double, const VecIn<double>& x, VecOut<double>& dx) {
    dx[0] = x[1];
    dx[1] = -x[0];
  };
  const auto result = integrate(rhs, VectorXd::Unit(2, 0), 0.0, tf, options);
  ASSERT_EQ(result.status, IntegrationStatus::kSuccess);
  for (std::size_t k = 0; k < result.times.size(); ++k) {
    EXPECT_NEAR(result.states(0, k), std::cos(result.times[k]), 1e-8);
    EXPECT_NEAR(result.states(1, k), -std::sin(result.times[k]), 1e-8);
  }
  // First same as last: six new evaluations per step, one to start each segment.
  const auto& s = result.stats;
  EXPECT_EQ(s.rhs_evaluations, s.segments + 6 * (s.accepted_steps + s.rejected_steps));
  EXPECT_EQ(s.segments, 1);
  EXPECT_LE(s.smallest_step, s.largest_step);
}

// x' = u(t) with u piecewise constant: the integrator must land on each jump and restart there.
double piecewise(double t) {
  return t < 1.0 ? 1.0 : (t < 2.5 ? -2.0 : 3.0);
}
double piecewise_solution(double t) {
  if (t < 1.0) return t;
  if (t < 2.5) return 1.0 - 2.0 * (t - 1.0);
  return -2.0 + 3.0 * (t - 2.5);
}

TEST(Integrator, BreakpointsMakeJumpsExact) {
  IntegratorOptions options = tight();
  options.breakpoints = {2.5, 1.0, 7.0};  // any order; 7 lies outside and is ignored
  options.output_times = {0.0, 0.5, 1.0, 1.7, 2.5, 3.0, 4.0};
  auto rhs = [](double t, const VecIn<double>&, VecOut<double>& dx) { dx[0] = piecewise(t); };
  const auto result = integrate(rhs, VectorXd::Zero(1), 0.0, 4.0, options);
  ASSERT_EQ(result.status, IntegrationStatus::kSuccess);
  EXPECT_EQ(result.stats.segments, 3);
  EXPECT_EQ(result.stats.rejected_steps, 0);
  for (std::size_t k = 0; k < result.times.size(); ++k) {
    EXPECT_NEAR(result.states(0, k), piecewise_solution(result.times[k]), 1e-12) << result.times[k];
  }
  // Without the breakpoints the controller has to find the jumps itself.
  IntegratorOptions blind = options;
  blind.breakpoints.clear();
  const auto rough = integrate(rhs, VectorXd::Zero(1), 0.0, 4.0, blind);
  EXPECT_GT(rough.stats.rejected_steps, 0);
  EXPECT_GT(rough.stats.rhs_evaluations, result.stats.rhs_evaluations);
}

TEST(Integrator, SegmentIndexReachesTheRightHandSide) {
  IntegratorOptions options = tight();
  options.breakpoints = {1.0, 2.5};
  options.output_times = {4.0};
  const double level[] = {1.0, -2.0, 3.0};
  std::vector<int> seen;
  auto rhs = [&](double, const VecIn<double>& x, VecOut<double>& dx, int segment) {
    // A decaying state driven by the segment's level: x' = -x + level.
    dx[0] = -x[0] + level[segment];
    if (seen.empty() || seen.back() != segment) seen.push_back(segment);
  };
  const auto result = integrate(rhs, VectorXd::Zero(1), 0.0, 4.0, options);
  ASSERT_EQ(result.status, IntegrationStatus::kSuccess);
  EXPECT_EQ(seen, (std::vector<int>{0, 1, 2}));
  double x = 0.0;
  const double ends[] = {1.0, 2.5, 4.0};
  double t = 0.0;
  for (int k = 0; k < 3; ++k) {
    x = level[k] + (x - level[k]) * std::exp(-(ends[k] - t));
    t = ends[k];
  }
  EXPECT_NEAR(result.states(0, 0), x, 1e-9);
}

TEST(Integrator, DefaultOutputsAreTheEnds) {
  auto rhs = [](double, const VecIn<double>&, VecOut<double>& dx) { dx[0] = 1.0; };
  const auto result = integrate(rhs, VectorXd::Zero(1), 1.0, 3.0);
  ASSERT_EQ(result.times.size(), 2u);
  EXPECT_EQ(result.times[0], 1.0);
  EXPECT_EQ(result.times[1], 3.0);
  EXPECT_NEAR(result.states(0, 1), 2.0, 1e-12);
  EXPECT_NEAR(result.final_state[0], 2.0, 1e-12);
}

TEST(Integrator, MaxStepBoundsTheSteps) {
  IntegratorOptions options = tight();
  options.max_step = 0.01;
  auto rhs = [](double, const VecIn<double>&, VecOut<double>& dx) { dx[0] = 1.0; };
  const auto result = integrate(rhs, VectorXd::Zero(1), 0.0, 1.0, options);
  ASSERT_EQ(result.status, IntegrationStatus::kSuccess);
  EXPECT_LE(result.stats.largest_step, 0.01 + 1e-15);
  EXPECT_GE(result.stats.accepted_steps, 100);
}

TEST(Integrator, StepLimitAndNonFiniteStatesEndTheRun) {
  IntegratorOptions options = tight();
  options.max_steps = 5;
  options.output_times = {0.0, 50.0};
  auto decay = [](double, const VecIn<double>& x, VecOut<double>& dx) { dx[0] = -x[0]; };
  const auto limited = integrate(decay, VectorXd::Ones(1), 0.0, 50.0, options);
  EXPECT_EQ(limited.status, IntegrationStatus::kMaxStepsReached);
  EXPECT_LT(limited.final_time, 50.0);
  EXPECT_EQ(limited.times.size(), 1u);

  auto blowup = [](double t, const VecIn<double>&, VecOut<double>& dx) {
    dx[0] = t > 0.5 ? std::numeric_limits<double>::quiet_NaN() : 1.0;
  };
  const auto bad = integrate(blowup, VectorXd::Zero(1), 0.0, 1.0, tight());
  EXPECT_EQ(bad.status, IntegrationStatus::kNonFinite);
  EXPECT_LE(bad.final_time, 0.5 + 1e-12);
}

TEST(Integrator, RejectsBadInput) {
  auto rhs = [](double, const VecIn<double>&, VecOut<double>& dx) { dx[0] = 1.0; };
  EXPECT_THROW(integrate(rhs, VectorXd::Zero(1), 1.0, 1.0), dcol::InputError);
  IntegratorOptions unsorted;
  unsorted.output_times = {0.5, 0.2};
  EXPECT_THROW(integrate(rhs, VectorXd::Zero(1), 0.0, 1.0, unsorted), dcol::InputError);
  IntegratorOptions outside;
  outside.output_times = {1.5};
  EXPECT_THROW(integrate(rhs, VectorXd::Zero(1), 0.0, 1.0, outside), dcol::InputError);
  IntegratorOptions zero;
  zero.relative_tolerance = zero.absolute_tolerance = 0.0;
  EXPECT_THROW(integrate(rhs, VectorXd::Zero(1), 0.0, 1.0, zero), dcol::InputError);
}

}  // namespace
