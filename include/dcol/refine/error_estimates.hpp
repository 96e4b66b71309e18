// Local error estimates per interval of a solved phase.
//
//  - defect: the paper's ODE defect d(t) = max_j |x_app,j'(t) - f_j(x_app, u_app, p, t)| at the
//    check points t_k + l/4 h_k, l = 0..4 (zero at the nodes, and at Hermite-Simpson midpoints,
//    by construction; l = 1 and 3 carry the information);
//  - violation: the largest path-constraint or state-bound violation at the same points (not the
//    control bounds, which only the interpolant can overshoot between the nodes);
//  - optimality, optimality_bound: the paper's estimate of the objective's error on the interval,
//    w_k = int lambda^T (x_app' - f) dt + int eta^T g dt by the trapezoidal rule on the check
//    points, signed and with absolute values inside (an upper bound). Here g is each inequality's
//    slack to the bound its multiplier belongs to and eta the multiplier density (path
//    constraints and state/control bounds) interpolated between the nodes: the complementarity
//    that the NLP enforces only at the nodes. It is large where a constraint becomes active or
//    inactive inside an interval (junctions, bang-bang switches), where the ODE defect alone can
//    be small;
//  - relative: Betts' relative local error, max_i int |x_app,i' - f_i| dt / (1 + w_i), the integral
//    by composite Simpson on 16 panels (of higher order than any scheme here), w_i the largest
//    |x_i| or |f_i| over the nodes.
#pragma once

#include <vector>

#include "dcol/ocp/problem.hpp"
#include "dcol/solution/solution.hpp"

namespace dcol::refine {

struct IntervalEstimate {
  double defect = 0.0;
  double violation = 0.0;
  double optimality = 0.0;
  double optimality_bound = 0.0;
  double relative = 0.0;
};

struct PhaseEstimates {
  std::vector<IntervalEstimate> intervals;
  double max_relative() const;
  double max_defect() const;
  double max_violation() const;
  double optimality_bound() const;  // sum over the intervals
};

std::vector<PhaseEstimates> estimate_errors(const ocp::Problem& problem,
                                            const solution::Solution& solution);

}  // namespace dcol::refine
