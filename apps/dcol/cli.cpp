// Argument parsing, help texts and the mapping of exceptions to exit codes.
#include "cli.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <functional>
#include <map>
#include <new>

#include "commands.hpp"
#include "dcol/core/error.hpp"
#include "dcol/core/version.hpp"
#include "dcol/transcription/scheme.hpp"

namespace dcol::cli {

namespace {

const char* const kMainHelp =
    "dcol — trajectory optimisation by direct collocation\n"
    "\n"
    "usage: dcol COMMAND [OPTIONS] ARGUMENT\n"
    "\n"
    "commands:\n"
    "  solve FILE          solve the problem file (its continuation stages, refinement, or\n"
    "                      sweep) and write a result folder\n"
    "  check FILE          validate the problem file, print the NLP's size and check its\n"
    "                      derivatives at the initial guess against finite differences\n"
    "  seed FILE           run the built-in model's seeder alone and write its trajectory\n"
    "  plot RESULT_DIR     make the plots of a saved result (SVG, or PNG by gnuplot)\n"
    "  simulate RESULT     integrate the dynamics under the result's controls and compare\n"
    "\n"
    "`dcol COMMAND --help` describes a command's options. `dcol --version` prints the version.\n"
    "Problem files: docs/problem_files.md. Exit codes: 0 solved (or the check passed), 1 not\n"
    "solved (not converged, infeasible, evaluation error, failed check), 2 bad input or usage.\n";

const char* const kSolveHelp =
    "usage: dcol solve FILE [OPTIONS]\n"
    "\n"
    "Solves the problem file FILE and writes result.json, trajectory.csv and SVG plots into the\n"
    "output folder (the file's output.folder, else results/NAME in the working directory).\n"
    "A file with `continuation` runs its stages in order, each from the one before; with\n"
    "`refinement` the grid is refined until the error estimates meet the tolerance; with\n"
    "`sweep` every member of the family is solved into OUTPUT/member_K_VALUE/ and a summary\n"
    "table is printed, written (summary.csv, summary.json) and drawn (summary.svg).\n"
    "Progress (one line per Ipopt iteration, refinement round and stage) goes to stderr; the\n"
    "summary to stdout.\n"
    "\n"
    "options:\n"
    "  -o, --output DIR        write the results into DIR\n"
    "  -j, --jobs N            a sweep's members in N processes, each a contiguous chunk of the\n"
    "                          values (neighbour warm starts within a chunk; each chunk's first\n"
    "                          member starts cold); logs in OUTPUT/chunk_C.log\n"
    "  --members FIRST:LAST    only these members of a sweep (1-based, as one chunk); no\n"
    "                          summary files unless that is every member\n"
    "  --scheme NAME           trapezoidal, hermite-simpson or hermite-simpson-compressed, for\n"
    "                          every phase\n"
    "  --intervals N           a uniform grid of N intervals for every phase\n"
    "  --tolerance TOL         Ipopt's convergence tolerance (solver.tolerance)\n"
    "  --max-iterations N      at most N Ipopt iterations (solver.max_iterations)\n"
    "  --ipopt NAME=VALUE      any Ipopt option; repeatable; overrides solver.ipopt and a\n"
    "                          sweep's neighbour_ipopt\n"
    "  --threads N             evaluate the grid points' functions in N threads per process\n"
    "                          (0: one per core; default: the cores shared among the jobs)\n"
    "  --no-plots              write the data but no plots\n"
    "  --plot-format F         svg (written by dcol, the default) or png (made by gnuplot);\n"
    "                          overrides output.plot_format\n"
    "  -q, --quiet             no progress lines or notes on stderr (errors and plots not\n"
    "                          made still appear)\n"
    "  -v, --verbose           also describe the problem and the options before solving\n"
    "  -h, --help              this text\n"
    "\n"
    "exit codes: 0 solved (every stage; for a sweep every member), 1 not converged, infeasible\n"
    "or evaluation error, 2 bad input or usage\n";

const char* const kSeedHelp =
    "usage: dcol seed FILE [OPTIONS]\n"
    "\n"
    "Runs the seeder of the file's built-in model (of its first continuation stage) alone and\n"
    "writes the seed: trajectory.csv (phase, t, states, controls at the seed's own times),\n"
    "result.json (the motion time; `dcol plot` reads it) and the plots, into the output folder\n"
    "(the file's output folder with /seed appended). No solve.\n"
    "\n"
    "options:\n"
    "  -o, --output DIR        write the seed into DIR\n"
    "  --no-plots              write the data but no plots\n"
    "  --plot-format F         svg (the default) or png (gnuplot); overrides output.plot_format\n"
    "  -q, --quiet             no notes on stderr (plots not made still appear)\n"
    "  -h, --help              this text\n"
    "\n"
    "exit codes: 0 seed written, 2 bad input, or a model without a seeder\n";

const char* const kCheckHelp =
    "usage: dcol check FILE [OPTIONS]\n"
    "\n"
    "Validates the problem file, prints the size of its NLP (variables, constraints, nonzeros and\n"
    "density of the Jacobian and of the Hessian's lower triangle) and compares the exact\n"
    "derivatives at the initial guess with central finite differences: the objective's gradient,\n"
    "the constraint Jacobian and the Hessian of the Lagrangian at fixed multipliers. The worst\n"
    "entries are listed with the constraint and variable they belong to. An entry's error is\n"
    "|exact - difference| / max(1, |exact|, |difference|). Every continuation stage is checked\n"
    "(each at its own guess; the first at the file's guess or seed); a sweep's first member.\n"
    "\n"
    "options:\n"
    "  --scheme NAME           check with this scheme for every phase\n"
    "  --intervals N           check on a uniform grid of N intervals\n"
    "  --threshold E           the largest acceptable error (default 1e-6)\n"
    "  --worst K               list the K worst entries of each kind (default 5)\n"
    "  -q, --quiet             print only the verdict\n"
    "  -v, --verbose           also list the problem's phases\n"
    "  -h, --help              this text\n"
    "\n"
    "exit codes: 0 the derivatives agree, 1 they do not (or an evaluation failed), 2 bad input\n";

const char* const kPlotHelp =
    "usage: dcol plot RESULT_DIR [OPTIONS]\n"
    "\n"
    "Makes the plots (states, controls, path and any other column group of the trajectory\n"
    "table) of a result folder written by `dcol solve`: SVG images written by dcol, or PNG\n"
    "images made by gnuplot, whose script is kept beside them as plots.gp.\n"
    "\n"
    "options:\n"
    "  -o, --output DIR        write the plots into DIR (default: the result folder)\n"
    "  --plot-format F         svg (the default) or png\n"
    "  -q, --quiet             no notes on stderr (plots not made still appear)\n"
    "  -h, --help              this text\n"
    "\n"
    "exit codes: 0 plots made, 1 plots not written (gnuplot missing or failing, a table that\n"
    "cannot be read), 2 not a result folder\n";

const char* const kSimulateHelp =
    "usage: dcol simulate RESULT [OPTIONS]\n"
    "\n"
    "Integrates each phase's dynamics from its initial state under the result's control\n"
    "interpolant with an adaptive Dormand-Prince method (breakpoints at the mesh nodes) and\n"
    "compares the simulated states with the collocated ones. RESULT is a result folder or its\n"
    "result.json; the problem is read again from the file the result names. Writes\n"
    "simulation.csv (phase, t, the simulated states, their deviations) and prints the largest\n"
    "deviation of each state.\n"
    "\n"
    "options:\n"
    "  -o, --output DIR        write simulation.csv into DIR (default: the result folder)\n"
    "  --rtol R                relative tolerance of the integrator (default 1e-10)\n"
    "  --atol A                absolute tolerance of the integrator (default 1e-12)\n"
    "  --samples N             output samples per mesh interval (default 10)\n"
    "  -q, --quiet             print only the summary\n"
    "  -h, --help              this text\n"
    "\n"
    "exit codes: 0 simulated, 1 the integration failed, 2 bad input\n";

// Walks a command's arguments: flags, options with a value ("--x V" or "--x=V") and positionals.
class Arguments {
 public:
  Arguments(std::string command, const std::vector<std::string>& args, std::size_t first)
      : command_(std::move(command)), args_(args.begin() + first, args.end()) {}

