// The dcol command-line tool: every command in-process through cli::run (exit codes, messages,
// the result folder's contents, overrides, progress and quiet output, plots with and without
// gnuplot, the derivative check passing and failing, simulation, a result seeding another solve),
// and the built binary itself for its exit codes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "cli.hpp"
#include "dcol/core/version.hpp"
#include "dcol/io/model_registry.hpp"
#include "dcol/io/problem_file.hpp"
#include "dcol/io/result_file.hpp"
#include "dcol/models/validation.hpp"
#include "dcol/solution/writers.hpp"
#include "table1_optima.hpp"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

const std::string kData = DCOL_DATA_DIR;
const std::string kBinary = DCOL_CLI_BINARY;

struct CliRun {
  int code = -1;
  std::string out;
  std::string err;
};

CliRun run(const std::vector<std::string>& args) {
  std::ostringstream out, err;
  CliRun r;
  r.code = dcol::cli::run(args, out, err);
  r.out = out.str();
  r.err = err.str();
  return r;
}

std::string temp_dir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("dcol_test_cli_" + name);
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

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

std::string problem(const std::string& name) {
  return kData + "/problems/" + name;
}

int count_lines(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

// Restores an environment variable when the test ends.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    const char* old = std::getenv(name);
    had_ = old != nullptr;
    if (had_) old_ = old;
    setenv(name, value, 1);
  }
  ~ScopedEnv() {
    if (had_) {
      setenv(name_.c_str(), old_.c_str(), 1);
    } else {
      unsetenv(name_.c_str());
    }
  }

 private:
  std::string name_, old_;
  bool had_ = false;
};

// ---- Usage ----------------------------------------------------------------------------------

TEST(Cli, HelpForEveryCommand) {
  const CliRun main = run({"--help"});
  EXPECT_EQ(main.code, 0);
  EXPECT_THAT(main.out, HasSubstr("solve FILE"));
  EXPECT_THAT(main.out, HasSubstr("simulate RESULT"));
  for (const std::string c : {"solve", "check", "seed", "plot", "simulate"}) {
    const CliRun r = run({c, "--help"});
    EXPECT_EQ(r.code, 0) << c;
    EXPECT_THAT(r.out, HasSubstr("usage: dcol " + c)) << c;
    EXPECT_THAT(r.out, HasSubstr("exit codes:")) << c;
  }
  EXPECT_EQ(run({"help", "check"}).out, run({"check", "--help"}).out);
  const CliRun v = run({"--version"});
  EXPECT_EQ(v.out, std::string("dcol ") + dcol::kVersion + "\n");
}

TEST(Cli, UsageErrorsExitWithTwo) {
  const CliRun none = run({});
  EXPECT_EQ(none.code, 2);
  EXPECT_THAT(none.err, HasSubstr("usage: dcol COMMAND"));
  const CliRun cmd = run({"solv", "x.yaml"});
  EXPECT_EQ(cmd.code, 2);
  EXPECT_THAT(cmd.err, HasSubstr("unknown command 'solv' (did you mean 'solve'?)"));
  const CliRun opt = run({"solve", problem("brachistochrone.yaml"), "--interval", "4"});
  EXPECT_EQ(opt.code, 2);
  EXPECT_THAT(opt.err, HasSubstr("dcol solve: unknown option '--interval' (did you mean "
                                 "'--intervals'?)"));
  EXPECT_THAT(opt.err, HasSubstr("See `dcol solve --help`."));
  EXPECT_EQ(run({"solve"}).code, 2);
  EXPECT_THAT(run({"solve", "a.yaml", "b.yaml"}).err, HasSubstr("unexpected argument 'b.yaml'"));
  EXPECT_THAT(run({"solve", "a.yaml", "--intervals", "0"}).err,
              HasSubstr("option --intervals needs an integer between 1 and 100000, got '0'"));
  EXPECT_THAT(run({"solve", "a.yaml", "--ipopt", "tol"}).err,
              HasSubstr("--ipopt needs NAME=VALUE"));
  EXPECT_THAT(run({"solve", "a.yaml", "-q", "-v"}).err, HasSubstr("exclude each other"));
  const CliRun missing = run({"solve", "/nonexistent/p.yaml"});
  EXPECT_EQ(missing.code, 2);
  EXPECT_THAT(missing.err, HasSubstr("/nonexistent/p.yaml: cannot open the problem file"));
}

// ---- solve ----------------------------------------------------------------------------------

TEST(CliSolve, WritesTheResultFolder) {
  const std::string dir = temp_dir("solve");
  const std::string file = problem("brachistochrone.yaml");
  const CliRun r = run({"solve", file, "-o", dir});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("brachistochrone: solved (solved), objective 1.7724538"));
  EXPECT_THAT(r.out, HasSubstr("results in " + dir + ": result.json trajectory.csv"));
  // Progress: a header and one line per iteration, on stderr.
  EXPECT_THAT(r.err, HasSubstr(" iter      objective    inf_pr    inf_du        mu\n    0 "));

  const auto s = dcol::solution::read_json(dir + "/result.json");
  EXPECT_NEAR(s.objective, std::sqrt(dcol::models::kPi), 1e-8);
  EXPECT_GE(count_lines(r.err), s.iterations + 2);
  const std::string json = read_text(dir + "/result.json");
  EXPECT_THAT(json, HasSubstr("\"version\": \"" + std::string(dcol::kVersion) + "\""));
  EXPECT_THAT(json, HasSubstr("\"hash_algorithm\": \"FNV-1a-64\""));
  EXPECT_THAT(json, HasSubstr("\"hash\": \"" + dcol::io::fnv1a64_hex(read_text(file)) + "\""));
  EXPECT_THAT(json, HasSubstr("\"model\": \"brachistochrone\""));
  EXPECT_THAT(json, HasSubstr("\"exit_code\": 0"));
  EXPECT_THAT(json, HasSubstr("\"final_times\": [\n    1.77245385"));
  EXPECT_THAT(json, HasSubstr("\"total_seconds\": "));
  EXPECT_THAT(json, Not(HasSubstr("\"diagnosis\"")));
  const auto summary = dcol::io::read_result_summary(dir + "/result.json");
  EXPECT_EQ(summary.input_file, fs::absolute(file).lexically_normal().string());
  EXPECT_EQ(summary.trajectory_file, "trajectory.csv");
  // States, controls, path constraints (none here), costates and the Hamiltonian.
  ASSERT_EQ(summary.trajectory_columns.size(), 5u);
  EXPECT_EQ(summary.trajectory_columns[0].second, (std::vector<std::string>{"x", "y", "v"}));
  EXPECT_EQ(summary.trajectory_columns[3].first, "costates");
  EXPECT_EQ(summary.trajectory_columns[4].second, (std::vector<std::string>{"hamiltonian"}));
  // The checks of every solve: simulation, margins between the nodes, local error estimates.
  EXPECT_THAT(json, HasSubstr("\"simulation\": {\n    \"done\": true,\n    \"integrated\": true"));
  EXPECT_THAT(json, HasSubstr("\"between_nodes\": {\n    \"checked\": true"));
  EXPECT_THAT(json, HasSubstr("\"name\": \"state 'v' bounds\""));
  EXPECT_THAT(json, HasSubstr("\"error_estimates\": [\n    {\n      \"phase\": \"slide\""));
  EXPECT_THAT(json, Not(HasSubstr("\"refinement\"")));
  EXPECT_THAT(json, Not(HasSubstr("\"continuation\"")));

  const std::string csv = read_text(dir + "/trajectory.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "phase,t,x,y,v,theta,lambda_x,lambda_y,lambda_v,hamiltonian");
  EXPECT_EQ(count_lines(csv), 1 + 40 * 10 + 1);
  // SVG plots by default, a panel per column.
  EXPECT_TRUE(fs::is_regular_file(dir + "/controls.svg"));
  EXPECT_FALSE(fs::exists(dir + "/path.svg"));  // the model has no path constraints
  EXPECT_TRUE(fs::is_regular_file(dir + "/costates.svg"));
  EXPECT_TRUE(fs::is_regular_file(dir + "/hamiltonian.svg"));
  EXPECT_FALSE(fs::exists(dir + "/plots.gp"));
  const std::string states = read_text(dir + "/states.svg");
  EXPECT_THAT(states, HasSubstr("<svg xmlns=\"http://www.w3.org/2000/svg\""));
  EXPECT_THAT(states, HasSubstr(">brachistochrone: states</text>"));
  for (const char* name : {">x<", ">y<", ">v<"}) EXPECT_THAT(states, HasSubstr(name));
  EXPECT_THAT(r.out, HasSubstr("states.svg controls.svg costates.svg hamiltonian.svg"));
}

TEST(CliSolve, QuietSilencesProgress) {
  const std::string dir = temp_dir("quiet");
  const CliRun r = run(
      {"solve", problem("double_integrator_min_energy.yaml"), "-o", dir, "--quiet", "--no-plots"});
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.err, "");
  EXPECT_THAT(r.out, HasSubstr("objective 6"));
  EXPECT_FALSE(fs::exists(dir + "/states.svg"));
}

TEST(CliSolve, VerboseDescribesTheProblem) {
  const CliRun r = run({"solve", problem("two_phase_min_time.yaml"), "-o", temp_dir("verbose"),
                        "--verbose", "--no-plots"});
  EXPECT_EQ(r.code, 0);
  EXPECT_THAT(r.err, HasSubstr("problem 'two_phase_min_time' (built-in model two_phase_min_time), "
                               "2 phases"));
  EXPECT_THAT(r.err, HasSubstr("phase 'brake': 2 states, 1 controls, 0 path constraints, "
                               "hermite-simpson-compressed on 10 intervals"));
}

