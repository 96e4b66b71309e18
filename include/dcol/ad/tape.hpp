// A recorded straight-line program of a function's scalar operations, and the scalar that records
// it.
//
// Running a function templated on the scalar type once on TapeVar inputs writes every operation
// that depends on an input to the active Tape; operations on constants are folded on the spot and
// the trivial ones (x + 0, x * 1, x * 0) never reach it. Comparisons on recorded values become
// guards: the tape is valid wherever every guard has the outcome it had while recording, and the
// evaluator (tape_program.hpp) checks them at each point. Code that takes the plain double out of
// a recorded value with value() can branch invisibly, so it marks the tape opaque (unusable).
#pragma once

#include <cmath>
#include <cstdint>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

namespace dcol::ad {

enum class TapeOp : std::uint8_t {
  kInput,
  kAdd,
  kSub,
  kNeg,
  kMul,
  kDiv,
  kAddConst,    // a + c
  kMulConst,    // a * c
  kConstMinus,  // c - a
  kConstDiv,    // c / a
  kSin,
  kCos,
  kTan,
  kAsin,
  kAcos,
  kAtan,
  kSinh,
  kCosh,
  kTanh,
  kExp,
  kLog,
  kSqrt,
  kAbs,
  kFloor,
  kCeil,
  kPowConst,  // a ^ c
  kConstPow,  // c ^ a
  kPow,       // a ^ b
  kAtan2,     // atan2(a, b); a constant operand (-1) is c
};

// An operand of a guard: a node, or a constant when node < 0.
struct TapeOperand {
  int node = -1;
  double constant = 0.0;
};

enum class GuardTest : std::uint8_t { kLess, kLessEqual, kEqual, kFinite, kNan, kInf };

// The comparison `test(left, right)` had `outcome` when the tape was recorded.
struct TapeGuard {
  GuardTest test;
  TapeOperand left, right;
  bool outcome;
};

struct TapeNode {
  TapeOp op;
  int a = -1;
  int b = -1;
  double c = 0.0;
};

struct Tape {
  std::vector<TapeNode> nodes;
  std::vector<TapeGuard> guards;
  bool opaque = false;  // value() was taken from a recorded value
};

// Makes `tape` the one recorded to on this thread while it lives.
class TapeRecorder {
 public:
  explicit TapeRecorder(Tape& tape) : previous_(active_) { active_ = &tape; }
  ~TapeRecorder() { active_ = previous_; }
  TapeRecorder(const TapeRecorder&) = delete;
  TapeRecorder& operator=(const TapeRecorder&) = delete;

  static Tape* active() { return active_; }

 private:
  Tape* previous_;
  static inline thread_local Tape* active_ = nullptr;
};

struct TapeVar {
  double v = 0.0;
  int id = -1;  // node on the active tape; -1: a constant

  TapeVar() = default;
  TapeVar(double value) : v(value) {}  // NOLINT: implicit on purpose, constants mix freely
  TapeVar(double value, int node) : v(value), id(node) {}

  bool constant() const { return id < 0; }
  bool is(double c) const { return id < 0 && v == c; }

