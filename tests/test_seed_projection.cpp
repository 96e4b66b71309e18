// The projection of NLP starts onto the collocation equations of the true dynamics: a perturbed
// brachistochrone guess (nonlinear dynamics) and the planar obstacle problem seeded by the
// pseudo-return function (bilinear in tf). The defects after projection are checked directly,
// the distance moved against two independent references (Ipopt on the nearest-point problem, and
// the dense minimum-norm solve of the linearised equations), the two SuiteSparse routes against
// each other, and Ipopt's iterations from the projected start against the raw one.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "dcol/core/error.hpp"
#include "dcol/models/planar_obstacles.hpp"
#include "dcol/models/validation.hpp"
#include "dcol/nlp/solver.hpp"
#include "dcol/seed/guess.hpp"
#include "dcol/seed/projection.hpp"
#include "dcol/seed/pseudo_return.hpp"
#include "dcol/solve.hpp"
#include "dcol/transcription/transcription.hpp"

namespace {

using dcol::MatrixXd;
using dcol::VectorXd;
using dcol::seed::ProjectionMethod;
using dcol::seed::ProjectionOptions;
using dcol::seed::ProjectionResult;
using dcol::transcription::Mesh;
using dcol::transcription::PhaseGrid;
using dcol::transcription::Scheme;
using dcol::transcription::Transcription;

struct Bounds {
  VectorXd xl, xu, gl, gu;
  explicit Bounds(const Transcription& nlp)
      : xl(nlp.num_variables()),
        xu(nlp.num_variables()),
        gl(nlp.num_constraints()),
        gu(nlp.num_constraints()) {
    nlp.bounds(xl, xu, gl, gu);
  }
  bool equality(int r) const { return gl[r] == gu[r]; }
  bool fixed(int i) const { return xl[i] == xu[i]; }
};

VectorXd weights(const Transcription& nlp) {
  double f = 1.0;
  VectorXd xs(nlp.num_variables()), gs(nlp.num_constraints());
  EXPECT_TRUE(nlp.scaling(f, xs, gs));
  return xs;
}

// max |g_r - g_l,r| over the equality rows, evaluated here, not taken from the report.
double defect_norm(Transcription& nlp, const VectorXd& x) {
  const Bounds b(nlp);
  VectorXd g(nlp.num_constraints());
  EXPECT_TRUE(nlp.constraints(x.data(), g.data()));
  double worst = 0.0;
  for (int r = 0; r < nlp.num_constraints(); ++r) {
    if (b.equality(r)) worst = std::max(worst, std::abs(g[r] - b.gl[r]));
  }
  for (int i = 0; i < nlp.num_variables(); ++i) {
    if (b.fixed(i)) worst = std::max(worst, std::abs(x[i] - b.xl[i]));
  }
  return worst;
}

// The nearest-point problem min 1/2 ||W (x - x0)||^2 s.t. the equality rows and the fixed
// variables, for Ipopt: an independent route to the minimum distance.
class NearestPoint final : public dcol::nlp::Problem {
 public:
  NearestPoint(Transcription& nlp, const VectorXd& x0, const VectorXd& w)
      : nlp_(nlp), b_(nlp), x0_(x0), w2_(w.cwiseAbs2()) {
    for (int r = 0; r < nlp.num_constraints(); ++r) {
      if (b_.equality(r)) rows_.push_back(r);
    }
    std::vector<int> index(static_cast<std::size_t>(nlp.num_constraints()), -1);
    for (std::size_t k = 0; k < rows_.size(); ++k) index[rows_[k]] = static_cast<int>(k);
    const auto& jp = nlp.jacobian_pattern();
    for (std::size_t e = 0; e < jp.size(); ++e) {
      if (index[jp[e].row] >= 0) {
        jac_.push_back({index[jp[e].row], jp[e].col});
        jac_entry_.push_back(static_cast<int>(e));
      }
    }
    hess_ = nlp.hessian_pattern();
    for (int i = 0; i < nlp.num_variables(); ++i) hess_.push_back({i, i});
    g_.resize(nlp.num_constraints());
    jv_.resize(static_cast<Eigen::Index>(jp.size()));
    lambda_.setZero(nlp.num_constraints());
  }
  int num_variables() const override { return nlp_.num_variables(); }
  int num_constraints() const override { return static_cast<int>(rows_.size()); }
  void bounds(Eigen::Ref<VectorXd> xl, Eigen::Ref<VectorXd> xu, Eigen::Ref<VectorXd> gl,
              Eigen::Ref<VectorXd> gu) const override {
    for (int i = 0; i < num_variables(); ++i) {
      xl[i] = b_.fixed(i) ? b_.xl[i] : -dcol::ocp::kInf;
      xu[i] = b_.fixed(i) ? b_.xu[i] : dcol::ocp::kInf;
    }
    gl.setZero();
    gu.setZero();
  }
  const dcol::SparsityPattern& jacobian_pattern() const override { return jac_; }
  const dcol::SparsityPattern& hessian_pattern() const override { return hess_; }
  bool objective(const double* x, double& f) override {
    const Eigen::Map<const VectorXd> v(x, num_variables());
    f = 0.5 * w2_.dot((v - x0_).cwiseAbs2());
    return true;
  }
  bool gradient(const double* x, double* grad) override {
    const Eigen::Map<const VectorXd> v(x, num_variables());
    Eigen::Map<VectorXd>(grad, num_variables()) = w2_.cwiseProduct(v - x0_);
    return true;
  }
  bool constraints(const double* x, double* g) override {
    if (!nlp_.constraints(x, g_.data())) return false;
    for (std::size_t k = 0; k < rows_.size(); ++k) g[k] = g_[rows_[k]] - b_.gl[rows_[k]];
    return true;
  }
  bool jacobian(const double* x, double* values) override {
    if (!nlp_.jacobian(x, jv_.data())) return false;
    for (std::size_t k = 0; k < jac_entry_.size(); ++k) values[k] = jv_[jac_entry_[k]];
    return true;
  }
  bool hessian(const double* x, double sigma, const double* lambda, double* values) override {
    for (std::size_t k = 0; k < rows_.size(); ++k) lambda_[rows_[k]] = lambda[k];
    if (!nlp_.hessian(x, 0.0, lambda_.data(), values)) return false;
    const std::size_t base = nlp_.hessian_pattern().size();
    for (int i = 0; i < num_variables(); ++i) values[base + i] = sigma * w2_[i];
    return true;
  }
  const std::string& last_error() const override { return nlp_.last_error(); }

