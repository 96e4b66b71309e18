// VectorFunction: a function R^n -> R^m with its value, sparse Jacobian and the sparse Hessian of
// a weighted sum of its outputs, all exact.
//
// A function written once as a template on the scalar type,
//   template <class T> void operator()(const VecIn<T>& z, VecOut<T>& out) const,
// becomes a VectorFunction through make_ad_function. Its patterns are found once by tracing
// (tracer.hpp); derivatives come from forward-mode dual numbers whose capacity is the number of
// inputs that actually appear (Jacobian) or appear nonlinearly (Hessian). Functions that cannot be
// templated (a collision library, say) implement FunctionImpl directly.
//
// A VectorFunction is immutable and can be shared; evaluation scratch lives in a Workspace made
// once per evaluator, so evaluation allocates nothing. A Workspace is not shared between threads.
#pragma once

#include <algorithm>
#include <cstring>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "dcol/ad/compiled_tape.hpp"
#include "dcol/ad/dual.hpp"
#include "dcol/ad/dual2.hpp"
#include "dcol/ad/tape.hpp"
#include "dcol/ad/tape_program.hpp"
#include "dcol/ad/tracer.hpp"
#include "dcol/core/error.hpp"
#include "dcol/core/sparsity.hpp"
#include "dcol/core/types.hpp"

namespace dcol::ad {

class FunctionWorkspace {
 public:
  virtual ~FunctionWorkspace() = default;
  // The bytes its buffers hold.
  virtual std::size_t bytes() const { return 0; }
};

// The engine behind a VectorFunction. Jacobian values follow jacobian_pattern() (m x n, sorted by
// row then column); Hessian values follow hessian_pattern() (n x n lower triangle, row >= col).
class FunctionImpl {
 public:
  virtual ~FunctionImpl() = default;
  virtual std::unique_ptr<FunctionWorkspace> make_workspace() const = 0;
  virtual void eval(FunctionWorkspace& ws, const double* z, double* out) const = 0;
  virtual void jacobian(FunctionWorkspace& ws, const double* z, double* out, double* jac) const = 0;
  // Writes sum_i weights[i] * d2 out_i / dz2 at the Hessian pattern's entries.
  virtual void hessian(FunctionWorkspace& ws, const double* z, const double* weights,
                       double* hess) const = 0;
  // Doubles a caller may keep per point, a memo, so that a Hessian after a Jacobian at the same
  // point takes that Jacobian's forward sweep from it; 0 when the function keeps none.
  virtual int memo_size() const { return 0; }
  // jacobian() that also fills `memo` (memo_size() doubles); hessian() that uses it when it was
  // filled at z (compared bit for bit), and ignores it otherwise.
  virtual void jacobian_keeping(FunctionWorkspace& ws, const double* z, double* out, double* jac,
                                double* memo) const {
    (void)memo;
    jacobian(ws, z, out, jac);
  }
  virtual void hessian_from(FunctionWorkspace& ws, const double* z, const double* weights,
                            double* hess, const double* memo) const {
    (void)memo;
    hessian(ws, z, weights, hess);
  }

  const std::string& name() const { return name_; }
  int num_inputs() const { return num_inputs_; }
  int num_outputs() const { return num_outputs_; }
  const SparsityPattern& jacobian_pattern() const { return jacobian_pattern_; }
  const SparsityPattern& hessian_pattern() const { return hessian_pattern_; }
  // Whether derivatives come from a recorded tape (at points where its guards hold).
  virtual bool taped() const { return false; }
  // Whether a Hessian at the point of the workspace's last Jacobian reuses that Jacobian's work
  // (a caller with a workspace per point gains from it only while the workspaces stay in cache:
  // the transcription keeps one per thread instead).
  virtual bool hessian_reuses_jacobian() const { return false; }
  // Whether the tape's sweeps run compiled code (compiled_tape.hpp) rather than the interpreter.
  virtual bool compiled() const { return false; }
  // C++ source of the tape's compiled sweeps, or empty when the function has no tape, or its
  // Jacobian and Hessian sweep along different directions.
  virtual std::string tape_source(const std::string& name) const {
    (void)name;
    return {};
  }

