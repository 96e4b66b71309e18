// Helpers shared by the commands.
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "commands.hpp"
#include "dcol/core/error.hpp"
#include "dcol/transcription/scheme.hpp"

namespace dcol::cli {

namespace {

std::variant<int, double, std::string> ipopt_value(const std::string& s) {
  errno = 0;
  char* end = nullptr;
  const long i = std::strtol(s.c_str(), &end, 10);
  if (end == s.c_str() + s.size() && errno == 0 && i >= -2147483647L && i <= 2147483647L) {
    return static_cast<int>(i);
  }
  errno = 0;
  const double d = std::strtod(s.c_str(), &end);
  if (end == s.c_str() + s.size() && errno == 0 && std::isfinite(d)) return d;
  return s;
}

}  // namespace

void apply_overrides(const Overrides& o, io::ProblemFile& file) {
  if (o.scheme) {
    transcription::Scheme scheme;
    try {
      scheme = transcription::parse_scheme(*o.scheme);
    } catch (const InputError&) {
      throw UsageError("--scheme: unknown scheme '" + *o.scheme +
                       "'; the schemes are trapezoidal, hermite-simpson, "
                       "hermite-simpson-compressed");
    }
    for (auto& g : file.solve.grids) g.scheme = scheme;
  }
  if (o.intervals) {
    for (auto& g : file.solve.grids) g.mesh = transcription::Mesh::uniform(*o.intervals);
  }
  if (o.tolerance) file.solve.solver.tolerance = *o.tolerance;
  if (o.max_iterations) file.solve.solver.max_iterations = *o.max_iterations;
  for (const auto& [name, value] : o.ipopt) {
    file.solve.solver.ipopt[name] = ipopt_value(value);
    file.key_locations.erase("solver.ipopt." + name);
  }
}

std::string result_json_path(const std::string& result) {
  std::error_code ec;
  if (std::filesystem::is_directory(result, ec)) {
    return (std::filesystem::path(result) / "result.json").string();
  }
  return result;
}

std::string format_number(double v, int digits) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

}  // namespace dcol::cli
