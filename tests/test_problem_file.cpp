// Problem files: the schema's keys and defaults, built-in models and their registry, models of
// expressions (boundary and linkage naming included), every class of error with its file, line,
// column and suggestion, the result file and trajectory table, and the shipped problem files:
// each built-in model and its expression twin reach the same optimum.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "dcol/io/model_registry.hpp"
#include "dcol/io/problem_file.hpp"
#include "dcol/io/result_file.hpp"
#include "dcol/io/trajectory_table.hpp"
#include "dcol/models/validation.hpp"
#include "dcol/solution/writers.hpp"
#include "dcol/solve.hpp"

namespace {

namespace fs = std::filesystem;
using dcol::VectorXd;
using dcol::io::ProblemFile;
using dcol::io::ProblemFileError;
using ::testing::HasSubstr;

const std::string kData = DCOL_DATA_DIR;

ProblemFile parse(const std::string& yaml, const std::string& path = "test.yaml") {
  return dcol::io::parse_problem_file(yaml, path);
}

// The error a file gives; fails the test when it parses.
ProblemFileError error_of(const std::string& yaml, const std::string& path = "test.yaml") {
  try {
    parse(yaml, path);
  } catch (const ProblemFileError& e) {
    return e;
  }
  ADD_FAILURE() << "parsed without error:\n" << yaml;
  return ProblemFileError({path, 0, 0}, "no error");
}

// The first line of what(): "file:line:column: reason".
std::string first_line(const std::exception& e) {
  const std::string w = e.what();
  return w.substr(0, w.find('\n'));
}

const std::string kDoubleIntegrator = R"(name: di
phases:
  - name: motion
    states: [x, v]
    controls: [u]
    dynamics: {x: v, v: u}
    objective: {lagrange: 0.5*u^2}
    time: {initial: 0, final: 1}
    bounds:
      initial: {x: 0, v: 0}
      final: {x: 1, v: 0}
)";

std::string temp_dir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("dcol_test_problem_file_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

double eval(const dcol::ad::VectorFunction& f, const std::vector<double>& z, int output = 0) {
  auto ws = f.make_workspace();
  std::vector<double> out(static_cast<std::size_t>(f.num_outputs()));
  f.eval(ws, z.data(), out.data());
  return out[static_cast<std::size_t>(output)];
}

// ---- Built-in models ------------------------------------------------------------------------

TEST(ProblemFile, BuiltinModelWithParameterOverrides) {
  const ProblemFile f =
      parse("model:\n  builtin: brachistochrone\n  parameters: {xf: 2, g: 2*2}\n");
  EXPECT_EQ(f.builtin, "brachistochrone");
  EXPECT_EQ(f.name, "test");  // the file's stem
  ASSERT_EQ(f.problem.num_phases(), 1);
  const auto& phase = f.problem.phase(0);
  EXPECT_EQ(phase.final_state_lower()[0], 2.0);
  const dcol::models::BrachistochroneOptimum opt{2.0, 4.0};
  EXPECT_DOUBLE_EQ(phase.final_time().guess, 1.2 * opt.final_time());
  // The shorthand: the model's name alone, its defaults.
  const ProblemFile g = parse("model: bryson_denham\n");
  EXPECT_DOUBLE_EQ(g.problem.phase(0).state_upper()[0], 1.0 / 9.0);
  ASSERT_EQ(g.solve.grids.size(), 1u);
  EXPECT_EQ(g.solve.grids[0].mesh.intervals(), 20);
  EXPECT_EQ(g.solve.grids[0].scheme, dcol::transcription::Scheme::kHermiteSimpsonSeparated);
}

TEST(ProblemFile, RegistryTakesNewModels) {
  dcol::io::BuiltinModel m;
  m.name = "test_scaled_min_energy";
  m.description = "the minimum-energy double integrator to x = d";
  dcol::io::ModelArgument d;
  d.name = "d";
  d.default_number = 1.0;
  m.arguments.push_back(d);
  m.make = [](const dcol::io::ModelArguments& a) {
    dcol::ocp::Problem p = dcol::models::double_integrator_min_energy();
    p.phase(0).fix_final_state(Eigen::Vector2d(a.number("d"), 0.0));
    return p;
  };
  auto& registry = dcol::io::ModelRegistry::builtin();
  if (registry.find(m.name) == nullptr) registry.add(m);
  EXPECT_THROW(registry.add(m), dcol::InputError);
  const ProblemFile f = parse("model: {builtin: test_scaled_min_energy, parameters: {d: 3}}\n");
  EXPECT_EQ(f.problem.phase(0).final_state_upper()[0], 3.0);
  dcol::SolveOptions o = f.solve;
  const auto s = dcol::solve(f.problem, o);
  ASSERT_TRUE(s.succeeded()) << s.message;
  EXPECT_NEAR(s.objective, 6.0 * 9.0, 1e-6);  // J scales with d^2
  EXPECT_THAT(
      first_line(error_of("model: {builtin: test_scaled_min_energy, parameters: {e: 3}}\n")),
      HasSubstr("unknown parameter 'e' of model 'test_scaled_min_energy'"));
}

TEST(ProblemFile, UnknownModelAndParameterSuggestTheNearest) {
  const auto e = error_of("name: x\nmodel:\n  builtin: brachistocrone\n");
  EXPECT_THAT(first_line(e),
              HasSubstr("test.yaml:3:12: unknown built-in model 'brachistocrone' (did you mean "
                        "'brachistochrone'?); the built-in models are: "
                        "double_integrator_min_time, double_integrator_min_energy, "
                        "bryson_denham, brachistochrone, two_phase_min_time, hypersensitive"));
  const auto p = error_of("model:\n  builtin: brachistochrone\n  parameters: {xf: 1, gg: 2}\n");
  EXPECT_THAT(first_line(p), HasSubstr("test.yaml:3:23: unknown parameter 'gg' of model "
                                       "'brachistochrone' (did you mean 'g'?)"));
  const auto q = error_of("model: brachistochrone\nphases: []\n");
  EXPECT_THAT(first_line(q), HasSubstr("test.yaml:2:1: 'phases' cannot be used with a built-in"));
}

// ---- Models of expressions ------------------------------------------------------------------

TEST(ProblemFile, ExpressionModelBuildsThePhase) {
  const ProblemFile f = parse(R"(name: slide
constants: {g: 2, half: g/4}
parameters:
  - {name: k, lower: 0, upper: 3, guess: 1.5}
phases:
  - name: p
    states: [x, v]
    controls: [u]
    definitions:
      - a: k*u - g*sin(x)
      - b: a*half
    dynamics: {v: b + t, x: v}
    path:
      - {name: power, expression: u*v, upper: 4}
    time:
      initial: 0
      final: {lower: 0.5, upper: 5}
    bounds:
      states: {v: [-1, inf]}
      controls: {u: [-pi/2, pi/2]}
      initial: {x: 0, v: 0}
      final: {x: [1, 2]}
    scale: {x: 2, u: 0.5}
)");
  ASSERT_EQ(f.problem.num_phases(), 1);
  ASSERT_EQ(f.problem.num_parameters(), 1);
  EXPECT_EQ(f.problem.parameters()[0].guess, 1.5);
  const auto& p = f.problem.phase(0);
  EXPECT_EQ(p.state_names(), (std::vector<std::string>{"x", "v"}));
  EXPECT_EQ(p.state_lower()[1], -1.0);
  EXPECT_TRUE(std::isinf(p.state_upper()[1]));
  EXPECT_DOUBLE_EQ(p.control_lower()[0], -dcol::models::kPi / 2);
  EXPECT_EQ(p.final_state_lower()[0], 1.0);
  EXPECT_EQ(p.final_state_upper()[0], 2.0);
  EXPECT_EQ(p.final_time().lower, 0.5);
  EXPECT_EQ(p.final_time().guess, 2.75);  // the midpoint by default
  EXPECT_EQ(p.state_scale()[0], 2.0);
  EXPECT_EQ(p.control_scale()[0], 0.5);
  // Inputs [x, v, u, k, t]; dynamics in state order whatever the map's order.
  const std::vector<double> z = {0.3, -0.2, 0.7, 1.5, 0.25};
  const double a = 1.5 * 0.7 - 2 * std::sin(0.3);
  EXPECT_DOUBLE_EQ(eval(p.dynamics(), z, 0), -0.2);
  EXPECT_DOUBLE_EQ(eval(p.dynamics(), z, 1), a * 0.5 + 0.25);
  ASSERT_EQ(p.path_constraints().size(), 1u);
  EXPECT_EQ(p.path_constraints()[0].name, "power");
  EXPECT_DOUBLE_EQ(eval(p.path_constraints()[0].function, z), 0.7 * -0.2);
  EXPECT_EQ(p.path_constraints()[0].upper[0], 4.0);
  EXPECT_EQ(p.dynamics().name(), "phase 'p' dynamics");
}

TEST(ProblemFile, BoundaryExpressionsNameTheEndsWithSuffixes) {
  const ProblemFile f = parse(R"(phases:
  - name: p
    states: [x, v]
    controls: [u]
    dynamics: {x: v, v: u}
    boundary:
      - {name: rise, expression: x_f - 2*x_0 + v_f*v_0, equals: 1}
      - {expression: tf - t0, lower: 1}
    objective: {mayer: tf + x_f^2, lagrange: u^2}
    time: {initial: 0, final: {lower: 1, upper: 3, guess: 2}}
)");
  const auto& p = f.problem.phase(0);
  ASSERT_EQ(p.boundary_constraints().size(), 2u);
  EXPECT_EQ(p.boundary_constraints()[1].name, "boundary_2");
  // Boundary inputs [t0, x0 (x, v), tf, xf (x, v)].
  const std::vector<double> z = {0.5, 1.0, 2.0, 3.0, 4.0, 5.0};
  EXPECT_DOUBLE_EQ(eval(p.boundary_constraints()[0].function, z), 4.0 - 2.0 + 5.0 * 2.0);
  EXPECT_DOUBLE_EQ(eval(p.boundary_constraints()[1].function, z), 2.5);
  EXPECT_DOUBLE_EQ(eval(p.mayer(), z), 3.0 + 16.0);
  EXPECT_EQ(p.boundary_constraints()[0].lower[0], 1.0);
  EXPECT_EQ(p.boundary_constraints()[0].upper[0], 1.0);
}

TEST(ProblemFile, LinkagesReplaceContinuityForTheirPair) {
  const std::string phases = R"(phases:
  - name: a
    states: [x]
    controls: [u]
    dynamics: {x: u}
    time: {initial: 0, final: {lower: 0, upper: 2, guess: 1}}
  - name: b
    states: [y]
    controls: [w]
    dynamics: {y: w}
    time: {initial: {lower: 0, upper: 2, guess: 1}, final: 3}
)";
  EXPECT_EQ(parse(phases).problem.linkages().size(), 1u);  // default continuity
  const ProblemFile f = parse(phases + R"(linkages:
  - between: [a, b]
    continuity: false
    constraints:
      - {name: jump, expression: y_0 - 2*x_f, equals: 0}
      - {expression: t0 - tf, equals: 0}
)");
  const auto links = f.problem.linkages();
  ASSERT_EQ(links.size(), 2u);
  EXPECT_EQ(links[0].phase_a, 0);
  EXPECT_EQ(links[0].phase_b, 1);
  // Linkage inputs [xf_a, tf_a, x0_b, t0_b].
  const std::vector<double> z = {1.5, 0.9, 4.0, 1.1};
  EXPECT_DOUBLE_EQ(eval(links[0].constraint.function, z), 4.0 - 3.0);
  EXPECT_DOUBLE_EQ(eval(links[1].constraint.function, z), 1.1 - 0.9);
  // Continuity plus a constraint: three rows between a and b.
  const ProblemFile g = parse(phases + R"(linkages:
  - between: [a, b]
    constraints: [{expression: y_0 + x_f, upper: 5}]
)");
  EXPECT_EQ(g.problem.linkages().size(), 2u);
  EXPECT_THAT(first_line(error_of(phases + "linkages:\n  - between: [a, c]\n")),
              HasSubstr("test.yaml:13:18: unknown phase 'c' in 'between' of linkage 1"));
  EXPECT_THAT(
      first_line(error_of(phases + "linkages:\n  - {between: [a, b], continuity: false}\n")),
      HasSubstr("has neither continuity nor constraints"));
}

