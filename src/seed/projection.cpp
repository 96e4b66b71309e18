#include "dcol/seed/projection.hpp"

#include <Eigen/Cholesky>
#include <Eigen/CholmodSupport>
#include <Eigen/SPQRSupport>
#include <Eigen/SparseCore>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "dcol/core/error.hpp"
#include "dcol/solution/constraint_check.hpp"
#include "dcol/solution/simulation.hpp"

namespace dcol::seed {

const char* to_string(ProjectionStatus status) {
  switch (status) {
    case ProjectionStatus::kConverged:
      return "converged";
    case ProjectionStatus::kIterationLimit:
      return "iteration limit";
    case ProjectionStatus::kStalled:
      return "stalled";
    case ProjectionStatus::kEvaluationError:
      return "evaluation error";
  }
  return "unknown";
}

namespace {

using SparseMatrix = Eigen::SparseMatrix<double>;

// Minimum-norm solutions z = A^+ r of A z = r for a wide sparse A, by either SuiteSparse route.
class MinimumNormSolver {
 public:
  MinimumNormSolver(ProjectionMethod method, double regularization)
      : method_(method), regularization_(regularization) {}

  bool factor(const SparseMatrix& a) {
    a_ = a;
    if (method_ == ProjectionMethod::kSpqr) {
      qr_.compute(SparseMatrix(a.transpose()));
      if (qr_.info() != Eigen::Success) return false;
      rank_ = qr_.rank();
      const SpqrMatrix r = qr_.matrixR();
      r_transposed_ = SpqrRowMatrix(SpqrMatrix(r.topLeftCorner(rank_, rank_)).transpose());
      return true;
    }
    // A column that touches many rows (a free final time enters every defect) would make A A^T
    // dense: such columns U are kept out of the sparse factorisation and added back by the
    // Sherman-Morrison-Woodbury formula, (N + U U^T)^-1 = N^-1 - Z (I + U^T Z)^-1 Z^T, Z = N^-1 U.
    const Index m = a.rows();
    const Index threshold = std::max<Index>(32, m / 8);
    std::vector<char> dense(static_cast<std::size_t>(a.cols()), 0);
    std::vector<Index> columns;
    for (Index j = 0; j < a.cols(); ++j) {
      if (a.col(j).nonZeros() > threshold) {
        dense[static_cast<std::size_t>(j)] = 1;
        columns.push_back(j);
      }
    }
    if (!columns.empty() && columns.size() <= kMaxDenseColumns) {
      SparseMatrix sparse = a;
      sparse.prune([&](Index, Index col, double) { return !dense[static_cast<std::size_t>(col)]; });
      if (factor_normal(sparse)) {
        u_.resize(m, static_cast<Index>(columns.size()));
        for (std::size_t k = 0; k < columns.size(); ++k) {
          u_.col(static_cast<Index>(k)) = VectorXd(a.col(columns[k]));
        }
        z_ = llt_.solve(u_);
        capacitance_.compute(MatrixXd::Identity(u_.cols(), u_.cols()) + u_.transpose() * z_);
        split_ = true;
        return true;
      }
    }
    split_ = false;
    return factor_normal(a);
  }

  VectorXd solve(const VectorXd& rhs) {
    if (method_ == ProjectionMethod::kCholmod) {
      VectorXd y = normal_solve(rhs);
      // The split can lose accuracy when the sparse part is nearly singular on its own (a row
      // that only the dense columns touch): then factor the whole product instead.
      if (split_) {
        const VectorXd check = a_ * (a_.transpose() * y) + delta_ * y - rhs;
        if (!(check.norm() <= 1e-10 * (1.0 + rhs.norm()))) {
          split_ = false;
          if (!factor_normal(a_)) return VectorXd::Constant(a_.cols(), std::nan(""));
          y = normal_solve(rhs);
        }
      }
      return a_.transpose() * y;
    }
    // A^T E = Q R, so A = E R^T Q^T: z = Q [R^-T E^T r; 0] is the minimum-norm solution.
    const auto perm = qr_.colsPermutation();
    VectorXd permuted(rhs.size());
    for (Index i = 0; i < rhs.size(); ++i) permuted[i] = rhs[perm.indices()[i]];
    VectorXd w = VectorXd::Zero(a_.cols());
    w.head(rank_) = r_transposed_.triangularView<Eigen::Lower>().solve(permuted.head(rank_));
    VectorXd z = qr_.matrixQ() * w;
    return z;
  }

