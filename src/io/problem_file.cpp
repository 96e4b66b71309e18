// The problem-file parser. The schema (docs/problem_files.md) is walked top-down: every map's
// keys are checked against the keys that level accepts, every value's type and shape against what
// the key needs, and every error is thrown at the position of the node at fault (the parent's for
// a missing key). yaml-cpp stays in this file; the rest of dcol sees ocp::Problem and options.
#include "dcol/io/problem_file.hpp"
#include "dcol/io/edit_distance.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <utility>
#include <variant>

#include "dcol/ad/function.hpp"
#include "dcol/io/expression.hpp"
#include "dcol/io/model_registry.hpp"
#include "dcol/solution/writers.hpp"
#include "dcol/transcription/scheme.hpp"

namespace dcol::io {

std::string FileLocation::str() const {
  if (line <= 0) return path;
  return path + ":" + std::to_string(line) + ":" + std::to_string(column);
}

ProblemFileError::ProblemFileError(FileLocation where, std::string reason, std::string excerpt)
    : InputError(where.str() + ": " + reason + (excerpt.empty() ? "" : "\n" + excerpt)),
      where_(std::move(where)),
      reason_(std::move(reason)) {}

nlp::IpoptValue ipopt_value(const std::string& text) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const long i = std::strtol(begin, &end, 10);
  if (!text.empty() && end == begin + text.size() && errno == 0 && i >= INT_MIN && i <= INT_MAX) {
    return static_cast<int>(i);
  }
  errno = 0;
  const double d = std::strtod(begin, &end);
  if (!text.empty() && end == begin + text.size() && errno == 0 && std::isfinite(d)) return d;
  return text;
}

std::string fnv1a64_hex(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

namespace {

namespace fs = std::filesystem;
using transcription::Scheme;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kDefaultIntervals = 20;
constexpr int kMaxIntervals = 100000;
constexpr int kMaxSamplesPerInterval = 1000;

// ---- Keys of each level of the schema -------------------------------------------------------

const std::vector<std::string> kTopLevelKeys = {
    "name",       "description",     "model", "constants", "parameters", "phases",
    "linkages",   "objective_scale", "grid",  "guess",     "seed",       "solver",
    "refinement", "continuation",    "sweep", "output"};
// Extension points: a new top-level key goes into kTopLevelKeys, gets a list of its own keys like
// those below, is parsed in Parser::parse_route() (or in build_stage() when stages may replace it)
// into a field of ProblemFile, is documented in docs/problem_files.md, and has its errors tested
// like the other keys'.
// The keys a continuation stage may set; the other top-level keys belong to the whole route.
const std::vector<std::string> kStageKeys = {
    "name", "model", "constants", "grid", "solver", "refinement", "warm_start_multipliers"};
const std::vector<std::string> kRefinementKeys = {
    "tolerance",        "criterion",     "violation_tolerance", "optimality_tolerance",
    "max_rounds",       "max_intervals", "max_insert",          "safety",
    "trapezoidal_first"};
const std::vector<std::string> kCriterionNames = {"relative", "defect"};
const std::vector<std::string> kSeedKeys = {"from"};
const std::vector<std::string> kSweepKeys = {"argument", "values", "warm_start", "from_stage",
                                             "neighbour_ipopt"};
const std::vector<SweepWarmStart> kWarmStarts = {SweepWarmStart::kNeighbour,
                                                 SweepWarmStart::kSecant, SweepWarmStart::kNone};
constexpr int kMaxRefinementRounds = 1000;
constexpr int kMaxInsert = 1000;
constexpr std::size_t kMaxSweepValues = 100000;

const std::vector<std::string> kModelKeys = {"builtin", "parameters"};
const std::vector<std::string> kParameterKeys = {"name", "lower", "upper", "guess", "scale"};
const std::vector<std::string> kPhaseKeys = {"name",     "states", "controls", "definitions",
                                             "dynamics", "path",   "boundary", "objective",
                                             "time",     "bounds", "scale",    "grid"};
const std::vector<std::string> kObjectiveKeys = {"mayer", "lagrange"};
const std::vector<std::string> kTimeKeys = {"initial", "final"};
const std::vector<std::string> kTimeBoundKeys = {"lower", "upper", "guess"};
const std::vector<std::string> kBoundsKeys = {"states", "controls", "initial", "final"};
const std::vector<std::string> kConstraintKeys = {"name", "expression", "lower", "upper", "equals"};
const std::vector<std::string> kLinkageKeys = {"between", "continuity", "constraints"};
const std::vector<std::string> kGridKeys = {"scheme", "intervals", "nodes"};
const std::vector<std::string> kGuessKeys = {"from", "multipliers", "phases"};
const std::vector<std::string> kPhaseGuessKeys = {"time", "states", "controls"};
const std::vector<std::string> kSolverKeys = {
    "tolerance", "constraint_tolerance", "max_iterations", "max_cpu_seconds",
    "hessian",   "user_scaling",         "linear_solver",  "factorise_ahead",
    "ipopt"};
const std::vector<std::string> kOutputKeys = {"folder", "plots", "plot_format",
                                              "samples_per_interval"};
const std::vector<std::string> kPlotFormats = {"svg", "png"};
const std::vector<std::string> kPlotNames = {"states", "controls", "path", "costates",
                                             "hamiltonian"};
const std::vector<std::string> kSchemeNames = {"trapezoidal", "hermite-simpson",
                                               "hermite-simpson-compressed"};

// ---- Names and suggestions ------------------------------------------------------------------

std::string folded(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// The nearest candidate when it is a plausible typo (or a prefix of one); empty otherwise.
std::string nearest(const std::string& name, const std::vector<std::string>& candidates) {
  const std::string f = folded(name);
  for (const std::string& c : candidates) {
    if (folded(c) == f) return c;
  }
  const int limit = std::max(2, static_cast<int>(name.size()) / 3);
  std::string best;
  int best_distance = limit + 1;
  for (const std::string& c : candidates) {
    const int d = edit_distance(f, folded(c));
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  if (!best.empty() || name.size() < 3) return best;
  for (const std::string& c : candidates) {
    if (folded(c).rfind(f, 0) == 0) return c;
  }
  return {};
}

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i) s += (i ? ", " : "") + names[i];
  return s.empty() ? "(none)" : s;
}

std::string suggestion(const std::string& name, const std::vector<std::string>& candidates) {
  const std::string n = nearest(name, candidates);
  return n.empty() ? std::string() : " (did you mean '" + n + "'?)";
}

bool is_identifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (const char c : s) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  }
  return true;
}

// Names that may name a folder: letters, digits, '_', '-', '.', not starting with '.'.
bool is_file_name(const std::string& s) {
  return !s.empty() && s[0] != '.' &&
         s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-.") ==
             std::string::npos;
}

std::string format_number(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string kind_of(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Scalar:
      return "'" + n.Scalar() + "'";
    case YAML::NodeType::Null:
      return "nothing";
    default:
      return "no value";
  }
}

// A bound pair and the node it came from (for messages about it).
struct Bound {
  double lower = -kInf;
  double upper = kInf;
  YAML::Node node;
};

struct GridSpec {
  bool has_scheme = false;
  Scheme scheme = Scheme::kHermiteSimpsonSeparated;
  bool has_mesh = false;
  transcription::Mesh mesh = transcription::Mesh::uniform(kDefaultIntervals);
};

// One expression compiler with what messages need to know about its symbols.
struct Unit {
  explicit Unit(int inputs) : compiler(inputs), input_names(inputs) {}
  ExpressionCompiler compiler;
  std::vector<std::string> input_names;
  std::vector<YAML::Node> definition_nodes;
  std::vector<std::string> definition_names;
  std::string context;  // "phase 'slide'", "linkage accelerate -> brake"
  enum class Kind { kPoint, kBoundary, kLinkage } kind = Kind::kPoint;
  std::vector<std::string> state_names;  // for hints about misplaced names
};