TEST(ProblemFile, NumbersMayBeConstantExpressionsAndInfinities) {
  const ProblemFile f = parse(R"(constants: {r: 2, r2: r^2}
phases:
  - name: p
    states: [x]
    dynamics: {x: 0}
    time: {final: r2 + 1}
    bounds:
      states: {x: [-inf, sqrt(r2)*pi]}
      initial: {x: [-.inf, 1e-3]}
)");
  const auto& p = f.problem.phase(0);
  EXPECT_EQ(p.final_time().lower, 5.0);
  EXPECT_DOUBLE_EQ(p.state_upper()[0], 2 * dcol::models::kPi);
  EXPECT_TRUE(std::isinf(p.state_lower()[0]) && p.state_lower()[0] < 0);
  EXPECT_TRUE(std::isinf(p.initial_state_lower()[0]));
  EXPECT_EQ(p.initial_state_upper()[0], 1e-3);
  EXPECT_THAT(first_line(error_of("constants: {a: b, b: 1}\nphases: []\n")),
              HasSubstr("test.yaml:1:16: expected a number or an expression of constants for "
                        "constant 'a': unknown name 'b' at column 1"));
  EXPECT_THAT(first_line(error_of("constants: {a: 1/0}\nphases: []\n")),
              HasSubstr("constant 'a' evaluates to inf"));
  EXPECT_THAT(first_line(error_of("constants: {a: .nan}\nphases: []\n")),
              HasSubstr("constant 'a' must be a number, not NaN"));
}

TEST(ProblemFile, GridsDefaultsOverridesAndNodes) {
  const std::string two = R"(grid: {scheme: trapezoidal, intervals: 12}
phases:
  - name: a
    states: [x]
    dynamics: {x: 1}
    time: {initial: 0, final: {lower: 0, upper: 2, guess: 1}}
    grid: {intervals: 5}
  - name: b
    states: [x]
    dynamics: {x: 1}
    time: {initial: {lower: 0, upper: 2, guess: 1}, final: 3}
    grid: {scheme: hermite-simpson-compressed, nodes: [0, 0.25, 1]}
)";
  const ProblemFile f = parse(two);
  ASSERT_EQ(f.solve.grids.size(), 2u);
  EXPECT_EQ(f.solve.grids[0].scheme, dcol::transcription::Scheme::kTrapezoidal);
  EXPECT_EQ(f.solve.grids[0].mesh.intervals(), 5);
  EXPECT_EQ(f.solve.grids[1].scheme, dcol::transcription::Scheme::kHermiteSimpsonCompressed);
  EXPECT_EQ(f.solve.grids[1].mesh.nodes(), (VectorXd(3) << 0, 0.25, 1).finished());
  EXPECT_THAT(first_line(error_of("model: bryson_denham\ngrid: {nodes: [0, 0.5, 0.4, 1]}\n")),
              HasSubstr("test.yaml:2:24: the nodes of 'grid' must increase strictly"));
  EXPECT_THAT(first_line(error_of("model: bryson_denham\ngrid: {nodes: [0.1, 1]}\n")),
              HasSubstr("test.yaml:2:16: the first node of 'grid' must be 0"));
  EXPECT_THAT(first_line(error_of("model: bryson_denham\ngrid: {intervals: 0}\n")),
              HasSubstr("test.yaml:2:19: 'intervals' of 'grid' must lie between 1 and 100000"));
  EXPECT_THAT(first_line(error_of("model: bryson_denham\ngrid: {scheme: hermite-simson}\n")),
              HasSubstr("unknown scheme 'hermite-simson' (did you mean 'hermite-simpson'?)"));
  EXPECT_THAT(first_line(error_of("model: bryson_denham\ngrid: {intervals: 4, nodes: [0, 1]}\n")),
              HasSubstr("give either 'intervals' or 'nodes'"));
}