 private:
  using SpqrMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, SuiteSparse_long>;
  using SpqrRowMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor, SuiteSparse_long>;
  static constexpr std::size_t kMaxDenseColumns = 8;

  // CHOLMOD on b b^T + delta I. A rank-deficient b (rows made dependent by held variables) needs
  // more than the default regularisation to factor; b^T (b b^T + delta I)^-1 stays the
  // regularised pseudo-inverse.
  bool factor_normal(const SparseMatrix& b) {
    const SparseMatrix bt = b.transpose();
    const SparseMatrix product = b * bt;
    SparseMatrix identity(b.rows(), b.rows());
    identity.setIdentity();
    for (double delta = regularization_; delta <= 1e-4; delta *= 1e4) {
      llt_.compute(SparseMatrix(product + delta * identity));
      if (llt_.info() == Eigen::Success) {
        delta_ = delta;
        return true;
      }
    }
    return false;
  }

  VectorXd normal_solve(const VectorXd& rhs) {
    VectorXd y = llt_.solve(rhs);
    if (split_) y -= z_ * capacitance_.solve(u_.transpose() * y);
    return y;
  }

  ProjectionMethod method_;
  double regularization_;
  double delta_ = 0.0;
  SparseMatrix a_;
  Eigen::CholmodDecomposition<SparseMatrix, Eigen::Lower> llt_;
  bool split_ = false;
  MatrixXd u_;  // the dense columns
  MatrixXd z_;  // N^-1 U
  Eigen::LDLT<MatrixXd> capacitance_;
  Eigen::SPQR<SparseMatrix> qr_;
  SpqrRowMatrix r_transposed_;
  Index rank_ = 0;
};

struct Residual {
  bool ok = false;
  VectorXd g;          // all constraint rows
  double norm2 = 0.0;  // of the violations of the enforced rows and bounds
  double max = 0.0;    // the same in the max-norm
};

class Projector {
 public:
  Projector(transcription::Transcription& nlp, const VectorXd& x0, const ProjectionOptions& o)
      : nlp_(nlp), x0_(x0), o_(o), solver_(o.method, o.regularization) {
    n_ = nlp.num_variables();
    m_ = nlp.num_constraints();
    xl_.resize(n_);
    xu_.resize(n_);
    gl_.resize(m_);
    gu_.resize(m_);
    nlp.bounds(xl_, xu_, gl_, gu_);
    equality_.assign(m_, 0);
    for (int r = 0; r < m_; ++r) equality_[r] = gl_[r] == gu_[r] && std::isfinite(gl_[r]);
    fixed_.assign(n_, 0);
    for (int i = 0; i < n_; ++i) fixed_[i] = xl_[i] == xu_[i];
    w_ = VectorXd::Ones(n_);
    if (o.use_problem_scaling) {
      double f_scale = 1.0;
      VectorXd g_scale(m_);
      VectorXd x_scale(n_);
      if (nlp.scaling(f_scale, x_scale, g_scale)) {
        for (int i = 0; i < n_; ++i) {
          if (std::isfinite(x_scale[i]) && x_scale[i] > 0.0) w_[i] = x_scale[i];
        }
      }
    }
    jac_values_.resize(static_cast<Index>(nlp.jacobian_pattern().size()));
  }

