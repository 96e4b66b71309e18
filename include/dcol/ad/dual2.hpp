// Forward-mode automatic differentiation, second order: a value, N first partial derivatives and
// the N x N Hessian, stored as its packed lower triangle (row i, column j <= i at i(i+1)/2 + j).
//
// Used for Hessians of weighted sums of a function's outputs. The same conventions as Dual<N>:
// implicit construction from double, unqualified math calls, comparisons on values.
//
// Active prefix: `n` counts the leading directions that may be nonzero; directions n..N-1 (the
// gradient's tail and the packed Hessian from n(n+1)/2 on) are kept exactly zero, and arithmetic
// runs over the active prefix only. Seeding the inputs a computation meets first in the lowest
// directions (the engine seeds inputs in their order) makes early intermediate quantities, which
// depend on few inputs, cheap: the shuttle's mass matrix, a function of the joint angles alone,
// is carried with 5 of its 14 directions.
#pragma once

#include <array>
#include <cmath>

#include <Eigen/Core>

namespace dcol::ad {

constexpr int packed_size(int n) {
  return n * (n + 1) / 2;
}

template <int N>
struct Dual2 {
  static constexpr int kPacked = packed_size(N);
  double v = 0.0;
  int n = 0;  // active directions: [0, n)
  // 16 bytes, as Dual's (dual.hpp says why).
  alignas(16) std::array<double, N> g{};
  alignas(16) std::array<double, kPacked> h{};

  Dual2() = default;
  Dual2(double value) : v(value) {}  // NOLINT: implicit on purpose, constants mix freely
  Dual2(double value, int seed) : v(value), n(seed + 1) { g[seed] = 1.0; }

  // Marks direction `seed` as active (after setting g[seed] directly).
  void activate(int seed) { n = n > seed + 1 ? n : seed + 1; }

