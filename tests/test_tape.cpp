// Recorded tapes: derivatives from the tape agree with the dual numbers (themselves checked
// against finite differences in test_ad.cpp) on every operation, on Eigen code and on the shuttle
// model; guards send points across a recorded branch to the duals; value() disables the tape.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <random>

#include "dcol/ad/function.hpp"
#include "dcol/ad/value.hpp"
#include "dcol/models/shuttle_arm.hpp"
#include "tape_functions.hpp"

namespace {

using dcol::VecIn;
using dcol::VecOut;
using dcol::ad::AdOptions;
using dcol::ad::VectorFunction;
using dcol::test::AllOperations;
using dcol::test::Branching;
using dcol::test::ShuttlePoint;
using dcol::test::SlidingWindows;

// Reads plain values, as the analytic distances do: no tape.
struct ReadsValues {
  template <class T>
  void operator()(const VecIn<T>& z, VecOut<T>& out) const {
    using dcol::ad::value;
    out[0] = value(z[0]) > 0.0 ? z[0] * z[1] : z[1] * z[1];
  }
};

// Eigen code with a decomposition, as models use it.
struct EigenCode {
  template <class T>
  void operator()(const VecIn<T>& z, VecOut<T>& out) const {
    Eigen::Matrix<T, 3, 3> A;
    A << 4.0 + z[0] * z[0], z[1], 0.0, z[1], 3.0 + sin(z[2]), z[0] * z[2], 0.0, z[0] * z[2],
        5.0 + z[3] * z[3];
    Eigen::Matrix<T, 3, 1> rhs(z[3], z[1] * z[2], 1.0);
    const Eigen::Matrix<T, 3, 1> x = A.ldlt().solve(rhs);
    for (int i = 0; i < 3; ++i) out[i] = x[i];
  }
};

// Compares Jacobian and Hessian of the taped function with the duals-only one at z.
void expect_same_derivatives(const VectorFunction& taped, const VectorFunction& duals,
                             const Eigen::VectorXd& z, const Eigen::VectorXd& weights,
                             double tolerance) {
  ASSERT_EQ(taped.jacobian_pattern().size(), duals.jacobian_pattern().size());
  ASSERT_EQ(taped.hessian_pattern().size(), duals.hessian_pattern().size());
  auto wt = taped.make_workspace();
  auto wd = duals.make_workspace();
  const int m = taped.num_outputs();
  Eigen::VectorXd out_t(m), out_d(m);
  Eigen::VectorXd jac_t(taped.jacobian_pattern().size()), jac_d(jac_t.size());
  taped.jacobian(wt, z.data(), out_t.data(), jac_t.data());
  duals.jacobian(wd, z.data(), out_d.data(), jac_d.data());
  const double jscale = 1.0 + jac_d.lpNorm<Eigen::Infinity>();
  for (int i = 0; i < m; ++i) EXPECT_NEAR(out_t[i], out_d[i], tolerance * (1 + std::abs(out_d[i])));
  for (Eigen::Index e = 0; e < jac_t.size(); ++e) {
    EXPECT_NEAR(jac_t[e], jac_d[e], tolerance * jscale) << "Jacobian entry " << e;
  }
  Eigen::VectorXd hess_t(taped.hessian_pattern().size()), hess_d(hess_t.size());
  taped.hessian(wt, z.data(), weights.data(), hess_t.data());
  duals.hessian(wd, z.data(), weights.data(), hess_d.data());
  const double hscale = 1.0 + hess_d.lpNorm<Eigen::Infinity>();
  for (Eigen::Index e = 0; e < hess_t.size(); ++e) {
    EXPECT_NEAR(hess_t[e], hess_d[e], tolerance * hscale)
        << "Hessian entry " << e << " (" << taped.hessian_pattern()[e].row << ", "
        << taped.hessian_pattern()[e].col << ")";
  }
}

template <class F>
std::pair<VectorFunction, VectorFunction> both(const char* name, int n, int m, F f) {
  return {dcol::ad::make_ad_function(name, n, m, f),
          dcol::ad::make_ad_function(name, n, m, f, AdOptions{false})};
}

TEST(Tape, EveryOperationAgreesWithDuals) {
  const auto [taped, duals] = both("all", 5, 8, AllOperations{});
  ASSERT_TRUE(taped.taped());
  EXPECT_FALSE(duals.taped());
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.9, 0.9);
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd z(5), w(8);
    for (int i = 0; i < 5; ++i) z[i] = u(rng);
    if (std::abs(z[4]) < 0.05) z[4] = 0.3;  // abs and e / e away from their kinks
    for (int i = 0; i < 8; ++i) w[i] = u(rng);
    expect_same_derivatives(taped, duals, z, w, 1e-12);
  }
}

