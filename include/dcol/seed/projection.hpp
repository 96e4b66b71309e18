// Projection of an NLP start onto the equality constraints of a transcription: the collocation
// defects of the true dynamics, the equality boundary and linkage rows, and the fixed variables
// (lower == upper). A guess built from a simplified model (a seed, an interpolation) violates
// them; the projection moves it to the nearby point that satisfies them, before Ipopt starts.
//
// Distance is measured in the transcription's variable scaling, ||W (x - x0)||_2 with W =
// diag(x_scale) (ProjectionOptions::use_problem_scaling; W = I otherwise). With the equality rows
// c(x) = 0 (each row g_i(x) - g_l,i) and J their Jacobian over the free variables, A = S J W^-1
// (S equilibrates the rows, which leaves every solution below unchanged) and z = W x:
//  - normal steps restore the equations, the minimum-norm Gauss-Newton step
//      W dx = -A^T (A A^T)^-1 S c   (from x0 itself: the nearest point of the linearisation);
//  - once they hold, tangent steps move back toward x0 along them: the step of the linearised
//    nearest-point problem min ||W (x+ - x0)|| s.t. c + J (x+ - x) = 0,
//      W dx = e - A^T (A A^T)^-1 (S c + A e),  e = W (x0 - x),
//    after which normal steps restore the equations again.
// The cycle's fixed points are the KKT points of min ||W (x - x0)|| s.t. c(x) = 0, so the result
// is (locally) the nearest consistent point, not merely a consistent one (ProjectionOptions::
// anchored; without it the first consistent point is returned). The minimum-norm solves use
// SuiteSparse: CHOLMOD on A A^T + delta I, or SPQR's QR of A^T (ProjectionMethod); no SuiteSparse
// header appears here.
//
// Safeguards: a step limit in the weighted max-norm, a backtracking line search on the residual's
// 2-norm, and the best iterate is returned (x0 itself if nothing improved on it), so the result
// is never worse than the start. With keep_bounds, variables stay within their bounds: a variable
// that a step would push across a bound is held for that iteration and the step recomputed.
// Inequality rows (path constraints, tf - t0 >= 0) are not part of the projection: holding the
// violated ones at their bounds as well (an active set without a QP) was tried and stalls where
// bounds, obstacles and defects meet; a seed that rides along an obstacle may end up a little
// inside it (Ipopt handles that).
#pragma once

#include <string>

#include "dcol/core/types.hpp"
#include "dcol/solve.hpp"
#include "dcol/transcription/transcription.hpp"

namespace dcol::seed {

enum class ProjectionMethod {
  // Cholesky (CHOLMOD) of the normal equations A A^T + delta I; columns that touch many rows (a
  // free final time enters every defect) are split off and added back by Sherman-Morrison-
  // Woodbury, so A A^T stays sparse. The default: 7 ms on the 80-interval planar example.
  kCholmod,
  // QR (SPQR) of A^T: the minimum-norm solution without forming A A^T, an independent route;
  // slower (110 ms there) since a free final time is a dense row of A^T.
  kSpqr,
};

enum class ProjectionStatus {
  kConverged,        // residual <= tolerance (and the tangent steps have settled)
  kIterationLimit,   // max_iterations spent; the best iterate is returned
  kStalled,          // no step reduced the residual; the best iterate is returned
  kEvaluationError,  // the constraints or Jacobian could not be evaluated at the start
};

const char* to_string(ProjectionStatus status);

struct ProjectionOptions {
  ProjectionMethod method = ProjectionMethod::kCholmod;
  double tolerance = 1e-10;  // on the largest |equality residual| and enforced-bound violation
  int max_iterations = 50;   // linearisations (normal and tangent steps)
  // Largest change of one variable in one iteration, in units of its typical size
  // (max_i |W_ii d_i|); longer steps are shortened. <= 0: no limit.
  double max_step = 2.0;
  // The tangent cycle converges linearly; it stops when a tangent step is below step_tolerance
  // (weighted max-norm) or a cycle shortens the distance by less than distance_tolerance
  // (relative). The defaults leave the distance within about 1e-5 (relative) of the nearest
  // point's; 0 and a larger max_iterations drive it to the KKT point.
  double step_tolerance = 1e-6;
  double distance_tolerance = 1e-6;
  bool use_problem_scaling = true;
  bool anchored = true;           // false: normal steps only (the first consistent point)
  bool keep_bounds = true;        // false: only the fixed variables are enforced
  double regularization = 1e-12;  // delta, relative to the (unit) diagonal of A A^T
};

struct ProjectionResult {
  ProjectionStatus status = ProjectionStatus::kEvaluationError;
  VectorXd x;                    // the projected point (the best iterate)
  double residual_before = 0.0;  // max |c_i| and enforced-bound violation at x0
  double residual_after = 0.0;   // the same at x
  double distance = 0.0;         // ||W (x - x0)||_2
  int iterations = 0;            // linearisations done
  int equality_rows = 0;
  int free_variables = 0;
  std::string message;  // what stopped it, when not converged

  bool converged() const { return status == ProjectionStatus::kConverged; }
};

// Throws InputError if x0 has the wrong size.
ProjectionResult project_onto_equalities(transcription::Transcription& nlp, const VectorXd& x0,
                                         const ProjectionOptions& options = {});

struct ProjectedSolve {
  ProjectionResult projection;
  solution::Solution solution;
};

// Transcribes the problem (its phases' guesses), projects the initial point and runs Ipopt from
// the projected point, as dcol::solve does from the unprojected one. The solution's setup_seconds
// include the projection.
ProjectedSolve solve_projected(const ocp::Problem& problem, const SolveOptions& options,
                               const ProjectionOptions& projection = {});

// Ipopt settings for a start that is already good (a seed, a projected seed): the barrier
// parameter starts small (mu_init 1e-4) and the start is pushed only 1e-6 into the bounds'
// interior (bound_push, bound_frac), so the first iterations do not throw the start away. With
// Ipopt's defaults (mu_init 0.1, bound_push 1e-2) seeding the planar obstacle problems measured
// no fewer iterations than a straight line (bench/seeding_table.cpp). Options already set in
// `base` are kept.
nlp::SolverOptions seeded_solver_options(nlp::SolverOptions base = {});

}  // namespace dcol::seed
