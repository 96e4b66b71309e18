// dcol solve: parse, apply overrides, solve with progress on stderr, write the result folder.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "commands.hpp"
#include "dcol/core/error.hpp"
#include "dcol/core/version.hpp"
#include "dcol/io/result_file.hpp"
#include "dcol/io/trajectory_table.hpp"
#include "dcol/solve.hpp"
#include "output.hpp"
#include "plot.hpp"

namespace dcol::cli {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// An InputError from the solver, with the file position of the option it concerns when the
// message names one from the file.
std::string locate_solver_error(const io::ProblemFile& file, const std::string& message) {
  for (const auto& [key, where] : file.key_locations) {
    const std::string prefix = "solver.ipopt.";
    if (key.rfind(prefix, 0) != 0) continue;
    if (message.find("option '" + key.substr(prefix.size()) + "'") != std::string::npos) {
      return where.str() + ": " + message;
    }
  }
  if (message.find("Ipopt rejected option") != std::string::npos) {
    return "--ipopt: " + message;
  }
  return file.path + ": " + message;
}

void describe(const io::ProblemFile& file, std::ostream& err) {
  const ocp::Problem& p = file.problem;
  err << "problem '" << file.name << "' ("
      << (file.builtin.empty() ? "expressions" : "built-in model " + file.builtin) << "), "
      << p.num_phases() << (p.num_phases() == 1 ? " phase" : " phases") << ", "
      << p.num_parameters() << " parameters\n";
  for (int i = 0; i < p.num_phases(); ++i) {
    const ocp::Phase& ph = p.phase(i);
    const auto& g = file.solve.grids[i];
    err << "  phase '" << ph.name() << "': " << ph.num_states() << " states, " << ph.num_controls()
        << " controls, " << ph.path_constraints().size() << " path constraints, "
        << transcription::to_string(g.scheme) << " on " << g.mesh.intervals() << " intervals, t0 "
        << (ph.initial_time().fixed() ? format_number(ph.initial_time().lower)
                                      : "free in [" + format_number(ph.initial_time().lower) +
                                            ", " + format_number(ph.initial_time().upper) + "]")
        << ", tf "
        << (ph.final_time().fixed() ? format_number(ph.final_time().lower)
                                    : "free in [" + format_number(ph.final_time().lower) + ", " +
                                          format_number(ph.final_time().upper) + "]")
        << "\n";
  }
  const nlp::SolverOptions& s = file.solve.solver;
  err << "  solver: tolerance " << format_number(s.tolerance) << ", at most " << s.max_iterations
      << " iterations, " << (s.exact_hessian ? "exact" : "limited-memory") << " Hessian";
  for (const auto& [name, value] : s.ipopt) {
    err << ", " << name << " = ";
    std::visit([&err](const auto& v) { err << v; }, value);
  }
  err << "\n";
  if (!file.start_path.empty()) err << "  guess: from " << file.start_path << "\n";
}

}  // namespace

int solve_command(const SolveArgs& args, std::ostream& out, std::ostream& err) {
  const auto t_start = Clock::now();
  io::ProblemFile file = io::load_problem_file(args.file);
  apply_overrides(args.overrides, file);
  const double parse_seconds = seconds_since(t_start);
  if (args.verbosity.verbose) describe(file, err);

  SolveOptions options = file.solve;
  if (!args.verbosity.quiet) {
    auto printed = std::make_shared<bool>(false);
    options.callback = [&err, printed](const nlp::IterationInfo& i) {
      char line[120];
      if (!*printed) {
        err << " iter      objective    inf_pr    inf_du        mu\n";
        *printed = true;
      }
      std::snprintf(line, sizeof line, "%5d%c %14.7e %9.2e %9.2e %9.2e\n", i.iteration,
                    i.restoration ? 'r' : ' ', i.objective, i.primal_infeasibility,
                    i.dual_infeasibility, i.mu);
      err << line << std::flush;
      return true;
    };
  }

  solution::Solution solution;
  try {
    solution = file.start ? dcol::solve(file.problem, options, *file.start)
                          : dcol::solve(file.problem, options);
  } catch (const EvaluationError& e) {
    err << file.path << ": evaluation error: " << e.what() << "\n";
    const auto why = io::explain_non_finite(file.expressions, e.what());
    if (why) err << "  " << *why << "\n";
    return kNotSolved;
  } catch (const InputError& e) {
    throw InputError(locate_solver_error(file, e.what()));
  }
  std::string diagnosis;
  if (solution.status == nlp::SolveStatus::kEvaluationError) {
    const auto why = io::explain_non_finite(file.expressions, solution.message);
    diagnosis = why ? *why : std::string();
  }
  const int code = solution.succeeded() ? kSolved : kNotSolved;

  OutputRequest request;
  request.folder = args.output.empty() ? file.output.folder : args.output;
  if (!args.output.empty()) file.key_locations.erase("output.folder");
  request.plots = !args.no_plots;
  request.parse_seconds = parse_seconds;
  request.started = t_start;
  request.diagnosis = diagnosis;
  request.exit_code = code;
  const OutputReport written = write_outputs(file, solution, request);

  const std::string status = nlp::to_string(solution.status);
  out << file.name << ": " << (solution.succeeded() ? "solved" : "NOT solved") << " (" << status
      << "), objective " << format_number(solution.objective, 12) << " after "
      << solution.iterations << " iterations in "
      << format_number(solution.setup_seconds + solution.wall_seconds, 3) << " s\n";
  if (!solution.succeeded() && solution.message != status) {
    out << "  " << solution.message << "\n";
  }
  if (!diagnosis.empty()) out << "  " << diagnosis << "\n";
  for (const auto& ph : solution.phases) {
    out << "  phase " << ph.name << ": t0 = " << format_number(ph.t0, 12)
        << ", tf = " << format_number(ph.tf, 12) << "\n";
  }
  for (Index i = 0; i < solution.parameters.size(); ++i) {
    out << "  parameter " << solution.parameter_names[static_cast<std::size_t>(i)] << " = "
        << format_number(solution.parameters[i], 12) << "\n";
  }
  out << "results in " << written.folder << ":";
  for (const std::string& f : written.files) out << " " << f;
  out << "\n";
  for (const std::string& note : written.notes) {
    if (!args.verbosity.quiet || note.rfind("gnuplot", 0) == 0) err << note << "\n";
  }
  return code;
}

}  // namespace dcol::cli