  TapeVar& operator+=(const TapeVar& b);
  TapeVar& operator-=(const TapeVar& b);
  TapeVar& operator*=(const TapeVar& b);
  TapeVar& operator/=(const TapeVar& b);
};

namespace detail {

inline TapeVar record(TapeOp op, double value, int a, int b = -1, double c = 0.0) {
  Tape* tape = TapeRecorder::active();
  if (tape == nullptr) return TapeVar(value);
  tape->nodes.push_back({op, a, b, c});
  return TapeVar(value, static_cast<int>(tape->nodes.size()) - 1);
}

inline TapeVar unary(TapeOp op, const TapeVar& a, double value) {
  if (a.constant()) return TapeVar(value);
  return record(op, value, a.id);
}

inline TapeOperand operand(const TapeVar& a) {
  return {a.id, a.v};
}

inline bool guard(GuardTest test, const TapeVar& left, const TapeVar& right, bool outcome) {
  Tape* tape = TapeRecorder::active();
  if (tape != nullptr && (!left.constant() || !right.constant())) {
    tape->guards.push_back({test, operand(left), operand(right), outcome});
  }
  return outcome;
}

}  // namespace detail

inline TapeVar operator+(const TapeVar& a) {
  return a;
}
inline TapeVar operator-(const TapeVar& a) {
  return detail::unary(TapeOp::kNeg, a, -a.v);
}

inline TapeVar operator+(const TapeVar& a, const TapeVar& b) {
  if (b.is(0.0)) return a;
  if (a.is(0.0)) return b;
  if (a.constant() && b.constant()) return TapeVar(a.v + b.v);
  if (b.constant()) return detail::record(TapeOp::kAddConst, a.v + b.v, a.id, -1, b.v);
  if (a.constant()) return detail::record(TapeOp::kAddConst, a.v + b.v, b.id, -1, a.v);
  return detail::record(TapeOp::kAdd, a.v + b.v, a.id, b.id);
}
inline TapeVar operator-(const TapeVar& a, const TapeVar& b) {
  if (b.is(0.0)) return a;
  if (a.is(0.0)) return -b;
  if (a.constant() && b.constant()) return TapeVar(a.v - b.v);
  if (b.constant()) return detail::record(TapeOp::kAddConst, a.v - b.v, a.id, -1, -b.v);
  if (a.constant()) return detail::record(TapeOp::kConstMinus, a.v - b.v, b.id, -1, a.v);
  return detail::record(TapeOp::kSub, a.v - b.v, a.id, b.id);
}
inline TapeVar operator*(const TapeVar& a, const TapeVar& b) {
  // A constant zero factor is a structural zero: the product is zero for every finite input.
  if (a.is(0.0) || b.is(0.0)) return TapeVar(0.0);
  if (b.is(1.0)) return a;
  if (a.is(1.0)) return b;
  if (a.constant() && b.constant()) return TapeVar(a.v * b.v);
  if (b.is(-1.0)) return -a;
  if (a.is(-1.0)) return -b;
  if (b.constant()) return detail::record(TapeOp::kMulConst, a.v * b.v, a.id, -1, b.v);
  if (a.constant()) return detail::record(TapeOp::kMulConst, a.v * b.v, b.id, -1, a.v);
  return detail::record(TapeOp::kMul, a.v * b.v, a.id, b.id);
}
inline TapeVar operator/(const TapeVar& a, const TapeVar& b) {
  if (b.is(1.0)) return a;
  if (a.is(0.0)) return TapeVar(0.0);
  if (a.constant() && b.constant()) return TapeVar(a.v / b.v);
  if (b.constant()) return detail::record(TapeOp::kMulConst, a.v / b.v, a.id, -1, 1.0 / b.v);
  if (a.constant()) return detail::record(TapeOp::kConstDiv, a.v / b.v, b.id, -1, a.v);
  return detail::record(TapeOp::kDiv, a.v / b.v, a.id, b.id);
}

inline TapeVar& TapeVar::operator+=(const TapeVar& b) {
  return *this = *this + b;
}
inline TapeVar& TapeVar::operator-=(const TapeVar& b) {
  return *this = *this - b;
}
inline TapeVar& TapeVar::operator*=(const TapeVar& b) {
  return *this = *this * b;
}
inline TapeVar& TapeVar::operator/=(const TapeVar& b) {
  return *this = *this / b;
}

// Mixed double operands resolve through the implicit constructor except where that would be
// ambiguous with the built-in operators, so spell them out.
// (Comparisons too, below.)
#define DCOL_AD_TAPE_MIXED(result, op)                    \
  inline result operator op(const TapeVar& a, double b) { \
    return a op TapeVar(b);                               \
  }                                                       \
  inline result operator op(double a, const TapeVar& b) { \
    return TapeVar(a) op b;                               \
  }
DCOL_AD_TAPE_MIXED(TapeVar, +)
DCOL_AD_TAPE_MIXED(TapeVar, -)
DCOL_AD_TAPE_MIXED(TapeVar, *)
DCOL_AD_TAPE_MIXED(TapeVar, /)

inline bool operator<(const TapeVar& a, const TapeVar& b) {
  return detail::guard(GuardTest::kLess, a, b, a.v < b.v);
}
inline bool operator<=(const TapeVar& a, const TapeVar& b) {
  return detail::guard(GuardTest::kLessEqual, a, b, a.v <= b.v);
}
inline bool operator>(const TapeVar& a, const TapeVar& b) {
  return detail::guard(GuardTest::kLess, b, a, b.v < a.v);
}
inline bool operator>=(const TapeVar& a, const TapeVar& b) {
  return detail::guard(GuardTest::kLessEqual, b, a, b.v <= a.v);
}
inline bool operator==(const TapeVar& a, const TapeVar& b) {
  return detail::guard(GuardTest::kEqual, a, b, a.v == b.v);
}
inline bool operator!=(const TapeVar& a, const TapeVar& b) {
  return !detail::guard(GuardTest::kEqual, a, b, a.v == b.v);
}
DCOL_AD_TAPE_MIXED(bool, <)
DCOL_AD_TAPE_MIXED(bool, <=)
DCOL_AD_TAPE_MIXED(bool, >)
DCOL_AD_TAPE_MIXED(bool, >=)
DCOL_AD_TAPE_MIXED(bool, ==)
DCOL_AD_TAPE_MIXED(bool, !=)
#undef DCOL_AD_TAPE_MIXED

// A template so that value(double) never converts its argument to a TapeVar.
template <class S, std::enable_if_t<std::is_same_v<S, TapeVar>, int> = 0>
double value(const S& a) {
  if (!a.constant()) {
    if (Tape* tape = TapeRecorder::active()) tape->opaque = true;
  }
  return a.v;
}

#define DCOL_AD_TAPE_UNARY(name, op)                     \
  inline TapeVar name(const TapeVar& a) {                \
    return detail::unary(TapeOp::op, a, std::name(a.v)); \
  }
DCOL_AD_TAPE_UNARY(sin, kSin)
DCOL_AD_TAPE_UNARY(cos, kCos)
DCOL_AD_TAPE_UNARY(tan, kTan)
DCOL_AD_TAPE_UNARY(asin, kAsin)
DCOL_AD_TAPE_UNARY(acos, kAcos)
DCOL_AD_TAPE_UNARY(atan, kAtan)
DCOL_AD_TAPE_UNARY(sinh, kSinh)
DCOL_AD_TAPE_UNARY(cosh, kCosh)
DCOL_AD_TAPE_UNARY(tanh, kTanh)
DCOL_AD_TAPE_UNARY(exp, kExp)
DCOL_AD_TAPE_UNARY(log, kLog)
DCOL_AD_TAPE_UNARY(sqrt, kSqrt)
DCOL_AD_TAPE_UNARY(abs, kAbs)
DCOL_AD_TAPE_UNARY(floor, kFloor)
DCOL_AD_TAPE_UNARY(ceil, kCeil)
#undef DCOL_AD_TAPE_UNARY

inline TapeVar fabs(const TapeVar& a) {
  return abs(a);
}
inline TapeVar pow(const TapeVar& a, double b) {
  if (b == 0.0) return TapeVar(1.0);
  if (b == 1.0) return a;
  if (b == 2.0) return a * a;
  if (a.constant()) return TapeVar(std::pow(a.v, b));
  return detail::record(TapeOp::kPowConst, std::pow(a.v, b), a.id, -1, b);
}
inline TapeVar pow(double a, const TapeVar& b) {
  if (b.constant()) return TapeVar(std::pow(a, b.v));
  return detail::record(TapeOp::kConstPow, std::pow(a, b.v), b.id, -1, a);
}
inline TapeVar pow(const TapeVar& a, const TapeVar& b) {
  if (b.constant()) return pow(a, b.v);
  if (a.constant()) return pow(a.v, b);
  return detail::record(TapeOp::kPow, std::pow(a.v, b.v), a.id, b.id);
}
// A constant operand of atan2 is stored in the node's c, with -1 in its place.
inline TapeVar atan2(const TapeVar& y, const TapeVar& x) {
  const double r = std::atan2(y.v, x.v);
  if (y.constant() && x.constant()) return TapeVar(r);
  const double c = y.constant() ? y.v : (x.constant() ? x.v : 0.0);
  return detail::record(TapeOp::kAtan2, r, y.id, x.id, c);
}
inline TapeVar atan2(const TapeVar& y, double x) {
  return atan2(y, TapeVar(x));
}
inline TapeVar atan2(double y, const TapeVar& x) {
  return atan2(TapeVar(y), x);
}
inline TapeVar hypot(const TapeVar& a, const TapeVar& b) {
  return sqrt(a * a + b * b);
}
inline TapeVar min(const TapeVar& a, const TapeVar& b) {
  return b < a ? b : a;
}
inline TapeVar max(const TapeVar& a, const TapeVar& b) {
  return a < b ? b : a;
}
inline TapeVar min(const TapeVar& a, double b) {
  return min(a, TapeVar(b));
}
inline TapeVar max(const TapeVar& a, double b) {
  return max(a, TapeVar(b));
}
inline TapeVar min(double a, const TapeVar& b) {
  return min(TapeVar(a), b);
}
inline TapeVar max(double a, const TapeVar& b) {
  return max(TapeVar(a), b);
}
inline bool isfinite(const TapeVar& a) {
  return detail::guard(GuardTest::kFinite, a, TapeVar(), std::isfinite(a.v));
}
inline bool isnan(const TapeVar& a) {
  return detail::guard(GuardTest::kNan, a, TapeVar(), std::isnan(a.v));
}
inline bool isinf(const TapeVar& a) {
  return detail::guard(GuardTest::kInf, a, TapeVar(), std::isinf(a.v));
}

}  // namespace dcol::ad

namespace Eigen {

template <>
struct NumTraits<dcol::ad::TapeVar> : NumTraits<double> {
  using Real = dcol::ad::TapeVar;
  using NonInteger = dcol::ad::TapeVar;
  using Nested = dcol::ad::TapeVar;
  using Literal = dcol::ad::TapeVar;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 2,
    AddCost = 4,
    MulCost = 4
  };
};

template <typename BinaryOp>
struct ScalarBinaryOpTraits<dcol::ad::TapeVar, double, BinaryOp> {
  using ReturnType = dcol::ad::TapeVar;
};
template <typename BinaryOp>
struct ScalarBinaryOpTraits<double, dcol::ad::TapeVar, BinaryOp> {
  using ReturnType = dcol::ad::TapeVar;
};

}  // namespace Eigen
