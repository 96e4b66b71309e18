// Parsing and compilation of expressions; see include/dcol/io/expression.hpp and
// docs/expressions.md.
//
// The parser lowers straight into a graph of value-numbered nodes: a node is created once per
// distinct (operation, operands, immediate), constant operands are folded as they appear, and
// a definition is simply the node its text lowers to, so every later use shares it. The
// program is the used part of that graph in creation order (which is topological), with
// registers reused once a value's last reader has run.
#include "dcol/io/expression.hpp"
#include "dcol/io/edit_distance.hpp"

#include <algorithm>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstring>
#include <string_view>
#include <system_error>

namespace dcol::io {

namespace detail {

struct ProgramDiagnostics {
  struct Node {
    Op op;
    int a;
    int b;
    double c;
    int part;    // index into parts: the text that first produced this node
    int offset;  // byte offset of its operator, function or name in that text
  };
  struct Part {
    ExpressionError::Origin origin;
    int index;
    std::string name;
    std::string text;
  };
  std::vector<Node> nodes;
  std::vector<char> used;
  std::vector<Part> parts;  // definitions, then outputs
  std::vector<int> definition_nodes;
  std::vector<int> output_nodes;
  std::vector<std::string> input_names;  // by slot
  std::vector<std::string> output_names;
};

}  // namespace detail

namespace {

using detail::Op;
using Origin = ExpressionError::Origin;

constexpr double kPi = 3.14159265358979323846;
// Bounds the parser's recursion so that hostile input cannot exhaust the stack.
constexpr int kMaxNesting = 200;
constexpr int kMaxListedNames = 40;

struct Function {
  const char* name;
  int arity;
  Op op;
  const char* signature;
};

constexpr Function kFunctions[] = {
    {"sin", 1, Op::kSin, "sin(x)"},          {"cos", 1, Op::kCos, "cos(x)"},
    {"tan", 1, Op::kTan, "tan(x)"},          {"asin", 1, Op::kAsin, "asin(x)"},
    {"acos", 1, Op::kAcos, "acos(x)"},       {"atan", 1, Op::kAtan, "atan(x)"},
    {"atan2", 2, Op::kAtan2, "atan2(y, x)"}, {"exp", 1, Op::kExp, "exp(x)"},
    {"log", 1, Op::kLog, "log(x)"},          {"sqrt", 1, Op::kSqrt, "sqrt(x)"},
    {"abs", 1, Op::kAbs, "abs(x)"},          {"min", 2, Op::kMin, "min(a, b)"},
    {"max", 2, Op::kMax, "max(a, b)"},       {"pow", 2, Op::kPow, "pow(a, b)"},
    {"sinh", 1, Op::kSinh, "sinh(x)"},       {"cosh", 1, Op::kCosh, "cosh(x)"},
    {"tanh", 1, Op::kTanh, "tanh(x)"},
};

const Function* find_function(std::string_view name) {
  for (const Function& f : kFunctions) {
    if (name == f.name) return &f;
  }
  return nullptr;
}

const char* function_name(Op op) {
  for (const Function& f : kFunctions) {
    if (f.op == op) return f.name;
  }
  return "?";
}

int arity(Op op) {
  switch (op) {
    case Op::kInput:
    case Op::kConstant:
      return 0;
    case Op::kAdd:
    case Op::kSub:
    case Op::kMul:
    case Op::kDiv:
    case Op::kPow:
    case Op::kAtan2:
    case Op::kMin:
    case Op::kMax:
      return 2;
    default:
      return 1;
  }
}

bool is_digit(char ch) {
  return ch >= '0' && ch <= '9';
}
bool is_name_start(char ch) {
  return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || ch == '_';
}
bool is_name_char(char ch) {
  return is_name_start(ch) || is_digit(ch);
}
bool is_space(char ch) {
  return ch == ' ' || ch == '\t' || ch == '\n' || ch == '\r' || ch == '\f' || ch == '\v';
}

bool is_identifier(const std::string& name) {
  if (name.empty() || !is_name_start(name[0])) return false;
  return std::all_of(name.begin(), name.end(), is_name_char);
}

// Control characters (a NUL would cut what() short) shown as '?'; tabs kept for alignment.
char printable(char ch) {
  const auto u = static_cast<unsigned char>(ch);
  return (u < 0x20 && ch != '\t') || u == 0x7F ? '?' : ch;
}

std::string printable(std::string s) {
  for (char& ch : s) ch = printable(ch);
  return s;
}

// Shortest text that reads back as the same double.
std::string format_number(double x) {
  if (std::isnan(x)) return "nan";  // the sign of a NaN means nothing to a reader
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), x);
  return std::string(buffer, result.ptr);
}

// A text is multi-line when a line break precedes its last visible character; a trailing
// newline (as YAML block scalars leave) does not count.
bool is_multiline(const std::string& text) {
  const std::size_t last = text.find_last_not_of(" \t\n\r\f\v");
  return last != std::string::npos && text.find('\n') < last;
}

struct Position {
  int line;
  int column;
};

