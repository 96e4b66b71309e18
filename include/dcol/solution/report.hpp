// A summary of a solved trajectory for people: per phase, the mesh size, where each path
// constraint is active (the contiguous time intervals where it lies within `active_tolerance` of
// a bound, sampled densely), the share of time each control spends at a bound (within
// `bound_tolerance` of the bound's size), the controls along each active interval, each state's
// value at tf and largest magnitude, and the Hamiltonian's mean and spread.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "dcol/ocp/problem.hpp"
#include "dcol/solution/adjoints.hpp"
#include "dcol/solution/solution.hpp"

namespace dcol::solution {

struct ReportOptions {
  double active_tolerance = 1e-3;  // absolute, in the constraint's units
  double bound_tolerance = 1e-2;   // relative to max(|lower|, |upper|)
  int samples_per_interval = 20;
};

struct PhaseReport {
  std::string name;
  int intervals = 0;
  int points = 0;  // grid points (nodes)
  double t0 = 0.0, tf = 0.0;
  struct Active {
    std::string constraint;
    std::vector<std::pair<double, double>> intervals;
    struct ControlRange {
      std::string control;
      double mean = 0.0, min = 0.0, max = 0.0;
    };
    // Per interval, per control: its mean, smallest and largest value on the interval.
    std::vector<std::vector<ControlRange>> controls;
  };
  std::vector<Active> active;
  std::vector<std::pair<std::string, double>> control_at_bound;  // share of [t0, tf] in [0, 1]
  std::vector<std::pair<std::string, double>> final_state;
  std::vector<std::pair<std::string, double>> max_abs_state;
  HamiltonianSummary hamiltonian;  // over the grid points (adjoints.hpp); none without multipliers
};

struct Report {
  std::vector<PhaseReport> phases;
};

Report make_report(const ocp::Problem& problem, const Solution& solution,
                   const ReportOptions& options = {});

}  // namespace dcol::solution