TEST(ProblemFile, ExplicitGuessPoints) {
  const ProblemFile f = parse(kDoubleIntegrator + R"(guess:
  phases:
    motion:
      time: [0, 0.5, 1]
      states: {x: [0, 0.5, 1], v: 1}
      controls: {u: [1, 0, -1]}
)");
  const auto& g = f.problem.phase(0).guess();
  ASSERT_EQ(g.time.size(), 3);
  EXPECT_EQ(g.states(0, 1), 0.5);
  EXPECT_EQ(g.states(1, 2), 1.0);
  EXPECT_EQ(g.controls(0, 2), -1.0);
  const auto e = error_of(kDoubleIntegrator + R"(guess:
  phases:
    motion:
      time: [0, 1]
      states: {x: [0, 0.5, 1], v: 0}
      controls: {u: 0}
)");
  EXPECT_EQ(first_line(e),
            "test.yaml:16:19: expected 2 values for state 'x' in the guess of phase "
            "'motion' (one per guess time), got 3");
  EXPECT_THAT(first_line(error_of(kDoubleIntegrator + R"(guess:
  phases:
    motoin: {time: [0, 1], states: {x: 0, v: 0}, controls: {u: 0}}
)")),
              HasSubstr("unknown phase 'motoin' in 'guess' (did you mean 'motion'?)"));
  EXPECT_THAT(first_line(error_of(kDoubleIntegrator + R"(guess:
  phases:
    motion: {time: [0, 1], states: {x: 0}, controls: {u: 0}}
)")),
              HasSubstr("has no values for state 'v'"));
}

TEST(ProblemFile, GuessFromAResultFile) {
  const std::string dir = temp_dir("guess");
  const auto solved = dcol::solve(dcol::models::double_integrator_min_energy(), {});
  ASSERT_TRUE(solved.succeeded());
  {
    std::ofstream out(dir + "/result.json");
    dcol::solution::write_json(out, solved);
  }
  const std::string file = dir + "/p.yaml";
  const ProblemFile f = parse(kDoubleIntegrator + "guess: {from: .}\n", file);
  ASSERT_TRUE(f.start.has_value());
  EXPECT_EQ(f.start_path, (fs::path(dir) / "result.json").lexically_normal().string());
  EXPECT_EQ(f.start->phases[0].states.cols(), solved.phases[0].states.cols());
  // A result of another shape is rejected where it is named.
  const auto other = dcol::solve(dcol::models::two_phase_min_time(), {});
  {
    std::ofstream out(dir + "/two.json");
    dcol::solution::write_json(out, other);
  }
  EXPECT_THAT(first_line(error_of(kDoubleIntegrator + "guess: {from: two.json}\n", file)),
              HasSubstr("p.yaml:12:15: the guess '" + dir +
                        "/two.json' has 2 phases; the "
                        "problem has 1"));
  EXPECT_THAT(first_line(error_of(kDoubleIntegrator + "guess: {from: missing.json}\n", file)),
              HasSubstr("p.yaml:12:15: cannot read the guess"));
}

TEST(ProblemFile, SolverAndOutputOptions) {
  const ProblemFile f = parse(
      "model: bryson_denham\n"
      "solver:\n"
      "  tolerance: 1e-9\n"
      "  max_iterations: 50\n"
      "  hessian: limited-memory\n"
      "  linear_solver: mumps\n"
      "  factorise_ahead: false\n"
      "  ipopt: {print_frequency_iter: 2, bound_push: 0.001, mu_strategy: adaptive}\n"
      "output: {folder: out/here, plots: [controls], samples_per_interval: 3}\n",
      "/some/dir/p.yaml");
  EXPECT_EQ(f.solve.solver.tolerance, 1e-9);
  EXPECT_EQ(f.solve.solver.max_iterations, 50);
  EXPECT_FALSE(f.solve.solver.exact_hessian);
  EXPECT_EQ(f.solve.solver.linear_solver, dcol::nlp::LinearSolver::kMumps);
  EXPECT_EQ(parse("model: bryson_denham\n", "a/b.yaml").solve.solver.linear_solver,
            dcol::nlp::LinearSolver::kLdlt);
  EXPECT_THAT(first_line(error_of("model: bryson_denham\nsolver: {linear_solver: ma27}\n")),
              HasSubstr("'linear_solver' of 'solver' must be mumps or ldlt, got 'ma27'"));
  EXPECT_FALSE(f.solve.solver.factorise_ahead);
  EXPECT_TRUE(parse("model: bryson_denham\n", "a/b.yaml").solve.solver.factorise_ahead);
  EXPECT_THAT(first_line(error_of("model: bryson_denham\nsolver: {factorise_ahead: maybe}\n")),
              HasSubstr("'factorise_ahead' of 'solver'"));
  EXPECT_EQ(std::get<int>(f.solve.solver.ipopt.at("print_frequency_iter")), 2);
  EXPECT_EQ(std::get<double>(f.solve.solver.ipopt.at("bound_push")), 0.001);
  EXPECT_EQ(std::get<std::string>(f.solve.solver.ipopt.at("mu_strategy")), "adaptive");
  EXPECT_EQ(f.key_locations.at("solver.ipopt.bound_push").str(), "/some/dir/p.yaml:8:48");
  EXPECT_EQ(f.output.folder, "/some/dir/out/here");
  EXPECT_FALSE(f.output.plot_states);
  EXPECT_TRUE(f.output.plot_controls);
  EXPECT_EQ(f.output.samples_per_interval, 3);
  EXPECT_EQ(parse("model: bryson_denham\n", "a/b.yaml").output.folder, "results/b");
  EXPECT_THAT(first_line(error_of("model: bryson_denham\nsolver: {hessian: exakt}\n")),
              HasSubstr("'hessian' of 'solver' must be exact or limited-memory, got 'exakt' (did "
                        "you mean 'exact'?)"));
  EXPECT_THAT(first_line(error_of("model: bryson_denham\nsolver: {tolerance: -1}\n")),
              HasSubstr("test.yaml:2:21: 'tolerance' of 'solver' must be a finite number > 0"));
}

// ---- Errors ---------------------------------------------------------------------------------

TEST(ProblemFileErrors, UnknownKeysSuggestTheNearest) {
  const auto e = error_of("model: bryson_denham\nsovler: {tolerance: 1e-9}\n");
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().column, 1);
  EXPECT_THAT(e.reason(), HasSubstr("unknown key 'sovler' in the problem file (did you mean "
                                    "'solver'?); expected one of: name,"));
  EXPECT_THAT(std::string(e.what()), HasSubstr("\n  sovler: {tolerance: 1e-9}\n  ^"));
  std::string phase = kDoubleIntegrator;
  phase.replace(phase.find("dynamics"), 8, "dynamcs");
  const auto p = error_of(phase);
  EXPECT_EQ(first_line(p),
            "test.yaml:6:5: unknown key 'dynamcs' in phase 1 ('motion') (did you "
            "mean 'dynamics'?); expected one of: name, states, controls, "
            "definitions, dynamics, path, boundary, objective, time, bounds, "
            "scale, grid");
  EXPECT_THAT(first_line(error_of("model: bryson_denham\nsolver: {max_iter: 3}\n")),
              HasSubstr("test.yaml:2:10: unknown key 'max_iter' in 'solver' (did you mean "
                        "'max_iterations'?)"));
}

TEST(ProblemFileErrors, TheOnceReservedKeysAreKeys) {
  // refinement, continuation and seed were reserved before they existed; now they parse.
  EXPECT_TRUE(parse("model: bryson_denham\nrefinement: {}\n").refinement.has_value());
  EXPECT_EQ(parse("model: bryson_denham\ncontinuation: [{}]\n").stages.size(), 1u);
  EXPECT_TRUE(parse("model: planar_obstacles_example\nseed: true\n").seed);
  const auto e = error_of("model: bryson_denham\nrefinment: {}\n");
  EXPECT_EQ(first_line(e),
            "test.yaml:2:1: unknown key 'refinment' in the problem file (did you mean "
            "'refinement'?); expected one of: name, description, model, constants, parameters, "
            "phases, linkages, objective_scale, grid, guess, seed, solver, refinement, "
            "continuation, sweep, output");
}

TEST(ProblemFileErrors, DuplicateKeys) {
  const auto e = error_of("model: bryson_denham\ngrid: {intervals: 4}\ngrid: {intervals: 5}\n");
  EXPECT_EQ(first_line(e),
            "test.yaml:3:1: duplicate key 'grid' in the problem file (first given "
            "on line 2)");
}

TEST(ProblemFileErrors, UnknownNameInAnExpressionPointsAtTheCharacter) {
  std::string text = kDoubleIntegrator;
  text.replace(text.find("{x: v, v: u}"), 12, "{x: v, v: uu + sin(x)}");
  const auto e = error_of(text);
  // "    dynamics: {x: v, v: uu + sin(x)}": the expression starts at column 25.
  EXPECT_EQ(e.where().line, 6);
  EXPECT_EQ(e.where().column, 25);
  EXPECT_THAT(e.reason(), HasSubstr("phase 'motion' dynamics of 'v': unknown name 'uu' at column "
                                    "1 (did you mean 'u'?); known names: x, v, u, t, pi"));
  EXPECT_THAT(std::string(e.what()),
              HasSubstr("    dynamics: {x: v, v: uu + sin(x)}\n                          ^"));
  // Quoted on one line: the column still maps into the file.
  std::string quoted = kDoubleIntegrator;
  quoted.replace(quoted.find("0.5*u^2"), 7, "\"0.5*u^2 + vv\"");
  const auto q = error_of(quoted);
  EXPECT_EQ(q.where().line, 7);
  EXPECT_EQ(q.where().column, 38);
  // A block scalar: the node's position, with the expression's own line and column.
  std::string block = kDoubleIntegrator;
  block.replace(block.find("{lagrange: 0.5*u^2}"), 19,
                "\n      lagrange: |\n        0.5*u^2\n          + w");
  const auto b = error_of(block);
  EXPECT_EQ(b.where().line, 8);
  EXPECT_THAT(b.reason(), HasSubstr("unknown name 'w' at line 2, column 5"));
  EXPECT_THAT(std::string(b.what()), HasSubstr("\n    + w\n      ^"));
}

TEST(ProblemFileErrors, SyntaxErrorsCarryTheColumn) {
  std::string text = kDoubleIntegrator;
  text.replace(text.find("0.5*u^2"), 7, "0.5*(u^2");
  const auto e = error_of(text);
  EXPECT_EQ(e.where().line, 7);
  EXPECT_EQ(e.where().column, 35);  // the end of "0.5*(u^2", which starts at column 27
  EXPECT_THAT(e.reason(), HasSubstr("phase 'motion' Lagrange integrand: expected ')' at column 9, "
                                    "found the end of the expression (to close the '(' at column "
                                    "5)"));
}

TEST(ProblemFileErrors, DefinitionsAreCheckedAtTheirOwnPosition) {
  std::string text = kDoubleIntegrator;
  text.replace(text.find("    dynamics"), 0,
               "    definitions:\n      - a: 2*v\n      - b: a + c\n      - c: 1\n");
  const auto e = error_of(text);
  EXPECT_EQ(first_line(e),
            "test.yaml:8:16: phase 'motion', definition 'b': 'c' at column 5 is "
            "defined after 'b'; a definition may use only inputs, constants and "
            "earlier definitions");
}

TEST(ProblemFileErrors, MisplacedNamesGetAHint) {
  std::string text = kDoubleIntegrator;
  text.replace(text.find("    time"), 0, "    boundary:\n      - {expression: x - 1, equals: 0}\n");
  EXPECT_THAT(first_line(error_of(text)),
              HasSubstr("test.yaml:9:22: phase 'motion' boundary condition 'boundary_1': unknown "
                        "name 'x' at column 1"));
  EXPECT_THAT(first_line(error_of(text)),
              HasSubstr("; at the ends of a phase write x_0 (at t0) or x_f (at tf)"));
  std::string point = kDoubleIntegrator;
  point.replace(point.find("0.5*u^2"), 7, "u*x_f");
  EXPECT_THAT(first_line(error_of(point)),
              HasSubstr("; values at t0 and tf exist only in boundary conditions"));
}

TEST(ProblemFileErrors, WrongTypesAndShapes) {
  std::string text = kDoubleIntegrator;
  text.replace(text.find("final: {x: 1, v: 0}"), 19, "final: {x: [1, 2, 3], v: 0}");
  EXPECT_EQ(first_line(error_of(text)),
            "test.yaml:11:18: expected [lower, upper] (2 numbers) for state 'x' in 'final' of the "
            "bounds of phase 'motion', got 3 numbers");
  std::string seq = kDoubleIntegrator;
  seq.replace(seq.find("states: [x, v]"), 14, "states: {x: 1}");
  EXPECT_EQ(first_line(error_of(seq)),
            "test.yaml:4:13: expected a list for the states of phase 'motion', got a map");
  std::string num = kDoubleIntegrator;
  num.replace(num.find("final: 1}"), 9, "final: [1]}");
  EXPECT_THAT(first_line(error_of(num)),
              HasSubstr("test.yaml:8:31: expected a number (fixed) or a map {lower, upper, guess} "
                        "(free) for the final time of phase 'motion', got a list"));
  EXPECT_THAT(first_line(error_of("model: bryson_denham\ngrid: {intervals: many}\n")),
              HasSubstr("expected an integer between 1 and 100000 for 'intervals' of 'grid', got "
                        "'many'"));
  EXPECT_THAT(first_line(error_of("- 1\n- 2\n")),
              HasSubstr("test.yaml:1:1: expected a map for the problem file, got a list"));
  std::string def = kDoubleIntegrator;
  def.replace(def.find("    dynamics"), 0, "    definitions:\n      - {a: 1, b: 2}\n");
  EXPECT_THAT(first_line(error_of(def)),
              HasSubstr("test.yaml:7:9: expected a one-entry map 'name: expression' for "
                        "definition 1 of phase 'motion', got 2 entries"));
}

TEST(ProblemFileErrors, EmptyBounds) {
  std::string text = kDoubleIntegrator;
  text.replace(text.find("    bounds:\n"), 12, "    bounds:\n      states: {v: [2, 1]}\n");
  EXPECT_EQ(first_line(error_of(text)),
            "test.yaml:10:19: the bounds of state 'v' in 'states' of the bounds of phase 'motion' "
            "are empty: lower 2 > upper 1");
  EXPECT_THAT(
      first_line(error_of("parameters:\n  - {name: k, lower: 3, upper: 1}\n"
                          "phases: []\n")),
      HasSubstr("test.yaml:2:22: the bounds of parameter 'k' are empty: lower 3 > upper 1"));
  std::string time = kDoubleIntegrator;
  time.replace(time.find("final: 1}"), 9, "final: {lower: 2, upper: 1}}");
  EXPECT_THAT(first_line(error_of(time)),
              HasSubstr("the bounds of the final time of phase 'motion' are empty: lower 2 > "
                        "upper 1"));
  std::string path = kDoubleIntegrator;
  path.replace(path.find("    time"), 0,
               "    path:\n      - {expression: u, lower: 1, upper: 0}\n");
  EXPECT_THAT(first_line(error_of(path)),
              HasSubstr("test.yaml:9:32: the bounds of phase 'motion' path constraint 'path_1' "
                        "are empty: lower 1 > upper 0"));
}

TEST(ProblemFileErrors, BoundaryValuesOutsideTheirBounds) {
  std::string text = kDoubleIntegrator;
  text.replace(text.find("    bounds:\n"), 12, "    bounds:\n      states: {x: [0, 0.5]}\n");
  EXPECT_EQ(first_line(error_of(text)),
            "test.yaml:12:18: the final value 1 of state 'x' lies outside its bounds [0, 0.5] "
            "(given on line 10)");
  std::string guess = kDoubleIntegrator;
  guess.replace(guess.find("final: 1}"), 9, "final: {lower: 1, upper: 2, guess: 3}}");
  EXPECT_THAT(first_line(error_of(guess)),
              HasSubstr("the guess 3 of the final time of phase 'motion' lies outside its bounds "
                        "[1, 2]"));
}

TEST(ProblemFileErrors, MissingRequiredKeysAreReportedAtTheParent) {
  std::string text = kDoubleIntegrator;
  text.replace(text.find("    time: {initial: 0, final: 1}\n"), 33, "    time: {initial: 0}\n");
  EXPECT_EQ(first_line(error_of(text)),
            "test.yaml:8:11: missing required key 'final' in the time of phase 'motion'");
  std::string dyn = kDoubleIntegrator;
  dyn.replace(dyn.find("{x: v, v: u}"), 12, "{x: v}");
  EXPECT_EQ(first_line(error_of(dyn)),
            "test.yaml:6:15: the dynamics of phase 'motion' has no expression for state 'v'; "
            "every state needs one");
  EXPECT_EQ(first_line(error_of("name: x\n")),
            "test.yaml:1:1: missing required key: a problem file needs 'model' (a built-in model) "
            "or 'phases' (a model of expressions)");
  EXPECT_THAT(first_line(error_of("")), HasSubstr("the file is empty"));
  std::string second = kDoubleIntegrator + R"(  - name: again
    states: [x]
    dynamics: {x: 1}
    time: {final: 2}
)";
  EXPECT_THAT(first_line(error_of(second)),
              HasSubstr("test.yaml:15:11: missing required key 'initial' in the time of phase "
                        "'again' (only the first phase starts at 0 by default)"));
}