Position position_of(const std::string& text, std::size_t offset) {
  Position p{1, 1};
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    const auto ch = static_cast<unsigned char>(text[i]);
    if (ch == '\n') {
      ++p.line;
      p.column = 1;
    } else if ((ch & 0xC0) != 0x80) {  // count characters, not UTF-8 continuation bytes
      ++p.column;
    }
  }
  return p;
}

std::string at(const std::string& text, std::size_t offset) {
  const Position p = position_of(text, offset);
  if (is_multiline(text)) {
    return "at line " + std::to_string(p.line) + ", column " + std::to_string(p.column);
  }
  return "at column " + std::to_string(p.column);
}

std::string part_label(Origin origin, int index, const std::string& name) {
  switch (origin) {
    case Origin::kDefinition:
      return "definition '" + name + "'";
    case Origin::kOutput:
      return name.empty() ? "output " + std::to_string(index) : "output '" + name + "'";
    case Origin::kDeclaration:
      break;
  }
  return "";
}

// The offending line of `text`, and under it a caret at `column` (tabs kept, so that the caret
// lines up wherever the tab stops are).
std::string caret_display(const std::string& text, int line, int column) {
  std::size_t begin = 0;
  for (int l = 1; l < line; ++l) {
    const std::size_t next = text.find('\n', begin);
    if (next == std::string::npos) break;
    begin = next + 1;
  }
  std::size_t end = text.find('\n', begin);
  if (end == std::string::npos) end = text.size();
  std::string shown = text.substr(begin, end - begin);
  shown.erase(std::remove(shown.begin(), shown.end(), '\r'), shown.end());
  for (char& ch : shown) ch = printable(ch);
  std::string caret;
  int characters = 0;
  for (char ch : shown) {
    if (characters >= column - 1) break;
    if ((static_cast<unsigned char>(ch) & 0xC0) == 0x80) continue;
    caret += ch == '\t' ? '\t' : ' ';
    ++characters;
  }
  caret.append(static_cast<std::size_t>(std::max(0, column - 1 - characters)), ' ');
  return "\n  " + shown + "\n  " + caret + "^";
}

std::string compose(Origin origin, int index, const std::string& name,
                    const std::string& expression, int line, int column,
                    const std::string& reason) {
  const std::string label = part_label(origin, index, name);
  std::string message = label.empty() ? reason : label + ": " + reason;
  if (column > 0) message += caret_display(expression, line, column);
  return message;
}

std::string lower(std::string s) {
  for (char& ch : s) {
    if (ch >= 'A' && ch <= 'Z') ch = static_cast<char>(ch - 'A' + 'a');
  }
  return s;
}

