#include "dcol/solution/writers.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <limits>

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
  w.key("worst_violations").begin_array();
  for (const ConstraintViolation& v : s.worst_violations) {
    w.begin_object();
    w.field("row", v.row);
    w.field("value", v.value);
    w.field("violation", v.violation);
    w.end_object();
  }
  w.end_array();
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
    if (p.costates.cols() > 0) {
      // The multiplier estimates, so that a saved result warm-starts the dual side as well.
      w.key("multipliers").begin_object();
      w.key("costates").rows(p.costates);
      w.field("hamiltonian", p.hamiltonian);
      w.key("path").rows(p.path_multipliers);
      w.key("bound_lower").rows(p.bound_lower_density);
      w.key("bound_upper").rows(p.bound_upper_density);
      w.key("interpolation").rows(p.interpolation_density);
      w.field("boundary", p.boundary_multipliers);
      w.end_object();
    }
    w.end_object();
  }
  w.end_array();
  if (!s.time_bound_multipliers.empty()) {
    w.key("multipliers").begin_object();
    w.field("linkage", s.linkage_multipliers);
    w.key("time_bounds").begin_array();
    for (const Eigen::Vector4d& z : s.time_bound_multipliers) w.value(VectorXd(z));
    w.end_array();
    w.field("parameter_lower", s.parameter_lower_multipliers);
    w.field("parameter_upper", s.parameter_upper_multipliers);
    w.end_object();
  }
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

// Bounds of a variable: JSON has no infinity, so the writer gives an absent bound (+-inf) as null,
// which reads back as `absent` (-inf for a lower bound, +inf for an upper one).
VectorXd bounds(const std::string& path, const YAML::Node& n, double absent) {
  VectorXd v = vector(path, n);
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (n[i].IsNull()) v[static_cast<Index>(i)] = absent;
  }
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

// What a solve starts from (values or multipliers) must be finite: NaN (null) would start it
// from garbage. `kind` names it in the message.
template <class M>
M finite(const std::string& path, const YAML::Node& n, M m, const char* key, const char* kind) {
  if (!m.allFinite()) fail(path, n, std::string(key) + ": " + kind + " must be finite");
  return m;
}
VectorXd finite_values(const std::string& path, const YAML::Node& n, const char* key) {
  return finite(path, n, vector(path, n), key, "values");
}
MatrixXd finite_values(const std::string& path, const YAML::Node& n, Index rows, const char* key) {
  return finite(path, n, matrix(path, n, rows), key, "values");
}
VectorXd finite_multipliers(const std::string& path, const YAML::Node& n, const char* key) {
  return finite(path, n, vector(path, n), key, "multipliers");
}

// The multiplier estimates of a phase, each with the shape write_json gave it. Rows of a matrix
// without columns are written as empty arrays, so a matrix may have no rows at all.
void read_multipliers(const std::string& path, const YAML::Node& m, PhaseTrajectory& p) {
  const Index nx = static_cast<Index>(p.state_names.size());
  const Index nu = static_cast<Index>(p.control_names.size());
  const Index nodes = p.mesh.nodes().size();
  auto shaped = [&](const char* key, Index rows, Index cols) {
    const YAML::Node n = need(path, m, key);
    if (n.IsSequence() && n.size() == 0 && rows * cols == 0) return MatrixXd(rows, cols);
    const MatrixXd a = matrix(path, n, rows);
    if (a.cols() != cols) {
      fail(path, n, std::string(key) + ": expected " + std::to_string(cols) + " columns");
    }
    return finite(path, n, a, key, "multipliers");
  };
  p.costates = shaped("costates", nx, nodes);
  p.hamiltonian = vector(path, need(path, m, "hamiltonian"));
  if (p.hamiltonian.size() != nodes && p.hamiltonian.size() != 0) {
    fail(path, m, "hamiltonian: expected one value per node");
  }
  const YAML::Node path_rows = need(path, m, "path");
  p.path_multipliers = shaped("path", path_rows.IsSequence() ? path_rows.size() : 0, nodes);
  p.bound_lower_density = shaped("bound_lower", nx + nu, nodes);
  p.bound_upper_density = shaped("bound_upper", nx + nu, nodes);
  // Only the separated Hermite-Simpson scheme has interpolation rows.
  const YAML::Node interpolation = need(path, m, "interpolation");
  if (!interpolation.IsSequence() || interpolation.size() > 0) {
    p.interpolation_density = shaped("interpolation", nx, nodes - 1);
  }
  p.boundary_multipliers = finite_multipliers(path, need(path, m, "boundary"), "boundary");
}

}  // namespace

