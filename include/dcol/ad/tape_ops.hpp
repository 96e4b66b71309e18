// The tape's operations one node at a time: a node's value from its operands' values, and its
// first and second partial derivatives with respect to its operands. Always inlined, so that a
// caller with a node known at compile time (a compiled tape, compiled_tape.hpp) gets its case only.
#pragma once

#include <cmath>

#include "dcol/ad/tape.hpp"
#include "dcol/core/vector_clones.hpp"

namespace dcol::ad {

// First and second partial derivatives of a node with respect to its operands a and b.
struct TapePartials {
  double a = 0.0, b = 0.0, aa = 0.0, ab = 0.0, bb = 0.0;
};

// The value of a node that is not an input, from its operands' values.
DCOL_ALWAYS_INLINE inline double tape_value(const TapeNode& n, const double* v) {
  const double a = n.a >= 0 ? v[n.a] : 0.0;
  switch (n.op) {
    case TapeOp::kAdd:
      return a + v[n.b];
    case TapeOp::kSub:
      return a - v[n.b];
    case TapeOp::kNeg:
      return -a;
    case TapeOp::kMul:
      return a * v[n.b];
    case TapeOp::kDiv:
      return a / v[n.b];
    case TapeOp::kAddConst:
      return a + n.c;
    case TapeOp::kMulConst:
      return a * n.c;
    case TapeOp::kConstMinus:
      return n.c - a;
    case TapeOp::kConstDiv:
      return n.c / a;
    case TapeOp::kSin:
      return std::sin(a);
    case TapeOp::kCos:
      return std::cos(a);
    case TapeOp::kTan:
      return std::tan(a);
    case TapeOp::kAsin:
      return std::asin(a);
    case TapeOp::kAcos:
      return std::acos(a);
    case TapeOp::kAtan:
      return std::atan(a);
    case TapeOp::kSinh:
      return std::sinh(a);
    case TapeOp::kCosh:
      return std::cosh(a);
    case TapeOp::kTanh:
      return std::tanh(a);
    case TapeOp::kExp:
      return std::exp(a);
    case TapeOp::kLog:
      return std::log(a);
    case TapeOp::kSqrt:
      return std::sqrt(a);
    case TapeOp::kAbs:
      return std::abs(a);
    case TapeOp::kFloor:
      return std::floor(a);
    case TapeOp::kCeil:
      return std::ceil(a);
    case TapeOp::kPowConst:
      return std::pow(a, n.c);
    case TapeOp::kConstPow:
      return std::pow(n.c, a);
    case TapeOp::kPow:
      return std::pow(a, v[n.b]);
    case TapeOp::kAtan2:
      return std::atan2(n.a >= 0 ? a : n.c, n.b >= 0 ? v[n.b] : n.c);
    case TapeOp::kInput:
      break;
  }
  return 0.0;
}

// Whether the node has second partials.
DCOL_ALWAYS_INLINE inline bool tape_nonlinear(TapeOp op) {
  switch (op) {
    case TapeOp::kAdd:
    case TapeOp::kSub:
    case TapeOp::kNeg:
    case TapeOp::kAddConst:
    case TapeOp::kMulConst:
    case TapeOp::kConstMinus:
    case TapeOp::kAbs:
    case TapeOp::kFloor:
    case TapeOp::kCeil:
    case TapeOp::kInput:
      return false;
    default:
      return true;
  }
}

// k is the node itself: some partials are cheapest from its value v[k].
DCOL_ALWAYS_INLINE inline TapePartials tape_partials(const TapeNode& n, const double* v, int k) {
  TapePartials d;
  const double x = n.a >= 0 ? v[n.a] : 0.0;
  const double z = v[k];
  switch (n.op) {
    case TapeOp::kNeg:
      d.a = -1.0;
      break;
    case TapeOp::kMulConst:
      d.a = n.c;
      break;
    case TapeOp::kConstMinus:
      d.a = -1.0;
      break;
    case TapeOp::kConstDiv: {  // c / x
      const double inv = 1.0 / x;
      d.a = -z * inv;
      d.aa = 2.0 * z * inv * inv;
      break;
    }
    case TapeOp::kMul:
      d.a = v[n.b];
      d.b = x;
      d.ab = 1.0;
      break;
    case TapeOp::kDiv: {  // x / y
      const double inv = 1.0 / v[n.b];
      d.a = inv;
      d.b = -z * inv;
      d.ab = -inv * inv;
      d.bb = 2.0 * z * inv * inv;
      break;
    }
    case TapeOp::kSin:
      d.a = std::cos(x);
      d.aa = -z;
      break;
    case TapeOp::kCos:
      d.a = -std::sin(x);
      d.aa = -z;
      break;
    case TapeOp::kTan:
      d.a = 1.0 + z * z;
      d.aa = 2.0 * z * d.a;
      break;
    case TapeOp::kAsin: {
      const double s = 1.0 - x * x;
      d.a = 1.0 / std::sqrt(s);
      d.aa = x * d.a / s;
      break;
    }
    case TapeOp::kAcos: {
      const double s = 1.0 - x * x;
      d.a = -1.0 / std::sqrt(s);
      d.aa = x * d.a / s;
      break;
    }
    case TapeOp::kAtan:
      d.a = 1.0 / (1.0 + x * x);
      d.aa = -2.0 * x * d.a * d.a;
      break;
    case TapeOp::kSinh:
      d.a = std::cosh(x);
      d.aa = z;
      break;
    case TapeOp::kCosh:
      d.a = std::sinh(x);
      d.aa = z;
      break;
    case TapeOp::kTanh:
      d.a = 1.0 - z * z;
      d.aa = -2.0 * z * d.a;
      break;
    case TapeOp::kExp:
      d.a = z;
      d.aa = z;
      break;
    case TapeOp::kLog:
      d.a = 1.0 / x;
      d.aa = -d.a * d.a;
      break;
    case TapeOp::kSqrt:
      d.a = 0.5 / z;
      d.aa = -0.25 / (z * x);
      break;
    case TapeOp::kAbs:
      d.a = x > 0 ? 1.0 : (x < 0 ? -1.0 : 0.0);
      break;
    case TapeOp::kPowConst:
      d.a = n.c * std::pow(x, n.c - 1.0);
      d.aa = n.c * (n.c - 1.0) * std::pow(x, n.c - 2.0);
      break;
    case TapeOp::kConstPow: {  // c ^ x
      const double lc = n.c > 0 ? std::log(n.c) : 0.0;
      d.a = z * lc;
      d.aa = z * lc * lc;
      break;
    }
    case TapeOp::kPow: {  // x ^ y = exp(y log x)
      const double y = v[n.b], lx = std::log(x);
      d.a = y * z / x;
      d.b = z * lx;
      d.aa = y * (y - 1.0) * z / (x * x);
      d.ab = z / x * (1.0 + y * lx);
      d.bb = z * lx * lx;
      break;
    }
    case TapeOp::kAtan2: {  // atan2(y, x): operand a is y, b is x
      const double yy = n.a >= 0 ? x : n.c, xx = n.b >= 0 ? v[n.b] : n.c;
      const double r2 = xx * xx + yy * yy, r4 = r2 * r2;
      d.a = xx / r2;
      d.b = -yy / r2;
      d.aa = -2.0 * xx * yy / r4;
      d.bb = 2.0 * xx * yy / r4;
      d.ab = (yy * yy - xx * xx) / r4;
      break;
    }
    default:
      break;
  }
  return d;
}

}  // namespace dcol::ad
