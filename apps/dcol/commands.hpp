// The commands behind cli::run, each on its parsed arguments. Internal to the CLI layer.
#pragma once

#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "cli.hpp"
#include "dcol/io/problem_file.hpp"
#include "output.hpp"
#include "route.hpp"

namespace dcol::cli {

// Wrong arguments: reported with a pointer to the command's --help, exit code kBadInput.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Verbosity {
  bool quiet = false;
  bool verbose = false;
};

// Overrides of the problem file's grids and solver options from the command line.
struct Overrides {
  std::optional<std::string> scheme;
  std::optional<int> intervals;
  std::optional<double> tolerance;
  std::optional<int> max_iterations;
  std::optional<int> threads;  // evaluation threads per process, 0: one per core
  std::vector<std::pair<std::string, std::string>> ipopt;  // name, value as typed
};

struct SolveArgs {
  std::string file;
  std::string output;  // empty: the file's output folder
  Overrides overrides;
  bool no_plots = false;
  std::optional<std::string> plot_format;  // overrides the file's output.plot_format
  Verbosity verbosity;
  int jobs = 1;  // a sweep's members in this many processes
  // A sweep's members first..last (1-based, inclusive) only, as one chunk; 0: every member.
  int first_member = 0;
  int last_member = 0;
};

struct SeedArgs {
  std::string file;
  std::string output;  // empty: the file's output folder with /seed appended
  bool no_plots = false;
  std::optional<std::string> plot_format;  // overrides the file's output.plot_format
  Verbosity verbosity;
};

struct CheckArgs {
  std::string file;
  Overrides overrides;
  double threshold = 1e-6;  // largest acceptable error of a derivative entry
  int worst = 5;            // entries listed per kind
  Verbosity verbosity;
};

struct PlotArgs {
  std::string result;  // the result folder (or its result.json)
  std::string output;  // empty: the result folder
  std::string plot_format = "svg";
  Verbosity verbosity;
};

struct SimulateArgs {
  std::string result;  // the result folder (or its result.json)
  std::string output;  // empty: the result folder
  double relative_tolerance = 1e-10;
  double absolute_tolerance = 1e-12;
  int samples_per_interval = 10;
  Verbosity verbosity;
};

int solve_command(const SolveArgs& args, std::ostream& out, std::ostream& err);
int check_command(const CheckArgs& args, std::ostream& out, std::ostream& err);
int plot_command(const PlotArgs& args, std::ostream& out, std::ostream& err);
int simulate_command(const SimulateArgs& args, std::ostream& out, std::ostream& err);
int seed_command(const SeedArgs& args, std::ostream& out, std::ostream& err);
// `dcol solve` of a file with `sweep` (solve_command hands it over after parsing).
int sweep_command(const SolveArgs& args, const io::ProblemFile& file, std::ostream& out,
                  std::ostream& err);

// A route solved and its result folder written.
struct RouteRun {
  RouteOutcome route;
  int code = kNotSolved;
  bool written = false;  // false after an evaluation error that left no solution to write
  OutputReport report;
  std::string diagnosis;  // the explanation of an evaluation error, or empty
};
// Runs the file's route from `start` (or the file's own start) and writes the result folder that
// `request` describes; throws InputError (located in the file) for options the solver rejects.
RouteRun solve_and_write(const io::ProblemFile& file, const solution::Solution* start,
                         const Progress& progress, OutputRequest request);

// Applies the overrides to a parsed file (every stage of its route); throws UsageError for values
// no problem accepts.
void apply_overrides(const Overrides& overrides, io::ProblemFile& file);
// "result.json" inside a folder, or the path itself when it names a file.
std::string result_json_path(const std::string& result);
std::string format_number(double v, int digits = 10);
// An InputError's message from a solve, with the file position of the Ipopt option it concerns
// when the message names one from the file.
std::string locate_solver_error(const io::ProblemFile& file, const std::string& message);
// Ipopt's verdict on every stage's options and, for a sweep with warm starts, on its warm
// members' (neighbour_ipopt), before anything is solved: a misspelt option in a late stage is an
// error at once, not after the stages before it. Throws the located InputError.
void check_solver_options(const io::ProblemFile& file);
// The solver options of the first stage a warm-started sweep member runs: the stage's own, with
// dcol::neighbour_solver_options unless the stage is refined (they would also reach its later
// rounds, whose starts are mapped from coarser meshes), then the sweep's neighbour_ipopt (in
// every round of a refined stage).
nlp::SolverOptions warm_member_options(const io::Sweep& sweep, const io::StageFile& stage);
// Locates the option errors of a warm member's solve at neighbour_ipopt for the names it sets.
void locate_at_neighbour_ipopt(const io::Sweep& sweep, io::ProblemFile& file);
// The path of the dcol executable for child processes: set_executable_path(), else
// $DCOL_EXECUTABLE, else empty.
std::string executable_path();

}  // namespace dcol::cli
