// Structural sparsity by tracing: a scalar that carries a nominal value and the set of inputs it
// depends on, and records which pairs of inputs meet in a nonlinear operation.
//
// Running a function once on Tracer inputs gives its Jacobian pattern (each output's dependency
// set) and the pattern of the Hessian of any weighted sum of its outputs (the recorded pairs).
// Piecewise-linear operations (abs, min, max) add dependencies but no Hessian pairs. The nominal
// value only decides branches taken in user code; patterns from several nominal points are
// united by the caller.
#pragma once

#include <bitset>
#include <cmath>
#include <vector>

#include <Eigen/Core>

namespace dcol::ad {

constexpr int kTracerMaxInputs = 256;
using Dependencies = std::bitset<kTracerMaxInputs>;

// Collects Hessian pairs while a trace runs; one active recorder per thread.
class HessianRecorder {
 public:
  explicit HessianRecorder(int num_inputs) : rows_(num_inputs), uses_(num_inputs, 0) {
    previous_ = active_;
    active_ = this;
  }
  ~HessianRecorder() { active_ = previous_; }
  HessianRecorder(const HessianRecorder&) = delete;
  HessianRecorder& operator=(const HessianRecorder&) = delete;

  // Symmetric: rows()[i][j] == rows()[j][i].
  const std::vector<Dependencies>& rows() const { return rows_; }
  // Per input, the number of nonlinear operations it took part in (directly or through an
  // intermediate value).
  const std::vector<long>& uses() const { return uses_; }

  static void record(const Dependencies& a, const Dependencies& b) {
    if (active_ == nullptr || a.none() || b.none()) return;
    auto& rows = active_->rows_;
    const int n = static_cast<int>(rows.size());
    for (int i = 0; i < n; ++i) {
      if (a[i]) rows[i] |= b;
      if (b[i]) rows[i] |= a;
      if (a[i] || b[i]) ++active_->uses_[i];
    }
  }

 private:
  std::vector<Dependencies> rows_;
  std::vector<long> uses_;
  HessianRecorder* previous_ = nullptr;
  static inline thread_local HessianRecorder* active_ = nullptr;
};

struct Tracer {
  double v = 0.0;
  Dependencies deps;

  Tracer() = default;
  Tracer(double value) : v(value) {}  // NOLINT: implicit on purpose, constants mix freely
  Tracer(double value, int input) : v(value) { deps.set(input); }

