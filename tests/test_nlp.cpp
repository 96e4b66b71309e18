// The Ipopt backend's contract: options are checked, NaNs and exceptions are reported with
// where they came from, callbacks see every iteration and can stop the solve, the limited-memory
// Hessian works, and evaluation after set-up allocates nothing.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <stdexcept>

#include "dcol/models/validation.hpp"
#include "dcol/solve.hpp"

// Counting replacements of the global allocation functions. GCC cannot see that these pair
// malloc with free consistently and warns at inlined call sites.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) {
  return operator new(size);
}
void* operator new(std::size_t size, std::align_val_t align) {
  ++g_allocations;
  const std::size_t a = static_cast<std::size_t>(align);
  if (void* p = std::aligned_alloc(a, (size + a - 1) / a * a)) return p;
  throw std::bad_alloc();
}
// The nothrow forms too (std::stable_sort's buffer uses them): a sanitizer's own would not pair
// with the replaced delete.
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  ++g_allocations;
  return std::malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  return operator new(size, std::nothrow);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}

namespace {

using dcol::SolveOptions;
using dcol::VecIn;
using dcol::VecOut;
using dcol::VectorXd;
using dcol::nlp::SolveStatus;
using dcol::transcription::Mesh;
using dcol::transcription::Scheme;

SolveOptions hs(int n) {
  SolveOptions o;
  o.grid = {Scheme::kHermiteSimpsonSeparated, Mesh::uniform(n)};
  return o;
}

// x' = log(x - 5): NaN wherever x < 5, which is everywhere near the guess x = 0.
struct LogDynamics {
  template <class T>
  void operator()(const VecIn<T>& x, const VecIn<T>& u, const VecIn<T>&, const T&,
                  VecOut<T>& dx) const {
    using std::log;
    dx[0] = log(x[0] - 5.0) + u[0];
  }
};

dcol::ocp::Problem log_problem() {
  dcol::ocp::Problem problem;
  problem.add_phase("drift", {"x"}, {"u"})
      .set_dynamics(LogDynamics{})
      .set_lagrange(
          [](const auto&, const auto& u, const auto&, const auto&) { return u[0] * u[0]; })
      .fix_initial_state(VectorXd::Constant(1, 0.0))
      .set_initial_time(0.0)
      .set_final_time(1.0);
  return problem;
}

TEST(Nlp, NaNFromAUserFunctionNamesTheFunctionPhaseAndPoint) {
  const auto s = dcol::solve(log_problem(), hs(5));
  EXPECT_EQ(s.status, SolveStatus::kEvaluationError);
  EXPECT_NE(s.message.find("drift.dynamics"), std::string::npos) << s.message;
  EXPECT_NE(s.message.find("phase 'drift'"), std::string::npos) << s.message;
  EXPECT_NE(s.message.find("node 0"), std::string::npos) << s.message;
  EXPECT_NE(s.message.find("nan"), std::string::npos) << s.message;
}

struct Throwing {
  template <class T>
  void operator()(const VecIn<T>& x, const VecIn<T>&, const VecIn<T>&, const T&,
                  VecOut<T>& dx) const {
    if (dcol::ad::value(x[0]) > 0.5) throw std::runtime_error("model refused x > 0.5");
    dx[0] = x[0];
  }
};

TEST(Nlp, ExceptionsInUserFunctionsStopTheSolveWithTheirMessage) {
  dcol::ocp::Problem problem;
  problem.add_phase("p", {"x"}, {"u"})
      .set_dynamics(Throwing{})
      .fix_initial_state(VectorXd::Constant(1, 0.0))
      .fix_final_state(VectorXd::Constant(1, 1.0))
      .set_initial_time(0.0)
      .set_final_time(1.0);
  for (int threads : {1, 3}) {  // thrown in a worker thread, it reaches the solver the same way
    auto o = hs(12);
    o.threads = threads;
    const auto s = dcol::solve(problem, o);
    EXPECT_EQ(s.status, SolveStatus::kSolverError);
    EXPECT_NE(s.message.find("model refused x > 0.5"), std::string::npos) << s.message;
  }
}

TEST(Nlp, UnknownOptionsAndBadValuesAreInputErrors) {
  auto o = hs(5);
  o.solver.ipopt["no_such_option"] = 3;
  EXPECT_THROW(dcol::solve(dcol::models::brachistochrone(), o), dcol::InputError);
  o = hs(5);
  o.solver.ipopt["mu_strategy"] = std::string("sideways");
  EXPECT_THROW(dcol::solve(dcol::models::brachistochrone(), o), dcol::InputError);
  o = hs(5);
  o.solver.ipopt["mu_strategy"] = std::string("adaptive");
  EXPECT_TRUE(dcol::solve(dcol::models::brachistochrone(), o).succeeded());
  // An integer for a real-valued option is that number; a real for an integer option is not.
  o = hs(5);
  o.solver.ipopt["resto_penalty_parameter"] = 100;
  EXPECT_TRUE(dcol::solve(dcol::models::brachistochrone(), o).succeeded());
  o = hs(5);
  o.solver.ipopt["max_soc"] = 2.5;
  EXPECT_THROW(dcol::solve(dcol::models::brachistochrone(), o), dcol::InputError);
  // The same verdicts without a solve, cold and warm.
  EXPECT_THROW(dcol::nlp::IpoptSolver(o.solver).check_options(), dcol::InputError);
  EXPECT_THROW(dcol::nlp::IpoptSolver(o.solver).check_options(true), dcol::InputError);
  o.solver.ipopt["max_soc"] = 2;
  EXPECT_NO_THROW(dcol::nlp::IpoptSolver(o.solver).check_options());
  EXPECT_NO_THROW(dcol::nlp::IpoptSolver(o.solver).check_options(true));
}

TEST(Nlp, CallbackSeesEveryIterationAndCanStop) {
  auto o = hs(20);
  int calls = 0;
  int last = -1;
  o.callback = [&](const dcol::nlp::IterationInfo& info) {
    ++calls;
    EXPECT_EQ(info.iteration, last + 1);
    EXPECT_TRUE(std::isfinite(info.objective));
    EXPECT_GE(info.mu, 0.0);
    last = info.iteration;
    return true;
  };
  const auto s = dcol::solve(dcol::models::brachistochrone(), o);
  ASSERT_TRUE(s.succeeded());
  EXPECT_EQ(calls, s.iterations + 1);  // iteration 0 is the start

  o.callback = [](const dcol::nlp::IterationInfo& info) { return info.iteration < 3; };
  const auto stopped = dcol::solve(dcol::models::brachistochrone(), o);
  EXPECT_EQ(stopped.status, SolveStatus::kUserStop);
  EXPECT_EQ(stopped.iterations, 3);
}

TEST(Nlp, LimitedMemoryHessianReachesTheSameOptimum) {
  auto o = hs(20);
  o.solver.exact_hessian = false;
  const auto s = dcol::solve(dcol::models::brachistochrone(), o);
  ASSERT_TRUE(s.succeeded()) << s.message;
  EXPECT_NEAR(s.objective, dcol::models::BrachistochroneOptimum{}.final_time(), 1e-6);
}

// dcol's own KKT solver (SparseLdlt behind Ipopt's Pardiso interface) against MUMPS: the same
// optima, and on the brachistochrone the analytic one.
TEST(Nlp, LdltLinearSolverReachesMumpsOptima) {
  auto mumps = hs(30);
  auto ldlt = hs(30);
  ldlt.solver.linear_solver = dcol::nlp::LinearSolver::kLdlt;
  const auto b_mumps = dcol::solve(dcol::models::brachistochrone(), mumps);
  const auto b_ldlt = dcol::solve(dcol::models::brachistochrone(), ldlt);
  ASSERT_TRUE(b_mumps.succeeded() && b_ldlt.succeeded()) << b_ldlt.message;
  EXPECT_NEAR(b_ldlt.objective, dcol::models::BrachistochroneOptimum{}.final_time(), 1e-6);
  EXPECT_NEAR(b_ldlt.objective, b_mumps.objective, 1e-9);
  const auto d_mumps = dcol::solve(dcol::models::bryson_denham(), mumps);
  const auto d_ldlt = dcol::solve(dcol::models::bryson_denham(), ldlt);
  ASSERT_TRUE(d_mumps.succeeded() && d_ldlt.succeeded()) << d_ldlt.message;
  EXPECT_NEAR(d_ldlt.objective, d_mumps.objective, 1e-8 * std::abs(d_mumps.objective));
  EXPECT_LE(std::abs(d_ldlt.iterations - d_mumps.iterations), 3);
}

// The same final-state condition stated twice: the constraint Jacobian loses rank, every KKT
// matrix is singular, and Ipopt must regularise (it learns so from the linear solver).
TEST(Nlp, RedundantConstraintsAreRegularisedWithEitherLinearSolver) {
  for (const auto solver : {dcol::nlp::LinearSolver::kMumps, dcol::nlp::LinearSolver::kLdlt}) {
    auto problem = dcol::models::brachistochrone();
    for (const char* name : {"x_final", "x_final_again"}) {
      problem.phase(0).add_boundary_constraint(
          name, Eigen::VectorXd::Constant(1, 1.0), Eigen::VectorXd::Constant(1, 1.0),
          [](const auto&, const auto&, const auto&, const auto& xf, const auto&, auto& out) {
            out[0] = xf[0];
          });
    }
    auto o = hs(30);
    o.solver.linear_solver = solver;
    const auto s = dcol::solve(problem, o);
    SCOPED_TRACE(dcol::nlp::to_string(solver));
    ASSERT_TRUE(s.succeeded()) << s.message;
    EXPECT_NEAR(s.objective, dcol::models::BrachistochroneOptimum{}.final_time(), 1e-6);
  }
}

TEST(Nlp, LinearSolverNames) {
  using dcol::nlp::LinearSolver;
  EXPECT_EQ(dcol::nlp::linear_solver_from_string("ldlt"), LinearSolver::kLdlt);
  EXPECT_EQ(dcol::nlp::linear_solver_from_string("mumps"), LinearSolver::kMumps);
  EXPECT_STREQ(dcol::nlp::to_string(LinearSolver::kLdlt), "ldlt");
  EXPECT_THROW(dcol::nlp::linear_solver_from_string("pardiso"), dcol::InputError);
}

TEST(Nlp, ResultReportsTimesAndFeasibility) {
  const auto s = dcol::solve(dcol::models::bryson_denham(), hs(30));
  ASSERT_TRUE(s.succeeded());
  EXPECT_GT(s.wall_seconds, 0.0);
  EXPECT_GT(s.evaluation_seconds, 0.0);
  EXPECT_LT(s.evaluation_seconds, s.wall_seconds);
  EXPECT_GT(s.setup_seconds, 0.0);
  EXPECT_LT(s.primal_infeasibility, 1e-8);
  EXPECT_EQ(s.nlp.constraint_multipliers.size(), s.nlp.constraint_multipliers.size());
}

TEST(Nlp, EvaluationAfterSetUpAllocatesNothing) {
  for (Scheme scheme : {Scheme::kTrapezoidal, Scheme::kHermiteSimpsonSeparated,
                        Scheme::kHermiteSimpsonCompressed}) {
    SCOPED_TRACE(dcol::transcription::to_string(scheme));
    for (auto make :
         {dcol::models::two_phase_min_time, dcol::models::double_integrator_min_energy}) {
      for (int threads : {1, 2}) {
        dcol::transcription::Transcription nlp(make(), {scheme, Mesh::uniform(30)});
        nlp.set_threads(threads);  // the pool's workers and workspaces exist from here on
        const int n = nlp.num_variables(), m = nlp.num_constraints();
        VectorXd x = nlp.initial_point(), grad(n), g(m), lambda = VectorXd::Ones(m);
        std::vector<double> jac(nlp.jacobian_pattern().size()), hess(nlp.hessian_pattern().size());
        double f = 0;
        for (int round = 0; round < 2; ++round) {
          x.array() += 0.01;  // a new point each round: nothing is cached
          const long before = g_allocations.load();
          ASSERT_TRUE(nlp.objective(x.data(), f));
          ASSERT_TRUE(nlp.gradient(x.data(), grad.data()));
          ASSERT_TRUE(nlp.constraints(x.data(), g.data()));
          ASSERT_TRUE(nlp.jacobian(x.data(), jac.data()));
          ASSERT_TRUE(nlp.hessian(x.data(), 1.0, lambda.data(), hess.data()));
          EXPECT_EQ(g_allocations.load() - before, 0) << threads << " threads";
        }
      }
    }
  }
}

TEST(Nlp, ScalingFollowsBoundsAndOverrides) {
  auto problem = dcol::models::bryson_denham();
  problem.phase(0).set_control_bounds(VectorXd::Constant(1, -20.0), VectorXd::Constant(1, 20.0));
  problem.phase(0).set_state_scale(Eigen::Vector2d(0.0, 4.0));
  problem.set_objective_scale(0.25);
  dcol::transcription::Transcription nlp(problem, {Scheme::kTrapezoidal, Mesh::uniform(4)});
  double fs = 0;
  VectorXd xs(nlp.num_variables()), gs(nlp.num_constraints());
  ASSERT_TRUE(nlp.scaling(fs, xs, gs));
  EXPECT_DOUBLE_EQ(fs, 0.25);
  const int node1 = nlp.layout().phases[0].node[1];
  EXPECT_DOUBLE_EQ(xs[node1 + 0], 1.0);          // x: guess-sized (only an upper bound): 1
  EXPECT_DOUBLE_EQ(xs[node1 + 1], 1.0 / 4.0);    // v: overridden, used as given
  EXPECT_DOUBLE_EQ(xs[node1 + 2], 10.0 / 20.0);  // u: typical 20, brought to the band's edge 10
  EXPECT_DOUBLE_EQ(gs[nlp.layout().phases[0].defect_row + 1], 1.0 / 4.0);  // v's defect
  // A small typical size is brought up to 1/10; sizes within [1/10, 10] are left alone.
  problem.phase(0).set_control_bounds(VectorXd::Constant(1, -1e-3), VectorXd::Constant(1, 1e-3));
  problem.phase(0).set_state_scale(Eigen::Vector2d(0.0, 0.0));
  dcol::transcription::Transcription small(problem, {Scheme::kTrapezoidal, Mesh::uniform(4)});
  ASSERT_TRUE(small.scaling(fs, xs, gs));
  EXPECT_DOUBLE_EQ(xs[node1 + 2], 1.0 / (10.0 * 1e-3));
  EXPECT_DOUBLE_EQ(xs[node1 + 1], 1.0);  // v: unbounded, guess of size 1
}

}  // namespace
