#include "dcol/io/trajectory_table.hpp"

#include <algorithm>
#include <memory>
#include <set>

#include "../internal/general_format.hpp"
#include "dcol/core/error.hpp"
#include "dcol/solution/trajectory.hpp"

namespace dcol::io {

TrajectoryTable::TrajectoryTable(const solution::Solution& solution, int samples_per_interval)
    : solution_(solution), samples_per_interval_(std::max(1, samples_per_interval)) {}

std::vector<std::string> TrajectoryTable::columns(const Group& group) const {
  std::vector<std::string> all;
  for (const auto& phase : group.columns) {
    for (const std::string& c : phase) {
      if (std::find(all.begin(), all.end(), c) == all.end()) all.push_back(c);
    }
  }
  return all;
}

void TrajectoryTable::add_group(Group group) {
  if (group.columns.size() != solution_.phases.size()) {
    throw Error("trajectory group '" + group.name + "' has columns for " +
                std::to_string(group.columns.size()) + " phases; the solution has " +
                std::to_string(solution_.phases.size()));
  }
  if (!group.sample) throw Error("trajectory group '" + group.name + "' has no sampler");
  std::set<std::string> taken = {"phase", "t"};
  for (const Group& g : groups_) {
    if (g.name == group.name) throw Error("trajectory group '" + group.name + "' exists already");
    for (const std::string& c : columns(g)) taken.insert(c);
  }
  for (const std::string& c : columns(group)) {
    if (taken.count(c) != 0) {
      throw Error("trajectory group '" + group.name + "' reuses the column name '" + c + "'");
    }
  }
  groups_.push_back(std::move(group));
}

void TrajectoryTable::write_csv(std::ostream& out) const {
  std::vector<std::vector<std::string>> group_columns;
  out << "phase,t";
  for (const Group& g : groups_) {
    group_columns.push_back(columns(g));
    for (const std::string& c : group_columns.back()) out << ',' << c;
  }
  out << '\n';
  std::vector<double> values;
  for (std::size_t ph = 0; ph < solution_.phases.size(); ++ph) {
    const solution::PhaseTrajectory& phase = solution_.phases[ph];
    const VectorXd times = solution::dense_times(phase, samples_per_interval_);
    // Where each of this phase's values goes among the group's columns.
    std::vector<std::vector<int>> slots(groups_.size());
    for (std::size_t g = 0; g < groups_.size(); ++g) {
      const auto& own = groups_[g].columns[ph];
      slots[g].assign(group_columns[g].size(), -1);
      for (std::size_t i = 0; i < own.size(); ++i) {
        const auto it = std::find(group_columns[g].begin(), group_columns[g].end(), own[i]);
        slots[g][it - group_columns[g].begin()] = static_cast<int>(i);
      }
    }
    for (Index k = 0; k < times.size(); ++k) {
      out << phase.name << ',';
      internal::write_general(out, times[k], 12);
      for (std::size_t g = 0; g < groups_.size(); ++g) {
        values.assign(groups_[g].columns[ph].size(), 0.0);
        if (!values.empty()) groups_[g].sample(static_cast<int>(ph), times[k], values.data());
        for (int slot : slots[g]) {
          out << ',';
          if (slot < 0) continue;
          internal::write_general(out, values[slot], 12);
        }
      }
      out << '\n';
    }
  }
}

void TrajectoryTable::write_columns(JsonWriter& w) const {
  w.begin_object();
  for (const Group& g : groups_) w.field(g.name, columns(g));
  w.end_object();
}

TrajectoryTable::Group state_group(const solution::Solution& solution) {
  TrajectoryTable::Group g;
  g.name = "states";
  for (const auto& p : solution.phases) g.columns.push_back(p.state_names);
  g.sample = [&solution](int phase, double t, double* out) {
    const VectorXd x = solution.phases[phase].state(t);
    std::copy(x.data(), x.data() + x.size(), out);
  };
  return g;
}

TrajectoryTable::Group control_group(const solution::Solution& solution) {
  TrajectoryTable::Group g;
  g.name = "controls";
  for (const auto& p : solution.phases) g.columns.push_back(p.control_names);
  g.sample = [&solution](int phase, double t, double* out) {
    const VectorXd u = solution.phases[phase].control(t);
    std::copy(u.data(), u.data() + u.size(), out);
  };
  return g;
}

namespace {

// Per phase, per path constraint: a workspace and room for its input point.
struct PathScratch {
  std::vector<std::vector<ad::VectorFunction::Workspace>> workspaces;
  std::vector<double> z;
};

}  // namespace

TrajectoryTable::Group path_group(const solution::Solution& solution, const ocp::Problem& problem) {
  if (problem.num_phases() != static_cast<int>(solution.phases.size())) {
    throw Error("path_group: the solution and the problem have different phase counts");
  }
  TrajectoryTable::Group g;
  g.name = "path";
  auto scratch = std::make_shared<PathScratch>();
  for (int ph = 0; ph < problem.num_phases(); ++ph) {
    std::vector<std::string> names;
    std::vector<ad::VectorFunction::Workspace> ws;
    for (const ocp::BoundedFunction& c : problem.phase(ph).path_constraints()) {
      const int m = c.function.num_outputs();
      for (int i = 0; i < m; ++i) {
        names.push_back("path." + c.name + (m > 1 ? "[" + std::to_string(i) + "]" : ""));
      }
      ws.push_back(c.function.make_workspace());
    }
    g.columns.push_back(std::move(names));
    scratch->workspaces.push_back(std::move(ws));
  }
  g.sample = [&solution, &problem, scratch](int ph, double t, double* out) {
    const ocp::Phase& phase = problem.phase(ph);
    const VectorXd x = solution.phases[ph].state(t);
    const VectorXd u = solution.phases[ph].control(t);
    const VectorXd& p = solution.parameters;
    auto& z = scratch->z;
    z.assign(static_cast<std::size_t>(phase.point_inputs()), 0.0);
    std::copy(x.data(), x.data() + x.size(), z.begin());
    std::copy(u.data(), u.data() + u.size(), z.begin() + x.size());
    const Index np = std::min<Index>(p.size(), phase.num_parameters());
    std::copy(p.data(), p.data() + np, z.begin() + x.size() + u.size());
    z.back() = t;
    int offset = 0;
    const auto& constraints = phase.path_constraints();
    for (std::size_t c = 0; c < constraints.size(); ++c) {
      constraints[c].function.eval(scratch->workspaces[ph][c], z.data(), out + offset);
      offset += constraints[c].function.num_outputs();
    }
  };
  return g;
}

}  // namespace dcol::io
