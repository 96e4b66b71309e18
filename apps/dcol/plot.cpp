#include "plot.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "dcol/core/error.hpp"
#include "dcol/core/version.hpp"
#include "svg_plot.hpp"

extern char** environ;

namespace dcol::cli {

namespace {

namespace fs = std::filesystem;

struct ProgramRun {
  bool started = false;
  int status = -1;  // exit status, or 128 + signal
};

// Starts argv[0] (searched on the PATH) with stdin from /dev/null and stdout and stderr into
// `log`; -1 when it cannot be started.
pid_t spawn_program(const std::vector<std::string>& argv, const std::string& log) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return rc == 0 ? pid : -1;
}

// Waits for a program that spawn_program started.
ProgramRun wait_program(pid_t pid) {
  ProgramRun run;
  if (pid < 0) return run;
  run.started = true;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return run;
  }
  if (WIFEXITED(status)) {
    run.status = WEXITSTATUS(status);
    // posix_spawnp reports a missing program through the child on some C libraries.
    if (run.status == 127) run.started = false;
  } else if (WIFSIGNALED(status)) {
    run.status = 128 + WTERMSIG(status);
  }
  return run;
}

ProgramRun run_program(const std::vector<std::string>& argv, const std::string& log) {
  return wait_program(spawn_program(argv, log));
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

std::string quoted(const std::string& s) {  // a gnuplot double-quoted string
  std::string r = "\"";
  for (const char c : s) {
    if (c == '"' || c == '\\') r += '\\';
    r += c;
  }
  return r + "\"";
}

std::string single_quoted(const std::string& s) {  // a gnuplot single-quoted string
  std::string r = "'";
  for (const char c : s) {
    r += c;
    if (c == '\'') r += '\'';
  }
  return r + "'";
}

// The trajectory table, read once for either format and checked cell by cell: a damaged table is
// reported at its row and column instead of being drawn wrong.
struct Table {
  std::vector<std::string> header;
  std::vector<std::string> phases;  // in order of appearance
  std::vector<int> phase_of_row;
  std::vector<std::vector<double>> columns;  // columns[0] unused (the phase names)
  long first_untidy_row = 0;  // the first row with spaces or a carriage return around a cell
};

std::string trimmed(const std::string& s) {
  const std::size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

bool read_table(const std::string& path, Table& t, std::string& message) {
  std::ifstream csv(path);
  std::string line;
  if (!csv || !std::getline(csv, line)) {
    message = "cannot read the trajectory table '" + path + "'";
    return false;
  }
  for (const std::string& name : split_csv_line(line)) t.header.push_back(trimmed(name));
  if (t.header.size() < 2 || t.header[0] != "phase" || t.header[1] != "t") {
    message = path + ":1: the header does not start with 'phase,t'";
    return false;
  }
  t.columns.resize(t.header.size());
  for (long row = 2; std::getline(csv, line); ++row) {
    if (trimmed(line).empty()) continue;
    std::vector<std::string> cells = split_csv_line(line);
    if (cells.size() != t.header.size()) {
      message = path + ":" + std::to_string(row) + ": " + std::to_string(cells.size()) +
                " cells where the header has " + std::to_string(t.header.size());
      return false;
    }
    for (std::string& c : cells) {
      std::string tidy = trimmed(c);
      if (tidy != c && t.first_untidy_row == 0) t.first_untidy_row = row;
      c = std::move(tidy);
    }
    const auto at = std::find(t.phases.begin(), t.phases.end(), cells[0]);
    t.phase_of_row.push_back(static_cast<int>(at - t.phases.begin()));
    if (at == t.phases.end()) t.phases.push_back(cells[0]);
    for (std::size_t c = 1; c < cells.size(); ++c) {
      // Empty: a column of another phase.
      if (cells[c].empty()) {
        t.columns[c].push_back(std::nan(""));
        continue;
      }
      errno = 0;
      char* end = nullptr;
      const double v = std::strtod(cells[c].c_str(), &end);
      const bool overflow = errno == ERANGE && std::isinf(v);
      if (end == cells[c].c_str() || *end != '\0' || overflow) {
        message = path + ":" + std::to_string(row) + ": '" + cells[c] + "' in column '" +
                  t.header[c] +
                  (overflow ? "' is beyond the range of a double" : "' is not a number");
        return false;
      }
      t.columns[c].push_back(v);
    }
  }
  if (t.phase_of_row.empty()) {
    message = path + ": the trajectory table has no rows";
    return false;
  }
  return true;
}

// The SVG images, written here and now: a panel per column of a group, a curve per phase. Every
// group is tried; the outcome lists the images written and the first failure.
void write_svg_plots(const PlotRequest& request, const Table& table, const fs::path& folder,
                     PlotOutcome& outcome) {
  outcome.ok = true;
  for (const auto& [group, names] : request.groups) {
    std::vector<SvgPanel> panels;
    for (const std::string& name : names) {
      const auto it = std::find(table.header.begin() + 2, table.header.end(), name);
      if (it == table.header.end()) continue;
      const std::vector<double>& values = table.columns[it - table.header.begin()];
      SvgPanel panel;
      panel.title = name;
      for (std::size_t p = 0; p < table.phases.size(); ++p) {
        SvgCurve curve;
        if (table.phases.size() > 1) curve.label = table.phases[p];
        for (std::size_t r = 0; r < table.phase_of_row.size(); ++r) {
          if (table.phase_of_row[r] != static_cast<int>(p)) continue;
          curve.x.push_back(table.columns[1][r]);
          curve.y.push_back(values[r]);
        }
        panel.curves.push_back(std::move(curve));
      }
      panels.push_back(std::move(panel));
    }
    if (panels.empty()) continue;
    const std::string file = (folder / (group + ".svg")).string();
    std::ofstream out(file);
    out << svg_figure(request.title + ": " + group, "t", panels);
    out.close();
    if (!out) {
      if (outcome.ok) outcome.message = "cannot write the plot '" + file + "'";
      outcome.ok = false;
      continue;
    }
    outcome.files.push_back(file);
  }
}

}  // namespace

PlotFormat parse_plot_format(const std::string& text, const std::string& where) {
  if (text == "svg") return PlotFormat::kSvg;
  if (text == "png") return PlotFormat::kPng;
  throw InputError(where + ": unknown format '" + text + "' (svg or png)");
}

PlotFormat chosen_plot_format(const std::optional<std::string>& given,
                              const std::string& from_file) {
  return given ? parse_plot_format(*given, "--plot-format")
               : parse_plot_format(from_file, "output.plot_format");
}

PendingPlots start_plots(const PlotRequest& request) {
  PendingPlots pending;
  pending.folder = request.folder;
  PlotOutcome& outcome = pending.outcome;
  std::error_code ec;
  const fs::path folder = fs::absolute(request.folder, ec);
  fs::create_directories(folder, ec);
  Table table;
  if (!read_table(request.csv, table, outcome.message)) return pending;
  if (request.format == PlotFormat::kSvg) {
    write_svg_plots(request, table, folder, outcome);
    return pending;
  }
  // gnuplot reads the file itself and would not match padded phase names.
  if (table.first_untidy_row > 0) {
    outcome.message = request.csv + ":" + std::to_string(table.first_untidy_row) +
                      ": spaces or a carriage return around a cell, which gnuplot does not " +
                      "read as dcol writes the table; use the SVG plots or rewrite the table";
    return pending;
  }
  const char* env = std::getenv("DCOL_GNUPLOT");
  const std::string gnuplot = env != nullptr && *env != '\0' ? env : "gnuplot";
  const std::string log = (folder / "plots.log").string();

  // Which terminal: pngcairo when this gnuplot has it, else the libgd png terminal.
  const ProgramRun probe = run_program({gnuplot, "-e", "set terminal pngcairo"}, log);
  if (!probe.started) {
    std::remove(log.c_str());
    outcome.message = "gnuplot was not found ('" + gnuplot +
                      "'); no plots were made. Install "
                      "gnuplot (Debian: gnuplot-nox) or set DCOL_GNUPLOT; the data is in " +
                      request.csv;
    return pending;
  }
  outcome.gnuplot_found = true;
  const std::string terminal = probe.status == 0 ? "pngcairo" : "png";

  const std::vector<std::string>& header = table.header;
  const std::vector<std::string>& phases = table.phases;
  const fs::path csv_path = fs::absolute(request.csv, ec);
  const std::string data =
      csv_path.parent_path() == folder ? csv_path.filename().string() : csv_path.string();

  std::ostringstream script;
  script << "# Made by dcol " << kVersion << "; run `gnuplot plots.gp` in this folder to remake "
         << "the images.\n"
         << "set datafile separator \",\"\n"
         << "set grid\n"
         << "set xlabel \"t\"\n";
  std::vector<std::string> files;
  for (const auto& [group, columns] : request.groups) {
    std::vector<std::pair<std::string, int>> present;  // name, 1-based column in the table
    for (const std::string& c : columns) {
      const auto it = std::find(header.begin(), header.end(), c);
      if (it != header.end()) present.emplace_back(c, static_cast<int>(it - header.begin()) + 1);
    }
    if (present.empty()) continue;
    const int n = static_cast<int>(present.size());
    const int cols = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
    const int rows = (n + cols - 1) / cols;
    const std::string file = group + ".png";
    script << "\nset terminal " << terminal << " size " << std::min(4000, 520 * cols) << ","
           << std::min(4000, 60 + 340 * rows) << " noenhanced\n"
           << "set output " << single_quoted(file) << "\n"
           << "set multiplot layout " << rows << "," << cols << " title "
           << quoted(request.title + ": " + group) << "\n";
    if (phases.size() > 1) {
      script << "set key outside bottom center horizontal\n";
    } else {
      script << "unset key\n";
    }
    for (const auto& [name, column] : present) {
      script << "set title " << quoted(name) << "\nplot ";
      if (phases.size() <= 1) {
        script << single_quoted(data) << " skip 1 using 2:" << column << " with lines lw 2";
      } else {
        for (std::size_t p = 0; p < phases.size(); ++p) {
          script << (p ? ", \\\n     " : "") << single_quoted(data)
                 << " skip 1 using 2:(strcol(1) eq " << quoted(phases[p]) << " ? column(" << column
                 << ") : NaN) with lines lw 2 title " << quoted(phases[p]);
        }
      }
      script << "\n";
    }
    script << "unset multiplot\nunset output\n";
    files.push_back((folder / file).string());
  }
  if (files.empty()) {
    std::remove(log.c_str());
    outcome.ok = true;
    return pending;
  }
  const std::string script_path = (folder / "plots.gp").string();
  {
    std::ofstream out(script_path);
    out << script.str();
    if (!out) {
      outcome.message = "cannot write the plot script '" + script_path + "'";
      return pending;
    }
  }
  pending.pid =
      spawn_program({gnuplot, "-e", "cd " + single_quoted(folder.string()), "plots.gp"}, log);
  pending.running = true;
  pending.log = log;
  pending.script = script_path;
  pending.files = files;
  return pending;
}

PlotOutcome finish_plots(PendingPlots& pending) {
  PlotOutcome& outcome = pending.outcome;
  if (!pending.running) return outcome;
  pending.running = false;
  const ProgramRun run = wait_program(pending.pid);
  if (!run.started || run.status != 0) {
    std::string text = read_text(pending.log);
    while (!text.empty() && text.back() == '\n') text.pop_back();
    outcome.message = "gnuplot failed (exit status " + std::to_string(run.status) + ") on " +
                      pending.script + (text.empty() ? "" : ":\n" + text);
    return outcome;
  }
  std::remove(pending.log.c_str());
  std::error_code ec;
  for (const std::string& f : pending.files) {
    if (!fs::is_regular_file(f, ec) || fs::file_size(f, ec) == 0) {
      outcome.message = "gnuplot did not write " + f;
      return outcome;
    }
  }
  outcome.files = pending.files;
  outcome.ok = true;
  return outcome;
}

PlotOutcome make_plots(const PlotRequest& request) {
  PendingPlots pending = start_plots(request);
  return finish_plots(pending);
}

PlotQueue::~PlotQueue() {
  for (PendingPlots& p : pending_) finish_plots(p);
}

std::vector<PlotQueue::Failure> PlotQueue::add(PendingPlots pending) {
  std::vector<Failure> failures;
  while (!pending_.empty() && static_cast<int>(pending_.size()) >= capacity_) {
    finish_front(failures);
  }
  pending_.push_back(std::move(pending));
  return failures;
}

std::vector<PlotQueue::Failure> PlotQueue::finish_all() {
  std::vector<Failure> failures;
  while (!pending_.empty()) finish_front(failures);
  return failures;
}

void PlotQueue::finish_front(std::vector<Failure>& failures) {
  PendingPlots p = std::move(pending_.front());
  pending_.pop_front();
  const PlotOutcome outcome = finish_plots(p);
  if (!outcome.ok) failures.push_back({p.folder, outcome.message});
}

}  // namespace dcol::cli
