// Compiled tapes (compiled_tape.hpp): the registry, and the writer of a program's sweeps as C++.
// The writer follows TapeProgram::forward and ::hessian (tape_program.cpp) case by case, so that
// the compiled sweeps compute the same operations in the same order.
#include "dcol/ad/compiled_tape.hpp"

#include <cmath>
#include <cstdio>
#include <deque>
#include <mutex>
#include <sstream>
#include <vector>

#include "dcol/ad/tape_ops.hpp"

namespace dcol::ad {
namespace {

struct Registry {
  std::mutex mutex;
  std::deque<CompiledTape> tapes;  // found tapes are handed out by address
};

Registry& registry() {
  static Registry instance;
  return instance;
}

const char* op_name(TapeOp op) {
  switch (op) {
    case TapeOp::kInput:
      return "kInput";
    case TapeOp::kAdd:
      return "kAdd";
    case TapeOp::kSub:
      return "kSub";
    case TapeOp::kNeg:
      return "kNeg";
    case TapeOp::kMul:
      return "kMul";
    case TapeOp::kDiv:
      return "kDiv";
    case TapeOp::kAddConst:
      return "kAddConst";
    case TapeOp::kMulConst:
      return "kMulConst";
    case TapeOp::kConstMinus:
      return "kConstMinus";
    case TapeOp::kConstDiv:
      return "kConstDiv";
    case TapeOp::kSin:
      return "kSin";
    case TapeOp::kCos:
      return "kCos";
    case TapeOp::kTan:
      return "kTan";
    case TapeOp::kAsin:
      return "kAsin";
    case TapeOp::kAcos:
      return "kAcos";
    case TapeOp::kAtan:
      return "kAtan";
    case TapeOp::kSinh:
      return "kSinh";
    case TapeOp::kCosh:
      return "kCosh";
    case TapeOp::kTanh:
      return "kTanh";
    case TapeOp::kExp:
      return "kExp";
    case TapeOp::kLog:
      return "kLog";
    case TapeOp::kSqrt:
      return "kSqrt";
    case TapeOp::kAbs:
      return "kAbs";
    case TapeOp::kFloor:
      return "kFloor";
    case TapeOp::kCeil:
      return "kCeil";
    case TapeOp::kPowConst:
      return "kPowConst";
    case TapeOp::kConstPow:
      return "kConstPow";
    case TapeOp::kPow:
      return "kPow";
    case TapeOp::kAtan2:
      return "kAtan2";
  }
  return "kInput";
}

// An exact C++ literal of x (hexadecimal floating point), in parentheses.
std::string literal(double x) {
  if (std::isnan(x)) return "(std::numeric_limits<double>::quiet_NaN())";
  if (std::isinf(x)) {
    return x > 0 ? "(std::numeric_limits<double>::infinity())"
                 : "(-std::numeric_limits<double>::infinity())";
  }
  char text[64];
  std::snprintf(text, sizeof text, "(%a)", x);
  return text;
}

class SourceWriter {
 public:
  SourceWriter(const TapeProgram& program, const TapePlan& plan, int width)
      : program_(program), plan_(plan), width_(width), packed_at_(program.size(), -1) {
    const std::vector<TapeNode>& nodes = program.nodes();
    for (const TapeNode& n : nodes) {
      if (n.op == TapeOp::kInput || !tape_nonlinear(n.op)) continue;
      for (int operand : {n.a, n.b}) {
        if (operand >= 0 && moves(operand)) packed_at_[operand] = 0;
      }
    }
    for (int k = 0; k < program.size(); ++k) {
      if (packed_at_[k] < 0) continue;
      packed_at_[k] = packed_;
      packed_ += plan.end[k] - plan.begin[k];
    }
  }

  std::string write(const std::string& name) {
    const std::uint64_t fingerprint = program_.fingerprint(plan_, width_);
    out_ << "// The compiled sweeps of the tape of " << name << ":\n// " << program_.size()
         << " nodes, " << plan_.width << " directions in rows of " << width_ << ", fingerprint "
         << fingerprint << ".\n"
         << "// Written by dcol::ad::compiled_tape_source; do not edit, write it again when the\n"
         << "// function changes (a stale file is never used, see dcol/ad/compiled_tape.hpp).\n"
         << "#include <cmath>\n#include <limits>\n\n"
         << "#include \"dcol/ad/compiled_tape.hpp\"\n#include \"dcol/ad/tape_ops.hpp\"\n"
         << "#include \"dcol/core/vector_clones.hpp\"\n\n"
         << "// clang-format off\nnamespace {\n\n"
         << "using dcol::ad::TapeNode;\nusing dcol::ad::TapeOp;\nusing dcol::ad::TapePartials;\n"
         << "using dcol::ad::tape_partials;\nusing dcol::ad::tape_value;\n\n";
    forward();
    hessian();
    out_ << "const dcol::ad::CompiledTapeRegistration registration({" << fingerprint << "ull, "
         << kCompiledTapeFormat << ", " << width_ << ", " << program_.size() << ", " << packed_
         << ", &forward, &hessian});\n\n"
         << "}  // namespace\n// clang-format on\n";
    return out_.str();
  }

