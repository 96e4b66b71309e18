// Trajectories rebuilt with each scheme's interpolant, and the CSV and JSON writers.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

#include "dcol/core/error.hpp"
#include "dcol/models/validation.hpp"
#include "dcol/solution/report.hpp"
#include "dcol/solution/writers.hpp"
#include "dcol/solve.hpp"

namespace {

using dcol::VectorXd;
using dcol::transcription::Mesh;
using dcol::transcription::Scheme;

dcol::solution::Solution solved(Scheme scheme) {
  dcol::SolveOptions o;
  VectorXd nodes(7);
  nodes << 0.0, 0.05, 0.2, 0.45, 0.5, 0.8, 1.0;
  o.grid = {scheme, Mesh(nodes)};
  auto s = dcol::solve(dcol::models::brachistochrone(), o);
  EXPECT_TRUE(s.succeeded()) << s.message;
  return s;
}

TEST(Trajectory, InterpolantsMatchNodesMidpointsAndRates) {
  for (Scheme scheme : {Scheme::kTrapezoidal, Scheme::kHermiteSimpsonSeparated,
                        Scheme::kHermiteSimpsonCompressed}) {
    SCOPED_TRACE(dcol::transcription::to_string(scheme));
    const auto s = solved(scheme);
    const auto& p = s.phases[0];
    const VectorXd t = p.node_times();
    // Nodes match up to the defects' tolerance (the trapezoidal quadratic ends at x_k+1 only
    // where the defect vanishes).
    for (int k = 0; k < t.size(); ++k) {
      EXPECT_LT((p.state(t[k]) - p.states.col(k)).norm(), 1e-9);
      EXPECT_LT((p.control(t[k]) - p.controls.col(k)).norm(), 1e-12);
      // The interpolant's slope at a node is the dynamics there (both ends of each interval).
      const double eps = 1e-9 * (p.tf - p.t0);
      if (k + 1 < t.size()) {
        EXPECT_LT((p.state_rate(t[k] + eps) - p.derivatives.col(k)).norm(), 1e-6);
      }
      if (k > 0) {
        EXPECT_LT((p.state_rate(t[k] - eps) - p.derivatives.col(k)).norm(), 1e-6);
      }
    }
    if (scheme != Scheme::kTrapezoidal) {
      // The cubic passes through the midpoint state (an equality of the separated scheme, the
      // definition of the compressed one).
      for (int k = 0; k + 1 < t.size(); ++k) {
        const double tm = 0.5 * (t[k] + t[k + 1]);
        EXPECT_LT((p.state(tm) - p.mid_states.col(k)).norm(), 1e-7);
        EXPECT_LT((p.control(tm) - p.mid_controls.col(k)).norm(), 1e-12);
      }
    }
    // Queries outside the phase clamp to its ends.
    EXPECT_LT((p.state(p.t0 - 1.0) - p.states.col(0)).norm(), 1e-12);
    EXPECT_LT((p.state(p.tf + 1.0) - p.states.col(t.size() - 1)).norm(), 1e-9);
  }
}

TEST(Writers, CsvHasNamedColumnsAndOneRowPerTime) {
  const auto s = solved(Scheme::kHermiteSimpsonSeparated);
  std::ostringstream out;
  const VectorXd times = dcol::solution::dense_times(s.phases[0], 4);
  dcol::solution::write_csv(out, s.phases[0], times);
  std::istringstream in(out.str());
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "t,x,y,v,theta");
  int rows = 0;
  std::string line;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, times.size());
  EXPECT_EQ(times.size(), 6 * 4 + 1);
}