TEST(CliSolve, OverridesReachTheSolve) {
  const std::string dir = temp_dir("overrides");
  const CliRun r = run({"solve", problem("expressions/brachistochrone.yaml"), "-o", dir, "-q",
                        "--no-plots", "--scheme", "trapezoidal", "--intervals", "10", "--tolerance",
                        "1e-7", "--ipopt", "mu_strategy=adaptive", "--ipopt", "bound_push=0.001"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto s = dcol::solution::read_json(dir + "/result.json");
  EXPECT_EQ(s.phases[0].scheme, dcol::transcription::Scheme::kTrapezoidal);
  EXPECT_EQ(s.phases[0].mesh.intervals(), 10);
  const std::string json = read_text(dir + "/result.json");
  EXPECT_THAT(json, HasSubstr("\"tolerance\": 9.9999999999999995e-08"));
  EXPECT_THAT(json, HasSubstr("\"mu_strategy\": \"adaptive\""));
  EXPECT_THAT(json, HasSubstr("\"bound_push\": 0.001"));
  EXPECT_THAT(run({"solve", problem("brachistochrone.yaml"), "--scheme", "simpson"}).err,
              HasSubstr("--scheme: unknown scheme 'simpson'"));
}

TEST(CliSolve, ThreadsChangeNothingButTheSpeed) {
  const std::string dir = temp_dir("threads");
  for (const std::string threads : {"1", "3"}) {
    const CliRun r = run({"solve", problem("brachistochrone.yaml"), "-o", dir + "/" + threads, "-q",
                          "--no-plots", "--threads", threads});
    ASSERT_EQ(r.code, 0) << r.err;
  }
  const auto one = dcol::solution::read_json(dir + "/1/result.json");
  const auto three = dcol::solution::read_json(dir + "/3/result.json");
  EXPECT_EQ(one.iterations, three.iterations);
  EXPECT_EQ(one.objective, three.objective);
  EXPECT_TRUE(one.nlp.x == three.nlp.x);
  EXPECT_THAT(run({"solve", "a.yaml", "--threads", "-1"}).err,
              HasSubstr("option --threads needs an integer between 0 and 1024, got '-1'"));
}

TEST(CliSolve, NotConvergedExitsWithOneAndStillWrites) {
  const std::string dir = temp_dir("maxiter");
  const CliRun r = run({"solve", problem("brachistochrone.yaml"), "-o", dir, "-q", "--no-plots",
                        "--max-iterations", "2"});
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("NOT solved (maximum iterations reached)"));
  EXPECT_THAT(read_text(dir + "/result.json"), HasSubstr("\"exit_code\": 1"));
}

TEST(CliSolve, RejectedIpoptOptionsAreBadInput) {
  const CliRun cli = run({"solve", problem("brachistochrone.yaml"), "-o", temp_dir("ipopt1"), "-q",
                          "--ipopt", "no_such_option=1"});
  EXPECT_EQ(cli.code, 2);
  EXPECT_THAT(cli.err, HasSubstr("--ipopt: Ipopt rejected option 'no_such_option' = '1'"));
  const std::string dir = temp_dir("ipopt2");
  write_text(dir + "/p.yaml", "model: bryson_denham\nsolver:\n  ipopt: {mu_strategy: sometimes}\n");
  const CliRun file = run({"solve", dir + "/p.yaml", "-o", dir + "/out", "-q"});
  EXPECT_EQ(file.code, 2);
  EXPECT_THAT(file.err, HasSubstr(dir + "/p.yaml:3:24: Ipopt rejected option 'mu_strategy' = "
                                        "'sometimes'"));
}

TEST(CliSolve, BadFilesAreReportedWithTheirPosition) {
  const std::string dir = temp_dir("bad");
  write_text(dir + "/p.yaml", "model: bryson_denham\ngrid: {intervls: 4}\n");
  const CliRun r = run({"solve", dir + "/p.yaml"});
  EXPECT_EQ(r.code, 2);
  EXPECT_THAT(r.err, HasSubstr(dir + "/p.yaml:2:8: unknown key 'intervls' in 'grid' (did you mean "
                                     "'intervals'?)"));
  EXPECT_THAT(r.out, Not(HasSubstr("solved")));
}

TEST(CliSolve, EvaluationErrorsNameTheExpression) {
  const std::string dir = temp_dir("nan");
  write_text(dir + "/p.yaml", R"(name: nan
phases:
  - name: p
    states: [x, v]
    controls: [u]
    definitions:
      - r: sqrt(x - 2)
    dynamics: {x: v, v: u + r}
    objective: {lagrange: u^2}
    time: {initial: 0, final: 1}
    bounds: {initial: {x: 0, v: 0}, final: {x: 1, v: 0}}
)");
  const CliRun r = run({"solve", dir + "/p.yaml", "-o", dir + "/out", "-q", "--no-plots"});
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("NOT solved (evaluation error)"));
  EXPECT_THAT(r.out, HasSubstr(dir +
                               "/p.yaml:8:25: phase 'p' dynamics of 'v' is not finite "
                               "(phase 'p', node 0) at (x = 0, v = 0, u = 0, t = 0): definition "
                               "'r' is nan: sqrt(-2) at column 1 of definition 'r' (definition "
                               "at " +
                               dir + "/p.yaml:7:12)"));
  EXPECT_THAT(read_text(dir + "/out/result.json"),
              HasSubstr("\"diagnosis\": \"" + dir + "/p.yaml:8:25"));
  // The guess's summary says that H and the simulation are not finite, rather than numbers.
  EXPECT_THAT(r.out, HasSubstr("    Hamiltonian: not finite at 21 of 21 grid points\n"));
  EXPECT_THAT(r.out, HasSubstr("  simulation: failed, phase 'p': the integration stopped at t = 0 "
                               "(the state or its derivative became non-finite)\n"));
  EXPECT_THAT(r.out, Not(HasSubstr("largest state deviation")));
  EXPECT_THAT(r.out, HasSubstr("function 'phase 'p' dynamics' returned nan at output 1"));
  EXPECT_THAT(r.out, Not(HasSubstr("-nan")));
  const std::string json = read_text(dir + "/out/result.json");
  EXPECT_THAT(json, HasSubstr("\"hamiltonian_mean\": null"));
  EXPECT_THAT(json, HasSubstr("\"hamiltonian_not_finite\": 21"));
}

// A problem file of x' = v, v' = `v_dot` in phase 'p', min int u^2 over [0, 1], to rest at x = 1,
// with `bounds` (a flow map's entries) before the final ones.
std::string double_integrator_file(const std::string& name, const std::string& v_dot,
                                   const std::string& bounds) {
  return "name: " + name +
         "\nphases:\n  - name: p\n    states: [x, v]\n    controls: [u]\n    dynamics: {x: v, v: " +
         v_dot +
         "}\n    objective: {lagrange: u^2}\n    time: {initial: 0, final: 1}\n    bounds: {" +
         bounds + ", final: {x: 1, v: 0}}\n";
}

TEST(CliSolve, TheDiagnosisOfANonFiniteValueIsAtTheExactPoint) {
  // sqrt(x - 0.1234567) at x(0) = 0.123456699: rounded to 6 digits the point would be finite.
  const std::string dir = temp_dir("exact");
  write_text(dir + "/p.yaml", double_integrator_file("exact", "u + sqrt(x - 0.1234567)",
                                                     "initial: {x: 0.123456699, v: 0}"));
  const CliRun r = run({"solve", dir + "/p.yaml", "-o", dir + "/out", "-q", "--no-plots"});
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("returned nan at output 1 (phase 'p', node 0, inputs 0.123456699, "
                               "0, 0, 0)"));
  EXPECT_THAT(r.out, HasSubstr("at (x = 0.123456699, v = 0, u = 0, t = 0): output 'phase 'p' "
                               "dynamics of 'v'' is nan: sqrt(-9.99"));
}

TEST(CliSolve, ASimulationThatStopsEarlyIsReportedAsFailed) {
  // sqrt(sin(40 pi t) + 0.001) is finite at the nodes (every 0.05) but not just after t = 0.0236.
  const std::string dir = temp_dir("simfail");
  write_text(dir + "/p.yaml",
             "name: simfail\nphases:\n  - name: p\n    states: [x, v]\n    controls: [u]\n"
             "    dynamics: {x: v + 0.01*sqrt(sin(40*pi*t) + 0.001), v: u}\n"
             "    objective: {lagrange: u^2}\n    time: {initial: 0, final: 1}\n"
             "    bounds: {initial: {x: 0, v: 0}, final: {x: 1, v: 0}}\ngrid: {intervals: 20}\n");
  const CliRun r = run({"solve", dir + "/p.yaml", "-o", dir + "/out", "-q", "--no-plots"});
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("  simulation: failed, phase 'p': the integration stopped at "
                               "t = 0.0235"));
  EXPECT_THAT(r.out, HasSubstr("(the state or its derivative became non-finite)\n"
                               "  simulation up to there: largest state deviation "));
  EXPECT_THAT(r.out, Not(HasSubstr("at the end")));
  const auto json = YAML::LoadFile(dir + "/out/result.json");
  EXPECT_FALSE(json["simulation"]["integrated"].as<bool>());
  EXPECT_TRUE(json["simulation"]["final_deviation"].IsNull());
  EXPECT_EQ(json["worst_violations"].size(), 0u);  // solved: nothing to list
  // `dcol simulate` (its own tolerances) stops there too, and says so in its exit code.
  const CliRun sim = run({"simulate", dir + "/out"});
  EXPECT_EQ(sim.code, 1) << sim.out << sim.err;
  EXPECT_THAT(sim.out, HasSubstr("phase p: integration stopped from t = 0 to 0.02"));
  EXPECT_THAT(sim.out, HasSubstr(" steps: the state or its derivative became non-finite\n"));
}

TEST(CliSolve, AnInfeasibleProblemFailsAndNamesItsMostViolatedRows) {
  // |u| <= 0.1 moves the double integrator at most 0.025 from rest to rest in 1 s, not 1.
  const std::string dir = temp_dir("infeasible");
  write_text(
      dir + "/p.yaml",
      double_integrator_file("too_far", "u", "controls: {u: [-0.1, 0.1]}, initial: {x: 0, v: 0}"));
  const CliRun r = run({"solve", dir + "/p.yaml", "-o", dir + "/out", "-q", "--no-plots"});
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("too_far: NOT solved (locally infeasible)"));
  EXPECT_THAT(r.out, HasSubstr("  largest constraint violations at the last point:\n    0.0"));
  EXPECT_THAT(r.out, HasSubstr("  phase 'p', collocation defect of state 'x' on interval "));
  const auto json = YAML::LoadFile(dir + "/out/result.json");
  const YAML::Node worst = json["worst_violations"];
  ASSERT_EQ(worst.size(), 5u);
  double previous = std::numeric_limits<double>::infinity();
  for (const auto& w : worst) {
    const double v = w["violation"].as<double>();
    EXPECT_GT(v, 1e-3);
    EXPECT_LE(v, previous);
    previous = v;
    EXPECT_THAT(w["row"].as<std::string>(), HasSubstr("phase 'p', "));
  }
}

