// result.json: one JSON object holding the solution exactly as solution::write_json writes it
// (so solution::read_json reads a result file back, and a result can start another solve), and
// beside those keys any number of named sections added by whoever has something to report (the
// CLI adds the dcol version, the input file and its hash, times, final times, solver options and
// the trajectory table's columns; refinement and error estimates can add theirs the same way).
//
//   io::ResultFile result(solution);
//   result.add_section("refinement", [&](io::JsonWriter& w) { w.begin_array(); ...; w.end_array();
//   }); result.write_file(folder + "/result.json");
//
// A section writes exactly one JSON value (an object, an array, a number, a string). Sections
// appear after the solution's keys, in the order added; only sections that were added appear.
#pragma once

#include <functional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "dcol/io/json_writer.hpp"
#include "dcol/solution/solution.hpp"

namespace dcol::io {

class ResultFile {
 public:
  using SectionWriter = std::function<void(JsonWriter&)>;

  // Keeps a reference to `solution`, which must outlive the ResultFile.
  explicit ResultFile(const solution::Solution& solution) : solution_(solution) {}

  // Throws dcol::Error when the name is empty, already added, or one of solution_keys().
  void add_section(std::string name, SectionWriter write);
  bool has_section(const std::string& name) const;

  void write(std::ostream& out) const;
  // Writes to a temporary file beside `path` and renames it, so that a reader never sees half a
  // result; throws dcol::Error when the file cannot be written.
  void write_file(const std::string& path) const;

 private:
  const solution::Solution& solution_;
  std::vector<std::pair<std::string, SectionWriter>> sections_;
};

// The top-level keys solution::write_json writes, which sections may not use.
const std::vector<std::string>& solution_keys();

// What `dcol plot` and `dcol simulate` read from a result.json besides the solution itself.
struct ResultSummary {
  std::string status;
  bool succeeded = false;
  double objective = 0.0;
  std::string name;        // the problem's name (empty when absent)
  std::string input_file;  // the problem file, as recorded (empty when absent)
  std::string input_hash;
  std::string trajectory_file;  // relative to the result's folder
  // The trajectory table's groups and their columns, in table order.
  std::vector<std::pair<std::string, std::vector<std::string>>> trajectory_columns;
};

// Throws InputError naming the file and the field on malformed input.
ResultSummary read_result_summary(const std::string& path);

}  // namespace dcol::io
