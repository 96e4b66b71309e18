// The entry points of Ipopt's loadable Pardiso interface (Pardiso 4 calling convention), served by
// dcol's SparseLdlt. Ipopt's linear-solver loader opens "libpardiso.so" at run time; this library
// carries that soname, and dcol opens it before Ipopt does when a solve asks for dcol's solver,
// so Ipopt's loader finds it already loaded.
//
// Ipopt passes the upper triangle by rows, 1-based, diagonal included; phase 11 analyses,
// 22 factorises (inertia in iparm[21] and iparm[22]), 33 solves, -1 releases. Error -4 reports a
// singular matrix, which makes Ipopt regularise it; -1 a NaN or an infinity, which stops it.
//
// When the solver posts a forecast (linalg/kkt_forecast.hpp), the first system of an iteration
// after one that needed an inertia correction predicts the shifted system Ipopt will ask for next
// if its inertia is wrong, and that one is factorised on another thread of the problem's pool
// while the first is factorised. A request that is the predicted system factorises the
// prediction's values: ahead when the other thread did so, else then. The results depend on the
// values Ipopt passes alone, not on which thread was free, nor on how many there are.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <exception>
#include <limits>
#include <utility>
#include <vector>

#include "dcol/core/thread_pool.hpp"
#include "dcol/linalg/kkt_forecast.hpp"
#include "dcol/linalg/sparse_ldlt.hpp"

namespace {

using dcol::linalg::KktForecast;
using dcol::linalg::SparseLdlt;

struct Handle {
  SparseLdlt solver;
  std::vector<int> start, index;
  bool factorised = false;

  std::vector<double> forecast;  // the values of the predicted system, when predicted
  SparseLdlt ahead;              // their factorisation, when ahead_ready
  std::vector<int> shifted;      // the entries of the shifted rows' diagonals, ascending
  int shifted_rows = -1;         // the forecast's rows that `shifted` was made for
  long forecast_iteration = -1;  // the solver's iteration last predicted
  bool predicted = false;        // the next request may be the predicted system
  bool ahead_ready = false;
};

constexpr int kSymmetricIndefinite = -2;
constexpr int kErrorInput = -1;
constexpr int kErrorSingular = -4;
constexpr int kErrorInternal = -3;

Handle*& handle_of(void** pt) {
  return reinterpret_cast<Handle*&>(pt[0]);
}

void analyse(Handle& h, int n, const int* ia, const int* ja) {
  h.start.resize(n + 1);
  const int nnz = ia[n] - 1;
  h.index.resize(nnz);
  for (int i = 0; i <= n; ++i) h.start[i] = ia[i] - 1;
  for (int k = 0; k < nnz; ++k) h.index[k] = ja[k] - 1;
  h.solver.analyse(n, h.start.data(), h.index.data());
  // A second analysed solver only where systems may be factorised ahead.
  const KktForecast* forecast = dcol::linalg::current_kkt_forecast();
  h.ahead = forecast != nullptr && forecast->pool != nullptr ? h.solver : SparseLdlt();
  h.predicted = false;
  h.ahead_ready = false;
  h.shifted_rows = -1;
  h.forecast_iteration = -1;
}

// Finds the diagonal entries of rows [0, rows); false when one of them is not stored.
bool find_shifted(Handle& h, int rows) {
  h.shifted_rows = rows;
  h.shifted.clear();
  for (int i = 0; i < rows; ++i) {
    const int* row = h.index.data() + h.start[i];
    const int* end = h.index.data() + h.start[i + 1];
    const int* diagonal = std::find(row, end, i);
    if (diagonal == end) {
      h.shifted.clear();
      return false;
    }
    h.shifted.push_back(static_cast<int>(diagonal - h.index.data()));
  }
  return true;
}

// Whether `values` is the system factorised ahead. Every entry must be the same except the
// shifted diagonal ones: Ipopt sums them as W + (D + shift) and the forecast as (W + D) + shift,
// which round differently, relative to |W| and |D| when they nearly cancel rather than to the sum
// (up to 83 units in the last place on the shuttle problems). 128 units are accepted, far below
// the backward error of a factorisation with threshold pivoting.
bool is_forecast(const Handle& h, const double* values) {
  constexpr double kUlps = 128.0 * std::numeric_limits<double>::epsilon();
  const double* forecast = h.forecast.data();
  int from = 0;
  for (const int k : h.shifted) {
    if (!std::equal(values + from, values + k, forecast + from)) return false;
    const double a = values[k], b = forecast[k];
    if (!(std::abs(a - b) <= kUlps * std::max(std::abs(a), std::abs(b)))) return false;
    from = k + 1;
  }
  return std::equal(values + from, values + h.forecast.size(), forecast + from);
}

// Factorises `values` (or, when they are the predicted system, the prediction's values); with a
// forecast, predicts the system the solver will ask for next and factorises it ahead when the
// pool has another thread free for it.
SparseLdlt::Status factorise(Handle& h, int n, const double* values) {
  KktForecast* forecast = dcol::linalg::current_kkt_forecast();
  if (h.predicted) {
    h.predicted = false;
    const bool ready = h.ahead_ready;
    h.ahead_ready = false;
    if (is_forecast(h, values)) {
      if (forecast != nullptr) ++forecast->counts.used;
      if (ready) {
        std::swap(h.solver, h.ahead);
        return SparseLdlt::Status::kSuccess;
      }
      return h.solver.factorise(h.forecast.data());
    }
  }
  const bool predict =
      forecast != nullptr && n == forecast->system_size && forecast->last_iteration_shift > 0.0 &&
      forecast->iteration != h.forecast_iteration &&
      (h.shifted_rows == forecast->shifted_rows || find_shifted(h, forecast->shifted_rows)) &&
      !h.shifted.empty();
  if (!predict) return h.solver.factorise(values);
  h.forecast_iteration = forecast->iteration;
  h.forecast.assign(values, values + h.index.size());
  const double shift = forecast->next_shift();
  for (const int k : h.shifted) h.forecast[k] += shift;
  h.predicted = true;
  ++forecast->counts.predicted;
  dcol::ThreadPool* pool = forecast->pool;
  if (pool == nullptr || pool->size() < 2) return h.solver.factorise(values);
  SparseLdlt::Status status = SparseLdlt::Status::kNotAnalysed;
  SparseLdlt::Status ahead_status = SparseLdlt::Status::kNotAnalysed;
  // One task per thread, so that the caller's own is the requested factorisation and the next
  // thread's the one ahead; the caller skips the latter when it ends up with it (that thread was
  // asleep), and a failure ahead only loses the head start.
  pool->run(pool->size(), [&](int task, int thread) {
    if (task == 0) {
      status = h.solver.factorise(values);
    } else if (task == 1 && thread != 0) {
      try {
        ahead_status = h.ahead.factorise(h.forecast.data());
      } catch (const std::exception&) {
        ahead_status = SparseLdlt::Status::kNotAnalysed;
      }
    }
  });
  if (ahead_status == SparseLdlt::Status::kSuccess) {
    h.ahead_ready = true;
    ++forecast->counts.factorised_ahead;
  }
  return status;
}

}  // namespace