TEST(CliSolve, AResultSeedsAnotherSolve) {
  const std::string dir = temp_dir("seed");
  ASSERT_EQ(
      run({"solve", problem("brachistochrone.yaml"), "-o", dir + "/first", "-q", "--no-plots"})
          .code,
      0);
  const auto first = dcol::solution::read_json(dir + "/first/result.json");
  write_text(dir + "/again.yaml",
             read_text(problem("brachistochrone.yaml")) + "guess: {from: first}\n");
  const CliRun r = run({"solve", dir + "/again.yaml", "-o", dir + "/second", "-q", "--no-plots"});
  ASSERT_EQ(r.code, 0) << r.err;
  const auto second = dcol::solution::read_json(dir + "/second/result.json");
  EXPECT_NEAR(second.objective, first.objective, 1e-9);
  EXPECT_LT(second.iterations, first.iterations);
  EXPECT_THAT(read_text(dir + "/second/result.json"),
              HasSubstr("\"guess_from\": \"" + dir + "/first/result.json\""));
}

// A result's multipliers start the next solve's dual side unless the guess says otherwise.
TEST(CliSolve, AResultsMultipliersWarmStartUnlessSwitchedOff) {
  const std::string dir = temp_dir("guess_multipliers");
  ASSERT_EQ(run({"solve", problem("two_phase_min_time.yaml"), "-o", dir + "/coarse", "-q",
                 "--no-plots", "--intervals", "10"})
                .code,
            0);
  int iterations[2] = {0, 0};
  for (const bool multipliers : {true, false}) {
    const std::string name = multipliers ? "dual" : "values";
    write_text(dir + "/" + name + ".yaml",
               std::string("model: two_phase_min_time\ngrid: {intervals: 20}\n") +
                   "guess: {from: coarse, multipliers: " + (multipliers ? "true" : "false") +
                   "}\n");
    const CliRun r =
        run({"solve", dir + "/" + name + ".yaml", "-o", dir + "/" + name, "-q", "--no-plots"});
    ASSERT_EQ(r.code, 0) << r.err;
    iterations[multipliers ? 0 : 1] =
        dcol::solution::read_json(dir + "/" + name + "/result.json").iterations;
    // How the solve started is recorded. The coarse solution (compressed Hermite-Simpson) has no
    // multipliers for the separated scheme's interpolation rows, which is said; values by request
    // are no dropped multipliers.
    const YAML::Node input = YAML::LoadFile(dir + "/" + name + "/result.json")["input"];
    EXPECT_EQ(input["start"].as<std::string>(), multipliers ? "values and multipliers" : "values");
    if (multipliers) {
      EXPECT_THAT(input["start_note"].as<std::string>(),
                  HasSubstr("phase 1: the interpolation-defect multipliers start at 0"));
      EXPECT_THAT(r.out, HasSubstr("  multipliers: phase 0: the interpolation-defect"));
    } else {
      EXPECT_FALSE(input["start_note"]);
      EXPECT_THAT(r.out, Not(HasSubstr("multipliers:")));
    }
  }
  EXPECT_LT(iterations[0], iterations[1] / 2);
  // A null multiplier in the file is an error at its place, not a garbage start.
  std::string json = read_text(dir + "/coarse/result.json");
  const std::size_t costates = json.find("\"costates\": [");
  ASSERT_NE(costates, std::string::npos);
  const std::size_t number = json.find_first_of("-0123456789", costates + 14);
  json.replace(number, json.find_first_of(",]", number) - number, "null");
  write_text(dir + "/coarse/result.json", json);
  const CliRun bad = run({"solve", dir + "/dual.yaml", "-q", "--no-plots"});
  EXPECT_EQ(bad.code, 2);
  EXPECT_THAT(bad.err, HasSubstr("costates: multipliers must be finite"));
  // The values alone do not read the multipliers: the same file still starts a solve.
  const CliRun values =
      run({"solve", dir + "/values.yaml", "-o", dir + "/values", "-q", "--no-plots"});
  EXPECT_EQ(values.code, 0) << values.err;
  const YAML::Node input = YAML::LoadFile(dir + "/values/result.json")["input"];
  EXPECT_FALSE(input["guess_multipliers"].as<bool>());
  // A null among the values is an error too.
  const std::size_t states = json.find("\"states\": [");
  const std::size_t value = json.find_first_of("-0123456789", states + 11);
  json.replace(value, json.find_first_of(",]", value) - value, "null");
  write_text(dir + "/coarse/result.json", json);
  EXPECT_THAT(run({"solve", dir + "/values.yaml", "-q", "--no-plots"}).err,
              HasSubstr("states: values must be finite"));
  write_text(dir + "/stray.yaml", "model: two_phase_min_time\nguess: {multipliers: false}\n");
  EXPECT_THAT(run({"solve", dir + "/stray.yaml", "-q"}).err,
              HasSubstr("'multipliers' of 'guess' needs 'from'"));
}

TEST(CliSolve, MissingGnuplotStillWritesTheData) {
  const ScopedEnv env("DCOL_GNUPLOT", "/nonexistent/gnuplot");
  const std::string dir = temp_dir("nognuplot");
  const CliRun r =
      run({"solve", problem("bryson_denham.yaml"), "-o", dir, "-q", "--plot-format", "png"});
  EXPECT_EQ(r.code, 0);
  EXPECT_THAT(r.err, HasSubstr("gnuplot was not found ('/nonexistent/gnuplot'); no plots were "
                               "made"));
  EXPECT_TRUE(fs::is_regular_file(dir + "/result.json"));
  EXPECT_TRUE(fs::is_regular_file(dir + "/trajectory.csv"));
  EXPECT_FALSE(fs::exists(dir + "/states.png"));
  const CliRun p = run({"plot", dir, "--plot-format", "png"});
  EXPECT_EQ(p.code, 1);
  EXPECT_THAT(p.err, HasSubstr("gnuplot was not found"));
  // SVG needs no gnuplot.
  const CliRun svg = run({"plot", dir});
  EXPECT_EQ(svg.code, 0) << svg.err;
  EXPECT_TRUE(fs::is_regular_file(dir + "/states.svg"));
}

// A plot that cannot be written is reported even when quiet; the data and the other plots are
// still written.
TEST(CliSolve, PlotFailuresAreReportedWhenQuiet) {
  const std::string dir = temp_dir("plot_failure");
  fs::create_directories(dir + "/states.svg");  // a folder where the image should go
  const CliRun r = run({"solve", problem("brachistochrone.yaml"), "-o", dir, "-q"});
  EXPECT_EQ(r.code, 0);
  EXPECT_THAT(r.err, HasSubstr("cannot write the plot '" + dir + "/states.svg'"));
  EXPECT_TRUE(fs::is_regular_file(dir + "/controls.svg"));
  EXPECT_TRUE(fs::is_regular_file(dir + "/result.json"));
}

TEST(CliSolve, PlotFormatFromTheFileOrTheCommandLine) {
  const std::string dir = temp_dir("plot_format");
  const std::string text =
      "model: brachistochrone\ngrid: {intervals: 10}\noutput: {plots: [states], plot_format: "
      "png}\n";
  write_text(dir + "/png.yaml", text);
  ASSERT_EQ(run({"solve", dir + "/png.yaml", "-o", dir + "/png", "-q"}).code, 0);
  EXPECT_GT(fs::file_size(dir + "/png/states.png"), 1000u);
  EXPECT_TRUE(fs::is_regular_file(dir + "/png/plots.gp"));
  EXPECT_FALSE(fs::exists(dir + "/png/controls.png"));
  ASSERT_EQ(
      run({"solve", dir + "/png.yaml", "-o", dir + "/svg", "-q", "--plot-format", "svg"}).code, 0);
  EXPECT_TRUE(fs::is_regular_file(dir + "/svg/states.svg"));
  EXPECT_FALSE(fs::exists(dir + "/svg/states.png"));
  // A misspelt format: at its line in the file, or as a usage error.
  write_text(dir + "/bad.yaml", "model: brachistochrone\noutput: {plot_format: svgg}\n");
  const CliRun bad = run({"solve", dir + "/bad.yaml", "-q"});
  EXPECT_EQ(bad.code, 2);
  EXPECT_THAT(bad.err,
              HasSubstr("bad.yaml:2:23: unknown plot format 'svgg' (did you mean 'svg'?)"));
  const CliRun usage = run({"solve", dir + "/png.yaml", "--plot-format", "pdf"});
  EXPECT_EQ(usage.code, 2);
  EXPECT_THAT(usage.err, HasSubstr("--plot-format: unknown format 'pdf' (svg or png)"));
}

TEST(CliSolve, PathConstraintsAreTabulatedAndPlotted) {
  const std::string dir = temp_dir("path");
  write_text(dir + "/p.yaml", R"(name: capped
phases:
  - name: p
    states: [x, v]
    controls: [u]
    dynamics: {x: v, v: u}
    path: [{name: speed, expression: v^2, upper: 1.2}]
    objective: {lagrange: 0.5*u^2}
    time: {initial: 0, final: 1}
    bounds: {initial: {x: 0, v: 0}, final: {x: 1, v: 0}}
grid: {intervals: 10}
output: {samples_per_interval: 2}
)");
  const CliRun r = run({"solve", dir + "/p.yaml", "-q"});
  // The default folder is results/NAME in the working directory.
  const std::string out = (fs::current_path() / "results" / "capped").string();
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string csv = read_text(out + "/trajectory.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "phase,t,x,v,u,path.speed,lambda_x,lambda_v,hamiltonian");
  EXPECT_EQ(count_lines(csv), 1 + 10 * 2 + 1);
  // The speed bound is active: v^2 reaches 1.2 (unconstrained, the peak would be 1.5^2).
  double peak = 0.0;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::istringstream cells(line);
    std::string cell;
    for (int i = 0; i <= 5; ++i) std::getline(cells, cell, ',');
    peak = std::max(peak, std::stod(cell));
  }
  EXPECT_NEAR(peak, 1.2, 1e-6);
  EXPECT_TRUE(fs::is_regular_file(out + "/path.svg"));
  fs::remove_all(out);
}