  ProjectionResult run() {
    ProjectionResult result;
    result.equality_rows =
        static_cast<int>(std::count(equality_.begin(), equality_.end(), char{1}));
    result.free_variables =
        n_ - static_cast<int>(std::count(fixed_.begin(), fixed_.end(), char{1}));
    const Residual r0 = residual(x0_);
    result.x = x0_;
    if (!r0.ok) {
      result.status = ProjectionStatus::kEvaluationError;
      result.residual_before = result.residual_after = std::numeric_limits<double>::infinity();
      result.message = "the constraints cannot be evaluated at the start: " + nlp_.last_error();
      return result;
    }
    result.residual_before = r0.max;
    consider(x0_, r0);

    anchor_ = x0_;
    clamp(anchor_);
    VectorXd x = anchor_;
    Residual r = residual(x);
    if (!r.ok) {
      return finish(
          result, ProjectionStatus::kStalled,
          "the constraints cannot be evaluated with the bounds enforced: " + nlp_.last_error());
    }
    consider(x, r);

    // Normal steps (minimum-norm Gauss-Newton) restore the equations; once they hold, a tangent
    // step (the anchored step, which then lies in the null space of the Jacobian to first order)
    // moves back toward x0 along them, and normal steps restore them again. The cycle stops when
    // the tangent step is negligible or a cycle no longer shortens the distance by more than
    // distance_tolerance (relative).
    double last_feasible = std::numeric_limits<double>::infinity();
    while (result.iterations < o_.max_iterations) {
      const bool feasible = r.max <= o_.tolerance;
      if (feasible) {
        const double d = distance(x);
        if (!o_.anchored || d >= last_feasible * (1.0 - o_.distance_tolerance)) {
          return finish(result, ProjectionStatus::kConverged, "");
        }
        last_feasible = d;
      }
      if (!nlp_.jacobian(x.data(), jac_values_.data())) {
        return finish(result, ProjectionStatus::kStalled,
                      "the Jacobian cannot be evaluated: " + nlp_.last_error());
      }
      ++result.iterations;
      const Step step = feasible ? tangent_step(x, r) : normal_step(x, r);
      if (step == Step::kSettled) return finish(result, ProjectionStatus::kConverged, "");
      if (step == Step::kFailed) {
        if (feasible) return finish(result, ProjectionStatus::kConverged, "");
        return finish(result, ProjectionStatus::kStalled,
                      "no step reduced the residual (largest " + std::to_string(r.max) + ")");
      }
    }
    return finish(result, ProjectionStatus::kIterationLimit,
                  std::to_string(o_.max_iterations) + " iterations spent");
  }

 private:
  bool enforced(int i) const { return fixed_[i] || o_.keep_bounds; }

  void clamp(VectorXd& x) const {
    for (int i = 0; i < n_; ++i) {
      if (enforced(i)) x[i] = std::min(std::max(x[i], xl_[i]), xu_[i]);
    }
  }

  double distance(const VectorXd& x) const { return w_.cwiseProduct(x - x0_).norm(); }

  Residual residual(const VectorXd& x) {
    Residual r;
    r.g.resize(m_);
    if (!nlp_.constraints(x.data(), r.g.data()) || !r.g.allFinite()) return r;
    double sum = 0.0;
    for (int i = 0; i < m_; ++i) {
      if (!equality_[i]) continue;
      const double v = std::abs(r.g[i] - gl_[i]);
      sum += v * v;
      r.max = std::max(r.max, v);
    }
    for (int i = 0; i < n_; ++i) {
      if (!enforced(i)) continue;
      const double v = std::max({0.0, xl_[i] - x[i], x[i] - xu_[i]});
      sum += v * v;
      r.max = std::max(r.max, v);
    }
    r.norm2 = std::sqrt(sum);
    r.ok = true;
    return r;
  }

  // Best: the nearest of the iterates within tolerance, else the smallest residual.
  void consider(const VectorXd& x, const Residual& r) {
    const double d = distance(x);
    const bool in = r.max <= o_.tolerance;
    const bool best_in = have_best_ && best_.max <= o_.tolerance;
    bool better = !have_best_;
    if (!better) {
      if (in && best_in) {
        better = d < best_distance_;
      } else if (in != best_in) {
        better = in;
      } else {
        // The reported measure first, so that the result is never worse than the start in it.
        better = r.max < best_.max || (r.max == best_.max && r.norm2 < best_.norm2);
      }
    }
    if (better) {
      have_best_ = true;
      best_x_ = x;
      best_ = r;
      best_distance_ = d;
    }
  }

  // A consistent best iterate is a success, whatever stopped the iteration after it (a tangent
  // step whose restoration failed, the iteration limit).
  ProjectionResult finish(ProjectionResult& result, ProjectionStatus status, std::string message) {
    const bool consistent = have_best_ && best_.max <= o_.tolerance;
    result.status = consistent ? ProjectionStatus::kConverged : status;
    result.message = consistent ? std::string() : std::move(message);
    result.x = best_x_;
    result.residual_after = best_.max;
    result.distance = best_distance_;
    return result;
  }

