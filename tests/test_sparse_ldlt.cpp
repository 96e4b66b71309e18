#include "dcol/linalg/sparse_ldlt.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cstring>
#include <random>
#include <string>
#include <thread>
#include <vector>

namespace {

using dcol::linalg::SparseLdlt;
using Eigen::MatrixXd;
using Eigen::VectorXd;

// The upper triangle of a dense symmetric matrix by rows, keeping exact zeros off the diagonal out.
struct UpperRows {
  std::vector<int> start{0}, index;
  std::vector<double> values;
  explicit UpperRows(const MatrixXd& a) {
    for (int i = 0; i < a.rows(); ++i) {
      for (int j = i; j < a.cols(); ++j) {
        if (j == i || a(i, j) != 0.0) {
          index.push_back(j);
          values.push_back(a(i, j));
        }
      }
      start.push_back(static_cast<int>(index.size()));
    }
  }
};

struct Inertia {
  int positive = 0, negative = 0, zero = 0;
};
Inertia dense_inertia(const MatrixXd& a) {
  const VectorXd ev = Eigen::SelfAdjointEigenSolver<MatrixXd>(a).eigenvalues();
  const double tol = 1e-10 * ev.cwiseAbs().maxCoeff();
  Inertia in;
  for (double e : ev) (e > tol ? in.positive : e < -tol ? in.negative : in.zero) += 1;
  return in;
}

// An interior-point KKT matrix [H + D, Jᵀ; J, -δ I] with a banded, indefinite H (a chain of
// stages like a collocation grid, `band` entries wide), some zero diagonal entries in H, and a
// sparse J.
MatrixXd kkt_matrix(std::mt19937& rng, int n, int m, double delta_c, int band = 4) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  MatrixXd h = MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = i; j < std::min(n, i + band); ++j) {
      if (u(rng) > 0.2) h(i, j) = h(j, i) = u(rng) * (j == i ? 10.0 : 3.0);
    }
    if (i % 5 == 2) h(i, i) = 0.0;
  }
  MatrixXd jac = MatrixXd::Zero(m, n);
  for (int r = 0; r < m; ++r) {
    const int centre = r * n / m;
    for (int j = std::max(0, centre - 3); j < std::min(n, centre + 4); ++j) {
      if (u(rng) > 0.3) jac(r, j) = u(rng) * 100.0;
    }
    jac(r, std::min(n - 1, centre)) += 2.0;
  }
  MatrixXd k = MatrixXd::Zero(n + m, n + m);
  k.topLeftCorner(n, n) = h;
  k.bottomLeftCorner(m, n) = jac;
  k.topRightCorner(n, m) = jac.transpose();
  k.bottomRightCorner(m, m) = -delta_c * MatrixXd::Identity(m, m);
  return k;
}

// A nonsingular one: random draws that come out (numerically) singular are drawn again.
MatrixXd nonsingular_kkt_matrix(std::mt19937& rng, int n, int m, double delta_c, int band = 4) {
  for (;;) {
    MatrixXd k = kkt_matrix(rng, n, m, delta_c, band);
    const VectorXd ev = Eigen::SelfAdjointEigenSolver<MatrixXd>(k).eigenvalues();
    if (ev.cwiseAbs().minCoeff() > 1e-6 * ev.cwiseAbs().maxCoeff()) return k;
  }
}

// Factorises with dcol's solver; checks the inertia against the eigenvalues and the solution of
// a random right-hand side against the residual.
void expect_solves(const MatrixXd& a, SparseLdlt& solver, std::mt19937& rng) {
  const UpperRows upper(a);
  solver.analyse(static_cast<int>(a.rows()), upper.start.data(), upper.index.data());
  ASSERT_EQ(solver.factorise(upper.values.data()), SparseLdlt::Status::kSuccess);
  const Inertia in = dense_inertia(a);
  ASSERT_EQ(in.zero, 0) << "test matrix unexpectedly singular";
  EXPECT_EQ(solver.positive_eigenvalues(), in.positive);
  EXPECT_EQ(solver.negative_eigenvalues(), in.negative);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  VectorXd b(a.rows());
  for (double& v : b) v = u(rng);
  VectorXd x = b;
  solver.solve(x.data());
  const VectorXd reference = a.lu().solve(b);
  const double cond_scale = a.norm() * reference.norm();
  EXPECT_LT((a * x - b).norm() / cond_scale, 1e-10);
  EXPECT_LT((x - reference).norm() / reference.norm(), 1e-6);
}

TEST(SparseLdlt, DiagonalMatrixGivesItsSignsAndInverse) {
  MatrixXd a = VectorXd::LinSpaced(6, -2.5, 2.5).asDiagonal();
  std::mt19937 rng(1);
  SparseLdlt solver;
  expect_solves(a, solver, rng);
  EXPECT_EQ(solver.negative_eigenvalues(), 3);
  EXPECT_EQ(solver.delayed_pivots(), 0);
}