 protected:
  FunctionImpl(std::string name, int num_inputs, int num_outputs)
      : name_(std::move(name)), num_inputs_(num_inputs), num_outputs_(num_outputs) {}
  std::string name_;
  int num_inputs_;
  int num_outputs_;
  SparsityPattern jacobian_pattern_;
  SparsityPattern hessian_pattern_;
};

class VectorFunction {
 public:
  class Workspace {
   public:
    Workspace() = default;
    explicit Workspace(std::unique_ptr<FunctionWorkspace> ws) : ws_(std::move(ws)) {}
    FunctionWorkspace& get() { return *ws_; }
    std::size_t bytes() const { return ws_ != nullptr ? ws_->bytes() : 0; }

   private:
    std::unique_ptr<FunctionWorkspace> ws_;
  };

  VectorFunction() = default;
  explicit VectorFunction(std::shared_ptr<const FunctionImpl> impl) : impl_(std::move(impl)) {}

  bool valid() const { return impl_ != nullptr; }
  // Two VectorFunctions are the same function when they share their implementation.
  bool same_as(const VectorFunction& other) const { return impl_ == other.impl_; }
  const std::string& name() const { return impl_->name(); }
  int num_inputs() const { return impl_->num_inputs(); }
  int num_outputs() const { return impl_->num_outputs(); }
  const SparsityPattern& jacobian_pattern() const { return impl_->jacobian_pattern(); }
  const SparsityPattern& hessian_pattern() const { return impl_->hessian_pattern(); }
  bool taped() const { return impl_->taped(); }
  bool hessian_reuses_jacobian() const { return impl_->hessian_reuses_jacobian(); }
  bool compiled() const { return impl_->compiled(); }
  std::string tape_source(const std::string& source_name) const {
    return impl_->tape_source(source_name);
  }

  Workspace make_workspace() const { return Workspace(impl_->make_workspace()); }
  void eval(Workspace& ws, const double* z, double* out) const { impl_->eval(ws.get(), z, out); }
  void jacobian(Workspace& ws, const double* z, double* out, double* jac) const {
    impl_->jacobian(ws.get(), z, out, jac);
  }
  void hessian(Workspace& ws, const double* z, const double* weights, double* hess) const {
    impl_->hessian(ws.get(), z, weights, hess);
  }
  // With a memo of memo_size() doubles per point (see FunctionImpl); null memos are allowed.
  int memo_size() const { return impl_->memo_size(); }
  void jacobian(Workspace& ws, const double* z, double* out, double* jac, double* memo) const {
    if (memo == nullptr) {
      impl_->jacobian(ws.get(), z, out, jac);
    } else {
      impl_->jacobian_keeping(ws.get(), z, out, jac, memo);
    }
  }
  void hessian(Workspace& ws, const double* z, const double* weights, double* hess,
               const double* memo) const {
    if (memo == nullptr) {
      impl_->hessian(ws.get(), z, weights, hess);
    } else {
      impl_->hessian_from(ws.get(), z, weights, hess, memo);
    }
  }