// The nearest candidate, if near enough to be a plausible typo; the first of equals wins.
std::string nearest(const std::string& name, const std::vector<std::string>& candidates) {
  const std::string folded = lower(name);
  for (const std::string& c : candidates) {
    if (lower(c) == folded) return c;
  }
  const int limit = std::max(1, static_cast<int>(name.size()) / 3);
  std::string best;
  int best_distance = limit + 1;
  for (const std::string& c : candidates) {
    const int d = edit_distance(name, c);
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  return best;
}

std::string list_names(const std::vector<std::string>& names) {
  std::string s;
  const int shown = std::min(static_cast<int>(names.size()), kMaxListedNames);
  for (int i = 0; i < shown; ++i) {
    if (i > 0) s += ", ";
    s += names[i];
  }
  if (static_cast<int>(names.size()) > shown) {
    s += ", ... (" + std::to_string(names.size() - shown) + " more)";
  }
  return s;
}

std::vector<std::string> function_names() {
  std::vector<std::string> names;
  for (const Function& f : kFunctions) names.emplace_back(f.name);
  return names;
}

double fold(Op op, double a, double b, double c) {
  double result = 0.0;
  detail::apply(op, a, b, c, result);
  return result;
}

bool is_small_integer(double e) {
  return std::isfinite(e) && e == std::trunc(e) && std::abs(e) <= detail::kMaxIntegerPower;
}

// The value-numbered graph that texts lower into.
class Graph {
 public:
  using Node = detail::ProgramDiagnostics::Node;

  std::vector<Node> nodes;
  int part = 0;  // the text being lowered, recorded in new nodes

  int constant(double v, int offset) { return make(Op::kConstant, -1, -1, v, offset); }
  int input(int slot, int offset) { return make(Op::kInput, slot, -1, 0.0, offset); }

  int unary(Op op, int a, int offset) {
    if (is_constant(a)) return constant(fold(op, value(a), value(a), 0.0), offset);
    if (op == Op::kNeg && nodes[a].op == Op::kNeg) return nodes[a].a;
    return make(op, a, -1, 0.0, offset);
  }

  // kAdd, kSub, kMul, kDiv, kAtan2, kMin, kMax. Constant operands become immediates, and the
  // identities x+0, x-0, x*1, x/1 and x*(-1) = -x (all exact) are applied.
  int binary(Op op, int a, int b, int offset) {
    const bool ca = is_constant(a), cb = is_constant(b);
    if (ca && cb) return constant(fold(op, value(a), value(b), 0.0), offset);
    switch (op) {
      case Op::kAdd:
        if (ca) return add_constant(b, value(a), offset);
        if (cb) return add_constant(a, value(b), offset);
        break;
      case Op::kSub:
        if (cb) return add_constant(a, -value(b), offset);
        if (ca) {
          return value(a) == 0.0 ? unary(Op::kNeg, b, offset)
                                 : make(Op::kCSub, b, -1, value(a), offset);
        }
        break;
      case Op::kMul:
        if (ca) return scale(b, value(a), offset);
        if (cb) return scale(a, value(b), offset);
        break;
      case Op::kDiv:
        if (cb) {
          const double v = value(b);
          if (v == 1.0) return a;
          if (v == -1.0) return unary(Op::kNeg, a, offset);
          return make(Op::kDivC, a, -1, v, offset);
        }
        if (ca) return make(Op::kCDiv, b, -1, value(a), offset);
        break;
      default:
        break;
    }
    // Addition and multiplication commute exactly, also in their derivatives.
    if ((op == Op::kAdd || op == Op::kMul) && b < a) std::swap(a, b);
    return make(op, a, b, 0.0, offset);
  }

  // Folded exactly as the program would compute it with a variable base, so that folding never
  // changes a value.
  int power(int a, int b, int offset) {
    if (is_constant(b)) {
      const double e = value(b);
      if (is_small_integer(e)) {
        if (e == 0.0) return constant(1.0, offset);
        if (is_constant(a)) return constant(fold(Op::kPowInt, value(a), value(a), e), offset);
        if (e == 1.0) return a;
        return make(Op::kPowInt, a, -1, e, offset);
      }
      if (is_constant(a)) return constant(fold(Op::kPowC, value(a), value(a), e), offset);
      return make(Op::kPowC, a, -1, e, offset);
    }
    if (is_constant(a)) return make(Op::kCPow, b, -1, value(a), offset);
    return make(Op::kPow, a, b, 0.0, offset);
  }

 private:
  struct Key {
    Op op;
    int a;
    int b;
    std::uint64_t c;
    bool operator==(const Key& o) const { return op == o.op && a == o.a && b == o.b && c == o.c; }
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const {
      std::uint64_t h = k.c * 0x9E3779B97F4A7C15ull;
      h ^= (static_cast<std::uint64_t>(static_cast<std::uint32_t>(k.a)) << 32 |
            static_cast<std::uint32_t>(k.b)) +
           0x632BE59BD9B4E019ull + (h << 6) + (h >> 2);
      h ^= static_cast<std::uint64_t>(k.op) * 0xC2B2AE3D27D4EB4Full;
      return static_cast<std::size_t>(h ^ (h >> 29));
    }
  };

  bool is_constant(int n) const { return nodes[n].op == Op::kConstant; }
  double value(int n) const { return nodes[n].c; }

  int add_constant(int x, double v, int offset) {
    if (v == 0.0) return x;
    return make(Op::kAddC, x, -1, v, offset);
  }
  int scale(int x, double v, int offset) {
    if (v == 1.0) return x;
    if (v == -1.0) return unary(Op::kNeg, x, offset);
    return make(Op::kMulC, x, -1, v, offset);
  }

  int make(Op op, int a, int b, double c, int offset) {
    std::uint64_t bits;
    std::memcpy(&bits, &c, sizeof bits);
    const int id = static_cast<int>(nodes.size());
    const auto [it, inserted] = index_.try_emplace(Key{op, a, b, bits}, id);
    if (!inserted) return it->second;
    nodes.push_back({op, a, b, c, part, offset});
    return id;
  }

  std::unordered_map<Key, int, KeyHash> index_;
};

// What a text may refer to.
struct Scope {
  const std::unordered_map<std::string, detail::Symbol>& symbols;
  const std::vector<std::string>& input_names;  // by slot
  const std::vector<int>& input_order;
  const std::vector<std::string>& constant_names;
  const std::vector<double>& constant_values;
  const std::vector<std::string>& definition_names;
  const std::vector<int>& definition_nodes;
};

// The text being parsed and how to name it in errors.
struct Part {
  Origin origin;
  int index;
  const std::string& name;
  const std::string& text;
  int visible_definitions;  // definitions [0, visible_definitions) may be used
};

enum class Tok {
  kEnd,
  kNumber,
  kName,
  kPlus,
  kMinus,
  kStar,
  kSlash,
  kCaret,
  kLParen,
  kRParen,
  kComma
};

struct Token {
  Tok kind = Tok::kEnd;
  std::size_t offset = 0;
  std::size_t length = 0;
  double number = 0.0;
};

// Recursive descent, one token of lookahead, lexing on demand so that errors come out in text
// order:
//   expression := term (('+' | '-') term)*
//   term       := unary (('*' | '/') unary)*
//   unary      := ('+' | '-') unary | power
//   power      := primary ('^' unary)?
//   primary    := number | name | name '(' arguments ')' | '(' expression ')'
class Parser {
 public:
  Parser(const Scope& scope, const Part& part, Graph& graph)
      : scope_(scope), part_(part), text_(part.text), graph_(graph) {}

  int parse() {
    advance();
    if (token_.kind == Tok::kEnd) fail_without_position("the expression is empty");
    const int value = parse_expression();
    if (token_.kind != Tok::kEnd) {
      const std::size_t o = token_.offset;
      switch (token_.kind) {
        case Tok::kRParen:
          fail(o, "unmatched ')' " + at(text_, o));
        case Tok::kComma:
          fail(o, "unexpected ',' " + at(text_, o) + " (commas separate function arguments)");
        default:
          fail(o, "expected an operator or the end of the expression " + at(text_, o) + ", found " +
                      describe(token_) + " (multiplication needs an explicit '*')");
      }
    }
    return value;
  }

 private:
  class NestingGuard {
   public:
    NestingGuard(Parser& p, std::size_t offset) : p_(p) {
      if (++p_.depth_ > kMaxNesting) {
        p_.fail(offset, "the expression is nested too deeply " + at(p_.text_, offset) +
                            " (more than " + std::to_string(kMaxNesting) + " levels)");
      }
    }
    ~NestingGuard() { --p_.depth_; }
    NestingGuard(const NestingGuard&) = delete;
    NestingGuard& operator=(const NestingGuard&) = delete;

   private:
    Parser& p_;
  };

  [[noreturn]] void fail(std::size_t offset, const std::string& reason) const {
    const Position p = position_of(text_, offset);
    throw ExpressionError(part_.origin, part_.index, part_.name, text_, p.line, p.column, reason);
  }
  [[noreturn]] void fail_without_position(const std::string& reason) const {
    throw ExpressionError(part_.origin, part_.index, part_.name, text_, 0, 0, reason);
  }

  std::string lexeme(const Token& t) const { return text_.substr(t.offset, t.length); }

  std::string describe(const Token& t) const {
    switch (t.kind) {
      case Tok::kEnd:
        return "the end of the expression";
      case Tok::kNumber:
        return "number '" + lexeme(t) + "'";
      case Tok::kName:
        return "name '" + lexeme(t) + "'";
      default:
        return "'" + lexeme(t) + "'";
    }
  }

  // The character at `offset` as it should appear in a message: whole if it is printable
  // (UTF-8 sequences included), by code otherwise.
  std::string describe_character(std::size_t offset) const {
    const auto ch = static_cast<unsigned char>(text_[offset]);
    if (ch >= 0x20 && ch < 0x7F) return "'" + std::string(1, static_cast<char>(ch)) + "'";
    if (ch >= 0xC0) {
      std::size_t end = offset + 1;
      while (end < text_.size() && end < offset + 4 &&
             (static_cast<unsigned char>(text_[end]) & 0xC0) == 0x80) {
        ++end;
      }
      return "'" + text_.substr(offset, end - offset) + "'";
    }
    char code[8];
    const auto r = std::to_chars(code, code + sizeof(code), static_cast<unsigned>(ch), 16);
    return "(byte 0x" + std::string(code, r.ptr) + ")";
  }

  void advance() {
    std::size_t i = pos_;
    const std::size_t n = text_.size();
    while (i < n && is_space(text_[i])) ++i;
    token_ = Token{};
    token_.offset = i;
    if (i == n) {
      // The end is placed just after the last token, where whatever is missing belongs.
      token_.offset = pos_;
      return;
    }
    const char ch = text_[i];
    if (is_digit(ch) || (ch == '.' && i + 1 < n && is_digit(text_[i + 1]))) {
      lex_number(i);
      return;
    }
    if (is_name_start(ch)) {
      std::size_t j = i + 1;
      while (j < n && is_name_char(text_[j])) ++j;
      token_.kind = Tok::kName;
      token_.length = j - i;
      pos_ = j;
      return;
    }
    switch (ch) {
      case '+':
        token_.kind = Tok::kPlus;
        break;
      case '-':
        token_.kind = Tok::kMinus;
        break;
      case '*':
        token_.kind = Tok::kStar;
        break;
      case '/':
        token_.kind = Tok::kSlash;
        break;
      case '^':
        token_.kind = Tok::kCaret;
        break;
      case '(':
        token_.kind = Tok::kLParen;
        break;
      case ')':
        token_.kind = Tok::kRParen;
        break;
      case ',':
        token_.kind = Tok::kComma;
        break;
      default:
        fail(i, "unexpected character " + describe_character(i) + " " + at(text_, i));
    }
    token_.length = 1;
    pos_ = i + 1;
  }

  // digits ['.' digits] [('e' | 'E') ['+' | '-'] digits], or '.' digits [...]
  void lex_number(std::size_t i) {
    const std::size_t n = text_.size();
    std::size_t j = i;
    int integer_digits = 0, leading_fraction_zeros = 0;
    bool nonzero_seen = false;
    for (; j < n && is_digit(text_[j]); ++j) {
      nonzero_seen = nonzero_seen || text_[j] != '0';
      if (nonzero_seen) ++integer_digits;
    }
    if (j < n && text_[j] == '.') {
      for (++j; j < n && is_digit(text_[j]); ++j) {
        if (!nonzero_seen && text_[j] == '0') ++leading_fraction_zeros;
        nonzero_seen = nonzero_seen || text_[j] != '0';
      }
    }
    long exponent = 0;
    if (j < n && (text_[j] == 'e' || text_[j] == 'E')) {
      std::size_t k = j + 1;
      const bool negative = k < n && text_[k] == '-';
      if (k < n && (text_[k] == '+' || text_[k] == '-')) ++k;
      if (k == n || !is_digit(text_[k])) {
        fail(i, "malformed number '" + text_.substr(i, k - i) + "' " + at(text_, i) +
                    ": expected digits after '" + text_[j] + "'");
      }
      for (; k < n && is_digit(text_[k]); ++k) {
        if (exponent < 100000) exponent = exponent * 10 + (text_[k] - '0');
      }
      if (negative) exponent = -exponent;
      j = k;
    }
    double value = 0.0;
    const auto result = std::from_chars(text_.data() + i, text_.data() + j, value);
    if (result.ec == std::errc::result_out_of_range) {
      // Out of range either way; the decimal magnitude tells overflow from underflow, and a
      // number too small for a double is zero.
      const long magnitude =
          exponent + (integer_digits > 0 ? integer_digits : -leading_fraction_zeros);
      if (magnitude > 0) {
        fail(i, "number '" + text_.substr(i, j - i) + "' " + at(text_, i) +
                    " is too large for double precision");
      }
      value = 0.0;
    }
    token_.kind = Tok::kNumber;
    token_.length = j - i;
    token_.number = value;
    pos_ = j;
  }

  int parse_expression() {
    int lhs = parse_term();
    while (token_.kind == Tok::kPlus || token_.kind == Tok::kMinus) {
      const Op op = token_.kind == Tok::kPlus ? Op::kAdd : Op::kSub;
      const auto offset = static_cast<int>(token_.offset);
      advance();
      lhs = graph_.binary(op, lhs, parse_term(), offset);
    }
    return lhs;
  }

  int parse_term() {
    int lhs = parse_unary();
    while (token_.kind == Tok::kStar || token_.kind == Tok::kSlash) {
      const Op op = token_.kind == Tok::kStar ? Op::kMul : Op::kDiv;
      const std::size_t offset = token_.offset;
      advance();
      if (op == Op::kMul && token_.kind == Tok::kStar && token_.offset == offset + 1) {
        fail(offset, "'**' " + at(text_, offset) + " is not an operator; write '^' for powers");
      }
      lhs = graph_.binary(op, lhs, parse_unary(), static_cast<int>(offset));
    }
    return lhs;
  }

  int parse_unary() {
    NestingGuard guard(*this, token_.offset);
    if (token_.kind == Tok::kPlus) {
      advance();
      return parse_unary();
    }
    if (token_.kind == Tok::kMinus) {
      const auto offset = static_cast<int>(token_.offset);
      advance();
      return graph_.unary(Op::kNeg, parse_unary(), offset);
    }
    return parse_power();
  }

  int parse_power() {
    const int base = parse_primary();
    if (token_.kind != Tok::kCaret) return base;
    const auto offset = static_cast<int>(token_.offset);
    advance();
    return graph_.power(base, parse_unary(), offset);
  }

  int parse_primary() {
    const std::size_t offset = token_.offset;
    switch (token_.kind) {
      case Tok::kNumber: {
        const double v = token_.number;
        advance();
        return graph_.constant(v, static_cast<int>(offset));
      }
      case Tok::kName: {
        const std::string name = lexeme(token_);
        advance();
        if (token_.kind == Tok::kLParen) return parse_call(name, offset);
        return resolve(name, offset);
      }
      case Tok::kLParen: {
        advance();
        const int value = parse_expression();
        if (token_.kind != Tok::kRParen) {
          fail(token_.offset, "expected ')' " + at(text_, token_.offset) + ", found " +
                                  describe(token_) + " (to close the '(' " + at(text_, offset) +
                                  ")");
        }
        advance();
        return value;
      }
      default:
        fail(offset, "expected a number, a name or '(' " + at(text_, offset) + ", found " +
                         describe(token_));
    }
  }

  int parse_call(const std::string& name, std::size_t offset) {
    const Function* f = find_function(name);
    if (f == nullptr) {
      if (name == "pi" || scope_.symbols.count(name) != 0) {
        fail(offset, "'" + name + "' " + at(text_, offset) +
                         " is not a function; known functions: " + list_names(function_names()));
      }
      const std::string suggestion = nearest(name, function_names());
      fail(offset, "unknown function '" + name + "' " + at(text_, offset) +
                       (suggestion.empty() ? "" : " (did you mean '" + suggestion + "'?)") +
                       "; known functions: " + list_names(function_names()));
    }
    advance();  // '('
    int args[2] = {-1, -1};
    int count = 0;
    if (token_.kind != Tok::kRParen) {
      for (;;) {
        const int value = parse_expression();
        if (count < 2) args[count] = value;
        ++count;
        if (token_.kind == Tok::kComma) {
          advance();
          continue;
        }
        if (token_.kind == Tok::kRParen) break;
        fail(token_.offset, "expected ',' or ')' " + at(text_, token_.offset) +
                                " in the arguments of '" + name + "', found " + describe(token_));
      }
    }
    advance();  // ')'
    if (count != f->arity) {
      fail(offset, std::string("function ") + f->signature + " " + at(text_, offset) + " takes " +
                       std::to_string(f->arity) + (f->arity == 1 ? " argument" : " arguments") +
                       ", got " + std::to_string(count));
    }
    const auto o = static_cast<int>(offset);
    if (f->arity == 1) return graph_.unary(f->op, args[0], o);
    if (f->op == Op::kPow) return graph_.power(args[0], args[1], o);
    return graph_.binary(f->op, args[0], args[1], o);
  }

  std::vector<std::string> visible_names() const {
    std::vector<std::string> names;
    for (int slot : scope_.input_order) names.push_back(scope_.input_names[slot]);
    names.insert(names.end(), scope_.constant_names.begin(), scope_.constant_names.end());
    names.insert(names.end(), scope_.definition_names.begin(),
                 scope_.definition_names.begin() + part_.visible_definitions);
    names.emplace_back("pi");
    return names;
  }

  int resolve(const std::string& name, std::size_t offset) {
    const auto o = static_cast<int>(offset);
    if (name == "pi") return graph_.constant(kPi, o);
    const auto it = scope_.symbols.find(name);
    if (it == scope_.symbols.end()) {
      if (const Function* f = find_function(name)) {
        fail(offset, "function '" + name + "' " + at(text_, offset) +
                         " needs its arguments in parentheses: " + f->signature);
      }
      const std::vector<std::string> known = visible_names();
      const std::string suggestion = nearest(name, known);
      fail(offset, "unknown name '" + name + "' " + at(text_, offset) +
                       (suggestion.empty() ? "" : " (did you mean '" + suggestion + "'?)") +
                       "; known names: " + list_names(known));
    }
    const detail::Symbol& s = it->second;
    switch (s.kind) {
      case detail::Symbol::Kind::kInput:
        return graph_.input(s.index, o);
      case detail::Symbol::Kind::kConstant:
        return graph_.constant(scope_.constant_values[s.index], o);
      case detail::Symbol::Kind::kDefinition:
        break;
    }
    if (s.index >= part_.visible_definitions) {
      if (part_.origin == Origin::kDefinition && s.index == part_.index) {
        fail(offset, "definition '" + name + "' refers to itself " + at(text_, offset));
      }
      fail(offset, "'" + name + "' " + at(text_, offset) + " is defined after '" + part_.name +
                       "'; a definition may use only inputs, constants and earlier definitions");
    }
    return scope_.definition_nodes[s.index];
  }

  const Scope& scope_;
  const Part& part_;
  const std::string& text_;
  Graph& graph_;
  Token token_;
  std::size_t pos_ = 0;
  int depth_ = 0;
};

std::string describe_operation(const detail::ProgramDiagnostics::Node& node,
                               const std::vector<double>& values) {
  const auto operand = [](double x) {
    return x < 0 || std::signbit(x) ? "(" + format_number(x) + ")" : format_number(x);
  };
  const double a = node.a >= 0 && arity(node.op) > 0 ? values[node.a] : 0.0;
  const double b = arity(node.op) == 2 ? values[node.b] : 0.0;
  const auto infix = [&](const std::string& x, const char* op, const std::string& y) {
    return x + " " + op + " " + y;
  };
  switch (node.op) {
    case Op::kInput:
    case Op::kConstant:
      return "the constant subexpression (" + format_number(node.c) + ")";
    case Op::kAdd:
      return infix(operand(a), "+", operand(b));
    case Op::kSub:
      return infix(operand(a), "-", operand(b));
    case Op::kMul:
      return infix(operand(a), "*", operand(b));
    case Op::kDiv:
      return infix(operand(a), "/", operand(b));
    case Op::kAddC:
      return infix(operand(a), "+", operand(node.c));
    case Op::kCSub:
      return infix(operand(node.c), "-", operand(a));
    case Op::kMulC:
      return infix(operand(a), "*", operand(node.c));
    case Op::kDivC:
      return infix(operand(a), "/", operand(node.c));
    case Op::kCDiv:
      return infix(operand(node.c), "/", operand(a));
    case Op::kNeg:
      return "-" + operand(a);
    case Op::kPowInt:
    case Op::kPowC:
      return infix(operand(a), "^", operand(node.c));
    case Op::kCPow:
      return infix(operand(node.c), "^", operand(a));
    case Op::kPow:
      return infix(operand(a), "^", operand(b));
    case Op::kAtan2:
    case Op::kMin:
    case Op::kMax:
      return std::string(function_name(node.op)) + "(" + format_number(a) + ", " +
             format_number(b) + ")";
    default:
      return std::string(function_name(node.op)) + "(" + format_number(a) + ")";
  }
}

}  // namespace

