// The expression language of problem files: arithmetic on named inputs, constants and
// definitions, compiled once into a flat program that evaluates for any scalar type.
//
// An ExpressionCompiler holds the symbols: inputs (each names one slot of the input vector),
// named constants, and an ordered list of named definitions, each of which may use inputs,
// constants and earlier definitions. compile() turns output expressions into an
// ExpressionProgram: a straight-line instruction list over a register file, with constant
// subexpressions folded, common subexpressions (every definition among them) computed once per
// evaluation, and integer powers expanded into products so that their derivatives stay exact.
// The same program evaluates for double, Dual<N>, Dual2<N> and Tracer, and is itself the functor
// make_ad_function expects:
//
//   ExpressionCompiler c(2);
//   c.add_input("x", 0);
//   c.add_input("v", 1);
//   c.add_constant("g", 9.81);
//   c.add_definition("a", "-g*sin(x)");
//   ExpressionProgram p = c.compile({"v", "a"}, {"xdot", "vdot"});
//   ad::VectorFunction f = ad::make_ad_function("pendulum", p.num_inputs(), p.num_outputs(), p);
//
// Errors are ExpressionError (an InputError) carrying the part of the input at fault and the
// 1-based line and column within its text; the message has them too, with the text and a caret.
// The language itself is described in docs/expressions.md.
#pragma once

#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "dcol/core/error.hpp"
#include "dcol/core/types.hpp"

namespace dcol::io {

class ExpressionError : public InputError {
 public:
  // Which part of the input is at fault: a declaration (add_input, add_constant,
  // add_definition's name, compile's arguments), a definition's text or an output's text.
  enum class Origin { kDeclaration, kDefinition, kOutput };

  // `reason` is one line saying what is wrong and where ("expected ')' at column 12, found end
  // of expression"); what() adds the part's name in front and, when there is a position, the
  // offending line of the text with a caret under the column.
  ExpressionError(Origin origin, int index, std::string name, std::string expression, int line,
                  int column, std::string reason);

  Origin origin() const { return origin_; }
  // The definition's or output's position in declaration order; -1 for declarations.
  int index() const { return index_; }
  // The symbol, definition or output concerned (an output's name may be empty).
  const std::string& name() const { return name_; }
  // The full text of the expression at fault; empty for declarations.
  const std::string& expression() const { return expression_; }
  // 1-based line and column (counted in characters) within expression(); 0 when the error has
  // no position. Single-line texts have line 1.
  int line() const { return line_; }
  int column() const { return column_; }
  const std::string& reason() const { return reason_; }

