#include "derivative_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dcol::cli {

namespace {

using Kind = DerivativeEntry::Kind;

void keep_worst(std::vector<DerivativeEntry>& worst, const DerivativeEntry& e, int count) {
  if (count <= 0) return;
  if (static_cast<int>(worst.size()) == count && e.error <= worst.back().error) return;
  const auto at = std::upper_bound(
      worst.begin(), worst.end(), e,
      [](const DerivativeEntry& a, const DerivativeEntry& b) { return a.error > b.error; });
  worst.insert(at, e);
  if (static_cast<int>(worst.size()) > count) worst.pop_back();
}

double entry_error(double a, double b) {
  if (!std::isfinite(a) || !std::isfinite(b)) return std::numeric_limits<double>::infinity();
  return std::abs(a - b) / std::max({1.0, std::abs(a), std::abs(b)});
}

}  // namespace

DerivativeReport check_derivatives(nlp::Problem& problem, const VectorXd& x, int worst_count,
                                   int max_columns) {
  DerivativeReport report;
  const int n = problem.num_variables(), m = problem.num_constraints();
  const SparsityPattern& jp = problem.jacobian_pattern();
  const SparsityPattern& hp = problem.hessian_pattern();
  // Fixed multipliers of both signs and varied sizes, so that no Hessian term cancels.
  VectorXd lambda(m);
  for (int i = 0; i < m; ++i) {
    const double frac = std::fmod(0.6180339887 * (i + 1), 1.0);
    lambda[i] = (i % 2 ? -1.0 : 1.0) * (0.5 + frac);
  }
  const double sigma = 1.0;

  double f = 0.0;
  VectorXd grad(n), g(m), jac(static_cast<Index>(jp.size())), hess(static_cast<Index>(hp.size()));
  if (!problem.objective(x.data(), f) || !problem.gradient(x.data(), grad.data()) ||
      !problem.constraints(x.data(), g.data()) || !problem.jacobian(x.data(), jac.data()) ||
      !problem.hessian(x.data(), sigma, lambda.data(), hess.data())) {
    report.failure = problem.last_error();
    return report;
  }
  report.evaluated = true;

  std::vector<std::vector<std::pair<int, int>>> jcol(n), hcol(n);  // (row, entry)
  for (std::size_t k = 0; k < jp.size(); ++k)
    jcol[jp[k].col].push_back({jp[k].row, static_cast<int>(k)});
  for (std::size_t k = 0; k < hp.size(); ++k) {
    hcol[hp[k].col].push_back({hp[k].row, static_cast<int>(k)});
    if (hp[k].row != hp[k].col) hcol[hp[k].row].push_back({hp[k].col, static_cast<int>(k)});
  }

  VectorXd jv(static_cast<Index>(jp.size())), gv(n);
  auto lagrangian_gradient = [&](const VectorXd& y, VectorXd& out) {
    if (!problem.gradient(y.data(), gv.data()) || !problem.jacobian(y.data(), jv.data())) {
      return false;
    }
    out = sigma * gv;
    for (std::size_t k = 0; k < jp.size(); ++k) out[jp[k].col] += lambda[jp[k].row] * jv[k];
    return true;
  };

  std::vector<int> columns;
  if (n <= max_columns || max_columns < 2) {
    for (int j = 0; j < n; ++j) columns.push_back(j);
  } else {
    for (int k = 0; k < max_columns; ++k) {
      columns.push_back(
          static_cast<int>(std::llround(static_cast<double>(k) * (n - 1) / (max_columns - 1))));
    }
  }

  const double step = std::cbrt(std::numeric_limits<double>::epsilon());
  VectorXd xp = x, xm = x, gp(m), gm(m), lp(n), lm(n), dense_j(m), dense_h(n);
  std::vector<char> in_j(static_cast<std::size_t>(m)), in_h(static_cast<std::size_t>(n));
  // Column j of a sparse derivative (rows from `first_row` on) against central differences of
  // what it differentiates; entries outside the pattern are reported where the difference is not 0.
  auto compare_column = [&](Kind kind, int j, int first_row,
                            const std::vector<std::pair<int, int>>& column, const VectorXd& values,
                            const VectorXd& plus, const VectorXd& minus, double width,
                            VectorXd& dense, std::vector<char>& in_pattern) {
    dense.setZero();
    std::fill(in_pattern.begin(), in_pattern.end(), 0);
    for (const auto& [row, k] : column) {
      dense[row] = values[k];
      in_pattern[row] = 1;
    }
    const int slot = static_cast<int>(kind);
    for (int i = first_row; i < static_cast<int>(dense.size()); ++i) {
      const double d = (plus[i] - minus[i]) / width;
      if (!in_pattern[i] && d == 0.0) continue;
      DerivativeEntry e;
      e.kind = kind;
      e.row = i;
      e.col = j;
      e.analytic = dense[i];
      e.difference = d;
      e.in_pattern = in_pattern[i] != 0;
      e.error = entry_error(e.analytic, e.difference);
      report.max_error[slot] = std::max(report.max_error[slot], e.error);
      keep_worst(report.worst[slot], e, worst_count);
    }
  };
  for (const int j : columns) {
    const double h = step * std::max(1.0, std::abs(x[j]));
    xp[j] = x[j] + h;
    xm[j] = x[j] - h;
    double fp = 0.0, fm = 0.0;
    const bool ok = problem.objective(xp.data(), fp) && problem.constraints(xp.data(), gp.data()) &&
                    lagrangian_gradient(xp, lp) && problem.objective(xm.data(), fm) &&
                    problem.constraints(xm.data(), gm.data()) && lagrangian_gradient(xm, lm);
    const double width = xp[j] - xm[j];
    xp[j] = x[j];
    xm[j] = x[j];
    if (!ok) {
      ++report.columns_skipped;
      continue;
    }
    ++report.columns_checked;

    DerivativeEntry e;
    e.kind = Kind::kGradient;
    e.col = j;
    e.analytic = grad[j];
    e.difference = (fp - fm) / width;
    e.error = entry_error(e.analytic, e.difference);
    report.max_error[0] = std::max(report.max_error[0], e.error);
    keep_worst(report.worst[0], e, worst_count);

    compare_column(Kind::kJacobian, j, 0, jcol[j], jac, gp, gm, width, dense_j, in_j);
    compare_column(Kind::kHessian, j, j, hcol[j], hess, lp, lm, width, dense_h, in_h);
  }
  return report;
}

}  // namespace dcol::cli