extern "C" {

// Present so that Ipopt's loader selects the Pardiso 4 calling convention.
void pardiso_ipopt_newinterface() {}

void pardisoinit(void** pt, const int* mtype, const int* /*solver*/, int* iparm, double* dparm,
                 int* error) {
  std::fill(pt, pt + 64, nullptr);
  std::fill(iparm, iparm + 64, 0);
  std::fill(dparm, dparm + 64, 0.0);
  *error = *mtype == kSymmetricIndefinite ? 0 : kErrorInput;
}

void pardiso(void** pt, const int* /*maxfct*/, const int* /*mnum*/, const int* mtype,
             const int* phase, const int* n, const double* a, const int* ia, const int* ja,
             const int* /*perm*/, const int* nrhs, int* iparm, const int* /*msglvl*/, double* b,
             double* x, int* error, double* /*dparm*/) {
  *error = 0;
  try {
    Handle*& h = handle_of(pt);
    if (*phase < 0) {
      delete h;
      h = nullptr;
      return;
    }
    if (*mtype != kSymmetricIndefinite) {
      *error = kErrorInput;
      return;
    }
    const int p = *phase;
    if (p / 10 == 1) {
      if (h == nullptr) h = new Handle;
      analyse(*h, *n, ia, ja);
      h->factorised = false;
    }
    if (h == nullptr) {
      *error = kErrorInternal;
      return;
    }
    if (p == 12 || p == 13 || p / 10 == 2) {
      const auto status = factorise(*h, *n, a);
      if (status != dcol::linalg::SparseLdlt::Status::kSuccess) {
        h->factorised = false;
        *error =
            status == dcol::linalg::SparseLdlt::Status::kSingular ? kErrorSingular : kErrorInput;
        return;
      }
      h->factorised = true;
      iparm[13] = 0;  // perturbed pivots
      iparm[21] = h->solver.positive_eigenvalues();
      iparm[22] = h->solver.negative_eigenvalues();
    }
    if (p == 13 || p == 23 || p == 33) {
      if (!h->factorised) {
        *error = kErrorInternal;
        return;
      }
      // iparm[5] = 1 (Ipopt's choice): the solution replaces b; 0: it goes to x, b unchanged.
      const int columns = std::max(1, *nrhs);
      for (int c = 0; c < columns; ++c) {
        double* rhs = b + static_cast<long>(c) * *n;
        if (iparm[5] == 0) rhs = std::copy(rhs, rhs + *n, x + static_cast<long>(c) * *n) - *n;
        h->solver.solve(rhs);
      }
      iparm[6] = 0;  // iterative refinement steps
    }
  } catch (const std::exception&) {
    Handle* h = handle_of(pt);
    if (h != nullptr) h->factorised = false;
    *error = kErrorInternal;
  }
}

}  // extern "C"