  // The step d at x (Jacobian values current) for the equality rows. Variables that a step would
  // push across a bound are held where they are and the step recomputed. nullopt if the linear
  // algebra fails.
  std::optional<VectorXd> direction(const VectorXd& x, const VectorXd& g, bool anchored) {
    std::vector<char> held = fixed_;
    std::vector<int> row_of(static_cast<std::size_t>(m_), -1);
    std::vector<int> rows;
    for (int r = 0; r < m_; ++r) {
      if (equality_[r]) {
        row_of[r] = static_cast<int>(rows.size());
        rows.push_back(r);
      }
    }
    const SparsityPattern& pattern = nlp_.jacobian_pattern();
    constexpr int kHoldRounds = 8;
    VectorXd d = VectorXd::Zero(n_);
    for (int round = 0; round <= kHoldRounds; ++round) {
      std::vector<int> column(n_, -1);
      std::vector<int> variable;
      for (int i = 0; i < n_; ++i) {
        if (!held[i]) {
          column[i] = static_cast<int>(variable.size());
          variable.push_back(i);
        }
      }
      const Index nr = static_cast<Index>(rows.size());
      const Index nc = static_cast<Index>(variable.size());
      if (nr == 0 || nc == 0) return VectorXd::Zero(n_);
      std::vector<Eigen::Triplet<double>> triplets;
      triplets.reserve(pattern.size());
      for (std::size_t e = 0; e < pattern.size(); ++e) {
        const int row = row_of[pattern[e].row];
        const int col = column[pattern[e].col];
        if (row < 0 || col < 0) continue;
        triplets.emplace_back(row, col, jac_values_[static_cast<Index>(e)] / w_[pattern[e].col]);
      }
      // Row equilibration; rows with no free entry cannot be changed and are left out.
      VectorXd row_norm = VectorXd::Zero(nr);
      for (const auto& t : triplets) row_norm[t.row()] += t.value() * t.value();
      std::vector<Index> kept(static_cast<std::size_t>(nr), -1);
      std::vector<Index> keep;
      for (Index i = 0; i < nr; ++i) {
        if (row_norm[i] > 0.0) {
          kept[static_cast<std::size_t>(i)] = static_cast<Index>(keep.size());
          keep.push_back(i);
        }
      }
      if (keep.empty()) return VectorXd::Zero(n_);
      VectorXd row_scale(nr);
      for (Index i = 0; i < nr; ++i) {
        row_scale[i] = row_norm[i] > 0.0 ? 1.0 / std::sqrt(row_norm[i]) : 0.0;
      }
      std::vector<Eigen::Triplet<double>> scaled;
      scaled.reserve(triplets.size());
      for (const auto& t : triplets) {
        const Index row = kept[static_cast<std::size_t>(t.row())];
        if (row >= 0) scaled.emplace_back(row, t.col(), t.value() * row_scale[t.row()]);
      }
      SparseMatrix as(static_cast<Index>(keep.size()), nc);
      as.setFromTriplets(scaled.begin(), scaled.end());
      VectorXd b(static_cast<Index>(keep.size()));
      for (std::size_t k = 0; k < keep.size(); ++k) {
        const int r = rows[static_cast<std::size_t>(keep[k])];
        b[static_cast<Index>(k)] = row_scale[keep[k]] * (g[r] - gl_[r]);
      }
      if (!solver_.factor(as)) return std::nullopt;
      VectorXd z;
      if (anchored) {
        VectorXd e(nc);
        for (Index j = 0; j < nc; ++j) {
          const int i = variable[static_cast<std::size_t>(j)];
          e[j] = w_[i] * (anchor_[i] - x[i]);
        }
        z = e - solver_.solve(b + as * e);
      } else {
        z = -solver_.solve(b);
      }
      if (!z.allFinite()) return std::nullopt;
      d.setZero();
      for (Index j = 0; j < nc; ++j) {
        const int i = variable[static_cast<std::size_t>(j)];
        d[i] = z[j] / w_[i];
      }
      if (!o_.keep_bounds) return d;
      bool crossed = false;
      for (int i = 0; i < n_; ++i) {
        if (held[i]) continue;
        const double slack = 1e-12 * (1.0 + std::abs(x[i]));
        if (x[i] + d[i] < xl_[i] - slack || x[i] + d[i] > xu_[i] + slack) {
          held[i] = 1;
          crossed = true;
        }
      }
      if (!crossed) return d;
    }
    return d;
  }

  enum class Step { kTaken, kSettled, kFailed };

  // The direction at x, shortened to the step limit; its weighted max-norm in `size`.
  std::optional<VectorXd> limited_direction(const VectorXd& x, const Residual& r, bool anchored,
                                            double& size) {
    std::optional<VectorXd> d = direction(x, r.g, anchored);
    if (!d) return d;
    size = w_.cwiseProduct(*d).cwiseAbs().maxCoeff();
    if (o_.max_step > 0.0 && size > o_.max_step) {
      *d *= o_.max_step / size;
      size = o_.max_step;
    }
    return d;
  }