 private:
  Transcription& nlp_;
  Bounds b_;
  VectorXd x0_, w2_;
  std::vector<int> rows_;
  dcol::SparsityPattern jac_, hess_;
  std::vector<int> jac_entry_;
  VectorXd g_, jv_, lambda_;
};

double ipopt_nearest_distance(Transcription& nlp, const VectorXd& x0, const VectorXd& w,
                              VectorXd* nearest = nullptr) {
  NearestPoint problem(nlp, x0, w);
  dcol::nlp::SolverOptions o;
  o.tolerance = 1e-13;
  o.constraint_tolerance = 1e-12;
  o.user_scaling = false;
  dcol::nlp::IpoptSolver solver(o);
  dcol::nlp::StartPoint start;
  start.x = x0;
  const dcol::nlp::SolveResult r = solver.solve(problem, start);
  EXPECT_TRUE(dcol::nlp::succeeded(r.status)) << r.message;
  if (nearest) *nearest = r.solution.x;
  return w.cwiseProduct(r.solution.x - x0).norm();
}

// The dense minimum-norm solution of the equations linearised at x0 (fixed variables set first):
// the distance of one exact Gauss-Newton step, by complete orthogonal decomposition.
double linearised_distance(Transcription& nlp, const VectorXd& x0, const VectorXd& w) {
  const Bounds b(nlp);
  VectorXd x = x0;
  for (int i = 0; i < nlp.num_variables(); ++i) {
    if (b.fixed(i)) x[i] = b.xl[i];
  }
  std::vector<int> rows, cols(static_cast<std::size_t>(nlp.num_variables()), -1);
  for (int r = 0; r < nlp.num_constraints(); ++r) {
    if (b.equality(r)) rows.push_back(r);
  }
  int nc = 0;
  for (int i = 0; i < nlp.num_variables(); ++i) {
    if (!b.fixed(i)) cols[i] = nc++;
  }
  std::vector<int> row_index(static_cast<std::size_t>(nlp.num_constraints()), -1);
  for (std::size_t k = 0; k < rows.size(); ++k) row_index[rows[k]] = static_cast<int>(k);
  const auto& jp = nlp.jacobian_pattern();
  VectorXd values(static_cast<Eigen::Index>(jp.size()));
  EXPECT_TRUE(nlp.jacobian(x.data(), values.data()));
  MatrixXd a = MatrixXd::Zero(static_cast<Eigen::Index>(rows.size()), nc);
  for (std::size_t e = 0; e < jp.size(); ++e) {
    if (row_index[jp[e].row] >= 0 && cols[jp[e].col] >= 0) {
      a(row_index[jp[e].row], cols[jp[e].col]) +=
          values[static_cast<Eigen::Index>(e)] / w[jp[e].col];
    }
  }
  VectorXd g(nlp.num_constraints());
  EXPECT_TRUE(nlp.constraints(x.data(), g.data()));
  VectorXd c(static_cast<Eigen::Index>(rows.size()));
  for (std::size_t k = 0; k < rows.size(); ++k) c[k] = g[rows[k]] - b.gl[rows[k]];
  const VectorXd dz = a.completeOrthogonalDecomposition().solve(c);
  // Plus the fixed variables' own move.
  return std::sqrt(dz.squaredNorm() + w.cwiseProduct(x - x0).squaredNorm());
}

// The brachistochrone's straight-line guess on 30 intervals, perturbed by 0.05 (normal, seeded)
// in every free state, control and the final time.
VectorXd perturbed_brachistochrone_start(Transcription& nlp) {
  const Bounds b(nlp);
  VectorXd x = nlp.initial_point();
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.05);
  for (int i = 0; i < nlp.num_variables(); ++i) {
    if (!b.fixed(i)) x[i] += noise(rng);
  }
  return x;
}

