// dcol plot: the plots (SVG or PNG) of a saved result folder, from its trajectory table.
#include <filesystem>

#include "commands.hpp"
#include "dcol/core/error.hpp"
#include "dcol/io/result_file.hpp"
#include "plot.hpp"

namespace dcol::cli {

int plot_command(const PlotArgs& args, std::ostream& out, std::ostream& err) {
  namespace fs = std::filesystem;
  const std::string json = result_json_path(args.result);
  std::error_code ec;
  if (!fs::is_regular_file(json, ec)) {
    throw InputError(args.result + ": not a result folder (no result.json)");
  }
  const io::ResultSummary summary = io::read_result_summary(json);
  const fs::path folder = fs::path(json).parent_path();
  if (summary.trajectory_file.empty() || summary.trajectory_columns.empty()) {
    throw InputError(json + ": the result lists no trajectory table");
  }
  const std::string csv = (folder / summary.trajectory_file).string();
  if (!fs::is_regular_file(csv, ec)) throw InputError(csv + ": the trajectory table is missing");
  PlotRequest request;
  request.format = parse_plot_format(args.plot_format, "--plot-format");
  request.folder =
      args.output.empty() ? (folder.empty() ? std::string(".") : folder.string()) : args.output;
  request.csv = csv;
  request.title = summary.name.empty() ? folder.filename().string() : summary.name;
  request.groups = summary.trajectory_columns;
  const PlotOutcome outcome = make_plots(request);
  if (!outcome.ok) {
    err << "dcol plot: " << outcome.message << "\n";
    return kNotSolved;
  }
  for (const std::string& f : outcome.files) out << f << "\n";
  if (outcome.files.empty() && !args.verbosity.quiet) {
    err << "dcol plot: the trajectory table has no columns to plot\n";
  }
  return kSolved;
}

}  // namespace dcol::cli