 private:
  std::shared_ptr<const FunctionImpl> impl_;
};

// How make_ad_function differentiates.
struct AdOptions {
  // Record a tape where the function allows it (see above); false: dual numbers only.
  bool tape = true;
  // Run a recorded tape through its compiled sweeps when they are registered (compiled_tape.hpp);
  // false: always interpret it.
  bool compiled = true;
};

namespace detail {

constexpr int kMaxHessianCapacity = 32;
// A tape's arrays of tangents stay below this many doubles, and its rows at most 32 wide;
// larger functions use duals.
constexpr long kMaxTapeEntries = 1L << 21;
constexpr int kMaxTapeWidth = 32;

inline int capacity_for(int n) {
  for (int c : {4, 8, 16, 32}) {
    if (n <= c) return c;
  }
  return 32;
}

// A functor may declare `static constexpr int kAdCapacity = N;`: the number of inputs that can
// carry derivatives (those it depends on). Only that capacity is then compiled, which keeps
// large models quick to build, and no slots are wasted on rounding up.
template <class F, class = void>
struct CapacityHint {
  static constexpr int value = 0;
};
template <class F>
struct CapacityHint<F, std::void_t<decltype(F::kAdCapacity)>> {
  static constexpr int value = F::kAdCapacity;
};

template <class Visitor>
decltype(auto) with_capacity(int capacity, Visitor&& visit) {
  switch (capacity) {
    case 4:
      return visit(std::integral_constant<int, 4>{});
    case 8:
      return visit(std::integral_constant<int, 8>{});
    case 16:
      return visit(std::integral_constant<int, 16>{});
    default:
      return visit(std::integral_constant<int, 32>{});
  }
}

// A deterministic spread of nominal values in [-1.7, 1.7] without zeros, for tracing.
inline double nominal_value(int trial, int input) {
  unsigned s =
      2654435761u * static_cast<unsigned>(input + 1) + 40503u * static_cast<unsigned>(trial + 1);
  s ^= s >> 13;
  s *= 0x5bd1e995u;
  s ^= s >> 15;
  const double u = (s % 10007u) / 10006.0;  // [0, 1]
  const double magnitude = 0.3 + 1.4 * u;
  return (s & 1u) ? magnitude : -magnitude;
}

template <class T>
std::size_t bytes_of(const std::vector<T>& v) {
  return v.size() * sizeof(T);
}

class JacobianBuffers {
 public:
  virtual ~JacobianBuffers() = default;
  virtual std::size_t bytes() const = 0;
};
template <int C>
class JacobianBuffersOf : public JacobianBuffers {
 public:
  JacobianBuffersOf(int n, int m) : in(n), out(m) {}
  std::size_t bytes() const override { return bytes_of(in) + bytes_of(out); }
  std::vector<Dual<C>> in, out;
};
class HessianBuffers {
 public:
  virtual ~HessianBuffers() = default;
  virtual std::size_t bytes() const = 0;
};
template <int C>
class HessianBuffersOf : public HessianBuffers {
 public:
  HessianBuffersOf(int n, int m) : in(n), out(m) {}
  std::size_t bytes() const override { return bytes_of(in) + bytes_of(out); }
  std::vector<Dual2<C>> in, out;
};

// Rows of `stride` doubles per node; all zero to start with (TapeProgram's conventions). The
// Hessian's tangents have their own rows only when its plan differs from the Jacobian's.
struct TapeBuffers {
  TapeBuffers(int nodes, int stride, bool separate_hessian_tangents, int packed_rows)
      : values(nodes),
        jacobian_tangents(static_cast<long>(nodes) * stride, 0.0),
        hessian_tangents(separate_hessian_tangents ? static_cast<long>(nodes) * stride : 0, 0.0),
        adjoints(nodes, 0.0),
        hessian_half(static_cast<long>(stride) * stride, 0.0),
        packed(packed_rows, 0.0) {}
  std::size_t bytes() const {
    return bytes_of(values) + bytes_of(jacobian_tangents) + bytes_of(hessian_tangents) +
           bytes_of(adjoints) + bytes_of(hessian_half) + bytes_of(packed);
  }
  // packed: a compiled tape's copy of the rows its reverse sweep reads (CompiledTape::packed).
  std::vector<double> values, jacobian_tangents, hessian_tangents, adjoints, hessian_half, packed;
};

class AdWorkspace : public FunctionWorkspace {
 public:
  std::unique_ptr<JacobianBuffers> jac;
  std::unique_ptr<HessianBuffers> hess;
  std::unique_ptr<TapeBuffers> tape;
  // The point whose values and tangents the tape's Jacobian buffers hold (when valid).
  std::vector<double> tangents_at;
  bool tangents_valid = false;

  std::size_t bytes() const override {
    return (jac ? jac->bytes() : 0) + (hess ? hess->bytes() : 0) + (tape ? tape->bytes() : 0) +
           bytes_of(tangents_at);
  }
};

template <class F>
class AdFunction final : public FunctionImpl {
 public:
  AdFunction(std::string name, int num_inputs, int num_outputs, F f, AdOptions options)
      : FunctionImpl(std::move(name), num_inputs, num_outputs), f_(std::move(f)) {
    if (num_inputs > kTracerMaxInputs) {
      throw InputError("function '" + name_ + "' has " + std::to_string(num_inputs) +
                       " inputs; automatic differentiation supports at most " +
                       std::to_string(kTracerMaxInputs));
    }
    trace();
    plan_jacobian();
    plan_hessian();
    if (options.tape) record_tape(options.compiled);
  }

