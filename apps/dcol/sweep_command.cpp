// dcol solve of a file with `sweep`: every member's route, in this process or in chunks of
// contiguous members in child processes (the dcol executable on the same file with --members),
// each member's result folder under the output folder, and the summary table (stdout,
// summary.csv, summary.json) from the runs in this process, or read back from the members'
// result.json files for members of child processes.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>

#include "commands.hpp"
#include "dcol/continuation.hpp"
#include "dcol/core/error.hpp"
#include "dcol/core/thread_pool.hpp"
#include "dcol/core/version.hpp"
#include "dcol/io/json_writer.hpp"
#include "output.hpp"
#include "route.hpp"
#include "svg_plot.hpp"

extern char** environ;

namespace dcol::cli {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string value_text(double v) {
  return format_number(v, 10);
}

std::string warm_start_text(io::SweepWarmStart w) {
  return w == io::SweepWarmStart::kNone ? "cold starts"
                                        : std::string(io::to_string(w)) + " warm starts";
}

// member_<k>_<value>, k 1-based and zero-padded to the width of the member count.
std::string member_folder(int member, int members, double value) {
  const int width = static_cast<int>(std::to_string(members).size());
  std::string k = std::to_string(member);
  if (static_cast<int>(k.size()) < width)
    k.insert(0, static_cast<std::size_t>(width) - k.size(), '0');
  return "member_" + k + "_" + value_text(value);
}

struct Row {
  int member = 0;
  double value = 0.0;
  std::string folder;
  std::string status = "no result";
  bool succeeded = false;
  double objective = std::numeric_limits<double>::quiet_NaN();
  int iterations = 0;
  double seconds = std::numeric_limits<double>::quiet_NaN();
};

// What the summary needs from a member's result.json; without one the row says "no result".
void read_row(const std::string& json, Row& row) {
  std::error_code ec;
  if (!fs::is_regular_file(json, ec)) return;
  try {
    const YAML::Node root = YAML::LoadFile(json);
    if (root["status"]) row.status = root["status"].as<std::string>();
    if (root["succeeded"]) row.succeeded = root["succeeded"].as<bool>();
    if (root["objective"] && !root["objective"].IsNull()) {
      row.objective = root["objective"].as<double>();
    }
    const YAML::Node sweep = root["sweep"];
    if (sweep && sweep["iterations"]) row.iterations = sweep["iterations"].as<int>();
    const YAML::Node times = root["times"];
    if (times && times["total_seconds"]) row.seconds = times["total_seconds"].as<double>();
  } catch (const YAML::Exception&) {
    row.status = "unreadable result";
    row.succeeded = false;
  }
}

// The result.json of a member that left no solution (an evaluation error before any solve).
void write_failure(const io::ProblemFile& file, const std::string& folder, const SweepMember& m,
                   const std::string& message, double seconds) {
  std::error_code ec;
  fs::create_directories(folder, ec);
  std::ofstream out((fs::path(folder) / "result.json").string(), std::ios::binary);
  io::JsonWriter w(out);
  w.begin_object();
  w.field("status", "evaluation error");
  w.field("succeeded", false);
  w.field("message", message);
  w.field("objective", std::numeric_limits<double>::quiet_NaN());
  w.key("dcol").begin_object().field("version", kVersion).end_object();
  w.key("input").begin_object().field("file", file.path).field("hash", file.hash).end_object();
  w.field("exit_code", kNotSolved);
  w.key("sweep").begin_object();
  w.field("argument", m.argument).field("value", m.value).field("member", m.member);
  w.field("members", m.members).field("iterations", 0);
  write_warm_start_origin(w, m);
  w.end_object();
  w.key("times").begin_object().field("total_seconds", seconds).end_object();
  w.end_object();
  out << "\n";
}

// The prefix of a line on stderr that reports a plot not made; a sweep's parent repeats such
// lines from its chunks' logs.
constexpr const char* kWarning = "warning: ";

// The members first..last in this process, each from its neighbours' solutions of the sweep's
// from_stage (the first stage by default).
void run_members(const SolveArgs& args, const io::ProblemFile& file, int first, int last,
                 const std::string& folder, std::ostream& err, std::vector<Row>& rows) {
  const io::Sweep& sweep = *file.sweep;
  const int members = static_cast<int>(sweep.values.size());
  std::ostream* progress_stream = args.verbosity.quiet ? nullptr : &err;
  // The last two members solved in this process, for neighbour and secant starts.
  std::optional<solution::Solution> neighbour, before_neighbour;
  int neighbour_member = 0, before_member = 0;
  double neighbour_value = 0.0, before_value = 0.0;
  // A member's plots render while the next members solve, in as many gnuplot processes as this
  // process has evaluation threads.
  PlotQueue plots(ThreadPool::resolve(args.overrides.threads.value_or(1)));
  auto print_notes = [&](const std::vector<std::string>& notes) {
    if (progress_stream == nullptr) return;
    for (const std::string& note : notes) *progress_stream << "note: " << note << "\n";
  };
  // Plots not made are reported even when quiet (and, from a chunk's process, passed on by the
  // parent: see kWarning).
  auto print_warnings = [&](const std::vector<std::string>& warnings) {
    for (const std::string& w : warnings) err << kWarning << w << "\n";
  };
  for (int k = first; k <= last; ++k) {
    const auto t0 = Clock::now();
    const double value = sweep.values[static_cast<std::size_t>(k - 1)];
    io::ParseOptions options;
    options.sweep_member = k - 1;
    options.check_sweep_members = false;
    io::ProblemFile member = io::load_problem_file(args.file, options);
    apply_overrides(args.overrides, member);
    SweepMember m;
    m.member = k;
    m.members = members;
    m.argument = sweep.argument;
    m.value = value;
    m.warm_start_from = neighbour ? neighbour_member : 0;
    std::optional<solution::Solution> start;
    // A warm member runs the route from `from_stage` on; its results' first stage is that one.
    const int skipped = neighbour ? sweep.from_stage : 0;
    member.stages.erase(member.stages.begin(), member.stages.begin() + skipped);
    if (neighbour) {
      const bool secant =
          sweep.warm_start == io::SweepWarmStart::kSecant && before_neighbour &&
          secant_applies(*before_neighbour, before_value, *neighbour, neighbour_value, value);
      start = secant ? secant_prediction(*before_neighbour, before_value, *neighbour,
                                         neighbour_value, value)
                     : *neighbour;
      m.secant_from = secant ? before_member : 0;
      io::StageFile& first_stage = member.stages.front();
      first_stage.solve.solver = warm_member_options(sweep, first_stage);
      locate_at_neighbour_ipopt(sweep, member);
    } else {
      for (const auto& entry : sweep.neighbour_ipopt) {
        member.key_locations.erase("sweep.neighbour_ipopt." + entry.first);
      }
    }
    if (progress_stream != nullptr) {
      *progress_stream << "member " << k << "/" << members << ": " << sweep.argument << " = "
                       << value_text(value) << ", from "
                       << (m.secant_from > 0 ? secant_origin(m)
                           : neighbour       ? "member " + std::to_string(neighbour_member)
                                             : std::string("a cold start"))
                       << (skipped > 0 ? " at stage '" + member.stages.front().name + "'" : "")
                       << "\n";
    }
    Progress progress;
    progress.err = progress_stream;
    OutputRequest request;
    request.folder = (fs::path(folder) / member_folder(k, members, value)).string();
    request.plots = !args.no_plots;
    request.plot_format = chosen_plot_format(args.plot_format, member.output.plot_format);
    request.parse_seconds = seconds_since(t0);
    request.started = t0;
    request.member = m;
    request.plot_queue = &plots;
    const RouteRun run = solve_and_write(member, start ? &*start : nullptr, progress, request);
    // The row holds what the member's result.json says (read_row reads it back from another
    // process's members).
    Row& row = rows[static_cast<std::size_t>(k - first)];
    if (!run.written) {
      row.seconds = seconds_since(t0);
      write_failure(member, request.folder, m,
                    run.route.evaluation_error +
                        (run.diagnosis.empty() ? std::string() : " (" + run.diagnosis + ")"),
                    row.seconds);
      row.status = "evaluation error";
    } else {
      const solution::Solution& s = run.route.final_solution();
      row.status = nlp::to_string(s.status);
      row.succeeded = s.succeeded();
      // As JSON holds it: a non-finite objective is written as null and read back as NaN.
      row.objective =
          std::isfinite(s.objective) ? s.objective : std::numeric_limits<double>::quiet_NaN();
      row.iterations = run.route.result.total_iterations();
      row.seconds = run.report.total_seconds;
    }
    const auto& stages = run.route.result.stages;
    const std::size_t handed_on = static_cast<std::size_t>(sweep.from_stage - skipped);
    if (sweep.warm_start != io::SweepWarmStart::kNone && stages.size() > handed_on &&
        stages[handed_on].solution.succeeded()) {
      before_neighbour = std::move(neighbour);
      before_value = neighbour_value;
      before_member = neighbour_member;
      neighbour = stages[handed_on].solution;
      neighbour_member = k;
      neighbour_value = value;
    }
    if (progress_stream != nullptr) {
      *progress_stream << "member " << k << "/" << members << ": ";
      if (!run.written) {
        *progress_stream << "evaluation error: " << run.route.evaluation_error << "\n";
      } else {
        *progress_stream << (run.route.succeeded() ? "solved" : "NOT solved") << " (" << row.status
                         << "), objective " << format_number(row.objective, 10) << ", "
                         << row.iterations << " iterations, " << format_number(row.seconds, 3)
                         << " s\n";
      }
    }
    print_notes(run.report.notes);
    print_warnings(run.report.warnings);
  }
  std::vector<std::string> late;
  for (const PlotQueue::Failure& f : plots.finish_all())
    late.push_back(f.folder + ": " + f.message);
  print_warnings(late);
}

std::string tail_of(const std::string& path, int lines) {
  std::ifstream in(path, std::ios::binary);
  std::vector<std::string> all;
  for (std::string l; std::getline(in, l);) all.push_back(l);
  std::string s;
  for (std::size_t i = all.size() > static_cast<std::size_t>(lines) ? all.size() - lines : 0;
       i < all.size(); ++i) {
    s += "    " + all[i] + "\n";
  }
  return s;
}

// The arguments that carry this command's overrides and output choices to a child.
std::vector<std::string> child_options(const SolveArgs& args) {
  std::vector<std::string> a;
  const Overrides& o = args.overrides;
  if (o.scheme) a.insert(a.end(), {"--scheme", *o.scheme});
  if (o.intervals) a.insert(a.end(), {"--intervals", std::to_string(*o.intervals)});
  if (o.tolerance) a.insert(a.end(), {"--tolerance", format_number(*o.tolerance, 17)});
  if (o.max_iterations) a.insert(a.end(), {"--max-iterations", std::to_string(*o.max_iterations)});
  if (o.threads) a.insert(a.end(), {"--threads", std::to_string(*o.threads)});
  for (const auto& [name, value] : o.ipopt) a.insert(a.end(), {"--ipopt", name + "=" + value});
  if (args.no_plots) a.push_back("--no-plots");
  if (args.plot_format) a.insert(a.end(), {"--plot-format", *args.plot_format});
  if (args.verbosity.quiet) a.push_back("--quiet");
  if (args.verbosity.verbose) a.push_back("--verbose");
  return a;
}

std::string members_text(int first, int last) {
  return first == last ? "member " + std::to_string(first)
                       : "members " + std::to_string(first) + "-" + std::to_string(last);
}

struct Chunk {
  int first = 0;
  int last = 0;
  std::string log;
  pid_t pid = -1;
  bool running = false;
  int code = -1;
  Clock::time_point started;
};

// The members first..last in `jobs` child processes of contiguous chunks; returns kBadInput when
// a child reported bad input, else kSolved (the members' own results tell the rest).
int run_chunks(const SolveArgs& args, int first, int last, int jobs, const std::string& folder,
               std::ostream& err) {
  const std::string exe = executable_path();
  if (exe.empty()) {
    throw UsageError("-j needs the path of the dcol executable to start (set DCOL_EXECUTABLE)");
  }
  const int count = last - first + 1;
  std::vector<Chunk> chunks(static_cast<std::size_t>(jobs));
  int next = first;
  for (int c = 0; c < jobs; ++c) {
    Chunk& chunk = chunks[static_cast<std::size_t>(c)];
    const int size = count / jobs + (c < count % jobs ? 1 : 0);
    chunk.first = next;
    chunk.last = next + size - 1;
    next += size;
    chunk.log = (fs::path(folder) / ("chunk_" + std::to_string(c + 1) + ".log")).string();
    std::vector<std::string> argv = {
        exe,
        "solve",
        args.file,
        "-o",
        folder,
        "--members",
        std::to_string(chunk.first) + ":" + std::to_string(chunk.last)};
    for (const std::string& a : child_options(args)) argv.push_back(a);
    std::vector<char*> cargv;
    for (std::string& a : argv) cargv.push_back(a.data());
    cargv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, 1, chunk.log.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0644);
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
    chunk.started = Clock::now();
    const int rc = posix_spawn(&chunk.pid, exe.c_str(), &actions, nullptr, cargv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) {
      throw InputError("cannot start '" + exe + "': " + std::strerror(rc));
    }
    chunk.running = true;
    if (!args.verbosity.quiet) {
      err << "chunk " << c + 1 << ": " << members_text(chunk.first, chunk.last) << " in process "
          << chunk.pid << " (log " << chunk.log << ")\n"
          << std::flush;
    }
  }
  int result = kSolved;
  for (int running = jobs; running > 0;) {
    for (std::size_t c = 0; c < chunks.size(); ++c) {
      Chunk& chunk = chunks[c];
      if (!chunk.running) continue;
      int status = 0;
      const pid_t done = waitpid(chunk.pid, &status, WNOHANG);
      if (done == 0) continue;
      chunk.running = false;
      --running;
      chunk.code = done < 0 ? -1 : WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      const bool ok = chunk.code == kSolved || chunk.code == kNotSolved;
      if (!args.verbosity.quiet || !ok) {
        err << "chunk " << c + 1 << " (" << members_text(chunk.first, chunk.last) << "): ";
        if (chunk.code >= 0) {
          err << "exit code " << chunk.code;
        } else {
          err << (done < 0 ? "lost" : "killed by signal " + std::to_string(WTERMSIG(status)));
        }
        err << " after " << format_number(seconds_since(chunk.started), 3) << " s\n";
      }
      if (!ok) err << "  the end of " << chunk.log << ":\n" << tail_of(chunk.log, 8);
      if (ok) {
        std::ifstream log(chunk.log, std::ios::binary);
        for (std::string line; std::getline(log, line);) {
          if (line.rfind(kWarning, 0) == 0) err << line << "\n";
        }
      }
      if (chunk.code == kBadInput) result = kBadInput;
    }
    if (running > 0) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return result;
}

// summary.svg: the members' objectives, iterations and times against the argument (members that
// did not solve are gaps in the objective). False, with a note, when it cannot be written.
bool write_summary_figure(const std::string& folder, const io::ProblemFile& file,
                          const std::vector<Row>& rows, std::ostream& err) {
  SvgCurve objective, iterations, seconds;
  objective.markers = iterations.markers = seconds.markers = true;
  for (const Row& r : rows) {
    objective.x.push_back(r.value);
    objective.y.push_back(r.succeeded ? r.objective : std::nan(""));
    iterations.x.push_back(r.value);
    iterations.y.push_back(r.status == "no result" ? std::nan("") : r.iterations);
    seconds.x.push_back(r.value);
    seconds.y.push_back(r.seconds);
  }
  const std::string path = (fs::path(folder) / "summary.svg").string();
  std::ofstream svg(path, std::ios::binary);
  svg << svg_figure(file.name + ": sweep over " + file.sweep->argument, file.sweep->argument,
                    {{"objective (members solved)", {objective}},
                     {"iterations", {iterations}},
                     {"wall seconds", {seconds}}});
  svg.close();
  if (!svg) err << "note: cannot write the plot '" << path << "'\n";
  return static_cast<bool>(svg);
}

void write_summary_files(const std::string& folder, const io::ProblemFile& file,
                         const std::vector<Row>& rows, int processes, double total_seconds,
                         int solved, int code) {
  const io::Sweep& sweep = *file.sweep;
  {
    std::ofstream csv((fs::path(folder) / "summary.csv").string(), std::ios::binary);
    csv << "member,value,status,objective,iterations,wall_seconds,folder\n";
    char buf[40];
    for (const Row& r : rows) {
      csv << r.member << ',' << value_text(r.value) << ',' << r.status << ',';
      if (std::isfinite(r.objective)) {
        std::snprintf(buf, sizeof buf, "%.12g", r.objective);
        csv << buf;
      }
      csv << ',' << r.iterations << ',';
      if (std::isfinite(r.seconds)) {
        std::snprintf(buf, sizeof buf, "%.4g", r.seconds);
        csv << buf;
      }
      csv << ',' << r.folder << '\n';
    }
    if (!csv) throw InputError("cannot write '" + folder + "/summary.csv'");
  }
  std::ofstream json((fs::path(folder) / "summary.json").string(), std::ios::binary);
  io::JsonWriter w(json);
  w.begin_object();
  w.field("problem", file.name);
  w.field("file", fs::absolute(file.path).lexically_normal().string());
  w.field("hash", file.hash);
  w.field("argument", sweep.argument);
  w.field("stages", sweep.stages);
  w.field("warm_start", io::to_string(sweep.warm_start));
  w.field("processes", processes);
  w.key("members").begin_array();
  for (const Row& r : rows) {
    w.begin_object();
    w.field("member", r.member);
    w.field("value", r.value);
    w.field("folder", r.folder);
    w.field("status", r.status);
    w.field("succeeded", r.succeeded);
    w.field("objective", r.objective);
    w.field("iterations", r.iterations);
    w.field("wall_seconds", r.seconds);
    w.end_object();
  }
  w.end_array();
  w.field("solved", solved);
  w.field("total_wall_seconds", total_seconds);
  w.field("exit_code", code);
  w.end_object();
  json << "\n";
  if (!json) throw InputError("cannot write '" + folder + "/summary.json'");
}

}  // namespace