TEST(ProblemFileErrors, NamesAreChecked) {
  std::string t = kDoubleIntegrator;
  t.replace(t.find("controls: [u]"), 13, "controls: [t]");
  EXPECT_THAT(first_line(error_of(t)),
              HasSubstr("test.yaml:5:16: 't' is the time in phase 'motion'; choose another name"));
  std::string dup = kDoubleIntegrator;
  dup.replace(dup.find("controls: [u]"), 13, "controls: [x]");
  EXPECT_THAT(first_line(error_of(dup)),
              HasSubstr("duplicate name 'x' in the states and controls of phase 'motion'"));
  std::string fn = kDoubleIntegrator;
  fn.replace(fn.find("controls: [u]"), 13, "controls: [sin]");
  EXPECT_THAT(first_line(error_of(fn)), HasSubstr("test.yaml:5:16: phase 'motion': 'sin' is "
                                                  "reserved for the built-in function"));
  std::string bad = kDoubleIntegrator;
  bad.replace(bad.find("controls: [u]"), 13, "controls: [2u]");
  EXPECT_THAT(first_line(error_of(bad)),
              HasSubstr("an entry of the controls of phase 'motion' must be a name of letters"));
}

TEST(ProblemFileErrors, MalformedYamlHasAPosition) {
  const auto e = error_of("model: bryson_denham\ngrid: {intervals: 4\n");
  EXPECT_EQ(e.where().path, "test.yaml");
  EXPECT_GT(e.where().line, 0);
  EXPECT_THAT(e.reason(), HasSubstr("malformed YAML"));
  EXPECT_THROW(dcol::io::load_problem_file("/nonexistent/p.yaml"), ProblemFileError);
}

// ---- Refinement, continuation, seed, sweep ---------------------------------------------------

TEST(ProblemFileRoute, RefinementOptionsAndDefaults) {
  const ProblemFile f = parse(
      "model: brachistochrone\n"
      "refinement:\n"
      "  tolerance: 1e-5\n"
      "  criterion: defect\n"
      "  violation_tolerance: off\n"
      "  optimality_tolerance: 1e-3\n"
      "  max_rounds: 4\n"
      "  max_intervals: 800\n"
      "  max_insert: 3\n"
      "  safety: 0.5\n"
      "  trapezoidal_first: true\n");
  ASSERT_TRUE(f.refinement);
  const dcol::refine::RefinementOptions& r = *f.refinement;
  EXPECT_EQ(r.tolerance, 1e-5);
  EXPECT_EQ(r.criterion, dcol::refine::Criterion::kDefect);
  EXPECT_TRUE(std::isinf(r.violation_tolerance));
  EXPECT_EQ(r.optimality_tolerance, 1e-3);
  EXPECT_EQ(r.max_rounds, 4);
  EXPECT_EQ(r.max_intervals, 800);
  EXPECT_EQ(r.max_insert, 3);
  EXPECT_EQ(r.safety, 0.5);
  EXPECT_TRUE(r.trapezoidal_first);
  ASSERT_EQ(f.stages.size(), 1u);
  EXPECT_TRUE(f.stages[0].refinement);
  EXPECT_EQ(f.stages[0].name, "test");
  // true: the defaults; false or no key: none; .inf for no optimality limit.
  const dcol::refine::RefinementOptions defaults;
  const ProblemFile t = parse("model: brachistochrone\nrefinement: true\n");
  ASSERT_TRUE(t.refinement);
  EXPECT_EQ(t.refinement->tolerance, defaults.tolerance);
  EXPECT_EQ(t.refinement->max_rounds, defaults.max_rounds);
  EXPECT_TRUE(std::isinf(t.refinement->optimality_tolerance));
  EXPECT_FALSE(parse("model: brachistochrone\nrefinement: false\n").refinement);
  EXPECT_FALSE(parse("model: brachistochrone\n").refinement);
  EXPECT_TRUE(std::isinf(parse("model: brachistochrone\nrefinement: {optimality_tolerance: .inf}\n")
                             .refinement->optimality_tolerance));
}

TEST(ProblemFileRoute, RefinementErrorsArePositioned) {
  const std::string m = "model: brachistochrone\n";
  EXPECT_EQ(first_line(error_of(m + "refinement: {tolerence: 1e-6}\n")),
            "test.yaml:2:14: unknown key 'tolerence' in 'refinement' (did you mean "
            "'tolerance'?); expected one of: tolerance, criterion, violation_tolerance, "
            "optimality_tolerance, max_rounds, max_intervals, max_insert, safety, "
            "trapezoidal_first");
  EXPECT_EQ(first_line(error_of(m + "refinement: {tolerance: -1}\n")),
            "test.yaml:2:25: 'tolerance' of 'refinement' must be a finite number > 0");
  EXPECT_EQ(first_line(error_of(m + "refinement: {tolerance: off}\n")),
            "test.yaml:2:25: 'tolerance' of 'refinement' must be a finite number > 0");
  EXPECT_THAT(first_line(error_of(m + "refinement: {criterion: relativ}\n")),
              HasSubstr("test.yaml:2:25: 'criterion' of 'refinement' must be relative or defect, "
                        "got 'relativ' (did you mean 'relative'?)"));
  EXPECT_THAT(first_line(error_of(m + "refinement: {max_rounds: two}\n")),
              HasSubstr("test.yaml:2:26: expected an integer between 1 and 1000 for "
                        "'max_rounds' of 'refinement', got 'two'"));
  EXPECT_THAT(first_line(error_of(m + "refinement: {max_rounds: 0}\n")),
              HasSubstr("'max_rounds' of 'refinement' must lie between 1 and 1000, got 0"));
  EXPECT_THAT(first_line(error_of(m + "refinement: {safety: 2}\n")),
              HasSubstr("test.yaml:2:22: 'safety' of 'refinement' must lie in (0, 1]"));
  EXPECT_THAT(first_line(error_of(m + "refinement: {trapezoidal_first: yes please}\n")),
              HasSubstr("expected true or false for 'trapezoidal_first' of 'refinement'"));
  EXPECT_THAT(first_line(error_of(m + "refinement: maybe\n")),
              HasSubstr("test.yaml:2:13: expected true or false for 'refinement' (true, false or "
                        "a map of options), got 'maybe'"));
  EXPECT_THAT(first_line(error_of(m + "refinement: [1, 2]\n")),
              HasSubstr("test.yaml:2:13: expected a map for 'refinement', got a list"));
}