  bool taped() const override { return tape_ != nullptr; }
  bool hessian_reuses_jacobian() const override { return tape_ != nullptr && shared_tangents_; }
  bool compiled() const override { return compiled_ != nullptr; }
  // A compiled tape's memo: [filled flag, z, values, packed rows].
  int memo_size() const override {
    return compiled_ == nullptr ? 0 : 1 + num_inputs_ + tape_->size() + compiled_->packed;
  }
  void jacobian_keeping(FunctionWorkspace& ws, const double* z, double* out, double* jac,
                        double* memo) const override {
    if (compiled_ != nullptr) memo[0] = 0.0;
    jacobian_into(ws, z, out, jac, compiled_ != nullptr ? memo : nullptr);
  }
  void hessian_from(FunctionWorkspace& ws, const double* z, const double* weights, double* hess,
                    const double* memo) const override {
    if (compiled_ == nullptr || memo[0] != 1.0 ||
        std::memcmp(z, memo + 1, sizeof(double) * num_inputs_) != 0) {
      hessian(ws, z, weights, hess);
      return;
    }
    const double* values = memo + 1 + num_inputs_;
    TapeBuffers& b = *static_cast<AdWorkspace&>(ws).tape;
    compiled_->hessian(values, values + tape_->size(), weights, b.adjoints.data(),
                       b.hessian_half.data());
    extract_hessian(b.hessian_half.data(), hess);
  }
  std::string tape_source(const std::string& name) const override {
    if (tape_ == nullptr || !shared_tangents_) return {};
    return compiled_tape_source(*tape_, tape_jacobian_, tape_stride_, name);
  }

  std::unique_ptr<FunctionWorkspace> make_workspace() const override {
    auto ws = std::make_unique<AdWorkspace>();
    const int n = num_inputs_, m = num_outputs_;
    if (!jac_columns_.empty()) {
      dispatch(jac_capacity_, [&](auto c) {
        ws->jac = std::make_unique<JacobianBuffersOf<decltype(c)::value>>(n, m);
      });
    }
    if (!hess_inputs_.empty()) {
      dispatch(hess_capacity_, [&](auto c) {
        ws->hess = std::make_unique<HessianBuffersOf<decltype(c)::value>>(n, m);
      });
    }
    if (tape_ != nullptr) {
      ws->tape = std::make_unique<TapeBuffers>(tape_->size(), tape_stride_, !shared_tangents_,
                                               compiled_ != nullptr ? compiled_->packed : 0);
      ws->tangents_at.resize(static_cast<std::size_t>(n));
    }
    return ws;
  }

  void eval(FunctionWorkspace&, const double* z, double* out) const override {
    std::fill(out, out + num_outputs_, 0.0);
    call<double>(z, out);
  }

  void jacobian(FunctionWorkspace& ws, const double* z, double* out, double* jac) const override {
    jacobian_into(ws, z, out, jac, nullptr);
  }

  void hessian(FunctionWorkspace& ws, const double* z, const double* weights,
               double* hess) const override {
    if (hess_inputs_.empty()) return;
    if (tape_ != nullptr && hessian_from_tape(static_cast<AdWorkspace&>(ws), z, weights, hess)) {
      return;
    }
    dispatch(hess_capacity_,
             [&](auto c) { hessian_with<decltype(c)::value>(ws, z, weights, hess); });
  }

 private:
  static constexpr int kHint = CapacityHint<F>::value;

  // The Jacobian from the tape where it applies, else by dual numbers. With a memo (compiled
  // tapes only) the tape's forward sweep fills it for hessian_from, and marks it filled.
  void jacobian_into(FunctionWorkspace& ws, const double* z, double* out, double* jac,
                     double* memo) const {
    if (jac_columns_.empty()) {
      eval(ws, z, out);
      return;
    }
    if (tape_ != nullptr && jacobian_from_tape(static_cast<AdWorkspace&>(ws), z, out, jac, memo)) {
      if (memo != nullptr) {
        std::copy(z, z + num_inputs_, memo + 1);
        memo[0] = 1.0;
      }
      return;
    }
    dispatch(jac_capacity_, [&](auto c) { jacobian_with<decltype(c)::value>(ws, z, out, jac); });
  }

