// In-place kernels for the multibody hot paths: scalar r = a b, r += a b, r -= a b, r += s a,
// and the 3-vector products built from them.
//
// A second-order dual scalar Dual2<16> is 1.2 kB; an expression such as r = a * x - b * y makes
// four such temporaries, and copying them costs more than the arithmetic. These kernels update r
// in place. The generic versions use the scalar's own operators (double, Tracer, any type); the
// overloads for ad::Dual and ad::Dual2 work on the coefficients directly. A scalar result may be
// the same object as an operand; a vector result may not (except where said).
// Products with the model's constants (double) skip its exact zeros: which entries of a body's
// placement or inertia vanish is a property of the model, not of the scalar values.
#pragma once

#include <Eigen/Core>

#include "dcol/ad/dual.hpp"
#include "dcol/ad/dual2.hpp"

namespace dcol::multibody::detail {

template <class T>
inline void mul_to(T& r, const T& a, const T& b) {
  r = a * b;
}
template <class T>
inline void add_mul(T& r, const T& a, const T& b) {
  r += a * b;
}
template <class T>
inline void sub_mul(T& r, const T& a, const T& b) {
  r -= a * b;
}
template <class T>
inline void scale_to(T& r, double s, const T& a) {
  r = s * a;
}
template <class T>
inline void add_scaled(T& r, double s, const T& a) {
  r += s * a;
}

inline void mul_to(double& r, double a, double b) {
  r = a * b;
}
inline void add_mul(double& r, double a, double b) {
  r += a * b;
}
inline void sub_mul(double& r, double a, double b) {
  r -= a * b;
}
inline void scale_to(double& r, double s, double a) {
  r = s * a;
}
inline void add_scaled(double& r, double s, double a) {
  r += s * a;
}

// r <- (r +) sign a b for first-order duals; the derivative is written before the value so that
// r may be the same object as a or b.
template <bool kAccumulate, int kSign, int N>
inline void dual_product(ad::Dual<N>& r, const ad::Dual<N>& a, const ad::Dual<N>& b) {
  const double av = kSign * a.v, bv = kSign * b.v;
  for (int i = 0; i < N; ++i) {
    const double d = av * b.d[i] + bv * a.d[i];
    r.d[i] = kAccumulate ? r.d[i] + d : d;
  }
  r.v = kAccumulate ? r.v + av * b.v : av * b.v;
}
template <int N>
inline void mul_to(ad::Dual<N>& r, const ad::Dual<N>& a, const ad::Dual<N>& b) {
  dual_product<false, 1>(r, a, b);
}
template <int N>
inline void add_mul(ad::Dual<N>& r, const ad::Dual<N>& a, const ad::Dual<N>& b) {
  dual_product<true, 1>(r, a, b);
}
template <int N>
inline void sub_mul(ad::Dual<N>& r, const ad::Dual<N>& a, const ad::Dual<N>& b) {
  dual_product<true, -1>(r, a, b);
}
template <int N>
inline void scale_to(ad::Dual<N>& r, double s, const ad::Dual<N>& a) {
  for (int i = 0; i < N; ++i) r.d[i] = s * a.d[i];
  r.v = s * a.v;
}
template <int N>
inline void add_scaled(ad::Dual<N>& r, double s, const ad::Dual<N>& a) {
  for (int i = 0; i < N; ++i) r.d[i] += s * a.d[i];
  r.v += s * a.v;
}

// The same for second-order duals: Hessian first, then gradient, then value. The Hessian update
// h += sign (a.v b.h + b.v a.h + a.g b.g^T + b.g a.g^T) runs row by row of the packed lower
// triangle over the operands' active directions (ad/dual2.hpp); a result with fewer active
// directions than r had clears r's tail, so that inactive directions stay zero.
template <int N>
inline void clear_tail(ad::Dual2<N>& r, int m) {
  if (r.n <= m) return;
  for (int i = m; i < r.n; ++i) r.g[i] = 0.0;
  const int from = ad::packed_size(m), to = ad::packed_size(r.n);
  for (int k = from; k < to; ++k) r.h[k] = 0.0;
}

template <bool kAccumulate, int kSign, int N>
inline void dual2_product(ad::Dual2<N>& r, const ad::Dual2<N>& a, const ad::Dual2<N>& b) {
  const double av = kSign * a.v, bv = kSign * b.v;
  const int ab = a.n > b.n ? a.n : b.n;
  const int m = kAccumulate && r.n > ab ? r.n : ab;
  double* h = r.h.data();
  const double* ah = a.h.data();
  const double* bh = b.h.data();
  // Rows beyond ab receive nothing from the product (a and b vanish there).
  int base = 0;
  for (int i = 0; i < ab; ++i) {
    const double ai = kSign * a.g[i], bi = kSign * b.g[i];
    for (int j = 0; j <= i; ++j) {
      const double d = av * bh[base + j] + bv * ah[base + j] + ai * b.g[j] + bi * a.g[j];
      h[base + j] = kAccumulate ? h[base + j] + d : d;
    }
    base += i + 1;
  }
  for (int i = 0; i < ab; ++i) {
    const double d = av * b.g[i] + bv * a.g[i];
    r.g[i] = kAccumulate ? r.g[i] + d : d;
  }
  r.v = kAccumulate ? r.v + av * b.v : av * b.v;
  if (!kAccumulate) clear_tail(r, m);
  r.n = m;
}
template <int N>
inline void mul_to(ad::Dual2<N>& r, const ad::Dual2<N>& a, const ad::Dual2<N>& b) {
  dual2_product<false, 1>(r, a, b);
}
template <int N>
inline void add_mul(ad::Dual2<N>& r, const ad::Dual2<N>& a, const ad::Dual2<N>& b) {
  dual2_product<true, 1>(r, a, b);
}
template <int N>
inline void sub_mul(ad::Dual2<N>& r, const ad::Dual2<N>& a, const ad::Dual2<N>& b) {
  dual2_product<true, -1>(r, a, b);
}
template <int N>
inline void scale_to(ad::Dual2<N>& r, double s, const ad::Dual2<N>& a) {
  const int m = a.n, p = ad::packed_size(m);
  for (int k = 0; k < p; ++k) r.h[k] = s * a.h[k];
  for (int i = 0; i < m; ++i) r.g[i] = s * a.g[i];
  r.v = s * a.v;
  clear_tail(r, m);
  r.n = m;
}
template <int N>
inline void add_scaled(ad::Dual2<N>& r, double s, const ad::Dual2<N>& a) {
  const int p = ad::packed_size(a.n);
  for (int k = 0; k < p; ++k) r.h[k] += s * a.h[k];
  for (int i = 0; i < a.n; ++i) r.g[i] += s * a.g[i];
  r.v += s * a.v;
  if (a.n > r.n) r.n = a.n;
}

template <class T>
using Vec3 = Eigen::Matrix<T, 3, 1>;

// out = a x b.
template <class T>
void cross_to(const Vec3<T>& a, const Vec3<T>& b, Vec3<T>& out) {
  for (int k = 0; k < 3; ++k) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    mul_to(out[k], a[i], b[j]);
    sub_mul(out[k], a[j], b[i]);
  }
}
// out += a x b.
template <class T>
void add_cross(const Vec3<T>& a, const Vec3<T>& b, Vec3<T>& out) {
  for (int k = 0; k < 3; ++k) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    add_mul(out[k], a[i], b[j]);
    sub_mul(out[k], a[j], b[i]);
  }
}
// out = a . b.
template <class T>
void dot_to(const Vec3<T>& a, const Vec3<T>& b, T& out) {
  mul_to(out, a[0], b[0]);
  add_mul(out, a[1], b[1]);
  add_mul(out, a[2], b[2]);
}