  // A minimum-norm Gauss-Newton step with a backtracking line search on the residual.
  Step normal_step(VectorXd& x, Residual& r) {
    double size = 0.0;
    const std::optional<VectorXd> d = limited_direction(x, r, false, size);
    if (!d || !(size > 0.0)) return Step::kFailed;
    constexpr int kHalvings = 8;
    double alpha = 1.0;
    for (int k = 0; k <= kHalvings; ++k, alpha *= 0.5) {
      VectorXd trial = x + alpha * *d;
      clamp(trial);
      const Residual rt = residual(trial);
      if (rt.ok && rt.norm2 < (1.0 - 1e-4 * alpha) * r.norm2) {
        x = std::move(trial);
        r = rt;
        consider(x, r);
        return Step::kTaken;
      }
    }
    return Step::kFailed;
  }

  // From a point that satisfies the equations: the anchored step, taken when it shortens the
  // distance to x0 (the equations are restored by the normal steps that follow).
  Step tangent_step(VectorXd& x, Residual& r) {
    double size = 0.0;
    const std::optional<VectorXd> d = limited_direction(x, r, true, size);
    if (!d) return Step::kFailed;
    if (size <= o_.step_tolerance) return Step::kSettled;
    const double current = distance(x);
    constexpr int kHalvings = 8;
    double alpha = 1.0;
    for (int k = 0; k <= kHalvings; ++k, alpha *= 0.5) {
      VectorXd trial = x + alpha * *d;
      clamp(trial);
      const Residual rt = residual(trial);
      if (rt.ok && distance(trial) < current) {
        x = std::move(trial);
        r = rt;
        consider(x, r);
        return Step::kTaken;
      }
    }
    return Step::kFailed;
  }

  transcription::Transcription& nlp_;
  const VectorXd& x0_;
  const ProjectionOptions& o_;
  MinimumNormSolver solver_;
  int n_ = 0;
  int m_ = 0;
  VectorXd xl_, xu_, gl_, gu_;
  std::vector<char> equality_;
  std::vector<char> fixed_;
  VectorXd w_;
  VectorXd jac_values_;
  VectorXd anchor_;
  bool have_best_ = false;
  VectorXd best_x_;
  Residual best_;
  double best_distance_ = 0.0;
};

}  // namespace

ProjectionResult project_onto_equalities(transcription::Transcription& nlp, const VectorXd& x0,
                                         const ProjectionOptions& options) {
  if (x0.size() != nlp.num_variables()) {
    throw InputError("projection: the start has " + std::to_string(x0.size()) +
                     " entries; the NLP has " + std::to_string(nlp.num_variables()) + " variables");
  }
  if (options.max_iterations < 0 || !(options.tolerance > 0.0)) {
    throw InputError("projection: max_iterations must be >= 0 and the tolerance positive");
  }
  Projector projector(nlp, x0, options);
  return projector.run();
}

ProjectedSolve solve_projected(const ocp::Problem& problem, const SolveOptions& options,
                               const ProjectionOptions& projection) {
  const auto t0 = std::chrono::steady_clock::now();
  transcription::Transcription nlp(problem, grids_for(problem, options));
  ProjectedSolve out;
  out.projection = project_onto_equalities(nlp, nlp.initial_point(), projection);
  const double setup = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  nlp::IpoptSolver solver(options.solver);
  if (options.callback) solver.set_callback(options.callback);
  nlp::StartPoint start;
  start.x = out.projection.x;
  const nlp::SolveResult result = solver.solve(nlp, start);
  out.solution = extract_solution(nlp, result);
  out.solution.setup_seconds = setup;
  if (options.verify_by_simulation) solution::verify_by_simulation(problem, out.solution);
  if (options.check_between_nodes) {
    out.solution.margins = solution::check_constraints(problem, out.solution);
  }
  return out;
}

nlp::SolverOptions seeded_solver_options(nlp::SolverOptions base) {
  base.ipopt.emplace("mu_init", 1e-4);
  base.ipopt.emplace("bound_push", 1e-6);
  base.ipopt.emplace("bound_frac", 1e-6);
  return base;
}

}  // namespace dcol::seed