// Rows of 16 and of 32 doubles, computed in chunks: supports at every offset and width.
template <int N>
void expect_windows_agree() {
  const auto [taped, duals] = both("windows", N, N + 1, SlidingWindows<N>{});
  ASSERT_TRUE(taped.taped());
  std::mt19937 rng(N);
  std::uniform_real_distribution<double> u(-0.9, 0.9);
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::VectorXd z(N), w(N + 1);
    for (int i = 0; i < N; ++i) z[i] = u(rng);
    for (int i = 0; i <= N; ++i) w[i] = u(rng);
    expect_same_derivatives(taped, duals, z, w, 1e-12);
  }
}

TEST(Tape, SupportsAtEveryOffsetAgreeWithDuals) {
  expect_windows_agree<13>();
  expect_windows_agree<27>();
}

TEST(Tape, EigenDecompositionAgreesWithDuals) {
  const auto [taped, duals] = both("eigen", 4, 3, EigenCode{});
  ASSERT_TRUE(taped.taped());
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int trial = 0; trial < 10; ++trial) {
    Eigen::VectorXd z(4), w(3);
    for (int i = 0; i < 4; ++i) z[i] = u(rng);
    for (int i = 0; i < 3; ++i) w[i] = u(rng);
    expect_same_derivatives(taped, duals, z, w, 1e-12);
  }
}

TEST(Tape, PointsAcrossARecordedBranchUseTheDuals) {
  const auto [taped, duals] = both("branching", 2, 2, Branching{});
  ASSERT_TRUE(taped.taped());
  // Both signs of z0 and both orders of max's arguments, whichever the tape saw.
  for (const Eigen::Vector2d& z : {Eigen::Vector2d(0.8, 0.3), Eigen::Vector2d(-0.8, 0.3),
                                   Eigen::Vector2d(0.2, 0.9), Eigen::Vector2d(-0.5, -0.9)}) {
    expect_same_derivatives(taped, duals, z, Eigen::Vector2d(0.7, -1.3), 1e-13);
    auto ws = taped.make_workspace();
    Eigen::Vector2d out;
    Eigen::VectorXd jac(taped.jacobian_pattern().size());
    taped.jacobian(ws, z.data(), out.data(), jac.data());
    // d out0 / d z0 from the branch z actually takes.
    const double expected = z[0] > 0 ? 2 * z[0] * z[1] : -3 * z[0] * z[0] * z[1];
    EXPECT_NEAR(jac[0], expected, 1e-13);
  }
}

TEST(Tape, FunctionsThatReadValuesAreNotTaped) {
  const auto [taped, duals] = both("reads", 2, 1, ReadsValues{});
  EXPECT_FALSE(taped.taped());
  expect_same_derivatives(taped, duals, Eigen::Vector2d(0.4, -0.6), Eigen::VectorXd::Ones(1), 0.0);
}

