// dcol's dual numbers against Eigen's AutoDiffScalar (fixed-size derivative vectors), on the
// same 15-input, 12-output test function (a chain of rotations and products like a manipulator's
// dynamics): the Jacobian (Dual<16> vs AutoDiffScalar<Vector16d>) and the Hessian of a weighted
// sum of the outputs (Dual2<16> vs AutoDiffScalar nested in itself).
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include "dcol/ad/dual.hpp"
#include "dcol/ad/dual2.hpp"

namespace {

constexpr int kIn = 15;
constexpr int kOut = 12;

template <class T>
void test_function(const T* z, T* out) {
  using std::cos;
  using std::sin;
  T c = T(1.0), s = T(0.0);
  for (int i = 0; i < kOut; ++i) {
    const T a = z[i % kIn], b = z[(i + 3) % kIn], e = z[(i + 7) % kIn];
    const T ca = cos(a), sa = sin(a);
    const T c2 = c * ca - s * sa, s2 = s * ca + c * sa;  // an accumulated rotation
    c = c2;
    s = s2;
    out[i] = c * b * e + s * z[(i + 11) % kIn] - 0.5 * b * b * s + e / (2.0 + c * c);
  }
}

const double kPoint[kIn] = {0.3, -0.2, 0.7,  1.1, -0.5, 0.05, 0.9, -1.2,
                            0.4, 0.6,  -0.8, 0.2, 1.3,  -0.1, 0.25};

void BM_JacobianDcolDual(benchmark::State& state) {
  using D = dcol::ad::Dual<16>;
  D in[kIn], out[kOut];
  for (auto _ : state) {
    for (int i = 0; i < kIn; ++i) in[i] = D(kPoint[i], i);
    test_function(in, out);
    benchmark::DoNotOptimize(out);
  }
}

void BM_JacobianEigenAutoDiff(benchmark::State& state) {
  using D = Eigen::AutoDiffScalar<Eigen::Matrix<double, 16, 1>>;
  D in[kIn], out[kOut];
  for (auto _ : state) {
    for (int i = 0; i < kIn; ++i) {
      in[i] = D(kPoint[i], Eigen::Matrix<double, 16, 1>::Unit(i));
    }
    test_function(in, out);
    benchmark::DoNotOptimize(out);
  }
}

void BM_HessianDcolDual2(benchmark::State& state) {
  using D = dcol::ad::Dual2<16>;
  static D in[kIn], out[kOut];
  for (auto _ : state) {
    for (int i = 0; i < kIn; ++i) in[i] = D(kPoint[i], i);
    test_function(in, out);
    D sum(0.0);
    for (int i = 0; i < kOut; ++i) sum += (0.1 * (i + 1)) * out[i];
    benchmark::DoNotOptimize(sum);
  }
}

void BM_HessianEigenNestedAutoDiff(benchmark::State& state) {
  using Inner = Eigen::AutoDiffScalar<Eigen::Matrix<double, 16, 1>>;
  using Outer = Eigen::AutoDiffScalar<Eigen::Matrix<Inner, 16, 1>>;
  static Outer in[kIn], out[kOut];
  for (auto _ : state) {
    for (int i = 0; i < kIn; ++i) {
      Eigen::Matrix<Inner, 16, 1> d;
      for (int j = 0; j < 16; ++j)
        d[j] = Inner(i == j ? 1.0 : 0.0, Eigen::Matrix<double, 16, 1>::Zero());
      in[i] = Outer(Inner(kPoint[i], Eigen::Matrix<double, 16, 1>::Unit(i)), d);
    }
    test_function(in, out);
    Outer sum(0.0);
    for (int i = 0; i < kOut; ++i) sum += (0.1 * (i + 1)) * out[i];
    benchmark::DoNotOptimize(sum);
  }
}

}  // namespace

BENCHMARK(BM_JacobianDcolDual);
BENCHMARK(BM_JacobianEigenAutoDiff);
BENCHMARK(BM_HessianDcolDual2);
BENCHMARK(BM_HessianEigenNestedAutoDiff);

BENCHMARK_MAIN();
