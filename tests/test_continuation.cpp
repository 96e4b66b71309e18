// Continuation (a sequence of warm-started solves) and the dense check of constraints between
// the nodes.
#include <gtest/gtest.h>

#include <cmath>

#include "dcol/continuation.hpp"
#include "dcol/models/validation.hpp"
#include "dcol/solution/constraint_check.hpp"

namespace {

using dcol::ContinuationStage;
using dcol::VectorXd;
using dcol::transcription::Mesh;
using dcol::transcription::Scheme;

dcol::SolveOptions hs(int n) {
  dcol::SolveOptions o;
  o.grid = {Scheme::kHermiteSimpsonSeparated, Mesh::uniform(n)};
  return o;
}

// Minimum energy for x'' = u, |u| <= 1, rest to rest over distance 1, with final time tf.
dcol::ocp::Problem energy(double tf) {
  auto p = dcol::models::double_integrator_min_energy();
  p.phase(0).set_control_bounds(VectorXd::Constant(1, -1.0), VectorXd::Constant(1, 1.0));
  p.phase(0).set_final_time(tf);
  return p;
}

TEST(Continuation, EnergyStepsDownThenMinimumTime) {
  std::vector<ContinuationStage> stages;
  for (double tf : {4.0, 3.0, 2.5})
    stages.push_back({"energy tf=" + std::to_string(tf), energy(tf), hs(20), {}, true});
  ContinuationStage time{
      "minimum time", dcol::models::double_integrator_min_time(), hs(20), {}, false};
  stages.push_back(time);
  const auto r = dcol::solve_continuation(stages);
  ASSERT_TRUE(r.succeeded) << r.message;
  ASSERT_EQ(r.stages.size(), 4u);
  // 1/2 int u^2 with u = a - b t reaching distance 1 in tf: J = 6 / tf^3 (bounds inactive).
  EXPECT_NEAR(r.stages[0].solution.objective, 6.0 / 64.0, 1e-8);
  EXPECT_NEAR(r.stages[1].solution.objective, 6.0 / 27.0, 1e-8);
  EXPECT_NEAR(r.final_solution().objective, 2.0, 1e-6);
  EXPECT_EQ(r.total_iterations(), [&] {
    int n = 0;
    for (const auto& s : r.stages) n += s.solution.iterations;
    return n;
  }());
  EXPECT_GT(r.total_seconds(), 0.0);
  EXPECT_TRUE(r.final_solution().simulation.done);
  EXPECT_FALSE(r.stages[0].solution.simulation.done);  // only the last stage is verified
}

TEST(Continuation, StopsAtTheFirstFailingStageAndNamesIt) {
  std::vector<ContinuationStage> stages;
  stages.push_back({"feasible", energy(3.0), hs(10), {}, true});
  stages.push_back({"too fast", energy(1.0), hs(10), {}, true});  // needs |u| = 6 > 1
  stages.push_back({"never reached", energy(3.0), hs(10), {}, true});
  const auto r = dcol::solve_continuation(stages);
  EXPECT_FALSE(r.succeeded);
  ASSERT_EQ(r.stages.size(), 2u);
  EXPECT_NE(r.message.find("'too fast'"), std::string::npos) << r.message;
  EXPECT_THROW(dcol::solve_continuation({}), dcol::InputError);
}

TEST(Continuation, StagesCanRefine) {
  dcol::refine::RefinementOptions ro;
  ro.tolerance = 1e-8;
  std::vector<ContinuationStage> stages;
  stages.push_back({"coarse", dcol::models::brachistochrone(), hs(6), {}, true});
  stages.push_back({"refined", dcol::models::brachistochrone(), hs(6), ro, true});
  const auto r = dcol::solve_continuation(stages);
  ASSERT_TRUE(r.succeeded) << r.message;
  EXPECT_FALSE(r.stages[1].refinement.empty());
  EXPECT_EQ(r.stages[1].refinement_stop, "tolerance met");
}

// A solve from a previous solution says how it started, and what of the previous multipliers it
// could not use when they were asked for.
TEST(WarmStart, SaysHowItStartedAndWhatItCouldNotCarryOver) {
  using dcol::solution::StartKind;
  const auto problem = dcol::models::brachistochrone();
  const auto coarse = dcol::solve(problem, hs(8));
  ASSERT_TRUE(coarse.succeeded());
  EXPECT_EQ(coarse.start, StartKind::kGuess);
  EXPECT_EQ(coarse.start_note, "");

  auto same = hs(8);
  EXPECT_EQ(dcol::solve(problem, same, coarse).start, StartKind::kValuesAndMultipliers);
  same.warm_start_multipliers = false;  // also on the same layout: values only
  const auto values_only = dcol::solve(problem, same, coarse);
  EXPECT_EQ(values_only.start, StartKind::kValues);
  EXPECT_EQ(values_only.start_note, "");

  auto no_lambda = coarse;  // the same layout, but without the constraints' multipliers
  no_lambda.nlp.constraint_multipliers.resize(0);
  EXPECT_EQ(dcol::solve(problem, hs(8), no_lambda).start, StartKind::kValuesAndMultipliers);

  auto finer = hs(16);
  const auto mapped = dcol::solve(problem, finer, coarse);
  EXPECT_EQ(mapped.start, StartKind::kValuesAndMultipliers);
  EXPECT_EQ(mapped.start_note, "");

  auto no_costates = coarse;
  no_costates.phases[0].costates.resize(0, 0);
  const auto without = dcol::solve(problem, finer, no_costates);
  ASSERT_TRUE(without.succeeded());
  EXPECT_EQ(without.start, StartKind::kValues);
  EXPECT_EQ(without.start_note, "phase 0 of the previous solution has no costate estimates");
  std::string note = "stale";
  EXPECT_FALSE(
      dcol::warm_start(dcol::transcription::Transcription(problem, dcol::grids_for(problem, finer)),
                       no_costates, &note)
          .has_multipliers());
  EXPECT_EQ(note, without.start_note);

  auto none = no_costates;  // as read from a result without multipliers
  none.time_bound_multipliers.clear();
  EXPECT_EQ(dcol::solve(problem, finer, none).start_note,
            "the previous solution carries no multipliers");

  auto no_bound_densities = coarse;
  no_bound_densities.phases[0].bound_lower_density.resize(0, 0);
  const auto partial = dcol::solve(problem, finer, no_bound_densities);
  EXPECT_EQ(partial.start, StartKind::kValuesAndMultipliers);
  EXPECT_NE(partial.start_note.find("phase 0: the bound multipliers of states and controls start "
                                    "at 0"),
            std::string::npos)
      << partial.start_note;

  finer.warm_start_multipliers = false;  // nothing asked for, nothing to report
  EXPECT_EQ(dcol::solve(problem, finer, no_costates).start_note, "");
}

// Minimum energy for x'' = u rest to rest over `distance` in 1 s: a linear-quadratic problem, so
// the NLP's solution (values and multipliers) is linear in the distance.
dcol::ocp::Problem energy_over(double distance) {
  auto p = dcol::models::double_integrator_min_energy();
  p.phase(0).fix_final_state(Eigen::Vector2d(distance, 0.0));
  return p;
}

TEST(SecantPrediction, IsExactAlongALinearFamily) {
  const auto one = dcol::solve(energy_over(1.0), hs(8));
  const auto two = dcol::solve(energy_over(2.0), hs(8), one);
  const auto three = dcol::solve(energy_over(3.0), hs(8), two);
  ASSERT_TRUE(one.succeeded() && two.succeeded() && three.succeeded());
  const auto predicted = dcol::secant_prediction(one, 1.0, two, 2.0, 3.0);
  const double scale = three.nlp.x.cwiseAbs().maxCoeff();
  EXPECT_LT((predicted.nlp.x - three.nlp.x).cwiseAbs().maxCoeff(), 1e-7 * scale);
  const VectorXd& lambda = three.nlp.constraint_multipliers;
  EXPECT_LT((predicted.nlp.constraint_multipliers - lambda).cwiseAbs().maxCoeff(),
            1e-7 * lambda.cwiseAbs().maxCoeff());
  // Started there with the neighbour options, the solver only confirms the optimum.
  dcol::SolveOptions close = hs(8);
  close.solver = dcol::neighbour_solver_options(close.solver);
  const auto from_prediction = dcol::solve(energy_over(3.0), close, predicted);
  ASSERT_TRUE(from_prediction.succeeded()) << from_prediction.message;
  EXPECT_NEAR(from_prediction.objective, three.objective, 1e-9 * three.objective);
  EXPECT_LE(from_prediction.iterations, 2);
  EXPECT_LT(from_prediction.iterations, three.iterations);
}

TEST(SecantPrediction, KeepsBoundMultipliersNonNegativeAndNeedsOneLayout) {
  dcol::solution::Solution older, newer;
  older.nlp.x = VectorXd::Constant(3, 1.0);
  newer.nlp.x = VectorXd::Constant(3, 2.0);
  older.nlp.constraint_multipliers = VectorXd::Constant(2, 4.0);
  newer.nlp.constraint_multipliers = VectorXd::Constant(2, 1.0);
  older.nlp.bound_lower_multipliers = VectorXd::Constant(3, 1.0);
  newer.nlp.bound_lower_multipliers = VectorXd::Constant(3, 0.5);
  older.nlp.bound_upper_multipliers = VectorXd::Zero(3);
  newer.nlp.bound_upper_multipliers = VectorXd::Constant(3, 0.25);
  const auto p = dcol::secant_prediction(older, 0.0, newer, 1.0, 3.0);  // two steps on
  EXPECT_EQ(p.nlp.x, VectorXd::Constant(3, 4.0));
  EXPECT_EQ(p.nlp.constraint_multipliers, VectorXd::Constant(2, -5.0));  // free in sign
  EXPECT_EQ(p.nlp.bound_lower_multipliers, VectorXd::Zero(3));           // -0.5 clamped
  EXPECT_EQ(p.nlp.bound_upper_multipliers, VectorXd::Constant(3, 0.75));
  // Another layout, or values that do not define a secant: the newer solution as it is.
  dcol::solution::Solution other = older;
  other.nlp.x = VectorXd::Constant(4, 1.0);
  EXPECT_EQ(dcol::secant_prediction(other, 0.0, newer, 1.0, 2.0).nlp.x, newer.nlp.x);
  EXPECT_EQ(dcol::secant_prediction(older, 1.0, newer, 1.0, 2.0).nlp.x, newer.nlp.x);
  EXPECT_EQ(dcol::secant_prediction(older, 0.0, newer, 1.0, NAN).nlp.x, newer.nlp.x);
}

// Same sizes on another mesh: the entries do not correspond, so nothing is extrapolated.
TEST(SecantPrediction, NeedsTheSameMeshes) {
  VectorXd nodes(9);
  nodes << 0.0, 0.05, 0.2, 0.3, 0.5, 0.6, 0.7, 0.9, 1.0;
  dcol::SolveOptions uneven;
  uneven.grid = {Scheme::kHermiteSimpsonSeparated, Mesh(nodes)};
  const auto one = dcol::solve(energy_over(1.0), hs(8));
  const auto two = dcol::solve(energy_over(2.0), uneven);
  ASSERT_TRUE(one.succeeded() && two.succeeded());
  ASSERT_EQ(one.nlp.x.size(), two.nlp.x.size());
  EXPECT_FALSE(dcol::secant_applies(one, 1.0, two, 2.0, 3.0));
  EXPECT_EQ(dcol::secant_prediction(one, 1.0, two, 2.0, 3.0).nlp.x, two.nlp.x);
  const auto three = dcol::solve(energy_over(3.0), hs(8), one);
  EXPECT_TRUE(dcol::secant_applies(one, 1.0, three, 3.0, 4.0));
}

TEST(NeighbourSolverOptions, ReplacesTheStagesBarrierStartAndKeepsTheRest) {
  dcol::nlp::SolverOptions base;
  base.ipopt["mu_init"] = 1e-3;
  base.ipopt["warm_start_bound_push"] = 1e-2;
  base.ipopt["max_soc"] = 2;
  base.tolerance = 1e-10;
  const auto o = dcol::neighbour_solver_options(base);
  EXPECT_EQ(std::get<double>(o.ipopt.at("mu_init")), 1e-8);
  EXPECT_EQ(std::get<double>(o.ipopt.at("warm_start_bound_push")), 1e-5);
  EXPECT_EQ(std::get<double>(o.ipopt.at("warm_start_slack_bound_frac")), 1e-5);
  EXPECT_EQ(std::get<int>(o.ipopt.at("max_soc")), 2);
  EXPECT_EQ(o.tolerance, 1e-10);
}

TEST(ConstraintCheck, ViolationsBetweenNodesAreVisible) {
  // Bryson-Denham on a coarse mesh: the state bound x <= 1/9 holds at the points but the cubic
  // bulges above it near the junctions.
  const auto s = dcol::solve(dcol::models::bryson_denham(), hs(7));
  ASSERT_TRUE(s.succeeded());
  const auto margins = dcol::solution::check_constraints(dcol::models::bryson_denham(), s, 50);
  ASSERT_EQ(margins.size(), 1u);
  EXPECT_EQ(margins[0].name, "state 'x' bounds");
  EXPECT_GT(margins[0].min_margin_nodes, -1e-7);
  EXPECT_LT(margins[0].min_margin, -1e-5);
  EXPECT_GT(margins[0].time, 0.0);
  EXPECT_LT(margins[0].time, 1.0);
  // solve() reports the same check in the solution.
  ASSERT_EQ(s.margins.size(), 1u);
  EXPECT_LT(s.margins[0].min_margin, 0.0);
}

}  // namespace