TEST(Writers, JsonRoundTripsAndCanStartAnotherSolve) {
  for (Scheme scheme : {Scheme::kTrapezoidal, Scheme::kHermiteSimpsonSeparated,
                        Scheme::kHermiteSimpsonCompressed}) {
    const auto s = solved(scheme);
    const std::string path = ::testing::TempDir() + "/dcol_result.json";
    {
      std::ofstream f(path);
      dcol::solution::write_json(f, s);
    }
    const auto r = dcol::solution::read_json(path);
    ASSERT_EQ(r.phases.size(), 1u);
    EXPECT_DOUBLE_EQ(r.objective, s.objective);
    EXPECT_DOUBLE_EQ(r.phases[0].tf, s.phases[0].tf);
    for (double f : {0.1, 0.33, 0.77}) {
      const double t = f * s.phases[0].tf;
      EXPECT_LT((r.phases[0].state(t) - s.phases[0].state(t)).norm(), 1e-14);
      EXPECT_LT((r.phases[0].control(t) - s.phases[0].control(t)).norm(), 1e-14);
    }
    // Restart on a finer mesh from the saved result.
    dcol::SolveOptions o;
    o.grid = {Scheme::kHermiteSimpsonSeparated, Mesh::uniform(30)};
    const auto again = dcol::solve(dcol::models::brachistochrone(), o, r);
    EXPECT_TRUE(again.succeeded());
    EXPECT_NEAR(again.objective, dcol::models::BrachistochroneOptimum{}.final_time(), 1e-7);
    std::remove(path.c_str());
  }
}

// JSON has no infinity: an absent control bound is written as null and read back as -inf or +inf
// (not NaN), with the finite bound kept exactly.
TEST(Writers, AbsentControlBoundsReadBackInfinite) {
  auto s = solved(Scheme::kHermiteSimpsonSeparated);
  const double inf = std::numeric_limits<double>::infinity();
  s.phases[0].control_lower = VectorXd::Constant(1, -inf);
  s.phases[0].control_upper = VectorXd::Constant(1, 2.5);
  const std::string path = ::testing::TempDir() + "/dcol_result_bounds.json";
  {
    std::ofstream f(path);
    dcol::solution::write_json(f, s);
  }
  auto r = dcol::solution::read_json(path);
  ASSERT_EQ(r.phases[0].control_lower.size(), 1);
  EXPECT_EQ(r.phases[0].control_lower[0], -inf);
  EXPECT_EQ(r.phases[0].control_upper[0], 2.5);
  s.phases[0].control_lower[0] = -1.0;
  s.phases[0].control_upper[0] = inf;
  {
    std::ofstream f(path);
    dcol::solution::write_json(f, s);
  }
  r = dcol::solution::read_json(path);
  EXPECT_EQ(r.phases[0].control_lower[0], -1.0);
  EXPECT_EQ(r.phases[0].control_upper[0], inf);
  std::remove(path.c_str());
}

