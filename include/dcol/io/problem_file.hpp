// Problem files: a YAML document that states an optimal control problem (a built-in model by
// name, or states, controls, parameters, constants, definitions, dynamics, constraints and
// costs as expressions), its grids and schemes, its initial guess, solver options and outputs.
// The schema, key by key, is docs/problem_files.md.
//
// Every error in a file is a ProblemFileError naming the file, the 1-based line and column and
// what was expected; what() also shows the offending line with a caret. Paths inside a file
// (guess.from, output.folder, path arguments of built-in models) are relative to its folder.
//
// A file describes a route of one or more solves (StageFile): without `continuation` the problem
// itself, with it one per stage, each stage the top-level keys with the stage's replacements.
// With `sweep` the file describes a family of such routes, one per value of a model argument or
// constant; a parse builds the route of one member (ParseOptions::sweep_member).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "dcol/core/error.hpp"
#include "dcol/io/expression_function.hpp"
#include "dcol/io/model_registry.hpp"
#include "dcol/ocp/problem.hpp"
#include "dcol/refine/refinement.hpp"
#include "dcol/solution/solution.hpp"
#include "dcol/solve.hpp"

namespace dcol::io {

// A position in a file: 1-based line and column (0 when unknown).
struct FileLocation {
  std::string path;
  int line = 0;
  int column = 0;
  // "path:line:column", or "path" without a position.
  std::string str() const;
};

class ProblemFileError : public InputError {
 public:
  // `excerpt` is the offending source line with a caret line under it, or empty.
  ProblemFileError(FileLocation where, std::string reason, std::string excerpt = {});
  const FileLocation& where() const { return where_; }
  const std::string& reason() const { return reason_; }

 private:
  FileLocation where_;
  std::string reason_;
};

struct OutputOptions {
  std::string folder;  // where results go; a relative path is relative to the working directory
  bool folder_from_file = false;  // given in the file; false: the default results/<name>
  bool plot_states = true;
  bool plot_controls = true;
  bool plot_path = true;
  bool plot_costates = true;
  bool plot_hamiltonian = true;
  std::string plot_format = "svg";  // "svg" (written by dcol) or "png" (made by gnuplot)
  bool any_plot() const {
    return plot_states || plot_controls || plot_path || plot_costates || plot_hamiltonian;
  }
  int samples_per_interval = 10;  // of the dense grid of trajectory.csv and the plots
};

// One solve of a file's route, complete: the top-level keys with the stage's replacements.
struct StageFile {
  std::string name;          // the stage's `name`; the file's name without `continuation`
  std::string builtin;       // the built-in model's name; empty for a model of expressions
  ModelArguments arguments;  // the built-in's arguments, defaults included (for its seeder)
  ocp::Problem problem;
  SolveOptions solve;  // grids (one per phase) and solver options; no callback
  std::optional<refine::RefinementOptions> refinement;
  // Take the multipliers of the solution this stage starts from (the previous stage's, or for the
  // first stage a result given by `guess.from` or a sweep neighbour) along with its values.
  bool warm_start_multipliers = true;
  std::vector<ExpressionSource> expressions;
};

// How a sweep's members start: cold; from the first-stage solution of the member before; or from
// the secant through the two members before (continuation.hpp's secant_prediction).
enum class SweepWarmStart { kNone, kNeighbour, kSecant };
// The problem file's name of each (`warm_start` of `sweep`).
inline const char* to_string(SweepWarmStart w) {
  switch (w) {
    case SweepWarmStart::kNeighbour:
      return "neighbour";
    case SweepWarmStart::kSecant:
      return "secant";
    case SweepWarmStart::kNone:
      break;
  }
  return "none";
}

// `sweep`: a family of routes that differ in one number.
struct Sweep {
  std::string argument;  // a numeric argument of a built-in model, or a constant
  std::vector<double> values;
  SweepWarmStart warm_start = SweepWarmStart::kNeighbour;
  // A warm-started member skips the stages before this one (`from_stage`, the first by default)
  // and starts it from the earlier members' solutions of the same stage.
  int from_stage = 0;
  // Ipopt options for the first stage a warm-started member runs, over the stage's own options
  // and dcol::neighbour_solver_options, in every round when that stage is refined
  // (`neighbour_ipopt`).
  nlp::IpoptOptions neighbour_ipopt;
  std::vector<std::string> stages;  // the names of the stages that take the argument
};

struct ProblemFile {
  std::string path;         // as given
  std::string name;         // `name`, else the file's stem
  std::string description;  // `description`, may be empty
  std::string hash;         // of the file's bytes, see kHashAlgorithm
  // The last stage's model, problem, options and expressions (the problem whose solution is the
  // result); for a single solve, the problem.
  std::string builtin;  // the built-in model's name; empty for a model of expressions
  ocp::Problem problem;
  SolveOptions solve;  // grids (one per phase) and solver options; no callback
  std::optional<refine::RefinementOptions> refinement;
  // The route, in order: one stage per entry of `continuation`, or the problem alone.
  std::vector<StageFile> stages;
  bool continuation = false;  // `continuation` was given
  bool seed = false;          // the first stage starts from its built-in model's seeder
  std::optional<Sweep> sweep;
  int sweep_member = 0;                     // with `sweep`: the member the stages were built for
  std::optional<solution::Solution> start;  // from `guess: {from: ...}`, for the first stage
  std::string start_path;
  bool start_multipliers = true;  // false: `guess: {multipliers: false}`, the values alone
  OutputOptions output;
  // The functions built from expressions, for explaining non-finite values.
  std::vector<ExpressionSource> expressions;
  // Where some keys' values are, for messages raised after parsing (an option Ipopt rejects, an
  // output folder that cannot be made, a seeder that fails): "solver.ipopt.NAME",
  // "output.folder", "guess.from", "seed".
  std::map<std::string, FileLocation> key_locations;
};

// An Ipopt option's value from its text, in a file or on the command line: an integer when the
// whole text is one within int's range, else a finite number, else the text.
nlp::IpoptValue ipopt_value(const std::string& text);

// The hash of a problem file recorded in results: 64-bit FNV-1a of the bytes, 16 hex digits.
inline constexpr const char* kHashAlgorithm = "FNV-1a-64";
std::string fnv1a64_hex(const std::string& bytes);

struct ParseOptions {
  // With `sweep`: the member (0-based) whose value the stages take; InputError when out of range.
  int sweep_member = 0;
  // Build every member's route once, so that a value no member can take is an error at once.
  bool check_sweep_members = true;
};

// Reads and parses the file at `path`; throws ProblemFileError (an InputError).
ProblemFile load_problem_file(const std::string& path, const ParseOptions& options = {});
// Parses `text` as if read from `path` (used in messages and to resolve relative paths).
ProblemFile parse_problem_file(const std::string& text, const std::string& path,
                               const ParseOptions& options = {});

// The top-level keys a problem file accepts, in the order the reference lists them.
const std::vector<std::string>& problem_file_keys();

}  // namespace dcol::io
