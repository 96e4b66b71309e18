// Problem files: a YAML document that states an optimal control problem (a built-in model by
// name, or states, controls, parameters, constants, definitions, dynamics, constraints and
// costs as expressions), its grids and schemes, its initial guess, solver options and outputs.
// The schema, key by key, is docs/problem_files.md.
//
// Every error in a file is a ProblemFileError naming the file, the 1-based line and column and
// what was expected; what() also shows the offending line with a caret. Paths inside a file
// (guess.from, output.folder, path arguments of built-in models) are relative to its folder.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "dcol/core/error.hpp"
#include "dcol/io/expression_function.hpp"
#include "dcol/ocp/problem.hpp"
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
  int samples_per_interval = 10;  // of the dense grid of trajectory.csv and the plots
};

struct ProblemFile {
  std::string path;         // as given
  std::string name;         // `name`, else the file's stem
  std::string description;  // `description`, may be empty
  std::string builtin;      // the built-in model's name; empty for a model of expressions
  std::string hash;         // of the file's bytes, see kHashAlgorithm
  ocp::Problem problem;
  SolveOptions solve;                       // grids (one per phase) and solver options; no callback
  std::optional<solution::Solution> start;  // from `guess: {from: ...}`
  std::string start_path;
  OutputOptions output;
  // The functions built from expressions, for explaining non-finite values.
  std::vector<ExpressionSource> expressions;
  // Where some keys' values are, for messages raised after parsing (an option Ipopt rejects, an
  // output folder that cannot be made): "solver.ipopt.NAME", "output.folder", "guess.from".
  std::map<std::string, FileLocation> key_locations;
};

// The hash of a problem file recorded in results: 64-bit FNV-1a of the bytes, 16 hex digits.
inline constexpr const char* kHashAlgorithm = "FNV-1a-64";
std::string fnv1a64_hex(const std::string& bytes);

// Reads and parses the file at `path`; throws ProblemFileError (an InputError).
ProblemFile load_problem_file(const std::string& path);
// Parses `text` as if read from `path` (used in messages and to resolve relative paths).
ProblemFile parse_problem_file(const std::string& text, const std::string& path);

// The top-level keys a problem file accepts, in the order the reference lists them.
const std::vector<std::string>& problem_file_keys();

}  // namespace dcol::io
