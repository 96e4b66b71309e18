// KKT systems of the shuttle's minimum-time NLP (separated Hermite-Simpson on 23 and 103
// intervals, the main job's first and last grids): one factorisation and one solve by dcol's
// SparseLdlt and by MUMPS (Debian's sequential build, with the options Ipopt 3.11 gives it).
// The matrix is [H + sigma I, Jᵀ; J, -delta I] at the linear guess, sigma standing in for the
// barrier terms; both solvers must report the same inertia.
#include <benchmark/benchmark.h>
#include <dmumps_c.h>

#include <Eigen/Core>
#include <map>
#include <stdexcept>
#include <utility>
#include <vector>

#include "dcol/linalg/sparse_ldlt.hpp"
#include "dcol/models/shuttle_arm.hpp"
#include "dcol/models/shuttle_problems.hpp"
#include "dcol/transcription/transcription.hpp"

namespace {

struct Kkt {
  int n = 0;
  std::vector<int> start, index;  // upper triangle by rows, 0-based
  std::vector<double> values;
};

Kkt shuttle_kkt(int intervals) {
  const auto problem = dcol::models::shuttle_min_time(dcol::models::ShuttleArm(), {});
  dcol::transcription::Transcription nlp(problem,
                                         {dcol::transcription::Scheme::kHermiteSimpsonSeparated,
                                          dcol::transcription::Mesh::uniform(intervals)});
  const int nx = nlp.num_variables(), m = nlp.num_constraints();
  const Eigen::VectorXd x = nlp.initial_point();
  const Eigen::VectorXd lambda = Eigen::VectorXd::LinSpaced(m, -1.0, 1.0);
  std::vector<double> jac(nlp.jacobian_pattern().size()), hess(nlp.hessian_pattern().size());
  nlp.jacobian(x.data(), jac.data());
  nlp.hessian(x.data(), 1.0, lambda.data(), hess.data());
  std::map<std::pair<int, int>, double> upper;
  for (int i = 0; i < nx + m; ++i) upper[{i, i}] = i < nx ? 1e-2 : -1e-8;
  for (std::size_t k = 0; k < hess.size(); ++k) {
    const auto& e = nlp.hessian_pattern()[k];
    upper[{e.col, e.row}] += hess[k];
  }
  for (std::size_t k = 0; k < jac.size(); ++k) {
    const auto& e = nlp.jacobian_pattern()[k];
    upper[{e.col, nx + e.row}] += jac[k];
  }
  Kkt kkt;
  kkt.n = nx + m;
  kkt.start.assign(kkt.n + 1, 0);
  for (const auto& [ij, v] : upper) {
    ++kkt.start[ij.first + 1];
    kkt.index.push_back(ij.second);
    kkt.values.push_back(v);
  }
  for (int i = 0; i < kkt.n; ++i) kkt.start[i + 1] += kkt.start[i];
  return kkt;
}

const Kkt& cached_kkt(int intervals) {
  static std::map<int, Kkt> cache;
  auto it = cache.find(intervals);
  if (it == cache.end()) it = cache.emplace(intervals, shuttle_kkt(intervals)).first;
  return it->second;
}

int ldlt_negative_eigenvalues(const Kkt& kkt) {
  dcol::linalg::SparseLdlt solver;
  solver.analyse(kkt.n, kkt.start.data(), kkt.index.data());
  if (solver.factorise(kkt.values.data()) != dcol::linalg::SparseLdlt::Status::kSuccess) {
    throw std::runtime_error("SparseLdlt: singular");
  }
  return solver.negative_eigenvalues();
}

void BM_KktSparseLdlt(benchmark::State& state) {
  const Kkt& kkt = cached_kkt(static_cast<int>(state.range(0)));
  dcol::linalg::SparseLdlt solver;
  solver.analyse(kkt.n, kkt.start.data(), kkt.index.data());
  std::vector<double> rhs(kkt.n);
  for (auto _ : state) {
    if (solver.factorise(kkt.values.data()) != dcol::linalg::SparseLdlt::Status::kSuccess) {
      state.SkipWithError("singular");
      break;
    }
    std::fill(rhs.begin(), rhs.end(), 1.0);
    solver.solve(rhs.data());
    benchmark::DoNotOptimize(rhs.data());
  }
  state.counters["n"] = kkt.n;
  state.counters["negative"] = solver.negative_eigenvalues();
  state.counters["delayed"] = solver.delayed_pivots();
  state.counters["factor_entries"] = static_cast<double>(solver.factor_entries());
}
BENCHMARK(BM_KktSparseLdlt)->ArgName("intervals")->Arg(23)->Arg(103)->Unit(benchmark::kMillisecond);

void BM_KktMumps(benchmark::State& state) {
  const Kkt& kkt = cached_kkt(static_cast<int>(state.range(0)));
  std::vector<int> irn, jcn;
  for (int i = 0; i < kkt.n; ++i) {
    for (int k = kkt.start[i]; k < kkt.start[i + 1]; ++k) {
      irn.push_back(i + 1);
      jcn.push_back(kkt.index[k] + 1);
    }
  }
  std::vector<double> values = kkt.values, rhs(kkt.n);
  DMUMPS_STRUC_C id{};
  id.job = -1;
  id.par = 1;
  id.sym = 2;
  id.comm_fortran = -987654;  // USE_COMM_WORLD
  dmumps_c(&id);
  id.icntl[0] = id.icntl[1] = id.icntl[2] = -1;
  id.icntl[3] = 0;
  id.icntl[5] = 7;      // permuting and scaling: automatic (Ipopt's mumps_permuting_scaling)
  id.icntl[6] = 7;      // ordering: automatic (mumps_pivot_order)
  id.icntl[7] = 77;     // scaling: automatic (mumps_scaling)
  id.icntl[9] = 0;      // no iterative refinement
  id.icntl[12] = 1;     // no ScaLAPACK root
  id.icntl[13] = 1000;  // memory: 1000 % (mumps_mem_percent)
  id.cntl[0] = 1e-6;    // pivot tolerance (mumps_pivtol)
  id.n = kkt.n;
  id.nz = static_cast<int>(irn.size());
  id.irn = irn.data();
  id.jcn = jcn.data();
  id.a = values.data();
  id.job = 1;
  dmumps_c(&id);
  for (auto _ : state) {
    id.job = 2;
    dmumps_c(&id);
    if (id.info[0] < 0) {
      state.SkipWithError("MUMPS factorisation failed");
      break;
    }
    std::fill(rhs.begin(), rhs.end(), 1.0);
    id.rhs = rhs.data();
    id.job = 3;
    dmumps_c(&id);
    benchmark::DoNotOptimize(rhs.data());
  }
  state.counters["n"] = kkt.n;
  state.counters["negative"] = id.infog[11];
  state.counters["negative_ldlt"] = ldlt_negative_eigenvalues(kkt);
  state.counters["factor_entries"] = static_cast<double>(id.infog[28]);
  id.job = -2;
  dmumps_c(&id);
}
BENCHMARK(BM_KktMumps)->ArgName("intervals")->Arg(23)->Arg(103)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