TEST(SparseLdlt, ZeroDiagonalNeedsTwoByTwoPivots) {
  // [0 1; 1 0] blocks: no 1x1 pivot exists.
  MatrixXd a = MatrixXd::Zero(6, 6);
  for (int i = 0; i < 6; i += 2) a(i, i + 1) = a(i + 1, i) = 1.0 + i;
  std::mt19937 rng(2);
  SparseLdlt solver;
  expect_solves(a, solver, rng);
  EXPECT_EQ(solver.two_by_two_pivots(), 3);
  EXPECT_EQ(solver.negative_eigenvalues(), 3);
}

TEST(SparseLdlt, KktMatricesMatchDenseInertiaAndSolution) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 40; ++trial) {
    const int n = 10 + trial * 3;
    const int m = n / 2 + trial % 5;
    const MatrixXd a = nonsingular_kkt_matrix(rng, n, m, trial % 3 == 0 ? 1e-8 : 0.0);
    SparseLdlt solver;
    SCOPED_TRACE("trial " + std::to_string(trial));
    expect_solves(a, solver, rng);
  }
}

TEST(SparseLdlt, StrictThresholdDelaysPivotsAndStillSolves) {
  std::mt19937 rng(4);
  SparseLdlt::Options options;
  options.pivot_threshold = 0.5;
  int delayed = 0;
  for (int trial = 0; trial < 10; ++trial) {
    const MatrixXd a = nonsingular_kkt_matrix(rng, 60, 30, 0.0);
    SparseLdlt solver(options);
    expect_solves(a, solver, rng);
    delayed += solver.delayed_pivots();
  }
  EXPECT_GT(delayed, 0) << "the strict threshold should have delayed some pivots";
}

TEST(SparseLdlt, RefactorisesNewValuesOnTheSamePattern) {
  std::mt19937 rng(5);
  MatrixXd a = nonsingular_kkt_matrix(rng, 40, 20, 0.0);
  const UpperRows upper(a);
  SparseLdlt solver;
  solver.analyse(static_cast<int>(a.rows()), upper.start.data(), upper.index.data());
  for (int round = 0; round < 3; ++round) {
    MatrixXd shifted = a;
    shifted.topLeftCorner(40, 40).diagonal().array() += 5.0 * round;
    UpperRows values(shifted);
    ASSERT_EQ(values.index, upper.index);
    ASSERT_EQ(solver.factorise(values.values.data()), SparseLdlt::Status::kSuccess);
    EXPECT_EQ(solver.negative_eigenvalues(), dense_inertia(shifted).negative);
    VectorXd x = VectorXd::Ones(60);
    solver.solve(x.data());
    EXPECT_LT((shifted * x - VectorXd::Ones(60)).norm(), 1e-8 * shifted.norm() * x.norm());
  }
}

TEST(SparseLdlt, ReportsSingularMatrices) {
  MatrixXd a = MatrixXd::Zero(4, 4);
  a(0, 0) = 1.0;
  a(1, 2) = a(2, 1) = 1.0;  // row and column 3 empty
  const UpperRows upper(a);
  SparseLdlt solver;
  solver.analyse(4, upper.start.data(), upper.index.data());
  EXPECT_EQ(solver.factorise(upper.values.data()), SparseLdlt::Status::kSingular);
  std::vector<double> with_nan = upper.values;
  with_nan[0] = std::nan("");
  EXPECT_EQ(solver.factorise(with_nan.data()), SparseLdlt::Status::kInvalidValues);
  std::vector<double> rhs(4, 1.0);
  EXPECT_THROW(solver.solve(rhs.data()), std::logic_error);
}

// Numerically singular matrices, whose last pivots are rounding noise: a rank-1 matrix, and KKT
// systems whose constraint rows repeat one another (scaled), which a 2x2 block of noise must not
// hide.
TEST(SparseLdlt, RankDeficientMatricesAreSingular) {
  SparseLdlt solver;
  const Eigen::Vector3d v(5.0, 6.0, 7.0);
  const MatrixXd rank_one = v * v.transpose() / 3.0;
  const UpperRows r1(rank_one);
  solver.analyse(3, r1.start.data(), r1.index.data());
  EXPECT_EQ(solver.factorise(r1.values.data()), SparseLdlt::Status::kSingular);

  MatrixXd kkt = MatrixXd::Zero(5, 5);
  kkt.topLeftCorner(3, 3) = Eigen::Vector3d(4.0, 1.0, 2.0).asDiagonal();
  const Eigen::RowVector3d row(0.0, -6.0, 5.0);
  kkt.block(3, 0, 1, 3) = row;
  kkt.block(4, 0, 1, 3) = row / 5.0;
  kkt.block(0, 3, 3, 1) = row.transpose();
  kkt.block(0, 4, 3, 1) = row.transpose() / 5.0;
  const UpperRows k5(kkt);
  solver.analyse(5, k5.start.data(), k5.index.data());
  EXPECT_EQ(solver.factorise(k5.values.data()), SparseLdlt::Status::kSingular);

  std::mt19937 rng(6);
  std::uniform_real_distribution<double> u(0.1, 10.0);
  int accepted = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const int n = 20 + trial % 20, m = n / 2;
    MatrixXd a = nonsingular_kkt_matrix(rng, n, m, 0.0);
    const int copy = trial % m, into = (trial + 1) % m;
    const double factor = u(rng);
    a.row(n + into).head(n) = factor * a.row(n + copy).head(n);
    a.col(n + into).head(n) = factor * a.col(n + copy).head(n);
    const UpperRows dup(a);
    solver.analyse(n + m, dup.start.data(), dup.index.data());
    accepted += solver.factorise(dup.values.data()) != SparseLdlt::Status::kSingular;
  }
  EXPECT_EQ(accepted, 0) << "singular KKT matrices reported as factorised";
}