// Bryson-Denham as expressions with its bound l a constant, stepped by two stages.
const std::string kBrysonDenham = R"(name: bd
constants: {l: 1/9, twice: 2*l}
phases:
  - name: motion
    states: [x, v]
    controls: [u]
    dynamics: {x: v, v: u}
    objective: {lagrange: 0.5*u^2}
    time: {initial: 0, final: 1}
    bounds:
      states: {x: [-inf, l], v: [-twice*20, inf]}
      initial: {x: 0, v: 1}
      final: {x: 0, v: -1}
grid: {intervals: 30}
solver: {tolerance: 1e-9, ipopt: {mu_strategy: adaptive}}
refinement: {tolerance: 1e-6}
)";

TEST(ProblemFileRoute, StagesInheritTheTopLevelKeysAndReplaceTheirOwn) {
  const ProblemFile f = parse(kBrysonDenham + R"(continuation:
  - name: loose
    constants: {l: 0.2}
    grid: {scheme: trapezoidal}
    solver: {max_iterations: 50, ipopt: {print_level: 0}}
    refinement: false
  - refinement: {max_rounds: 2}
    warm_start_multipliers: false
)");
  EXPECT_TRUE(f.continuation);
  ASSERT_EQ(f.stages.size(), 2u);
  const dcol::io::StageFile& loose = f.stages[0];
  const dcol::io::StageFile& last = f.stages[1];
  EXPECT_EQ(loose.name, "loose");
  EXPECT_EQ(last.name, "stage_2");
  // Constants: the stage's value, and the constants after it follow it.
  EXPECT_DOUBLE_EQ(loose.problem.phase(0).state_upper()[0], 0.2);
  EXPECT_DOUBLE_EQ(loose.problem.phase(0).state_lower()[1], -8.0);
  EXPECT_DOUBLE_EQ(last.problem.phase(0).state_upper()[0], 1.0 / 9.0);
  // Grid and solver: key by key over the top-level ones.
  EXPECT_EQ(loose.solve.grids[0].scheme, dcol::transcription::Scheme::kTrapezoidal);
  EXPECT_EQ(loose.solve.grids[0].mesh.intervals(), 30);
  EXPECT_EQ(last.solve.grids[0].scheme, dcol::transcription::Scheme::kHermiteSimpsonSeparated);
  EXPECT_EQ(loose.solve.solver.tolerance, 1e-9);
  EXPECT_EQ(loose.solve.solver.max_iterations, 50);
  EXPECT_EQ(loose.solve.solver.ipopt.size(), 2u);
  EXPECT_EQ(last.solve.solver.max_iterations, 3000);
  EXPECT_EQ(last.solve.solver.ipopt.size(), 1u);
  // Refinement: off in the first stage, the top-level options with max_rounds 2 in the second.
  EXPECT_FALSE(loose.refinement);
  ASSERT_TRUE(last.refinement);
  EXPECT_EQ(last.refinement->tolerance, 1e-6);
  EXPECT_EQ(last.refinement->max_rounds, 2);
  EXPECT_TRUE(loose.warm_start_multipliers);
  EXPECT_FALSE(last.warm_start_multipliers);
  // The file's problem is the last stage's.
  EXPECT_DOUBLE_EQ(f.problem.phase(0).state_upper()[0], 1.0 / 9.0);
  EXPECT_EQ(f.refinement->max_rounds, 2);
}

TEST(ProblemFileRoute, StagesChangeBuiltinModels) {
  // The same model: parameters by name over the top-level ones.
  const ProblemFile same = parse(
      "model: {builtin: brachistochrone, parameters: {xf: 2, g: 3}}\n"
      "continuation:\n"
      "  - {model: {parameters: {xf: 1}}}\n"
      "  - {model: {builtin: brachistochrone, parameters: {g: 1}}}\n"
      "  - {}\n");
  ASSERT_EQ(same.stages.size(), 3u);
  EXPECT_EQ(same.stages[0].arguments.number("xf"), 1.0);
  EXPECT_EQ(same.stages[0].arguments.number("g"), 3.0);
  EXPECT_EQ(same.stages[1].arguments.number("xf"), 2.0);
  EXPECT_EQ(same.stages[1].arguments.number("g"), 1.0);
  EXPECT_EQ(same.stages[2].arguments.number("xf"), 2.0);
  EXPECT_EQ(same.stages[2].problem.phase(0).final_state_lower()[0], 2.0);
  // Another model: its own defaults; an expression file may have built-in stages too.
  const ProblemFile other = parse(kBrysonDenham +
                                  "continuation:\n"
                                  "  - {name: di, model: double_integrator_min_energy}\n"
                                  "  - {name: bd}\n");
  EXPECT_EQ(other.stages[0].builtin, "double_integrator_min_energy");
  EXPECT_EQ(other.stages[1].builtin, "");
  EXPECT_EQ(other.builtin, "");
  const ProblemFile next = parse(
      "model: {builtin: brachistochrone, parameters: {xf: 2}}\n"
      "continuation:\n"
      "  - {model: {builtin: bryson_denham, parameters: {l: 0.2}}}\n"
      "  - {}\n");
  EXPECT_EQ(next.stages[0].builtin, "bryson_denham");
  EXPECT_EQ(next.stages[1].builtin, "brachistochrone");
  EXPECT_EQ(next.builtin, "brachistochrone");
}

TEST(ProblemFileRoute, StageErrorsArePositioned) {
  const std::string m = "model: bryson_denham\ncontinuation:\n";
  EXPECT_EQ(first_line(error_of(m + "  - {name: a, refinment: true}\n")),
            "test.yaml:3:15: unknown key 'refinment' in stage 1 of 'continuation' (did you mean "
            "'refinement'?); expected one of: name, model, constants, grid, solver, refinement, "
            "warm_start_multipliers");
  EXPECT_EQ(first_line(error_of(m + "  - {name: a}\n  - {guess: {from: x}}\n")),
            "test.yaml:4:6: 'guess' cannot be set in stage 2 of 'continuation' (it belongs to "
            "the whole route: give it at the top level); a stage may set: name, model, "
            "constants, grid, solver, refinement, warm_start_multipliers");
  EXPECT_THAT(first_line(error_of(m + "  - {name: a}\n  - {name: a}\n")),
              HasSubstr("test.yaml:4:12: duplicate stage name 'a' (stage 1 has it too)"));
  EXPECT_THAT(first_line(error_of(m + "  - {name: a b}\n")),
              HasSubstr("the name of stage 1 of 'continuation' must be letters, digits"));
  EXPECT_THAT(first_line(error_of(m + "  - 3\n")),
              HasSubstr("test.yaml:3:5: expected a map for stage 1 of 'continuation', got '3'"));
  EXPECT_THAT(first_line(error_of("model: bryson_denham\ncontinuation: []\n")),
              HasSubstr("test.yaml:2:15: 'continuation' needs at least one stage"));
  EXPECT_THAT(first_line(error_of("model: bryson_denham\ncontinuation: {a: 1}\n")),
              HasSubstr("expected a list for 'continuation' (a list of stages), got a map"));
  EXPECT_THAT(first_line(error_of(m + "  - {warm_start_multipliers: sometimes}\n")),
              HasSubstr("test.yaml:3:30: expected true or false for 'warm_start_multipliers' of "
                        "stage 'stage_1'"));
  EXPECT_THAT(first_line(error_of(m + "  - {model: {parameters: {ll: 1}}}\n")),
              HasSubstr("test.yaml:3:27: unknown parameter 'll' of model 'bryson_denham' (did you "
                        "mean 'l'?)"));
  EXPECT_THAT(first_line(error_of(m + "  - {model: {builtin: brachistochrome}}\n")),
              HasSubstr("test.yaml:3:23: unknown built-in model 'brachistochrome' (did you mean "
                        "'brachistochrone'?)"));
  EXPECT_THAT(first_line(error_of(m + "  - {constants: {l: 1}}\n")),
              HasSubstr("test.yaml:3:6: 'constants' of stage 'stage_1' need a model of "
                        "expressions; stage 'stage_1' uses the built-in model 'bryson_denham'"));
  EXPECT_THAT(first_line(error_of(m + "  - {grid: {intervals: 0}}\n")),
              HasSubstr("test.yaml:3:24: 'intervals' of 'grid' of stage 'stage_1' must lie "
                        "between 1 and 100000, got 0"));
  EXPECT_THAT(first_line(error_of(m + "  - {solver: {tolerance: 0}}\n")),
              HasSubstr("test.yaml:3:26: 'tolerance' of 'solver' of stage 'stage_1' must be a "
                        "finite number > 0"));
  EXPECT_THAT(first_line(error_of(kBrysonDenham + "continuation:\n  - {constants: {ll: 1}}\n")),
              HasSubstr("'ll' in 'constants' of stage 'stage_1' is not a top-level constant (did "
                        "you mean 'l'?)"));
  EXPECT_THAT(first_line(error_of(kBrysonDenham + "continuation:\n  - {model: {parameters: "
                                                  "{l: 1}}}\n")),
              HasSubstr("missing required key 'builtin' in 'model' of stage 'stage_1' (there is "
                        "no top-level built-in model"));
  EXPECT_THAT(first_line(error_of("continuation:\n  - {name: a}\n")),
              HasSubstr("test.yaml:2:5: missing required key: stage 'a' has no 'model', and the "
                        "file has neither 'model' nor 'phases'"));
  // Every stage may name its model, so the top level needs none.
  EXPECT_EQ(parse("continuation:\n  - {model: bryson_denham}\n").builtin, "bryson_denham");
}

