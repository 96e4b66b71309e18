// Helpers shared by the commands.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string_view>

#include "commands.hpp"
#include "dcol/continuation.hpp"
#include "dcol/core/error.hpp"
#include "dcol/nlp/solver.hpp"
#include "dcol/transcription/scheme.hpp"

namespace dcol::cli {

void apply_overrides(const Overrides& o, io::ProblemFile& file) {
  std::optional<transcription::Scheme> scheme;
  if (o.scheme) {
    try {
      scheme = transcription::parse_scheme(*o.scheme);
    } catch (const InputError&) {
      throw UsageError("--scheme: unknown scheme '" + *o.scheme +
                       "'; the schemes are trapezoidal, hermite-simpson, "
                       "hermite-simpson-compressed");
    }
  }
  auto apply = [&](SolveOptions& solve) {
    for (auto& g : solve.grids) {
      if (scheme) g.scheme = *scheme;
      if (o.intervals) g.mesh = transcription::Mesh::uniform(*o.intervals);
    }
    if (o.tolerance) solve.solver.tolerance = *o.tolerance;
    if (o.max_iterations) solve.solver.max_iterations = *o.max_iterations;
    if (o.threads) solve.threads = *o.threads;
    for (const auto& [name, value] : o.ipopt) solve.solver.ipopt[name] = io::ipopt_value(value);
  };
  apply(file.solve);
  for (io::StageFile& stage : file.stages) apply(stage.solve);
  for (const auto& [name, value] : o.ipopt) {
    if (file.sweep) file.sweep->neighbour_ipopt[name] = io::ipopt_value(value);
    file.key_locations.erase("solver.ipopt." + name);
    file.key_locations.erase("sweep.neighbour_ipopt." + name);
  }
}

std::string locate_solver_error(const io::ProblemFile& file, const std::string& message) {
  for (const auto& [key, where] : file.key_locations) {
    for (const std::string_view prefix : {"solver.ipopt.", "sweep.neighbour_ipopt."}) {
      if (key.rfind(prefix, 0) != 0) continue;
      if (message.find("option '" + key.substr(prefix.size()) + "'") != std::string::npos) {
        return where.str() + ": " + message;
      }
    }
  }
  if (message.find("Ipopt rejected option") != std::string::npos) {
    return "--ipopt: " + message;
  }
  return file.path + ": " + message;
}

void check_solver_options(const io::ProblemFile& file) {
  try {
    for (const io::StageFile& stage : file.stages) {
      nlp::IpoptSolver(stage.solve.solver).check_options();
    }
  } catch (const InputError& e) {
    throw InputError(locate_solver_error(file, e.what()));
  }
  if (!file.sweep || file.sweep->warm_start == io::SweepWarmStart::kNone ||
      file.sweep->neighbour_ipopt.empty() || file.stages.empty()) {
    return;
  }
  const io::Sweep& sweep = *file.sweep;
  const io::StageFile& first = file.stages[static_cast<std::size_t>(sweep.from_stage)];
  try {
    nlp::IpoptSolver(warm_member_options(sweep, first)).check_options(true);
  } catch (const InputError& e) {
    io::ProblemFile located = file;
    locate_at_neighbour_ipopt(sweep, located);
    throw InputError(locate_solver_error(located, e.what()));
  }
}

nlp::SolverOptions warm_member_options(const io::Sweep& sweep, const io::StageFile& stage) {
  // The small barrier start suits a start at a neighbour's optimum with its multipliers; from
  // values alone (warm_start_multipliers: false) the stage starts as on its route.
  const bool at_optimum = !stage.refinement && stage.warm_start_multipliers;
  nlp::SolverOptions o =
      at_optimum ? neighbour_solver_options(stage.solve.solver) : stage.solve.solver;
  for (const auto& [name, value] : sweep.neighbour_ipopt) o.ipopt[name] = value;
  return o;
}

void locate_at_neighbour_ipopt(const io::Sweep& sweep, io::ProblemFile& file) {
  for (const auto& entry : sweep.neighbour_ipopt) {
    file.key_locations.erase("solver.ipopt." + entry.first);
  }
}

namespace {

std::string& executable_slot() {
  static std::string path;
  return path;
}

}  // namespace

void set_executable_path(std::string path) {
  executable_slot() = std::move(path);
}

std::string executable_path() {
  if (!executable_slot().empty()) return executable_slot();
  const char* env = std::getenv("DCOL_EXECUTABLE");
  return env != nullptr ? std::string(env) : std::string();
}

std::string result_json_path(const std::string& result) {
  std::error_code ec;
  if (std::filesystem::is_directory(result, ec)) {
    return (std::filesystem::path(result) / "result.json").string();
  }
  return result;
}

std::string format_number(double v, int digits) {
  if (std::isnan(v)) return "nan";  // its sign means nothing
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

}  // namespace dcol::cli
