// The result of a solve: status, objective, statistics, the phases' continuous trajectories, the
// parameters, and the raw NLP iterate with its multipliers (a warm start for the next solve).
#pragma once

#include <string>
#include <vector>

#include "dcol/nlp/solver.hpp"
#include "dcol/solution/trajectory.hpp"

namespace dcol::solution {

// The comparison of the collocated states with a re-integration of the dynamics (simulation.hpp).
struct SimulationCheck {
  bool done = false;
  bool integrated = false;       // false: the integrator failed (message says why)
  double max_deviation = 0.0;    // max over phases, states and sample times of |x_sim - x|
  double max_relative = 0.0;     // the same, each state divided by 1 + its largest |x|
  double final_deviation = 0.0;  // max |x_sim(tf) - x(tf)| over the phases' ends; NaN if failed
  int phase = 0;
  std::string state;  // where the largest deviation occurs
  double time = 0.0;
  std::string message;  // every failed phase's reason, joined by "; "
};

// A constraint row of the NLP that the solver's last point violates, and by how much.
struct ConstraintViolation {
  std::string row;         // as Transcription::describe_row names it
  double value = 0.0;      // g(x)
  double violation = 0.0;  // its distance to the row's bounds (unscaled)
};

// A constraint's smallest margin (distance to the nearer bound, negative when violated) over a
// dense sampling of the trajectory, and over the nodes alone.
struct ConstraintMargin {
  std::string name;  // "path 'wall'", "path 'g'[1]", "state 'x' bounds", "control 'u' bounds"
  int phase = 0;
  double min_margin = 0.0;
  double time = 0.0;  // where the smallest margin occurs
  double min_margin_nodes = 0.0;
};

// How a solve started (solve.hpp): from the problem's own guesses, or from a previous solution's
// values, with or without its multipliers.
enum class StartKind { kGuess, kValues, kValuesAndMultipliers };

inline const char* to_string(StartKind kind) {
  switch (kind) {
    case StartKind::kGuess:
      return "guess";
    case StartKind::kValues:
      return "values";
    case StartKind::kValuesAndMultipliers:
      return "values and multipliers";
  }
  return "guess";
}

struct Solution {
  nlp::SolveStatus status = nlp::SolveStatus::kSolverError;
  std::string message;
  double objective = 0.0;
  int iterations = 0;
  double setup_seconds = 0.0;       // building the NLP: layout, patterns, scaling
  double wall_seconds = 0.0;        // the solver's run
  double evaluation_seconds = 0.0;  // of which inside function and derivative evaluations
  double primal_infeasibility = 0.0;
  // For a solve that did not succeed, the most violated constraint rows at the last point, worst
  // first (at most kWorstViolations): where the problem is infeasible. Empty for a solved one.
  static constexpr int kWorstViolations = 5;
  std::vector<ConstraintViolation> worst_violations;
  linalg::KktForecastCounts kkt_forecast;  // with nlp::SolverOptions::factorise_ahead
  std::vector<PhaseTrajectory> phases;
  std::vector<std::string> parameter_names;
  VectorXd parameters;
  nlp::StartPoint nlp;  // the NLP's x and multipliers in the transcription's layout
  SimulationCheck simulation;
  // Smallest margins of path constraints and bounds between the nodes (constraint_check.hpp).
  std::vector<ConstraintMargin> margins;
  VectorXd linkage_multipliers;
  // Multipliers of the bounds on t0 and tf per phase and on the parameters (z_L - z_U).
  std::vector<Eigen::Vector4d> time_bound_multipliers;  // (z_L t0, z_U t0, z_L tf, z_U tf)
  VectorXd parameter_lower_multipliers, parameter_upper_multipliers;
  StartKind start = StartKind::kGuess;
  // When a previous solution's multipliers were asked for: why they were not used, or which of
  // them started at 0 (the previous solution had none for those rows). Empty otherwise.
  std::string start_note;

  bool succeeded() const { return nlp::succeeded(status); }
};

}  // namespace dcol::solution