  bool done() const { return i_ >= args_.size(); }
  // The next argument; splits "--name=value" and remembers the value.
  std::string next() {
    std::string a = args_[i_++];
    pending_.reset();
    if (a.size() > 2 && a.compare(0, 2, "--") == 0) {
      const std::size_t eq = a.find('=');
      if (eq != std::string::npos) {
        pending_ = a.substr(eq + 1);
        a = a.substr(0, eq);
      }
    }
    current_ = a;
    return a;
  }
  std::string value() {
    if (pending_) {
      std::string v = *pending_;
      pending_.reset();
      return v;
    }
    if (i_ >= args_.size()) throw UsageError("option " + current_ + " needs a value");
    return args_[i_++];
  }
  void no_value() const {
    if (pending_) throw UsageError("option " + current_ + " takes no value");
  }
  double number() {
    const std::string v = value();
    errno = 0;
    char* end = nullptr;
    const double d = std::strtod(v.c_str(), &end);
    if (v.empty() || end != v.c_str() + v.size() || errno != 0 || !std::isfinite(d) || d <= 0) {
      throw UsageError("option " + current_ + " needs a positive number, got '" + v + "'");
    }
    return d;
  }
  int integer(int lo, int hi) {
    const std::string v = value();
    errno = 0;
    char* end = nullptr;
    const long d = std::strtol(v.c_str(), &end, 10);
    if (v.empty() || end != v.c_str() + v.size() || errno != 0 || d < lo || d > hi) {
      throw UsageError("option " + current_ + " needs an integer between " + std::to_string(lo) +
                       " and " + std::to_string(hi) + ", got '" + v + "'");
    }
    return static_cast<int>(d);
  }