  Dual2& operator+=(const Dual2& b) {
    v += b.v;
    for (int i = 0; i < b.n; ++i) g[i] += b.g[i];
    const int pb = packed_size(b.n);
    for (int k = 0; k < pb; ++k) h[k] += b.h[k];
    if (b.n > n) n = b.n;
    return *this;
  }
  Dual2& operator-=(const Dual2& b) {
    v -= b.v;
    for (int i = 0; i < b.n; ++i) g[i] -= b.g[i];
    const int pb = packed_size(b.n);
    for (int k = 0; k < pb; ++k) h[k] -= b.h[k];
    if (b.n > n) n = b.n;
    return *this;
  }
  Dual2& operator*=(const Dual2& b) {
    const int m = n > b.n ? n : b.n;
    int k = 0;
    for (int i = 0; i < m; ++i) {
      const double gi = g[i], bgi = b.g[i];
      for (int j = 0; j <= i; ++j, ++k) {
        h[k] = h[k] * b.v + v * b.h[k] + gi * b.g[j] + g[j] * bgi;
      }
    }
    for (int i = 0; i < m; ++i) g[i] = g[i] * b.v + v * b.g[i];
    v *= b.v;
    n = m;
    return *this;
  }
  Dual2& operator/=(const Dual2& b);
  Dual2& operator+=(double b) {
    v += b;
    return *this;
  }
  Dual2& operator-=(double b) {
    v -= b;
    return *this;
  }
  Dual2& operator*=(double b) {
    v *= b;
    for (int i = 0; i < n; ++i) g[i] *= b;
    const int p = packed_size(n);
    for (int k = 0; k < p; ++k) h[k] *= b;
    return *this;
  }
  Dual2& operator/=(double b) { return *this *= (1.0 / b); }
};

// f(a) with f'(a) and f''(a) given: the second-order chain rule.
template <int N>
inline Dual2<N> chain(const Dual2<N>& a, double f, double df, double ddf) {
  Dual2<N> r(f);
  r.n = a.n;
  for (int i = 0; i < a.n; ++i) r.g[i] = df * a.g[i];
  int k = 0;
  for (int i = 0; i < a.n; ++i) {
    const double gi = ddf * a.g[i];
    for (int j = 0; j <= i; ++j, ++k) r.h[k] = df * a.h[k] + gi * a.g[j];
  }
  return r;
}

template <int N>
inline Dual2<N>& Dual2<N>::operator/=(const Dual2<N>& b) {
  const double inv = 1.0 / b.v;
  return *this *= chain(b, inv, -inv * inv, 2.0 * inv * inv * inv);
}

template <int N>
inline Dual2<N> operator+(const Dual2<N>& a) {
  return a;
}
template <int N>
inline Dual2<N> operator-(Dual2<N> a) {
  return a *= -1.0;
}
template <int N>
inline Dual2<N> operator+(Dual2<N> a, const Dual2<N>& b) {
  return a += b;
}
template <int N>
inline Dual2<N> operator-(Dual2<N> a, const Dual2<N>& b) {
  return a -= b;
}
template <int N>
inline Dual2<N> operator*(Dual2<N> a, const Dual2<N>& b) {
  return a *= b;
}
template <int N>
inline Dual2<N> operator/(Dual2<N> a, const Dual2<N>& b) {
  return a /= b;
}
template <int N>
inline Dual2<N> operator+(Dual2<N> a, double b) {
  return a += b;
}
template <int N>
inline Dual2<N> operator-(Dual2<N> a, double b) {
  return a -= b;
}
template <int N>
inline Dual2<N> operator*(Dual2<N> a, double b) {
  return a *= b;
}
template <int N>
inline Dual2<N> operator/(Dual2<N> a, double b) {
  return a /= b;
}
template <int N>
inline Dual2<N> operator+(double a, Dual2<N> b) {
  return b += a;
}
template <int N>
inline Dual2<N> operator-(double a, Dual2<N> b) {
  b *= -1.0;
  return b += a;
}
template <int N>
inline Dual2<N> operator*(double a, Dual2<N> b) {
  return b *= a;
}
template <int N>
inline Dual2<N> operator/(double a, const Dual2<N>& b) {
  const double inv = 1.0 / b.v;
  return chain(b, a * inv, -a * inv * inv, 2.0 * a * inv * inv * inv);
}

#define DCOL_AD_DUAL2_COMPARE(op)                                 \
  template <int N>                                                \
  inline bool operator op(const Dual2<N>& a, const Dual2<N>& b) { \
    return a.v op b.v;                                            \
  }                                                               \
  template <int N>                                                \
  inline bool operator op(const Dual2<N>& a, double b) {          \
    return a.v op b;                                              \
  }                                                               \
  template <int N>                                                \
  inline bool operator op(double a, const Dual2<N>& b) {          \
    return a op b.v;                                              \
  }
DCOL_AD_DUAL2_COMPARE(==)
DCOL_AD_DUAL2_COMPARE(!=)
DCOL_AD_DUAL2_COMPARE(<)
DCOL_AD_DUAL2_COMPARE(<=)
DCOL_AD_DUAL2_COMPARE(>)
DCOL_AD_DUAL2_COMPARE(>=)
#undef DCOL_AD_DUAL2_COMPARE

template <int N>
inline double value(const Dual2<N>& a) {
  return a.v;
}

template <int N>
inline Dual2<N> sin(const Dual2<N>& a) {
  const double s = std::sin(a.v);
  return chain(a, s, std::cos(a.v), -s);
}
template <int N>
inline Dual2<N> cos(const Dual2<N>& a) {
  const double c = std::cos(a.v);
  return chain(a, c, -std::sin(a.v), -c);
}
template <int N>
inline Dual2<N> tan(const Dual2<N>& a) {
  const double t = std::tan(a.v);
  const double d = 1.0 + t * t;
  return chain(a, t, d, 2.0 * t * d);
}
template <int N>
inline Dual2<N> asin(const Dual2<N>& a) {
  const double s = 1.0 - a.v * a.v;
  const double d = 1.0 / std::sqrt(s);
  return chain(a, std::asin(a.v), d, a.v * d / s);
}
template <int N>
inline Dual2<N> acos(const Dual2<N>& a) {
  const double s = 1.0 - a.v * a.v;
  const double d = 1.0 / std::sqrt(s);
  return chain(a, std::acos(a.v), -d, -a.v * d / s);
}
template <int N>
inline Dual2<N> atan(const Dual2<N>& a) {
  const double d = 1.0 / (1.0 + a.v * a.v);
  return chain(a, std::atan(a.v), d, -2.0 * a.v * d * d);
}
template <int N>
inline Dual2<N> sinh(const Dual2<N>& a) {
  const double s = std::sinh(a.v);
  return chain(a, s, std::cosh(a.v), s);
}
template <int N>
inline Dual2<N> cosh(const Dual2<N>& a) {
  const double c = std::cosh(a.v);
  return chain(a, c, std::sinh(a.v), c);
}
template <int N>
inline Dual2<N> tanh(const Dual2<N>& a) {
  const double t = std::tanh(a.v);
  const double d = 1.0 - t * t;
  return chain(a, t, d, -2.0 * t * d);
}
template <int N>
inline Dual2<N> exp(const Dual2<N>& a) {
  const double e = std::exp(a.v);
  return chain(a, e, e, e);
}
template <int N>
inline Dual2<N> log(const Dual2<N>& a) {
  const double inv = 1.0 / a.v;
  return chain(a, std::log(a.v), inv, -inv * inv);
}
template <int N>
inline Dual2<N> sqrt(const Dual2<N>& a) {
  const double s = std::sqrt(a.v);
  return chain(a, s, 0.5 / s, -0.25 / (s * a.v));
}
template <int N>
inline Dual2<N> abs(const Dual2<N>& a) {
  const double sign = a.v > 0 ? 1.0 : (a.v < 0 ? -1.0 : 0.0);
  return chain(a, std::abs(a.v), sign, 0.0);
}
template <int N>
inline Dual2<N> fabs(const Dual2<N>& a) {
  return abs(a);
}
template <int N>
inline Dual2<N> floor(const Dual2<N>& a) {
  return Dual2<N>(std::floor(a.v));
}
template <int N>
inline Dual2<N> ceil(const Dual2<N>& a) {
  return Dual2<N>(std::ceil(a.v));
}
template <int N>
inline Dual2<N> pow(const Dual2<N>& a, double b) {
  if (b == 0.0) return Dual2<N>(1.0);
  if (b == 1.0) return a;
  if (b == 2.0) return a * a;
  return chain(a, std::pow(a.v, b), b * std::pow(a.v, b - 1.0),
               b * (b - 1.0) * std::pow(a.v, b - 2.0));
}
template <int N>
inline Dual2<N> pow(const Dual2<N>& a, const Dual2<N>& b) {
  bool constant_exponent = true;
  for (int i = 0; i < b.n; ++i) constant_exponent = constant_exponent && b.g[i] == 0.0;
  if (constant_exponent) return pow(a, b.v);
  return exp(b * log(a));
}
template <int N>
inline Dual2<N> pow(double a, const Dual2<N>& b) {
  const double f = std::pow(a, b.v);
  const double la = a > 0 ? std::log(a) : 0.0;
  return chain(b, f, f * la, f * la * la);
}
template <int N>
inline Dual2<N> atan2(const Dual2<N>& y, const Dual2<N>& x) {
  // atan2 = atan(y/x) up to a constant; its derivatives in (x, y) are those of the
  // angle function, so compose from them to stay exact for x <= 0.
  const double r2 = x.v * x.v + y.v * y.v;
  const double ax = -y.v / r2, ay = x.v / r2;  // d/dx, d/dy
  const double axx = 2.0 * x.v * y.v / (r2 * r2);
  const double ayy = -axx;
  const double axy = (y.v * y.v - x.v * x.v) / (r2 * r2);
  Dual2<N> r(std::atan2(y.v, x.v));
  r.n = x.n > y.n ? x.n : y.n;
  for (int i = 0; i < r.n; ++i) r.g[i] = ax * x.g[i] + ay * y.g[i];
  int k = 0;
  for (int i = 0; i < r.n; ++i) {
    for (int j = 0; j <= i; ++j, ++k) {
      r.h[k] = ax * x.h[k] + ay * y.h[k] + axx * x.g[i] * x.g[j] + ayy * y.g[i] * y.g[j] +
               axy * (x.g[i] * y.g[j] + y.g[i] * x.g[j]);
    }
  }
  return r;
}
template <int N>
inline Dual2<N> atan2(const Dual2<N>& y, double x) {
  return atan2(y, Dual2<N>(x));
}
template <int N>
inline Dual2<N> atan2(double y, const Dual2<N>& x) {
  return atan2(Dual2<N>(y), x);
}
template <int N>
inline Dual2<N> hypot(const Dual2<N>& a, const Dual2<N>& b) {
  return sqrt(a * a + b * b);
}
template <int N>
inline Dual2<N> min(const Dual2<N>& a, const Dual2<N>& b) {
  return b < a ? b : a;
}
template <int N>
inline Dual2<N> max(const Dual2<N>& a, const Dual2<N>& b) {
  return a < b ? b : a;
}
template <int N>
inline Dual2<N> min(const Dual2<N>& a, double b) {
  return b < a ? Dual2<N>(b) : a;
}
template <int N>
inline Dual2<N> max(const Dual2<N>& a, double b) {
  return a < b ? Dual2<N>(b) : a;
}
template <int N>
inline Dual2<N> min(double a, const Dual2<N>& b) {
  return min(b, a);
}
template <int N>
inline Dual2<N> max(double a, const Dual2<N>& b) {
  return max(b, a);
}
template <int N>
inline bool isfinite(const Dual2<N>& a) {
  return std::isfinite(a.v);
}
template <int N>
inline bool isnan(const Dual2<N>& a) {
  return std::isnan(a.v);
}
template <int N>
inline bool isinf(const Dual2<N>& a) {
  return std::isinf(a.v);
}

}  // namespace dcol::ad

namespace Eigen {

template <int N>
struct NumTraits<dcol::ad::Dual2<N>> : NumTraits<double> {
  using Real = dcol::ad::Dual2<N>;
  using NonInteger = dcol::ad::Dual2<N>;
  using Nested = dcol::ad::Dual2<N>;
  using Literal = dcol::ad::Dual2<N>;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 1 + N + N * (N + 1) / 2,
    AddCost = 1 + N + N * (N + 1) / 2,
    MulCost = 1 + 2 * N + 2 * N * (N + 1)
  };
};

template <int N, typename BinaryOp>
struct ScalarBinaryOpTraits<dcol::ad::Dual2<N>, double, BinaryOp> {
  using ReturnType = dcol::ad::Dual2<N>;
};
template <int N, typename BinaryOp>
struct ScalarBinaryOpTraits<double, dcol::ad::Dual2<N>, BinaryOp> {
  using ReturnType = dcol::ad::Dual2<N>;
};

}  // namespace Eigen
