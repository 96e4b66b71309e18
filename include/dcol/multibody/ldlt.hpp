// In-place L D L^T factorization of a small symmetric positive definite matrix, for any scalar
// type, without pivoting and without allocating: mass matrices are positive definite, and
// pivoting would branch on values. It avoids square roots and divides once per column, which
// keeps second-order dual evaluation cheap.
#pragma once

#include "dcol/core/types.hpp"
#include "dcol/multibody/kernels.hpp"

namespace dcol::multibody::detail {

// Factors the leading n x n block of `a`, reading only its lower triangle. Afterwards the strict
// lower triangle holds L (unit diagonal implied), the strict upper triangle holds (L D)^T, the
// diagonal holds D and inverse_diagonal[0..n) holds D^-1.
template <class T>
void ldlt_factor(MatrixX<T>& a, VectorX<T>& inverse_diagonal, Index n) {
  for (Index j = 0; j < n; ++j) {
    T& d = a(j, j);
    for (Index k = 0; k < j; ++k) sub_mul(d, a(j, k), a(k, j));
    inverse_diagonal[j] = 1.0 / d;
    for (Index i = j + 1; i < n; ++i) {
      T& u = a(j, i);
      u = a(i, j);
      for (Index k = 0; k < j; ++k) sub_mul(u, a(i, k), a(k, j));
      mul_to(a(i, j), u, inverse_diagonal[j]);
    }
  }
}

// Solves (L D L^T) x = b in place on the first n entries of b.
template <class T>
void ldlt_solve(const MatrixX<T>& a, const VectorX<T>& inverse_diagonal, Index n, VectorX<T>& b) {
  for (Index i = 1; i < n; ++i) {
    for (Index k = 0; k < i; ++k) sub_mul(b[i], a(i, k), b[k]);
  }
  for (Index i = 0; i < n; ++i) mul_to(b[i], b[i], inverse_diagonal[i]);
  for (Index i = n - 2; i >= 0; --i) {
    for (Index k = i + 1; k < n; ++k) sub_mul(b[i], a(k, i), b[k]);
  }
}

}  // namespace dcol::multibody::detail