 private:
  Origin origin_;
  int index_;
  std::string name_;
  std::string expression_;
  int line_;
  int column_;
  std::string reason_;
};

namespace detail {

// Instructions of a compiled program. Operands a and b are registers; c is an immediate.
enum class Op : std::uint8_t {
  kInput,     // dst = inputs[a]
  kConstant,  // dst = c
  kAdd,
  kSub,
  kMul,
  kDiv,
  kAddC,    // a + c
  kCSub,    // c - a
  kMulC,    // a * c
  kDivC,    // a / c
  kCDiv,    // c / a
  kNeg,     // -a
  kPowInt,  // a ^ c with c a small integer, by repeated multiplication
  kPowC,    // a ^ c
  kCPow,    // c ^ a
  kPow,     // a ^ b
  kSin,
  kCos,
  kTan,
  kAsin,
  kAcos,
  kAtan,
  kExp,
  kLog,
  kSqrt,
  kAbs,
  kSinh,
  kCosh,
  kTanh,
  kAtan2,  // atan2(a, b)
  kMin,
  kMax,
};

struct Instruction {
  Op op;
  std::int32_t dst;
  std::int32_t a;
  std::int32_t b;  // equal to a for one-argument operations
  double c;
};

// Exponents this large or smaller in magnitude become products rather than pow().
constexpr int kMaxIntegerPower = 64;

// x^n by squaring; exact derivatives everywhere, including at x = 0.
template <class T>
T integer_power(const T& x, int n) {
  if (n == 0) return T(1.0);
  if (n < 0) return 1.0 / integer_power(x, -n);
  if (n == 1) return x;
  if (n == 2) return x * x;
  const T half = integer_power(x, n / 2);
  return n % 2 == 0 ? half * half : half * half * x;
}

// The one definition of every computing operation, shared by evaluation, constant folding and
// diagnosis so that all three agree to the last bit. The result is written in place: `out` may
// be the same object as `a` (then also as `b` when a and b are one object), never `b` alone.
// Working in place spares the copies of large scalars (Dual2<32> is 4 kB) that returning by
// value would cost.
template <class T>
void apply(Op op, const T& a, const T& b, double c, T& out) {
  using std::abs;
  using std::acos;
  using std::asin;
  using std::atan;
  using std::atan2;
  using std::cos;
  using std::cosh;
  using std::exp;
  using std::log;
  using std::max;
  using std::min;
  using std::pow;
  using std::sin;
  using std::sinh;
  using std::sqrt;
  using std::tan;
  using std::tanh;
  const auto load_a = [&] {
    if (&out != &a) out = a;
  };
  switch (op) {
    case Op::kAdd:
      load_a();
      out += b;
      return;
    case Op::kSub:
      load_a();
      out -= b;
      return;
    case Op::kMul:
      load_a();
      out *= b;
      return;
    case Op::kDiv:
      load_a();
      out /= b;
      return;
    case Op::kAddC:
      load_a();
      out += c;
      return;
    case Op::kCSub:
      out = c - a;
      return;
    case Op::kMulC:
      load_a();
      out *= c;
      return;
    case Op::kDivC:
      load_a();
      out /= c;
      return;
    case Op::kCDiv:
      out = c / a;
      return;
    case Op::kNeg:
      out = -a;
      return;
    case Op::kPowInt:
      if (c == 2.0) {
        load_a();
        out *= a;
      } else {
        out = integer_power(a, static_cast<int>(c));
      }
      return;
    case Op::kPowC:
      out = pow(a, c);
      return;
    case Op::kCPow:
      out = pow(c, a);
      return;
    case Op::kPow:
      out = pow(a, b);
      return;
    case Op::kSin:
      out = sin(a);
      return;
    case Op::kCos:
      out = cos(a);
      return;
    case Op::kTan:
      out = tan(a);
      return;
    case Op::kAsin:
      out = asin(a);
      return;
    case Op::kAcos:
      out = acos(a);
      return;
    case Op::kAtan:
      out = atan(a);
      return;
    case Op::kExp:
      out = exp(a);
      return;
    case Op::kLog:
      out = log(a);
      return;
    case Op::kSqrt:
      out = sqrt(a);
      return;
    case Op::kAbs:
      out = abs(a);
      return;
    case Op::kSinh:
      out = sinh(a);
      return;
    case Op::kCosh:
      out = cosh(a);
      return;
    case Op::kTanh:
      out = tanh(a);
      return;
    case Op::kAtan2:
      out = atan2(a, b);
      return;
    case Op::kMin:
      out = min(a, b);
      return;
    case Op::kMax:
      out = max(a, b);
      return;
    case Op::kInput:
    case Op::kConstant:
      return;  // loaded by the evaluator, never applied
  }
}

struct ProgramCode {
  int num_inputs = 0;
  int num_registers = 0;
  std::vector<Instruction> code;
  std::vector<std::int32_t> outputs;  // the register holding each output at the end
};

struct ProgramDiagnostics;

struct Symbol {
  enum class Kind { kInput, kConstant, kDefinition };
  Kind kind;
  int index;  // into the compiler's inputs, constants or definitions
};

}  // namespace detail

// A compiled set of output expressions. Immutable and cheap to copy (copies share the code);
// safe to evaluate from several threads at once.
class ExpressionProgram {
 public:
  // Where a non-finite value first appears at a point, for error messages.
  struct NonFinite {
    enum class Kind { kInput, kDefinition, kOutput };
    Kind kind;
    int index;         // input slot, definition index or output index
    std::string name;  // of that input, definition or output (an output's may be empty)
    double value;      // NaN or +-Inf
    // The first operation within the computation of that value whose arguments are finite and
    // whose result is not, with its location, e.g. "log(-0.5) at column 7 of definition 'rho'";
    // empty when the value is a non-finite input.
    std::string cause;
    // One line, e.g. "definition 'rho' is nan: log(-0.5) at column 7 of definition 'rho'".
    std::string message() const;
  };

  ExpressionProgram() = default;