// The default threshold keeps the residual small over many random KKT systems (not one seed).
TEST(SparseLdlt, DefaultThresholdIsAccurateOverManySeeds) {
  for (unsigned seed = 10; seed < 20; ++seed) {
    std::mt19937 rng(seed);
    for (int trial = 0; trial < 12; ++trial) {
      const int n = 20 + 7 * trial, m = n / 2 + trial % 4;
      const MatrixXd a = nonsingular_kkt_matrix(rng, n, m, trial % 2 == 0 ? 1e-8 : 0.0);
      SparseLdlt solver;
      SCOPED_TRACE("seed " + std::to_string(seed) + " trial " + std::to_string(trial));
      expect_solves(a, solver, rng);
    }
  }
}

// Wide bands and a few dense columns (like a free final time) make fronts whose update blocks
// are larger than the update kernel's 8 x 4 register blocks, with every remainder of rows and
// columns among the sizes.
TEST(SparseLdlt, LargeFrontsMatchDenseInertiaAndSolution) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 8; ++trial) {
    const int n = 60 + 5 * trial, m = n / 2 + trial;
    MatrixXd a = nonsingular_kkt_matrix(rng, n, m, 1e-8, 10 + trial);
    for (int dense = 0; dense < 2 + trial % 3; ++dense) {
      const int column = n - 1 - dense;
      for (int i = 0; i < n + m; ++i) {
        if (i != column && u(rng) > 0.4) a(i, column) = a(column, i) = u(rng);
      }
    }
    SparseLdlt solver;
    SCOPED_TRACE("trial " + std::to_string(trial));
    expect_solves(a, solver, rng);
  }
}

// Two factorisations at once (as when one is made ahead on another thread) give the same bits
// as one alone: the solver keeps no state outside its object, and its dense kernels are its own
// (a BLAS need not be safe to call from two threads: Debian's serial OpenBLAS is not). Whether the
// threads overlap depends on the scheduler, so a shared state would fail this test often (with
// OpenBLAS's dgemm about 105 of 150 solves per thread differed, in 12 of 20 runs on a loaded
// host) but not always; the ctest kkt_solver_calls_no_blas says deterministically that the
// library does not call the BLAS's level 3.
TEST(SparseLdlt, TwoThreadsFactoriseBitForBitAsOne) {
  std::mt19937 rng(11);
  const int n = 600, m = 400;
  const MatrixXd a = kkt_matrix(rng, n, m, 1e-8, 12);
  const UpperRows upper(a);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  VectorXd b(n + m);
  for (double& v : b) v = u(rng);
  auto factorise_and_solve = [&](SparseLdlt& solver) {
    VectorXd x = b;
    if (solver.factorise(upper.values.data()) != SparseLdlt::Status::kSuccess) return VectorXd();
    solver.solve(x.data());
    return x;
  };
  SparseLdlt alone;
  alone.analyse(n + m, upper.start.data(), upper.index.data());
  const VectorXd reference = factorise_and_solve(alone);
  ASSERT_EQ(reference.size(), n + m);
  ASSERT_LT((a * reference - b).norm() / (a.norm() * reference.norm()), 1e-10);

  constexpr int kRepeats = 150;
  std::vector<int> differing(2, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < 2; ++t) {
    threads.emplace_back([&, t] {
      SparseLdlt solver;
      solver.analyse(n + m, upper.start.data(), upper.index.data());
      for (int r = 0; r < kRepeats; ++r) {
        const VectorXd x = factorise_and_solve(solver);
        if (x.size() != reference.size() ||
            std::memcmp(x.data(), reference.data(), sizeof(double) * x.size()) != 0) {
          ++differing[t];
        }
      }
    });
  }
  for (std::thread& thread : threads) thread.join();
  EXPECT_EQ(differing[0], 0);
  EXPECT_EQ(differing[1], 0);
}

TEST(SparseLdlt, RejectsBadPatterns) {
  SparseLdlt solver;
  const std::vector<int> start{0, 1, 2}, index{0, 5};
  EXPECT_THROW(solver.analyse(2, start.data(), index.data()), std::invalid_argument);
  EXPECT_EQ(solver.factorise(nullptr), SparseLdlt::Status::kNotAnalysed);
}

}  // namespace