// A Hessian at the point of the workspace's last Jacobian reuses its forward sweep: the result is
// the same bit for bit as a fresh one, and a Hessian anywhere else does not reuse it.
TEST(Tape, HessianReusesTheJacobiansSweepOnlyAtItsPoint) {
  const auto f =
      dcol::ad::make_ad_function("shuttle_arm", 16, 12, ShuttlePoint{dcol::models::ShuttleArm()});
  ASSERT_TRUE(f.hessian_reuses_jacobian());
  // Its workspace holds the tape's rows of tangents: 925 nodes of 16 doubles for the shuttle.
  EXPECT_GT(f.make_workspace().bytes(), 900u * 16u * sizeof(double));
  Eigen::VectorXd z1(16), z2(16), w = Eigen::VectorXd::LinSpaced(12, -1.0, 1.0);
  z1 << 0.01, -0.02, 0.03, 0.9, 0.4683, 2.0, 1e-3, -2e-3, 1e-3, 0.02, -0.01, 0.03, 300.0, -500.0,
      700.0, 10.0;
  z2 = z1;
  z2[4] += 0.1;
  z2[10] -= 0.02;
  const auto hessian_after = [&](const Eigen::VectorXd* jacobian_at, const Eigen::VectorXd& z) {
    auto ws = f.make_workspace();
    Eigen::VectorXd out(12), jac(f.jacobian_pattern().size()), hess(f.hessian_pattern().size());
    if (jacobian_at != nullptr) f.jacobian(ws, jacobian_at->data(), out.data(), jac.data());
    f.hessian(ws, z.data(), w.data(), hess.data());
    return hess;
  };
  const Eigen::VectorXd fresh1 = hessian_after(nullptr, z1), fresh2 = hessian_after(nullptr, z2);
  EXPECT_GT((fresh1 - fresh2).cwiseAbs().maxCoeff(), 1e-6);  // the points differ in H
  EXPECT_EQ(hessian_after(&z1, z1), fresh1);
  EXPECT_EQ(hessian_after(&z1, z2), fresh2);
  // Two Hessians in a row at different points, after one Jacobian.
  auto ws = f.make_workspace();
  Eigen::VectorXd out(12), jac(f.jacobian_pattern().size()), hess(f.hessian_pattern().size());
  f.jacobian(ws, z1.data(), out.data(), jac.data());
  f.hessian(ws, z2.data(), w.data(), hess.data());
  f.hessian(ws, z1.data(), w.data(), hess.data());
  EXPECT_EQ(hess, fresh1);
}

// A Jacobian where a guard fails runs the tape's forward sweep part way and then the duals: the
// workspace no longer holds the earlier point's sweep, and a Hessian back at that point must not
// reuse it. One of the two points lies on the recorded branch, the other across it; both orders.
TEST(Tape, NoReuseAfterAJacobianAcrossARecordedBranch) {
  const auto [taped, duals] = both("branching", 2, 2, Branching{});
  ASSERT_TRUE(taped.hessian_reuses_jacobian());
  const Eigen::Vector2d w(0.7, -1.3), a(0.8, 0.3), b(-0.8, 0.3);
  for (const auto& [first, second] : {std::pair{a, b}, std::pair{b, a}}) {
    auto ws = taped.make_workspace();
    auto wd = duals.make_workspace();
    Eigen::Vector2d out;
    Eigen::VectorXd jac(taped.jacobian_pattern().size()), ht(taped.hessian_pattern().size()),
        hd(ht.size());
    taped.jacobian(ws, first.data(), out.data(), jac.data());
    taped.jacobian(ws, second.data(), out.data(), jac.data());
    taped.hessian(ws, first.data(), w.data(), ht.data());
    duals.hessian(wd, first.data(), w.data(), hd.data());
    for (Eigen::Index e = 0; e < ht.size(); ++e) {
      EXPECT_NEAR(ht[e], hd[e], 1e-13) << first.transpose();
    }
  }
}

struct LinearInThird {
  template <class T>
  void operator()(const VecIn<T>& z, VecOut<T>& out) const {
    out[0] = z[0] * z[1] + z[2];
  }
};

// An input with a Jacobian column but no Hessian entry: the two plans differ, nothing is shared.
TEST(Tape, PlansThatDifferShareNothing) {
  const auto [taped, duals] = both("linear_in_third", 3, 1, LinearInThird{});
  ASSERT_TRUE(taped.taped());
  EXPECT_FALSE(taped.hessian_reuses_jacobian());
  expect_same_derivatives(taped, duals, Eigen::Vector3d(0.5, -2.0, 3.0), Eigen::VectorXd::Ones(1),
                          0.0);
}

TEST(Tape, ShuttleModelAgreesWithDuals) {
  const auto [taped, duals] = both("shuttle_arm", 16, 12, ShuttlePoint{dcol::models::ShuttleArm()});
  ASSERT_TRUE(taped.taped());
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-0.4, 0.4), rate(-0.05, 0.05), torque(-700, 700);
  for (int trial = 0; trial < 10; ++trial) {
    Eigen::VectorXd z(16), w(12);
    for (int i = 0; i < 3; ++i) z[i] = angle(rng);
    z[3] = 0.9 + angle(rng);
    z[4] = 0.5 + angle(rng);
    z[5] = 2.0 + angle(rng);
    for (int i = 6; i < 12; ++i) z[i] = rate(rng);
    for (int i = 12; i < 15; ++i) z[i] = torque(rng);
    z[15] = 10.0;
    for (int i = 0; i < 12; ++i) w[i] = angle(rng);
    expect_same_derivatives(taped, duals, z, w, 1e-11);
  }
}

}  // namespace