  template <class Visitor>
  static void dispatch(int capacity, Visitor&& visit) {
    if constexpr (kHint > 0) {
      (void)capacity;
      visit(std::integral_constant<int, kHint>{});
    } else {
      with_capacity(capacity, visit);
    }
  }
  static int capacity_of(int n) { return kHint > 0 ? kHint : capacity_for(n); }

  template <class T>
  void call(const T* z, T* out) const {
    VecIn<T> zin(z, num_inputs_);
    VecOut<T> zout(out, num_outputs_);
    f_(zin, zout);
  }

  // Traces at several nominal points and unites the patterns. A point where the function throws
  // (outside its domain, say) is skipped; at least one must succeed.
  void trace() {
    const int n = num_inputs_, m = num_outputs_;
    std::vector<Dependencies> output_deps(m);
    std::vector<Dependencies> hessian_rows(n);
    std::vector<Tracer> in(n), out(m);
    std::vector<long> input_uses(n, 0);
    int traced = 0;
    std::string failure;
    for (int trial = 0; trial < 8 && traced < 3; ++trial) {
      HessianRecorder recorder(n);
      for (int i = 0; i < n; ++i) in[i] = Tracer(nominal_value(trial, i), i);
      std::fill(out.begin(), out.end(), Tracer());
      try {
        call<Tracer>(in.data(), out.data());
      } catch (const std::exception& e) {
        failure = e.what();
        continue;
      }
      ++traced;
      for (int i = 0; i < m; ++i) output_deps[i] |= out[i].deps;
      for (int i = 0; i < n; ++i) {
        hessian_rows[i] |= recorder.rows()[i];
        input_uses[i] += recorder.uses()[i];
      }
    }
    if (traced == 0) {
      throw InputError("function '" + name_ + "' threw at every point where its sparsity was " +
                       "traced: " + failure);
    }
    for (int i = 0; i < m; ++i) {
      for (int j = 0; j < n; ++j) {
        if (output_deps[i][j]) jacobian_pattern_.push_back({i, j});
      }
    }
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j <= i; ++j) {
        if (hessian_rows[i][j]) hessian_pattern_.push_back({i, j});
      }
    }
    hessian_input_uses_ = std::move(input_uses);
  }

  void plan_jacobian() {
    std::vector<int> slot(num_inputs_, -1);
    for (const auto& e : jacobian_pattern_) slot[e.col] = 0;
    for (int j = 0; j < num_inputs_; ++j) {
      if (slot[j] == 0) jac_columns_.push_back(j);
    }
    jac_capacity_ = capacity_of(static_cast<int>(jac_columns_.size()));
    const int chunks = (static_cast<int>(jac_columns_.size()) + jac_capacity_ - 1) / jac_capacity_;
    jac_entries_by_chunk_.assign(chunks, {});
    std::vector<int> position(num_inputs_, -1);
    for (int k = 0; k < static_cast<int>(jac_columns_.size()); ++k) position[jac_columns_[k]] = k;
    for (int e = 0; e < static_cast<int>(jacobian_pattern_.size()); ++e) {
      const int p = position[jacobian_pattern_[e].col];
      jac_entries_by_chunk_[p / jac_capacity_].push_back({e, p % jac_capacity_});
    }
  }