// A saved result restarts a solve as the in-memory solution would: the same values and the same
// multipliers (costates, path, bound and interpolation densities, boundary, linkage, time
// bounds) mapped onto another mesh.
TEST(Writers, JsonKeepsTheMultipliersForAWarmRestart) {
  const double l = 1.0 / 9.0;
  dcol::ocp::Problem bounded = dcol::models::bryson_denham(l);
  const struct {
    const char* name;
    dcol::ocp::Problem problem;
    Scheme scheme;
  } cases[] = {
      {"brachistochrone, trapezoidal", dcol::models::brachistochrone(), Scheme::kTrapezoidal},
      {"brachistochrone, compressed", dcol::models::brachistochrone(),
       Scheme::kHermiteSimpsonCompressed},
      {"bryson-denham (state bound)", bounded, Scheme::kHermiteSimpsonSeparated},
      {"two phases (linkage, free times)", dcol::models::two_phase_min_time(),
       Scheme::kHermiteSimpsonSeparated},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    dcol::SolveOptions o;
    o.grid = {c.scheme, Mesh::uniform(12)};
    const auto s = dcol::solve(c.problem, o);
    ASSERT_TRUE(s.succeeded()) << s.message;
    const std::string path = ::testing::TempDir() + "/dcol_multipliers.json";
    {
      std::ofstream f(path);
      dcol::solution::write_json(f, s);
    }
    const auto r = dcol::solution::read_json(path);
    std::remove(path.c_str());
    std::vector<dcol::transcription::PhaseGrid> grids(
        c.problem.num_phases(), {Scheme::kHermiteSimpsonSeparated, Mesh::uniform(17)});
    const dcol::transcription::Transcription nlp(c.problem, grids);
    const dcol::nlp::StartPoint from_memory = dcol::warm_start(nlp, s);
    const dcol::nlp::StartPoint from_file = dcol::warm_start(nlp, r);
    ASSERT_TRUE(from_memory.has_multipliers());
    ASSERT_TRUE(from_file.has_multipliers());
    auto same = [](const VectorXd& a, const VectorXd& b) {
      return a.size() == b.size() &&
             (a - b).lpNorm<Eigen::Infinity>() <= 1e-13 * (1.0 + a.lpNorm<Eigen::Infinity>());
    };
    EXPECT_TRUE(same(from_file.x, from_memory.x));
    EXPECT_TRUE(same(from_file.constraint_multipliers, from_memory.constraint_multipliers));
    EXPECT_TRUE(same(from_file.bound_lower_multipliers, from_memory.bound_lower_multipliers));
    EXPECT_TRUE(same(from_file.bound_upper_multipliers, from_memory.bound_upper_multipliers));
    EXPECT_GT(from_file.constraint_multipliers.lpNorm<Eigen::Infinity>(), 0.0);
  }
}

TEST(Writers, MalformedResultFilesNameTheProblem) {
  const std::string path = ::testing::TempDir() + "/dcol_bad.json";
  {
    std::ofstream f(path);
    f << "{\"message\": \"x\", \"objective\": 1, \"iterations\": 2, \"succeeded\": true,\n"
         " \"parameter_names\": [], \"parameters\": [], \"phases\": [{\"name\": \"a\"}]}\n";
  }
  try {
    dcol::solution::read_json(path);
    FAIL() << "expected an InputError";
  } catch (const dcol::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing key 'scheme'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path + ":2:"), std::string::npos) << e.what();
  }
  EXPECT_THROW(dcol::solution::read_json(path + ".missing"), dcol::InputError);
  std::remove(path.c_str());
}

}  // namespace

// The report: Bryson-Denham with x <= l as a path constraint is active on [3l, 1 - 3l] with
// u = 0 there (analytic); the minimum-time double integrator is bang-bang, its control at a bound
// all the time.
TEST(Solution, AFailedSolveListsItsMostViolatedRowsWorstFirst) {
  const auto problem = dcol::models::brachistochrone();
  dcol::transcription::Transcription nlp(problem,
                                         {Scheme::kHermiteSimpsonSeparated, Mesh::uniform(4)});
  const int n = nlp.num_variables(), m = nlp.num_constraints();
  VectorXd xl(n), xu(n), gl(m), gu(m);
  nlp.bounds(xl, xu, gl, gu);
  dcol::nlp::SolveResult result;
  result.status = dcol::nlp::SolveStatus::kInfeasible;
  result.solution.x = nlp.initial_point();
  // Every row on its bounds (the defects are equalities at 0), then five violated and one more.
  result.constraints = gl.cwiseMax(VectorXd::Constant(m, -1.0)).cwiseMin(gu);
  result.constraints[2] = gl[2] - 0.5;  // below
  result.constraints[5] = std::nan("");
  result.constraints[7] = gu[7] + 0.25;  // above; ties with row 9, listed by row
  result.constraints[9] = gu[9] + 0.25;
  result.constraints[11] = gl[11] - 1e-3;
  result.constraints[12] = gu[12] + 1e-6;  // the sixth: not listed
  const auto worst = dcol::extract_solution(nlp, result).worst_violations;
  ASSERT_EQ(static_cast<int>(worst.size()), dcol::solution::Solution::kWorstViolations);
  const int rows[] = {5, 2, 7, 9, 11};
  const double by[] = {std::numeric_limits<double>::infinity(), 0.5, 0.25, 0.25, 1e-3};
  for (int k = 0; k < 5; ++k) {
    SCOPED_TRACE(k);
    EXPECT_EQ(worst[k].row, nlp.describe_row(rows[k]));
    EXPECT_DOUBLE_EQ(worst[k].violation, by[k]);
    if (k > 0) {
      EXPECT_EQ(worst[k].value, result.constraints[rows[k]]);
    }
  }
  EXPECT_TRUE(std::isnan(worst[0].value));
  // A solved problem lists none; nor does a result without constraint values.
  result.status = dcol::nlp::SolveStatus::kSolved;
  EXPECT_TRUE(dcol::extract_solution(nlp, result).worst_violations.empty());
  result.status = dcol::nlp::SolveStatus::kEvaluationError;
  result.constraints.resize(0);
  EXPECT_TRUE(dcol::extract_solution(nlp, result).worst_violations.empty());
}