 private:
  int row(int node) const { return node * width_; }
  bool moves(int k) const { return plan_.lo[k] < plan_.hi[k]; }

  // The node as a local constant. GCC evaluates pow with a known exponent or base (and log of a
  // known base) in its own rounding, so those constants are read through unfolded().
  std::string node_literal(const TapeNode& n) const {
    const bool fold_safe = n.op != TapeOp::kPowConst && n.op != TapeOp::kConstPow;
    const std::string c = fold_safe ? literal(n.c) : "dcol::ad::unfolded(" + literal(n.c) + ")";
    return std::string(fold_safe ? "static constexpr" : "const") +
           " TapeNode n{TapeOp::" + op_name(n.op) + ", " + std::to_string(n.a) + ", " +
           std::to_string(n.b) + ", " + c + "};";
  }

  // t[k's row] = expression over k's chunks; `expression` uses i for the position in the row.
  // A row the reverse sweep reads is also copied to the packed rows.
  void tangent_row(int k, const std::string& expression) {
    if (!moves(k)) return;
    out_ << "  for (int i = " << plan_.begin[k] << "; i < " << plan_.end[k] << "; ++i) t[" << row(k)
         << " + i] = " << expression << ";\n";
    pack(k);
  }
  void pack(int k) {
    if (packed_at_[k] < 0) return;
    out_ << "  for (int i = " << plan_.begin[k] << "; i < " << plan_.end[k] << "; ++i) packed["
         << packed_at_[k] - plan_.begin[k] << " + i] = t[" << row(k) << " + i];\n";
  }
  // Position i of node p's row in the packed rows.
  std::string packed_of(int p, const char* i) const {
    return "packed[" + std::to_string(packed_at_[p] - plan_.begin[p]) + " + " + i + "]";
  }
  std::string t_of(int node) const { return "t[" + std::to_string(row(node)) + " + i]"; }
  static std::string v_of(int node) { return "v[" + std::to_string(node) + "]"; }

  void forward() {
    out_ << "DCOL_VECTOR_CLONES void forward(const double* __restrict z, double* __restrict v, "
            "double* __restrict t, double* __restrict packed) {\n";
    const std::vector<TapeNode>& nodes = program_.nodes();
    for (int k = 0; k < program_.size(); ++k) {
      const TapeNode& n = nodes[k];
      const std::string value = "  " + v_of(k) + " = ";
      switch (n.op) {
        case TapeOp::kInput:
          out_ << value << "z[" << n.a << "];\n";
          if (moves(k)) {
            out_ << "  t[" << row(k) + plan_.direction_of_node[k] << "] = 1.0;\n";
            pack(k);
          }
          break;
        case TapeOp::kAdd:
          out_ << value << v_of(n.a) << " + " << v_of(n.b) << ";\n";
          tangent_row(k, t_of(n.a) + " + " + t_of(n.b));
          break;
        case TapeOp::kSub:
          out_ << value << v_of(n.a) << " - " << v_of(n.b) << ";\n";
          tangent_row(k, t_of(n.a) + " - " + t_of(n.b));
          break;
        case TapeOp::kMul:
          out_ << value << v_of(n.a) << " * " << v_of(n.b) << ";\n";
          tangent_row(k, v_of(n.b) + " * " + t_of(n.a) + " + " + v_of(n.a) + " * " + t_of(n.b));
          break;
        case TapeOp::kAddConst:
          out_ << value << v_of(n.a) << " + " << literal(n.c) << ";\n";
          tangent_row(k, t_of(n.a));
          break;
        case TapeOp::kMulConst:
          out_ << value << v_of(n.a) << " * " << literal(n.c) << ";\n";
          tangent_row(k, literal(n.c) + " * " + t_of(n.a));
          break;
        case TapeOp::kSin:
        case TapeOp::kCos: {
          const bool sine = n.op == TapeOp::kSin;
          if (!moves(k)) {
            out_ << value << (sine ? "std::sin(" : "std::cos(") << v_of(n.a) << ");\n";
            break;
          }
          out_ << "  {\n  const double sine = std::sin(" << v_of(n.a) << "), cosine = std::cos("
               << v_of(n.a) << ");\n"
               << value << (sine ? "sine" : "cosine") << ";\n";
          tangent_row(k, std::string(sine ? "cosine" : "(-sine)") + " * " + t_of(n.a));
          out_ << "  }\n";
          break;
        }
        default: {
          out_ << "  {\n  " << node_literal(n) << "\n" << value << "tape_value(n, v);\n";
          if (moves(k)) {
            out_ << "  const TapePartials d = tape_partials(n, v, " << k << ");\n";
            if (n.a < 0) {
              tangent_row(k, "d.b * " + t_of(n.b));
            } else if (n.b < 0) {
              tangent_row(k, "d.a * " + t_of(n.a));
            } else {
              tangent_row(k, "d.a * " + t_of(n.a) + " + d.b * " + t_of(n.b));
            }
          }
          out_ << "  }\n";
        }
      }
    }
    out_ << "}\n\n";
  }

