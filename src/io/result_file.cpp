#include "dcol/io/result_file.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "../internal/yaml_file.hpp"
#include "dcol/core/error.hpp"
#include "dcol/solution/writers.hpp"

namespace dcol::io {

const std::vector<std::string>& solution_keys() {
  static const std::vector<std::string> keys = {
      "status",           "succeeded",          "message",
      "objective",        "iterations",         "setup_seconds",
      "wall_seconds",     "evaluation_seconds", "primal_infeasibility",
      "worst_violations", "parameter_names",    "parameters",
      "phases",           "multipliers"};
  return keys;
}

void ResultFile::add_section(std::string name, SectionWriter write) {
  const auto& reserved = solution_keys();
  if (name.empty()) throw Error("a result section needs a name");
  if (std::find(reserved.begin(), reserved.end(), name) != reserved.end()) {
    throw Error("result section '" + name + "' would replace the solution's key of that name");
  }
  if (has_section(name)) throw Error("result section '" + name + "' was added twice");
  if (!write) throw Error("result section '" + name + "' has no writer");
  sections_.emplace_back(std::move(name), std::move(write));
}

bool ResultFile::has_section(const std::string& name) const {
  return std::any_of(sections_.begin(), sections_.end(),
                     [&](const auto& s) { return s.first == name; });
}

void ResultFile::write(std::ostream& out) const {
  // write_json writes one complete object; the sections are written as a second object with
  // the same writer, and the two are joined by dropping the first's closing brace and the
  // second's opening one. Both come from JsonWriter, so the layout is uniform.
  std::ostringstream solution_text;
  solution::write_json(solution_text, solution_);
  std::string text = solution_text.str();
  if (sections_.empty()) {
    out << text;
    return;
  }
  std::ostringstream sections_text;
  JsonWriter w(sections_text);
  w.begin_object();
  for (const auto& [name, write] : sections_) {
    w.key(name);
    write(w);
  }
  w.end_object();
  const std::string extra = sections_text.str();
  const std::size_t close = text.rfind('}');
  const std::size_t open = extra.find('{');
  const std::size_t extra_close = extra.rfind('}');
  if (close == std::string::npos || open == std::string::npos || extra_close <= open) {
    throw Error("result file: the solution or a section did not write a JSON object");
  }
  std::string head = text.substr(0, close);
  while (!head.empty() && (head.back() == '\n' || head.back() == ' ')) head.pop_back();
  const bool solution_empty = !head.empty() && head.back() == '{';
  out << head << (solution_empty ? "" : ",") << extra.substr(open + 1, extra_close - open - 1)
      << "}\n";
}

void ResultFile::write_file(const std::string& path) const {
  const std::string temporary = path + ".partial";
  {
    std::ofstream out(temporary, std::ios::binary);
    if (!out) throw Error("cannot write '" + temporary + "'");
    write(out);
    out.flush();
    if (!out) throw Error("cannot write '" + temporary + "'");
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    throw Error("cannot write '" + path + "'");
  }
}

namespace {

[[noreturn]] void fail(const std::string& path, const YAML::Node& n, const std::string& what) {
  std::string where = path;
  if (n.IsDefined() && n.Mark().line >= 0) {
    where += ":" + std::to_string(n.Mark().line + 1) + ":" + std::to_string(n.Mark().column + 1);
  }
  throw InputError(where + ": " + what);
}

std::string text(const std::string& path, const YAML::Node& n, const char* what) {
  if (!n.IsScalar()) fail(path, n, std::string("expected a string for '") + what + "'");
  return n.Scalar();
}

}  // namespace

ResultSummary read_result_summary(const std::string& path) {
  YAML::Node root = internal::load_yaml_file(path, "result file");
  if (!root.IsMap()) fail(path, root, "expected a JSON object");
  ResultSummary s;
  try {
    if (!root["status"] || !root["objective"] || !root["succeeded"]) {
      fail(path, root, "not a dcol result: 'status', 'succeeded' or 'objective' is missing");
    }
    s.status = text(path, root["status"], "status");
    s.succeeded = root["succeeded"].as<bool>();
    s.objective = root["objective"].IsNull() ? 0.0 : root["objective"].as<double>();
    const YAML::Node input = root["input"];
    if (input.IsMap()) {
      if (input["name"]) s.name = text(path, input["name"], "input.name");
      if (input["file"]) s.input_file = text(path, input["file"], "input.file");
      if (input["hash"]) s.input_hash = text(path, input["hash"], "input.hash");
    }
    const YAML::Node trajectory = root["trajectory"];
    if (trajectory.IsMap()) {
      if (trajectory["file"]) s.trajectory_file = text(path, trajectory["file"], "trajectory.file");
      const YAML::Node columns = trajectory["columns"];
      if (columns.IsMap()) {
        for (const auto& kv : columns) {
          const YAML::Node group = kv.second;
          if (!group.IsSequence()) fail(path, group, "expected a list of column names");
          std::vector<std::string> names;
          for (const auto& c : group) names.push_back(text(path, c, "trajectory.columns"));
          s.trajectory_columns.emplace_back(kv.first.Scalar(), std::move(names));
        }
      }
    }
  } catch (const YAML::Exception& e) {
    throw InputError(path + ":" + std::to_string(e.mark.line + 1) + ":" +
                     std::to_string(e.mark.column + 1) + ": malformed result: " + e.msg);
  }
  return s;
}

}  // namespace dcol::io