ExpressionError::ExpressionError(Origin origin, int index, std::string name, std::string expression,
                                 int line, int column, std::string reason)
    : InputError(compose(origin, index, name, expression, line, column, reason)),
      origin_(origin),
      index_(index),
      name_(std::move(name)),
      expression_(std::move(expression)),
      line_(line),
      column_(column),
      reason_(std::move(reason)) {}

namespace {

[[noreturn]] void declaration_error(const std::string& name, const std::string& reason) {
  throw ExpressionError(Origin::kDeclaration, -1, name, "", 0, 0, reason);
}

}  // namespace

ExpressionCompiler::ExpressionCompiler(int num_inputs) : num_inputs_(num_inputs) {
  if (num_inputs < 0) {
    declaration_error(
        "", "the number of inputs must not be negative, got " + std::to_string(num_inputs));
  }
  inputs_.assign(num_inputs, "");
}

void ExpressionCompiler::declare(const std::string& name, detail::Symbol symbol) {
  if (!is_identifier(name)) {
    declaration_error(name, "'" + printable(name) +
                                "' is not a valid name: a name starts with a letter or '_' and "
                                "continues with letters, digits or '_'");
  }
  if (name == "pi") declaration_error(name, "'pi' is reserved for the built-in constant");
  if (const Function* f = find_function(name)) {
    declaration_error(name, "'" + name + "' is reserved for the built-in function " + f->signature);
  }
  const auto it = symbols_.find(name);
  if (it != symbols_.end()) {
    std::string as;
    switch (it->second.kind) {
      case detail::Symbol::Kind::kInput:
        as = "an input (slot " + std::to_string(it->second.index) + ")";
        break;
      case detail::Symbol::Kind::kConstant:
        as = "a constant";
        break;
      case detail::Symbol::Kind::kDefinition:
        as = "a definition";
        break;
    }
    declaration_error(name, "duplicate name '" + name + "': already declared as " + as);
  }
  symbols_.emplace(name, symbol);
}

