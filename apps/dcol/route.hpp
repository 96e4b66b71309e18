// Running a problem file's route: its stages in order (each through solve_continuation, started
// from the stage before it with values and multipliers), the first stage from a given solution (a
// sweep neighbour), else from `guess.from`, else from the model's seeder when the file asks for
// it, else from the problem's own guess. Progress (stage starts and ends, refinement rounds, Ipopt
// iterations) goes to a stream. Internal to the CLI layer.
#pragma once

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "dcol/continuation.hpp"
#include "dcol/io/problem_file.hpp"

namespace dcol::cli {

struct Progress {
  std::ostream* err = nullptr;  // null: silent
};

struct RouteOutcome {
  // One StageResult per stage run; the run stops after the first stage that fails.
  ContinuationResult result;
  // How each stage run was started, as used: its solver options (a seeded stage's include the
  // seeder's) and whether it took the previous solution's multipliers.
  struct StageSettings {
    nlp::SolverOptions solver;
    bool warm_start_multipliers = true;
  };
  std::vector<StageSettings> settings;
  std::string start;  // how the first stage started, in words
  bool seeded = false;
  int failed_stage = -1;         // the index of the stage that failed, or -1
  std::string evaluation_error;  // the message when a stage threw an EvaluationError

  bool succeeded() const { return result.succeeded; }
  // The solution of the last stage run (the result when every stage solved).
  const solution::Solution& final_solution() const { return result.final_solution(); }
  // The file's stage of the last stage run.
  int last_stage() const { return static_cast<int>(result.stages.size()) - 1; }
};

// The guesses of the stage's built-in model's seeder, one per phase. Throws InputError when the
// model has no seeder or the seeder returns guesses that do not fit the problem.
std::vector<ocp::Guess> seed_guesses(const io::StageFile& stage);
// Sets each phase's guess, and free initial and final time guesses from the guess's first and
// last times (clamped into their bounds).
void apply_seed(ocp::Problem& problem, const std::vector<ocp::Guess>& guesses);

// A stage's Ipopt iterations, over its refinement rounds when it was refined.
int stage_iterations(const StageResult& stage);

// Runs the route of `file`; `start`, when given, starts the first stage instead of the file's
// guess or seed, and `start_origin` says where it came from (RouteOutcome::start). Throws
// InputError for options the solver rejects.
RouteOutcome run_route(const io::ProblemFile& file, const solution::Solution* start,
                       const std::string& start_origin, const Progress& progress);

}  // namespace dcol::cli
