// Forward-mode automatic differentiation, first order: a value and N partial derivatives.
//
// N is a compile-time capacity; unused slots stay zero. Arithmetic and the usual math functions
// are overloaded so that code templated on the scalar type differentiates without change. Call
// math functions unqualified after `using std::sin;` (etc.) so argument-dependent lookup finds
// these overloads. Comparisons compare values only.
#pragma once

#include <array>
#include <cmath>
#include <limits>

#include <Eigen/Core>

namespace dcol::ad {

template <int N>
struct Dual {
  double v = 0.0;
  // 16 bytes, Eigen's allocation boundary without AVX: Eigen's dynamic matrices of duals (the
  // multibody scratch) are only that aligned, so a wider alignas would be undefined behaviour.
  alignas(16) std::array<double, N> d{};

  Dual() = default;
  Dual(double value) : v(value) {}  // NOLINT: implicit on purpose, constants mix freely
  Dual(double value, int seed) : v(value) { d[seed] = 1.0; }

  Dual& operator+=(const Dual& b) {
    v += b.v;
    for (int i = 0; i < N; ++i) d[i] += b.d[i];
    return *this;
  }
  Dual& operator-=(const Dual& b) {
    v -= b.v;
    for (int i = 0; i < N; ++i) d[i] -= b.d[i];
    return *this;
  }
  Dual& operator*=(const Dual& b) {
    for (int i = 0; i < N; ++i) d[i] = d[i] * b.v + v * b.d[i];
    v *= b.v;
    return *this;
  }
  Dual& operator/=(const Dual& b) {
    const double inv = 1.0 / b.v;
    const double q = v * inv;
    for (int i = 0; i < N; ++i) d[i] = (d[i] - q * b.d[i]) * inv;
    v = q;
    return *this;
  }
  Dual& operator+=(double b) {
    v += b;
    return *this;
  }
  Dual& operator-=(double b) {
    v -= b;
    return *this;
  }
  Dual& operator*=(double b) {
    v *= b;
    for (int i = 0; i < N; ++i) d[i] *= b;
    return *this;
  }
  Dual& operator/=(double b) { return *this *= (1.0 / b); }
};

// f(a) with f'(a) given: the chain rule.
template <int N>
inline Dual<N> chain(const Dual<N>& a, double f, double df) {
  Dual<N> r(f);
  for (int i = 0; i < N; ++i) r.d[i] = df * a.d[i];
  return r;
}

template <int N>
inline Dual<N> operator+(const Dual<N>& a) {
  return a;
}
template <int N>
inline Dual<N> operator-(const Dual<N>& a) {
  return chain(a, -a.v, -1.0);
}

template <int N>
inline Dual<N> operator+(Dual<N> a, const Dual<N>& b) {
  return a += b;
}
template <int N>
inline Dual<N> operator-(Dual<N> a, const Dual<N>& b) {
  return a -= b;
}
template <int N>
inline Dual<N> operator*(Dual<N> a, const Dual<N>& b) {
  return a *= b;
}
template <int N>
inline Dual<N> operator/(Dual<N> a, const Dual<N>& b) {
  return a /= b;
}
template <int N>
inline Dual<N> operator+(Dual<N> a, double b) {
  return a += b;
}
template <int N>
inline Dual<N> operator-(Dual<N> a, double b) {
  return a -= b;
}
template <int N>
inline Dual<N> operator*(Dual<N> a, double b) {
  return a *= b;
}
template <int N>
inline Dual<N> operator/(Dual<N> a, double b) {
  return a /= b;
}
template <int N>
inline Dual<N> operator+(double a, Dual<N> b) {
  return b += a;
}
template <int N>
inline Dual<N> operator-(double a, const Dual<N>& b) {
  return chain(b, a - b.v, -1.0);
}
template <int N>
inline Dual<N> operator*(double a, Dual<N> b) {
  return b *= a;
}
template <int N>
inline Dual<N> operator/(double a, const Dual<N>& b) {
  const double inv = 1.0 / b.v;
  return chain(b, a * inv, -a * inv * inv);
}

#define DCOL_AD_DUAL_COMPARE(op)                                \
  template <int N>                                              \
  inline bool operator op(const Dual<N>& a, const Dual<N>& b) { \
    return a.v op b.v;                                          \
  }                                                             \
  template <int N>                                              \
  inline bool operator op(const Dual<N>& a, double b) {         \
    return a.v op b;                                            \
  }                                                             \
  template <int N>                                              \
  inline bool operator op(double a, const Dual<N>& b) {         \
    return a op b.v;                                            \
  }
DCOL_AD_DUAL_COMPARE(==)
DCOL_AD_DUAL_COMPARE(!=)
DCOL_AD_DUAL_COMPARE(<)
DCOL_AD_DUAL_COMPARE(<=)
DCOL_AD_DUAL_COMPARE(>)
DCOL_AD_DUAL_COMPARE(>=)
#undef DCOL_AD_DUAL_COMPARE

template <int N>
inline double value(const Dual<N>& a) {
  return a.v;
}

template <int N>
inline Dual<N> sin(const Dual<N>& a) {
  return chain(a, std::sin(a.v), std::cos(a.v));
}
template <int N>
inline Dual<N> cos(const Dual<N>& a) {
  return chain(a, std::cos(a.v), -std::sin(a.v));
}
template <int N>
inline Dual<N> tan(const Dual<N>& a) {
  const double t = std::tan(a.v);
  return chain(a, t, 1.0 + t * t);
}
template <int N>
inline Dual<N> asin(const Dual<N>& a) {
  return chain(a, std::asin(a.v), 1.0 / std::sqrt(1.0 - a.v * a.v));
}
template <int N>
inline Dual<N> acos(const Dual<N>& a) {
  return chain(a, std::acos(a.v), -1.0 / std::sqrt(1.0 - a.v * a.v));
}
template <int N>
inline Dual<N> atan(const Dual<N>& a) {
  return chain(a, std::atan(a.v), 1.0 / (1.0 + a.v * a.v));
}
template <int N>
inline Dual<N> sinh(const Dual<N>& a) {
  return chain(a, std::sinh(a.v), std::cosh(a.v));
}
template <int N>
inline Dual<N> cosh(const Dual<N>& a) {
  return chain(a, std::cosh(a.v), std::sinh(a.v));
}
template <int N>
inline Dual<N> tanh(const Dual<N>& a) {
  const double t = std::tanh(a.v);
  return chain(a, t, 1.0 - t * t);
}
template <int N>
inline Dual<N> exp(const Dual<N>& a) {
  const double e = std::exp(a.v);
  return chain(a, e, e);
}
template <int N>
inline Dual<N> log(const Dual<N>& a) {
  return chain(a, std::log(a.v), 1.0 / a.v);
}
template <int N>
inline Dual<N> sqrt(const Dual<N>& a) {
  const double s = std::sqrt(a.v);
  return chain(a, s, 0.5 / s);
}
// The derivative of |x| at 0 is taken as 0 (a generalized gradient).
template <int N>
inline Dual<N> abs(const Dual<N>& a) {
  return chain(a, std::abs(a.v), a.v > 0 ? 1.0 : (a.v < 0 ? -1.0 : 0.0));
}
template <int N>
inline Dual<N> fabs(const Dual<N>& a) {
  return abs(a);
}
template <int N>
inline Dual<N> floor(const Dual<N>& a) {
  return Dual<N>(std::floor(a.v));
}
template <int N>
inline Dual<N> ceil(const Dual<N>& a) {
  return Dual<N>(std::ceil(a.v));
}
template <int N>
inline Dual<N> pow(const Dual<N>& a, double b) {
  if (b == 0.0) return Dual<N>(1.0);
  return chain(a, std::pow(a.v, b), b * std::pow(a.v, b - 1.0));
}
template <int N>
inline Dual<N> pow(const Dual<N>& a, const Dual<N>& b) {
  // d(a^b) = b a^(b-1) da + a^b log(a) db; the second term is dropped where db = 0 so that
  // negative bases with constant exponents keep a finite derivative.
  const double f = std::pow(a.v, b.v);
  const double da = b.v * std::pow(a.v, b.v - 1.0);
  const double db = a.v > 0 ? f * std::log(a.v) : 0.0;
  Dual<N> r(f);
  for (int i = 0; i < N; ++i) r.d[i] = da * a.d[i] + (b.d[i] != 0.0 ? db * b.d[i] : 0.0);
  return r;
}
template <int N>
inline Dual<N> pow(double a, const Dual<N>& b) {
  const double f = std::pow(a, b.v);
  return chain(b, f, a > 0 ? f * std::log(a) : 0.0);
}
template <int N>
inline Dual<N> atan2(const Dual<N>& y, const Dual<N>& x) {
  const double r2 = x.v * x.v + y.v * y.v;
  Dual<N> r(std::atan2(y.v, x.v));
  for (int i = 0; i < N; ++i) r.d[i] = (x.v * y.d[i] - y.v * x.d[i]) / r2;
  return r;
}
template <int N>
inline Dual<N> atan2(const Dual<N>& y, double x) {
  return atan2(y, Dual<N>(x));
}
template <int N>
inline Dual<N> atan2(double y, const Dual<N>& x) {
  return atan2(Dual<N>(y), x);
}
template <int N>
inline Dual<N> hypot(const Dual<N>& a, const Dual<N>& b) {
  return sqrt(a * a + b * b);
}
template <int N>
inline Dual<N> min(const Dual<N>& a, const Dual<N>& b) {
  return b < a ? b : a;
}
template <int N>
inline Dual<N> max(const Dual<N>& a, const Dual<N>& b) {
  return a < b ? b : a;
}
template <int N>
inline Dual<N> min(const Dual<N>& a, double b) {
  return b < a ? Dual<N>(b) : a;
}
template <int N>
inline Dual<N> max(const Dual<N>& a, double b) {
  return a < b ? Dual<N>(b) : a;
}
template <int N>
inline Dual<N> min(double a, const Dual<N>& b) {
  return min(b, a);
}
template <int N>
inline Dual<N> max(double a, const Dual<N>& b) {
  return max(b, a);
}
template <int N>
inline bool isfinite(const Dual<N>& a) {
  return std::isfinite(a.v);
}
template <int N>
inline bool isnan(const Dual<N>& a) {
  return std::isnan(a.v);
}
template <int N>
inline bool isinf(const Dual<N>& a) {
  return std::isinf(a.v);
}

}  // namespace dcol::ad

namespace Eigen {

template <int N>
struct NumTraits<dcol::ad::Dual<N>> : NumTraits<double> {
  using Real = dcol::ad::Dual<N>;
  using NonInteger = dcol::ad::Dual<N>;
  using Nested = dcol::ad::Dual<N>;
  using Literal = dcol::ad::Dual<N>;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 1 + N,
    AddCost = 1 + N,
    MulCost = 1 + 2 * N
  };
};

template <int N, typename BinaryOp>
struct ScalarBinaryOpTraits<dcol::ad::Dual<N>, double, BinaryOp> {
  using ReturnType = dcol::ad::Dual<N>;
};
template <int N, typename BinaryOp>
struct ScalarBinaryOpTraits<double, dcol::ad::Dual<N>, BinaryOp> {
  using ReturnType = dcol::ad::Dual<N>;
};

}  // namespace Eigen