// ---- Refinement, continuation, seeds, sweeps --------------------------------------------------

// A number from result.json at a path of keys and array indices.
double json_number(const std::string& file, const std::vector<std::string>& path) {
  YAML::Node n = YAML::LoadFile(file);
  for (const std::string& key : path) {
    const bool index = !key.empty() && key.find_first_not_of("0123456789") == std::string::npos;
    const YAML::Node child = index ? YAML::Node(n[std::stoi(key)]) : YAML::Node(n[key]);
    n.reset(child);  // rebinds; `n = child` would write through
  }
  return n.as<double>();
}

std::string json_text(const std::string& file, const std::vector<std::string>& path) {
  YAML::Node n = YAML::LoadFile(file);
  for (const std::string& key : path) {
    const bool index = !key.empty() && key.find_first_not_of("0123456789") == std::string::npos;
    const YAML::Node child = index ? YAML::Node(n[std::stoi(key)]) : YAML::Node(n[key]);
    n.reset(child);  // rebinds; `n = child` would write through
  }
  return n.as<std::string>();
}

// result.json says what factorising ahead did: on the hypersensitive problem Ipopt corrects the
// inertia in some iterations, so systems are predicted and some asked for; switched off, none.
TEST(CliSolve, TheResultCountsTheSystemsFactorisedAhead) {
  const std::string dir = temp_dir("kkt_forecast");
  const std::string file = read_text(problem("hypersensitive.yaml"));
  const std::string solver_key = "solver: {tolerance: 1e-10,";
  ASSERT_NE(file.find(solver_key), std::string::npos);
  std::string off = file;
  off.replace(off.find(solver_key), solver_key.size(),
              "solver: {factorise_ahead: false, tolerance: 1e-10,");
  write_text(dir + "/off.yaml", off);
  ASSERT_EQ(
      run({"solve", problem("hypersensitive.yaml"), "-o", dir + "/on", "-q", "--no-plots"}).code,
      0);
  ASSERT_EQ(run({"solve", dir + "/off.yaml", "-o", dir + "/off", "-q", "--no-plots"}).code, 0);
  auto counts = [&](const std::string& run_dir) {
    std::vector<double> c;
    for (const char* key : {"predicted", "used", "factorised_ahead"}) {
      c.push_back(json_number(run_dir + "/result.json", {"solver", "kkt_forecast", key}));
    }
    return c;
  };
  const std::vector<double> on = counts(dir + "/on"), none = counts(dir + "/off");
  EXPECT_GE(on[0], 1);
  EXPECT_GE(on[1], 1);
  EXPECT_LE(on[1], on[0]);
  EXPECT_LE(on[2], on[0]);
  EXPECT_EQ(none, std::vector<double>({0, 0, 0}));
  EXPECT_FALSE(YAML::LoadFile(dir + "/off/result.json")["solver"]["factorise_ahead"].as<bool>());
}

TEST(CliRefinement, RoundsUntilTheToleranceIsMet) {
  const std::string dir = temp_dir("refine");
  write_text(dir + "/p.yaml",
             "model: brachistochrone\ngrid: {intervals: 10}\n"
             "solver: {tolerance: 1e-10}\n"
             "refinement: {tolerance: 1e-8, max_rounds: 6}\n");
  const CliRun r = run({"solve", dir + "/p.yaml", "-o", dir + "/out", "--no-plots"});
  ASSERT_EQ(r.code, 0) << r.err;
  // Each round is announced on stderr as it ends.
  EXPECT_THAT(r.err, HasSubstr("round 0: 10 intervals, max error "));
  EXPECT_THAT(r.err, HasSubstr("round 1: "));
  EXPECT_THAT(r.err, HasSubstr("refinement: tolerance met after "));
  EXPECT_THAT(r.out, HasSubstr("  refinement: tolerance met after "));
  const std::string json = dir + "/out/result.json";
  EXPECT_NEAR(json_number(json, {"objective"}), std::sqrt(dcol::models::kPi), 1e-8);
  EXPECT_EQ(json_text(json, {"refinement", "stop_reason"}), "tolerance met");
  EXPECT_EQ(json_text(json, {"refinement", "converged"}), "true");
  const YAML::Node rounds = YAML::LoadFile(json)["refinement"]["rounds"];
  ASSERT_GE(rounds.size(), 2u);
  EXPECT_EQ(rounds[0]["intervals"].as<int>(), 10);
  EXPECT_GT(rounds[0]["max_error"].as<double>(), 1e-8);
  EXPECT_LE(rounds[rounds.size() - 1]["max_error"].as<double>(), 1e-8);
  EXPECT_GT(rounds[rounds.size() - 1]["intervals"].as<int>(), 10);
  EXPECT_EQ(rounds[0]["status"].as<std::string>(), "solved");
  EXPECT_EQ(rounds[0]["scheme"].as<std::string>(), "hermite-simpson");
  // The result is the last round's grid.
  const auto s = dcol::solution::read_json(json);
  EXPECT_EQ(s.phases[0].intervals(), rounds[rounds.size() - 1]["intervals"].as<int>());
  EXPECT_LE(json_number(json, {"error_estimates", "0", "max_relative_error"}), 1e-8);
}

TEST(CliContinuation, StepsAModelArgumentToTheKnownOptimum) {
  // Bryson-Denham with l = 0.2 (no active bound arc to speak of), then l = 1/9: J* = 4.
  const std::string dir = temp_dir("continuation");
  write_text(dir + "/p.yaml",
             "model: {builtin: bryson_denham, parameters: {l: 1/9}}\n"
             "grid: {intervals: 30}\n"
             "solver: {tolerance: 1e-10, constraint_tolerance: 1e-10}\n"
             "continuation:\n"
             "  - {name: loose, model: {parameters: {l: 0.2}}}\n"
             "  - {name: tight}\n");
  const CliRun r = run({"solve", dir + "/p.yaml", "-o", dir + "/out", "--no-plots"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("stage 1/2 'loose': built-in model bryson_denham, hermite-simpson "
                               "on 30 intervals, from the problem's guess\n"));
  EXPECT_THAT(r.err, HasSubstr("stage 'loose': solved, objective "));
  EXPECT_THAT(r.err, HasSubstr("stage 2/2 'tight': built-in model bryson_denham, hermite-simpson "
                               "on 30 intervals, from stage 'loose' (values and multipliers)\n"));
  EXPECT_THAT(r.out, HasSubstr("  stage loose: solved, objective "));
  EXPECT_THAT(r.out, HasSubstr("  stage tight: solved, objective 3.99999"));
  const std::string json = dir + "/out/result.json";
  EXPECT_NEAR(json_number(json, {"objective"}), 4.0, 1e-5);
  const YAML::Node c = YAML::LoadFile(json)["continuation"];
  EXPECT_TRUE(c["succeeded"].as<bool>());
  ASSERT_EQ(c["stages"].size(), 2u);
  EXPECT_EQ(c["stages"][0]["name"].as<std::string>(), "loose");
  EXPECT_EQ(c["stages"][0]["status"].as<std::string>(), "solved");
  // l = 0.2 > 1/6: the bound is inactive and J = 2 (the unconstrained optimum, to the grid).
  EXPECT_NEAR(c["stages"][0]["objective"].as<double>(), 2.0, 0.25);
  EXPECT_NEAR(c["stages"][1]["objective"].as<double>(), 4.0, 1e-5);
  EXPECT_GT(c["stages"][1]["iterations"].as<int>(), 0);
  EXPECT_EQ(json_number(json, {"iterations"}), c["stages"][1]["iterations"].as<int>());
}

TEST(CliContinuation, StepsAConstantOfAnExpressionModel) {
  const std::string dir = temp_dir("continuation_constant");
  write_text(dir + "/p.yaml", read_text(problem("expressions/bryson_denham.yaml")) +
                                  "continuation:\n"
                                  "  - {name: wide, constants: {l: 0.15}, "
                                  "grid: {scheme: trapezoidal}}\n"
                                  "  - {name: narrower, constants: {l: 0.13}}\n"
                                  "  - {name: final, warm_start_multipliers: false}\n");
  const CliRun r = run({"solve", dir + "/p.yaml", "-o", dir + "/out", "-q", "--no-plots"});
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string json = dir + "/out/result.json";
  const YAML::Node stages = YAML::LoadFile(json)["continuation"]["stages"];
  ASSERT_EQ(stages.size(), 3u);
  // J* = 4 / (9 l) for l <= 1/6.
  // The first stage is trapezoidal: second order.
  EXPECT_NEAR(stages[0]["objective"].as<double>(), 4.0 / (9.0 * 0.15), 5e-2);
  EXPECT_NEAR(stages[1]["objective"].as<double>(), 4.0 / (9.0 * 0.13), 1e-4);
  EXPECT_NEAR(stages[2]["objective"].as<double>(), 4.0, 1e-5);
  EXPECT_FALSE(stages[2]["warm_start_multipliers"].as<bool>());
  EXPECT_NEAR(json_number(json, {"objective"}), 4.0, 1e-5);
}

TEST(CliContinuation, AFailingStageEndsTheRunAndIsNamed) {
  const std::string dir = temp_dir("continuation_fail");
  write_text(dir + "/p.yaml",
             "model: bryson_denham\n"
             "continuation:\n"
             "  - {name: short, solver: {max_iterations: 1}}\n"
             "  - {name: never}\n");
  const CliRun r = run({"solve", dir + "/p.yaml", "-o", dir + "/out", "-q", "--no-plots"});
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("NOT solved (maximum iterations reached)"));
  EXPECT_THAT(r.out, HasSubstr("  stage never: not run\n"));
  EXPECT_THAT(r.out, HasSubstr("  stage 'short' failed: "));
  const std::string json = dir + "/out/result.json";
  EXPECT_EQ(json_number(json, {"exit_code"}), 1);
  const YAML::Node c = YAML::LoadFile(json)["continuation"];
  EXPECT_FALSE(c["succeeded"].as<bool>());
  EXPECT_EQ(c["stages"][1]["status"].as<std::string>(), "not run");
}

