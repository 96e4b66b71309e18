// The result of a solve: status, objective, statistics, the phases' continuous trajectories, the
// parameters, and the raw NLP iterate with its multipliers (a warm start for the next solve).
#pragma once

#include <string>
#include <vector>

#include "dcol/nlp/solver.hpp"
#include "dcol/solution/trajectory.hpp"

namespace dcol::solution {

struct Solution {
  nlp::SolveStatus status = nlp::SolveStatus::kSolverError;
  std::string message;
  double objective = 0.0;
  int iterations = 0;
  double setup_seconds = 0.0;       // building the NLP: layout, patterns, scaling
  double wall_seconds = 0.0;        // the solver's run
  double evaluation_seconds = 0.0;  // of which inside function and derivative evaluations
  double primal_infeasibility = 0.0;
  std::vector<PhaseTrajectory> phases;
  std::vector<std::string> parameter_names;
  VectorXd parameters;
  nlp::StartPoint nlp;  // the NLP's x and multipliers in the transcription's layout

  bool succeeded() const { return nlp::succeeded(status); }
};

}  // namespace dcol::solution
