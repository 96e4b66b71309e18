// The trajectory table of a result (trajectory.csv): one row per sample time of each phase, on a
// dense grid (solution::dense_times: uniform samples plus every node), with the columns
//   phase, t, <group 1 columns>, <group 2 columns>, ...
// A group is a named set of columns with a sampler that fills one phase's values at a time. The
// standard groups are the states, the controls and the path constraint values; other components
// add theirs (adjoints, the Hamiltonian, ...) with add_group, and the table and the result's
// column listing (write_columns) pick them up without further changes.
//
// Phases may have different columns: a group's columns are the union over the phases in order of
// first appearance, and a phase leaves the cells of columns it does not have empty.
#pragma once

#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "dcol/io/json_writer.hpp"
#include "dcol/ocp/problem.hpp"
#include "dcol/solution/solution.hpp"

namespace dcol::io {

class TrajectoryTable {
 public:
  // Writes the values of phase `phase`'s columns (in its own column order) at time t into out.
  using Sampler = std::function<void(int phase, double t, double* out)>;
  struct Group {
    std::string name;                               // "states", "controls", "path", ...
    std::vector<std::vector<std::string>> columns;  // per phase of the solution
    Sampler sample;
  };

  // Keeps a reference to `solution`, which must outlive the table. Samples per interval >= 1.
  TrajectoryTable(const solution::Solution& solution, int samples_per_interval);

  // Throws dcol::Error when the group has the wrong number of phases, lacks a sampler, reuses a
  // group name, or names a column another group (or "phase", "t") already has.
  void add_group(Group group);
  const std::vector<Group>& groups() const { return groups_; }
  // A group's columns: the union over the phases, in order of first appearance.
  std::vector<std::string> columns(const Group& group) const;
  int samples_per_interval() const { return samples_per_interval_; }

  void write_csv(std::ostream& out) const;
  // The "columns" object of the result's trajectory section: {group name: [columns], ...}.
  void write_columns(JsonWriter& w) const;

 private:
  const solution::Solution& solution_;
  int samples_per_interval_;
  std::vector<Group> groups_;
};

TrajectoryTable::Group state_group(const solution::Solution& solution);
TrajectoryTable::Group control_group(const solution::Solution& solution);
// The path constraints' values at [x(t), u(t), p, t] from the solution's interpolants; columns
// "path.<name>", or "path.<name>[i]" for a constraint with several outputs. `problem` must be
// the one solved and outlive the group.
TrajectoryTable::Group path_group(const solution::Solution& solution, const ocp::Problem& problem);

}  // namespace dcol::io