  Tracer& operator+=(const Tracer& b) {
    v += b.v;
    deps |= b.deps;
    return *this;
  }
  Tracer& operator-=(const Tracer& b) {
    v -= b.v;
    deps |= b.deps;
    return *this;
  }
  Tracer& operator*=(const Tracer& b) {
    HessianRecorder::record(deps, b.deps);
    v *= b.v;
    deps |= b.deps;
    return *this;
  }
  Tracer& operator/=(const Tracer& b) {
    HessianRecorder::record(deps, b.deps);
    HessianRecorder::record(b.deps, b.deps);
    v /= b.v;
    deps |= b.deps;
    return *this;
  }
  Tracer& operator+=(double b) {
    v += b;
    return *this;
  }
  Tracer& operator-=(double b) {
    v -= b;
    return *this;
  }
  Tracer& operator*=(double b) {
    v *= b;
    return *this;
  }
  Tracer& operator/=(double b) {
    v /= b;
    return *this;
  }
};

// A nonlinear function of one argument.
inline Tracer nonlinear(const Tracer& a, double f) {
  HessianRecorder::record(a.deps, a.deps);
  Tracer r(f);
  r.deps = a.deps;
  return r;
}
// A nonlinear function of two arguments.
inline Tracer nonlinear(const Tracer& a, const Tracer& b, double f) {
  const Dependencies all = a.deps | b.deps;
  HessianRecorder::record(all, all);
  Tracer r(f);
  r.deps = all;
  return r;
}
// A piecewise-linear function: dependencies, no Hessian pairs.
inline Tracer piecewise_linear(const Tracer& a, const Tracer& b, double f) {
  Tracer r(f);
  r.deps = a.deps | b.deps;
  return r;
}

inline Tracer operator+(const Tracer& a) {
  return a;
}
inline Tracer operator-(Tracer a) {
  a.v = -a.v;
  return a;
}
inline Tracer operator+(Tracer a, const Tracer& b) {
  return a += b;
}
inline Tracer operator-(Tracer a, const Tracer& b) {
  return a -= b;
}
inline Tracer operator*(Tracer a, const Tracer& b) {
  return a *= b;
}
inline Tracer operator/(Tracer a, const Tracer& b) {
  return a /= b;
}
inline Tracer operator+(Tracer a, double b) {
  return a += b;
}
inline Tracer operator-(Tracer a, double b) {
  return a -= b;
}
inline Tracer operator*(Tracer a, double b) {
  return a *= b;
}
inline Tracer operator/(Tracer a, double b) {
  return a /= b;
}
inline Tracer operator+(double a, Tracer b) {
  return b += a;
}
inline Tracer operator-(double a, Tracer b) {
  b.v = a - b.v;
  return b;
}
inline Tracer operator*(double a, Tracer b) {
  return b *= a;
}
inline Tracer operator/(double a, const Tracer& b) {
  return nonlinear(b, a / b.v);
}

#define DCOL_AD_TRACER_COMPARE(op)                            \
  inline bool operator op(const Tracer& a, const Tracer& b) { \
    return a.v op b.v;                                        \
  }                                                           \
  inline bool operator op(const Tracer& a, double b) {        \
    return a.v op b;                                          \
  }                                                           \
  inline bool operator op(double a, const Tracer& b) {        \
    return a op b.v;                                          \
  }
DCOL_AD_TRACER_COMPARE(==)
DCOL_AD_TRACER_COMPARE(!=)
DCOL_AD_TRACER_COMPARE(<)
DCOL_AD_TRACER_COMPARE(<=)
DCOL_AD_TRACER_COMPARE(>)
DCOL_AD_TRACER_COMPARE(>=)
#undef DCOL_AD_TRACER_COMPARE

inline double value(const Tracer& a) {
  return a.v;
}

inline Tracer sin(const Tracer& a) {
  return nonlinear(a, std::sin(a.v));
}
inline Tracer cos(const Tracer& a) {
  return nonlinear(a, std::cos(a.v));
}
inline Tracer tan(const Tracer& a) {
  return nonlinear(a, std::tan(a.v));
}
inline Tracer asin(const Tracer& a) {
  return nonlinear(a, std::asin(a.v));
}
inline Tracer acos(const Tracer& a) {
  return nonlinear(a, std::acos(a.v));
}
inline Tracer atan(const Tracer& a) {
  return nonlinear(a, std::atan(a.v));
}
inline Tracer sinh(const Tracer& a) {
  return nonlinear(a, std::sinh(a.v));
}
inline Tracer cosh(const Tracer& a) {
  return nonlinear(a, std::cosh(a.v));
}
inline Tracer tanh(const Tracer& a) {
  return nonlinear(a, std::tanh(a.v));
}
inline Tracer exp(const Tracer& a) {
  return nonlinear(a, std::exp(a.v));
}
inline Tracer log(const Tracer& a) {
  return nonlinear(a, std::log(a.v));
}
inline Tracer sqrt(const Tracer& a) {
  return nonlinear(a, std::sqrt(a.v));
}
inline Tracer abs(const Tracer& a) {
  return piecewise_linear(a, Tracer(), std::abs(a.v));
}
inline Tracer fabs(const Tracer& a) {
  return abs(a);
}
inline Tracer floor(const Tracer& a) {
  return Tracer(std::floor(a.v));
}
inline Tracer ceil(const Tracer& a) {
  return Tracer(std::ceil(a.v));
}
inline Tracer pow(const Tracer& a, double b) {
  if (b == 0.0) return Tracer(1.0);
  if (b == 1.0) return a;
  return nonlinear(a, std::pow(a.v, b));
}
inline Tracer pow(const Tracer& a, const Tracer& b) {
  return nonlinear(a, b, std::pow(a.v, b.v));
}
inline Tracer pow(double a, const Tracer& b) {
  return nonlinear(b, std::pow(a, b.v));
}
inline Tracer atan2(const Tracer& y, const Tracer& x) {
  return nonlinear(y, x, std::atan2(y.v, x.v));
}
inline Tracer atan2(const Tracer& y, double x) {
  return atan2(y, Tracer(x));
}
inline Tracer atan2(double y, const Tracer& x) {
  return atan2(Tracer(y), x);
}
inline Tracer hypot(const Tracer& a, const Tracer& b) {
  return nonlinear(a, b, std::hypot(a.v, b.v));
}
// min and max depend on both arguments structurally, whichever branch the nominal value takes.
inline Tracer min(const Tracer& a, const Tracer& b) {
  return piecewise_linear(a, b, std::min(a.v, b.v));
}
inline Tracer max(const Tracer& a, const Tracer& b) {
  return piecewise_linear(a, b, std::max(a.v, b.v));
}
inline Tracer min(const Tracer& a, double b) {
  return min(a, Tracer(b));
}
inline Tracer max(const Tracer& a, double b) {
  return max(a, Tracer(b));
}
inline Tracer min(double a, const Tracer& b) {
  return min(Tracer(a), b);
}
inline Tracer max(double a, const Tracer& b) {
  return max(Tracer(a), b);
}
inline bool isfinite(const Tracer& a) {
  return std::isfinite(a.v);
}
inline bool isnan(const Tracer& a) {
  return std::isnan(a.v);
}
inline bool isinf(const Tracer& a) {
  return std::isinf(a.v);
}

}  // namespace dcol::ad

namespace Eigen {

template <>
struct NumTraits<dcol::ad::Tracer> : NumTraits<double> {
  using Real = dcol::ad::Tracer;
  using NonInteger = dcol::ad::Tracer;
  using Nested = dcol::ad::Tracer;
  using Literal = dcol::ad::Tracer;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 8,
    AddCost = 8,
    MulCost = 8
  };
};

template <typename BinaryOp>
struct ScalarBinaryOpTraits<dcol::ad::Tracer, double, BinaryOp> {
  using ReturnType = dcol::ad::Tracer;
};
template <typename BinaryOp>
struct ScalarBinaryOpTraits<double, dcol::ad::Tracer, BinaryOp> {
  using ReturnType = dcol::ad::Tracer;
};

}  // namespace Eigen
