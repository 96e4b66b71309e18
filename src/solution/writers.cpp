#include "dcol/solution/writers.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>

#include "../internal/yaml_file.hpp"
#include "dcol/core/error.hpp"
#include "dcol/io/json_writer.hpp"

namespace dcol::solution {

void write_csv(std::ostream& out, const PhaseTrajectory& phase, const VectorXd& times) {
  out << "t";
  for (const auto& n : phase.state_names) out << ',' << n;
  for (const auto& n : phase.control_names) out << ',' << n;
  out << '\n';
  char buf[32];
  for (Index i = 0; i < times.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.12g", times[i]);
    out << buf;
    const VectorXd x = phase.state(times[i]);
    const VectorXd u = phase.control(times[i]);
    for (Index j = 0; j < x.size(); ++j) {
      std::snprintf(buf, sizeof buf, ",%.12g", x[j]);
      out << buf;
    }
    for (Index j = 0; j < u.size(); ++j) {
      std::snprintf(buf, sizeof buf, ",%.12g", u[j]);
      out << buf;
    }
    out << '\n';
  }
}

void write_json(std::ostream& out, const Solution& s) {
  io::JsonWriter w(out);
  w.begin_object();
  w.field("status", nlp::to_string(s.status));
  w.field("succeeded", s.succeeded());
  w.field("message", s.message);
  w.field("objective", s.objective);
  w.field("iterations", s.iterations);
  w.field("setup_seconds", s.setup_seconds);
  w.field("wall_seconds", s.wall_seconds);
  w.field("evaluation_seconds", s.evaluation_seconds);
  w.field("primal_infeasibility", s.primal_infeasibility);
  w.field("parameter_names", s.parameter_names);
  w.field("parameters", s.parameters);
  w.key("phases").begin_array();
  for (const PhaseTrajectory& p : s.phases) {
    w.begin_object();
    w.field("name", p.name);
    w.field("scheme", transcription::to_string(p.scheme));
    w.field("t0", p.t0);
    w.field("tf", p.tf);
    w.field("mesh", p.mesh.nodes());
    w.field("state_names", p.state_names);
    w.field("control_names", p.control_names);
    w.field("control_lower", p.control_lower);
    w.field("control_upper", p.control_upper);
    w.key("states").rows(p.states);
    w.key("controls").rows(p.controls);
    w.key("derivatives").rows(p.derivatives);
    w.key("mid_states").rows(p.mid_states);
    w.key("mid_controls").rows(p.mid_controls);
    w.end_object();
  }
  w.end_array();
  w.end_object();
}

namespace {

[[noreturn]] void fail(const std::string& path, const YAML::Node& node, const std::string& what) {
  std::string where = path;
  if (node.IsDefined() && node.Mark().line >= 0) {
    where +=
        ":" + std::to_string(node.Mark().line + 1) + ":" + std::to_string(node.Mark().column + 1);
  }
  throw InputError(where + ": " + what);
}

YAML::Node need(const std::string& path, const YAML::Node& parent, const char* key) {
  const YAML::Node n = parent[key];
  if (!n.IsDefined()) fail(path, parent, std::string("missing key '") + key + "'");
  return n;
}

double number(const std::string& path, const YAML::Node& n) {
  if (n.IsNull()) return std::nan("");
  try {
    return n.as<double>();
  } catch (const YAML::Exception&) {
    fail(path, n, "expected a number");
  }
}

VectorXd vector(const std::string& path, const YAML::Node& n) {
  if (!n.IsSequence()) fail(path, n, "expected an array of numbers");
  VectorXd v(n.size());
  for (std::size_t i = 0; i < n.size(); ++i) v[static_cast<Index>(i)] = number(path, n[i]);
  return v;
}

MatrixXd matrix(const std::string& path, const YAML::Node& n, Index rows) {
  if (!n.IsSequence() || static_cast<Index>(n.size()) != rows) {
    fail(path, n, "expected " + std::to_string(rows) + " rows");
  }
  MatrixXd m;
  for (Index r = 0; r < rows; ++r) {
    const VectorXd row = vector(path, n[static_cast<std::size_t>(r)]);
    if (r == 0) m.resize(rows, row.size());
    if (row.size() != m.cols())
      fail(path, n[static_cast<std::size_t>(r)], "rows of unequal length");
    m.row(r) = row.transpose();
  }
  return m;
}

std::vector<std::string> names(const std::string& path, const YAML::Node& n) {
  if (!n.IsSequence()) fail(path, n, "expected an array of names");
  std::vector<std::string> v;
  for (const auto& e : n) v.push_back(e.as<std::string>());
  return v;
}

}  // namespace

Solution read_json(const std::string& path) {
  YAML::Node root = internal::load_yaml_file(path, "result file");
  if (!root.IsMap()) fail(path, root, "expected a JSON object");
  Solution s;
  s.message = need(path, root, "message").as<std::string>();
  s.objective = number(path, need(path, root, "objective"));
  s.iterations = need(path, root, "iterations").as<int>();
  s.status = need(path, root, "succeeded").as<bool>() ? nlp::SolveStatus::kSolved
                                                      : nlp::SolveStatus::kSolverError;
  s.parameter_names = names(path, need(path, root, "parameter_names"));
  s.parameters = vector(path, need(path, root, "parameters"));
  const YAML::Node phases = need(path, root, "phases");
  if (!phases.IsSequence()) fail(path, phases, "expected an array of phases");
  for (const auto& ph : phases) {
    PhaseTrajectory p;
    p.name = need(path, ph, "name").as<std::string>();
    try {
      p.scheme = transcription::parse_scheme(need(path, ph, "scheme").as<std::string>());
      p.mesh = transcription::Mesh(vector(path, need(path, ph, "mesh")));
    } catch (const InputError& e) {
      fail(path, ph, e.what());
    }
    p.t0 = number(path, need(path, ph, "t0"));
    p.tf = number(path, need(path, ph, "tf"));
    p.state_names = names(path, need(path, ph, "state_names"));
    p.control_names = names(path, need(path, ph, "control_names"));
    const Index nx = static_cast<Index>(p.state_names.size());
    const Index nu = static_cast<Index>(p.control_names.size());
    p.states = matrix(path, need(path, ph, "states"), nx);
    p.controls = matrix(path, need(path, ph, "controls"), nu);
    p.derivatives = matrix(path, need(path, ph, "derivatives"), nx);
    const Index nodes = p.mesh.nodes().size();
    if (p.states.cols() != nodes || p.derivatives.cols() != nodes ||
        (nu > 0 && p.controls.cols() != nodes)) {
      fail(path, ph, "states, controls and derivatives need one column per mesh node");
    }
    if (nu == 0) p.controls.resize(0, nodes);
    // Optional: older files have no control bounds.
    if (ph["control_lower"].IsDefined() && ph["control_upper"].IsDefined()) {
      p.control_lower = vector(path, ph["control_lower"]);
      p.control_upper = vector(path, ph["control_upper"]);
      if (p.control_lower.size() != nu || p.control_upper.size() != nu) {
        fail(path, ph, "control bounds need one entry per control");
      }
    }
    if (p.scheme != transcription::Scheme::kTrapezoidal) {
      p.mid_states = matrix(path, need(path, ph, "mid_states"), nx);
      p.mid_controls =
          nu > 0 ? matrix(path, need(path, ph, "mid_controls"), nu) : MatrixXd(0, nodes - 1);
    }
    s.phases.push_back(std::move(p));
  }
  return s;
}

}  // namespace dcol::solution