  bool valid() const { return code_ != nullptr; }
  int num_inputs() const { return code_->num_inputs; }
  int num_outputs() const { return static_cast<int>(code_->outputs.size()); }
  // The size of the register array evaluate() needs.
  int num_registers() const { return code_->num_registers; }
  int num_instructions() const { return static_cast<int>(code_->code.size()); }
  const std::vector<std::string>& output_names() const;

  // inputs[num_inputs()], outputs[num_outputs()], registers[num_registers()]; registers is
  // scratch owned by the caller and may be reused across calls and programs. Allocates nothing.
  template <class T>
  void evaluate(const T* inputs, T* outputs, T* registers) const;

  // The make_ad_function signature. Scratch is a per-thread, per-type register array that
  // grows to the largest program evaluated on that thread and is then reused.
  template <class T>
  void operator()(const VecIn<T>& z, VecOut<T>& out) const;

  // Evaluates in double at `point` and reports the first non-finite input the outputs use, else
  // the first non-finite definition they use (in declaration order), else the first non-finite
  // output; nullopt if all are finite. For error messages, not for the hot path: it allocates.
  std::optional<NonFinite> diagnose(const Eigen::Ref<const VectorXd>& point) const;

 private:
  friend class ExpressionCompiler;
  ExpressionProgram(std::shared_ptr<const detail::ProgramCode> code,
                    std::shared_ptr<const detail::ProgramDiagnostics> diagnostics)
      : code_(std::move(code)), diagnostics_(std::move(diagnostics)) {}

  std::shared_ptr<const detail::ProgramCode> code_;
  std::shared_ptr<const detail::ProgramDiagnostics> diagnostics_;
};

// Declares the symbols expressions may use and compiles output expressions against them.
// Names are identifiers ([A-Za-z_][A-Za-z0-9_]*), unique across inputs, constants and
// definitions, and may not be a built-in function or `pi`. Declaration errors throw at once;
// errors in expression texts (definitions included) throw from compile().
class ExpressionCompiler {
 public:
  // Programs read an input vector of this size; inputs name some or all of its slots.
  explicit ExpressionCompiler(int num_inputs);

  void add_input(const std::string& name, int slot);
  // value must be finite.
  void add_constant(const std::string& name, double value);
  // The text may use inputs, constants and definitions added before this one.
  void add_definition(const std::string& name, const std::string& text);

  // One output per text, named by `names` (empty, or one name per text) in messages and
  // diagnoses. Every definition is checked, whether or not the outputs use it; those unused are
  // left out of the program. May be called any number of times.
  ExpressionProgram compile(const std::vector<std::string>& texts,
                            const std::vector<std::string>& names = {}) const;

  int num_inputs() const { return num_inputs_; }

 private:
  void declare(const std::string& name, detail::Symbol symbol);

  int num_inputs_;
  std::vector<std::string> inputs_;  // slot -> name, empty where unnamed
  std::vector<int> input_order_;     // slots in declaration order
  std::vector<std::string> constant_names_;
  std::vector<double> constant_values_;
  std::vector<std::string> definition_names_;
  std::vector<std::string> definition_texts_;
  std::unordered_map<std::string, detail::Symbol> symbols_;
};

template <class T>
void ExpressionProgram::evaluate(const T* inputs, T* outputs, T* registers) const {
  const detail::ProgramCode& p = *code_;
  for (const detail::Instruction& ins : p.code) {
    switch (ins.op) {
      case detail::Op::kInput:
        registers[ins.dst] = inputs[ins.a];
        break;
      case detail::Op::kConstant:
        registers[ins.dst] = T(ins.c);
        break;
      default:
        detail::apply(ins.op, registers[ins.a], registers[ins.b], ins.c, registers[ins.dst]);
    }
  }
  const std::size_t m = p.outputs.size();
  for (std::size_t k = 0; k < m; ++k) outputs[k] = registers[p.outputs[k]];
}

template <class T>
void ExpressionProgram::operator()(const VecIn<T>& z, VecOut<T>& out) const {
  if (z.size() != num_inputs() || out.size() != num_outputs()) {
    throw InputError("expression program: expected " + std::to_string(num_inputs()) +
                     " inputs and " + std::to_string(num_outputs()) + " outputs, got " +
                     std::to_string(z.size()) + " and " + std::to_string(out.size()));
  }
  thread_local std::vector<T> registers;
  if (registers.size() < static_cast<std::size_t>(num_registers())) {
    registers.resize(num_registers());
  }
  evaluate(z.data(), out.data(), registers.data());
}

}  // namespace dcol::io
