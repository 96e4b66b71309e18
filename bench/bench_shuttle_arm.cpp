// Cost of the shuttle-arm dynamics at one point, as the transcription uses it: f(x, u) in double,
// its Jacobian and the Hessian of lambda^T f through make_ad_function (the optimal-control
// layer's point layout z = [x (12), u (3), t]); and the derivatives one Ipopt iteration needs on
// Table 1's NLP (minimum energy, the wall on, separated Hermite-Simpson on 23 intervals: 47 points
// with dynamics), the constraint Jacobian and the Hessian of the Lagrangian, in 1 or 2 threads.
#include <benchmark/benchmark.h>

#include <Eigen/Core>

#include "dcol/ad/function.hpp"
#include "dcol/models/shuttle_arm.hpp"
#include "dcol/models/shuttle_problems.hpp"
#include "dcol/transcription/transcription.hpp"

namespace {

using dcol::VecIn;
using dcol::VecOut;

struct PointFunction {
  // Only the model's own capacity is compiled for the duals (a build-time saving).
  static constexpr int kAdCapacity = dcol::models::ShuttleArm::kAdCapacity;
  dcol::models::ShuttleArm arm;
  template <class T>
  void operator()(const VecIn<T>& z, VecOut<T>& out) const {
    const VecIn<T> x(z.data(), 12), u(z.data() + 12, 3), p(z.data() + 15, 0);
    arm(x, u, p, z[15], out);
  }
};

Eigen::VectorXd point() {
  Eigen::VectorXd z(16);
  z << 0.01, -0.02, 0.03, 0.9, 0.4683, 2.0, 1e-3, -2e-3, 1e-3, 0.02, -0.01, 0.03, 300.0, -500.0,
      700.0, 10.0;
  return z;
}

void BM_DynamicsDouble(benchmark::State& state) {
  const dcol::models::ShuttleArm arm;
  const Eigen::VectorXd z = point();
  Eigen::VectorXd dx(12);
  const VecIn<double> x(z.data(), 12), u(z.data() + 12, 3), p(z.data() + 15, 0);
  VecOut<double> out(dx.data(), 12);
  for (auto _ : state) {
    arm(x, u, p, z[15], out);
    benchmark::DoNotOptimize(dx.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_DynamicsDouble);

// Argument 2: the recorded tape through its compiled sweeps (the default, src/models/
// shuttle_arm_tape.cpp); 1: the tape interpreted; 0: dual numbers only.
dcol::ad::VectorFunction point_function(const benchmark::State& state) {
  return dcol::ad::make_ad_function("shuttle_arm", 16, 12,
                                    PointFunction{dcol::models::ShuttleArm()},
                                    dcol::ad::AdOptions{state.range(0) > 0, state.range(0) > 1});
}

void BM_Jacobian(benchmark::State& state) {
  const auto f = point_function(state);
  auto ws = f.make_workspace();
  const Eigen::VectorXd z = point();
  Eigen::VectorXd out(12), jac(f.jacobian_pattern().size());
  for (auto _ : state) {
    f.jacobian(ws, z.data(), out.data(), jac.data());
    benchmark::DoNotOptimize(jac.data());
    benchmark::ClobberMemory();
  }
  state.counters["nonzeros"] = static_cast<double>(jac.size());
}
BENCHMARK(BM_Jacobian)->ArgName("tape")->Arg(2)->Arg(1)->Arg(0);

void BM_HessianOfLagrangian(benchmark::State& state) {
  const auto f = point_function(state);
  auto ws = f.make_workspace();
  const Eigen::VectorXd z = point();
  Eigen::VectorXd lambda = Eigen::VectorXd::LinSpaced(12, -1.0, 1.0);
  Eigen::VectorXd hess(f.hessian_pattern().size());
  for (auto _ : state) {
    f.hessian(ws, z.data(), lambda.data(), hess.data());
    benchmark::DoNotOptimize(hess.data());
    benchmark::ClobberMemory();
  }
  state.counters["nonzeros"] = static_cast<double>(hess.size());
}
BENCHMARK(BM_HessianOfLagrangian)->ArgName("tape")->Arg(2)->Arg(1)->Arg(0);

void BM_IterationDerivatives(benchmark::State& state) {
  dcol::models::ShuttleProblemOptions options;
  options.q3_initial = 2.205;
  const auto problem = dcol::models::shuttle_min_energy(dcol::models::ShuttleArm(), options);
  dcol::transcription::Transcription nlp(problem,
                                         {dcol::transcription::Scheme::kHermiteSimpsonSeparated,
                                          dcol::transcription::Mesh::uniform(23)});
  nlp.set_threads(static_cast<int>(state.range(0)));
  const Eigen::VectorXd a = nlp.initial_point(), b = a.array() + 1e-6;
  const Eigen::VectorXd lambda = Eigen::VectorXd::LinSpaced(nlp.num_constraints(), -1.0, 1.0);
  std::vector<double> jac(nlp.jacobian_pattern().size()), hess(nlp.hessian_pattern().size());
  bool flip = false;
  for (auto _ : state) {
    const double* x = (flip = !flip) ? a.data() : b.data();  // a new point every iteration
    nlp.jacobian(x, jac.data());
    nlp.hessian(x, 1.0, lambda.data(), hess.data());
    benchmark::DoNotOptimize(hess.data());
  }
}
BENCHMARK(BM_IterationDerivatives)->ArgName("threads")->Arg(1)->Arg(2)->UseRealTime();

}  // namespace
