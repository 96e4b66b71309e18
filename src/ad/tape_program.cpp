// The tape's evaluation sweeps (tape_program.hpp), compiled once for every row width that
// AdFunction uses, and also for x86-64-v3 and v4 (core/vector_clones.hpp).
#include "dcol/ad/tape_program.hpp"

#include <cmath>

#include "dcol/core/vector_clones.hpp"

namespace dcol::ad {
namespace {

// Node k's row in an array of tangents of W doubles per node.
template <int W>
double* row(double* t, int k) {
  return t + static_cast<long>(k) * W;
}
template <int W>
const double* row(const double* t, int k) {
  return t + static_cast<long>(k) * W;
}

// tz[i] = op(ta[i], tb[i]) over the chunks of node k's row (see TapePlan::begin). A node's row
// never overlaps its operands' rows; saying so lets the chunk loops vectorise.
template <int W, class Op>
DCOL_ALWAYS_INLINE inline void for_row(const TapePlan& plan, int k, double* __restrict tz,
                                       const double* __restrict ta, const double* __restrict tb,
                                       Op op) {
  static_assert(W % TapePlan::kChunk == 0, "rows are whole chunks");
  for (int c = plan.begin[k]; c < plan.end[k]; c += TapePlan::kChunk) {
    for (int i = c; i < c + TapePlan::kChunk; ++i) tz[i] = op(ta[i], tb[i]);
  }
}

// half += s * t_p t_q^T over p's range and q's chunks (entries outside q's range are zero).
template <int W>
DCOL_ALWAYS_INLINE inline void outer(const TapePlan& plan, double s, int p, int q, const double* t,
                                     double* __restrict half) {
  if (s == 0.0) return;
  const double* __restrict tp = row<W>(t, p);
  const double* __restrict tq = row<W>(t, q);
  const int qbegin = plan.begin[q], qend = plan.end[q];
  for (int i = plan.lo[p]; i < plan.hi[p]; ++i) {
    const double si = s * tp[i];
    double* h = half + i * W;
    for (int c = qbegin; c < qend; c += TapePlan::kChunk) {
      for (int j = c; j < c + TapePlan::kChunk; ++j) h[j] += si * tq[j];
    }
  }
}

}  // namespace

bool TapeProgram::guards_hold(const double* v) const {
  for (const TapeGuard& g : guards_) {
    const double l = g.left.node >= 0 ? v[g.left.node] : g.left.constant;
    const double r = g.right.node >= 0 ? v[g.right.node] : g.right.constant;
    bool outcome = false;
    switch (g.test) {
      case GuardTest::kLess:
        outcome = l < r;
        break;
      case GuardTest::kLessEqual:
        outcome = l <= r;
        break;
      case GuardTest::kEqual:
        outcome = l == r;
        break;
      case GuardTest::kFinite:
        outcome = std::isfinite(l);
        break;
      case GuardTest::kNan:
        outcome = std::isnan(l);
        break;
      case GuardTest::kInf:
        outcome = std::isinf(l);
        break;
    }
    if (outcome != g.outcome) return false;
  }
  return true;
}

// The value of a node that is not an input, from its operands' values.
double TapeProgram::evaluate(const TapeNode& n, const double* v) {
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

bool TapeProgram::nonlinear(TapeOp op) {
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

TapeProgram::Partials TapeProgram::partials(const TapeNode& n, const double* v, int k) {
  Partials d;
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

template <int W>
DCOL_VECTOR_CLONES bool TapeProgram::forward(const double* z, double* v, const TapePlan* plan,
                                             double* t) const {
  for (const Run& run : runs_) {
    switch (run.op) {
      case TapeOp::kInput:
        for (int k = run.begin; k < run.end; ++k) {
          v[k] = z[nodes_[k].a];
          if (plan != nullptr && plan->lo[k] < plan->hi[k]) {
            t[static_cast<long>(k) * W + plan->direction_of_node[k]] = 1.0;
          }
        }
        break;
      case TapeOp::kAdd:
        for (int k = run.begin; k < run.end; ++k) {
          const TapeNode& n = nodes_[k];
          v[k] = v[n.a] + v[n.b];
          if (plan == nullptr) continue;
          double* tz = row<W>(t, k);
          const double *ta = row<W>(t, n.a), *tb = row<W>(t, n.b);
          for_row<W>(*plan, k, tz, ta, tb, [](double a, double b) { return a + b; });
        }
        break;
      case TapeOp::kSub:
        for (int k = run.begin; k < run.end; ++k) {
          const TapeNode& n = nodes_[k];
          v[k] = v[n.a] - v[n.b];
          if (plan == nullptr) continue;
          double* tz = row<W>(t, k);
          const double *ta = row<W>(t, n.a), *tb = row<W>(t, n.b);
          for_row<W>(*plan, k, tz, ta, tb, [](double a, double b) { return a - b; });
        }
        break;
      case TapeOp::kMul:
        for (int k = run.begin; k < run.end; ++k) {
          const TapeNode& n = nodes_[k];
          const double va = v[n.a], vb = v[n.b];
          v[k] = va * vb;
          if (plan == nullptr) continue;
          double* tz = row<W>(t, k);
          const double *ta = row<W>(t, n.a), *tb = row<W>(t, n.b);
          for_row<W>(*plan, k, tz, ta, tb, [=](double a, double b) { return vb * a + va * b; });
        }
        break;
      case TapeOp::kAddConst:
        for (int k = run.begin; k < run.end; ++k) {
          const TapeNode& n = nodes_[k];
          v[k] = v[n.a] + n.c;
          if (plan == nullptr) continue;
          double* tz = row<W>(t, k);
          const double* ta = row<W>(t, n.a);
          for_row<W>(*plan, k, tz, ta, ta, [](double a, double) { return a; });
        }
        break;
      case TapeOp::kMulConst:
        for (int k = run.begin; k < run.end; ++k) {
          const TapeNode& n = nodes_[k];
          v[k] = v[n.a] * n.c;
          if (plan == nullptr) continue;
          double* tz = row<W>(t, k);
          const double* ta = row<W>(t, n.a);
          const double c = n.c;
          for_row<W>(*plan, k, tz, ta, ta, [=](double a, double) { return c * a; });
        }
        break;
      case TapeOp::kSin:
      case TapeOp::kCos:
        // The value and the slope together: one sincos instead of a sin and a cos.
        for (int k = run.begin; k < run.end; ++k) {
          const TapeNode& n = nodes_[k];
          const double a = v[n.a], sine = std::sin(a), cosine = std::cos(a);
          const bool is_sine = run.op == TapeOp::kSin;
          v[k] = is_sine ? sine : cosine;
          if (plan == nullptr) continue;
          const double slope = is_sine ? cosine : -sine;
          double* tz = row<W>(t, k);
          const double* ta = row<W>(t, n.a);
          for_row<W>(*plan, k, tz, ta, ta, [=](double x, double) { return slope * x; });
        }
        break;
      default:
        for (int k = run.begin; k < run.end; ++k) {
          const TapeNode& n = nodes_[k];
          v[k] = evaluate(n, v);
          if (plan == nullptr || plan->lo[k] >= plan->hi[k]) continue;
          const Partials d = partials(n, v, k);
          double* tz = row<W>(t, k);
          const double* ta = n.a >= 0 ? row<W>(t, n.a) : nullptr;
          const double* tb = n.b >= 0 ? row<W>(t, n.b) : nullptr;
          if (ta == nullptr) {
            for_row<W>(*plan, k, tz, tb, tb, [=](double, double b) { return d.b * b; });
          } else if (tb == nullptr) {
            for_row<W>(*plan, k, tz, ta, ta, [=](double a, double) { return d.a * a; });
          } else {
            for_row<W>(*plan, k, tz, ta, tb, [=](double a, double b) { return d.a * a + d.b * b; });
          }
        }
    }
  }
  return guards_hold(v);
}

template <int W>
DCOL_VECTOR_CLONES void TapeProgram::hessian(const TapePlan& plan, const double* v, const double* t,
                                             const double* weights, double* abar,
                                             double* half) const {
  const int count = size();
  for (int k = 0; k < count; ++k) abar[k] = 0.0;
  for (int i = 0; i < W * W; ++i) half[i] = 0.0;
  for (int i = 0; i < num_outputs(); ++i) {
    if (output_node_[i] >= 0) abar[output_node_[i]] += weights[i];
  }
  for (auto run = runs_.rbegin(); run != runs_.rend(); ++run) {
    if (run->op == TapeOp::kInput) continue;
    for (int k = run->end - 1; k >= run->begin; --k) {
      const TapeNode& n = nodes_[k];
      const double az = abar[k];
      if (az == 0.0) continue;
      switch (run->op) {
        case TapeOp::kAdd:
          abar[n.a] += az;
          abar[n.b] += az;
          break;
        case TapeOp::kSub:
          abar[n.a] += az;
          abar[n.b] -= az;
          break;
        case TapeOp::kAddConst:
          abar[n.a] += az;
          break;
        case TapeOp::kMulConst:
          abar[n.a] += az * n.c;
          break;
        case TapeOp::kNeg:
        case TapeOp::kConstMinus:
          abar[n.a] -= az;
          break;
        case TapeOp::kMul:
          abar[n.a] += az * v[n.b];
          abar[n.b] += az * v[n.a];
          outer<W>(plan, az, n.a, n.b, t, half);
          break;
        case TapeOp::kFloor:
        case TapeOp::kCeil:
          break;
        default: {
          const Partials d = partials(n, v, k);
          if (n.a >= 0) abar[n.a] += az * d.a;
          if (n.b >= 0) abar[n.b] += az * d.b;
          if (!nonlinear(n.op)) break;
          if (n.a >= 0) outer<W>(plan, 0.5 * az * d.aa, n.a, n.a, t, half);
          if (n.b >= 0) outer<W>(plan, 0.5 * az * d.bb, n.b, n.b, t, half);
          if (n.a >= 0 && n.b >= 0) outer<W>(plan, az * d.ab, n.a, n.b, t, half);
        }
      }
    }
  }
}

template bool TapeProgram::forward<4>(const double*, double*, const TapePlan*, double*) const;
template void TapeProgram::hessian<4>(const TapePlan&, const double*, const double*, const double*,
                                      double*, double*) const;
template bool TapeProgram::forward<8>(const double*, double*, const TapePlan*, double*) const;
template void TapeProgram::hessian<8>(const TapePlan&, const double*, const double*, const double*,
                                      double*, double*) const;
template bool TapeProgram::forward<16>(const double*, double*, const TapePlan*, double*) const;
template void TapeProgram::hessian<16>(const TapePlan&, const double*, const double*, const double*,
                                       double*, double*) const;
template bool TapeProgram::forward<32>(const double*, double*, const TapePlan*, double*) const;
template void TapeProgram::hessian<32>(const TapePlan&, const double*, const double*, const double*,
                                       double*, double*) const;

}  // namespace dcol::ad