TEST(CliSeed, TheSeederStartsTheSolveAndSavesIterations) {
  const std::string dir = temp_dir("seed_solve");
  const std::string base = "model: planar_obstacles_example\ngrid: {intervals: 40}\n";
  write_text(dir + "/linear.yaml", base);
  write_text(dir + "/seeded.yaml", base + "seed: true\n");
  const CliRun linear =
      run({"solve", dir + "/linear.yaml", "-o", dir + "/linear", "-q", "--no-plots"});
  const CliRun seeded = run({"solve", dir + "/seeded.yaml", "-o", dir + "/seeded", "--no-plots"});
  ASSERT_EQ(linear.code, 0) << linear.out;
  ASSERT_EQ(seeded.code, 0) << seeded.err;
  EXPECT_THAT(seeded.err, HasSubstr("start: the model's seeder (motion time 4.17"));
  const std::string json = dir + "/seeded/result.json";
  EXPECT_LT(json_number(json, {"iterations"}),
            json_number(dir + "/linear/result.json", {"iterations"}));
  // The seeder's Ipopt options, and the seed section.
  EXPECT_EQ(json_number(json, {"solver", "ipopt", "mu_init"}), 1e-4);
  EXPECT_EQ(json_number(json, {"solver", "ipopt", "bound_push"}), 1e-6);
  EXPECT_EQ(json_text(json, {"seed", "model"}), "planar_obstacles_example");
  // Options the file sets are kept.
  write_text(dir + "/own.yaml", base + "seed: true\nsolver: {ipopt: {mu_init: 0.01}}\n");
  ASSERT_EQ(run({"solve", dir + "/own.yaml", "-o", dir + "/own", "-q", "--no-plots"}).code, 0);
  EXPECT_EQ(json_number(dir + "/own/result.json", {"solver", "ipopt", "mu_init"}), 0.01);
}

TEST(CliSeed, TheSeedCommandWritesTheSeedTrajectory) {
  const std::string dir = temp_dir("seed_command");
  write_text(dir + "/p.yaml", "model: planar_obstacles_example\n");
  const CliRun r = run({"seed", dir + "/p.yaml", "-o", dir + "/seed"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("p: seed from model planar_obstacles_example, motion time 4.17"));
  EXPECT_THAT(r.out, HasSubstr("results in " + dir + "/seed: result.json trajectory.csv"));
  const std::string csv = read_text(dir + "/seed/trajectory.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "phase,t,x,vx,y,vy,ux,uy");
  EXPECT_THAT(csv, HasSubstr("\nmotion,0,0,0,4,-0.2,"));
  const std::string json = dir + "/seed/result.json";
  const double motion = json_number(json, {"seed", "motion_time"});
  EXPECT_GT(motion, 3.0);
  EXPECT_LT(motion, 6.0);
  EXPECT_EQ(json_number(json, {"seed", "phases", "0", "samples"}), count_lines(csv) - 1);
  EXPECT_TRUE(fs::is_regular_file(dir + "/seed/states.svg"));
  // `dcol plot` reads the seed's result.
  EXPECT_EQ(run({"plot", dir + "/seed", "-o", dir + "/plots"}).code, 0);
  EXPECT_TRUE(fs::is_regular_file(dir + "/plots/controls.svg"));
  // Models without a seeder are bad input, with a message saying which have one.
  const CliRun none = run({"seed", problem("bryson_denham.yaml")});
  EXPECT_EQ(none.code, 2);
  EXPECT_THAT(none.err, HasSubstr("bryson_denham.yaml: model 'bryson_denham' has no seeder; the "
                                  "built-in models with seeders are: "));
  EXPECT_THAT(none.err, HasSubstr("planar_obstacles_example"));
  EXPECT_EQ(run({"seed", problem("expressions/bryson_denham.yaml")}).code, 2);
}

std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::istringstream c(line);
    for (std::string cell; std::getline(c, cell, ',');) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

TEST(CliSweep, MembersInTwoProcessesAndTheSummary) {
  dcol::cli::set_executable_path(kBinary);
  const std::string dir = temp_dir("sweep");
  write_text(dir + "/p.yaml",
             "model: brachistochrone\ngrid: {intervals: 30}\n"
             "solver: {tolerance: 1e-10}\n"
             "sweep: {argument: xf, values: [0.5, 1, 1.5, 2]}\n");
  const CliRun r = run({"solve", dir + "/p.yaml", "-o", dir + "/out", "-j", "2", "--no-plots"});
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_THAT(r.err, HasSubstr("chunk 1: members 1-2 in process "));
  EXPECT_THAT(r.err, HasSubstr("chunk 2: members 3-4 in process "));
  EXPECT_THAT(r.out, HasSubstr("p: sweep over xf, 4 of 4 members solved\n"));
  EXPECT_THAT(r.out, HasSubstr(" in 2 processes\n"));
  const auto rows = csv_rows(read_text(dir + "/out/summary.csv"));
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"member", "value", "status", "objective",
                                               "iterations", "wall_seconds", "folder"}));
  const double xf[] = {0.5, 1.0, 1.5, 2.0};
  for (int k = 0; k < 4; ++k) {
    const auto& row = rows[static_cast<std::size_t>(k + 1)];
    ASSERT_EQ(row.size(), 7u);
    EXPECT_EQ(row[0], std::to_string(k + 1));
    EXPECT_EQ(std::stod(row[1]), xf[k]);
    EXPECT_EQ(row[2], "solved");
    EXPECT_NEAR(std::stod(row[3]), std::sqrt(dcol::models::kPi * xf[k]), 1e-7);
    EXPECT_GT(std::stoi(row[4]), 0);
    EXPECT_GT(std::stod(row[5]), 0.0);
    const std::string member = dir + "/out/" + row[6] + "/result.json";
    ASSERT_TRUE(fs::is_regular_file(member)) << member;
    EXPECT_EQ(json_number(member, {"sweep", "value"}), xf[k]);
    EXPECT_EQ(json_number(member, {"final_times", "0"}), json_number(member, {"objective"}));
  }
  EXPECT_EQ(rows[1][6], "member_1_0.5");
  // The first member of each chunk starts cold; the others from their neighbours.
  const YAML::Node second = YAML::LoadFile(dir + "/out/member_2_1/result.json")["sweep"];
  EXPECT_EQ(second["warm_start_from"].as<int>(), 1);
  const YAML::Node third = YAML::LoadFile(dir + "/out/member_3_1.5/result.json")["sweep"];
  EXPECT_TRUE(third["warm_start_from"].IsNull());
  const YAML::Node summary = YAML::LoadFile(dir + "/out/summary.json");
  EXPECT_EQ(summary["argument"].as<std::string>(), "xf");
  EXPECT_EQ(summary["processes"].as<int>(), 2);
  EXPECT_EQ(summary["solved"].as<int>(), 4);
  EXPECT_GT(summary["total_wall_seconds"].as<double>(), 0.0);
  EXPECT_EQ(summary["members"].size(), 4u);
  EXPECT_TRUE(fs::is_regular_file(dir + "/out/chunk_2.log"));
  // In one process, every member after the first starts from its neighbour, and needs fewer
  // iterations than a cold start.
  const CliRun one = run({"solve", dir + "/p.yaml", "-o", dir + "/one", "-q", "--no-plots"});
  ASSERT_EQ(one.code, 0) << one.out;
  const YAML::Node fourth = YAML::LoadFile(dir + "/one/member_4_2/result.json")["sweep"];
  EXPECT_EQ(fourth["warm_start_from"].as<int>(), 3);
  const auto warm = csv_rows(read_text(dir + "/one/summary.csv"));
  EXPECT_LT(std::stoi(warm[4][4]), std::stoi(rows[4][4]) + 1);
  EXPECT_LT(std::stoi(warm[3][4]), std::stoi(rows[3][4]));
  EXPECT_EQ(YAML::LoadFile(dir + "/one/summary.json")["warm_start"].as<std::string>(), "neighbour");
  // The rows of members solved in this process say what their result files say.
  for (const YAML::Node& row : YAML::LoadFile(dir + "/one/summary.json")["members"]) {
    const YAML::Node result =
        YAML::LoadFile(dir + "/one/" + row["folder"].as<std::string>() + "/result.json");
    EXPECT_EQ(row["status"].as<std::string>(), result["status"].as<std::string>());
    EXPECT_EQ(row["succeeded"].as<bool>(), result["succeeded"].as<bool>());
    EXPECT_EQ(row["objective"].as<double>(), result["objective"].as<double>());
    EXPECT_EQ(row["iterations"].as<int>(), result["sweep"]["iterations"].as<int>());
    EXPECT_EQ(row["wall_seconds"].as<double>(), result["times"]["total_seconds"].as<double>());
  }
  // Secant starts: from the third member on, the line through the two members before.
  write_text(dir + "/secant.yaml",
             "model: brachistochrone\ngrid: {intervals: 30}\n"
             "solver: {tolerance: 1e-10}\n"
             "sweep: {argument: xf, values: [0.5, 1, 1.5, 2], warm_start: secant}\n");
  const CliRun secant = run({"solve", dir + "/secant.yaml", "-o", dir + "/secant", "--no-plots"});
  ASSERT_EQ(secant.code, 0) << secant.out << secant.err;
  EXPECT_THAT(secant.err, HasSubstr("member 4/4: xf = 2, from the secant through members 2 and 3"));
  EXPECT_EQ(YAML::LoadFile(dir + "/secant/summary.json")["warm_start"].as<std::string>(), "secant");
  const YAML::Node by_secant = YAML::LoadFile(dir + "/secant/member_4_2/result.json")["sweep"];
  EXPECT_EQ(by_secant["warm_start_from"].as<int>(), 3);
  EXPECT_EQ(by_secant["secant_from"].as<int>(), 2);
  EXPECT_TRUE(
      YAML::LoadFile(dir + "/secant/member_2_1/result.json")["sweep"]["secant_from"].IsNull());
  const auto secant_rows = csv_rows(read_text(dir + "/secant/summary.csv"));
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(std::stod(secant_rows[static_cast<std::size_t>(k + 1)][3]),
                std::sqrt(dcol::models::kPi * xf[k]), 1e-7);
  }
  // A member's folder simulates as its own member's problem.
  const CliRun sim = run({"simulate", dir + "/one/member_4_2", "-q"});
  EXPECT_EQ(sim.code, 0) << sim.err;
  EXPECT_THAT(sim.out, HasSubstr("integrated from t = 0 to 2.5066"));
}

