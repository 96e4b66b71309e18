// The Ipopt backend: options, warm start, progress callback and the result of a solve.
//
// No Ipopt header appears here; Ipopt is linked privately into the dcol library. Every option is
// checked: a name or value Ipopt does not accept is an InputError, never a silent default.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <variant>

#include "dcol/core/types.hpp"
#include "dcol/linalg/kkt_forecast.hpp"
#include "dcol/nlp/problem.hpp"

namespace dcol::nlp {

enum class SolveStatus {
  kSolved,
  kSolvedAcceptable,
  kInfeasible,
  kMaxIterations,
  kMaxTime,
  kDiverging,
  kRestorationFailed,
  kStepFailed,
  kTooFewDegreesOfFreedom,
  kEvaluationError,
  kUserStop,
  kSolverError,
};

const char* to_string(SolveStatus status);
inline bool succeeded(SolveStatus s) {
  return s == SolveStatus::kSolved || s == SolveStatus::kSolvedAcceptable;
}

// An Ipopt option's value (the type selects Ipopt's setter) and options by name.
using IpoptValue = std::variant<int, double, std::string>;
using IpoptOptions = std::map<std::string, IpoptValue>;

enum class LinearSolver { kMumps, kLdlt };
const char* to_string(LinearSolver solver);
// "mumps" or "ldlt"; throws InputError naming the accepted values otherwise.
LinearSolver linear_solver_from_string(const std::string& name);

struct SolverOptions {
  double tolerance = 1e-8;
  double constraint_tolerance = 1e-8;
  int max_iterations = 3000;
  double max_cpu_seconds = 1e6;
  bool exact_hessian = true;  // false: Ipopt's limited-memory approximation
  bool user_scaling = true;   // use the problem's scale factors when it has them
  // The KKT systems' solver: kLdlt (dcol's SparseLdlt, given to Ipopt through its loadable
  // Pardiso interface; faster on collocation grids' small fronts) or kMumps.
  LinearSolver linear_solver = LinearSolver::kLdlt;
  // With kLdlt: after an iteration that needed an inertia correction, predict the next
  // iteration's corrected system and, when the problem evaluates in two threads or more,
  // factorise it on another thread while the uncorrected one is factorised
  // (linalg/kkt_forecast.hpp). The results do not depend on the thread count or on timing.
  bool factorise_ahead = true;
  // Any further Ipopt option by name; the value's type selects the setter.
  IpoptOptions ipopt;
};

struct IterationInfo {
  int iteration = 0;
  double objective = 0.0;
  double primal_infeasibility = 0.0;
  double dual_infeasibility = 0.0;
  double mu = 0.0;
  double step_norm = 0.0;
  bool restoration = false;
};
// Return false to stop the solve (status kUserStop).
using IterationCallback = std::function<bool(const IterationInfo&)>;

// Primal values and, when present, the multipliers of a previous solve of the same layout.
struct StartPoint {
  VectorXd x;
  VectorXd bound_lower_multipliers;  // z_L, >= 0
  VectorXd bound_upper_multipliers;  // z_U, >= 0
  VectorXd constraint_multipliers;   // lambda
  bool has_multipliers() const {
    return constraint_multipliers.size() > 0 && bound_lower_multipliers.size() > 0;
  }
};

struct SolveResult {
  SolveStatus status = SolveStatus::kSolverError;
  std::string message;
  double objective = 0.0;
  int iterations = 0;
  double wall_seconds = 0.0;
  double evaluation_seconds = 0.0;  // inside the problem's callbacks
  double solver_seconds = 0.0;      // wall_seconds - evaluation_seconds
  double primal_infeasibility = 0.0;
  double dual_infeasibility = 0.0;
  StartPoint solution;                     // x and multipliers: a warm start for the next solve
  VectorXd constraints;                    // g(x)
  linalg::KktForecastCounts kkt_forecast;  // with SolverOptions::factorise_ahead
};

class IpoptSolver {
 public:
  explicit IpoptSolver(SolverOptions options = {});
  void set_callback(IterationCallback callback) { callback_ = std::move(callback); }
  const SolverOptions& options() const { return options_; }
  SolverOptions& options() { return options_; }

  SolveResult solve(Problem& problem, const StartPoint& start) const;
  // Throws the InputError that solve() would throw for these options (an option Ipopt rejects,
  // or options it cannot initialise with), without solving; `warm` as for a start with
  // multipliers, whose defaults the options then override.
  void check_options(bool warm = false) const;

 private:
  SolverOptions options_;
  IterationCallback callback_;
};

}  // namespace dcol::nlp