Solution read_json(const std::string& path, bool multipliers) {
  YAML::Node root = internal::load_yaml_file(path, "result file");
  if (!root.IsMap()) fail(path, root, "expected a JSON object");
  Solution s;
  s.message = need(path, root, "message").as<std::string>();
  s.objective = number(path, need(path, root, "objective"));
  s.iterations = need(path, root, "iterations").as<int>();
  s.status = need(path, root, "succeeded").as<bool>() ? nlp::SolveStatus::kSolved
                                                      : nlp::SolveStatus::kSolverError;
  s.parameter_names = names(path, need(path, root, "parameter_names"));
  s.parameters = finite_values(path, need(path, root, "parameters"), "parameters");
  const YAML::Node phases = need(path, root, "phases");
  if (!phases.IsSequence()) fail(path, phases, "expected an array of phases");
  for (const auto& ph : phases) {
    PhaseTrajectory p;
    p.name = need(path, ph, "name").as<std::string>();
    try {
      p.scheme = transcription::parse_scheme(need(path, ph, "scheme").as<std::string>());
      p.mesh = transcription::Mesh(finite_values(path, need(path, ph, "mesh"), "mesh"));
    } catch (const InputError& e) {
      fail(path, ph, e.what());
    }
    p.t0 = number(path, need(path, ph, "t0"));
    p.tf = number(path, need(path, ph, "tf"));
    if (!std::isfinite(p.t0) || !std::isfinite(p.tf)) fail(path, ph, "t0 and tf must be finite");
    p.state_names = names(path, need(path, ph, "state_names"));
    p.control_names = names(path, need(path, ph, "control_names"));
    const Index nx = static_cast<Index>(p.state_names.size());
    const Index nu = static_cast<Index>(p.control_names.size());
    p.states = finite_values(path, need(path, ph, "states"), nx, "states");
    p.controls = finite_values(path, need(path, ph, "controls"), nu, "controls");
    p.derivatives = matrix(path, need(path, ph, "derivatives"), nx);
    const Index nodes = p.mesh.nodes().size();
    if (p.states.cols() != nodes || p.derivatives.cols() != nodes ||
        (nu > 0 && p.controls.cols() != nodes)) {
      fail(path, ph, "states, controls and derivatives need one column per mesh node");
    }
    if (nu == 0) p.controls.resize(0, nodes);
    // Optional: older files have no control bounds.
    if (ph["control_lower"].IsDefined() && ph["control_upper"].IsDefined()) {
      const double inf = std::numeric_limits<double>::infinity();
      p.control_lower = bounds(path, ph["control_lower"], -inf);
      p.control_upper = bounds(path, ph["control_upper"], inf);
      if (p.control_lower.size() != nu || p.control_upper.size() != nu) {
        fail(path, ph, "control bounds need one entry per control");
      }
    }
    if (p.scheme != transcription::Scheme::kTrapezoidal) {
      p.mid_states = finite_values(path, need(path, ph, "mid_states"), nx, "mid_states");
      p.mid_controls = nu > 0
                           ? finite_values(path, need(path, ph, "mid_controls"), nu, "mid_controls")
                           : MatrixXd(0, nodes - 1);
    }
    // Optional: results of solves without multipliers, and older files.
    if (const YAML::Node m = ph["multipliers"]; multipliers && m.IsDefined()) {
      read_multipliers(path, m, p);
    }
    s.phases.push_back(std::move(p));
  }
  if (const YAML::Node m = root["multipliers"]; multipliers && m.IsDefined()) {
    s.linkage_multipliers = finite_multipliers(path, need(path, m, "linkage"), "linkage");
    const YAML::Node times = need(path, m, "time_bounds");
    if (!times.IsSequence() || times.size() != s.phases.size()) {
      fail(path, times, "expected one array of 4 time-bound multipliers per phase");
    }
    for (const auto& t : times) {
      const VectorXd z = finite_multipliers(path, t, "time_bounds");
      if (z.size() != 4) fail(path, t, "expected 4 time-bound multipliers");
      s.time_bound_multipliers.emplace_back(z);
    }
    s.parameter_lower_multipliers =
        finite_multipliers(path, need(path, m, "parameter_lower"), "parameter_lower");
    s.parameter_upper_multipliers =
        finite_multipliers(path, need(path, m, "parameter_upper"), "parameter_upper");
    if (s.parameter_lower_multipliers.size() != s.parameters.size() ||
        s.parameter_upper_multipliers.size() != s.parameters.size()) {
      fail(path, m, "parameter multipliers need one entry per parameter");
    }
  }
  return s;
}

}  // namespace dcol::solution
