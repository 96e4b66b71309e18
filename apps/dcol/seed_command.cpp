// dcol seed: the built-in model's seeder alone, its guess written as a trajectory table (at the
// guess's own times) with a small result.json and plots that `dcol plot` can remake.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>

#include "commands.hpp"
#include "dcol/core/error.hpp"
#include "dcol/core/version.hpp"
#include "dcol/io/json_writer.hpp"
#include "plot.hpp"
#include "route.hpp"

namespace dcol::cli {

int seed_command(const SeedArgs& args, std::ostream& out, std::ostream& err) {
  namespace fs = std::filesystem;
  const io::ProblemFile file = io::load_problem_file(args.file);
  const io::StageFile& stage = file.stages.front();
  std::vector<ocp::Guess> guesses;
  try {
    guesses = seed_guesses(stage);
  } catch (const InputError& e) {
    throw InputError(file.path + ": " + e.what());
  }
  ocp::Problem problem = stage.problem;
  try {
    apply_seed(problem, guesses);
  } catch (const InputError& e) {
    throw InputError(file.path + ": the seed does not fit the problem: " + e.what());
  }
  const std::string folder =
      args.output.empty() ? (fs::path(file.output.folder) / "seed").string() : args.output;
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec || !fs::is_directory(folder, ec)) {
    throw InputError("cannot create the output folder '" + folder + "'" +
                     (ec ? ": " + ec.message() : std::string()));
  }

  std::vector<std::string> states, controls;
  for (int i = 0; i < problem.num_phases(); ++i) {
    for (const std::string& n : problem.phase(i).state_names()) {
      if (std::find(states.begin(), states.end(), n) == states.end()) states.push_back(n);
    }
    for (const std::string& n : problem.phase(i).control_names()) {
      if (std::find(controls.begin(), controls.end(), n) == controls.end()) controls.push_back(n);
    }
  }
  const std::string csv = (fs::path(folder) / "trajectory.csv").string();
  {
    std::ofstream table(csv, std::ios::binary);
    table << "phase,t";
    for (const std::string& n : states) table << ',' << n;
    for (const std::string& n : controls) table << ',' << n;
    table << '\n';
    char buf[40];
    for (int i = 0; i < problem.num_phases(); ++i) {
      const ocp::Phase& phase = problem.phase(i);
      const ocp::Guess& g = phase.guess();
      auto cell = [&](const std::vector<std::string>& own, const MatrixXd& values,
                      const std::string& name, Index k) {
        table << ',';
        const auto it = std::find(own.begin(), own.end(), name);
        if (it == own.end()) return;
        std::snprintf(buf, sizeof buf, "%.12g", values(it - own.begin(), k));
        table << buf;
      };
      for (Index k = 0; k < g.time.size(); ++k) {
        std::snprintf(buf, sizeof buf, "%.12g", g.time[k]);
        table << phase.name() << ',' << buf;
        for (const std::string& n : states) cell(phase.state_names(), g.states, n, k);
        for (const std::string& n : controls) cell(phase.control_names(), g.controls, n, k);
        table << '\n';
      }
    }
    if (!table) throw InputError("cannot write '" + csv + "'");
  }
  std::vector<std::string> files = {"result.json", "trajectory.csv"};
  std::string plot_note;
  if (!args.no_plots) {
    PlotRequest plot;
    plot.format = chosen_plot_format(args.plot_format, file.output.plot_format);
    plot.folder = folder;
    plot.csv = csv;
    plot.title = file.name + " (seed)";
    plot.groups = {{"states", states}, {"controls", controls}};
    const PlotOutcome outcome = make_plots(plot);
    if (!outcome.ok) plot_note = outcome.message;
    for (const std::string& f : outcome.files) files.push_back(fs::path(f).filename().string());
  }

  const ocp::Guess& first = problem.phase(0).guess();
  const ocp::Guess& last = problem.phase(problem.num_phases() - 1).guess();
  const double motion = last.time[last.time.size() - 1] - first.time[0];
  {
    const std::string json = (fs::path(folder) / "result.json").string();
    std::ofstream result(json, std::ios::binary);
    io::JsonWriter w(result);
    w.begin_object();
    // The keys `dcol plot` reads; a seed has no objective.
    w.field("status", "seed");
    w.field("succeeded", true);
    w.field("objective", std::numeric_limits<double>::quiet_NaN());
    w.key("dcol").begin_object().field("version", kVersion).end_object();
    w.key("input").begin_object();
    w.field("file", fs::absolute(file.path, ec).lexically_normal().string());
    w.field("name", file.name);
    w.field("model", stage.builtin);
    w.field("hash_algorithm", io::kHashAlgorithm);
    w.field("hash", file.hash);
    w.end_object();
    w.key("seed").begin_object();
    w.field("model", stage.builtin);
    w.field("stage", stage.name);
    w.field("motion_time", motion);
    w.key("phases").begin_array();
    for (int i = 0; i < problem.num_phases(); ++i) {
      const ocp::Guess& g = problem.phase(i).guess();
      w.begin_object();
      w.field("name", problem.phase(i).name());
      w.field("t0", g.time[0]);
      w.field("tf", g.time[g.time.size() - 1]);
      w.field("samples", static_cast<int>(g.time.size()));
      w.end_object();
    }
    w.end_array();
    w.end_object();
    w.key("trajectory").begin_object();
    w.field("file", "trajectory.csv");
    w.key("columns").begin_object();
    w.field("states", states);
    w.field("controls", controls);
    w.end_object();
    w.end_object();
    w.end_object();
    result << "\n";
    if (!result) throw InputError("cannot write '" + json + "'");
  }
  out << file.name << ": seed from model " << stage.builtin << ", motion time "
      << format_number(motion, 10) << " s (" << first.time.size() << " samples"
      << (problem.num_phases() > 1 ? " in the first phase" : "") << ")\n";
  out << "results in " << folder << ":";
  for (const std::string& f : files) out << " " << f;
  out << "\n";
  if (!plot_note.empty()) err << plot_note << "\n";
  return kSolved;
}

}  // namespace dcol::cli