// Projections with the default stopping rule, run to the KKT point (tight), by SPQR, and with
// normal steps only, against Ipopt's nearest point and the linearised minimum-norm step.
void check_projection(Transcription& nlp, const VectorXd& x0, const char* what) {
  SCOPED_TRACE(what);
  const VectorXd w = weights(nlp);
  ProjectionOptions o;
  o.keep_bounds = false;  // the references below know only the fixed bounds
  const ProjectionResult standard = dcol::seed::project_onto_equalities(nlp, x0, o);
  o.step_tolerance = 1e-10;
  o.distance_tolerance = 0.0;
  o.max_iterations = 400;
  const ProjectionResult chol = dcol::seed::project_onto_equalities(nlp, x0, o);
  o.method = ProjectionMethod::kSpqr;
  const ProjectionResult qr = dcol::seed::project_onto_equalities(nlp, x0, o);
  ProjectionOptions plain;
  plain.keep_bounds = false;
  plain.anchored = false;
  const ProjectionResult gn = dcol::seed::project_onto_equalities(nlp, x0, plain);
  plain.method = ProjectionMethod::kSpqr;
  const ProjectionResult gn_qr = dcol::seed::project_onto_equalities(nlp, x0, plain);
  for (const ProjectionResult* r : {&standard, &chol, &qr, &gn, &gn_qr}) {
    EXPECT_TRUE(r->converged()) << r->message;
    EXPECT_LE(defect_norm(nlp, r->x), 1e-9);
    EXPECT_LE(r->residual_after, 1e-9);
    EXPECT_NEAR(r->residual_before, defect_norm(nlp, x0), 1e-15);
    EXPECT_NEAR(r->distance, w.cwiseProduct(r->x - x0).norm(), 1e-12);
  }
  // The two SuiteSparse routes take the same steps: normal steps converge quadratically to the
  // same point; the slow tangent cycle stops at slightly different iterations, but at the same
  // distance.
  EXPECT_LT((gn.x - gn_qr.x).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_NEAR(chol.distance, qr.distance, 1e-8 * chol.distance);

  const double nearest = ipopt_nearest_distance(nlp, x0, w);
  const double linear = linearised_distance(nlp, x0, w);
  std::printf(
      "[ %s ] defects %.2e -> %.2e; distance %.8f in %d iterations (defaults), %.8f in "
      "%d (tight, CHOLMOD), %.8f in %d (tight, SPQR), %.8f in %d (normal steps only); "
      "nearest point by Ipopt %.8f; linearised min-norm step %.8f\n",
      what, standard.residual_before, standard.residual_after, standard.distance,
      standard.iterations, chol.distance, chol.iterations, qr.distance, qr.iterations, gn.distance,
      gn.iterations, nearest, linear);
  // Run to the end, the tangent cycle reaches the KKT point of the nearest-point problem:
  // Ipopt's answer.
  EXPECT_LE(chol.distance, nearest * (1.0 + 1e-8) + 1e-12);
  EXPECT_GE(chol.distance, nearest * (1.0 - 1e-8) - 1e-12);
  // The default stop is within its stated accuracy, and never farther than normal steps only.
  EXPECT_LE(standard.distance, nearest * (1.0 + 1e-4));
  EXPECT_LE(standard.distance, gn.distance * (1.0 + 1e-12));
  // Normal steps alone are only first-order close to it.
  EXPECT_GE(gn.distance, chol.distance * (1.0 - 1e-12));
  EXPECT_LE(gn.distance, chol.distance * 1.05);
  // No farther than the exact minimum-norm step of the linearisation at x0 (which is itself not
  // consistent), and close to it.
  EXPECT_LE(standard.distance, linear * (1.0 + 1e-6));
  EXPECT_NEAR(standard.distance, linear, 0.05 * linear);
}

TEST(Projection, PerturbedBrachistochroneReachesTheNearestConsistentPoint) {
  const dcol::ocp::Problem problem = dcol::models::brachistochrone();
  Transcription nlp(problem, PhaseGrid{Scheme::kHermiteSimpsonSeparated, Mesh::uniform(30)});
  const VectorXd x0 = perturbed_brachistochrone_start(nlp);
  ASSERT_GT(defect_norm(nlp, x0), 1e-2);
  check_projection(nlp, x0, "brachistochrone");
}

TEST(Projection, ThePlanarSeedReachesTheNearestConsistentPoint) {
  const dcol::seed::PlanarProblem p = dcol::seed::planar_example();
  const dcol::seed::SeedResult seed = dcol::seed::pseudo_return_seed(p);
  ASSERT_TRUE(seed.ok());
  const PhaseGrid grid{Scheme::kHermiteSimpsonSeparated, Mesh::uniform(60)};
  dcol::ocp::Problem problem = dcol::models::planar_obstacles(p);
  dcol::seed::GuessSampling sampling;
  sampling.mesh = grid.mesh;
  dcol::seed::apply_seed(problem.phase(0), seed, dcol::models::planar_obstacles_guess_map(),
                         sampling);
  Transcription nlp(problem, grid);
  const VectorXd x0 = nlp.initial_point();
  // Separated Hermite-Simpson cannot follow a bang-bang switch inside an interval: the seed,
  // exact at the nodes and midpoints, still has defects there.
  ASSERT_GT(defect_norm(nlp, x0), 1e-3);
  check_projection(nlp, x0, "planar seed");
}

TEST(Projection, KeepingBoundsStaysInsideThemAndConverges) {
  const dcol::ocp::Problem problem = dcol::models::brachistochrone();
  Transcription nlp(problem, PhaseGrid{Scheme::kHermiteSimpsonSeparated, Mesh::uniform(30)});
  VectorXd x0 = perturbed_brachistochrone_start(nlp);
  const Bounds b(nlp);
  // Push some speeds below their bound v >= 0 and a control above pi.
  const auto& pl = nlp.layout().phases[0];
  x0[pl.node[3] + 2] = -0.05;
  x0[pl.node[4] + 2] = -0.02;
  x0[pl.node[5] + 3] = 3.3;
  const ProjectionResult r = dcol::seed::project_onto_equalities(nlp, x0);
  EXPECT_TRUE(r.converged()) << r.message;
  EXPECT_LE(defect_norm(nlp, r.x), 1e-9);
  EXPECT_GE(r.residual_before, 0.05);
  EXPECT_TRUE((r.x.array() >= b.xl.array()).all());
  EXPECT_TRUE((r.x.array() <= b.xu.array()).all());
}

TEST(Projection, NeverWorseThanTheStartAndIdleOnAConsistentPoint) {
  const dcol::ocp::Problem problem = dcol::models::brachistochrone();
  Transcription nlp(problem, PhaseGrid{Scheme::kHermiteSimpsonSeparated, Mesh::uniform(30)});
  VectorXd x0 = perturbed_brachistochrone_start(nlp);
  // A far start, one iteration with a tight step limit: not converged, but not worse.
  x0 *= 3.0;
  ProjectionOptions tight;
  tight.max_iterations = 1;
  tight.max_step = 0.05;
  const ProjectionResult one = dcol::seed::project_onto_equalities(nlp, x0, tight);
  EXPECT_EQ(one.status, dcol::seed::ProjectionStatus::kIterationLimit);
  EXPECT_EQ(one.iterations, 1);
  EXPECT_LE(one.residual_after, one.residual_before);
  EXPECT_LE(defect_norm(nlp, one.x), defect_norm(nlp, x0));
  // Zero iterations return the start (or its bounds-clamped copy, if that is better).
  tight.max_iterations = 0;
  const ProjectionResult none = dcol::seed::project_onto_equalities(nlp, x0, tight);
  EXPECT_LE(none.residual_after, none.residual_before);
  EXPECT_EQ(none.iterations, 0);

  const ProjectionResult full = dcol::seed::project_onto_equalities(nlp, x0);
  ASSERT_TRUE(full.converged()) << full.message;
  const ProjectionResult again = dcol::seed::project_onto_equalities(nlp, full.x);
  EXPECT_TRUE(again.converged());
  EXPECT_LE(again.distance, 1e-9);
  EXPECT_LE(again.iterations, 1);

  EXPECT_THROW(dcol::seed::project_onto_equalities(nlp, VectorXd::Zero(3)), dcol::InputError);
}

// Ipopt from the projected start against the raw start, on the example seeded at three mesh
// sizes, with the seeded solver options. Iteration counts of one solve swing by a few either way
// with the mesh, so the test compares the totals.
TEST(Projection, IpoptNeedsNoMoreIterationsFromTheProjectedSeed) {
  const dcol::seed::PlanarProblem p = dcol::seed::planar_example();
  const dcol::seed::SeedResult seed = dcol::seed::pseudo_return_seed(p);
  ASSERT_TRUE(seed.ok());
  int raw_total = 0, projected_total = 0;
  for (int intervals : {60, 80, 100}) {
    SCOPED_TRACE(intervals);
    dcol::SolveOptions options;
    options.grid = {Scheme::kHermiteSimpsonSeparated, Mesh::uniform(intervals)};
    options.solver = dcol::seed::seeded_solver_options();
    options.verify_by_simulation = false;
    options.check_between_nodes = false;
    dcol::ocp::Problem problem = dcol::models::planar_obstacles(p);
    dcol::seed::GuessSampling sampling;
    sampling.mesh = options.grid.mesh;
    dcol::seed::apply_seed(problem.phase(0), seed, dcol::models::planar_obstacles_guess_map(),
                           sampling);
    const auto raw = dcol::solve(problem, options);
    const auto projected = dcol::seed::solve_projected(problem, options);
    ASSERT_TRUE(raw.succeeded()) << raw.message;
    ASSERT_TRUE(projected.solution.succeeded()) << projected.solution.message;
    EXPECT_TRUE(projected.projection.converged()) << projected.projection.message;
    EXPECT_NEAR(projected.solution.objective, raw.objective, 1e-6);
    std::printf(
        "[ projection ] %d intervals: defects %.2e -> %.2e; Ipopt %d iterations from the "
        "raw seed, %d from the projected one\n",
        intervals, projected.projection.residual_before, projected.projection.residual_after,
        raw.iterations, projected.solution.iterations);
    raw_total += raw.iterations;
    projected_total += projected.solution.iterations;
  }
  RecordProperty("raw_iterations", raw_total);
  RecordProperty("projected_iterations", projected_total);
  EXPECT_LE(projected_total, raw_total);
}

}  // namespace
