// TapeProgram: a recorded tape (tape.hpp) made ready for evaluation: the nodes no output needs are
// dropped, the rest ordered in runs of one operation, and for a chosen set of derivative
// directions each node knows the range of directions its tangent can be nonzero in. It evaluates
//   forward      the values at a point, whether every guard holds there, and each node's
//                derivatives along the directions (forward mode: the Jacobian);
//   hessian      the Hessian of a weighted sum of the outputs: first-order adjoints by a reverse
//                sweep, then every nonlinear node's second partials in its operands' tangents.
// The caller owns the arrays (TapeBuffers), so evaluation allocates nothing. Arrays of tangents
// hold one row of W doubles per node (W >= the plan's width, a compile-time constant so that the
// row loops have fixed length); entries outside a node's range are zero.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "dcol/ad/tape.hpp"

namespace dcol::ad {

// Direction ranges [lo, hi) per node; empty when lo >= hi.
struct TapePlan {
  int width = 0;
  std::vector<int> direction_of_node;  // input nodes only, -1 elsewhere
  std::vector<int> lo, hi;             // tangent support
  // Rows are computed over [window, window + kNarrow) for nodes whose support fits one, and over
  // the whole row otherwise: fixed-length loops either way.
  static constexpr int kNarrow = 4;
  std::vector<int> window;
  std::vector<char> narrow;
};

class TapeProgram {
 public:
  TapeProgram() = default;
  // outputs[i] is the recorded value of output i; inputs[j] the recorded input j.
  TapeProgram(const Tape& tape, const std::vector<TapeVar>& inputs,
              const std::vector<TapeVar>& outputs) {
    const int count = static_cast<int>(tape.nodes.size());
    std::vector<char> needed(count, 0);
    for (const TapeVar& o : outputs) {
      if (!o.constant()) needed[o.id] = 1;
    }
    for (const TapeGuard& g : tape.guards) {
      if (g.left.node >= 0) needed[g.left.node] = 1;
      if (g.right.node >= 0) needed[g.right.node] = 1;
    }
    for (const TapeVar& in : inputs) needed[in.id] = 1;
    for (int k = count - 1; k >= 0; --k) {
      if (!needed[k]) continue;
      const TapeNode& node = tape.nodes[k];
      if (node.op == TapeOp::kInput) continue;
      if (node.a >= 0) needed[node.a] = 1;
      if (node.b >= 0) needed[node.b] = 1;
    }
    const std::vector<int> order = schedule(tape.nodes, needed);
    std::vector<int> index(count, -1);
    for (int k : order) {
      index[k] = static_cast<int>(nodes_.size());
      TapeNode node = tape.nodes[k];
      if (node.op != TapeOp::kInput) {
        if (node.a >= 0) node.a = index[node.a];
        if (node.b >= 0) node.b = index[node.b];
      }
      if (runs_.empty() || runs_.back().op != node.op) {
        runs_.push_back({node.op, static_cast<int>(nodes_.size()), 0});
      }
      nodes_.push_back(node);
      runs_.back().end = static_cast<int>(nodes_.size());
    }
    auto remap = [&](TapeOperand o) {
      if (o.node >= 0) o.node = index[o.node];
      return o;
    };
    for (TapeGuard g : tape.guards) {
      g.left = remap(g.left);
      g.right = remap(g.right);
      guards_.push_back(g);
    }
    for (const TapeVar& in : inputs) input_node_.push_back(index[in.id]);
    for (const TapeVar& o : outputs) {
      output_node_.push_back(o.constant() ? -1 : index[o.id]);
      output_constant_.push_back(o.v);
    }
  }

  int size() const { return static_cast<int>(nodes_.size()); }
  int num_inputs() const { return static_cast<int>(input_node_.size()); }
  int num_outputs() const { return static_cast<int>(output_node_.size()); }
  int num_guards() const { return static_cast<int>(guards_.size()); }
  int input_node(int i) const { return input_node_[i]; }
  int output_node(int i) const { return output_node_[i]; }