  // Hessian inputs are seeded all at once when they fit one second-order dual; otherwise in
  // passes over pairs of half-capacity chunks, each pass giving the blocks between its two chunks.
  // Inputs that take part in the most nonlinear operations get the first directions: a
  // second-order dual only works on the prefix of directions its value depends on, so the many
  // operations on those inputs alone stay cheap (the shuttle's mass matrix depends on the joint
  // angles only).
  void plan_hessian() {
    std::vector<bool> used(num_inputs_, false);
    for (const auto& e : hessian_pattern_) used[e.row] = used[e.col] = true;
    for (int j = 0; j < num_inputs_; ++j) {
      if (used[j]) hess_inputs_.push_back(j);
    }
    std::stable_sort(hess_inputs_.begin(), hess_inputs_.end(),
                     [&](int a, int b) { return hessian_input_uses_[a] > hessian_input_uses_[b]; });
    std::vector<int> slot(num_inputs_, -1);
    for (int k = 0; k < static_cast<int>(hess_inputs_.size()); ++k) slot[hess_inputs_[k]] = k;
    const int count = static_cast<int>(hess_inputs_.size());
    if (count == 0) return;
    hess_capacity_ = capacity_of(count);
    const int full = kHint > 0 ? kHint : kMaxHessianCapacity;
    const int chunk = count <= full ? full : full / 2;
    const int chunks = (count + chunk - 1) / chunk;
    auto pass_of = [&](int a, int b) {  // a <= b; chunk pairs in row-major order
      if (chunks == 1) return 0;
      if (a == b) b = a + 1 < chunks ? a + 1 : a - 1;
      if (a > b) std::swap(a, b);
      return a * chunks + b;
    };
    std::vector<int> pass_index(chunks * chunks, -1);
    for (int e = 0; e < static_cast<int>(hessian_pattern_.size()); ++e) {
      const int sr = slot[hessian_pattern_[e].row], sc = slot[hessian_pattern_[e].col];
      const int key = pass_of(std::min(sr / chunk, sc / chunk), std::max(sr / chunk, sc / chunk));
      if (pass_index[key] < 0) {
        pass_index[key] = static_cast<int>(hess_passes_.size());
        HessianPass pass;
        pass.first_chunk = chunks == 1 ? 0 : key / chunks;
        pass.second_chunk = chunks == 1 ? -1 : key % chunks;
        hess_passes_.push_back(pass);
      }
      HessianPass& pass = hess_passes_[pass_index[key]];
      auto local = [&](int s) {
        const int c = s / chunk;
        return c == pass.first_chunk ? s % chunk : chunk + s % chunk;
      };
      const int a = std::max(local(sr), local(sc)), b = std::min(local(sr), local(sc));
      pass.entries.push_back({e, a * (a + 1) / 2 + b});
    }
    hess_chunk_ = chunk;
  }

  // Records the tape at the first nominal point where the function does not throw. No tape when
  // the function reads plain values from its scalars or the tape would be too large.
  void record_tape(bool use_compiled) {
    const int n = num_inputs_, m = num_outputs_;
    for (int trial = 0; trial < 8; ++trial) {
      Tape tape;
      std::vector<TapeVar> in(n), out(m);
      {
        TapeRecorder recorder(tape);
        for (int i = 0; i < n; ++i) {
          in[i] = detail::record(TapeOp::kInput, nominal_value(trial, i), i);
        }
        try {
          call<TapeVar>(in.data(), out.data());
        } catch (const std::exception&) {
          continue;
        }
      }
      if (tape.opaque) return;
      auto program = std::make_shared<TapeProgram>(tape, in, out);
      std::vector<int> jacobian_directions = hess_inputs_;
      std::vector<char> taken(n, 0);
      for (int j : hess_inputs_) taken[j] = 1;
      for (int j : jac_columns_) {
        if (!taken[j]) jacobian_directions.push_back(j);
      }
      const int widest = static_cast<int>(jacobian_directions.size());
      if (widest > kMaxTapeWidth) return;
      tape_stride_ = capacity_for(widest);
      if (static_cast<long>(program->size()) * tape_stride_ > kMaxTapeEntries) return;
      tape_jacobian_ = program->plan(jacobian_directions);
      tape_hessian_ = program->plan(hess_inputs_);
      shared_tangents_ = jacobian_directions == hess_inputs_;
      tape_direction_.assign(n, -1);
      for (int d = 0; d < static_cast<int>(jacobian_directions.size()); ++d) {
        tape_direction_[jacobian_directions[d]] = d;
      }
      tape_ = std::move(program);
      if (use_compiled && shared_tangents_) {
        compiled_ = find_compiled_tape(tape_->fingerprint(tape_jacobian_, tape_stride_),
                                       tape_stride_, tape_->size());
      }
      return;
    }
  }