void ExpressionCompiler::add_input(const std::string& name, int slot) {
  if (slot < 0 || slot >= num_inputs_) {
    declaration_error(name, "input '" + name + "': slot " + std::to_string(slot) +
                                " is out of range; the slots are 0 to " +
                                std::to_string(num_inputs_ - 1));
  }
  if (!inputs_[slot].empty()) {
    declaration_error(name, "input '" + name + "': slot " + std::to_string(slot) +
                                " is already named '" + inputs_[slot] + "'");
  }
  declare(name, {detail::Symbol::Kind::kInput, slot});
  inputs_[slot] = name;
  input_order_.push_back(slot);
}

void ExpressionCompiler::add_constant(const std::string& name, double value) {
  if (!std::isfinite(value)) {
    declaration_error(name, "constant '" + name + "' must be finite, got " + format_number(value));
  }
  declare(name, {detail::Symbol::Kind::kConstant, static_cast<int>(constant_values_.size())});
  constant_names_.push_back(name);
  constant_values_.push_back(value);
}

void ExpressionCompiler::add_definition(const std::string& name, const std::string& text) {
  declare(name, {detail::Symbol::Kind::kDefinition, static_cast<int>(definition_names_.size())});
  definition_names_.push_back(name);
  definition_texts_.push_back(text);
}