// The members' plots render while the next members solve: every image is there when the command
// returns, and a gnuplot that fails is reported for each member's folder without failing the run.
TEST(CliSweep, PlotsInTheBackgroundAreAllWrittenOrReported) {
  const std::string dir = temp_dir("sweep_plots");
  write_text(dir + "/p.yaml",
             "model: brachistochrone\ngrid: {intervals: 20}\n"
             "sweep: {argument: xf, values: [0.5, 1, 1.5, 2, 2.5]}\n");
  const CliRun r =
      run({"solve", dir + "/p.yaml", "-o", dir + "/out", "--threads", "2", "--plot-format", "png"});
  ASSERT_EQ(r.code, 0) << r.err;
  for (const auto& row : csv_rows(read_text(dir + "/out/summary.csv"))) {
    if (row[0] == "member") continue;
    for (const std::string image : {"states.png", "controls.png", "costates.png"}) {
      const fs::path f = fs::path(dir) / "out" / row[6] / image;
      ASSERT_TRUE(fs::is_regular_file(f)) << f;
      EXPECT_GT(fs::file_size(f), 0u) << f;
    }
  }
  // The family's own figure: objective, iterations and time against the argument, a dot per
  // member.
  const std::string summary = read_text(dir + "/out/summary.svg");
  EXPECT_THAT(summary, HasSubstr(">p: sweep over xf</text>"));
  std::size_t dots = 0;
  for (std::size_t at = summary.find("r=\"2.5\""); at != std::string::npos;
       at = summary.find("r=\"2.5\"", at + 1)) {
    ++dots;
  }
  EXPECT_EQ(dots, 3u * 5u);
  EXPECT_THAT(r.out, HasSubstr("summary.csv summary.json summary.svg and 5 member folders"));
  // The format reaches the processes of -j too.
  dcol::cli::set_executable_path(kBinary);
  const CliRun jobs =
      run({"solve", dir + "/p.yaml", "-o", dir + "/jobs", "-j", "2", "-q", "--plot-format", "png"});
  ASSERT_EQ(jobs.code, 0) << jobs.err;
  EXPECT_TRUE(fs::is_regular_file(dir + "/jobs/member_5_2.5/states.png"));
  EXPECT_FALSE(fs::exists(dir + "/jobs/member_5_2.5/states.svg"));
  // A gnuplot that knows pngcairo but fails on every script.
  write_text(dir + "/gnuplot",
             "#!/bin/sh\nfor a; do [ \"$a\" = plots.gp ] && exit 3; done\nexit 0\n");
  fs::permissions(dir + "/gnuplot", fs::perms::owner_all);
  const ScopedEnv env("DCOL_GNUPLOT", (dir + "/gnuplot").c_str());
  const CliRun bad =
      run({"solve", dir + "/p.yaml", "-o", dir + "/bad", "--threads", "2", "--plot-format", "png"});
  EXPECT_EQ(bad.code, 0) << bad.err;
  for (const std::string member : {"member_1_0.5", "member_3_1.5", "member_5_2.5"}) {
    EXPECT_THAT(bad.err, HasSubstr("warning: " + dir + "/bad/" + member +
                                   ": gnuplot failed (exit status 3)"));
  }
  // Quiet and in two processes: the chunks' warnings still reach the parent's stderr.
  const CliRun quiet = run(
      {"solve", dir + "/p.yaml", "-o", dir + "/quiet", "-j", "2", "-q", "--plot-format", "png"});
  EXPECT_EQ(quiet.code, 0) << quiet.err;
  for (const std::string member : {"member_1_0.5", "member_5_2.5"}) {
    EXPECT_THAT(quiet.err, HasSubstr("warning: " + dir + "/quiet/" + member +
                                     ": gnuplot failed (exit status 3)"));
  }
}

TEST(CliSweep, ExitCodeOneUnlessEveryMemberSolves) {
  const std::string dir = temp_dir("sweep_fail");
  write_text(dir + "/p.yaml",
             "model: brachistochrone\ngrid: {intervals: 20}\n"
             "sweep: {argument: xf, values: [1, 2], warm_start: none}\n");
  const CliRun r = run(
      {"solve", dir + "/p.yaml", "-o", dir + "/out", "-q", "--no-plots", "--max-iterations", "3"});
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("0 of 2 members solved"));
  EXPECT_THAT(read_text(dir + "/out/summary.csv"), HasSubstr(",maximum iterations reached,"));
  EXPECT_FALSE(fs::exists(dir + "/out/summary.svg"));  // --no-plots
  write_text(dir + "/quiet.yaml",
             "model: brachistochrone\ngrid: {intervals: 20}\noutput: {plots: false}\n"
             "sweep: {argument: xf, values: [1, 2]}\n");
  ASSERT_EQ(run({"solve", dir + "/quiet.yaml", "-o", dir + "/quiet", "-q"}).code, 0);
  EXPECT_FALSE(fs::exists(dir + "/quiet/summary.svg"));
  // Writes NAME.yaml and solves it into NAME/, progress on (so that stages would show).
  const auto solve_file = [&](const std::string& name, const std::string& text,
                              const std::vector<std::string>& options = {}) {
    write_text(dir + "/" + name + ".yaml", text);
    std::vector<std::string> args = {"solve", dir + "/" + name + ".yaml", "-o", dir + "/" + name,
                                     "--no-plots"};
    args.insert(args.end(), options.begin(), options.end());
    return run(args);
  };
  const std::string family = "model: brachistochrone\ngrid: {intervals: 20}\n";
  // Ipopt options for the warm members alone: the first solves, the second is allowed no
  // iterations.
  const std::string warm_text =
      family + "sweep: {argument: xf, values: [1, 2], neighbour_ipopt: {max_iter: 0}}\n";
  const CliRun warm = solve_file("warm", warm_text);
  EXPECT_EQ(warm.code, 1);
  EXPECT_THAT(warm.out, HasSubstr("1 of 2 members solved"));
  // --ipopt is set after the neighbour options and neighbour_ipopt.
  const CliRun cli =
      solve_file("cli", warm_text, {"--ipopt", "mu_init=1e-4", "--ipopt", "max_iter=50"});
  EXPECT_EQ(cli.code, 0) << cli.out;
  const YAML::Node ipopt = YAML::LoadFile(dir + "/cli/member_2_2/result.json")["solver"]["ipopt"];
  EXPECT_EQ(ipopt["mu_init"].as<double>(), 1e-4);
  EXPECT_EQ(ipopt["max_iter"].as<int>(), 50);
  // From a neighbour's values alone (its stage's warm_start_multipliers: false) a member starts
  // as the stage does, without the barrier start meant for a start at the optimum.
  const CliRun values_only =
      solve_file("values", family +
                               "continuation:\n  - {name: only, warm_start_multipliers: false}\n"
                               "sweep: {argument: xf, values: [1, 2]}\n");
  EXPECT_EQ(values_only.code, 0) << values_only.out;
  const YAML::Node second = YAML::LoadFile(dir + "/values/member_2_2/result.json");
  EXPECT_FALSE(second["solver"]["ipopt"]["mu_init"]);
  EXPECT_EQ(second["continuation"]["stages"][0]["start"].as<std::string>(), "values");
  EXPECT_FALSE(second["continuation"]["stages"][0]["warm_start_multipliers"].as<bool>());
  const CliRun typo = solve_file(
      "typo", family + "sweep: {argument: xf, values: [1, 2], neighbour_ipopt: {max_itr: 0}}\n");
  EXPECT_EQ(typo.code, 2);
  EXPECT_THAT(typo.err, HasSubstr("typo.yaml:3:66: Ipopt rejected option 'max_itr'"));
  EXPECT_FALSE(fs::exists(dir + "/typo/member_1_1/result.json"));  // found before any solve
  EXPECT_THAT(run({"check", dir + "/typo.yaml"}).err,
              HasSubstr("typo.yaml:3:66: Ipopt rejected option 'max_itr'"));
  // A value the warm members reject is reported at neighbour_ipopt, not at the stage's option.
  const CliRun both =
      solve_file("both", family +
                             "solver: {ipopt: {mu_init: 0.1}}\n"
                             "sweep: {argument: xf, values: [1, 2], neighbour_ipopt: "
                             "{mu_init: -1}}\n");
  EXPECT_EQ(both.code, 2);
  EXPECT_THAT(both.err, HasSubstr("both.yaml:4:66: Ipopt rejected option 'mu_init'"));
  // A later stage's misspelt option, before the first stage runs.
  const CliRun late = solve_file("late", family +
                                             "continuation:\n  - name: a\n  - name: b\n"
                                             "    solver: {ipopt: {mu_stratgy: adaptive}}\n");
  EXPECT_EQ(late.code, 2);
  EXPECT_THAT(late.err, HasSubstr("late.yaml:6:34: Ipopt rejected option 'mu_stratgy'"));
  EXPECT_THAT(late.err, Not(HasSubstr("stage 1/2")));
  // --members: a part of the family, without summary files.
  const CliRun part =
      run({"solve", dir + "/p.yaml", "-o", dir + "/part", "-q", "--no-plots", "--members", "2:2"});
  EXPECT_EQ(part.code, 0) << part.out;
  EXPECT_TRUE(fs::is_regular_file(dir + "/part/member_2_2/result.json"));
  EXPECT_FALSE(fs::exists(dir + "/part/member_1_1"));
  EXPECT_FALSE(fs::exists(dir + "/part/summary.csv"));
  EXPECT_THAT(run({"solve", dir + "/p.yaml", "--members", "2:3"}).err,
              HasSubstr("--members 2:3: the sweep has 2 members"));
  EXPECT_THAT(run({"solve", dir + "/p.yaml", "--members", "2"}).err,
              HasSubstr("--members needs FIRST:LAST"));
  EXPECT_THAT(run({"solve", problem("brachistochrone.yaml"), "-j", "2"}).err,
              HasSubstr("-j runs the members of a sweep in parallel;"));
}

TEST(CliShuttle, TheShuttleFilesCheck) {
  // Only validation and the derivatives at the guess (or the seed); the family's file is solved
  // below, the other shuttle solves are the library's tests.
  for (const char* f : {"min_energy", "table1", "table1_direct", "min_time", "min_time_seeded",
                        "min_time_paper_route"}) {
    const CliRun r = run({"check", problem(std::string("shuttle/") + f + ".yaml"), "-q"});
    EXPECT_EQ(r.code, 0) << f << "\n" << r.out << r.err;
    EXPECT_EQ(r.out, "check passed\n") << f;
  }
}

