// The transcription's gradient, constraint Jacobian and Lagrangian Hessian against central
// finite differences, for every built-in problem and every scheme, on a non-uniform mesh at
// random points; plus the layout and the pattern's structure.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <memory>
#include <random>
#include <string>

#include "dcol/ad/function.hpp"
#include "dcol/models/validation.hpp"
#include "dcol/transcription/transcription.hpp"

namespace {

using dcol::VecIn;
using dcol::VecOut;
using dcol::VectorXd;
using dcol::transcription::Mesh;
using dcol::transcription::PhaseGrid;
using dcol::transcription::Scheme;
using dcol::transcription::Transcription;

// A problem that exercises every input path: parameters, time-dependent dynamics and costs,
// nonlinear path, boundary and linkage constraints, free initial and final times, two phases
// with different state counts.
struct SinkDynamics {
  template <class T>
  void operator()(const VecIn<T>& x, const VecIn<T>& u, const VecIn<T>& p, const T& t,
                  VecOut<T>& dx) const {
    using std::cos;
    using std::sin;
    dx[0] = x[1] * cos(x[2]) + p[0] * t;
    dx[1] = u[0] - p[1] * x[1] * x[1] + sin(t * x[0]);
    dx[2] = u[1] * u[0] + x[0] * x[2] / (2.0 + t * t);
  }
};
struct SinkLagrange {
  template <class T>
  T operator()(const VecIn<T>& x, const VecIn<T>& u, const VecIn<T>& p, const T& t) const {
    using std::exp;
    return u[0] * u[0] + exp(0.1 * x[0] * t) + p[0] * u[1] * x[2];
  }
};
struct SinkPath {
  template <class T>
  void operator()(const VecIn<T>& x, const VecIn<T>& u, const VecIn<T>& p, const T& t,
                  VecOut<T>& out) const {
    out[0] = x[0] * x[0] + x[1] * u[1] - t * p[1];
    out[1] = u[0] * x[2];
  }
};
struct SinkBoundary {
  template <class T>
  void operator()(const T& t0, const VecIn<T>& x0, const T& tf, const VecIn<T>& xf,
                  const VecIn<T>& p, VecOut<T>& out) const {
    out[0] = x0[0] * xf[1] + t0 * tf - p[0];
  }
};
struct SinkMayer {
  template <class T>
  T operator()(const T& t0, const VecIn<T>& x0, const T& tf, const VecIn<T>& xf,
               const VecIn<T>& p) const {
    return tf * tf - t0 + xf[0] * xf[2] * p[1] + x0[1];
  }
};
struct SecondDynamics {
  template <class T>
  void operator()(const VecIn<T>& x, const VecIn<T>& u, const VecIn<T>& p, const T& t,
                  VecOut<T>& dx) const {
    using std::sin;
    dx[0] = x[1] + p[0] * sin(t);
    dx[1] = u[0] * x[0];
  }
};
struct SecondLagrange {
  template <class T>
  T operator()(const VecIn<T>& x, const VecIn<T>& u, const VecIn<T>&, const T& t) const {
    return x[0] * u[0] * t + x[1] * x[1];
  }
};
struct Link {
  template <class T>
  void operator()(const VecIn<T>& xf_a, const T& tf_a, const VecIn<T>& x0_b, const T& t0_b,
                  const VecIn<T>& p, VecOut<T>& out) const {
    out[0] = x0_b[0] - xf_a[0] * xf_a[2];
    out[1] = x0_b[1] - xf_a[1] - p[1] * tf_a;
    out[2] = t0_b - tf_a;
  }
};

dcol::ocp::Problem kitchen_sink() {
  dcol::ocp::Problem problem;
  problem.add_parameter("a", -2.0, 2.0, 0.3);
  problem.add_parameter("b", -2.0, 2.0, 0.7);
  auto& one = problem.add_phase("one", {"x", "y", "z"}, {"u", "w"});
  one.set_dynamics(SinkDynamics{})
      .set_lagrange(SinkLagrange{})
      .set_mayer(SinkMayer{})
      .add_path_constraint("path", Eigen::Vector2d(-5.0, -5.0), Eigen::Vector2d(5.0, 5.0),
                           SinkPath{})
      .add_boundary_constraint("mix", VectorXd::Zero(1), VectorXd::Zero(1), SinkBoundary{})
      .set_initial_time_bounds(-1.0, 1.0, 0.2)
      .set_final_time_bounds(0.5, 3.0, 1.3);
  auto& two = problem.add_phase("two", {"p", "q"}, {"c"});
  two.set_dynamics(SecondDynamics{})
      .set_lagrange(SecondLagrange{})
      .set_initial_time_bounds(0.5, 3.0, 1.3)
      .set_final_time_bounds(1.0, 5.0, 2.1);
  problem.add_linkage(0, 1, "link", VectorXd::Zero(3), VectorXd::Zero(3), Link{});
  return problem;
}

struct Case {
  std::string name;
  dcol::ocp::Problem problem;
};

std::vector<Case> all_problems() {
  return {{"double_integrator_min_time", dcol::models::double_integrator_min_time()},
          {"double_integrator_min_energy", dcol::models::double_integrator_min_energy()},
          {"bryson_denham", dcol::models::bryson_denham()},
          {"brachistochrone", dcol::models::brachistochrone()},
          {"two_phase_min_time", dcol::models::two_phase_min_time()},
          {"hypersensitive", dcol::models::hypersensitive(10.0)},
          {"kitchen_sink", kitchen_sink()}};
}

Mesh uneven_mesh() {
  VectorXd nodes(6);
  nodes << 0.0, 0.1, 0.35, 0.4, 0.8, 1.0;
  return Mesh(nodes);
}

class DerivativeCheck : public ::testing::TestWithParam<Scheme> {};

// Relative agreement of two values with a floor on the scale.
void expect_close(double exact, double fd, double tol, const std::string& what) {
  EXPECT_LE(std::abs(exact - fd), tol * std::max(1.0, std::abs(exact)))
      << what << ": exact " << exact << ", fd " << fd;
}

TEST_P(DerivativeCheck, EveryProblemMatchesFiniteDifferences) {
  const Scheme scheme = GetParam();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (auto& c : all_problems()) {
    SCOPED_TRACE(c.name + " / " + dcol::transcription::to_string(scheme));
    Transcription nlp(c.problem, PhaseGrid{scheme, uneven_mesh()});
    const int n = nlp.num_variables(), m = nlp.num_constraints();
    VectorXd x = nlp.initial_point();
    for (int i = 0; i < n; ++i) x[i] += 0.2 * unit(rng);
    // Keep times ordered and away from zero duration.
    for (const auto& pl : nlp.layout().phases) {
      if (pl.tf >= 0) x[pl.tf] = std::abs(x[pl.tf]) + 1.5;
    }
    VectorXd lambda(m);
    for (int i = 0; i < m; ++i) lambda[i] = unit(rng);
    const double sigma = 0.7;

    double f = 0;
    ASSERT_TRUE(nlp.objective(x.data(), f)) << nlp.last_error();
    VectorXd grad(n), g(m);
    ASSERT_TRUE(nlp.gradient(x.data(), grad.data()));
    ASSERT_TRUE(nlp.constraints(x.data(), g.data()));
    std::vector<double> jac(nlp.jacobian_pattern().size());
    ASSERT_TRUE(nlp.jacobian(x.data(), jac.data()));
    std::vector<double> hess(nlp.hessian_pattern().size());
    ASSERT_TRUE(nlp.hessian(x.data(), sigma, lambda.data(), hess.data()));

    dcol::MatrixXd J = dcol::MatrixXd::Zero(m, n);
    for (std::size_t k = 0; k < jac.size(); ++k) {
      J(nlp.jacobian_pattern()[k].row, nlp.jacobian_pattern()[k].col) += jac[k];
    }
    dcol::MatrixXd H = dcol::MatrixXd::Zero(n, n);
    for (std::size_t k = 0; k < hess.size(); ++k) {
      const auto [r, col] = nlp.hessian_pattern()[k];
      ASSERT_GE(r, col) << "Hessian entries must lie in the lower triangle";
      H(r, col) += hess[k];
      if (r != col) H(col, r) += hess[k];
    }
    auto lagrangian_gradient = [&](const VectorXd& at) {
      VectorXd gr(n);
      std::vector<double> jv(jac.size());
      EXPECT_TRUE(nlp.gradient(at.data(), gr.data()));
      EXPECT_TRUE(nlp.jacobian(at.data(), jv.data()));
      VectorXd out = sigma * gr;
      for (std::size_t k = 0; k < jv.size(); ++k) {
        out[nlp.jacobian_pattern()[k].col] += lambda[nlp.jacobian_pattern()[k].row] * jv[k];
      }
      return out;
    };
    const double h = 1e-6;
    for (int j = 0; j < n; ++j) {
      VectorXd xp = x, xm = x;
      xp[j] += h;
      xm[j] -= h;
      double fp = 0, fm = 0;
      ASSERT_TRUE(nlp.objective(xp.data(), fp));
      ASSERT_TRUE(nlp.objective(xm.data(), fm));
      expect_close(grad[j], (fp - fm) / (2 * h), 1e-6, "gradient " + nlp.describe_variable(j));
      VectorXd gp(m), gm(m);
      ASSERT_TRUE(nlp.constraints(xp.data(), gp.data()));
      ASSERT_TRUE(nlp.constraints(xm.data(), gm.data()));
      const VectorXd column = (gp - gm) / (2 * h);
      for (int i = 0; i < m; ++i) {
        expect_close(J(i, j), column[i], 1e-6,
                     "jacobian " + nlp.describe_row(i) + " / " + nlp.describe_variable(j));
      }
      const VectorXd hcol = (lagrangian_gradient(xp) - lagrangian_gradient(xm)) / (2 * h);
      for (int i = 0; i < n; ++i) {
        expect_close(H(i, j), hcol[i], 1e-5,
                     "hessian " + nlp.describe_variable(i) + " / " + nlp.describe_variable(j));
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllSchemes, DerivativeCheck,
                         ::testing::Values(Scheme::kTrapezoidal, Scheme::kHermiteSimpsonSeparated,
                                           Scheme::kHermiteSimpsonCompressed));

// Every value the NLP hands the solver, bitwise, at one point.
struct Evaluation {
  double f = 0.0;
  std::vector<double> grad, g, jac, hess;
  bool operator==(const Evaluation& o) const {
    return f == o.f && grad == o.grad && g == o.g && jac == o.jac && hess == o.hess;
  }
};

Evaluation evaluate(Transcription& nlp, const VectorXd& x, const VectorXd& lambda) {
  Evaluation e;
  e.grad.resize(nlp.num_variables());
  e.g.resize(nlp.num_constraints());
  e.jac.resize(nlp.jacobian_pattern().size());
  e.hess.resize(nlp.hessian_pattern().size());
  EXPECT_TRUE(nlp.objective(x.data(), e.f));
  EXPECT_TRUE(nlp.gradient(x.data(), e.grad.data()));
  EXPECT_TRUE(nlp.constraints(x.data(), e.g.data()));
  EXPECT_TRUE(nlp.jacobian(x.data(), e.jac.data()));
  EXPECT_TRUE(nlp.hessian(x.data(), 0.7, lambda.data(), e.hess.data()));
  return e;
}

TEST(Threads, ValuesDoNotDependOnTheNumberOfThreads) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (const Scheme scheme : {Scheme::kTrapezoidal, Scheme::kHermiteSimpsonSeparated,
                              Scheme::kHermiteSimpsonCompressed}) {
    for (auto& c : all_problems()) {
      SCOPED_TRACE(c.name + " / " + dcol::transcription::to_string(scheme));
      Transcription serial(c.problem, PhaseGrid{scheme, Mesh::uniform(17)});
      Transcription parallel(c.problem, PhaseGrid{scheme, Mesh::uniform(17)});
      parallel.set_threads(3);
      ASSERT_EQ(serial.threads(), 1);
      ASSERT_EQ(parallel.threads(), 3);
      VectorXd x = serial.initial_point();
      for (int i = 0; i < x.size(); ++i) x[i] += 0.2 * unit(rng);
      for (const auto& pl : serial.layout().phases) {
        if (pl.tf >= 0) x[pl.tf] = std::abs(x[pl.tf]) + 1.5;
      }
      VectorXd lambda(serial.num_constraints());
      for (int i = 0; i < lambda.size(); ++i) lambda[i] = unit(rng);
      // Twice, so that the parallel evaluation also runs on reused workspaces.
      for (int repeat = 0; repeat < 2; ++repeat) {
        EXPECT_TRUE(evaluate(serial, x, lambda) == evaluate(parallel, x, lambda));
        x *= 1.01;
      }
    }
  }
}

TEST(Threads, AFailingPointIsReportedAsInSerial) {
  // A NaN at one node: the message names the same point whether the points run in one thread or
  // in several.
  dcol::ocp::Problem problem = dcol::models::brachistochrone();
  Transcription serial(problem, PhaseGrid{Scheme::kHermiteSimpsonSeparated, Mesh::uniform(30)});
  Transcription parallel(problem, PhaseGrid{Scheme::kHermiteSimpsonSeparated, Mesh::uniform(30)});
  parallel.set_threads(2);
  VectorXd x = serial.initial_point();
  const auto& pl = serial.layout().phases[0];
  // The control (every dynamics output depends on it) at two nodes.
  x[pl.node[7] + pl.num_states] = std::nan("");
  x[pl.node[21] + pl.num_states] = std::nan("");
  VectorXd g(serial.num_constraints());
  ASSERT_FALSE(serial.constraints(x.data(), g.data()));
  ASSERT_FALSE(parallel.constraints(x.data(), g.data()));
  EXPECT_EQ(serial.last_error(), parallel.last_error());
  EXPECT_NE(serial.last_error().find("node 7"), std::string::npos) << serial.last_error();
  EXPECT_THROW(parallel.set_threads(-1), dcol::InputError);
}

// Double-integrator dynamics (x' = v, v' = u + u^2 / 2) that keep a memo of the point of each
// Jacobian and count the Hessians that find the memo of their own point's Jacobian.
class MemoCountingDynamics final : public dcol::ad::FunctionImpl {
 public:
  MemoCountingDynamics() : FunctionImpl("memo counting", 4, 2) {
    jacobian_pattern_ = {{0, 1}, {1, 2}};
    hessian_pattern_ = {{2, 2}};
  }
  std::unique_ptr<dcol::ad::FunctionWorkspace> make_workspace() const override {
    return std::make_unique<dcol::ad::FunctionWorkspace>();
  }
  void eval(dcol::ad::FunctionWorkspace&, const double* z, double* out) const override {
    out[0] = z[1];
    out[1] = z[2] + 0.5 * z[2] * z[2];
  }
  void jacobian(dcol::ad::FunctionWorkspace& ws, const double* z, double* out,
                double* jac) const override {
    eval(ws, z, out);
    jac[0] = 1.0;
    jac[1] = 1.0 + z[2];
  }
  void hessian(dcol::ad::FunctionWorkspace&, const double*, const double* weights,
               double* hess) const override {
    ++without_memo;
    hess[0] = weights[1];
  }
  int memo_size() const override { return 5; }
  void jacobian_keeping(dcol::ad::FunctionWorkspace& ws, const double* z, double* out, double* jac,
                        double* memo) const override {
    jacobian(ws, z, out, jac);
    memo[0] = 1.0;
    std::copy(z, z + 4, memo + 1);
  }
  void hessian_from(dcol::ad::FunctionWorkspace&, const double* z, const double* weights,
                    double* hess, const double* memo) const override {
    ++(memo[0] == 1.0 && std::equal(z, z + 4, memo + 1) ? from_memo : stale_memo);
    hess[0] = weights[1];
  }
  mutable std::atomic<int> from_memo{0}, stale_memo{0}, without_memo{0};
};

TEST(Memo, AHessianAfterAJacobianAtTheSamePointReadsEachPointsMemo) {
  for (const Scheme scheme : {Scheme::kTrapezoidal, Scheme::kHermiteSimpsonSeparated,
                              Scheme::kHermiteSimpsonCompressed}) {
    for (const int threads : {1, 2}) {
      SCOPED_TRACE(std::string(dcol::transcription::to_string(scheme)) + ", threads " +
                   std::to_string(threads));
      auto dynamics = std::make_shared<MemoCountingDynamics>();
      dcol::ocp::Problem problem = dcol::models::double_integrator_min_energy();
      problem.phase(0).set_dynamics(dcol::ad::VectorFunction(dynamics));
      const int intervals = 9;
      Transcription nlp(problem, PhaseGrid{scheme, Mesh::uniform(intervals)});
      nlp.set_threads(threads);
      VectorXd x = nlp.initial_point();
      for (int i = 0; i < x.size(); ++i) x[i] += 0.01 * i;
      VectorXd jac(static_cast<dcol::Index>(nlp.jacobian_pattern().size()));
      VectorXd hess(static_cast<dcol::Index>(nlp.hessian_pattern().size()));
      const VectorXd lambda = VectorXd::Ones(nlp.num_constraints());
      ASSERT_TRUE(nlp.jacobian(x.data(), jac.data()));
      ASSERT_TRUE(nlp.hessian(x.data(), 1.0, lambda.data(), hess.data()));
      // Every point at which the dynamics are evaluated: nodes, and midpoints but for trapezoidal.
      const int points = scheme == Scheme::kTrapezoidal ? intervals + 1 : 2 * intervals + 1;
      EXPECT_EQ(dynamics->from_memo.load(), points);
      EXPECT_EQ(dynamics->stale_memo.load(), 0);
      EXPECT_EQ(dynamics->without_memo.load(), 0);
      // A Hessian at a new point takes the Jacobians there first, so it reads fresh memos too.
      x *= 1.5;
      ASSERT_TRUE(nlp.hessian(x.data(), 1.0, lambda.data(), hess.data()));
      ASSERT_TRUE(nlp.jacobian(x.data(), jac.data()));
      ASSERT_TRUE(nlp.hessian(x.data(), 1.0, lambda.data(), hess.data()));
      EXPECT_EQ(dynamics->from_memo.load(), 3 * points);
      EXPECT_EQ(dynamics->stale_memo.load(), 0);
      EXPECT_EQ(dynamics->without_memo.load(), 0);
    }
  }
}

TEST(Layout, SizesFollowTheScheme) {
  const auto problem = dcol::models::brachistochrone();
  for (Scheme s : {Scheme::kTrapezoidal, Scheme::kHermiteSimpsonSeparated,
                   Scheme::kHermiteSimpsonCompressed}) {
    Transcription nlp(problem, PhaseGrid{s, Mesh::uniform(10)});
    const int points = s == Scheme::kHermiteSimpsonSeparated ? 21 : 11;
    EXPECT_EQ(nlp.num_variables(), 1 + 4 * points);  // tf, then (x, y, v, theta) per point
    const int defects = (s == Scheme::kHermiteSimpsonSeparated ? 2 : 1) * 3 * 10;
    EXPECT_EQ(nlp.num_constraints(), defects);
  }
}

TEST(Layout, PatternsAreSortedUniqueAndBanded) {
  Transcription nlp(dcol::models::brachistochrone(),
                    PhaseGrid{Scheme::kHermiteSimpsonSeparated, Mesh::uniform(50)});
  const auto& jp = nlp.jacobian_pattern();
  for (std::size_t k = 1; k < jp.size(); ++k) EXPECT_TRUE(jp[k - 1] < jp[k]);
  // Each defect row touches its interval's two nodes, its midpoint and tf: at most
  // 3 points x 4 values + 1 columns.
  std::vector<int> per_row(nlp.num_constraints(), 0);
  for (const auto& e : jp) ++per_row[e.row];
  for (int count : per_row) EXPECT_LE(count, 13);
  const double density =
      static_cast<double>(jp.size()) / nlp.num_constraints() / nlp.num_variables();
  EXPECT_LT(density, 0.05);
}

}  // namespace