 private:
  std::string command_;
  std::vector<std::string> args_;
  std::size_t i_ = 0;
  std::string current_;
  std::optional<std::string> pending_;
};

std::string nearest_option(const std::string& a, const std::vector<std::string>& options) {
  std::string best;
  std::size_t best_score = 3;
  for (const std::string& o : options) {
    // Common-prefix closeness is enough for options: typos are usually truncations.
    std::size_t common = 0;
    while (common < a.size() && common < o.size() && a[common] == o[common]) ++common;
    const std::size_t score = std::max(a.size(), o.size()) - common;
    if (score < best_score) {
      best_score = score;
      best = o;
    }
  }
  return best;
}

[[noreturn]] void unknown_option(const std::string& a, const std::vector<std::string>& options) {
  const std::string near = nearest_option(a, options);
  throw UsageError("unknown option '" + a + "'" +
                   (near.empty() ? "" : " (did you mean '" + near + "'?)"));
}

void positional(std::string& slot, const std::string& a, const char* what) {
  if (!slot.empty()) throw UsageError("unexpected argument '" + a + "' (" + what + " is given)");
  slot = a;
}

bool common_option(const std::string& a, Arguments& args, Verbosity& v, bool& help) {
  if (a == "-h" || a == "--help") {
    args.no_value();
    help = true;
  } else if (a == "-q" || a == "--quiet") {
    args.no_value();
    v.quiet = true;
  } else if (a == "-v" || a == "--verbose") {
    args.no_value();
    v.verbose = true;
  } else {
    return false;
  }
  if (v.quiet && v.verbose) throw UsageError("--quiet and --verbose exclude each other");
  return true;
}

bool override_option(const std::string& a, Arguments& args, Overrides& o) {
  if (a == "--scheme") {
    o.scheme = args.value();
  } else if (a == "--intervals") {
    o.intervals = args.integer(1, 100000);
  } else if (a == "--tolerance") {
    o.tolerance = args.number();
  } else if (a == "--max-iterations") {
    o.max_iterations = args.integer(0, 100000000);
  } else if (a == "--threads") {
    o.threads = args.integer(0, 1024);
  } else if (a == "--ipopt") {
    const std::string v = args.value();
    const std::size_t eq = v.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == v.size()) {
      throw UsageError("--ipopt needs NAME=VALUE, got '" + v + "'");
    }
    o.ipopt.emplace_back(v.substr(0, eq), v.substr(eq + 1));
  } else {
    return false;
  }
  return true;
}

// FIRST:LAST, 1 <= FIRST <= LAST.
void member_range(const std::string& v, SolveArgs& s) {
  const std::size_t colon = v.find(':');
  auto number = [&](const std::string& t) {
    errno = 0;
    char* end = nullptr;
    const long n = std::strtol(t.c_str(), &end, 10);
    if (t.empty() || end != t.c_str() + t.size() || errno != 0 || n < 1 || n > 100000000) return 0L;
    return n;
  };
  const long first = colon == std::string::npos ? 0 : number(v.substr(0, colon));
  const long last = colon == std::string::npos ? 0 : number(v.substr(colon + 1));
  if (first < 1 || last < first) {
    throw UsageError("--members needs FIRST:LAST with 1 <= FIRST <= LAST, got '" + v + "'");
  }
  s.first_member = static_cast<int>(first);
  s.last_member = static_cast<int>(last);
}

// The text of --plot-format, checked now so that a wrong one is a usage error.
std::string plot_format_value(Arguments& args) {
  const std::string v = args.value();
  try {
    parse_plot_format(v, "--plot-format");
  } catch (const InputError& e) {
    throw UsageError(e.what());
  }
  return v;
}

// A command's option loop: the options every command has, then `specific` (false for an option
// it does not know), then the one positional argument into `slot`. Returns whether help was asked.
template <class Specific>
bool parse_options(Arguments& args, const std::vector<std::string>& known, Verbosity& verbosity,
                   std::string& slot, const char* what, Specific specific) {
  bool help = false;
  while (!args.done()) {
    const std::string a = args.next();
    if (common_option(a, args, verbosity, help) || specific(a)) continue;
    if (a.size() > 1 && a[0] == '-') unknown_option(a, known);
    positional(slot, a, what);
  }
  return help;
}

// -o/--output and, where the command has them (not null), --no-plots and --plot-format.
template <class FormatSlot>
bool output_option(const std::string& a, Arguments& args, std::string& output, bool* no_plots,
                   FormatSlot* plot_format) {
  if (a == "-o" || a == "--output") {
    output = args.value();
  } else if (no_plots != nullptr && a == "--no-plots") {
    args.no_value();
    *no_plots = true;
  } else if (plot_format != nullptr && a == "--plot-format") {
    *plot_format = plot_format_value(args);
  } else {
    return false;
  }
  return true;
}

int parse_solve(Arguments& args, std::ostream& out, std::ostream& err) {
  SolveArgs s;
  const std::vector<std::string> known = {
      "--output", "--scheme",  "--intervals", "--tolerance",  "--max-iterations",
      "--ipopt",  "--threads", "--no-plots",  "--jobs",       "--members",
      "--quiet",  "--verbose", "--help",      "--plot-format"};
  const bool help = parse_options(
      args, known, s.verbosity, s.file, "the problem file", [&](const std::string& a) {
        if (override_option(a, args, s.overrides) ||
            output_option(a, args, s.output, &s.no_plots, &s.plot_format)) {
          return true;
        }
        if (a == "-j" || a == "--jobs") {
          s.jobs = args.integer(1, 1024);
        } else if (a == "--members") {
          member_range(args.value(), s);
        } else {
          return false;
        }
        return true;
      });
  if (help) {
    out << kSolveHelp;
    return kSolved;
  }
  if (s.file.empty()) throw UsageError("no problem file given");
  return solve_command(s, out, err);
}

int parse_check(Arguments& args, std::ostream& out, std::ostream& err) {
  CheckArgs c;
  const std::vector<std::string> known = {"--scheme", "--intervals", "--threshold", "--worst",
                                          "--quiet",  "--verbose",   "--help"};
  const bool help = parse_options(args, known, c.verbosity, c.file, "the problem file",
                                  [&](const std::string& a) {
                                    if (a == "--scheme" || a == "--intervals") {
                                      override_option(a, args, c.overrides);
                                    } else if (a == "--threshold") {
                                      c.threshold = args.number();
                                    } else if (a == "--worst") {
                                      c.worst = args.integer(0, 1000);
                                    } else {
                                      return false;
                                    }
                                    return true;
                                  });
  if (help) {
    out << kCheckHelp;
    return kSolved;
  }
  if (c.file.empty()) throw UsageError("no problem file given");
  return check_command(c, out, err);
}

int parse_seed(Arguments& args, std::ostream& out, std::ostream& err) {
  SeedArgs s;
  const std::vector<std::string> known = {"--output", "--no-plots", "--plot-format",
                                          "--quiet",  "--verbose",  "--help"};
  const bool help = parse_options(
      args, known, s.verbosity, s.file, "the problem file", [&](const std::string& a) {
        return output_option(a, args, s.output, &s.no_plots, &s.plot_format);
      });
  if (help) {
    out << kSeedHelp;
    return kSolved;
  }
  if (s.file.empty()) throw UsageError("no problem file given");
  return seed_command(s, out, err);
}

int parse_plot(Arguments& args, std::ostream& out, std::ostream& err) {
  PlotArgs p;
  const std::vector<std::string> known = {"--output", "--plot-format", "--quiet", "--verbose",
                                          "--help"};
  const bool help = parse_options(
      args, known, p.verbosity, p.result, "the result folder", [&](const std::string& a) {
        return output_option(a, args, p.output, nullptr, &p.plot_format);
      });
  if (help) {
    out << kPlotHelp;
    return kSolved;
  }
  if (p.result.empty()) throw UsageError("no result folder given");
  return plot_command(p, out, err);
}

int parse_simulate(Arguments& args, std::ostream& out, std::ostream& err) {
  SimulateArgs s;
  const std::vector<std::string> known = {"--output", "--rtol",    "--atol", "--samples",
                                          "--quiet",  "--verbose", "--help"};
  const bool help =
      parse_options(args, known, s.verbosity, s.result, "the result", [&](const std::string& a) {
        if (output_option<std::string>(a, args, s.output, nullptr, nullptr)) return true;
        if (a == "--rtol") {
          s.relative_tolerance = args.number();
        } else if (a == "--atol") {
          s.absolute_tolerance = args.number();
        } else if (a == "--samples") {
          s.samples_per_interval = args.integer(1, 1000);
        } else {
          return false;
        }
        return true;
      });
  if (help) {
    out << kSimulateHelp;
    return kSolved;
  }
  if (s.result.empty()) throw UsageError("no result given");
  return simulate_command(s, out, err);
}

}  // namespace

