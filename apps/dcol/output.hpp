// The result folder of `dcol solve`: result.json (io::ResultFile with the CLI's sections),
// trajectory.csv (io::TrajectoryTable with the state, control, path, costate and Hamiltonian
// groups) and the plots. To report more, add a section or a column group in write_outputs
// (output.cpp); readers (`dcol plot`, read_result_summary) list the groups from the result
// itself.
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "dcol/io/json_writer.hpp"
#include "dcol/io/problem_file.hpp"
#include "dcol/solution/solution.hpp"
#include "plot.hpp"
#include "route.hpp"

namespace dcol::cli {

// A sweep member's place in its family, for the result's "sweep" section.
struct SweepMember {
  int member = 0;  // 1-based
  int members = 0;
  std::string argument;
  double value = 0.0;
  int warm_start_from = 0;  // the member whose from_stage solution started this one; 0: none
  int secant_from = 0;      // with a secant start, the member before that one; 0: none
  int iterations = 0;       // over the member's stages and refinement rounds
};

// The "warm_start_from" and "secant_from" fields of a member's sweep section (null for none).
void write_warm_start_origin(io::JsonWriter& w, const SweepMember& m);
// "the secant through members A and B" for a member started by the secant predictor.
std::string secant_origin(const SweepMember& m);

struct OutputRequest {
  std::string folder;
  bool plots = true;  // false: no plots whatever the file asks
  PlotFormat plot_format = PlotFormat::kSvg;
  double parse_seconds = 0.0;
  std::chrono::steady_clock::time_point started = std::chrono::steady_clock::now();
  std::string diagnosis;  // the explanation of an evaluation error, or empty
  int exit_code = 0;
  // The stages run; the solution is the last one's. Null: a solve of file.problem with
  // file.solve's options.
  const RouteOutcome* route = nullptr;
  std::optional<SweepMember> member;
  // Non-null: the plots render in the background through this queue (a sweep's members), and
  // the report lists the images that are being made.
  PlotQueue* plot_queue = nullptr;
};

struct OutputReport {
  std::string folder;
  std::vector<std::string> files;     // names inside the folder
  std::vector<std::string> notes;     // for stderr: trimmed samples, ...
  std::vector<std::string> warnings;  // for stderr even when quiet: plots not made
  double total_seconds = 0.0;         // result.json's times.total_seconds
};

// Throws InputError when the folder cannot be made or a file cannot be written.
OutputReport write_outputs(const io::ProblemFile& file, const solution::Solution& solution,
                           const OutputRequest& request);

}  // namespace dcol::cli
