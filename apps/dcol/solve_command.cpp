// dcol solve: parse, apply overrides, run the route (stages, refinement) with progress on stderr,
// write the result folder; files with a sweep go to sweep_command.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "commands.hpp"
#include "dcol/core/error.hpp"
#include "dcol/core/thread_pool.hpp"
#include "dcol/solution/report.hpp"
#include "output.hpp"
#include "route.hpp"

namespace dcol::cli {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

void describe_stage(const io::StageFile& stage, std::ostream& err) {
  const ocp::Problem& p = stage.problem;
  for (int i = 0; i < p.num_phases(); ++i) {
    const ocp::Phase& ph = p.phase(i);
    const auto& g = stage.solve.grids[i];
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
  const nlp::SolverOptions& s = stage.solve.solver;
  err << "  solver: tolerance " << format_number(s.tolerance) << ", at most " << s.max_iterations
      << " iterations, " << (s.exact_hessian ? "exact" : "limited-memory") << " Hessian, "
      << nlp::to_string(s.linear_solver)
      << (s.factorise_ahead && s.linear_solver == nlp::LinearSolver::kLdlt ? " (factorising ahead)"
                                                                           : "");
  for (const auto& [name, value] : s.ipopt) {
    err << ", " << name << " = ";
    std::visit([&err](const auto& v) { err << v; }, value);
  }
  err << "\n";
  if (stage.refinement) {
    const refine::RefinementOptions& r = *stage.refinement;
    err << "  refinement: tolerance " << format_number(r.tolerance) << " ("
        << (r.criterion == refine::Criterion::kRelativeError ? "relative" : "defect")
        << "), at most " << r.max_rounds << " rounds and " << r.max_intervals << " intervals\n";
  }
}

void describe(const io::ProblemFile& file, std::ostream& err) {
  const ocp::Problem& p = file.problem;
  err << "problem '" << file.name << "' ("
      << (file.builtin.empty() ? "expressions" : "built-in model " + file.builtin) << "), "
      << p.num_phases() << (p.num_phases() == 1 ? " phase" : " phases") << ", "
      << p.num_parameters() << " parameters";
  if (file.continuation) err << ", " << file.stages.size() << " continuation stages";
  err << "\n";
  for (const io::StageFile& stage : file.stages) {
    if (file.continuation) {
      err << " stage '" << stage.name << "' ("
          << (stage.builtin.empty() ? "expressions" : "built-in model " + stage.builtin) << ")"
          << (stage.warm_start_multipliers ? "" : ", without the previous multipliers") << "\n";
    }
    describe_stage(stage, err);
  }
  if (!file.start_path.empty()) {
    err << "  guess: from " << file.start_path << (file.start_multipliers ? "" : " (values only)")
        << "\n";
  }
  if (file.seed) err << "  guess: from the seeder of model " << file.stages.front().builtin << "\n";
}

}  // namespace

RouteRun solve_and_write(const io::ProblemFile& file, const solution::Solution* start,
                         const Progress& progress, OutputRequest request) {
  RouteRun run;
  const std::string origin = request.member && request.member->secant_from > 0
                                 ? secant_origin(*request.member)
                                 : std::string("a neighbour's solution");
  try {
    run.route = run_route(file, start, origin, progress);
  } catch (const InputError& e) {
    throw InputError(locate_solver_error(file, e.what()));
  }
  if (!run.route.evaluation_error.empty()) {
    const io::StageFile& stage = file.stages[static_cast<std::size_t>(run.route.failed_stage)];
    const auto why = io::explain_non_finite(stage.expressions, run.route.evaluation_error);
    run.diagnosis = why ? *why : std::string();
    run.code = kNotSolved;
    return run;
  }
  const solution::Solution& solution = run.route.final_solution();
  if (solution.status == nlp::SolveStatus::kEvaluationError) {
    const io::StageFile& stage = file.stages[static_cast<std::size_t>(run.route.last_stage())];
    const auto why = io::explain_non_finite(stage.expressions, solution.message);
    run.diagnosis = why ? *why : std::string();
  }
  run.code = run.route.succeeded() ? kSolved : kNotSolved;
  request.route = &run.route;
  request.diagnosis = run.diagnosis;
  request.exit_code = run.code;
  if (request.member) request.member->iterations = run.route.result.total_iterations();
  run.report = write_outputs(file, solution, request);
  run.written = true;
  return run;
}

int solve_command(const SolveArgs& given, std::ostream& out, std::ostream& err) {
  const auto t_start = Clock::now();
  // Unless told otherwise, the cores are shared among the processes of a sweep.
  SolveArgs args = given;
  if (!args.overrides.threads) {
    args.overrides.threads = std::max(1, ThreadPool::resolve(0) / std::max(1, args.jobs));
  }
  io::ProblemFile file = io::load_problem_file(args.file);
  apply_overrides(args.overrides, file);
  check_solver_options(file);
  if (file.sweep) return sweep_command(args, file, out, err);
  if (args.jobs > 1) {
    throw UsageError("-j runs the members of a sweep in parallel; " + args.file +
                     " has no 'sweep'");
  }
  if (args.first_member > 0) throw UsageError("--members needs a file with 'sweep'");
  const double parse_seconds = seconds_since(t_start);
  if (args.verbosity.verbose) describe(file, err);

  Progress progress;
  progress.err = args.verbosity.quiet ? nullptr : &err;
  OutputRequest request;
  request.folder = args.output.empty() ? file.output.folder : args.output;
  if (!args.output.empty()) file.key_locations.erase("output.folder");
  request.plots = !args.no_plots;
  request.plot_format = chosen_plot_format(args.plot_format, file.output.plot_format);
  request.parse_seconds = parse_seconds;
  request.started = t_start;
  const RouteRun run = solve_and_write(file, nullptr, progress, request);
  const RouteOutcome& route = run.route;
  if (!run.written) {
    const std::string stage = file.continuation
                                  ? "stage '" + file.stages[route.failed_stage].name + "': "
                                  : std::string();
    err << file.path << ": " << stage << "evaluation error: " << route.evaluation_error << "\n";
    if (!run.diagnosis.empty()) err << "  " << run.diagnosis << "\n";
    return kNotSolved;
  }

  const solution::Solution& solution = route.final_solution();
  const std::string status = nlp::to_string(solution.status);
  const bool refined = !route.result.stages.back().refinement.empty();
  const double seconds = file.continuation || refined
                             ? route.result.total_seconds()
                             : solution.setup_seconds + solution.wall_seconds;
  out << file.name << ": " << (route.succeeded() ? "solved" : "NOT solved") << " (" << status
      << "), objective " << format_number(solution.objective, 12) << " after "
      << route.result.total_iterations() << " iterations in " << format_number(seconds, 3)
      << " s\n";
  if (file.continuation) {
    for (std::size_t i = 0; i < file.stages.size(); ++i) {
      out << "  stage " << file.stages[i].name << ": ";
      if (i >= route.result.stages.size()) {
        out << "not run\n";
        continue;
      }
      const StageResult& r = route.result.stages[i];
      out << nlp::to_string(r.solution.status) << ", objective "
          << format_number(r.solution.objective, 12) << ", " << stage_iterations(r)
          << " iterations";
      if (!r.refinement.empty()) {
        out << " in " << r.refinement.size() << " refinement rounds (" << r.refinement_stop << ")";
      }
      out << ", " << format_number(r.seconds, 3) << " s\n";
      if (!r.start_note().empty()) out << "    multipliers: " << r.start_note() << "\n";
    }
    if (!route.succeeded()) out << "  " << route.result.message << "\n";
  } else if (refined) {
    const StageResult& r = route.result.stages.back();
    int intervals = 0;
    for (const auto& ph : r.solution.phases) intervals += ph.intervals();
    out << "  refinement: " << r.refinement_stop << " after " << r.refinement.size()
        << (r.refinement.size() == 1 ? " round" : " rounds") << ", " << intervals << " intervals\n";
  }
  if (!file.continuation && !route.result.stages.empty() &&
      !route.result.stages.front().start_note().empty()) {
    out << "  multipliers: " << route.result.stages.front().start_note() << "\n";
  }
  if (!solution.succeeded() && solution.message != status) {
    out << "  " << solution.message << "\n";
  }
  if (!solution.succeeded() && !solution.worst_violations.empty()) {
    out << "  largest constraint violations at the last point:\n";
    for (const solution::ConstraintViolation& v : solution.worst_violations) {
      out << "    " << format_number(v.violation, 3) << "  " << v.row << "\n";
    }
  }
  if (!run.diagnosis.empty()) out << "  " << run.diagnosis << "\n";
  const io::StageFile* last_stage =
      file.continuation && !file.stages.empty()
          ? &file.stages[std::min(route.result.stages.size(), file.stages.size()) - 1]
          : nullptr;
  const ocp::Problem& problem = last_stage != nullptr ? last_stage->problem : file.problem;
  if (problem.num_phases() == static_cast<int>(solution.phases.size())) {
    const solution::Report report = solution::make_report(problem, solution);
    for (const auto& ph : report.phases) {
      out << "  phase " << ph.name << ": t0 = " << format_number(ph.t0, 12)
          << ", tf = " << format_number(ph.tf, 12) << ", " << ph.points << " grid points\n";
      for (const auto& a : ph.active) {
        out << "    " << a.constraint << " active on";
        for (const auto& [from, to] : a.intervals) {
          out << " [" << format_number(from, 4) << ", " << format_number(to, 4) << "]";
        }
        out << "\n";
        for (std::size_t k = 0; k < a.intervals.size(); ++k) {
          out << "      controls there (mean, range):";
          for (const auto& c : a.controls[k]) {
            out << " " << c.control << " " << format_number(c.mean, 4) << " ["
                << format_number(c.min, 4) << ", " << format_number(c.max, 4) << "]";
          }
          out << "\n";
        }
      }
      if (!ph.control_at_bound.empty()) {
        out << "    share of time at a bound:";
        for (const auto& [name, share] : ph.control_at_bound) {
          out << " " << name << " " << format_number(100.0 * share, 3) << " %";
        }
        out << "\n";
      }
      out << "    at tf:";
      for (const auto& [name, v] : ph.final_state) out << " " << name << " " << format_number(v, 4);
      out << "\n    largest |value|:";
      for (const auto& [name, v] : ph.max_abs_state)
        out << " " << name << " " << format_number(v, 4);
      out << "\n";
      if (ph.hamiltonian.not_finite > 0) {
        out << "    Hamiltonian: not finite at " << ph.hamiltonian.not_finite << " of "
            << ph.hamiltonian.points << " grid points\n";
      } else if (ph.hamiltonian.points > 0) {
        out << "    Hamiltonian: mean " << format_number(ph.hamiltonian.mean, 6) << ", spread "
            << format_number(ph.hamiltonian.spread, 3) << "\n";
      }
    }
  }
  const solution::SimulationCheck& sim = solution.simulation;
  if (sim.done) {
    if (!sim.integrated) out << "  simulation: failed, " << sim.message << "\n";
    if (sim.integrated || !sim.state.empty()) {
      out << "  simulation" << (sim.integrated ? "" : " up to there")
          << ": largest state deviation " << format_number(sim.max_deviation, 3);
      if (!sim.state.empty()) {
        out << " (";
        if (solution.phases.size() > 1) out << "phase " << solution.phases[sim.phase].name << ", ";
        out << sim.state << " at t = " << format_number(sim.time, 4) << ")";
      }
      if (sim.integrated) out << ", at the end " << format_number(sim.final_deviation, 3);
      out << "\n";
    }
  }
  for (Index i = 0; i < solution.parameters.size(); ++i) {
    out << "  parameter " << solution.parameter_names[static_cast<std::size_t>(i)] << " = "
        << format_number(solution.parameters[i], 12) << "\n";
  }
  out << "results in " << run.report.folder << ":";
  for (const std::string& f : run.report.files) out << " " << f;
  out << "\n";
  if (!args.verbosity.quiet) {
    for (const std::string& note : run.report.notes) err << note << "\n";
  }
  for (const std::string& warning : run.report.warnings) err << warning << "\n";
  return run.code;
}

}  // namespace dcol::cli