int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  if (args.empty()) {
    err << kMainHelp;
    return kBadInput;
  }
  const std::string& command = args[0];
  if (command == "-h" || command == "--help" || command == "help") {
    if (args.size() > 1 && command == "help") return run({args[1], "--help"}, out, err);
    out << kMainHelp;
    return kSolved;
  }
  if (command == "--version") {
    out << "dcol " << kVersion << "\n";
    return kSolved;
  }
  using Parser = std::function<int(Arguments&, std::ostream&, std::ostream&)>;
  const std::map<std::string, Parser> commands = {
      {"solve", parse_solve}, {"check", parse_check},       {"seed", parse_seed},
      {"plot", parse_plot},   {"simulate", parse_simulate},
  };
  const auto it = commands.find(command);
  if (it == commands.end()) {
    std::vector<std::string> names;
    for (const auto& c : commands) names.push_back(c.first);
    const std::string near = nearest_option(command, names);
    err << "dcol: unknown command '" << command << "'"
        << (near.empty() ? "" : " (did you mean '" + near + "'?)")
        << "; the commands are check, plot, seed, simulate, solve. See `dcol --help`.\n";
    return kBadInput;
  }
  try {
    Arguments a(command, args, 1);
    return it->second(a, out, err);
  } catch (const UsageError& e) {
    err << "dcol " << command << ": " << e.what() << "\nSee `dcol " << command << " --help`.\n";
    return kBadInput;
  } catch (const InputError& e) {
    err << e.what() << "\n";
    return kBadInput;
  } catch (const EvaluationError& e) {
    err << e.what() << "\n";
    return kNotSolved;
  } catch (const std::bad_alloc&) {
    err << "dcol " << command << ": out of memory\n";
    return kNotSolved;
  } catch (const std::exception& e) {
    err << "dcol " << command << ": internal error (a bug in dcol, please report it): " << e.what()
        << "\n";
    return kInternalError;
  }
}

}  // namespace dcol::cli
