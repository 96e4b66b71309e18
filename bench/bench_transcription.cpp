// Micro-benchmarks of the NLP evaluations (constraints, Jacobian, Hessian of the Lagrangian) of
// the brachistochrone per scheme and mesh size.
#include <benchmark/benchmark.h>

#include "dcol/models/validation.hpp"
#include "dcol/transcription/transcription.hpp"

namespace {

using dcol::transcription::Mesh;
using dcol::transcription::Scheme;
using dcol::transcription::Transcription;

enum class Kind { kConstraints, kJacobian, kHessian };

void evaluate(benchmark::State& state, Scheme scheme, Kind kind) {
  Transcription nlp(dcol::models::brachistochrone(),
                    {scheme, Mesh::uniform(static_cast<int>(state.range(0)))});
  const dcol::VectorXd a = nlp.initial_point(), b = a.array() + 1e-6;
  const dcol::VectorXd lambda = dcol::VectorXd::Ones(nlp.num_constraints());
  std::vector<double> out(std::max({static_cast<std::size_t>(nlp.num_constraints()),
                                    nlp.jacobian_pattern().size(), nlp.hessian_pattern().size()}));
  bool flip = false;
  for (auto _ : state) {
    const double* x = (flip = !flip) ? a.data() : b.data();  // defeat the point cache
    switch (kind) {
      case Kind::kConstraints:
        nlp.constraints(x, out.data());
        break;
      case Kind::kJacobian:
        nlp.jacobian(x, out.data());
        break;
      case Kind::kHessian:
        nlp.hessian(x, 1.0, lambda.data(), out.data());
        break;
    }
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_Setup(benchmark::State& state) {
  const auto problem = dcol::models::brachistochrone();
  for (auto _ : state) {
    Transcription nlp(problem, {Scheme::kHermiteSimpsonSeparated,
                                Mesh::uniform(static_cast<int>(state.range(0)))});
    benchmark::DoNotOptimize(nlp.jacobian_pattern().data());
  }
}

}  // namespace

BENCHMARK_CAPTURE(evaluate, hs_constraints, Scheme::kHermiteSimpsonSeparated, Kind::kConstraints)
    ->Arg(50)
    ->Arg(1000);
BENCHMARK_CAPTURE(evaluate, hs_jacobian, Scheme::kHermiteSimpsonSeparated, Kind::kJacobian)
    ->Arg(50)
    ->Arg(1000);
BENCHMARK_CAPTURE(evaluate, hs_hessian, Scheme::kHermiteSimpsonSeparated, Kind::kHessian)
    ->Arg(50)
    ->Arg(1000);
BENCHMARK_CAPTURE(evaluate, compressed_jacobian, Scheme::kHermiteSimpsonCompressed, Kind::kJacobian)
    ->Arg(50)
    ->Arg(1000);
BENCHMARK_CAPTURE(evaluate, compressed_hessian, Scheme::kHermiteSimpsonCompressed, Kind::kHessian)
    ->Arg(50)
    ->Arg(1000);
BENCHMARK_CAPTURE(evaluate, trapezoidal_hessian, Scheme::kTrapezoidal, Kind::kHessian)
    ->Arg(50)
    ->Arg(1000);
BENCHMARK(BM_Setup)->Arg(50)->Arg(1000);

BENCHMARK_MAIN();
