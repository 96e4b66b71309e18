#include "output.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <utility>

#include "commands.hpp"
#include "dcol/core/error.hpp"
#include "dcol/core/version.hpp"
#include "dcol/io/result_file.hpp"
#include "dcol/io/trajectory_table.hpp"
#include "dcol/refine/error_estimates.hpp"
#include "dcol/solution/report.hpp"
#include "plot.hpp"

namespace dcol::cli {

namespace {

namespace fs = std::filesystem;

// Rows per phase of trajectory.csv; more samples per interval are reduced to stay below.
constexpr long kMaxRowsPerPhase = 1000000;

// The adjoint estimates lambda_<state> of the phases that have them.
io::TrajectoryTable::Group costate_group(const solution::Solution& solution) {
  io::TrajectoryTable::Group g;
  g.name = "costates";
  for (const auto& p : solution.phases) {
    std::vector<std::string> names;
    if (p.costates.size() > 0) {
      for (const std::string& s : p.state_names) names.push_back("lambda_" + s);
    }
    g.columns.push_back(std::move(names));
  }
  g.sample = [&solution](int phase, double t, double* out) {
    const VectorXd l = solution.phases[phase].costate(t);
    std::copy(l.data(), l.data() + l.size(), out);
  };
  return g;
}

io::TrajectoryTable::Group hamiltonian_group(const solution::Solution& solution) {
  io::TrajectoryTable::Group g;
  g.name = "hamiltonian";
  for (const auto& p : solution.phases) {
    g.columns.push_back(p.hamiltonian.size() > 0 ? std::vector<std::string>{"hamiltonian"}
                                                 : std::vector<std::string>{});
  }
  g.sample = [&solution](int phase, double t, double* out) {
    out[0] = solution.phases[phase].hamiltonian_at(t);
  };
  return g;
}

// Adds a group when some phase has columns for it; a group whose names clash with another's
// (a state named like a costate column) is left out with a note.
void add_optional_group(io::TrajectoryTable& table, io::TrajectoryTable::Group group,
                        OutputReport& report) {
  if (table.columns(group).empty()) return;
  const std::string name = group.name;
  try {
    table.add_group(std::move(group));
  } catch (const Error& e) {
    report.notes.push_back("trajectory.csv: no " + name + " columns: " + e.what());
  }
}

void write_round(io::JsonWriter& w, const refine::RefinementRound& r) {
  w.begin_object();
  w.field("round", r.round);
  w.field("intervals", r.intervals);
  w.field("scheme", transcription::to_string(r.scheme));
  w.field("max_error", r.max_error);
  w.field("max_violation", r.max_violation);
  w.field("max_optimality", r.max_optimality);
  w.field("iterations", r.iterations);
  w.field("seconds", r.seconds);
  w.field("status", nlp::to_string(r.status));
  w.field("start", solution::to_string(r.start));
  if (!r.start_note.empty()) w.field("start_note", r.start_note);
  w.end_object();
}

void write_refinement(io::JsonWriter& w, const StageResult& stage) {
  w.begin_object();
  w.key("rounds").begin_array();
  for (const auto& r : stage.refinement) write_round(w, r);
  w.end_array();
  w.field("stop_reason", stage.refinement_stop);
  w.field("converged", stage.refinement_stop == "tolerance met");
  w.end_object();
}

int total_intervals(const solution::Solution& s) {
  int n = 0;
  for (const auto& p : s.phases) n += p.intervals();
  return n;
}

const std::string& phase_name(const solution::Solution& s, int phase) {
  static const std::string none;
  return phase >= 0 && phase < static_cast<int>(s.phases.size()) ? s.phases[phase].name : none;
}

void write_simulation(io::JsonWriter& w, const solution::Solution& s) {
  const solution::SimulationCheck& c = s.simulation;
  w.begin_object();
  w.field("done", c.done);
  if (c.done) {
    w.field("integrated", c.integrated);
    w.field("max_deviation", c.max_deviation);
    w.field("max_relative_deviation", c.max_relative);
    w.field("final_deviation", c.final_deviation);
    w.field("phase", phase_name(s, c.phase));
    w.field("state", c.state);
    w.field("time", c.time);
    if (!c.message.empty()) w.field("message", c.message);
  }
  w.end_object();
}

void write_margins(io::JsonWriter& w, const solution::Solution& s) {
  w.begin_object();
  w.field("checked", !s.margins.empty());
  double smallest = std::numeric_limits<double>::infinity();
  int violated = 0;
  for (const auto& m : s.margins) {
    smallest = std::min(smallest, m.min_margin);
    if (m.min_margin < 0.0) ++violated;
  }
  if (!s.margins.empty()) w.field("smallest_margin", smallest);
  w.field("violated", violated);
  w.key("constraints").begin_array();
  for (const auto& m : s.margins) {
    w.begin_object();
    w.field("name", m.name);
    w.field("phase", phase_name(s, m.phase));
    w.field("min_margin", m.min_margin);
    w.field("time", m.time);
    w.field("min_margin_nodes", m.min_margin_nodes);
    w.end_object();
  }
  w.end_array();
  w.end_object();
}

// The largest local error estimates of each phase and the intervals where they occur.
void write_estimates(io::JsonWriter& w, const solution::Solution& s,
                     const std::vector<refine::PhaseEstimates>& estimates) {
  w.begin_array();
  for (std::size_t ph = 0; ph < estimates.size() && ph < s.phases.size(); ++ph) {
    const auto& intervals = estimates[ph].intervals;
    auto largest = [&](double refine::IntervalEstimate::*field) {
      int at = -1;
      double v = 0.0;
      for (std::size_t k = 0; k < intervals.size(); ++k) {
        if (at < 0 || intervals[k].*field > v) {
          v = intervals[k].*field;
          at = static_cast<int>(k);
        }
      }
      return std::make_pair(v, v > 0.0 ? at : -1);
    };
    const auto rel = largest(&refine::IntervalEstimate::relative);
    const auto def = largest(&refine::IntervalEstimate::defect);
    const auto vio = largest(&refine::IntervalEstimate::violation);
    const auto& mesh = s.phases[ph].mesh;
    auto where = [&](const char* key, int k) {
      w.key(key).begin_array();
      if (k >= 0) {
        w.value(s.phases[ph].time_of(mesh.node(k)));
        w.value(s.phases[ph].time_of(mesh.node(k + 1)));
      }
      w.end_array();
    };
    w.begin_object();
    w.field("phase", s.phases[ph].name);
    w.field("intervals", static_cast<int>(intervals.size()));
    w.field("max_relative_error", rel.first);
    where("max_relative_error_at", rel.second);
    w.field("max_defect", def.first);
    where("max_defect_at", def.second);
    w.field("max_violation", vio.first);
    where("max_violation_at", vio.second);
    w.field("optimality_bound", estimates[ph].optimality_bound());
    w.end_object();
  }
  w.end_array();
}

}  // namespace

OutputReport write_outputs(const io::ProblemFile& file, const solution::Solution& solution,
                           const OutputRequest& request) {
  OutputReport report;
  report.folder = request.folder;
  std::error_code ec;
  fs::create_directories(request.folder, ec);
  if (ec || !fs::is_directory(request.folder, ec)) {
    const auto at = file.key_locations.find("output.folder");
    const std::string where =
        at != file.key_locations.end() ? at->second.str() + ": " : std::string();
    throw InputError(where + "cannot create the output folder '" + request.folder + "'" +
                     (ec ? ": " + ec.message() : std::string()));
  }
  const fs::path folder(request.folder);

  int samples = file.output.samples_per_interval;
  for (const auto& ph : solution.phases) {
    const long intervals = std::max(1, ph.intervals());
    if (samples * intervals > kMaxRowsPerPhase) {
      samples = static_cast<int>(std::max(1L, kMaxRowsPerPhase / intervals));
      report.notes.push_back("trajectory.csv: " + std::to_string(samples) +
                             " samples per interval instead of " +
                             std::to_string(file.output.samples_per_interval) + " (at most " +
                             std::to_string(kMaxRowsPerPhase) + " rows per phase)");
    }
  }
  // The problem and options of the stage whose solution this is.
  const RouteOutcome* route = request.route;
  const io::StageFile* stage =
      route != nullptr && route->last_stage() >= 0 ? &file.stages[route->last_stage()] : nullptr;
  const ocp::Problem& problem = stage != nullptr ? stage->problem : file.problem;
  const std::string& builtin = stage != nullptr ? stage->builtin : file.builtin;
  const nlp::SolverOptions& solver = route != nullptr && route->last_stage() >= 0
                                         ? route->settings[route->last_stage()].solver
                                         : file.solve.solver;

  io::TrajectoryTable table(solution, samples);
  table.add_group(io::state_group(solution));
  table.add_group(io::control_group(solution));
  table.add_group(io::path_group(solution, problem));
  add_optional_group(table, costate_group(solution), report);
  add_optional_group(table, hamiltonian_group(solution), report);
  const std::string csv = (folder / "trajectory.csv").string();
  {
    std::ofstream out(csv, std::ios::binary);
    table.write_csv(out);
    if (!out) throw InputError("cannot write '" + csv + "'");
  }
  report.files.push_back("trajectory.csv");

  io::ResultFile result(solution);
  std::error_code abs_ec;
  const std::string input = fs::absolute(file.path, abs_ec).lexically_normal().string();
  result.add_section("dcol", [](io::JsonWriter& w) {
    w.begin_object();
    w.field("version", kVersion);
    w.end_object();
  });
  result.add_section("input", [&](io::JsonWriter& w) {
    w.begin_object();
    w.field("file", input);
    w.field("name", file.name);
    if (!file.description.empty()) w.field("description", file.description);
    w.field("model", builtin.empty() ? std::string("expressions") : builtin);
    w.field("hash_algorithm", io::kHashAlgorithm);
    w.field("hash", file.hash);
    if (!file.start_path.empty()) {
      w.field("guess_from", file.start_path);
      w.field("guess_multipliers", file.start_multipliers);
    }
    if (route != nullptr && !route->result.stages.empty()) {
      const StageResult& first = route->result.stages.front();
      w.field("start", solution::to_string(first.start()));
      if (!first.start_note().empty()) w.field("start_note", first.start_note());
    }
    w.end_object();
  });
  result.add_section("exit_code", [&](io::JsonWriter& w) { w.value(request.exit_code); });
  // Kept alive until the result is written: the section writes it then.
  const solution::Report summary = problem.num_phases() == static_cast<int>(solution.phases.size())
                                       ? solution::make_report(problem, solution)
                                       : solution::Report{};
  if (!summary.phases.empty()) {
    result.add_section("report", [&summary](io::JsonWriter& w) {
      w.begin_array();
      for (const auto& ph : summary.phases) {
        w.begin_object();
        w.field("phase", ph.name);
        w.field("grid_points", ph.points);
        w.key("active").begin_object();
        for (const auto& a : ph.active) {
          w.key(a.constraint).begin_array();
          for (const auto& [from, to] : a.intervals) {
            w.value(VectorXd((VectorXd(2) << from, to).finished()));
          }
          w.end_array();
        }
        w.end_object();
        w.key("control_share_at_bound").begin_object();
        for (const auto& [name, share] : ph.control_at_bound) w.field(name, share);
        w.end_object();
        w.key("final_state").begin_object();
        for (const auto& [name, v] : ph.final_state) w.field(name, v);
        w.end_object();
        w.key("max_abs_state").begin_object();
        for (const auto& [name, v] : ph.max_abs_state) w.field(name, v);
        w.end_object();
        if (ph.hamiltonian.points > 0) {
          w.field("hamiltonian_mean", ph.hamiltonian.mean);
          w.field("hamiltonian_spread", ph.hamiltonian.spread);
          w.field("hamiltonian_not_finite", ph.hamiltonian.not_finite);
        }
        w.end_object();
      }
      w.end_array();
    });
  }
  result.add_section("final_times", [&](io::JsonWriter& w) {
    w.begin_array();
    for (const auto& ph : solution.phases) w.value(ph.tf);
    w.end_array();
  });
  result.add_section("solver", [&](io::JsonWriter& w) {
    const nlp::SolverOptions& s = solver;
    w.begin_object();
    w.field("tolerance", s.tolerance);
    w.field("constraint_tolerance", s.constraint_tolerance);
    w.field("max_iterations", s.max_iterations);
    w.field("hessian", s.exact_hessian ? "exact" : "limited-memory");
    w.field("linear_solver", nlp::to_string(s.linear_solver));
    w.field("factorise_ahead", s.factorise_ahead);
    // What factorising ahead did in the last NLP solved (a refined stage's last round).
    const linalg::KktForecastCounts& counts = solution.kkt_forecast;
    w.key("kkt_forecast").begin_object();
    w.field("predicted", static_cast<int>(counts.predicted));
    w.field("used", static_cast<int>(counts.used));
    w.field("factorised_ahead", static_cast<int>(counts.factorised_ahead));
    w.end_object();
    w.key("ipopt").begin_object();
    for (const auto& [name, value] : s.ipopt) {
      w.key(name);
      std::visit([&w](const auto& v) { w.value(v); }, value);
    }
    w.end_object();
    w.end_object();
  });
  result.add_section("trajectory", [&](io::JsonWriter& w) {
    w.begin_object();
    w.field("file", "trajectory.csv");
    w.field("samples_per_interval", table.samples_per_interval());
    w.key("columns");
    table.write_columns(w);
    w.end_object();
  });
  if (route != nullptr && route->seeded) {
    result.add_section("seed", [&](io::JsonWriter& w) {
      w.begin_object();
      w.field("model", file.stages.front().builtin);
      w.field("stage", file.stages.front().name);
      w.end_object();
    });
  }
  if (route != nullptr && file.continuation) {
    result.add_section("continuation", [&](io::JsonWriter& w) {
      w.begin_object();
      w.field("succeeded", route->succeeded());
      w.field("message", route->result.message);
      w.field("start", route->start);
      w.key("stages").begin_array();
      for (std::size_t i = 0; i < file.stages.size(); ++i) {
        const io::StageFile& sf = file.stages[i];
        w.begin_object();
        w.field("name", sf.name);
        w.field("model", sf.builtin.empty() ? std::string("expressions") : sf.builtin);
        w.field("warm_start_multipliers", i < route->settings.size()
                                              ? route->settings[i].warm_start_multipliers
                                              : sf.warm_start_multipliers);
        if (i < route->result.stages.size()) {
          const StageResult& r = route->result.stages[i];
          w.field("start", solution::to_string(r.start()));
          if (!r.start_note().empty()) w.field("start_note", r.start_note());
          w.field("status", nlp::to_string(r.solution.status));
          w.field("succeeded", r.solution.succeeded());
          w.field("objective", r.solution.objective);
          w.field("iterations", stage_iterations(r));
          w.field("seconds", r.seconds);
          w.field("intervals", total_intervals(r.solution));
          if (!r.refinement.empty()) {
            w.field("refinement_rounds", static_cast<int>(r.refinement.size()));
            w.key("refinement");
            write_refinement(w, r);
          }
        } else {
          w.field("status",
                  static_cast<int>(i) == route->failed_stage ? "evaluation error" : "not run");
          w.field("succeeded", false);
        }
        w.end_object();
      }
      w.end_array();
      w.end_object();
    });
  }
  if (route != nullptr && route->last_stage() >= 0 &&
      !route->result.stages.back().refinement.empty()) {
    result.add_section(
        "refinement", [&](io::JsonWriter& w) { write_refinement(w, route->result.stages.back()); });
  }
  result.add_section("simulation", [&](io::JsonWriter& w) { write_simulation(w, solution); });
  result.add_section("between_nodes", [&](io::JsonWriter& w) { write_margins(w, solution); });
  std::vector<refine::PhaseEstimates> estimates;
  std::string estimate_failure;
  try {
    estimates = refine::estimate_errors(problem, solution);
  } catch (const Error& e) {
    estimate_failure = e.what();
  }
  result.add_section("error_estimates", [&](io::JsonWriter& w) {
    if (!estimate_failure.empty()) {
      w.begin_object();
      w.field("error", estimate_failure);
      w.end_object();
    } else {
      write_estimates(w, solution, estimates);
    }
  });
  if (request.member) {
    const SweepMember& m = *request.member;
    result.add_section("sweep", [&](io::JsonWriter& w) {
      w.begin_object();
      w.field("argument", m.argument);
      w.field("value", m.value);
      w.field("member", m.member);
      w.field("members", m.members);
      write_warm_start_origin(w, m);
      w.field("iterations", m.iterations);
      w.end_object();
    });
  }
  if (!request.diagnosis.empty()) {
    result.add_section("diagnosis", [&](io::JsonWriter& w) { w.value(request.diagnosis); });
  }
  // The plots are made before result.json is written so that its total time covers them.
  std::vector<std::pair<std::string, std::vector<std::string>>> groups;
  for (const auto& g : table.groups()) {
    const bool wanted = (g.name == "states" && file.output.plot_states) ||
                        (g.name == "controls" && file.output.plot_controls) ||
                        (g.name == "path" && file.output.plot_path) ||
                        (g.name == "costates" && file.output.plot_costates) ||
                        (g.name == "hamiltonian" && file.output.plot_hamiltonian);
    if (wanted) groups.emplace_back(g.name, table.columns(g));
  }
  if (request.plots && !groups.empty()) {
    PlotRequest plot;
    plot.format = request.plot_format;
    plot.folder = request.folder;
    plot.csv = csv;
    plot.title = file.name;
    plot.groups = groups;
    PendingPlots pending = start_plots(plot);
    PlotOutcome outcome;
    if (pending.running && request.plot_queue != nullptr) {
      // Listed as being made; a failure is reported when the queue finds it.
      outcome.ok = outcome.gnuplot_found = true;
      outcome.files = pending.files;
      for (const PlotQueue::Failure& f : request.plot_queue->add(std::move(pending))) {
        report.warnings.push_back(f.folder + ": " + f.message);
      }
    } else {
      outcome = finish_plots(pending);
    }
    if (!outcome.ok) report.warnings.push_back(outcome.message);
    for (const std::string& f : outcome.files) {
      report.files.push_back(fs::path(f).filename().string());
    }
    if (outcome.ok && outcome.gnuplot_found && !outcome.files.empty()) {
      report.files.push_back("plots.gp");
    }
  }
  const double total =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - request.started).count();
  report.total_seconds = total;
  result.add_section("times", [&](io::JsonWriter& w) {
    w.begin_object();
    w.field("parse_seconds", request.parse_seconds);
    w.field("setup_seconds", solution.setup_seconds);
    w.field("solve_seconds", solution.wall_seconds);
    w.field("evaluation_seconds", solution.evaluation_seconds);
    if (route != nullptr) w.field("route_seconds", route->result.total_seconds());
    w.field("total_seconds", total);
    w.end_object();
  });
  try {
    result.write_file((folder / "result.json").string());
  } catch (const Error& e) {
    throw InputError(e.what());
  }
  report.files.insert(report.files.begin(), "result.json");
  return report;
}

std::string secant_origin(const SweepMember& m) {
  return "the secant through members " + std::to_string(m.secant_from) + " and " +
         std::to_string(m.warm_start_from);
}

void write_warm_start_origin(io::JsonWriter& w, const SweepMember& m) {
  for (const auto& [key, from] :
       {std::pair{"warm_start_from", m.warm_start_from}, std::pair{"secant_from", m.secant_from}}) {
    w.key(key);
    if (from > 0) {
      w.value(from);
    } else {
      w.value(std::numeric_limits<double>::quiet_NaN());
    }
  }
}

}  // namespace dcol::cli