  // With a memo (compiled tapes only) the values and packed rows go to the memo instead of ws.
  bool jacobian_from_tape(AdWorkspace& ws, const double* z, double* out, double* jac,
                          double* memo = nullptr) const {
    bool ok = false;
    with_capacity(tape_stride_, [&](auto c) {
      constexpr int W = decltype(c)::value;
      TapeBuffers& b = *ws.tape;
      ws.tangents_valid = false;
      double* values = memo != nullptr ? memo + 1 + num_inputs_ : b.values.data();
      double* packed = memo != nullptr ? values + tape_->size() : b.packed.data();
      if (!forward_sweep<W>(tape_jacobian_, z, values, b.jacobian_tangents.data(), packed)) {
        return;
      }
      if (memo == nullptr) remember_tangents(ws, z);
      tape_->outputs(values, out);
      for (int e = 0; e < static_cast<int>(jacobian_pattern_.size()); ++e) {
        const int node = tape_->output_node(jacobian_pattern_[e].row);
        jac[e] = node < 0 ? 0.0
                          : b.jacobian_tangents[static_cast<long>(node) * W +
                                                tape_direction_[jacobian_pattern_[e].col]];
      }
      ok = true;
    });
    return ok;
  }

  // The tape's forward sweep with `plan`, compiled when it can be (then the plan is the shared
  // one, and the rows its reverse sweep reads are also copied to `packed`).
  template <int W>
  bool forward_sweep(const TapePlan& plan, const double* z, double* v, double* t,
                     double* packed) const {
    if (compiled_ == nullptr) return tape_->template forward<W>(z, v, &plan, t);
    compiled_->forward(z, v, t, packed);
    return tape_->guards_hold(v);
  }

  // The Hessian pattern's entries of H = G + G^T from one half G in rows of tape_stride_.
  void extract_hessian(const double* half, double* hess) const {
    const int w = tape_stride_;
    for (int e = 0; e < static_cast<int>(hessian_pattern_.size()); ++e) {
      const int r = tape_direction_[hessian_pattern_[e].row];
      const int c = tape_direction_[hessian_pattern_[e].col];
      hess[e] = half[r * w + c] + half[c * w + r];
    }
  }

  // With shared tangents the Jacobian's buffers hold z's values and tangents from now on.
  void remember_tangents(AdWorkspace& ws, const double* z) const {
    if (!shared_tangents_) return;
    std::copy(z, z + num_inputs_, ws.tangents_at.begin());
    ws.tangents_valid = true;
  }

  // Hessian directions are hess_inputs_ in order, which are also the Jacobian's leading ones. With
  // shared tangents, a Hessian at the point of the last Jacobian skips the forward sweep (points
  // compared bit for bit, so the result is the same either way).
  bool hessian_from_tape(AdWorkspace& ws, const double* z, const double* weights,
                         double* hess) const {
    bool ok = false;
    with_capacity(tape_stride_, [&](auto c) {
      constexpr int W = decltype(c)::value;
      TapeBuffers& b = *ws.tape;
      double* tangents = shared_tangents_ ? b.jacobian_tangents.data() : b.hessian_tangents.data();
      const bool reuse =
          ws.tangents_valid &&
          std::memcmp(z, ws.tangents_at.data(), sizeof(double) * ws.tangents_at.size()) == 0;
      if (!reuse) {
        ws.tangents_valid = false;
        if (!forward_sweep<W>(tape_hessian_, z, b.values.data(), tangents, b.packed.data())) {
          return;
        }
        remember_tangents(ws, z);
      }
      double* half = b.hessian_half.data();
      if (compiled_ != nullptr) {
        compiled_->hessian(b.values.data(), b.packed.data(), weights, b.adjoints.data(), half);
      } else {
        tape_->template hessian<W>(tape_hessian_, b.values.data(), tangents, weights,
                                   b.adjoints.data(), half);
      }
      extract_hessian(half, hess);
      ok = true;
    });
    return ok;
  }

