#include "route.hpp"

#include <algorithm>
#include <cstdio>

#include "commands.hpp"
#include "dcol/core/error.hpp"
#include "dcol/io/model_registry.hpp"
#include "dcol/seed/projection.hpp"

namespace dcol::cli {

namespace {

std::string round_line(const refine::RefinementRound& r) {
  char buf[200];
  if (nlp::succeeded(r.status)) {
    std::snprintf(buf, sizeof buf, "round %d: %d intervals, max error %.1e, %d iterations, %.1f s",
                  r.round, r.intervals, r.max_error, r.iterations, r.seconds);
  } else {
    std::snprintf(buf, sizeof buf, "round %d: %d intervals, NOT solved (%s), %d iterations, %.1f s",
                  r.round, r.intervals, nlp::to_string(r.status), r.iterations, r.seconds);
  }
  // Round 0's note is the stage's, printed with it; a later round's only here.
  if (r.round > 0 && !r.start_note.empty())
    return buf + std::string("\n  multipliers: ") + r.start_note;
  return buf;
}

std::string grid_text(const io::StageFile& stage) {
  const auto& g = stage.solve.grids.front();
  std::string s = std::string(transcription::to_string(g.scheme)) + " on " +
                  std::to_string(g.mesh.intervals()) + " intervals";
  if (stage.solve.grids.size() > 1) s += " (first phase)";
  return s;
}

}  // namespace

std::vector<ocp::Guess> seed_guesses(const io::StageFile& stage) {
  const io::ModelRegistry& registry = io::ModelRegistry::builtin();
  const io::BuiltinModel* model = stage.builtin.empty() ? nullptr : registry.find(stage.builtin);
  if (model == nullptr || !model->seed) {
    std::vector<std::string> seeded;
    for (const std::string& n : registry.names()) {
      if (registry.find(n)->seed) seeded.push_back(n);
    }
    std::string list;
    for (const std::string& n : seeded) list += (list.empty() ? "" : ", ") + n;
    throw InputError((stage.builtin.empty() ? std::string("a model of expressions")
                                            : "model '" + stage.builtin + "'") +
                     " has no seeder; the built-in models with seeders are: " +
                     (list.empty() ? std::string("(none)") : list));
  }
  std::vector<ocp::Guess> guesses = model->seed(stage.arguments);
  if (static_cast<int>(guesses.size()) != stage.problem.num_phases()) {
    throw InputError("the seeder of model '" + stage.builtin + "' returned " +
                     std::to_string(guesses.size()) + " guesses for " +
                     std::to_string(stage.problem.num_phases()) + " phases");
  }
  return guesses;
}

void apply_seed(ocp::Problem& problem, const std::vector<ocp::Guess>& guesses) {
  for (int i = 0; i < problem.num_phases(); ++i) {
    ocp::Phase& phase = problem.phase(i);
    const ocp::Guess& g = guesses[static_cast<std::size_t>(i)];
    phase.set_guess(g);
    const ocp::TimeBounds t0 = phase.initial_time(), tf = phase.final_time();
    if (!t0.fixed()) {
      phase.set_initial_time_bounds(t0.lower, t0.upper, std::clamp(g.time[0], t0.lower, t0.upper));
    }
    if (!tf.fixed()) {
      phase.set_final_time_bounds(tf.lower, tf.upper,
                                  std::clamp(g.time[g.time.size() - 1], tf.lower, tf.upper));
    }
  }
}

int stage_iterations(const StageResult& stage) {
  if (stage.refinement.empty()) return stage.solution.iterations;
  int n = 0;
  for (const auto& r : stage.refinement) n += r.iterations;
  return n;
}

RouteOutcome run_route(const io::ProblemFile& file, const solution::Solution* start,
                       const std::string& start_origin, const Progress& progress) {
  RouteOutcome out;
  const std::size_t n = file.stages.size();
  out.result.stages.reserve(n);  // `previous` points into it
  const solution::Solution* previous = start;
  if (previous != nullptr) {
    out.start = start_origin;
  } else if (file.start) {
    previous = &*file.start;
    out.start = "the result " + file.start_path + (file.start_multipliers ? "" : " (values only)");
  } else {
    out.start = file.seed ? "the model's seeder" : "the problem's guess";
  }
  std::ostream* err = progress.err;
  const bool announce = file.continuation && err != nullptr;
  for (std::size_t i = 0; i < n; ++i) {
    const io::StageFile& sf = file.stages[i];
    ContinuationStage stage;
    stage.name = sf.name;
    stage.problem = sf.problem;
    stage.options = sf.solve;
    stage.refinement = sf.refinement;
    // A guess read without its multipliers (guess: {multipliers: false}) starts from values.
    const bool values_only_guess =
        i == 0 && start == nullptr && file.start && !file.start_multipliers;
    stage.warm_start_multipliers = sf.warm_start_multipliers && !values_only_guess;
    // As solve_continuation does for all but the last stage: the checks only for the result.
    const bool last = i + 1 == n;
    stage.options.verify_by_simulation = stage.options.verify_by_simulation && last;
    stage.options.check_between_nodes = stage.options.check_between_nodes && last;
    std::string from =
        i == 0 ? out.start
               : std::string("stage '") + file.stages[i - 1].name + "'" +
                     (sf.warm_start_multipliers ? " (values and multipliers)" : " (values only)");
    if (i == 0 && previous == nullptr && file.seed) {
      apply_seed(stage.problem, seed_guesses(sf));
      stage.options.solver = seed::seeded_solver_options(stage.options.solver);
      out.seeded = true;
      const ocp::Phase& last_phase = stage.problem.phase(stage.problem.num_phases() - 1);
      const ocp::Guess& g = last_phase.guess();
      from += " (motion time " + format_number(g.time[g.time.size() - 1] - g.time[0], 4) + " s)";
    }
    if (err != nullptr) {
      stage.options.callback = [err](const nlp::IterationInfo& it) {
        char line[120];
        if (it.iteration == 0) *err << " iter      objective    inf_pr    inf_du        mu\n";
        std::snprintf(line, sizeof line, "%5d%c %14.7e %9.2e %9.2e %9.2e\n", it.iteration,
                      it.restoration ? 'r' : ' ', it.objective, it.primal_infeasibility,
                      it.dual_infeasibility, it.mu);
        *err << line << std::flush;
        return true;
      };
      if (stage.refinement) {
        stage.refinement->on_round = [err](const refine::RefinementRound& r) {
          *err << round_line(r) << "\n" << std::flush;
        };
      }
    }
    if (announce) {
      *err << "stage " << i + 1 << "/" << n << " '" << sf.name << "': "
           << (sf.builtin.empty() ? std::string("expressions") : "built-in model " + sf.builtin)
           << ", " << grid_text(sf) << (sf.refinement ? ", refined" : "") << ", from " << from
           << "\n";
    } else if (err != nullptr && out.seeded) {
      *err << "start: " << from << "\n";
    }
    out.settings.push_back({stage.options.solver, stage.warm_start_multipliers});
    try {
      ContinuationResult one = solve_continuation({stage}, previous);
      out.result.stages.push_back(std::move(one.stages.front()));
    } catch (const EvaluationError& e) {
      out.failed_stage = static_cast<int>(i);
      out.evaluation_error = e.what();
      out.result.message = "stage '" + sf.name + "': evaluation error: " + e.what();
      return out;
    }
    const StageResult& r = out.result.stages.back();
    const solution::Solution& s = r.solution;
    if (err != nullptr && !r.start_note().empty()) {
      *err << (announce ? "stage '" + sf.name + "': " : std::string())
           << "multipliers: " << r.start_note() << "\n";
    }
    const int iterations = stage_iterations(r);
    if (!r.refinement.empty() && err != nullptr) {
      *err << "refinement: " << r.refinement_stop << " after " << r.refinement.size()
           << (r.refinement.size() == 1 ? " round" : " rounds") << "\n";
    }
    if (announce) {
      *err << "stage '" << sf.name << "': "
           << (s.succeeded() ? "solved"
                             : "NOT solved (" + std::string(nlp::to_string(s.status)) + ")")
           << ", objective " << format_number(s.objective, 10) << ", " << iterations
           << " iterations, " << format_number(r.seconds, 3) << " s\n";
    }
    if (!s.succeeded()) {
      out.failed_stage = static_cast<int>(i);
      out.result.message = "stage '" + sf.name + "' failed: " + s.message;
      return out;
    }
    previous = &s;
  }
  out.result.succeeded = true;
  out.result.message = "all " + std::to_string(n) + (n == 1 ? " stage" : " stages") + " solved";
  return out;
}

}  // namespace dcol::cli