  // The plan for tangents along `directions` (input indices, direction d is directions[d]).
  TapePlan plan(const std::vector<int>& directions) const {
    TapePlan p;
    const int count = size();
    p.width = static_cast<int>(directions.size());
    p.direction_of_node.assign(count, -1);
    p.lo.assign(count, p.width);
    p.hi.assign(count, 0);
    for (int d = 0; d < p.width; ++d) p.direction_of_node[input_node_[directions[d]]] = d;
    auto unite = [](int& lo, int& hi, int olo, int ohi) {
      if (olo >= ohi) return;
      lo = std::min(lo, olo);
      hi = std::max(hi, ohi);
    };
    for (int k = 0; k < count; ++k) {
      const TapeNode& node = nodes_[k];
      if (node.op == TapeOp::kInput) {
        const int d = p.direction_of_node[k];
        if (d >= 0) {
          p.lo[k] = d;
          p.hi[k] = d + 1;
        }
        continue;
      }
      if (node.op == TapeOp::kFloor || node.op == TapeOp::kCeil) continue;
      if (node.a >= 0) unite(p.lo[k], p.hi[k], p.lo[node.a], p.hi[node.a]);
      if (node.b >= 0) unite(p.lo[k], p.hi[k], p.lo[node.b], p.hi[node.b]);
    }
    p.window.assign(count, 0);
    p.narrow.assign(count, 0);
    for (int k = 0; k < count; ++k) {
      if (p.hi[k] - p.lo[k] > TapePlan::kNarrow) continue;
      p.narrow[k] = 1;
      p.window[k] = std::max(0, std::min(p.lo[k], p.width - TapePlan::kNarrow));
    }
    return p;
  }

