// The tape's evaluation sweeps (tape_program.hpp), compiled once for every row width that
// AdFunction uses, and also for x86-64-v3 and v4 (core/vector_clones.hpp).
#include "dcol/ad/tape_program.hpp"

#include <cmath>
#include <cstring>

#include "dcol/ad/tape_ops.hpp"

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

// FNV-1a over the bytes of trivially copyable values.
class Fnv1a {
 public:
  template <class T>
  void add(const T& value) {
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    for (unsigned char byte : bytes) hash_ = (hash_ ^ byte) * 1099511628211ull;
  }
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 14695981039346656037ull;
};

}  // namespace

std::uint64_t TapeProgram::fingerprint(const TapePlan& plan, int width) const {
  Fnv1a h;
  h.add(width);
  h.add(size());
  for (const TapeNode& n : nodes_) {
    h.add(static_cast<int>(n.op));
    h.add(n.a);
    h.add(n.b);
    h.add(n.c);
  }
  h.add(num_guards());
  for (const TapeGuard& g : guards_) {
    h.add(static_cast<int>(g.test));
    h.add(g.left.node);
    h.add(g.left.constant);
    h.add(g.right.node);
    h.add(g.right.constant);
    h.add(g.outcome);
  }
  for (int node : input_node_) h.add(node);
  h.add(num_outputs());
  for (int i = 0; i < num_outputs(); ++i) {
    h.add(output_node_[i]);
    h.add(output_constant_[i]);
  }
  h.add(plan.width);
  for (int d : plan.direction_of_node) h.add(d);
  return h.value();
}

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
          v[k] = tape_value(n, v);
          if (plan == nullptr || plan->lo[k] >= plan->hi[k]) continue;
          const TapePartials d = tape_partials(n, v, k);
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
          const TapePartials d = tape_partials(n, v, k);
          if (n.a >= 0) abar[n.a] += az * d.a;
          if (n.b >= 0) abar[n.b] += az * d.b;
          if (!tape_nonlinear(n.op)) break;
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
