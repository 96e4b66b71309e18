// The entry points of Ipopt's loadable Pardiso interface (Pardiso 4 calling convention), served by
// dcol's SparseLdlt. Ipopt's linear-solver loader opens "libpardiso.so" at run time; this library
// carries that soname, and dcol opens it before Ipopt does when a solve asks for dcol's solver,
// so Ipopt's loader finds it already loaded.
//
// Ipopt passes the upper triangle by rows, 1-based, diagonal included; phase 11 analyses,
// 22 factorises (inertia in iparm[21] and iparm[22]), 33 solves, -1 releases. Error -4 reports a
// singular matrix, which makes Ipopt regularise it; -1 a NaN or an infinity, which stops it.
#include <algorithm>
#include <cstring>
#include <exception>
#include <vector>

#include "dcol/linalg/sparse_ldlt.hpp"

namespace {

struct Handle {
  dcol::linalg::SparseLdlt solver;
  std::vector<int> start, index;
  bool factorised = false;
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
      const auto status = h->solver.factorise(a);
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
    *error = kErrorInternal;
  }
}

}  // extern "C"
