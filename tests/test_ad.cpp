// Automatic differentiation: dual numbers, second-order duals, tracing, and VectorFunction,
// all checked against central finite differences.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <random>

#include "dcol/ad/function.hpp"

namespace {

using dcol::VecIn;
using dcol::VecOut;

// Exercises every overloaded operation on a smooth region of its inputs.
struct Kitchen {
  template <class T>
  void operator()(const VecIn<T>& z, VecOut<T>& out) const {
    using std::acos;
    using std::asin;
    using std::atan;
    using std::atan2;
    using std::cos;
    using std::cosh;
    using std::exp;
    using std::log;
    using std::pow;
    using std::sin;
    using std::sinh;
    using std::sqrt;
    using std::tan;
    using std::tanh;
    const T a = z[0], b = z[1], c = z[2], d = z[3];
    out[0] = a * b + sin(c) * exp(d) - b / (2.0 + a * a);
    out[1] = sqrt(1.0 + c * c) * log(2.0 + b * b) + pow(a * a + 1.0, 1.5) - 3.0 / (1.0 + d * d);
    out[2] = atan2(a, b + 3.0) + tanh(c * d) + asin(0.3 * a) + acos(0.2 * d) + atan(b * c);
    out[3] = sinh(0.5 * a) * cosh(0.3 * b) + tan(0.4 * c) + pow(2.0, d) + pow(1.5 + a * a, b);
    out[4] = 7.0 * a - d;  // linear
    T acc = a;
    acc += b;
    acc -= 0.5 * c;
    acc *= d;
    acc /= (2.0 + b * b);
    out[5] = acc - (1.0 - a) + (2.0 * b) / 3.0;
  }
};

constexpr int kInputs = 4;
constexpr int kOutputs = 6;

Eigen::VectorXd eval_double(const Eigen::VectorXd& z) {
  Eigen::VectorXd out = Eigen::VectorXd::Zero(kOutputs);
  VecIn<double> zin(z.data(), z.size());
  VecOut<double> zout(out.data(), out.size());
  Kitchen{}(zin, zout);
  return out;
}

Eigen::MatrixXd fd_jacobian(const Eigen::VectorXd& z) {
  Eigen::MatrixXd J(kOutputs, kInputs);
  const double h = 1e-6;
  for (int j = 0; j < kInputs; ++j) {
    Eigen::VectorXd zp = z, zm = z;
    zp[j] += h;
    zm[j] -= h;
    J.col(j) = (eval_double(zp) - eval_double(zm)) / (2 * h);
  }
  return J;
}

const Eigen::VectorXd kPoint = (Eigen::VectorXd(4) << 0.7, -0.4, 1.1, 0.5).finished();

TEST(Dual, JacobianMatchesFiniteDifferences) {
  using D = dcol::ad::Dual<4>;
  std::vector<D> in(kInputs), out(kOutputs);
  for (int i = 0; i < kInputs; ++i) in[i] = D(kPoint[i], i);
  VecIn<D> zin(in.data(), kInputs);
  VecOut<D> zout(out.data(), kOutputs);
  Kitchen{}(zin, zout);
  const Eigen::MatrixXd fd = fd_jacobian(kPoint);
  const Eigen::VectorXd values = eval_double(kPoint);
  for (int i = 0; i < kOutputs; ++i) {
    EXPECT_NEAR(out[i].v, values[i], 1e-14);
    for (int j = 0; j < kInputs; ++j) EXPECT_NEAR(out[i].d[j], fd(i, j), 1e-7) << i << "," << j;
  }
}

TEST(Dual2, HessianMatchesFiniteDifferencesOfGradients) {
  using D2 = dcol::ad::Dual2<4>;
  using D = dcol::ad::Dual<4>;
  std::vector<D2> in(kInputs), out(kOutputs);
  for (int i = 0; i < kInputs; ++i) in[i] = D2(kPoint[i], i);
  VecIn<D2> zin(in.data(), kInputs);
  VecOut<D2> zout(out.data(), kOutputs);
  Kitchen{}(zin, zout);
  auto gradient = [](const Eigen::VectorXd& z, int output) {
    std::vector<D> din(kInputs), dout(kOutputs);
    for (int i = 0; i < kInputs; ++i) din[i] = D(z[i], i);
    VecIn<D> a(din.data(), kInputs);
    VecOut<D> b(dout.data(), kOutputs);
    Kitchen{}(a, b);
    Eigen::VectorXd g(kInputs);
    for (int j = 0; j < kInputs; ++j) g[j] = dout[output].d[j];
    return g;
  };
  const double h = 1e-6;
  for (int i = 0; i < kOutputs; ++i) {
    const Eigen::VectorXd g = gradient(kPoint, i);
    for (int j = 0; j < kInputs; ++j) EXPECT_NEAR(out[i].g[j], g[j], 1e-12);
    for (int r = 0; r < kInputs; ++r) {
      Eigen::VectorXd zp = kPoint, zm = kPoint;
      zp[r] += h;
      zm[r] -= h;
      const Eigen::VectorXd column = (gradient(zp, i) - gradient(zm, i)) / (2 * h);
      for (int c = 0; c <= r; ++c) {
        EXPECT_NEAR(out[i].h[r * (r + 1) / 2 + c], column[c], 1e-6) << i << ":" << r << "," << c;
      }
    }
  }
}

TEST(Dual2, AtanTwoExactInEveryQuadrant) {
  using D2 = dcol::ad::Dual2<2>;
  for (double angle = -3.0; angle < 3.1; angle += 0.5) {
    const double x0 = 1.3 * std::cos(angle), y0 = 1.3 * std::sin(angle);
    const D2 r = atan2(D2(y0, 1), D2(x0, 0));
    EXPECT_NEAR(r.v, std::atan2(y0, x0), 1e-14);
    const double r2 = x0 * x0 + y0 * y0;
    EXPECT_NEAR(r.g[0], -y0 / r2, 1e-13);
    EXPECT_NEAR(r.g[1], x0 / r2, 1e-13);
    EXPECT_NEAR(r.h[0], 2 * x0 * y0 / (r2 * r2), 1e-12);   // d2/dx2
    EXPECT_NEAR(r.h[2], -2 * x0 * y0 / (r2 * r2), 1e-12);  // d2/dy2
  }
}

TEST(Tracer, FindsStructuralPatterns) {
  using dcol::ad::Tracer;
  std::vector<Tracer> in(kInputs), out(kOutputs);
  dcol::ad::HessianRecorder recorder(kInputs);
  for (int i = 0; i < kInputs; ++i) in[i] = Tracer(kPoint[i], i);
  VecIn<Tracer> zin(in.data(), kInputs);
  VecOut<Tracer> zout(out.data(), kOutputs);
  Kitchen{}(zin, zout);
  EXPECT_EQ(out[4].deps.to_ulong(), 0b1001u);  // 7a - d
  EXPECT_EQ(out[0].deps.to_ulong(), 0b1111u);
  // Every pair meets nonlinearly somewhere except none: check a few known ones.
  EXPECT_TRUE(recorder.rows()[0][1]);  // a*b
  EXPECT_TRUE(recorder.rows()[2][3]);  // sin(c) exp(d)
}

TEST(Tracer, LinearAndPiecewiseLinearAddNoHessianPairs) {
  using dcol::ad::Tracer;
  dcol::ad::HessianRecorder recorder(3);
  const Tracer a(0.5, 0), b(-0.2, 1), c(1.0, 2);
  const Tracer r = 2.0 * a - b / 4.0 + abs(c) + max(a, b) - min(b, 3.0);
  EXPECT_EQ(r.deps.to_ulong(), 0b111u);
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(recorder.rows()[i].none());
  const Tracer q = a * c;
  EXPECT_TRUE(recorder.rows()[0][2]);
  EXPECT_TRUE(recorder.rows()[2][0]);
  EXPECT_FALSE(recorder.rows()[0][0]);
  (void)q;
}

// A function with a sparse, banded structure and more inputs than one dual-number chunk.
struct Banded {
  int n;
  template <class T>
  void operator()(const VecIn<T>& z, VecOut<T>& out) const {
    using std::sin;
    for (int i = 0; i + 1 < n; ++i) out[i] = z[i] * z[i + 1] + sin(z[i]) - 0.5 * z[i + 1];
    out[n - 1] = z[0] + z[n - 1];
  }
};

TEST(VectorFunction, SparseDerivativesMatchFiniteDifferencesAcrossChunks) {
  const int n = 41;  // two Jacobian chunks of 32
  auto fn = dcol::ad::make_ad_function("banded", n, n, Banded{n});
  EXPECT_EQ(fn.jacobian_pattern().size(), static_cast<std::size_t>(2 * (n - 1) + 2));
  auto ws = fn.make_workspace();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::VectorXd z(n);
  for (int i = 0; i < n; ++i) z[i] = u(rng);
  Eigen::VectorXd out(n), out2(n);
  std::vector<double> jac(fn.jacobian_pattern().size());
  fn.jacobian(ws, z.data(), out.data(), jac.data());
  fn.eval(ws, z.data(), out2.data());
  EXPECT_LT((out - out2).norm(), 1e-15);
  const double h = 1e-6;
  for (std::size_t k = 0; k < jac.size(); ++k) {
    const auto [r, c] = fn.jacobian_pattern()[k];
    Eigen::VectorXd zp = z, zm = z, op(n), om(n);
    zp[c] += h;
    zm[c] -= h;
    fn.eval(ws, zp.data(), op.data());
    fn.eval(ws, zm.data(), om.data());
    EXPECT_NEAR(jac[k], (op[r] - om[r]) / (2 * h), 1e-8);
  }
}

TEST(VectorFunction, WeightedHessianMatchesFiniteDifferences) {
  auto fn = dcol::ad::make_ad_function("kitchen", kInputs, kOutputs, Kitchen{});
  auto ws = fn.make_workspace();
  const Eigen::VectorXd w =
      (Eigen::VectorXd(kOutputs) << 0.3, -1.2, 0.7, 2.0, 5.0, -0.4).finished();
  std::vector<double> hess(fn.hessian_pattern().size());
  fn.hessian(ws, kPoint.data(), w.data(), hess.data());
  auto weighted = [&](const Eigen::VectorXd& z) { return w.dot(eval_double(z)); };
  const double h = 1e-4;
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(kInputs, kInputs);
  for (std::size_t k = 0; k < hess.size(); ++k) {
    dense(fn.hessian_pattern()[k].row, fn.hessian_pattern()[k].col) = hess[k];
  }
  for (int r = 0; r < kInputs; ++r) {
    for (int c = 0; c <= r; ++c) {
      auto at = [&](double dr, double dc) {
        Eigen::VectorXd z = kPoint;
        z[r] += dr;
        z[c] += dc;
        return weighted(z);
      };
      const double fd = (at(h, h) - at(h, -h) - at(-h, h) + at(-h, -h)) / (4 * h * h);
      EXPECT_NEAR(dense(r, c), fd, 1e-5) << r << "," << c;
    }
  }
}

TEST(VectorFunction, EigenDecompositionsWorkOnDuals) {
  // Differentiate x = A(p)^-1 b through Eigen's LLT: dx/dp = -A^-1 (dA/dp) x.
  using D = dcol::ad::Dual<1>;
  const D p(0.3, 0);
  Eigen::Matrix<D, 2, 2> A;
  A << 2.0 + p, p, p, 3.0;
  Eigen::Matrix<D, 2, 1> b(D(1.0), D(2.0));
  const Eigen::Matrix<D, 2, 1> x = A.llt().solve(b);
  Eigen::Matrix2d Ad;
  Ad << 2.3, 0.3, 0.3, 3.0;
  const Eigen::Vector2d xd = Ad.llt().solve(Eigen::Vector2d(1, 2));
  Eigen::Matrix2d dA;
  dA << 1, 1, 1, 0;
  const Eigen::Vector2d dx = -Ad.llt().solve(dA * xd);
  EXPECT_NEAR(x[0].v, xd[0], 1e-14);
  EXPECT_NEAR(x[0].d[0], dx[0], 1e-13);
  EXPECT_NEAR(x[1].d[0], dx[1], 1e-13);
}

// Every input meets every other: the exact Hessian needs several seeding passes.
struct ProductOfSums {
  template <class T>
  void operator()(const VecIn<T>& z, VecOut<T>& out) const {
    using std::sin;
    T sum = 0.0, sum_sq = 0.0;
    for (int i = 0; i < z.size(); ++i) {
      sum += (1.0 + 0.01 * i) * z[i];
      sum_sq += sin(z[i]) * z[i];
    }
    out[0] = sum * sum + sum_sq;
    out[1] = z[0] * z[z.size() - 1];
  }
};

TEST(VectorFunction, HessianWithManyNonlinearInputsUsesPassesAndStaysExact) {
  const int n = 45;
  auto fn = dcol::ad::make_ad_function("product", n, 2, ProductOfSums{});
  ASSERT_EQ(fn.hessian_pattern().size(), static_cast<std::size_t>(n * (n + 1) / 2));
  auto ws = fn.make_workspace();
  Eigen::VectorXd z(n);
  for (int i = 0; i < n; ++i) z[i] = 0.1 * std::sin(i + 1.0);
  const double w[2] = {0.7, -1.3};
  std::vector<double> hess(fn.hessian_pattern().size());
  fn.hessian(ws, z.data(), w, hess.data());
  for (std::size_t k = 0; k < hess.size(); ++k) {
    const auto [r, c] = fn.hessian_pattern()[k];
    double expected = 0.7 * 2.0 * (1.0 + 0.01 * r) * (1.0 + 0.01 * c);
    if (r == c) expected += 0.7 * (2.0 * std::cos(z[r]) - z[r] * std::sin(z[r]));
    if (r == n - 1 && c == 0) expected += -1.3;
    EXPECT_NEAR(hess[k], expected, 1e-12) << r << "," << c;
  }
}

}  // namespace