// out (+)= sign p x v for a constant p; with no nonzero term and no accumulation, out = 0.
template <bool kAccumulate, class T>
void cross_const_impl(const Eigen::Vector3d& p, const Vec3<T>& v, double sign, Vec3<T>& out) {
  for (int k = 0; k < 3; ++k) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    bool written = kAccumulate;
    if (p[i] != 0.0) {
      if (written) {
        add_scaled(out[k], sign * p[i], v[j]);
      } else {
        scale_to(out[k], sign * p[i], v[j]);
      }
      written = true;
    }
    if (p[j] != 0.0) {
      if (written) {
        add_scaled(out[k], -sign * p[j], v[i]);
      } else {
        scale_to(out[k], -sign * p[j], v[i]);
      }
      written = true;
    }
    if (!written) out[k] = T(0.0);
  }
}
template <class T>
void cross_const(const Eigen::Vector3d& p, const Vec3<T>& v, Vec3<T>& out) {
  cross_const_impl<false>(p, v, 1.0, out);
}
template <class T>
void add_cross_const(const Eigen::Vector3d& p, const Vec3<T>& v, Vec3<T>& out) {
  cross_const_impl<true>(p, v, 1.0, out);
}
template <class T>
void sub_cross_const(const Eigen::Vector3d& p, const Vec3<T>& v, Vec3<T>& out) {
  cross_const_impl<true>(p, v, -1.0, out);
}

// out (+)= m v for a constant matrix m.
template <bool kAccumulate, class T>
void mul_const_impl(const Eigen::Matrix3d& m, const Vec3<T>& v, Vec3<T>& out) {
  for (int i = 0; i < 3; ++i) {
    bool written = kAccumulate;
    for (int j = 0; j < 3; ++j) {
      if (m(i, j) == 0.0) continue;
      if (written) {
        add_scaled(out[i], m(i, j), v[j]);
      } else {
        scale_to(out[i], m(i, j), v[j]);
      }
      written = true;
    }
    if (!written) out[i] = T(0.0);
  }
}
template <class T>
void mul_const(const Eigen::Matrix3d& m, const Vec3<T>& v, Vec3<T>& out) {
  mul_const_impl<false>(m, v, out);
}
template <class T>
void add_mul_const(const Eigen::Matrix3d& m, const Vec3<T>& v, Vec3<T>& out) {
  mul_const_impl<true>(m, v, out);
}

// out = p . v for a constant p.
template <class T>
void dot_const(const Eigen::Vector3d& p, const Vec3<T>& v, T& out) {
  bool written = false;
  for (int k = 0; k < 3; ++k) {
    if (p[k] == 0.0) continue;
    if (written) {
      add_scaled(out, p[k], v[k]);
    } else {
      scale_to(out, p[k], v[k]);
    }
    written = true;
  }
  if (!written) out = T(0.0);
}

}  // namespace dcol::multibody::detail