int sweep_command(const SolveArgs& args, const io::ProblemFile& file, std::ostream& out,
                  std::ostream& err) {
  const auto t_start = Clock::now();
  const io::Sweep& sweep = *file.sweep;
  const int members = static_cast<int>(sweep.values.size());
  int first = 1, last = members;
  if (args.first_member > 0) {
    if (args.last_member > members) {
      throw UsageError("--members " + std::to_string(args.first_member) + ":" +
                       std::to_string(args.last_member) + ": the sweep has " +
                       std::to_string(members) + " members");
    }
    first = args.first_member;
    last = args.last_member;
  }
  const bool whole = first == 1 && last == members;
  const std::string folder = args.output.empty() ? file.output.folder : args.output;
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec || !fs::is_directory(folder, ec)) {
    const auto at = file.key_locations.find("output.folder");
    const std::string where = args.output.empty() && at != file.key_locations.end()
                                  ? at->second.str() + ": "
                                  : std::string();
    throw InputError(where + "cannot create the output folder '" + folder + "'" +
                     (ec ? ": " + ec.message() : std::string()));
  }
  std::vector<Row> rows;
  for (int k = first; k <= last; ++k) {
    Row r;
    r.member = k;
    r.value = sweep.values[static_cast<std::size_t>(k - 1)];
    r.folder = member_folder(k, members, r.value);
    fs::remove(fs::path(folder) / r.folder / "result.json", ec);
    rows.push_back(r);
  }
  const int jobs = std::max(1, std::min(args.jobs, last - first + 1));
  if (!args.verbosity.quiet) {
    err << file.name << ": sweep over " << sweep.argument;
    if (file.continuation) {
      err << " (in stages";
      for (const std::string& s : sweep.stages) err << " " << s;
      err << ")";
    }
    err << ", members " << first << "-" << last << " of " << members << ", "
        << warm_start_text(sweep.warm_start) << ", " << jobs
        << (jobs == 1 ? " process" : " processes") << "\n";
  }
  int code = kSolved;
  if (jobs > 1) {
    code = run_chunks(args, first, last, jobs, folder, err);
  } else {
    run_members(args, file, first, last, folder, err, rows);
  }
  int solved = 0;
  for (Row& r : rows) {
    if (jobs > 1) read_row((fs::path(folder) / r.folder / "result.json").string(), r);
    if (r.succeeded) ++solved;
  }
  if (code == kSolved && solved < static_cast<int>(rows.size())) code = kNotSolved;
  const double total = seconds_since(t_start);

  char line[200];
  out << file.name << ": sweep over " << sweep.argument << ", " << solved << " of " << rows.size()
      << " members solved\n";
  std::snprintf(line, sizeof line, "%6s  %14s  %-20s  %19s  %10s  %9s\n", "member",
                sweep.argument.substr(0, 14).c_str(), "status", "objective", "iterations",
                "seconds");
  out << line;
  for (const Row& r : rows) {
    std::snprintf(line, sizeof line, "%6d  %14s  %-20s  %19.12g  %10d  %9.3g\n", r.member,
                  value_text(r.value).c_str(), r.status.c_str(), r.objective, r.iterations,
                  r.seconds);
    out << line;
  }
  out << "total wall time " << format_number(total, 4) << " s in " << jobs
      << (jobs == 1 ? " process" : " processes") << "\n";
  if (whole) {
    write_summary_files(folder, file, rows, jobs, total, solved, code);
    const bool figure =
        !args.no_plots && file.output.any_plot() && write_summary_figure(folder, file, rows, err);
    out << "results in " << folder << ": summary.csv summary.json" << (figure ? " summary.svg" : "")
        << " and " << rows.size() << " member folders\n";
  } else {
    out << "results in " << folder << ": " << rows.size() << " member folders\n";
  }
  return code;
}

}  // namespace dcol::cli