  template <int C>
  void jacobian_with(FunctionWorkspace& ws, const double* z, double* out, double* jac) const {
    auto& buffers = static_cast<JacobianBuffersOf<C>&>(*static_cast<AdWorkspace&>(ws).jac);
    const int n = num_inputs_, m = num_outputs_;
    const int columns = static_cast<int>(jac_columns_.size());
    for (int chunk = 0; chunk * C < columns; ++chunk) {
      for (int i = 0; i < n; ++i) buffers.in[i] = Dual<C>(z[i]);
      for (int s = 0; s < C && chunk * C + s < columns; ++s) {
        buffers.in[jac_columns_[chunk * C + s]].d[s] = 1.0;
      }
      std::fill(buffers.out.begin(), buffers.out.end(), Dual<C>());
      call<Dual<C>>(buffers.in.data(), buffers.out.data());
      if (chunk == 0) {
        for (int i = 0; i < m; ++i) out[i] = buffers.out[i].v;
      }
      for (const auto& [entry, s] : jac_entries_by_chunk_[chunk]) {
        jac[entry] = buffers.out[jacobian_pattern_[entry].row].d[s];
      }
    }
  }

  template <int C>
  void hessian_with(FunctionWorkspace& ws, const double* z, const double* weights,
                    double* hess) const {
    auto& buffers = static_cast<HessianBuffersOf<C>&>(*static_cast<AdWorkspace&>(ws).hess);
    const int n = num_inputs_, m = num_outputs_;
    const int count = static_cast<int>(hess_inputs_.size());
    std::fill(hess, hess + hessian_pattern_.size(), 0.0);
    for (const HessianPass& pass : hess_passes_) {
      for (int i = 0; i < n; ++i) buffers.in[i] = Dual2<C>(z[i]);
      for (int part = 0; part < 2; ++part) {
        const int c = part == 0 ? pass.first_chunk : pass.second_chunk;
        if (c < 0) continue;
        for (int s = 0; s < hess_chunk_ && c * hess_chunk_ + s < count; ++s) {
          auto& input = buffers.in[hess_inputs_[c * hess_chunk_ + s]];
          input.g[part * hess_chunk_ + s] = 1.0;
          input.activate(part * hess_chunk_ + s);
        }
      }
      std::fill(buffers.out.begin(), buffers.out.end(), Dual2<C>());
      call<Dual2<C>>(buffers.in.data(), buffers.out.data());
      for (int i = 0; i < m; ++i) {
        const double w = weights[i];
        if (w == 0.0) continue;
        const auto& h = buffers.out[i].h;
        for (const auto& [entry, packed] : pass.entries) hess[entry] += w * h[packed];
      }
    }
  }

  struct ChunkEntry {
    int entry;
    int slot;
  };
  struct HessianPass {
    int first_chunk = 0;
    int second_chunk = -1;
    std::vector<ChunkEntry> entries;  // slot: index into the packed Hessian of this pass
  };

  F f_;
  std::vector<int> jac_columns_;
  int jac_capacity_ = 4;
  std::vector<std::vector<ChunkEntry>> jac_entries_by_chunk_;
  std::vector<long> hessian_input_uses_;  // per input, from the trace
  std::vector<int> hess_inputs_;          // in the order of their directions
  int hess_capacity_ = 4;
  int hess_chunk_ = kMaxHessianCapacity;
  std::vector<HessianPass> hess_passes_;
  std::shared_ptr<const TapeProgram> tape_;  // null: duals only
  TapePlan tape_jacobian_, tape_hessian_;
  std::vector<int> tape_direction_;  // per input: its direction in both plans, or -1
  int tape_stride_ = 4;              // doubles per node in the tape's rows
  // The Hessian's directions are the Jacobian's: one forward sweep serves both at a point.
  bool shared_tangents_ = false;
  const CompiledTape* compiled_ = nullptr;  // registered sweeps of tape_ with the shared plan
};

}  // namespace detail

// Wraps f, callable as f(const VecIn<T>&, VecOut<T>&) for every scalar type T, as a
// VectorFunction with n inputs and m outputs. `name` appears in error messages.
template <class F>
VectorFunction make_ad_function(std::string name, int num_inputs, int num_outputs, F f,
                                AdOptions options = {}) {
  if (num_inputs < 0 || num_outputs < 0) {
    throw InputError("function '" + name + "': negative input or output count");
  }
  return VectorFunction(std::make_shared<detail::AdFunction<std::decay_t<F>>>(
      std::move(name), num_inputs, num_outputs, std::move(f), options));
}

}  // namespace dcol::ad
