// A check of an NLP's derivatives at one point against central finite differences: the
// objective's gradient, every Jacobian entry (inside the pattern or not) and the lower triangle of
// the Hessian of the Lagrangian sigma f + lambda^T g at fixed, nonzero multipliers, column by
// column from differences of the Lagrangian's gradient.
//
// The error of an entry is |analytic - difference| / max(1, |analytic|, |difference|): relative
// for large entries, absolute for small ones. The step of variable j is cbrt(eps) max(1, |x_j|).
// Columns are all variables up to max_columns, else that many spread evenly.
#pragma once

#include <string>
#include <vector>

#include "dcol/core/types.hpp"
#include "dcol/nlp/problem.hpp"

namespace dcol::cli {

struct DerivativeEntry {
  enum class Kind { kGradient, kJacobian, kHessian };
  Kind kind = Kind::kGradient;
  int row = 0;  // constraint row (Jacobian) or variable (Hessian); 0 for the gradient
  int col = 0;  // variable
  double analytic = 0.0;
  double difference = 0.0;
  double error = 0.0;
  bool in_pattern = true;
};

struct DerivativeReport {
  bool evaluated = false;  // false: an evaluation at the point itself failed
  std::string failure;     // the problem's last_error() then
  int columns_checked = 0;
  int columns_skipped = 0;                // an evaluation at a perturbed point failed
  double max_error[3] = {0.0, 0.0, 0.0};  // by Kind
  // The worst entries of each kind, worst first.
  std::vector<DerivativeEntry> worst[3];
};

DerivativeReport check_derivatives(nlp::Problem& problem, const VectorXd& x, int worst_count,
                                   int max_columns = 4000);

}  // namespace dcol::cli