TEST(ProblemFileRoute, SeedNeedsAModelWithASeeder) {
  const ProblemFile f = parse("model: planar_obstacles_example\nseed: {from: model}\n");
  EXPECT_TRUE(f.seed);
  EXPECT_EQ(f.key_locations.at("seed").str(), "test.yaml:2:7");
  EXPECT_FALSE(parse("model: planar_obstacles_example\nseed: false\n").seed);
  EXPECT_THAT(first_line(error_of("model: bryson_denham\nseed: true\n")),
              HasSubstr("test.yaml:2:7: 'seed' needs a built-in model with a seeder; model "
                        "'bryson_denham' has none (the models with seeders: "));
  EXPECT_THAT(first_line(error_of(kDoubleIntegrator + "seed: true\n")),
              HasSubstr("'seed' needs a built-in model with a seeder; the first stage is a model "
                        "of expressions"));
  EXPECT_THAT(first_line(error_of("model: planar_obstacles_example\nseed: {from: file}\n")),
              HasSubstr("test.yaml:2:14: unknown seed source 'file'; a seed comes from 'model'"));
  EXPECT_THAT(first_line(error_of("model: planar_obstacles_example\nseed: {form: model}\n")),
              HasSubstr("unknown key 'form' in 'seed' (did you mean 'from'?)"));
  EXPECT_THAT(first_line(error_of("model: planar_obstacles_example\nseed: yes\n")),
              HasSubstr("test.yaml:2:7: expected true or false for 'seed' (true, false or {from: "
                        "model}), got 'yes'"));
  EXPECT_THAT(first_line(error_of("model: planar_obstacles_example\nseed: true\nguess: {from: "
                                  "x}\n")),
              HasSubstr("test.yaml:2:1: give either 'seed' (the model's seeder) or 'guess', not "
                        "both"));
  // The seed concerns the first stage.
  const ProblemFile staged = parse(
      "model: bryson_denham\nseed: true\ncontinuation:\n"
      "  - {model: planar_obstacles_example}\n  - {}\n");
  EXPECT_TRUE(staged.seed);
  EXPECT_EQ(staged.stages[0].builtin, "planar_obstacles_example");
}

TEST(ProblemFileRoute, SweepsBuildTheMemberAsked) {
  const std::string text =
      "model: brachistochrone\n"
      "sweep: {argument: xf, values: [0.5, 1, pi/2]}\n";
  const ProblemFile f = parse(text);
  ASSERT_TRUE(f.sweep);
  EXPECT_EQ(f.sweep->argument, "xf");
  EXPECT_EQ(f.sweep->values, (std::vector<double>{0.5, 1.0, dcol::models::kPi / 2}));
  EXPECT_EQ(f.sweep->warm_start, dcol::io::SweepWarmStart::kNeighbour);
  EXPECT_EQ(f.sweep->stages, (std::vector<std::string>{"test"}));
  EXPECT_EQ(f.sweep_member, 0);
  EXPECT_EQ(f.problem.phase(0).final_state_lower()[0], 0.5);
  dcol::io::ParseOptions third;
  third.sweep_member = 2;
  const ProblemFile g = dcol::io::parse_problem_file(text, "test.yaml", third);
  EXPECT_DOUBLE_EQ(g.problem.phase(0).final_state_lower()[0], dcol::models::kPi / 2);
  third.sweep_member = 3;
  EXPECT_THROW(dcol::io::parse_problem_file(text, "test.yaml", third), dcol::InputError);
  EXPECT_EQ(parse("model: brachistochrone\nsweep: {argument: g, values: [1], warm_start: "
                  "none}\n")
                .sweep->warm_start,
            dcol::io::SweepWarmStart::kNone);
  EXPECT_EQ(parse("model: brachistochrone\nsweep: {argument: g, values: [1], warm_start: "
                  "secant}\n")
                .sweep->warm_start,
            dcol::io::SweepWarmStart::kSecant);
  // A constant of a model of expressions, in every stage; the sweep overrides a stage's value.
  dcol::io::ParseOptions second;
  second.sweep_member = 1;
  const ProblemFile c = dcol::io::parse_problem_file(
      kBrysonDenham +
          "continuation:\n  - {name: a, constants: {l: 0.3}}\n  - {name: b}\n"
          "sweep: {argument: l, values: [0.1, 0.125]}\n",
      "test.yaml", second);
  EXPECT_EQ(c.sweep->stages, (std::vector<std::string>{"a", "b"}));
  EXPECT_DOUBLE_EQ(c.stages[0].problem.phase(0).state_upper()[0], 0.125);
  EXPECT_DOUBLE_EQ(c.stages[1].problem.phase(0).state_upper()[0], 0.125);
  // A model argument in the stages whose model has it.
  const ProblemFile s = parse(
      "model: {builtin: brachistochrone}\n"
      "continuation:\n  - {name: other, model: double_integrator_min_time}\n  - {name: mine}\n"
      "sweep: {argument: xf, values: [3]}\n");
  EXPECT_EQ(s.sweep->stages, (std::vector<std::string>{"mine"}));
  EXPECT_EQ(s.problem.phase(0).final_state_lower()[0], 3.0);
  EXPECT_EQ(s.sweep->from_stage, 0);
  // Warm members may start at a later stage.
  const ProblemFile later = parse(
      "model: {builtin: brachistochrone}\n"
      "continuation:\n  - {name: other, model: double_integrator_min_time}\n  - {name: "
      "my-own.stage}\n"
      "sweep: {argument: xf, values: [3, 4], from_stage: my-own.stage}\n");
  EXPECT_EQ(later.sweep->from_stage, 1);
  // Ipopt options for warm members only.
  const ProblemFile tuned = parse(
      "model: brachistochrone\n"
      "sweep: {argument: xf, values: [1, 2], neighbour_ipopt: {mu_init: 1e-7, max_soc: 0, "
      "mu_strategy: adaptive}}\n");
  ASSERT_EQ(tuned.sweep->neighbour_ipopt.size(), 3u);
  EXPECT_EQ(std::get<double>(tuned.sweep->neighbour_ipopt.at("mu_init")), 1e-7);
  EXPECT_EQ(std::get<int>(tuned.sweep->neighbour_ipopt.at("max_soc")), 0);
  EXPECT_EQ(std::get<std::string>(tuned.sweep->neighbour_ipopt.at("mu_strategy")), "adaptive");
  EXPECT_TRUE(tuned.solve.solver.ipopt.empty());
  EXPECT_THAT(first_line(error_of("model: brachistochrone\nsweep: {argument: xf, values: [1], "
                                  "warm_start: none, neighbour_ipopt: {mu_init: 1e-7}}\n")),
              HasSubstr("test.yaml:2:71: 'neighbour_ipopt' of 'sweep' needs warm starts"));
  EXPECT_THAT(first_line(error_of("model: brachistochrone\nsweep: {argument: xf, values: [1], "
                                  "neighbour_ipopt: {mu_init: [1]}}\n")),
              HasSubstr("expected a number or a text for Ipopt option 'mu_init', got a list"));
}

TEST(ProblemFileRoute, FromStageErrorsArePositioned) {
  const std::string route =
      "model: {builtin: brachistochrone}\n"
      "continuation:\n  - {name: mine}\n  - {name: other, model: double_integrator_min_time}\n";
  EXPECT_EQ(first_line(error_of(route + "sweep: {argument: xf, values: [3], from_stage: mien}\n")),
            "test.yaml:5:48: 'from_stage' of 'sweep' names no stage: 'mien' (did you mean "
            "'mine'?); the stages are: mine, other");
  EXPECT_EQ(first_line(error_of(route + "sweep: {argument: xf, values: [3], from_stage: other}\n")),
            "test.yaml:5:48: the sweep argument 'xf' is taken only by stages before "
            "'from_stage' 'other' (mine): the warm members would all solve the same problem");
  EXPECT_THAT(first_line(error_of(route + "sweep: {argument: xf, values: [3], warm_start: none, "
                                          "from_stage: mine}\n")),
              HasSubstr("'from_stage' of 'sweep' needs warm starts ('warm_start' neighbour or "
                        "secant): cold members run every stage"));
}

