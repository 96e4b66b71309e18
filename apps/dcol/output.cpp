#include "output.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "commands.hpp"
#include "dcol/core/error.hpp"
#include "dcol/core/version.hpp"
#include "dcol/io/result_file.hpp"
#include "dcol/io/trajectory_table.hpp"
#include "plot.hpp"

namespace dcol::cli {

namespace {

namespace fs = std::filesystem;

// Rows per phase of trajectory.csv; more samples per interval are reduced to stay below.
constexpr long kMaxRowsPerPhase = 1000000;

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
  io::TrajectoryTable table(solution, samples);
  table.add_group(io::state_group(solution));
  table.add_group(io::control_group(solution));
  table.add_group(io::path_group(solution, file.problem));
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
    w.field("model", file.builtin.empty() ? std::string("expressions") : file.builtin);
    w.field("hash_algorithm", io::kHashAlgorithm);
    w.field("hash", file.hash);
    if (!file.start_path.empty()) w.field("guess_from", file.start_path);
    w.end_object();
  });
  result.add_section("exit_code", [&](io::JsonWriter& w) { w.value(request.exit_code); });
  result.add_section("final_times", [&](io::JsonWriter& w) {
    w.begin_array();
    for (const auto& ph : solution.phases) w.value(ph.tf);
    w.end_array();
  });
  result.add_section("solver", [&](io::JsonWriter& w) {
    const nlp::SolverOptions& s = file.solve.solver;
    w.begin_object();
    w.field("tolerance", s.tolerance);
    w.field("constraint_tolerance", s.constraint_tolerance);
    w.field("max_iterations", s.max_iterations);
    w.field("hessian", s.exact_hessian ? "exact" : "limited-memory");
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
  if (!request.diagnosis.empty()) {
    result.add_section("diagnosis", [&](io::JsonWriter& w) { w.value(request.diagnosis); });
  }
  // The plots are made before result.json is written so that its total time covers them.
  std::vector<std::pair<std::string, std::vector<std::string>>> groups;
  for (const auto& g : table.groups()) {
    const bool wanted = (g.name == "states" && file.output.plot_states) ||
                        (g.name == "controls" && file.output.plot_controls) ||
                        (g.name == "path" && file.output.plot_path);
    if (wanted) groups.emplace_back(g.name, table.columns(g));
  }
  if (request.plots && !groups.empty()) {
    PlotRequest plot;
    plot.folder = request.folder;
    plot.csv = csv;
    plot.title = file.name;
    plot.groups = groups;
    const PlotOutcome outcome = make_plots(plot);
    if (!outcome.ok) report.notes.push_back(outcome.message);
    for (const std::string& f : outcome.files) {
      report.files.push_back(fs::path(f).filename().string());
    }
    if (outcome.ok && outcome.gnuplot_found && !outcome.files.empty()) {
      report.files.push_back("plots.gp");
    }
  }
  const double total =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - request.started).count();
  result.add_section("times", [&](io::JsonWriter& w) {
    w.begin_object();
    w.field("parse_seconds", request.parse_seconds);
    w.field("setup_seconds", solution.setup_seconds);
    w.field("solve_seconds", solution.wall_seconds);
    w.field("evaluation_seconds", solution.evaluation_seconds);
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

}  // namespace dcol::cli