TEST(Report, ActiveArcControlsAndBoundShares) {
  const double l = 1.0 / 9.0;
  dcol::ocp::Problem problem = dcol::models::bryson_denham(l);
  dcol::ocp::Phase& phase = problem.phase(0);
  phase.set_state_bounds(VectorXd::Constant(2, -dcol::ocp::kInf),
                         VectorXd::Constant(2, dcol::ocp::kInf));
  phase.add_path_constraint(
      "x_max", VectorXd::Constant(1, -dcol::ocp::kInf), VectorXd::Constant(1, l),
      [](const auto& x, const auto&, const auto&, const auto&, auto& g) { g[0] = x[0]; });
  dcol::SolveOptions o;
  o.grid = {Scheme::kHermiteSimpsonSeparated, Mesh::uniform(30)};
  const auto s = dcol::solve(problem, o);
  ASSERT_TRUE(s.succeeded()) << s.message;
  dcol::solution::ReportOptions ro;
  ro.active_tolerance = 1e-5;
  const auto report = dcol::solution::make_report(problem, s, ro);
  ASSERT_EQ(report.phases.size(), 1u);
  const auto& ph = report.phases[0];
  ASSERT_EQ(ph.active.size(), 1u);
  EXPECT_EQ(ph.active[0].constraint, "x_max");
  ASSERT_EQ(ph.active[0].intervals.size(), 1u);
  // The arc's ends within one interval (1/30) of 3l and 1 - 3l.
  EXPECT_NEAR(ph.active[0].intervals[0].first, 3 * l, 1.0 / 30);
  EXPECT_NEAR(ph.active[0].intervals[0].second, 1 - 3 * l, 1.0 / 30);
  ASSERT_EQ(ph.active[0].controls.size(), 1u);
  ASSERT_EQ(ph.active[0].controls[0].size(), 1u);
  const auto& u = ph.active[0].controls[0][0];
  EXPECT_EQ(u.control, "u");
  // u = 0 on the arc, -2/(3l) = -6 just before it: near the ends the interpolant moves away.
  EXPECT_NEAR(u.mean, 0.0, 0.5);
  EXPECT_LE(u.min, u.mean);
  EXPECT_GE(u.max, u.mean);

  const dcol::ocp::Problem di = dcol::models::double_integrator_min_time();
  const auto t = dcol::solve(di, o);
  ASSERT_TRUE(t.succeeded()) << t.message;
  const auto bang = dcol::solution::make_report(di, t);
  ASSERT_EQ(bang.phases[0].control_at_bound.size(), 1u);
  EXPECT_GT(bang.phases[0].control_at_bound[0].second, 0.9);
  EXPECT_TRUE(bang.phases[0].active.empty());
}