ExpressionProgram ExpressionCompiler::compile(const std::vector<std::string>& texts,
                                              const std::vector<std::string>& names) const {
  if (!names.empty() && names.size() != texts.size()) {
    declaration_error("", "got " + std::to_string(names.size()) + " output names for " +
                              std::to_string(texts.size()) + " output expressions");
  }
  auto diagnostics = std::make_shared<detail::ProgramDiagnostics>();
  const int num_definitions = static_cast<int>(definition_names_.size());
  const int num_outputs = static_cast<int>(texts.size());
  diagnostics->output_names = names.empty() ? std::vector<std::string>(texts.size()) : names;
  diagnostics->input_names = inputs_;

  Graph graph;
  std::vector<int>& definition_nodes = diagnostics->definition_nodes;
  definition_nodes.assign(num_definitions, -1);
  const Scope scope{symbols_,         inputs_,           input_order_,    constant_names_,
                    constant_values_, definition_names_, definition_nodes};
  for (int k = 0; k < num_definitions; ++k) {
    graph.part = k;
    const Part part{Origin::kDefinition, k, definition_names_[k], definition_texts_[k], k};
    definition_nodes[k] = Parser(scope, part, graph).parse();
    diagnostics->parts.push_back({Origin::kDefinition, k, part.name, part.text});
  }
  std::vector<int>& output_nodes = diagnostics->output_nodes;
  for (int k = 0; k < num_outputs; ++k) {
    graph.part = num_definitions + k;
    const std::string& name = diagnostics->output_names[k];
    const Part part{Origin::kOutput, k, name, texts[k], num_definitions};
    output_nodes.push_back(Parser(scope, part, graph).parse());
    diagnostics->parts.push_back({Origin::kOutput, k, name, texts[k]});
  }

  const auto& nodes = graph.nodes;
  const int n = static_cast<int>(nodes.size());
  std::vector<char>& used = diagnostics->used;
  used.assign(n, 0);
  for (int node : output_nodes) used[node] = 1;
  for (int i = n - 1; i >= 0; --i) {
    if (!used[i]) continue;
    if (arity(nodes[i].op) >= 1) used[nodes[i].a] = 1;
    if (arity(nodes[i].op) == 2) used[nodes[i].b] = 1;
  }

  // A register is free again once the last instruction reading it has run; outputs stay live
  // to the end, where they are copied out.
  std::vector<int> last_use(n, -1);
  for (int i = 0; i < n; ++i) {
    if (!used[i]) continue;
    if (arity(nodes[i].op) >= 1) last_use[nodes[i].a] = i;
    if (arity(nodes[i].op) == 2) last_use[nodes[i].b] = i;
  }
  for (int node : output_nodes) last_use[node] = INT_MAX;

  auto code = std::make_shared<detail::ProgramCode>();
  code->num_inputs = num_inputs_;
  std::vector<int> reg(n, -1);
  std::vector<int> free_registers;
  int num_registers = 0;
  for (int i = 0; i < n; ++i) {
    if (!used[i]) continue;
    const auto& node = nodes[i];
    const int k = arity(node.op);
    const int ra = k >= 1 ? reg[node.a] : (node.op == Op::kInput ? node.a : 0);
    const int rb = k == 2 ? reg[node.b] : ra;
    // The first operand is released before the result is placed and the second after, so that
    // the result may overwrite its first operand in place but never its second alone (see
    // detail::apply).
    if (k >= 1 && last_use[node.a] == i) free_registers.push_back(reg[node.a]);
    int r;
    if (free_registers.empty()) {
      r = num_registers++;
    } else {
      r = free_registers.back();
      free_registers.pop_back();
    }
    if (k == 2 && node.b != node.a && last_use[node.b] == i) free_registers.push_back(reg[node.b]);
    reg[i] = r;
    code->code.push_back({node.op, r, ra, rb, node.c});
  }
  code->num_registers = num_registers;
  for (int node : output_nodes) code->outputs.push_back(reg[node]);

  diagnostics->nodes = nodes;
  return ExpressionProgram(std::move(code), std::move(diagnostics));
}

