// TapeProgram: a recorded tape (tape.hpp) made ready for evaluation: the nodes no output needs are
// dropped, the rest ordered in runs of one operation, and for a chosen set of derivative
// directions each node knows the range of directions its tangent can be nonzero in. It evaluates
//   forward      the values at a point, whether every guard holds there, and each node's
//                derivatives along the directions (forward mode: the Jacobian);
//   hessian      the Hessian of a weighted sum of the outputs: first-order adjoints by a reverse
//                sweep, then every nonlinear node's second partials in its operands' tangents.
// The caller owns the arrays (TapeBuffers), so evaluation allocates nothing. Arrays of tangents
// hold one row of W doubles per node (W >= the plan's width, a compile-time constant, a whole
// number of TapePlan::kChunk); entries outside a node's range are zero.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "dcol/ad/tape.hpp"

namespace dcol::ad {

// Direction ranges [lo, hi) per node; empty when lo >= hi.
struct TapePlan {
  int width = 0;
  std::vector<int> direction_of_node;  // input nodes only, -1 elsewhere
  std::vector<int> lo, hi;             // tangent support
  // Rows are computed in aligned chunks of kChunk doubles, over [begin, end): the chunks that meet
  // the node's support. The work follows the support, and a row is always read and written in
  // the same chunks, so a chunk's store forwards to the loads that follow it.
  static constexpr int kChunk = 4;
  std::vector<int> begin, end;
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
    p.begin.assign(count, 0);
    p.end.assign(count, 0);
    for (int k = 0; k < count; ++k) {
      if (p.lo[k] >= p.hi[k]) continue;
      p.begin[k] = p.lo[k] / TapePlan::kChunk * TapePlan::kChunk;
      p.end[k] = (p.hi[k] + TapePlan::kChunk - 1) / TapePlan::kChunk * TapePlan::kChunk;
    }
    return p;
  }

  // Values of all nodes at z and, with a plan, their tangents t along its directions (one row of
  // W >= plan->width doubles per node, zero outside the node's range). False when a guard's
  // outcome differs from the recorded one: the tape does not describe the function at z.
  template <int W>
  bool forward(const double* z, double* v, const TapePlan* plan, double* t) const;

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
               double* abar, double* half) const;

  // Whether every guard has its recorded outcome at the values v.
  bool guards_hold(const double* v) const;

  // The nodes in evaluation order (operands refer to positions in it).
  const std::vector<TapeNode>& nodes() const { return nodes_; }

  // A 64-bit hash of everything the sweeps with `plan` and rows of `width` depend on: the nodes
  // with their constants' bits, the guards, inputs, outputs and the plan's directions. A compiled
  // tape (compiled_tape.hpp) is used only for a program and plan of equal fingerprint.
  std::uint64_t fingerprint(const TapePlan& plan, int width) const;

 private:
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