class Parser {
 public:
  Parser(std::string path, const std::string& text, ParseOptions options)
      : path_(std::move(path)), options_(options) {
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
      if (!line.empty() && line.back() == '\r') line.pop_back();
      lines_.push_back(line);
    }
    const fs::path parent = fs::path(path_).parent_path();
    dir_ = parent.empty() ? fs::path(".") : parent;
  }

  ProblemFile parse(const std::string& text) {
    const YAML::Node root = load(text);
    if (root.IsNull() || !root.IsDefined()) {
      fail_at(0, 0,
              "the file is empty; expected a map with 'model' (a built-in model) or "
              "'phases' (a model of expressions)");
    }
    expect_map(root, "the problem file");
    check_keys(root, kTopLevelKeys, "the problem file");
    file_.path = path_;
    file_.hash = fnv1a64_hex(text);
    file_.name = fs::path(path_).stem().string();
    if (root["name"]) {
      file_.name = scalar(root["name"], "'name'");
      if (!is_file_name(file_.name)) {
        fail(root["name"],
             "'name' must be letters, digits, '_', '-' or '.' (it names the "
             "result folder), got '" +
                 file_.name + "'");
      }
    }
    if (root["description"]) file_.description = scalar(root["description"], "'description'");

    if (root["model"]) {
      for (const char* key : {"constants", "parameters", "phases", "linkages", "objective_scale"}) {
        if (root[key]) {
          fail_key(root, key,
                   std::string("'") + key +
                       "' cannot be used with a built-in model (the model defines "
                       "its phases and parameters; use model.parameters to change "
                       "it)");
        }
      }
    } else if (!root["phases"] && !root["continuation"]) {
      fail(root,
           "missing required key: a problem file needs 'model' (a built-in model) or "
           "'phases' (a model of expressions)");
    }
    parse_output(root["output"]);
    parse_route(root);
    return std::move(file_);
  }

 private:
  YAML::Node load(const std::string& text) const {
    try {
      return YAML::Load(text);
    } catch (const YAML::ParserException& e) {
      fail_at(e.mark.line, e.mark.column, "malformed YAML: " + e.msg);
    }
  }

  // ---- Positions and failures ---------------------------------------------------------------

  FileLocation location_of(int line0, int column0) const {
    FileLocation l;
    l.path = path_;
    if (line0 >= 0) {
      l.line = line0 + 1;
      l.column = column0 + 1;
    }
    return l;
  }

  FileLocation location(const YAML::Node& n) const {
    if (!n.IsDefined()) return location_of(-1, -1);
    const YAML::Mark m = n.Mark();
    return location_of(m.line, m.column);
  }

  std::string excerpt(const FileLocation& l) const {
    if (l.line <= 0 || l.line > static_cast<int>(lines_.size())) return {};
    const std::string& text = lines_[l.line - 1];
    if (text.size() > 200) return {};
    std::string caret(static_cast<std::size_t>(std::max(0, l.column - 1)), ' ');
    for (std::size_t i = 0; i < caret.size() && i < text.size(); ++i) {
      if (text[i] == '\t') caret[i] = '\t';
    }
    return "  " + text + "\n  " + caret + "^";
  }

  [[noreturn]] void fail_location(const FileLocation& l, const std::string& reason) const {
    throw ProblemFileError(l, reason, excerpt(l));
  }
  [[noreturn]] void fail_at(int line0, int column0, const std::string& reason) const {
    fail_location(location_of(line0, column0), reason);
  }
  [[noreturn]] void fail(const YAML::Node& n, const std::string& reason) const {
    fail_location(location(n), reason);
  }
  // At the key (not the value) of `key` in `map`.
  [[noreturn]] void fail_key(const YAML::Node& map, const std::string& key,
                             const std::string& reason) const {
    for (const auto& kv : map) {
      if (kv.first.IsScalar() && kv.first.Scalar() == key) fail(kv.first, reason);
    }
    fail(map, reason);
  }

  // ---- Structure ----------------------------------------------------------------------------

  void expect_map(const YAML::Node& n, const std::string& what) const {
    if (!n.IsMap()) fail(n, "expected a map for " + what + ", got " + kind_of(n));
  }
  void expect_sequence(const YAML::Node& n, const std::string& what) const {
    if (!n.IsSequence()) fail(n, "expected a list for " + what + ", got " + kind_of(n));
  }

  // Keys must be names from `allowed`, each at most once.
  // `stage`: the map is a continuation stage, where top-level keys get their own message.
  void check_keys(const YAML::Node& map, const std::vector<std::string>& allowed,
                  const std::string& what, bool stage = false) const {
    std::map<std::string, int> seen;
    for (const auto& kv : map) {
      const YAML::Node key = kv.first;
      if (!key.IsScalar()) fail(key, "expected a key name in " + what + ", got " + kind_of(key));
      const std::string& k = key.Scalar();
      if (std::find(allowed.begin(), allowed.end(), k) == allowed.end()) {
        if (stage &&
            std::find(kTopLevelKeys.begin(), kTopLevelKeys.end(), k) != kTopLevelKeys.end()) {
          fail(key, "'" + k + "' cannot be set in " + what +
                        " (it belongs to the whole route: give it at the top level); a stage "
                        "may set: " +
                        join(allowed));
        }
        fail(key, "unknown key '" + k + "' in " + what + suggestion(k, allowed) +
                      "; expected one of: " + join(allowed));
      }
      const auto [pos, inserted] = seen.emplace(k, key.Mark().line + 1);
      if (!inserted) {
        fail(key, "duplicate key '" + k + "' in " + what + " (first given on line " +
                      std::to_string(pos->second) + ")");
      }
    }
  }

  YAML::Node require(const YAML::Node& map, const char* key, const std::string& what) const {
    const YAML::Node n = map[key];
    if (!n) fail(map, std::string("missing required key '") + key + "' in " + what);
    return n;
  }

  // Keys of a map of names (state names, phase names, ...), each once.
  std::vector<std::pair<std::string, YAML::Node>> named_entries(const YAML::Node& map,
                                                                const std::string& what) const {
    expect_map(map, what);
    std::vector<std::pair<std::string, YAML::Node>> entries;
    std::map<std::string, int> seen;
    for (const auto& kv : map) {
      const YAML::Node key = kv.first;
      if (!key.IsScalar()) {
        fail(key, "expected a name as a key in " + what + ", got " + kind_of(key));
      }
      const std::string k = key.Scalar();
      const auto [pos, inserted] = seen.emplace(k, key.Mark().line + 1);
      if (!inserted) {
        fail(key, "duplicate key '" + k + "' in " + what + " (first given on line " +
                      std::to_string(pos->second) + ")");
      }
      entries.emplace_back(k, kv.second);
    }
    return entries;
  }

  // ---- Scalars ------------------------------------------------------------------------------

  std::string scalar(const YAML::Node& n, const std::string& what) const {
    if (!n.IsScalar()) fail(n, "expected a text for " + what + ", got " + kind_of(n));
    return n.Scalar();
  }

  std::string identifier(const YAML::Node& n, const std::string& what) const {
    const std::string s = scalar(n, what);
    if (!is_identifier(s)) {
      fail(n, what +
                  " must be a name of letters, digits and '_' that does not start with a "
                  "digit, got '" +
                  s + "'");
    }
    return s;
  }

  bool boolean(const YAML::Node& n, const std::string& what) const {
    const std::string s = n.IsScalar() ? n.Scalar() : std::string();
    if (s == "true") return true;
    if (s == "false") return false;
    fail(n, "expected true or false for " + what + ", got " + kind_of(n));
  }

  int integer(const YAML::Node& n, const std::string& what, int lo, int hi) const {
    const std::string s = scalar(n, what);
    const std::string range = " between " + std::to_string(lo) + " and " + std::to_string(hi);
    std::size_t i = (s.size() > 1 && s[0] == '+') ? 1 : 0;
    if (i == s.size() || s.find_first_not_of("0123456789", i) != std::string::npos) {
      fail(n, "expected an integer" + range + " for " + what + ", got '" + s + "'");
    }
    if (s.size() - i > 9) fail(n, what + " must lie" + range + ", got " + s);
    const long v = std::strtol(s.c_str() + i, nullptr, 10);
    if (v < lo || v > hi) fail(n, what + " must lie" + range + ", got " + s);
    return static_cast<int>(v);
  }

  // A number: a literal, inf/-inf, or an expression of constants (`pi/2`, `2*g`).
  double number(const YAML::Node& n, const std::string& what) const {
    if (!n.IsScalar()) fail(n, "expected a number for " + what + ", got " + kind_of(n));
    std::string s = n.Scalar();
    const std::string f = folded(s);
    for (const char* word : {"inf", ".inf", "infinity"}) {
      if (f == word || f == std::string("+") + word) return kInf;
      if (f == std::string("-") + word) return -kInf;
    }
    if (f == "nan" || f == ".nan" || f == "+nan" || f == "-nan") {
      fail(n, what + " must be a number, not NaN");
    }
    if (!s.empty()) {
      errno = 0;
      char* end = nullptr;
      const double v = std::strtod(s.c_str(), &end);
      if (end == s.c_str() + s.size() && errno == 0 && !std::isnan(v) &&
          s.find_first_of("xXpP") == std::string::npos) {
        if (std::isinf(v)) fail(n, what + " is too large for double precision: " + s);
        return v;
      }
    }
    ExpressionProgram program;
    try {
      program = constants_.compile({s}, {what});
    } catch (const ExpressionError& e) {
      fail_expression(n, "expected a number or an expression of constants for " + what, e, nullptr);
    }
    double v = 0.0;
    std::vector<double> registers(static_cast<std::size_t>(program.num_registers()) + 1);
    program.evaluate<double>(nullptr, &v, registers.data());
    if (!std::isfinite(v)) {
      fail(n, what + " evaluates to " + format_number(v) +
                  " (write inf or -inf for an "
                  "unbounded side)");
    }
    return v;
  }

  // A bound on one variable: a number (fixed) or [lower, upper].
  Bound bound(const YAML::Node& n, const std::string& what) const {
    Bound b;
    b.node = n;
    if (n.IsSequence()) {
      if (n.size() != 2) {
        fail(n, "expected [lower, upper] (2 numbers) for " + what + ", got " +
                    std::to_string(n.size()) + (n.size() == 1 ? " number" : " numbers"));
      }
      b.lower = number(n[0], "the lower bound of " + what);
      b.upper = number(n[1], "the upper bound of " + what);
      if (b.lower > b.upper) {
        fail(n, "the bounds of " + what + " are empty: lower " + format_number(b.lower) +
                    " > upper " + format_number(b.upper));
      }
      return b;
    }
    if (!n.IsScalar()) {
      fail(n, "expected a number (a fixed value) or [lower, upper] for " + what + ", got " +
                  kind_of(n));
    }
    b.lower = b.upper = number(n, what);
    if (std::isinf(b.lower)) fail(n, "a fixed value of " + what + " must be finite");
    return b;
  }

  // lower/upper/equals of a constraint map.
  std::pair<double, double> constraint_bounds(const YAML::Node& c, const std::string& what) const {
    double lo = -kInf, hi = kInf;
    if (c["equals"]) {
      if (c["lower"] || c["upper"]) {
        fail_key(c, c["lower"] ? "lower" : "upper",
                 "give either 'equals' or 'lower'/'upper' for " + what + ", not both");
      }
      lo = hi = number(c["equals"], "'equals' of " + what);
      if (std::isinf(lo)) fail(c["equals"], "'equals' of " + what + " must be finite");
      return {lo, hi};
    }
    if (c["lower"]) lo = number(c["lower"], "'lower' of " + what);
    if (c["upper"]) hi = number(c["upper"], "'upper' of " + what);
    if (lo == -kInf && hi == kInf) {
      fail(c, what +
                  " needs 'lower', 'upper' or 'equals' (a constraint without a finite bound "
                  "constrains nothing)");
    }
    if (lo > hi) {
      fail(c["lower"], "the bounds of " + what + " are empty: lower " + format_number(lo) +
                           " > upper " + format_number(hi));
    }
    return {lo, hi};
  }

  std::string resolve(const std::string& p) const {
    const fs::path path(p);
    if (path.is_absolute()) return path.lexically_normal().string();
    return (dir_ / path).lexically_normal().string();
  }

  // ---- Expressions --------------------------------------------------------------------------

  // The file column of a single-line expression's column `column` (1-based), or 0 when the
  // scalar's text cannot be found verbatim on its line (block scalars, escapes, folding).
  int file_column(const YAML::Node& n, int column) const {
    const YAML::Mark m = n.Mark();
    if (m.line < 0 || m.line >= static_cast<int>(lines_.size())) return 0;
    const std::string& line = lines_[m.line];
    const std::string& text = n.Scalar();
    if (text.find('\n') != std::string::npos) return 0;
    std::size_t start = static_cast<std::size_t>(m.column);
    if (start < line.size() && (line[start] == '"' || line[start] == '\'')) ++start;
    if (line.compare(start, text.size(), text) != 0) return 0;
    return static_cast<int>(start) + column;
  }

  // Hints for names used where they do not exist.
  std::string hint(const Unit* unit, const ExpressionError& e) const {
    if (unit == nullptr) return {};
    const std::string prefix = "unknown name '";
    const std::string& r = e.reason();
    if (r.rfind(prefix, 0) != 0) return {};
    const std::string name = r.substr(prefix.size(), r.find('\'', prefix.size()) - prefix.size());
    const auto& states = unit->state_names;
    const bool is_state = std::find(states.begin(), states.end(), name) != states.end();
    const auto ends = [&](const char* suffix) {
      const std::string s(suffix);
      return name.size() > s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0;
    };
    if (unit->kind == Unit::Kind::kBoundary && is_state) {
      return "; at the ends of a phase write " + name + "_0 (at t0) or " + name + "_f (at tf)";
    }
    if (unit->kind == Unit::Kind::kLinkage && is_state) {
      return "; in a linkage write " + name + "_f (end of the first phase) or " + name +
             "_0 (start of the second)";
    }
    if (unit->kind == Unit::Kind::kPoint &&
        (ends("_0") || ends("_f") || name == "t0" || name == "tf")) {
      return "; values at t0 and tf exist only in boundary conditions, the Mayer term and "
             "linkages";
    }
    return {};
  }

  [[noreturn]] void fail_expression(const YAML::Node& n, const std::string& context,
                                    const ExpressionError& e, const Unit* unit) const {
    const std::string reason = context + ": " + e.reason() + hint(unit, e);
    const int column =
        (e.line() == 1 && e.column() > 0 && n.IsScalar()) ? file_column(n, e.column()) : 0;
    if (column > 0) {
      FileLocation l = location(n);
      l.column = column;
      throw ProblemFileError(l, reason, excerpt(l));
    }
    const std::string what = e.what();
    const std::size_t nl = what.find('\n');
    throw ProblemFileError(location(n), reason,
                           nl == std::string::npos ? excerpt(location(n)) : what.substr(nl + 1));
  }

  void declare_input(Unit& u, const std::string& name, int slot, const YAML::Node& n) const {
    try {
      u.compiler.add_input(name, slot);
    } catch (const ExpressionError& e) {
      fail(n, u.context + ": " + e.reason());
    }
    u.input_names[slot] = name;
  }

  void declare_constants(Unit& u) const {
    for (const auto& [name, value, node] : constant_list_) {
      try {
        u.compiler.add_constant(name, value);
      } catch (const ExpressionError& e) {
        fail(node, u.context + ": constant '" + name + "': " + e.reason());
      }
    }
  }

  void declare_parameters(Unit& u, int first_slot) const {
    for (std::size_t i = 0; i < parameter_nodes_.size(); ++i) {
      declare_input(u, parameter_names_[i], first_slot + static_cast<int>(i), parameter_nodes_[i]);
    }
  }

  // Compiles one output per node; labels name them in messages.
  ExpressionProgram compile(const Unit& u, const std::vector<YAML::Node>& nodes,
                            const std::vector<std::string>& labels) const {
    std::vector<std::string> texts;
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      texts.push_back(scalar(nodes[i], labels[i] + " (an expression)"));
      if (texts.back().empty()) fail(nodes[i], labels[i] + " is an empty expression");
    }
    try {
      return u.compiler.compile(texts, labels);
    } catch (const ExpressionError& e) {
      if (e.origin() == ExpressionError::Origin::kDefinition && e.index() >= 0 &&
          e.index() < static_cast<int>(u.definition_nodes.size())) {
        fail_expression(u.definition_nodes[e.index()],
                        u.context + ", definition '" + e.name() + "'", e, &u);
      }
      if (e.origin() == ExpressionError::Origin::kOutput && e.index() >= 0 &&
          e.index() < static_cast<int>(nodes.size())) {
        fail_expression(nodes[e.index()], labels[e.index()], e, &u);
      }
      fail(nodes.empty() ? YAML::Node() : nodes[0], u.context + ": " + e.reason());
    }
  }

  // A VectorFunction of the compiled program, watched for non-finite values.
  ad::VectorFunction function(const Unit& u, const std::string& name,
                              const std::vector<YAML::Node>& nodes,
                              const std::vector<std::string>& labels, const YAML::Node& owner) {
    const ExpressionProgram program = compile(u, nodes, labels);
    ExpressionSource source;
    source.function = name;
    source.labels = labels;
    for (const YAML::Node& n : nodes) {
      FileLocation l = location(n);
      source.where.push_back(l.str());
    }
    source.input_names = u.input_names;
    for (std::size_t i = 0; i < u.definition_names.size(); ++i) {
      source.definition_where.emplace_back(u.definition_names[i],
                                           location(u.definition_nodes[i]).str());
    }
    source.program = program;
    source.watch = std::make_shared<NonFiniteWatch>();
    try {
      // Duals, not a tape: the watch must see the derivative evaluations to explain a NaN.
      ad::VectorFunction f =
          ad::make_ad_function(name, program.num_inputs(), program.num_outputs(),
                               WatchedProgram(program, source.watch), ad::AdOptions{false});
      file_.expressions.push_back(std::move(source));
      return f;
    } catch (const InputError& e) {
      fail(owner, e.what());
    }
  }

  // ---- Built-in models ----------------------------------------------------------------------

  // The built-in model of a stage: `over` (the stage's `model`, may be missing) replaces `top`
  // (the top-level `model`, may be missing). Naming the same model, or none, keeps the top-level
  // parameters and overrides them by name; naming another model starts from its defaults.
  void parse_builtin(const YAML::Node& top, const YAML::Node& over, const std::string& label) {
    const ModelRegistry& registry = ModelRegistry::builtin();
    const std::string top_what = "'model'";
    const std::string over_what = "'model' of " + label;
    auto check_node = [&](const YAML::Node& m, const std::string& what) {
      if (m.IsMap()) {
        check_keys(m, kModelKeys, what);
      } else if (!m.IsScalar()) {
        fail(m,
             "expected a map {builtin: NAME, parameters: {...}} or a built-in model's name for " +
                 what + ", got " + kind_of(m));
      }
    };
    if (top) check_node(top, top_what);
    if (over) check_node(over, over_what);
    const bool over_names = over && (over.IsScalar() || over["builtin"]);
    if (over && !over_names && !top) {
      fail(over, "missing required key 'builtin' in " + over_what +
                     " (there is no top-level built-in model whose parameters it could change)");
    }
    // YAML::Node assignment writes through to the node, so choose the node without reassigning.
    const YAML::Node name_node = over_names
                                     ? (over.IsMap() ? over["builtin"] : over)
                                     : (top.IsMap() ? require(top, "builtin", top_what) : top);
    const std::string name = scalar(name_node, "the built-in model's name");
    const BuiltinModel* model = registry.find(name);
    if (model == nullptr) {
      fail(name_node, "unknown built-in model '" + name + "'" + suggestion(name, registry.names()) +
                          "; the built-in models are: " + join(registry.names()));
    }
    std::string top_name;
    if (top) {
      const YAML::Node t = top.IsMap() ? top["builtin"] : top;
      if (t && t.IsScalar()) top_name = t.Scalar();
    }
    ModelArguments args;
    std::vector<std::string> arg_names;
    for (const ModelArgument& a : model->arguments) {
      arg_names.push_back(a.name);
      if (a.kind == ModelArgument::Kind::kNumber) {
        args.set_number(a.name, a.default_number);
        sweep_candidates_.insert(a.name);
      } else {
        args.set_path(a.name, a.default_path);
      }
    }
    std::vector<YAML::Node> layers;
    if (top && top.IsMap() && top["parameters"] && (!over_names || top_name == name)) {
      layers.push_back(top);
    }
    if (over && over.IsMap() && over["parameters"]) layers.push_back(over);
    for (const YAML::Node& m : layers) {
      const std::string what = "the parameters of model '" + name + "'";
      for (const auto& [key, value] : named_entries(m["parameters"], what)) {
        const auto it =
            std::find_if(model->arguments.begin(), model->arguments.end(),
                         [&, &key = key](const ModelArgument& a) { return a.name == key; });
        if (it == model->arguments.end()) {
          fail_key(m["parameters"], key,
                   "unknown parameter '" + key + "' of model '" + name + "'" +
                       suggestion(key, arg_names) + "; its parameters are: " + join(arg_names));
        }
        if (it->kind == ModelArgument::Kind::kNumber) {
          args.set_number(key, number(value, "parameter '" + key + "' of model '" + name + "'"));
        } else {
          args.set_path(key, resolve(scalar(value, "parameter '" + key + "' (a path)")));
        }
      }
    }
    if (sweep_value_) {
      const std::string& argument = file_.sweep->argument;
      const auto it = std::find_if(model->arguments.begin(), model->arguments.end(),
                                   [&](const ModelArgument& a) { return a.name == argument; });
      if (it != model->arguments.end()) {
        if (it->kind != ModelArgument::Kind::kNumber) {
          fail_location(sweep_argument_location_, "the sweep argument '" + argument +
                                                      "' is a path argument of model '" + name +
                                                      "'; a sweep varies a number");
        }
        args.set_number(argument, *sweep_value_);
        sweep_stages_.push_back(stage_name_);
      }
    }
    sweep_models_.insert(name);
    const YAML::Node& at = over ? over : top;
    try {
      file_.problem = model->make(args);
      file_.problem.validate();
    } catch (const InputError& e) {
      fail(at, "built-in model '" + name + "': " + e.what());
    }
    file_.builtin = name;
    model_arguments_ = std::move(args);
  }

  // ---- Constants and parameters -------------------------------------------------------------

  // `over`: a stage's `constants`, new values for some of the top-level ones (by name).
  void parse_constants(const YAML::Node& n, const YAML::Node& over, const std::string& label) {
    std::vector<std::string> names;
    if (n) {
      for (const auto& entry : named_entries(n, "'constants'")) names.push_back(entry.first);
    }
    for (const std::string& c : names) sweep_candidates_.insert(c);
    std::map<std::string, YAML::Node> overrides;
    if (over) {
      const std::string what = "'constants' of " + label;
      for (const auto& [key, value] : named_entries(over, what)) {
        if (std::find(names.begin(), names.end(), key) == names.end()) {
          fail_key(over, key,
                   "'" + key + "' in " + what + " is not a top-level constant" +
                       suggestion(key, names) +
                       " (a stage gives new values to the file's constants); the constants "
                       "are: " +
                       join(names));
        }
        overrides.emplace(key, value);
      }
    }
    if (!n) return;
    for (const auto& [name, given] : named_entries(n, "'constants'")) {
      if (!is_identifier(name)) {
        fail_key(n, name,
                 "constant names must be letters, digits and '_' not starting with a "
                 "digit, got '" +
                     name + "'");
      }
      const auto o = overrides.find(name);
      const YAML::Node value = o != overrides.end() ? o->second : given;
      double v = 0.0;
      if (sweep_value_ && file_.sweep->argument == name) {
        v = *sweep_value_;
        sweep_stages_.push_back(stage_name_);
      } else {
        v = number(value, "constant '" + name + "'");
      }
      if (!std::isfinite(v)) fail(value, "constant '" + name + "' must be finite");
      try {
        constants_.add_constant(name, v);
      } catch (const ExpressionError& e) {
        fail_key(n, name, "constant '" + name + "': " + e.reason());
      }
      for (const auto& kv : n) {
        if (kv.first.Scalar() == name) constant_list_.push_back({name, v, kv.first});
      }
    }
  }

  // The model of expressions: constants, parameters, phases, linkages, objective scale.
  void parse_expression_model(const YAML::Node& root, const YAML::Node& stage_constants,
                              const std::string& label) {
    sweep_expressions_ = true;
    parse_constants(root["constants"], stage_constants, label);
    parse_parameters(root["parameters"]);
    parse_phases(root["phases"]);
    parse_linkages(root["linkages"]);
    if (root["objective_scale"]) {
      const double s = number(root["objective_scale"], "'objective_scale'");
      if (!(s >= 0.0) || std::isinf(s)) {
        fail(root["objective_scale"],
             "'objective_scale' must be a finite number >= 0 (0: "
             "automatic)");
      }
      file_.problem.set_objective_scale(s);
    }
    try {
      file_.problem.validate();
    } catch (const InputError& e) {
      fail(root["phases"], e.what());
    }
  }

  void parse_parameters(const YAML::Node& n) {
    if (!n) return;
    expect_sequence(n, "'parameters'");
    for (std::size_t i = 0; i < n.size(); ++i) {
      const YAML::Node p = n[i];
      const std::string what = "parameter " + std::to_string(i + 1);
      expect_map(p, what);
      check_keys(p, kParameterKeys, what);
      const YAML::Node name_node = require(p, "name", what);
      const std::string name = identifier(name_node, "the name of " + what);
      if (std::find(parameter_names_.begin(), parameter_names_.end(), name) !=
          parameter_names_.end()) {
        fail(name_node, "duplicate parameter '" + name + "'");
      }
      const std::string label = "parameter '" + name + "'";
      const double lo = p["lower"] ? number(p["lower"], "'lower' of " + label) : -kInf;
      const double hi = p["upper"] ? number(p["upper"], "'upper' of " + label) : kInf;
      if (lo > hi) {
        fail(p["lower"], "the bounds of " + label + " are empty: lower " + format_number(lo) +
                             " > upper " + format_number(hi));
      }
      const double guess =
          p["guess"] ? number(p["guess"], "'guess' of " + label) : std::clamp(0.0, lo, hi);
      if (!std::isfinite(guess)) fail(p["guess"], "the guess of " + label + " must be finite");
      if (guess < lo || guess > hi) {
        fail(p["guess"], "the guess " + format_number(guess) + " of " + label +
                             " lies outside its bounds [" + format_number(lo) + ", " +
                             format_number(hi) + "]");
      }
      const double scale = p["scale"] ? number(p["scale"], "'scale' of " + label) : 0.0;
      if (!(scale >= 0.0) || std::isinf(scale)) {
        fail(p["scale"], "the scale of " + label + " must be a finite number >= 0 (0: automatic)");
      }
      file_.problem.add_parameter(name, lo, hi, guess, scale);
      parameter_names_.push_back(name);
      parameter_nodes_.push_back(name_node);
    }
  }

  // ---- Phases -------------------------------------------------------------------------------

  std::vector<std::string> names_list(const YAML::Node& n, const std::string& what,
                                      std::vector<YAML::Node>& nodes) const {
    expect_sequence(n, what);
    std::vector<std::string> names;
    for (std::size_t i = 0; i < n.size(); ++i) {
      names.push_back(identifier(n[i], "an entry of " + what));
      nodes.push_back(n[i]);
    }
    return names;
  }

  void parse_phases(const YAML::Node& n) {
    expect_sequence(n, "'phases'");
    if (n.size() == 0) fail(n, "'phases' needs at least one phase");
    for (std::size_t i = 0; i < n.size(); ++i) parse_phase(n[i], static_cast<int>(i));
  }

  void parse_phase(const YAML::Node& n, int index) {
    std::string ordinal = "phase " + std::to_string(index + 1);
    expect_map(n, ordinal);
    if (n["name"] && n["name"].IsScalar()) ordinal += " ('" + n["name"].Scalar() + "')";
    check_keys(n, kPhaseKeys, ordinal);
    const YAML::Node name_node = require(n, "name", ordinal);
    const std::string name = identifier(name_node, "the name of " + ordinal);
    if (std::find(phase_names_.begin(), phase_names_.end(), name) != phase_names_.end()) {
      fail(name_node, "duplicate phase name '" + name + "'");
    }
    const std::string label = "phase '" + name + "'";
    std::vector<YAML::Node> state_nodes, control_nodes;
    const std::vector<std::string> states =
        names_list(require(n, "states", label), "the states of " + label, state_nodes);
    if (states.empty()) fail(n["states"], label + " needs at least one state");
    const std::vector<std::string> controls =
        n["controls"] ? names_list(n["controls"], "the controls of " + label, control_nodes)
                      : std::vector<std::string>{};
    {
      std::map<std::string, std::size_t> seen;
      std::vector<std::string> all = states;
      all.insert(all.end(), controls.begin(), controls.end());
      std::vector<YAML::Node> all_nodes = state_nodes;
      all_nodes.insert(all_nodes.end(), control_nodes.begin(), control_nodes.end());
      for (std::size_t i = 0; i < all.size(); ++i) {
        if (!seen.emplace(all[i], i).second) {
          fail(all_nodes[i],
               "duplicate name '" + all[i] + "' in the states and controls of " + label);
        }
        if (all[i] == "t") {
          fail(all_nodes[i], "'t' is the time in " + label + "; choose another name");
        }
      }
    }
    const int nx = static_cast<int>(states.size()), nu = static_cast<int>(controls.size());
    const int np = static_cast<int>(parameter_names_.size());
    ocp::Phase& phase = file_.problem.add_phase(name, states, controls);
    phase_names_.push_back(name);

    // Point functions: inputs [x, u, p, t].
    Unit point(nx + nu + np + 1);
    point.context = label;
    point.kind = Unit::Kind::kPoint;
    point.state_names = states;
    for (int i = 0; i < nx; ++i) declare_input(point, states[i], i, state_nodes[i]);
    for (int i = 0; i < nu; ++i) declare_input(point, controls[i], nx + i, control_nodes[i]);
    declare_parameters(point, nx + nu);
    declare_input(point, "t", nx + nu + np, name_node);
    declare_constants(point);
    if (n["definitions"]) parse_definitions(point, n["definitions"], label);

    // Dynamics: one expression per state.
    const YAML::Node dyn = require(n, "dynamics", label);
    const std::string dyn_what = "the dynamics of " + label;
    std::vector<YAML::Node> dyn_nodes(nx);
    std::vector<bool> has_dynamics(nx, false);
    for (const auto& [key, value] : named_entries(dyn, dyn_what)) {
      const auto it = std::find(states.begin(), states.end(), key);
      if (it == states.end()) {
        fail_key(dyn, key,
                 "'" + key + "' in " + dyn_what + " is not a state" + suggestion(key, states) +
                     "; the states are: " + join(states));
      }
      dyn_nodes[it - states.begin()] = value;
      has_dynamics[it - states.begin()] = true;
    }
    std::vector<std::string> dyn_labels;
    for (int i = 0; i < nx; ++i) {
      if (!has_dynamics[i]) {
        fail(dyn,
             dyn_what + " has no expression for state '" + states[i] + "'; every state needs one");
      }
      dyn_labels.push_back(label + " dynamics of '" + states[i] + "'");
    }
    phase.set_dynamics(function(point, label + " dynamics", dyn_nodes, dyn_labels, dyn));

    // Path constraints.
    if (n["path"]) {
      const YAML::Node path = n["path"];
      expect_sequence(path, "the path constraints of " + label);
      std::set<std::string> used;
      for (std::size_t k = 0; k < path.size(); ++k) {
        const YAML::Node c = path[k];
        const std::string ordinal_c = "path constraint " + std::to_string(k + 1) + " of " + label;
        expect_map(c, ordinal_c);
        check_keys(c, kConstraintKeys, ordinal_c);
        const std::string cname = c["name"] ? identifier(c["name"], "the name of " + ordinal_c)
                                            : "path_" + std::to_string(k + 1);
        if (!used.insert(cname).second) {
          fail(c["name"] ? c["name"] : c, "duplicate path constraint '" + cname + "'");
        }
        const std::string what = label + " path constraint '" + cname + "'";
        const YAML::Node expr = require(c, "expression", what);
        const auto [lo, hi] = constraint_bounds(c, what);
        phase.add_path_constraint(cname, VectorXd::Constant(1, lo), VectorXd::Constant(1, hi),
                                  function(point, what, {expr}, {what}, c));
      }
    }

    // Boundary functions: inputs [t0, x0, tf, xf, p].
    Unit boundary(2 * nx + np + 2);
    boundary.context = label + " (boundary)";
    boundary.kind = Unit::Kind::kBoundary;
    boundary.state_names = states;
    declare_input(boundary, "t0", 0, name_node);
    declare_input(boundary, "tf", 1 + nx, name_node);
    for (int i = 0; i < nx; ++i) {
      declare_input(boundary, states[i] + "_0", 1 + i, state_nodes[i]);
      declare_input(boundary, states[i] + "_f", 2 + nx + i, state_nodes[i]);
    }
    declare_parameters(boundary, 2 + 2 * nx);
    declare_constants(boundary);

    if (n["boundary"]) {
      const YAML::Node bc = n["boundary"];
      expect_sequence(bc, "the boundary conditions of " + label);
      std::set<std::string> used;
      for (std::size_t k = 0; k < bc.size(); ++k) {
        const YAML::Node c = bc[k];
        const std::string ordinal_c =
            "boundary condition " + std::to_string(k + 1) + " of " + label;
        expect_map(c, ordinal_c);
        check_keys(c, kConstraintKeys, ordinal_c);
        const std::string cname = c["name"] ? identifier(c["name"], "the name of " + ordinal_c)
                                            : "boundary_" + std::to_string(k + 1);
        if (!used.insert(cname).second) {
          fail(c["name"] ? c["name"] : c, "duplicate boundary condition '" + cname + "'");
        }
        const std::string what = label + " boundary condition '" + cname + "'";
        const YAML::Node expr = require(c, "expression", what);
        const auto [lo, hi] = constraint_bounds(c, what);
        phase.add_boundary_constraint(cname, VectorXd::Constant(1, lo), VectorXd::Constant(1, hi),
                                      function(boundary, what, {expr}, {what}, c));
      }
    }

    if (n["objective"]) {
      const YAML::Node obj = n["objective"];
      expect_map(obj, "the objective of " + label);
      check_keys(obj, kObjectiveKeys, "the objective of " + label);
      if (obj["mayer"]) {
        const std::string what = label + " Mayer term";
        phase.set_mayer(function(boundary, what, {obj["mayer"]}, {what}, obj));
      }
      if (obj["lagrange"]) {
        const std::string what = label + " Lagrange integrand";
        phase.set_lagrange(function(point, what, {obj["lagrange"]}, {what}, obj));
      }
    }

    parse_time(phase, require(n, "time", label), label, index);
    if (n["bounds"]) parse_bounds(phase, n["bounds"], label, states, controls);
    if (n["scale"]) parse_scale(phase, n["scale"], label, states, controls);
    phase_grid_nodes_.push_back(n["grid"]);
  }

  void parse_definitions(Unit& u, const YAML::Node& n, const std::string& label) {
    const std::string what = "the definitions of " + label;
    expect_sequence(n, what);
    for (std::size_t i = 0; i < n.size(); ++i) {
      const YAML::Node d = n[i];
      if (!d.IsMap() || d.size() != 1) {
        fail(d, "expected a one-entry map 'name: expression' for definition " +
                    std::to_string(i + 1) + " of " + label + ", got " +
                    (d.IsMap() ? std::to_string(d.size()) + " entries" : kind_of(d)));
      }
      const YAML::Node key = d.begin()->first;
      const YAML::Node value = d.begin()->second;
      const std::string name = identifier(key, "a definition's name in " + label);
      const std::string text = scalar(value, "definition '" + name + "' (an expression)");
      try {
        u.compiler.add_definition(name, text);
      } catch (const ExpressionError& e) {
        fail(key, label + ", definition '" + name + "': " + e.reason());
      }
      u.definition_nodes.push_back(value);
      u.definition_names.push_back(name);
    }
  }

  ocp::TimeBounds time_bounds(const YAML::Node& n, const std::string& what) const {
    ocp::TimeBounds t;
    if (n.IsScalar()) {
      t.lower = t.upper = t.guess = number(n, what);
      if (!std::isfinite(t.lower)) fail(n, what + " must be finite");
      return t;
    }
    if (!n.IsMap()) {
      fail(n, "expected a number (fixed) or a map {lower, upper, guess} (free) for " + what +
                  ", got " + kind_of(n));
    }
    check_keys(n, kTimeBoundKeys, what);
    t.lower = number(require(n, "lower", what), "'lower' of " + what);
    t.upper = number(require(n, "upper", what), "'upper' of " + what);
    if (!std::isfinite(t.lower) || !std::isfinite(t.upper)) {
      fail(n, "the bounds of " + what + " must be finite");
    }
    if (t.lower > t.upper) {
      fail(n["lower"], "the bounds of " + what + " are empty: lower " + format_number(t.lower) +
                           " > upper " + format_number(t.upper));
    }
    t.guess = n["guess"] ? number(n["guess"], "'guess' of " + what) : 0.5 * (t.lower + t.upper);
    if (!(t.guess >= t.lower && t.guess <= t.upper)) {
      fail(n["guess"], "the guess " + format_number(t.guess) + " of " + what +
                           " lies outside its bounds [" + format_number(t.lower) + ", " +
                           format_number(t.upper) + "]");
    }
    return t;
  }

  void parse_time(ocp::Phase& phase, const YAML::Node& n, const std::string& label, int index) {
    const std::string what = "the time of " + label;
    expect_map(n, what);
    check_keys(n, kTimeKeys, what);
    ocp::TimeBounds t0{0.0, 0.0, 0.0};
    if (n["initial"]) {
      t0 = time_bounds(n["initial"], "the initial time of " + label);
    } else if (index > 0) {
      fail(n, "missing required key 'initial' in " + what +
                  " (only the first phase starts at 0 by default)");
    }
    const ocp::TimeBounds tf = time_bounds(require(n, "final", what), "the final time of " + label);
    if (tf.upper < t0.lower) {
      fail(n["final"], "the final time of " + label + " (at most " + format_number(tf.upper) +
                           ") cannot follow the initial time (at least " + format_number(t0.lower) +
                           ")");
    }
    phase.set_initial_time_bounds(t0.lower, t0.upper, t0.guess);
    phase.set_final_time_bounds(tf.lower, tf.upper, tf.guess);
  }

  std::map<std::string, Bound> named_bounds(const YAML::Node& n, const std::string& what,
                                            const std::vector<std::string>& names,
                                            const std::string& kind) const {
    std::map<std::string, Bound> result;
    for (const auto& [key, value] : named_entries(n, what)) {
      if (std::find(names.begin(), names.end(), key) == names.end()) {
        fail_key(n, key,
                 "'" + key + "' in " + what + " is not a " + kind + suggestion(key, names) +
                     "; the " + kind + "s are: " + join(names));
      }
      result[key] = bound(value, kind + " '" + key + "' in " + what);
    }
    return result;
  }

  void parse_bounds(ocp::Phase& phase, const YAML::Node& n, const std::string& label,
                    const std::vector<std::string>& states,
                    const std::vector<std::string>& controls) {
    const std::string what = "the bounds of " + label;
    expect_map(n, what);
    check_keys(n, kBoundsKeys, what);
    const int nx = static_cast<int>(states.size());
    auto fill = [&](const char* key, const std::vector<std::string>& names, const char* kind,
                    VectorXd& lo, VectorXd& hi, std::vector<YAML::Node>& nodes) {
      const int m = static_cast<int>(names.size());
      lo = VectorXd::Constant(m, -kInf);
      hi = VectorXd::Constant(m, kInf);
      nodes.assign(m, YAML::Node());
      if (!n[key]) return;
      for (const auto& [name, b] :
           named_bounds(n[key], std::string("'") + key + "' of " + what, names, kind)) {
        const int i = static_cast<int>(std::find(names.begin(), names.end(), name) - names.begin());
        lo[i] = b.lower;
        hi[i] = b.upper;
        nodes[i] = b.node;
      }
    };
    VectorXd xl, xu, x0l, x0u, xfl, xfu, ul, uu;
    std::vector<YAML::Node> xn, x0n, xfn, un;
    fill("states", states, "state", xl, xu, xn);
    fill("controls", controls, "control", ul, uu, un);
    fill("initial", states, "state", x0l, x0u, x0n);
    fill("final", states, "state", xfl, xfu, xfn);
    for (int i = 0; i < nx; ++i) {
      for (int end = 0; end < 2; ++end) {
        const double lo = end == 0 ? x0l[i] : xfl[i], hi = end == 0 ? x0u[i] : xfu[i];
        if (lo > xu[i] || hi < xl[i]) {
          const std::string value = lo == hi
                                        ? format_number(lo)
                                        : "[" + format_number(lo) + ", " + format_number(hi) + "]";
          fail(end == 0 ? x0n[i] : xfn[i],
               std::string("the ") + (end == 0 ? "initial" : "final") + " value " + value +
                   " of state '" + states[i] + "' lies outside its bounds [" +
                   format_number(xl[i]) + ", " + format_number(xu[i]) + "] (given on line " +
                   std::to_string(location(xn[i]).line) + ")");
        }
      }
    }
    phase.set_state_bounds(xl, xu);
    phase.set_initial_state_bounds(x0l, x0u);
    phase.set_final_state_bounds(xfl, xfu);
    phase.set_control_bounds(ul, uu);
  }

  void parse_scale(ocp::Phase& phase, const YAML::Node& n, const std::string& label,
                   const std::vector<std::string>& states,
                   const std::vector<std::string>& controls) {
    const std::string what = "the scale of " + label;
    std::vector<std::string> names = states;
    names.insert(names.end(), controls.begin(), controls.end());
    VectorXd xs = VectorXd::Zero(static_cast<Index>(states.size()));
    VectorXd us = VectorXd::Zero(static_cast<Index>(controls.size()));
    for (const auto& [key, value] : named_entries(n, what)) {
      const auto it = std::find(names.begin(), names.end(), key);
      if (it == names.end()) {
        fail_key(n, key,
                 "'" + key + "' in " + what + " is neither a state nor a control" +
                     suggestion(key, names) + "; they are: " + join(names));
      }
      const double s = number(value, "the scale of '" + key + "'");
      if (!(s >= 0.0) || std::isinf(s)) {
        fail(value, "the scale of '" + key + "' must be a finite number >= 0 (0: automatic)");
      }
      const Index i = it - names.begin();
      if (i < xs.size()) {
        xs[i] = s;
      } else {
        us[i - xs.size()] = s;
      }
    }
    phase.set_state_scale(xs);
    phase.set_control_scale(us);
  }

  // ---- Linkages -----------------------------------------------------------------------------

  int phase_index(const YAML::Node& n, const std::string& what) const {
    const std::string name = scalar(n, what);
    const auto it = std::find(phase_names_.begin(), phase_names_.end(), name);
    if (it == phase_names_.end()) {
      fail(n, "unknown phase '" + name + "' in " + what + suggestion(name, phase_names_) +
                  "; the phases are: " + join(phase_names_));
    }
    return static_cast<int>(it - phase_names_.begin());
  }

  void parse_linkages(const YAML::Node& n) {
    if (!n) return;
    expect_sequence(n, "'linkages'");
    std::set<std::pair<int, int>> pairs;
    const int np = static_cast<int>(parameter_names_.size());
    for (std::size_t k = 0; k < n.size(); ++k) {
      const YAML::Node l = n[k];
      const std::string ordinal = "linkage " + std::to_string(k + 1);
      expect_map(l, ordinal);
      check_keys(l, kLinkageKeys, ordinal);
      const YAML::Node between = require(l, "between", ordinal);
      if (!between.IsSequence() || between.size() != 2) {
        fail(between, "expected [first phase, second phase] for 'between' of " + ordinal +
                          ", got " +
                          (between.IsSequence() ? std::to_string(between.size()) + " entries"
                                                : kind_of(between)));
      }
      const int a = phase_index(between[0], "'between' of " + ordinal);
      const int b = phase_index(between[1], "'between' of " + ordinal);
      if (a == b) fail(between, "a linkage needs two different phases");
      if (!pairs.insert({a, b}).second) {
        fail(between, "the phases '" + phase_names_[a] + "' and '" + phase_names_[b] +
                          "' are linked twice; put all their constraints in one linkage");
      }
      const std::string label = "linkage " + phase_names_[a] + " -> " + phase_names_[b];
      const bool continuity =
          l["continuity"] ? boolean(l["continuity"], "'continuity' of " + label) : true;
      const bool has_constraints =
          l["constraints"] && l["constraints"].IsSequence() && l["constraints"].size() > 0;
      if (!continuity && !has_constraints) {
        fail(l, label +
                    " has neither continuity nor constraints; a linkage must constrain "
                    "something");
      }
      if (continuity) file_.problem.add_continuity(a, b);
      if (!l["constraints"]) continue;
      const ocp::Phase& pa = file_.problem.phase(a);
      const ocp::Phase& pb = file_.problem.phase(b);
      const int nxa = pa.num_states(), nxb = pb.num_states();
      // Linkage functions: inputs [xf_a, tf_a, x0_b, t0_b, p].
      Unit u(nxa + nxb + np + 2);
      u.context = label;
      u.kind = Unit::Kind::kLinkage;
      u.state_names = pa.state_names();
      u.state_names.insert(u.state_names.end(), pb.state_names().begin(), pb.state_names().end());
      for (int i = 0; i < nxa; ++i) declare_input(u, pa.state_names()[i] + "_f", i, between[0]);
      declare_input(u, "tf", nxa, between[0]);
      for (int i = 0; i < nxb; ++i) {
        declare_input(u, pb.state_names()[i] + "_0", nxa + 1 + i, between[1]);
      }
      declare_input(u, "t0", nxa + 1 + nxb, between[1]);
      declare_parameters(u, nxa + nxb + 2);
      declare_constants(u);
      const YAML::Node cs = l["constraints"];
      expect_sequence(cs, "the constraints of " + label);
      std::set<std::string> used;
      for (std::size_t j = 0; j < cs.size(); ++j) {
        const YAML::Node c = cs[j];
        const std::string ordinal_c = "constraint " + std::to_string(j + 1) + " of " + label;
        expect_map(c, ordinal_c);
        check_keys(c, kConstraintKeys, ordinal_c);
        const std::string cname = c["name"] ? identifier(c["name"], "the name of " + ordinal_c)
                                            : "linkage_" + std::to_string(j + 1);
        if (!used.insert(cname).second) {
          fail(c["name"] ? c["name"] : c, "duplicate constraint '" + cname + "'");
        }
        const std::string what = label + " constraint '" + cname + "'";
        const YAML::Node expr = require(c, "expression", what);
        const auto [lo, hi] = constraint_bounds(c, what);
        file_.problem.add_linkage(a, b, cname, VectorXd::Constant(1, lo), VectorXd::Constant(1, hi),
                                  function(u, what, {expr}, {what}, c));
      }
    }
  }

  // ---- Grids, guesses, solver, output -------------------------------------------------------

  GridSpec grid(const YAML::Node& n, const std::string& what) const {
    GridSpec g;
    if (!n) return g;
    expect_map(n, what);
    check_keys(n, kGridKeys, what);
    if (n["scheme"]) {
      const std::string s = scalar(n["scheme"], "'scheme' of " + what);
      if (std::find(kSchemeNames.begin(), kSchemeNames.end(), s) == kSchemeNames.end()) {
        fail(n["scheme"], "unknown scheme '" + s + "'" + suggestion(s, kSchemeNames) +
                              "; the schemes are: " + join(kSchemeNames));
      }
      g.scheme = transcription::parse_scheme(s);
      g.has_scheme = true;
    }
    if (n["intervals"] && n["nodes"]) {
      fail_key(n, "nodes", "give either 'intervals' or 'nodes' in " + what + ", not both");
    }
    if (n["intervals"]) {
      g.mesh = transcription::Mesh::uniform(
          integer(n["intervals"], "'intervals' of " + what, 1, kMaxIntervals));
      g.has_mesh = true;
    }
    if (n["nodes"]) {
      const YAML::Node nodes = n["nodes"];
      expect_sequence(nodes, "'nodes' of " + what);
      if (nodes.size() < 2 || nodes.size() > static_cast<std::size_t>(kMaxIntervals) + 1) {
        fail(nodes, "'nodes' of " + what + " needs between 2 and " +
                        std::to_string(kMaxIntervals + 1) + " values, got " +
                        std::to_string(nodes.size()));
      }
      VectorXd v(static_cast<Index>(nodes.size()));
      for (std::size_t i = 0; i < nodes.size(); ++i) {
        v[static_cast<Index>(i)] = number(nodes[i], "a node of " + what);
        if (i > 0 && !(v[i] > v[i - 1])) {
          fail(nodes[i], "the nodes of " + what +
                             " must increase strictly (normalised time "
                             "from 0 to 1)");
        }
      }
      if (v[0] != 0.0) fail(nodes[0], "the first node of " + what + " must be 0");
      if (v[v.size() - 1] != 1.0) {
        fail(nodes[nodes.size() - 1], "the last node of " + what + " must be 1");
      }
      g.mesh = transcription::Mesh(v);
      g.has_mesh = true;
    }
    return g;
  }

  // The top-level grid, then each phase's own, then the stage's (`over`), key by key.
  void parse_grids(const YAML::Node& top, const YAML::Node& over, const std::string& label) {
    const GridSpec all = grid(top, "'grid'");
    const GridSpec stage = grid(over, "'grid' of " + label);
    const int phases = file_.problem.num_phases();
    file_.solve.grids.clear();
    for (int i = 0; i < phases; ++i) {
      GridSpec g = all;
      if (i < static_cast<int>(phase_grid_nodes_.size()) && phase_grid_nodes_[i]) {
        const GridSpec own =
            grid(phase_grid_nodes_[i], "the grid of phase '" + phase_names_[i] + "'");
        if (own.has_scheme) g.scheme = own.scheme;
        if (own.has_mesh) g.mesh = own.mesh;
      }
      if (stage.has_scheme) g.scheme = stage.scheme;
      if (stage.has_mesh) g.mesh = stage.mesh;
      transcription::PhaseGrid pg;
      pg.scheme = g.scheme;
      pg.mesh = g.mesh;
      file_.solve.grids.push_back(pg);
    }
  }

  void parse_guess(const YAML::Node& n) {
    if (!n) return;
    expect_map(n, "'guess'");
    check_keys(n, kGuessKeys, "'guess'");
    if (n["from"] && n["phases"]) {
      fail_key(n, "phases", "give either 'from' or 'phases' in 'guess', not both");
    }
    if (n["from"]) {
      const YAML::Node from = n["from"];
      std::string p = resolve(scalar(from, "'from' of 'guess' (a result file or folder)"));
      std::error_code ec;
      if (fs::is_directory(p, ec)) p = (fs::path(p) / "result.json").string();
      if (!fs::is_regular_file(p, ec)) {
        fail(from, "cannot read the guess: '" + p +
                       "' is not a result file (result.json or the "
                       "folder holding it)");
      }
      const bool multipliers =
          !n["multipliers"] || boolean(n["multipliers"], "'multipliers' of 'guess'");
      solution::Solution s;
      try {
        s = solution::read_json(p, multipliers);
      } catch (const InputError& e) {
        fail(from, std::string("cannot read the guess: ") + e.what());
      }
      const ocp::Problem& problem = file_.problem;
      if (static_cast<int>(s.phases.size()) != problem.num_phases()) {
        fail(from, "the guess '" + p + "' has " + std::to_string(s.phases.size()) +
                       " phases; the problem has " + std::to_string(problem.num_phases()));
      }
      for (int i = 0; i < problem.num_phases(); ++i) {
        const ocp::Phase& ph = problem.phase(i);
        if (s.phases[i].num_states() != ph.num_states() ||
            s.phases[i].num_controls() != ph.num_controls()) {
          fail(from, "the guess's phase '" + s.phases[i].name + "' has " +
                         std::to_string(s.phases[i].num_states()) + " states and " +
                         std::to_string(s.phases[i].num_controls()) + " controls; phase '" +
                         ph.name() + "' has " + std::to_string(ph.num_states()) + " and " +
                         std::to_string(ph.num_controls()));
        }
      }
      file_.start = std::move(s);
      file_.start_path = p;
      file_.start_multipliers = multipliers;
      file_.key_locations["guess.from"] = location(from);
      return;
    }
    if (n["multipliers"]) fail(n["multipliers"], "'multipliers' of 'guess' needs 'from'");
    if (!n["phases"]) fail(n, "'guess' needs 'from' (a result file) or 'phases' (points)");
    std::vector<std::string> names;
    for (int i = 0; i < file_.problem.num_phases(); ++i) {
      names.push_back(file_.problem.phase(i).name());
    }
    const YAML::Node phases = n["phases"];
    for (const auto& [key, value] : named_entries(phases, "'phases' of 'guess'")) {
      const auto it = std::find(names.begin(), names.end(), key);
      if (it == names.end()) {
        fail_key(phases, key,
                 "unknown phase '" + key + "' in 'guess'" + suggestion(key, names) +
                     "; the phases are: " + join(names));
      }
      parse_phase_guess(file_.problem.phase(static_cast<int>(it - names.begin())), value);
    }
  }

  void parse_phase_guess(ocp::Phase& phase, const YAML::Node& n) {
    const std::string label = "the guess of phase '" + phase.name() + "'";
    expect_map(n, label);
    check_keys(n, kPhaseGuessKeys, label);
    const YAML::Node time = require(n, "time", label);
    expect_sequence(time, "'time' of " + label);
    const Index k = static_cast<Index>(time.size());
    if (k < 2)
      fail(time, "'time' of " + label + " needs at least 2 points, got " + std::to_string(k));
    ocp::Guess g;
    g.time.resize(k);
    for (Index i = 0; i < k; ++i) {
      g.time[i] = number(time[static_cast<std::size_t>(i)], "a time of " + label);
      if (!std::isfinite(g.time[i]))
        fail(time[static_cast<std::size_t>(i)], "guess times must be finite");
      if (i > 0 && !(g.time[i] > g.time[i - 1])) {
        fail(time[static_cast<std::size_t>(i)],
             "the times of " + label + " must increase strictly");
      }
    }
    auto rows = [&](const char* key, const std::vector<std::string>& names, const char* kind) {
      MatrixXd m(static_cast<Index>(names.size()), k);
      if (names.empty()) {
        if (n[key]) fail_key(n, key, "phase '" + phase.name() + "' has no " + kind + "s");
        return m;
      }
      const YAML::Node rows_node = require(n, key, label);
      const std::string what = std::string("'") + key + "' of " + label;
      std::vector<bool> given(names.size(), false);
      for (const auto& [name, value] : named_entries(rows_node, what)) {
        const auto it = std::find(names.begin(), names.end(), name);
        if (it == names.end()) {
          fail_key(rows_node, name,
                   "'" + name + "' in " + what + " is not a " + kind + suggestion(name, names) +
                       "; the " + kind + "s are: " + join(names));
        }
        const Index r = it - names.begin();
        given[r] = true;
        const std::string row_what = std::string(kind) + " '" + name + "' in " + label;
        if (value.IsSequence()) {
          if (static_cast<Index>(value.size()) != k) {
            fail(value, "expected " + std::to_string(k) + " values for " + row_what +
                            " (one per guess time), got " + std::to_string(value.size()));
          }
          for (Index j = 0; j < k; ++j) {
            m(r, j) = number(value[static_cast<std::size_t>(j)], row_what);
            if (!std::isfinite(m(r, j)))
              fail(value[static_cast<std::size_t>(j)], row_what + " must be finite");
          }
        } else {
          const double v = number(value, row_what);
          if (!std::isfinite(v)) fail(value, row_what + " must be finite");
          m.row(r).setConstant(v);
        }
      }
      for (std::size_t r = 0; r < names.size(); ++r) {
        if (!given[r]) {
          fail(rows_node, what + " has no values for " + kind + " '" + names[r] + "'");
        }
      }
      return m;
    };
    g.states = rows("states", phase.state_names(), "state");
    g.controls = rows("controls", phase.control_names(), "control");
    phase.set_guess(std::move(g));
  }

  // Applies the keys of `n` to the options parsed so far (a stage's over the top-level ones).
  void parse_solver(const YAML::Node& n, const std::string& what) {
    nlp::SolverOptions& o = file_.solve.solver;
    if (!n) return;
    expect_map(n, what);
    check_keys(n, kSolverKeys, what);
    auto positive = [&](const char* key, double& out) {
      if (!n[key]) return;
      const double v = number(n[key], std::string("'") + key + "' of " + what);
      if (!(v > 0.0) || std::isinf(v)) {
        fail(n[key], std::string("'") + key + "' of " + what + " must be a finite number > 0");
      }
      out = v;
    };
    positive("tolerance", o.tolerance);
    positive("constraint_tolerance", o.constraint_tolerance);
    positive("max_cpu_seconds", o.max_cpu_seconds);
    if (n["max_iterations"]) {
      o.max_iterations = integer(n["max_iterations"], "'max_iterations' of " + what, 0, 100000000);
    }
    if (n["hessian"]) {
      const std::string h = scalar(n["hessian"], "'hessian' of " + what);
      if (h != "exact" && h != "limited-memory") {
        fail(n["hessian"], "'hessian' of " + what + " must be exact or limited-memory, got '" + h +
                               "'" + suggestion(h, {"exact", "limited-memory"}));
      }
      o.exact_hessian = h == "exact";
    }
    if (n["user_scaling"]) o.user_scaling = boolean(n["user_scaling"], "'user_scaling' of " + what);
    if (n["linear_solver"]) {
      const std::string s = scalar(n["linear_solver"], "'linear_solver' of " + what);
      if (s != "mumps" && s != "ldlt") {
        fail(n["linear_solver"], "'linear_solver' of " + what + " must be mumps or ldlt, got '" +
                                     s + "'" + suggestion(s, {"mumps", "ldlt"}));
      }
      o.linear_solver = nlp::linear_solver_from_string(s);
    }
    if (n["factorise_ahead"]) {
      o.factorise_ahead = boolean(n["factorise_ahead"], "'factorise_ahead' of " + what);
    }
    if (n["ipopt"]) ipopt_options(n["ipopt"], "'ipopt' of " + what, "solver.ipopt.", o.ipopt);
  }

  // A map of Ipopt options, each value a number or a text; `key_prefix` + name locates each.
  void ipopt_options(const YAML::Node& n, const std::string& what, const std::string& key_prefix,
                     nlp::IpoptOptions& out) {
    for (const auto& [name, value] : named_entries(n, what)) {
      if (!value.IsScalar()) {
        fail(value,
             "expected a number or a text for Ipopt option '" + name + "', got " + kind_of(value));
      }
      out[name] = ipopt_value(value.Scalar());
      file_.key_locations[key_prefix + name] = location(value);
    }
  }

  // A tolerance: a finite number > 0, or (when `may_be_off`) off / inf for no limit.
  double tolerance(const YAML::Node& n, const std::string& what, bool may_be_off) const {
    if (n.IsScalar() && folded(n.Scalar()) == "off") {
      if (may_be_off) return kInf;
      fail(n, what + " must be a finite number > 0");
    }
    const double v = number(n, what);
    if (!(v > 0.0) || (std::isinf(v) && !may_be_off)) {
      fail(n, what + (may_be_off ? " must be a number > 0, or off (inf) for no limit"
                                 : " must be a finite number > 0"));
    }
    return v;
  }

  // Applies `refinement` (true, false or a map of RefinementOptions) to `r`; the keys of a map
  // replace those of the options parsed so far.
  void apply_refinement(const YAML::Node& n, const std::string& what,
                        std::optional<refine::RefinementOptions>& r) const {
    if (!n) return;
    if (n.IsScalar()) {
      if (boolean(n, what + " (true, false or a map of options)")) {
        if (!r) r.emplace();
      } else {
        r.reset();
      }
      return;
    }
    expect_map(n, what);
    check_keys(n, kRefinementKeys, what);
    if (!r) r.emplace();
    refine::RefinementOptions& o = *r;
    const auto key_what = [&](const char* key) { return std::string("'") + key + "' of " + what; };
    if (n["tolerance"]) o.tolerance = tolerance(n["tolerance"], key_what("tolerance"), false);
    if (n["criterion"]) {
      const std::string c = scalar(n["criterion"], key_what("criterion"));
      if (c != "relative" && c != "defect") {
        fail(n["criterion"], key_what("criterion") + " must be relative or defect, got '" + c +
                                 "'" + suggestion(c, kCriterionNames));
      }
      o.criterion =
          c == "relative" ? refine::Criterion::kRelativeError : refine::Criterion::kDefect;
    }
    if (n["violation_tolerance"]) {
      o.violation_tolerance =
          tolerance(n["violation_tolerance"], key_what("violation_tolerance"), true);
    }
    if (n["optimality_tolerance"]) {
      o.optimality_tolerance =
          tolerance(n["optimality_tolerance"], key_what("optimality_tolerance"), true);
    }
    if (n["max_rounds"]) {
      o.max_rounds = integer(n["max_rounds"], key_what("max_rounds"), 1, kMaxRefinementRounds);
    }
    if (n["max_intervals"]) {
      o.max_intervals = integer(n["max_intervals"], key_what("max_intervals"), 1, kMaxIntervals);
    }
    if (n["max_insert"]) {
      o.max_insert = integer(n["max_insert"], key_what("max_insert"), 1, kMaxInsert);
    }
    if (n["safety"]) {
      const double v = number(n["safety"], key_what("safety"));
      if (!(v > 0.0 && v <= 1.0)) fail(n["safety"], key_what("safety") + " must lie in (0, 1]");
      o.safety = v;
    }
    if (n["trapezoidal_first"]) {
      o.trapezoidal_first = boolean(n["trapezoidal_first"], key_what("trapezoidal_first"));
    }
  }

  void parse_output(const YAML::Node& n) {
    OutputOptions& o = file_.output;
    o.folder = (fs::path("results") / file_.name).string();
    if (!n) return;
    expect_map(n, "'output'");
    check_keys(n, kOutputKeys, "'output'");
    if (n["folder"]) {
      const std::string f = scalar(n["folder"], "'folder' of 'output'");
      if (f.empty()) fail(n["folder"], "'folder' of 'output' is empty");
      o.folder = resolve(f);
      o.folder_from_file = true;
      file_.key_locations["output.folder"] = location(n["folder"]);
    }
    if (n["plots"]) {
      const YAML::Node p = n["plots"];
      if (p.IsScalar()) {
        o.plot_states = o.plot_controls = o.plot_path = o.plot_costates = o.plot_hamiltonian =
            boolean(p, "'plots' of 'output'");
      } else {
        expect_sequence(p,
                        "'plots' of 'output' (true, false, or a list of states, controls, "
                        "path, costates, hamiltonian)");
        o.plot_states = o.plot_controls = o.plot_path = o.plot_costates = o.plot_hamiltonian =
            false;
        for (std::size_t i = 0; i < p.size(); ++i) {
          const std::string s = scalar(p[i], "an entry of 'plots'");
          if (s == "states") {
            o.plot_states = true;
          } else if (s == "controls") {
            o.plot_controls = true;
          } else if (s == "path") {
            o.plot_path = true;
          } else if (s == "costates") {
            o.plot_costates = true;
          } else if (s == "hamiltonian") {
            o.plot_hamiltonian = true;
          } else {
            fail(p[i], "unknown plot '" + s + "'" + suggestion(s, kPlotNames) +
                           "; the plots are: " + join(kPlotNames));
          }
        }
      }
    }
    if (n["plot_format"]) {
      const std::string f = scalar(n["plot_format"], "'plot_format' of 'output'");
      if (std::find(kPlotFormats.begin(), kPlotFormats.end(), f) == kPlotFormats.end()) {
        fail(n["plot_format"], "unknown plot format '" + f + "'" + suggestion(f, kPlotFormats) +
                                   "; the formats are: " + join(kPlotFormats));
      }
      o.plot_format = f;
    }
    if (n["samples_per_interval"]) {
      o.samples_per_interval =
          integer(n["samples_per_interval"], "'samples_per_interval' of 'output'", 1,
                  kMaxSamplesPerInterval);
    }
  }

  // ---- The route: continuation stages, seed, sweep --------------------------------------------

  // A key of a stage, or a missing node for the problem itself (no stage).
  YAML::Node key_of(const YAML::Node& stage, const char* key) const {
    return stage.IsDefined() && stage.IsMap() ? stage[key] : empty_map_["missing"];
  }

  void parse_route(const YAML::Node& root) {
    std::vector<YAML::Node> stages;
    if (const YAML::Node cont = root["continuation"]) {
      expect_sequence(cont, "'continuation' (a list of stages)");
      if (cont.size() == 0) fail(cont, "'continuation' needs at least one stage");
      std::map<std::string, std::size_t> seen;
      for (std::size_t i = 0; i < cont.size(); ++i) {
        const YAML::Node stage = cont[i];
        const std::string ordinal = "stage " + std::to_string(i + 1) + " of 'continuation'";
        expect_map(stage, ordinal);
        check_keys(stage, kStageKeys, ordinal, true);
        std::string name = "stage_" + std::to_string(i + 1);
        if (stage["name"]) {
          name = scalar(stage["name"], "the name of " + ordinal);
          if (!is_file_name(name)) {
            fail(stage["name"], "the name of " + ordinal +
                                    " must be letters, digits, '_', '-' or '.', got '" + name +
                                    "'");
          }
        }
        const auto [pos, inserted] = seen.emplace(name, i + 1);
        if (!inserted) {
          fail(stage["name"] ? stage["name"] : stage,
               "duplicate stage name '" + name + "' (stage " + std::to_string(pos->second) +
                   " has it too)");
        }
        stages.push_back(stage);
        stage_names_.push_back(name);
      }
      file_.continuation = true;
    } else {
      stages.push_back(empty_map_["missing"]);
      stage_names_.push_back(file_.name);
    }
    if (root["seed"] && root["guess"]) {
      fail_key(root, "seed", "give either 'seed' (the model's seeder) or 'guess', not both");
    }
    parse_seed(root["seed"]);
    parse_sweep(root["sweep"]);
    const int member = options_.sweep_member;
    const int members = file_.sweep ? static_cast<int>(file_.sweep->values.size()) : 1;
    if (member < 0 || member >= members) {
      throw InputError(path_ + ": sweep member " + std::to_string(member + 1) +
                       " does not exist; " +
                       (file_.sweep ? "the sweep has " + std::to_string(members) + " members"
                                    : std::string("the file has no sweep")));
    }
    std::vector<StageFile> route = build_route(root, stages, member);
    if (file_.sweep) {
      Sweep& sweep = *file_.sweep;
      if (sweep_stages_.empty()) {
        const std::vector<std::string> candidates(sweep_candidates_.begin(),
                                                  sweep_candidates_.end());
        const std::vector<std::string> models(sweep_models_.begin(), sweep_models_.end());
        std::string owner = "a constant of the file";
        if (!models.empty()) {
          owner = std::string("a numeric argument of model") + (models.size() > 1 ? "s " : " ") +
                  "'" + join(models) + "'" + (sweep_expressions_ ? " or a constant" : "");
        }
        fail_location(sweep_argument_location_, "the sweep argument '" + sweep.argument +
                                                    "' is not " + owner +
                                                    suggestion(sweep.argument, candidates) +
                                                    "; the candidates are: " + join(candidates));
      }
      sweep.stages = sweep_stages_;
      sweep.from_stage = from_stage_index(route);
      if (options_.check_sweep_members) {
        for (int k = 0; k < members; ++k) {
          if (k == member) continue;
          try {
            build_route(root, stages, k);
          } catch (const ProblemFileError& e) {
            fail(sweep_value_nodes_[static_cast<std::size_t>(k)],
                 "sweep member " + std::to_string(k + 1) + " (" + sweep.argument + " = " +
                     format_number(sweep.values[static_cast<std::size_t>(k)]) + "): " + e.reason() +
                     (e.where().line > 0 ? " (at " + e.where().str() + ")" : std::string()));
          }
        }
      }
    }
    file_.stages = std::move(route);
    const StageFile& last = file_.stages.back();
    file_.builtin = last.builtin;
    file_.problem = last.problem;
    file_.solve = last.solve;
    file_.refinement = last.refinement;
    file_.expressions = last.expressions;
    if (file_.seed) {
      const StageFile& first = file_.stages.front();
      const BuiltinModel* model =
          first.builtin.empty() ? nullptr : ModelRegistry::builtin().find(first.builtin);
      if (model == nullptr || !model->seed) {
        std::vector<std::string> seeded;
        for (const std::string& n : ModelRegistry::builtin().names()) {
          if (ModelRegistry::builtin().find(n)->seed) seeded.push_back(n);
        }
        fail_location(
            file_.key_locations.at("seed"),
            "'seed' needs a built-in model with a seeder; " +
                (first.builtin.empty() ? std::string("the first stage is a model of expressions")
                                       : "model '" + first.builtin + "' has none") +
                " (the models with seeders: " + join(seeded) + ")");
      }
    }
  }

  std::vector<StageFile> build_route(const YAML::Node& root, const std::vector<YAML::Node>& stages,
                                     int member) {
    sweep_value_.reset();
    if (file_.sweep) sweep_value_ = file_.sweep->values[static_cast<std::size_t>(member)];
    sweep_stages_.clear();
    std::vector<StageFile> route;
    for (std::size_t i = 0; i < stages.size(); ++i) {
      route.push_back(build_stage(root, stages[i], static_cast<int>(i)));
    }
    return route;
  }

  // The stage's keys replace the top-level ones; the grid, solver and refinement maps key by key,
  // the model's parameters and the constants by name.
  StageFile build_stage(const YAML::Node& root, const YAML::Node& stage, int index) {
    stage_name_ = stage_names_[static_cast<std::size_t>(index)];
    const std::string label = file_.continuation ? "stage '" + stage_name_ + "'" : "the file";
    file_.problem = ocp::Problem();
    file_.solve = SolveOptions();
    file_.builtin.clear();
    file_.expressions.clear();
    model_arguments_ = ModelArguments();
    constants_ = ExpressionCompiler(0);
    constant_list_.clear();
    parameter_names_.clear();
    parameter_nodes_.clear();
    phase_names_.clear();
    phase_grid_nodes_.clear();

    const YAML::Node stage_model = key_of(stage, "model");
    const YAML::Node stage_constants = key_of(stage, "constants");
    if (stage_model || root["model"]) {
      parse_builtin(root["model"], stage_model, label);
      if (stage_constants) {
        fail_key(stage, "constants",
                 "'constants' of " + label + " need a model of expressions; " + label +
                     " uses the built-in model '" + file_.builtin +
                     "' (change its arguments in 'model: {parameters: ...}')");
      }
    } else {
      if (!root["phases"]) {
        fail(stage, "missing required key: " + label +
                        " has no 'model', and the file has neither 'model' nor 'phases' for it "
                        "to inherit");
      }
      parse_expression_model(root, stage_constants, label);
    }
    parse_grids(root["grid"], key_of(stage, "grid"), label);
    if (index == 0) parse_guess(root["guess"]);
    parse_solver(root["solver"], "'solver'");
    parse_solver(key_of(stage, "solver"), "'solver' of " + label);

    StageFile s;
    s.name = stage_name_;
    apply_refinement(root["refinement"], "'refinement'", s.refinement);
    apply_refinement(key_of(stage, "refinement"), "'refinement' of " + label, s.refinement);
    if (const YAML::Node w = key_of(stage, "warm_start_multipliers")) {
      s.warm_start_multipliers = boolean(w, "'warm_start_multipliers' of " + label);
    }
    s.builtin = file_.builtin;
    s.arguments = model_arguments_;
    s.problem = std::move(file_.problem);
    s.solve = file_.solve;
    s.expressions = std::move(file_.expressions);
    return s;
  }

  void parse_seed(const YAML::Node& n) {
    if (!n) return;
    file_.key_locations["seed"] = location(n);
    if (n.IsScalar()) {
      file_.seed = boolean(n, "'seed' (true, false or {from: model})");
      return;
    }
    expect_map(n, "'seed' (true, false or {from: model})");
    check_keys(n, kSeedKeys, "'seed'");
    const YAML::Node from = require(n, "from", "'seed'");
    const std::string f = scalar(from, "'from' of 'seed'");
    if (f != "model") {
      fail(from, "unknown seed source '" + f + "'" + suggestion(f, {"model"}) +
                     "; a seed comes from 'model' (the built-in model's seeder)");
    }
    file_.seed = true;
  }

  void parse_sweep(const YAML::Node& n) {
    if (!n) return;
    expect_map(n, "'sweep'");
    check_keys(n, kSweepKeys, "'sweep'");
    Sweep s;
    const YAML::Node argument = require(n, "argument", "'sweep'");
    s.argument = identifier(argument, "'argument' of 'sweep'");
    sweep_argument_location_ = location(argument);
    const YAML::Node values = require(n, "values", "'sweep'");
    expect_sequence(values, "'values' of 'sweep'");
    if (values.size() == 0) fail(values, "'values' of 'sweep' needs at least one value");
    if (values.size() > kMaxSweepValues) {
      fail(values, "'values' of 'sweep' has " + std::to_string(values.size()) +
                       " values; at most " + std::to_string(kMaxSweepValues));
    }
    for (std::size_t i = 0; i < values.size(); ++i) {
      const std::string what = "value " + std::to_string(i + 1) + " of 'sweep'";
      const double v = number(values[i], what);
      if (!std::isfinite(v)) fail(values[i], what + " must be finite");
      s.values.push_back(v);
      sweep_value_nodes_.push_back(values[i]);
    }
    if (n["warm_start"]) {
      const std::string w = scalar(n["warm_start"], "'warm_start' of 'sweep'");
      std::vector<std::string> names;
      for (SweepWarmStart k : kWarmStarts) names.push_back(to_string(k));
      const auto it = std::find(names.begin(), names.end(), w);
      if (it == names.end()) {
        fail(n["warm_start"], "'warm_start' of 'sweep' must be neighbour, secant or none, got '" +
                                  w + "'" + suggestion(w, names));
      }
      s.warm_start = kWarmStarts[static_cast<std::size_t>(it - names.begin())];
    }
    if (n["from_stage"]) {
      from_stage_name_ = scalar(n["from_stage"], "'from_stage' of 'sweep'");
      from_stage_node_ = n["from_stage"];
      if (s.warm_start == SweepWarmStart::kNone) {
        fail(n["from_stage"],
             "'from_stage' of 'sweep' needs warm starts ('warm_start' neighbour or "
             "secant): cold members run every stage");
      }
    }
    if (n["neighbour_ipopt"]) {
      if (s.warm_start == SweepWarmStart::kNone) {
        fail(n["neighbour_ipopt"],
             "'neighbour_ipopt' of 'sweep' needs warm starts ('warm_start' neighbour or "
             "secant): cold members start as the file says");
      }
      ipopt_options(n["neighbour_ipopt"], "'neighbour_ipopt' of 'sweep'", "sweep.neighbour_ipopt.",
                    s.neighbour_ipopt);
    }
    file_.sweep = std::move(s);
  }

  // The index of `from_stage` in the route; the sweep's argument must reach it or a later stage,
  // or the warm members would all solve the same problem.
  int from_stage_index(const std::vector<StageFile>& route) const {
    if (from_stage_name_.empty()) return 0;
    std::vector<std::string> names;
    for (const StageFile& s : route) names.push_back(s.name);
    const auto it = std::find(names.begin(), names.end(), from_stage_name_);
    if (it == names.end()) {
      fail(from_stage_node_, "'from_stage' of 'sweep' names no stage: '" + from_stage_name_ + "'" +
                                 suggestion(from_stage_name_, names) +
                                 "; the stages are: " + join(names));
    }
    const int index = static_cast<int>(it - names.begin());
    const bool reached =
        std::any_of(sweep_stages_.begin(), sweep_stages_.end(),
                    [&](const auto& s) { return std::find(it, names.end(), s) != names.end(); });
    if (!reached) {
      fail(from_stage_node_, "the sweep argument '" + file_.sweep->argument +
                                 "' is taken only by stages before 'from_stage' '" +
                                 from_stage_name_ + "' (" + join(sweep_stages_) +
                                 "): the warm members would all solve the same problem");
    }
    return index;
  }

  struct Constant {
    std::string name;
    double value;
    YAML::Node node;
  };

  std::string path_;
  ParseOptions options_;
  fs::path dir_;
  std::vector<std::string> lines_;
  ProblemFile file_;
  // Lookups in it give missing nodes (for stages that do not exist).
  const YAML::Node empty_map_{YAML::NodeType::Map};
  // The route being built: the stages' names, the stage at hand, its model's arguments.
  std::vector<std::string> stage_names_;
  std::string stage_name_;
  ModelArguments model_arguments_;
  // The sweep: the value of the member being built, the stages that took it, and the names it
  // could have meant (for messages).
  std::optional<double> sweep_value_;
  std::vector<std::string> sweep_stages_;
  std::set<std::string> sweep_candidates_;
  std::set<std::string> sweep_models_;
  bool sweep_expressions_ = false;  // some stage is a model of expressions
  FileLocation sweep_argument_location_;
  std::string from_stage_name_;
  YAML::Node from_stage_node_;
  std::vector<YAML::Node> sweep_value_nodes_;
  ExpressionCompiler constants_{0};
  std::vector<Constant> constant_list_;
  std::vector<std::string> parameter_names_;
  std::vector<YAML::Node> parameter_nodes_;
  std::vector<std::string> phase_names_;
  std::vector<YAML::Node> phase_grid_nodes_;
};

}  // namespace

const std::vector<std::string>& problem_file_keys() {
  return kTopLevelKeys;
}

ProblemFile parse_problem_file(const std::string& text, const std::string& path,
                               const ParseOptions& options) {
  Parser parser(path, text, options);
  try {
    return parser.parse(text);
  } catch (const YAML::Exception& e) {
    // Conversions inside yaml-cpp that the schema walk did not foresee.
    FileLocation l{path, e.mark.line >= 0 ? e.mark.line + 1 : 0,
                   e.mark.line >= 0 ? e.mark.column + 1 : 0};
    throw ProblemFileError(l, "malformed YAML: " + e.msg);
  }
}

ProblemFile load_problem_file(const std::string& path, const ParseOptions& options) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    throw ProblemFileError(FileLocation{path, 0, 0}, "is a folder, not a problem file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ProblemFileError(FileLocation{path, 0, 0}, "cannot open the problem file");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return parse_problem_file(bytes.str(), path, options);
}

}  // namespace dcol::io