// The main job as the README's first command runs it: the minimum-time route to its optimum, and
// the figures of the paper's Figs. 4 to 7 (wall distance, torques, states, Hamiltonian), each
// panel with its curve. The optimum is 83.8234502591 s in 434 iterations with OpenBLAS's kernels
// for AVX2, AVX-512, AVX and SSE3 and with reference BLAS.
TEST(CliShuttle, MainJobWritesThePapersFigures) {
  const std::string dir = temp_dir("main_job");
  const CliRun r = run({"solve", problem("shuttle/min_time.yaml"), "-o", dir, "-q"});
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NEAR(json_number(dir + "/result.json", {"objective"}) / 83.8234502591, 1.0, 1e-4);
  // The counts of factorising ahead are the last refinement round's (30 predicted, 27 used).
  EXPECT_GE(json_number(dir + "/result.json", {"solver", "kkt_forecast", "used"}), 10);
  const auto curves = [](const std::string& svg) {
    int n = 0;
    for (std::size_t at = svg.find("stroke-width=\"1.5\""); at != std::string::npos;
         at = svg.find("stroke-width=\"1.5\"", at + 1)) {
      ++n;
    }
    return n;
  };
  const struct {
    const char* file;
    std::vector<std::string> panels;
  } figures[] = {{"path.svg", {"path.wall"}},
                 {"controls.svg", {"u1", "u2", "u3"}},
                 {"states.svg",
                  {"phi1", "phi2", "phi3", "q1", "q2", "q3", "phi1_dot", "phi2_dot", "phi3_dot",
                   "q1_dot", "q2_dot", "q3_dot"}},
                 {"hamiltonian.svg", {"hamiltonian"}}};
  for (const auto& f : figures) {
    const std::string svg = read_text(dir + "/" + f.file);
    for (const std::string& panel : f.panels) {
      EXPECT_THAT(svg, HasSubstr(">" + panel + "</text>")) << f.file;
    }
    EXPECT_EQ(curves(svg), static_cast<int>(f.panels.size())) << f.file;
  }
}

// Table 1 as the shipped file runs it: the first member by continuation (energy without the wall,
// then with it), the others at the wall stage from the secant through the two members before. The
// references are this route's optima (a regression check; table1_direct.yaml's route reaches
// another branch, tested in test_shuttle_problems).
TEST(CliShuttle, Table1FileReachesTheStoredOptima) {
  const std::string dir = temp_dir("table1");
  const CliRun r = run({"solve", problem("shuttle/table1.yaml"), "-o", dir, "--no-plots"});
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_THAT(r.out, HasSubstr("11 of 11 members solved"));
  EXPECT_THAT(r.err, HasSubstr("member 3/11: q3_initial = 2.202, from the secant through members "
                               "1 and 2 at stage 'wall'"));
  const auto& reference = dcol::test::kTable1ContinuationOptima;
  const YAML::Node summary = YAML::LoadFile(dir + "/summary.json");
  ASSERT_EQ(summary["members"].size(), 11u);
  for (std::size_t k = 0; k < 11; ++k) {
    const YAML::Node m = summary["members"][k];
    EXPECT_EQ(m["status"].as<std::string>(), "solved");
    EXPECT_NEAR(m["objective"].as<double>() / reference[k], 1.0, 1e-6) << "member " << k + 1;
    // The first member runs both stages; the others the wall stage only.
    const YAML::Node continuation =
        YAML::LoadFile(dir + "/" + m["folder"].as<std::string>() + "/result.json")["continuation"];
    const YAML::Node stages = continuation["stages"];
    // Where each member's route started: the guess, the neighbour, then secants.
    EXPECT_EQ(continuation["start"].as<std::string>(),
              k == 0   ? std::string("the problem's guess")
              : k == 1 ? std::string("a neighbour's solution")
                       : "the secant through members " + std::to_string(k - 1) + " and " +
                             std::to_string(k))
        << "member " << k + 1;
    ASSERT_EQ(stages.size(), k == 0 ? 2u : 1u) << "member " << k + 1;
    EXPECT_EQ(stages[stages.size() - 1]["name"].as<std::string>(), "wall");
    // The free-space stage has no wall rows, so their multipliers start at 0, and the record
    // says so; a secant start has every multiplier.
    const YAML::Node wall = stages[stages.size() - 1];
    EXPECT_EQ(wall["start"].as<std::string>(), "values and multipliers") << "member " << k + 1;
    if (k == 0) {
      EXPECT_THAT(wall["start_note"].as<std::string>(),
                  HasSubstr("phase 0: the path-constraint multipliers start at 0"));
    } else {
      EXPECT_FALSE(wall["start_note"]) << "member " << k + 1;
    }
    // The wall stage's barrier start is the file's for the first member, the neighbour
    // options' for the others.
    const YAML::Node ipopt = YAML::LoadFile(dir + "/" + m["folder"].as<std::string>() +
                                            "/result.json")["solver"]["ipopt"];
    EXPECT_EQ(ipopt["mu_init"].as<double>(), k == 0 ? 1e-3 : 1e-8) << "member " << k + 1;
  }
}

// ---- check ----------------------------------------------------------------------------------

TEST(CliCheck, PrintsTheSizeAndPassesOnExactDerivatives) {
  const CliRun r = run({"check", problem("expressions/brachistochrone.yaml"), "--intervals", "5"});
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  // 6 nodes and 5 midpoints of (3 states, 1 control), plus tf; 5 intervals of 3 Simpson and 3
  // interpolation defects (the boundary values are variable bounds).
  EXPECT_THAT(r.out, HasSubstr("NLP: 45 variables, 30 constraints"));
  EXPECT_THAT(r.out, HasSubstr("  Jacobian: "));
  EXPECT_THAT(r.out, HasSubstr(" nonzeros, density "));
  EXPECT_THAT(r.out, HasSubstr("  Hessian (lower triangle): "));
  EXPECT_THAT(r.out, HasSubstr("(45 of 45 columns)"));
  EXPECT_THAT(r.out, HasSubstr("  Jacobian: largest error "));
  EXPECT_THAT(r.out, HasSubstr("d [phase 'slide', "));
  EXPECT_THAT(r.out, HasSubstr("check passed"));
  const CliRun q = run({"check", problem("examples/cart_pole.yaml"), "-q"});
  EXPECT_EQ(q.code, 0);
  EXPECT_EQ(q.out, "check passed\n");
}

// A double integrator whose dynamics report d(v')/du = 0.5 instead of 1.
class WrongJacobian final : public dcol::ad::FunctionImpl {
 public:
  WrongJacobian() : FunctionImpl("wrong double integrator", 4, 2) {
    jacobian_pattern_ = {{0, 1}, {1, 2}};
  }
  std::unique_ptr<dcol::ad::FunctionWorkspace> make_workspace() const override {
    return std::make_unique<dcol::ad::FunctionWorkspace>();
  }
  void eval(dcol::ad::FunctionWorkspace&, const double* z, double* out) const override {
    out[0] = z[1];
    out[1] = z[2];
  }
  void jacobian(dcol::ad::FunctionWorkspace& ws, const double* z, double* out,
                double* jac) const override {
    eval(ws, z, out);
    jac[0] = 1.0;
    jac[1] = 0.5;
  }
  void hessian(dcol::ad::FunctionWorkspace&, const double*, const double*, double*) const override {
  }
};

TEST(CliCheck, FailsAndNamesTheEntryWhenADerivativeIsWrong) {
  dcol::io::BuiltinModel m;
  m.name = "test_wrong_jacobian";
  m.make = [](const dcol::io::ModelArguments&) {
    dcol::ocp::Problem p = dcol::models::double_integrator_min_energy();
    p.phase(0).set_dynamics(dcol::ad::VectorFunction(std::make_shared<WrongJacobian>()));
    return p;
  };
  auto& registry = dcol::io::ModelRegistry::builtin();
  if (registry.find(m.name) == nullptr) registry.add(m);
  const std::string dir = temp_dir("wrong");
  write_text(dir + "/p.yaml", "model: test_wrong_jacobian\ngrid: {intervals: 3}\n");
  const CliRun r = run({"check", dir + "/p.yaml", "--worst", "2"});
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("check FAILED"));
  // The defect of v on an interval of width 1/3 has d/du_mid = -(1/3)(4/6) f_u: -2/9 with the
  // true f_u = 1, -1/9 with the wrong 0.5; the error is relative to max(1, |entry|).
  EXPECT_THAT(r.out, HasSubstr("  Jacobian: largest error 0.111  > threshold 1e-06"));
  EXPECT_THAT(r.out, HasSubstr("collocation defect of state 'v' on interval 0] / d phase 'motion' "
                               "control 'u' at the midpoint of interval 0: exact -0.1111111111, "
                               "difference -0.2222222222"));
  // The gradient is right: the objective does not involve the dynamics.
  EXPECT_THAT(r.out, HasSubstr("  gradient: largest error "));
  EXPECT_THAT(r.out, Not(HasSubstr("gradient: largest error 0.5")));
}

// A double integrator with x' = v + v^2 / 4, whose Hessian is wrong: either the value of
// d2(x')/dv2 is half the true 1/2, or the entry is missing from the pattern.
class WrongHessian final : public dcol::ad::FunctionImpl {
 public:
  explicit WrongHessian(bool in_pattern) : FunctionImpl("wrong curvature", 4, 2) {
    jacobian_pattern_ = {{0, 1}, {1, 2}};
    if (in_pattern) hessian_pattern_ = {{1, 1}};
  }
  std::unique_ptr<dcol::ad::FunctionWorkspace> make_workspace() const override {
    return std::make_unique<dcol::ad::FunctionWorkspace>();
  }
  void eval(dcol::ad::FunctionWorkspace&, const double* z, double* out) const override {
    out[0] = z[1] + 0.25 * z[1] * z[1];
    out[1] = z[2];
  }
  void jacobian(dcol::ad::FunctionWorkspace& ws, const double* z, double* out,
                double* jac) const override {
    eval(ws, z, out);
    jac[0] = 1.0 + 0.5 * z[1];
    jac[1] = 1.0;
  }
  void hessian(dcol::ad::FunctionWorkspace&, const double*, const double* weights,
               double* hess) const override {
    if (!hessian_pattern_.empty()) hess[0] = 0.25 * weights[0];
  }
};