TEST(ProblemFileRoute, SweepErrorsArePositioned) {
  const std::string m = "model: brachistochrone\n";
  EXPECT_EQ(first_line(error_of(m + "sweep: {argument: xff, values: [1]}\n")),
            "test.yaml:2:19: the sweep argument 'xff' is not a numeric argument of model "
            "'brachistochrone' (did you mean 'xf'?); the candidates are: g, xf");
  EXPECT_THAT(first_line(error_of(kBrysonDenham + "sweep: {argument: m, values: [1]}\n")),
              HasSubstr("test.yaml:17:19: the sweep argument 'm' is not a constant of the file "
                        "(did you mean 'l'?); the candidates are: l, twice"));
  EXPECT_THAT(first_line(error_of(m + "sweep: {argument: xf, values: [1, a]}\n")),
              HasSubstr("test.yaml:2:35: expected a number or an expression of constants for "
                        "value 2 of 'sweep': unknown name 'a'"));
  EXPECT_THAT(first_line(error_of(m + "sweep: {argument: xf, values: [1, [2]]}\n")),
              HasSubstr("test.yaml:2:35: expected a number for value 2 of 'sweep', got a list"));
  EXPECT_THAT(first_line(error_of(m + "sweep: {argument: xf, values: []}\n")),
              HasSubstr("test.yaml:2:31: 'values' of 'sweep' needs at least one value"));
  EXPECT_THAT(first_line(error_of(m + "sweep: {argument: xf, values: 1}\n")),
              HasSubstr("expected a list for 'values' of 'sweep', got '1'"));
  EXPECT_THAT(first_line(error_of(m + "sweep: {argument: xf}\n")),
              HasSubstr("test.yaml:2:8: missing required key 'values' in 'sweep'"));
  EXPECT_THAT(
      first_line(error_of(m + "sweep: {argument: xf, values: [1], warm_start: "
                              "neighbor}\n")),
      HasSubstr("'warm_start' of 'sweep' must be neighbour, secant or none, got 'neighbor' (did "
                "you mean 'neighbour'?)"));
  EXPECT_THAT(first_line(error_of(m + "sweep: {argumnt: xf, values: [1]}\n")),
              HasSubstr("unknown key 'argumnt' in 'sweep' (did you mean 'argument'?)"));
  // A value that a member's model rejects names the member, at the value.
  EXPECT_THAT(first_line(error_of(m + "sweep: {argument: xf, values: [1, -1]}\n")),
              HasSubstr("test.yaml:2:35: sweep member 2 (xf = -1): built-in model "
                        "'brachistochrone': brachistochrone needs xf > 0"));
  EXPECT_THAT(first_line(error_of("model: shuttle_min_energy\nsweep: {argument: parameters, "
                                  "values: [1]}\n")),
              HasSubstr("test.yaml:2:19: the sweep argument 'parameters' is a path argument of "
                        "model 'shuttle_min_energy'; a sweep varies a number"));
}

TEST(ProblemFileRoute, TheShuttleFilesParse) {
  const std::string dir = kData + "/problems/shuttle/";
  const ProblemFile energy = dcol::io::load_problem_file(dir + "min_energy.yaml");
  EXPECT_EQ(energy.builtin, "shuttle_min_energy");
  EXPECT_EQ(energy.stages[0].arguments.number("q3_initial"), 1.9);
  EXPECT_EQ(energy.stages[0].arguments.number("final_time"), 100.0);
  EXPECT_EQ(energy.stages[0].arguments.number("wall"), 1.0);
  EXPECT_EQ(energy.solve.grids[0].mesh.intervals(), 23);
  EXPECT_EQ(energy.solve.grids[0].scheme, dcol::transcription::Scheme::kHermiteSimpsonSeparated);
  EXPECT_TRUE(energy.problem.phase(0).final_time().fixed());

  const ProblemFile table = dcol::io::load_problem_file(dir + "table1.yaml");
  ASSERT_TRUE(table.sweep);
  EXPECT_EQ(table.sweep->argument, "q3_initial");
  EXPECT_EQ(table.sweep->values, (std::vector<double>{2.205, 2.204, 2.202, 2.150, 2.100, 2.050,
                                                      2.000, 1.950, 1.930, 1.925, 1.900}));
  EXPECT_EQ(table.sweep->warm_start, dcol::io::SweepWarmStart::kSecant);
  // The first member by continuation, free space then the wall; the later ones at the wall stage.
  ASSERT_EQ(table.stages.size(), 2u);
  EXPECT_EQ(table.sweep->from_stage, 1);
  EXPECT_EQ(table.sweep->stages, (std::vector<std::string>{"free-space", "wall"}));
  EXPECT_EQ(table.stages[0].arguments.number("q3_initial"), 2.205);
  EXPECT_EQ(table.stages[0].arguments.number("wall"), 0.0);
  EXPECT_EQ(table.stages[1].arguments.number("q3_initial"), 2.205);
  EXPECT_EQ(table.stages[1].arguments.number("wall"), 1.0);
  // The cold route's starts: restoration from the linear guess, a larger barrier at the wall.
  EXPECT_EQ(std::get<std::string>(table.stages[0].solve.solver.ipopt.at("start_with_resto")),
            "yes");
  EXPECT_EQ(std::get<double>(table.stages[1].solve.solver.ipopt.at("mu_init")), 1e-3);
  const ProblemFile direct = dcol::io::load_problem_file(dir + "table1_direct.yaml");
  ASSERT_TRUE(direct.sweep);
  EXPECT_EQ(direct.sweep->values, table.sweep->values);
  EXPECT_EQ(direct.sweep->from_stage, 0);
  ASSERT_EQ(direct.stages.size(), 1u);
  EXPECT_EQ(direct.stages[0].arguments.number("wall"), 1.0);

  // The paper's route: energy with the wall at 100 s, then time.
  const ProblemFile paper = dcol::io::load_problem_file(dir + "min_time_paper_route.yaml");
  ASSERT_EQ(paper.stages.size(), 2u);
  EXPECT_EQ(paper.stages[0].name, "energy");
  EXPECT_EQ(paper.stages[0].builtin, "shuttle_min_energy");
  EXPECT_EQ(paper.stages[0].arguments.number("final_time"), 100.0);
  EXPECT_FALSE(paper.stages[0].refinement);
  EXPECT_EQ(paper.stages[1].name, "time");
  EXPECT_EQ(paper.stages[1].builtin, "shuttle_min_time");
  EXPECT_FALSE(paper.stages[1].warm_start_multipliers);
  ASSERT_TRUE(paper.stages[1].refinement);
  for (const auto& stage : paper.stages) {
    EXPECT_EQ(stage.arguments.number("q3_initial"), 1.9);
    EXPECT_EQ(stage.arguments.number("wall"), 1.0);
    EXPECT_EQ(stage.solve.grids[0].mesh.intervals(), 23);
  }
  // The main job's route: free space first, then the wall.
  const ProblemFile time = dcol::io::load_problem_file(dir + "min_time.yaml");
  ASSERT_EQ(time.stages.size(), 3u);
  EXPECT_EQ(time.stages[0].builtin, "shuttle_min_energy");
  EXPECT_EQ(time.stages[0].arguments.number("wall"), 0.0);
  EXPECT_EQ(time.stages[1].builtin, "shuttle_min_time");
  EXPECT_EQ(time.stages[1].arguments.number("wall"), 0.0);
  EXPECT_FALSE(time.stages[1].warm_start_multipliers);
  EXPECT_EQ(time.stages[2].builtin, "shuttle_min_time");
  EXPECT_EQ(time.stages[2].arguments.number("wall"), 1.0);
  EXPECT_FALSE(time.stages[2].warm_start_multipliers);
  ASSERT_TRUE(time.stages[2].refinement);
  EXPECT_EQ(time.stages[2].refinement->tolerance, 1e-3);
  EXPECT_EQ(time.stages[2].refinement->max_rounds, 3);
  // The refined rounds' mapped starts are kept 1e-4 inside their bounds.
  for (const char* push :
       {"warm_start_bound_push", "warm_start_slack_bound_push", "warm_start_mult_bound_push"}) {
    EXPECT_EQ(std::get<double>(time.stages[2].solve.solver.ipopt.at(push)), 1e-4) << push;
    EXPECT_EQ(time.stages[0].solve.solver.ipopt.count(push), 0u) << push;
  }
  for (const auto& stage : time.stages) {
    EXPECT_EQ(stage.arguments.number("q3_initial"), 1.9);
    EXPECT_EQ(stage.solve.grids[0].mesh.intervals(), 23);
  }
  EXPECT_FALSE(time.problem.phase(0).final_time().fixed());

  const ProblemFile seeded = dcol::io::load_problem_file(dir + "min_time_seeded.yaml");
  EXPECT_TRUE(seeded.seed);
  EXPECT_EQ(seeded.builtin, "shuttle_min_time");
  EXPECT_EQ(seeded.stages[0].arguments.number("wall"), 1.0);
  EXPECT_TRUE(seeded.refinement);
}

// ---- Non-finite values ----------------------------------------------------------------------

TEST(ProblemFile, NonFiniteValuesNameTheExpressionAndTheDefinition) {
  std::string text = kDoubleIntegrator;
  text.replace(text.find("    dynamics: {x: v, v: u}"), 26,
               "    definitions:\n      - r: log(x - 2)\n    dynamics: {x: v, v: u + r}");
  ProblemFile f = parse(text);
  const auto s = dcol::solve(f.problem, f.solve);
  ASSERT_EQ(s.status, dcol::nlp::SolveStatus::kEvaluationError);
  EXPECT_THAT(s.message, HasSubstr("function 'phase 'motion' dynamics'"));
  const auto why = dcol::io::explain_non_finite(f.expressions, s.message);
  ASSERT_TRUE(why.has_value());
  EXPECT_THAT(*why, HasSubstr("test.yaml:8:25: phase 'motion' dynamics of 'v' is not finite"));
  EXPECT_THAT(*why, HasSubstr("at (x = 0, v = 0, u = 0, t = 0)"));
  EXPECT_THAT(*why, HasSubstr("definition 'r' is nan: log(-2) at column 1 of definition 'r' "
                              "(definition at test.yaml:7:12)"));
  // Without the transcription's message, the watch's last event at a finite point.
  const auto watched = dcol::io::explain_non_finite(f.expressions);
  ASSERT_TRUE(watched.has_value());
  EXPECT_THAT(*watched, HasSubstr("definition 'r' is nan: log("));
}

// ---- Hash, result file and trajectory table -------------------------------------------------

TEST(ProblemFile, IpoptValuesFromText) {
  using V = dcol::nlp::IpoptValue;
  EXPECT_EQ(dcol::io::ipopt_value("3"), V(3));
  EXPECT_EQ(dcol::io::ipopt_value("-7"), V(-7));
  EXPECT_EQ(dcol::io::ipopt_value("2147483647"), V(2147483647));
  EXPECT_EQ(dcol::io::ipopt_value("2147483648"), V(2147483648.0));
  EXPECT_EQ(dcol::io::ipopt_value("1e-3"), V(1e-3));
  EXPECT_EQ(dcol::io::ipopt_value("0.5"), V(0.5));
  EXPECT_EQ(dcol::io::ipopt_value("yes"), V(std::string("yes")));
  EXPECT_EQ(dcol::io::ipopt_value("inf"), V(std::string("inf")));
  EXPECT_EQ(dcol::io::ipopt_value("3x"), V(std::string("3x")));
  EXPECT_EQ(dcol::io::ipopt_value(""), V(std::string()));
}