  // half += s * t_p t_q^T over p's range and q's chunks, s given as an expression.
  void outer(const std::string& s, int p, int q) {
    if (!moves(p) || !moves(q)) return;
    out_ << "    {\n    const double s = " << s << ";\n"
         << "    if (s != 0.0) {\n"
         << "      for (int i = " << plan_.lo[p] << "; i < " << plan_.hi[p] << "; ++i) {\n"
         << "        const double si = s * " << packed_of(p, "i") << ";\n"
         << "        for (int j = " << plan_.begin[q] << "; j < " << plan_.end[q]
         << "; ++j) half[i * " << width_ << " + j] += si * " << packed_of(q, "j") << ";\n"
         << "      }\n    }\n    }\n";
  }

  void hessian() {
    out_ << "DCOL_VECTOR_CLONES void hessian(const double* __restrict v, const double* __restrict "
            "packed, const double* __restrict weights, double* __restrict abar, double* "
            "__restrict half) {\n"
         << "  for (int k = 0; k < " << program_.size() << "; ++k) abar[k] = 0.0;\n"
         << "  for (int i = 0; i < " << width_ * width_ << "; ++i) half[i] = 0.0;\n";
    for (int i = 0; i < program_.num_outputs(); ++i) {
      if (program_.output_node(i) >= 0) {
        out_ << "  abar[" << program_.output_node(i) << "] += weights[" << i << "];\n";
      }
    }
    const std::vector<TapeNode>& nodes = program_.nodes();
    for (int k = program_.size() - 1; k >= 0; --k) {
      const TapeNode& n = nodes[k];
      if (n.op == TapeOp::kInput || n.op == TapeOp::kFloor || n.op == TapeOp::kCeil) continue;
      const std::string a = "abar[" + std::to_string(n.a) + "]";
      const std::string b = "abar[" + std::to_string(n.b) + "]";
      out_ << "  if (const double az = abar[" << k << "]; az != 0.0) {\n";
      switch (n.op) {
        case TapeOp::kAdd:
          out_ << "    " << a << " += az;\n    " << b << " += az;\n";
          break;
        case TapeOp::kSub:
          out_ << "    " << a << " += az;\n    " << b << " -= az;\n";
          break;
        case TapeOp::kAddConst:
          out_ << "    " << a << " += az;\n";
          break;
        case TapeOp::kMulConst:
          out_ << "    " << a << " += az * " << literal(n.c) << ";\n";
          break;
        case TapeOp::kNeg:
        case TapeOp::kConstMinus:
          out_ << "    " << a << " -= az;\n";
          break;
        case TapeOp::kMul:
          out_ << "    " << a << " += az * " << v_of(n.b) << ";\n    " << b << " += az * "
               << v_of(n.a) << ";\n";
          outer("az", n.a, n.b);
          break;
        default:
          out_ << "    " << node_literal(n) << "\n"
               << "    const TapePartials d = tape_partials(n, v, " << k << ");\n";
          if (n.a >= 0) out_ << "    " << a << " += az * d.a;\n";
          if (n.b >= 0) out_ << "    " << b << " += az * d.b;\n";
          if (!tape_nonlinear(n.op)) break;
          if (n.a >= 0) outer("0.5 * az * d.aa", n.a, n.a);
          if (n.b >= 0) outer("0.5 * az * d.bb", n.b, n.b);
          if (n.a >= 0 && n.b >= 0) outer("az * d.ab", n.a, n.b);
      }
      out_ << "  }\n";
    }
    out_ << "}\n\n";
  }

  const TapeProgram& program_;
  const TapePlan& plan_;
  int width_;
  std::vector<int> packed_at_;  // per node: its row's first chunk in the packed rows, or -1
  int packed_ = 0;
  std::ostringstream out_;
};

}  // namespace

void register_compiled_tape(const CompiledTape& tape) {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  r.tapes.push_back(tape);
}

const CompiledTape* find_compiled_tape(std::uint64_t fingerprint, int width, int nodes) {
  Registry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  for (const CompiledTape& tape : r.tapes) {
    if (tape.fingerprint == fingerprint && tape.format == kCompiledTapeFormat &&
        tape.width == width && tape.nodes == nodes) {
      return &tape;
    }
  }
  return nullptr;
}

double unfolded(double c) {
  return c;
}

std::string compiled_tape_source(const TapeProgram& program, const TapePlan& plan, int width,
                                 const std::string& name) {
  return SourceWriter(program, plan, width).write(name);
}

}  // namespace dcol::ad