TEST(CliCheck, FailsOnAWrongHessianValueAndOnAHessianEntryOutsideThePattern) {
  for (const bool in_pattern : {true, false}) {
    SCOPED_TRACE(in_pattern ? "wrong value" : "missing entry");
    dcol::io::BuiltinModel m;
    m.name = in_pattern ? "test_wrong_hessian_value" : "test_wrong_hessian_pattern";
    m.make = [in_pattern](const dcol::io::ModelArguments&) {
      dcol::ocp::Problem p = dcol::models::double_integrator_min_energy();
      p.phase(0).set_dynamics(dcol::ad::VectorFunction(std::make_shared<WrongHessian>(in_pattern)));
      return p;
    };
    auto& registry = dcol::io::ModelRegistry::builtin();
    if (registry.find(m.name) == nullptr) registry.add(m);
    const std::string dir = temp_dir(m.name);
    write_text(dir + "/p.yaml", "model: " + m.name + "\ngrid: {intervals: 3}\n");
    const CliRun r = run({"check", dir + "/p.yaml", "--worst", "1"});
    EXPECT_EQ(r.code, 1) << r.out << r.err;
    EXPECT_THAT(r.out, HasSubstr("check FAILED"));
    EXPECT_THAT(r.out, HasSubstr("  Jacobian: largest error "));
    EXPECT_THAT(r.out, testing::ContainsRegex("\n  Jacobian: largest error [-+.e0-9]+\n"));
    EXPECT_THAT(r.out, HasSubstr("  Hessian: largest error "));
    EXPECT_THAT(r.out, HasSubstr("> threshold 1e-06\n    "));
    EXPECT_THAT(r.out, HasSubstr("d2 L / d phase 'motion' state 'v' at "));
    if (in_pattern) {
      EXPECT_THAT(r.out, Not(HasSubstr("(outside the pattern)")));
    } else {
      EXPECT_THAT(r.out, HasSubstr("exact 0, difference "));
      EXPECT_THAT(r.out, HasSubstr("(outside the pattern)"));
    }
  }
}

TEST(CliCheck, ReportsEvaluationFailuresAtTheGuess) {
  const std::string dir = temp_dir("checknan");
  write_text(dir + "/p.yaml", R"(phases:
  - name: p
    states: [x]
    controls: [u]
    dynamics: {x: log(u - 5)}
    time: {final: 1}
)");
  const CliRun r = run({"check", dir + "/p.yaml"});
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.err, HasSubstr("the NLP cannot be evaluated at the initial guess"));
  EXPECT_THAT(r.err, HasSubstr(dir + "/p.yaml:5:19: phase 'p' dynamics of 'x' is not finite"));
  EXPECT_THAT(r.err, HasSubstr("output 'phase 'p' dynamics of 'x'' is nan: log(-5) at column 1"));
}

// ---- plot and simulate ----------------------------------------------------------------------

TEST(CliPlot, RemakesThePlotsOfAResult) {
  const std::string dir = temp_dir("plot");
  ASSERT_EQ(run({"solve", problem("two_phase_min_time.yaml"), "-o", dir, "-q", "--no-plots"}).code,
            0);
  EXPECT_FALSE(fs::exists(dir + "/states.svg"));
  const CliRun svg = run({"plot", dir});
  ASSERT_EQ(svg.code, 0) << svg.err;
  EXPECT_THAT(svg.out, HasSubstr(dir + "/states.svg"));
  // One curve per phase, named in the legend.
  EXPECT_THAT(read_text(dir + "/states.svg"), HasSubstr(">brake</text>"));
  const CliRun r = run({"plot", dir, "-o", dir + "/png", "--plot-format", "png"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr(dir + "/png/states.png"));
  for (const char* f : {"states.png", "controls.png", "plots.gp"}) {
    EXPECT_TRUE(fs::is_regular_file(dir + "/png/" + f)) << f;
  }
  // One curve per phase.
  EXPECT_THAT(read_text(dir + "/png/plots.gp"), HasSubstr("title \"brake\""));
  EXPECT_GT(fs::file_size(dir + "/png/states.png"), 1000u);
  const CliRun bad = run({"plot", temp_dir("empty")});
  EXPECT_EQ(bad.code, 2);
  EXPECT_THAT(bad.err, HasSubstr("not a result folder"));
  // A damaged table: named at its row and column, no images.
  const std::string damaged = temp_dir("plot_damaged");
  fs::copy(dir + "/result.json", damaged + "/result.json");
  std::string csv = read_text(dir + "/trajectory.csv");
  const std::size_t third = csv.find('\n', csv.find('\n') + 1) + 1;
  csv.replace(csv.find(',', csv.find(',', third) + 1) + 1, 1, "x");
  write_text(damaged + "/trajectory.csv", csv);
  const CliRun broken = run({"plot", damaged});
  EXPECT_EQ(broken.code, 1);
  EXPECT_THAT(broken.err, HasSubstr(damaged + "/trajectory.csv:3: '"));
  EXPECT_THAT(broken.err, HasSubstr("' in column 'x' is not a number"));
  EXPECT_FALSE(fs::exists(damaged + "/states.svg"));
  // gnuplot would skip the cell; the table is checked before either format.
  const CliRun broken_png = run({"plot", damaged, "--plot-format", "png"});
  EXPECT_EQ(broken_png.code, 1);
  EXPECT_THAT(broken_png.err, HasSubstr("' in column 'x' is not a number"));
  write_text(damaged + "/trajectory.csv", csv.substr(0, third) + "accelerate,0\n");
  EXPECT_THAT(run({"plot", damaged}).err,
              HasSubstr("trajectory.csv:3: 2 cells where the header has 8"));
  // A header alone is no table, in either format.
  write_text(damaged + "/trajectory.csv", csv.substr(0, csv.find('\n') + 1));
  for (const char* format : {"svg", "png"}) {
    const CliRun empty = run({"plot", damaged, "--plot-format", format});
    EXPECT_EQ(empty.code, 1) << format;
    EXPECT_THAT(empty.err, HasSubstr("the trajectory table has no rows")) << format;
  }
  // Windows line endings, blank lines and spaces around the cells are read as the table.
  std::string crlf;
  for (const char c : read_text(dir + "/trajectory.csv"))
    crlf += c == '\n' ? std::string(" \r\n") : std::string(1, c);
  write_text(damaged + "/trajectory.csv", crlf + "\r\n");
  const CliRun windows = run({"plot", damaged});
  EXPECT_EQ(windows.code, 0) << windows.err;
  EXPECT_EQ(read_text(damaged + "/states.svg"), read_text(dir + "/states.svg"));
  // gnuplot reads the file itself: such a table is refused for PNG, with the row.
  const CliRun windows_png = run({"plot", damaged, "--plot-format", "png"});
  EXPECT_EQ(windows_png.code, 1);
  EXPECT_THAT(windows_png.err, HasSubstr("trajectory.csv:2: spaces or a carriage return"));
}

TEST(CliSimulate, FollowsTheCollocatedStates) {
  const std::string dir = temp_dir("simulate");
  ASSERT_EQ(
      run({"solve", problem("expressions/brachistochrone.yaml"), "-o", dir, "-q", "--no-plots"})
          .code,
      0);
  const CliRun r = run({"simulate", dir});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("phase slide: integrated from t = 0 to 1.772453"));
  EXPECT_THAT(r.out, HasSubstr("largest deviation of y: "));
  const std::string csv = read_text(dir + "/simulation.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "phase,t,x,y,v,dev.x,dev.y,dev.v");
  // Hermite-Simpson on 40 intervals: the simulated slide stays within 1e-6 of the collocation.
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  double worst = 0.0;
  int rows = 0;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::istringstream cells(line.substr(line.find(',') + 1));
    for (std::string c; std::getline(cells, c, ',');) v.push_back(std::stod(c));
    for (int i = 4; i < 7; ++i) worst = std::max(worst, std::abs(v[i]));
    ++rows;
  }
  EXPECT_EQ(rows, 401);
  EXPECT_LT(worst, 1e-6);
  EXPECT_GT(worst, 0.0);
  EXPECT_EQ(run({"simulate", temp_dir("nothing")}).code, 2);
}

// ---- The binary -----------------------------------------------------------------------------

int exit_code(const std::string& command) {
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(CliBinary, ASweepInParallelFromTheBinary) {
  const std::string dir = temp_dir("binary_sweep");
  write_text(dir + "/p.yaml",
             "model: brachistochrone\ngrid: {intervals: 20}\n"
             "sweep: {argument: g, values: [1, 2, 4]}\n");
  EXPECT_EQ(exit_code(kBinary + " solve " + dir + "/p.yaml -o " + dir +
                      "/out -j 3 -q --no-plots "
                      "> " +
                      dir + "/out.txt"),
            0);
  EXPECT_THAT(read_text(dir + "/out.txt"), HasSubstr("3 of 3 members solved"));
  EXPECT_TRUE(fs::is_regular_file(dir + "/out/summary.json"));
  EXPECT_TRUE(fs::is_regular_file(dir + "/out/chunk_3.log"));
}

TEST(CliBinary, ExitCodes) {
  ASSERT_TRUE(fs::is_regular_file(kBinary)) << kBinary;
  const std::string dir = temp_dir("binary");
  EXPECT_EQ(exit_code(kBinary + " --version > " + dir + "/v.txt"), 0);
  EXPECT_EQ(read_text(dir + "/v.txt"), std::string("dcol ") + dcol::kVersion + "\n");
  EXPECT_EQ(exit_code(kBinary + " solve " + problem("double_integrator_min_time.yaml") + " -o " +
                      dir + "/ok -q --no-plots > /dev/null"),
            0);
  EXPECT_EQ(exit_code(kBinary + " solve " + problem("double_integrator_min_time.yaml") + " -o " +
                      dir + "/short -q --no-plots --max-iterations 1 > /dev/null"),
            1);
  write_text(dir + "/bad.yaml", "model: nothing\n");
  EXPECT_EQ(exit_code(kBinary + " solve " + dir + "/bad.yaml 2> " + dir + "/err.txt"), 2);
  EXPECT_THAT(read_text(dir + "/err.txt"), HasSubstr("bad.yaml:1:8: unknown built-in model"));
  EXPECT_EQ(exit_code(kBinary + " frobnicate 2> /dev/null"), 2);
}

}  // namespace