TEST(ProblemFile, HashIsFnv1a64) {
  EXPECT_EQ(dcol::io::fnv1a64_hex(""), "cbf29ce484222325");
  EXPECT_EQ(dcol::io::fnv1a64_hex("a"), "af63dc4c8601ec8c");
  EXPECT_EQ(dcol::io::fnv1a64_hex("foobar"), "85944171f73967e8");
  EXPECT_EQ(parse("model: bryson_denham\n").hash, dcol::io::fnv1a64_hex("model: bryson_denham\n"));
}

// Numbers are written as printf's %.17g writes them.
TEST(JsonWriter, NumbersAreWrittenAsPrintfWritesThem) {
  const double values[] = {0.1, 1e21, 1e-5, 5e-324, -0.0, 123456789012.5, 2.0 / 3.0, -1e300, 42};
  std::ostringstream out;
  dcol::io::JsonWriter w(out);
  w.begin_array();
  for (double v : values) w.value(v);
  w.end_array();
  std::string text;
  for (char c : out.str()) {
    if (c != ' ' && c != '\n' && c != '[' && c != ']') text += c;
  }
  std::string expected;
  for (double v : values) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    expected += std::string(expected.empty() ? "" : ",") + buf;
  }
  EXPECT_EQ(text, expected);
}

TEST(ResultFile, SectionsJoinTheSolutionAndReadBack) {
  const auto s = dcol::solve(dcol::models::two_phase_min_time(), {});
  ASSERT_TRUE(s.succeeded());
  dcol::io::ResultFile r(s);
  r.add_section("input", [](dcol::io::JsonWriter& w) {
    w.begin_object();
    w.field("file", "/x/p.yaml");
    w.field("name", "two");
    w.field("hash", "0123");
    w.end_object();
  });
  r.add_section("extra", [](dcol::io::JsonWriter& w) { w.value(42); });
  EXPECT_THROW(r.add_section("objective", [](dcol::io::JsonWriter& w) { w.value(1); }),
               dcol::Error);
  EXPECT_THROW(r.add_section("extra", [](dcol::io::JsonWriter& w) { w.value(1); }), dcol::Error);
  const std::string dir = temp_dir("result");
  const std::string path = dir + "/result.json";
  r.write_file(path);
  const std::string text = read_text(path);
  EXPECT_THAT(text, HasSubstr("\"extra\": 42\n}"));
  const auto back = dcol::solution::read_json(path);
  EXPECT_EQ(back.objective, s.objective);
  ASSERT_EQ(back.phases.size(), 2u);
  EXPECT_EQ(back.phases[1].tf, s.phases[1].tf);
  const auto summary = dcol::io::read_result_summary(path);
  EXPECT_EQ(summary.status, "solved");
  EXPECT_EQ(summary.input_file, "/x/p.yaml");
  EXPECT_EQ(summary.name, "two");
  EXPECT_FALSE(fs::exists(path + ".partial"));
  // solution_keys() lists exactly the top-level keys write_json writes.
  std::ostringstream plain;
  dcol::solution::write_json(plain, s);
  std::vector<std::string> keys;
  std::istringstream lines(plain.str());
  for (std::string l; std::getline(lines, l);) {
    if (l.size() > 3 && l.compare(0, 3, "  \"") == 0)
      keys.push_back(l.substr(3, l.find('"', 3) - 3));
  }
  EXPECT_EQ(keys, dcol::io::solution_keys());
}

TEST(TrajectoryTable, GroupsUnitePhasesAndSampleThePathConstraints) {
  const ProblemFile f = parse(R"(phases:
  - name: a
    states: [x]
    controls: [u]
    dynamics: {x: u}
    path: [{name: twice, expression: 2*x + t, upper: 10}]
    objective: {lagrange: u^2}
    time: {initial: 0, final: 1}
    bounds: {initial: {x: 0}}
  - name: b
    states: [x, y]
    controls: [u]
    dynamics: {x: u, y: x}
    objective: {lagrange: u^2}
    time: {initial: 1, final: 2}
    bounds: {final: {x: 1}}
linkages:
  - between: [a, b]
    continuity: false
    constraints: [{expression: x_0 - x_f, equals: 0}, {expression: y_0, equals: 0}]
grid: {intervals: 4}
)");
  const auto s = dcol::solve(f.problem, f.solve);
  ASSERT_TRUE(s.succeeded()) << s.message;
  dcol::io::TrajectoryTable table(s, 2);
  table.add_group(dcol::io::state_group(s));
  table.add_group(dcol::io::control_group(s));
  table.add_group(dcol::io::path_group(s, f.problem));
  EXPECT_EQ(table.columns(table.groups()[0]), (std::vector<std::string>{"x", "y"}));
  EXPECT_EQ(table.columns(table.groups()[2]), (std::vector<std::string>{"path.twice"}));
  auto clash = dcol::io::state_group(s);
  clash.name = "again";
  EXPECT_THROW(table.add_group(clash), dcol::Error);
  std::ostringstream csv;
  table.write_csv(csv);
  std::istringstream in(csv.str());
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "phase,t,x,y,u,path.twice");
  std::vector<std::string> rows;
  while (std::getline(in, line)) rows.push_back(line);
  ASSERT_EQ(rows.size(), 2u * (4 * 2 + 1));
  // Phase a has no y, phase b no path constraint: their cells are empty.
  EXPECT_THAT(rows[0], ::testing::StartsWith("a,0,0,,"));
  EXPECT_THAT(rows[9], ::testing::EndsWith(","));
  // path.twice = 2 x + t at the last row of phase a (t = 1).
  const std::string last = rows[8];
  const double x = std::stod(last.substr(4, last.find(',', 4) - 4));
  const double twice = std::stod(last.substr(last.rfind(',') + 1));
  EXPECT_NEAR(twice, 2 * x + 1, 1e-9);
}

// ---- The shipped problem files --------------------------------------------------------------

struct Shipped {
  const char* file;
  double optimum;    // analytic (or, for hypersensitive, the long-horizon limit)
  double tolerance;  // of the discrete optimum against it
};

class ShippedProblems : public ::testing::TestWithParam<Shipped> {};

// The built-in model and its expression twin reach the same discrete optimum (to 1e-7 relative,
// Hermite-Simpson), near the analytic one.
TEST_P(ShippedProblems, BuiltinAndExpressionsReachTheSameOptimum) {
  const Shipped c = GetParam();
  const ProblemFile builtin = dcol::io::load_problem_file(kData + "/problems/" + c.file);
  const ProblemFile expressions =
      dcol::io::load_problem_file(kData + "/problems/expressions/" + c.file);
  ASSERT_FALSE(builtin.builtin.empty());
  ASSERT_TRUE(expressions.builtin.empty());
  ASSERT_EQ(builtin.problem.num_phases(), expressions.problem.num_phases());
  for (std::size_t i = 0; i < builtin.solve.grids.size(); ++i) {
    EXPECT_EQ(builtin.solve.grids[i].scheme, expressions.solve.grids[i].scheme);
    EXPECT_EQ(builtin.solve.grids[i].mesh.nodes(), expressions.solve.grids[i].mesh.nodes());
  }
  const auto a = dcol::solve(builtin.problem, builtin.solve);
  const auto b = dcol::solve(expressions.problem, expressions.solve);
  ASSERT_TRUE(a.succeeded()) << a.message;
  ASSERT_TRUE(b.succeeded()) << b.message;
  EXPECT_NEAR(b.objective, a.objective, 1e-7 * std::abs(a.objective));
  EXPECT_NEAR(a.objective, c.optimum, c.tolerance);
  for (std::size_t i = 0; i < a.phases.size(); ++i) {
    EXPECT_NEAR(b.phases[i].tf, a.phases[i].tf, 1e-7 * std::abs(a.phases[i].tf));
    EXPECT_NEAR((b.phases[i].states - a.phases[i].states).lpNorm<Eigen::Infinity>(), 0.0, 1e-6);
  }
}

INSTANTIATE_TEST_SUITE_P(Files, ShippedProblems,
                         ::testing::Values(Shipped{"brachistochrone.yaml",
                                                   std::sqrt(dcol::models::kPi), 1e-8},
                                           Shipped{"double_integrator_min_time.yaml", 2.0, 1e-7},
                                           Shipped{"double_integrator_min_energy.yaml", 6.0, 1e-8},
                                           Shipped{"bryson_denham.yaml", 4.0, 1e-6},
                                           Shipped{"two_phase_min_time.yaml", 2.0, 1e-7},
                                           Shipped{"hypersensitive.yaml", 3.3620569049, 3e-4}),
                         [](const ::testing::TestParamInfo<Shipped>& info) {
                           std::string n = info.param.file;
                           return n.substr(0, n.find('.'));
                         });

TEST(ShippedProblems, CartPoleParsesAndSolves) {
  const ProblemFile f = dcol::io::load_problem_file(kData + "/problems/examples/cart_pole.yaml");
  EXPECT_EQ(f.problem.phase(0).state_names(),
            (std::vector<std::string>{"pos", "q", "vel", "omega"}));
  const auto s = dcol::solve(f.problem, f.solve);
  ASSERT_TRUE(s.succeeded()) << s.message;
  EXPECT_NEAR(s.phases[0].state(2.0)[1], dcol::models::kPi, 1e-8);
  EXPECT_NEAR(s.phases[0].state(2.0)[0], 1.0, 1e-8);
  EXPECT_GT(s.objective, 0.0);
}

}  // namespace