const std::vector<std::string>& ExpressionProgram::output_names() const {
  return diagnostics_->output_names;
}

std::string ExpressionProgram::NonFinite::message() const {
  std::string where;
  switch (kind) {
    case Kind::kInput:
      where = "input '" + name + "'";
      break;
    case Kind::kDefinition:
      where = "definition '" + name + "'";
      break;
    case Kind::kOutput:
      where = name.empty() ? "output " + std::to_string(index) : "output '" + name + "'";
      break;
  }
  return where + " is " + format_number(value) + (cause.empty() ? "" : ": " + cause);
}

std::optional<ExpressionProgram::NonFinite> ExpressionProgram::diagnose(
    const Eigen::Ref<const VectorXd>& point) const {
  if (point.size() != num_inputs()) {
    throw InputError("expression program: diagnose expects " + std::to_string(num_inputs()) +
                     " inputs, got " + std::to_string(point.size()));
  }
  const detail::ProgramDiagnostics& d = *diagnostics_;
  const int n = static_cast<int>(d.nodes.size());
  std::vector<double> values(n, 0.0);
  std::vector<char> slot_used(num_inputs(), 0);
  for (int i = 0; i < n; ++i) {
    if (!d.used[i]) continue;
    const auto& node = d.nodes[i];
    switch (node.op) {
      case Op::kInput:
        values[i] = point[node.a];
        slot_used[node.a] = 1;
        break;
      case Op::kConstant:
        values[i] = node.c;
        break;
      default:
        values[i] = fold(node.op, values[node.a],
                         arity(node.op) == 2 ? values[node.b] : values[node.a], node.c);
    }
  }

  // The root cause within the computation of `target`: the first node, in evaluation order,
  // that is non-finite although its operands are finite.
  const auto cause_of = [&](int target) {
    std::vector<char> cone(target + 1, 0);
    cone[target] = 1;
    for (int i = target; i >= 0; --i) {
      if (!cone[i]) continue;
      if (arity(d.nodes[i].op) >= 1) cone[d.nodes[i].a] = 1;
      if (arity(d.nodes[i].op) == 2) cone[d.nodes[i].b] = 1;
    }
    for (int i = 0; i <= target; ++i) {
      if (!cone[i] || std::isfinite(values[i])) continue;
      const auto& node = d.nodes[i];
      const int k = arity(node.op);
      if ((k >= 1 && !std::isfinite(values[node.a])) ||
          (k == 2 && !std::isfinite(values[node.b]))) {
        continue;
      }
      const auto& part = d.parts[node.part];
      return describe_operation(node, values) + " " + at(part.text, node.offset) + " of " +
             part_label(part.origin, part.index, part.name);
    }
    return std::string();
  };

  for (int slot = 0; slot < num_inputs(); ++slot) {
    if (slot_used[slot] && !std::isfinite(point[slot])) {
      return NonFinite{NonFinite::Kind::kInput, slot, d.input_names[slot], point[slot], ""};
    }
  }
  for (int k = 0; k < static_cast<int>(d.definition_nodes.size()); ++k) {
    const int node = d.definition_nodes[k];
    if (d.used[node] && !std::isfinite(values[node])) {
      return NonFinite{NonFinite::Kind::kDefinition, k, d.parts[k].name, values[node],
                       cause_of(node)};
    }
  }
  for (int k = 0; k < static_cast<int>(d.output_nodes.size()); ++k) {
    const int node = d.output_nodes[k];
    if (!std::isfinite(values[node])) {
      return NonFinite{NonFinite::Kind::kOutput, k, d.output_names[k], values[node],
                       cause_of(node)};
    }
  }
  return std::nullopt;
}

}  // namespace dcol::io