  // Values of all nodes at z and, with a plan, their tangents t along its directions (one row of
  // W >= plan->width doubles per node, zero outside the node's range). False when a guard's
  // outcome differs from the recorded one: the tape does not describe the function at z.
  template <int W>
  bool forward(const double* z, double* v, const TapePlan* plan, double* t) const {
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
            for_row<W>(*plan, k, [&](int i) { tz[i] = ta[i] + tb[i]; });
          }
          break;
        case TapeOp::kSub:
          for (int k = run.begin; k < run.end; ++k) {
            const TapeNode& n = nodes_[k];
            v[k] = v[n.a] - v[n.b];
            if (plan == nullptr) continue;
            double* tz = row<W>(t, k);
            const double *ta = row<W>(t, n.a), *tb = row<W>(t, n.b);
            for_row<W>(*plan, k, [&](int i) { tz[i] = ta[i] - tb[i]; });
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
            for_row<W>(*plan, k, [&](int i) { tz[i] = vb * ta[i] + va * tb[i]; });
          }
          break;
        case TapeOp::kAddConst:
          for (int k = run.begin; k < run.end; ++k) {
            const TapeNode& n = nodes_[k];
            v[k] = v[n.a] + n.c;
            if (plan == nullptr) continue;
            double* tz = row<W>(t, k);
            const double* ta = row<W>(t, n.a);
            for_row<W>(*plan, k, [&](int i) { tz[i] = ta[i]; });
          }
          break;
        case TapeOp::kMulConst:
          for (int k = run.begin; k < run.end; ++k) {
            const TapeNode& n = nodes_[k];
            v[k] = v[n.a] * n.c;
            if (plan == nullptr) continue;
            double* tz = row<W>(t, k);
            const double* ta = row<W>(t, n.a);
            for_row<W>(*plan, k, [&](int i) { tz[i] = n.c * ta[i]; });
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
            for_row<W>(*plan, k, [&](int i) {
              tz[i] = (ta != nullptr ? d.a * ta[i] : 0.0) + (tb != nullptr ? d.b * tb[i] : 0.0);
            });
          }
      }
    }
    return guards_hold(v);
  }

  void outputs(const double* v, double* out) const {
    for (int i = 0; i < num_outputs(); ++i) {
      out[i] = output_node_[i] >= 0 ? v[output_node_[i]] : output_constant_[i];
    }
  }

  // The Hessian of sum_i weights[i] out_i from the values v and tangents t of forward<W>: a
  // reverse sweep of the first-order adjoints abar (size() doubles), and at every nonlinear node
  // its adjoint times its second partials applied to its operands' tangents,
  //   H = sum_k abar_k sum_{p, q operands of k} d2 phi_k / dp dq  t_p t_q^T.
  // A node's tangents are narrow when it depends on few inputs, so each term costs the product
  // of its operands' ranges. Accumulated as one half G (W x W), H = G + G^T.
  template <int W>
  void hessian(const TapePlan& plan, const double* v, const double* t, const double* weights,
               double* abar, double* half) const {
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

 private:
  template <int W>
  static double* row(double* a, int k) {
    return a + static_cast<long>(k) * W;
  }
  template <int W>
  static const double* row(const double* a, int k) {
    return a + static_cast<long>(k) * W;
  }

  bool guards_hold(const double* v) const {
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
  static double evaluate(const TapeNode& n, const double* v) {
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

  // op(i) over the entries of node k's row that the plan computes (see TapePlan::window).
  template <int W, class Op>
  static void for_row(const TapePlan& plan, int k, Op op) {
    if (plan.narrow[k]) {
      const int from = plan.window[k];
      for (int i = from; i < from + TapePlan::kNarrow; ++i) op(i);
    } else {
      for (int i = 0; i < W; ++i) op(i);
    }
  }

  // half += s * t_p t_q^T over the operands' ranges.
  template <int W>
  static void outer(const TapePlan& plan, double s, int p, int q, const double* t, double* half) {
    if (s == 0.0) return;
    const double* tp = row<W>(t, p);
    const double* tq = row<W>(t, q);
    const int qlo = plan.lo[q], qhi = plan.hi[q];
    for (int i = plan.lo[p]; i < plan.hi[p]; ++i) {
      const double si = s * tp[i];
      double* h = half + i * W;
      for (int j = qlo; j < qhi; ++j) h[j] += si * tq[j];
    }
  }

  // First and second partial derivatives of a node with respect to its operands a and b.
  struct Partials {
    double a = 0.0, b = 0.0, aa = 0.0, ab = 0.0, bb = 0.0;
  };

  // An order of the needed nodes that respects dependencies and keeps nodes of one operation
  // together: a list schedule that goes on with the current operation while any is ready. The
  // interpreter then switches once per run instead of once per node, which a branch predictor
  // cannot follow on a tape of mixed operations.
  static std::vector<int> schedule(const std::vector<TapeNode>& nodes,
                                   const std::vector<char>& needed) {
    const int count = static_cast<int>(nodes.size());
    constexpr int kOps = static_cast<int>(TapeOp::kAtan2) + 1;
    std::vector<int> waiting(count, 0);
    std::vector<std::vector<int>> consumers(count);
    std::vector<std::vector<int>> ready(kOps);
    for (int k = 0; k < count; ++k) {
      if (!needed[k]) continue;
      const TapeNode& n = nodes[k];
      if (n.op != TapeOp::kInput) {
        for (int operand : {n.a, n.b == n.a ? -1 : n.b}) {  // x op x waits once
          if (operand < 0) continue;
          ++waiting[k];
          consumers[operand].push_back(k);
        }
      }
      if (waiting[k] == 0) ready[static_cast<int>(n.op)].push_back(k);
    }
    std::vector<int> order;
    order.reserve(count);
    int op = static_cast<int>(TapeOp::kInput);
    while (true) {
      if (ready[op].empty()) {
        op = -1;
        std::size_t most = 0;
        for (int o = 0; o < kOps; ++o) {
          if (ready[o].size() > most) {
            most = ready[o].size();
            op = o;
          }
        }
        if (op < 0) break;
      }
      const int k = ready[op].back();
      ready[op].pop_back();
      order.push_back(k);
      for (int c : consumers[k]) {
        if (--waiting[c] == 0) ready[static_cast<int>(nodes[c].op)].push_back(c);
      }
    }
    return order;
  }

  static bool nonlinear(TapeOp op) {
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

  static Partials partials(const TapeNode& n, const double* v, int k) {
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

  struct Run {
    TapeOp op;
    int begin, end;
  };
  std::vector<TapeNode> nodes_;  // in schedule order
  std::vector<Run> runs_;
  std::vector<TapeGuard> guards_;
  std::vector<int> input_node_;
  std::vector<int> output_node_;
  std::vector<double> output_constant_;
};

}  // namespace dcol::ad
