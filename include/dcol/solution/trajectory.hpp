// The continuous trajectory of one phase, rebuilt with its scheme's own interpolant:
//  - trapezoidal: states quadratic (x' = f at both nodes' linear blend), controls linear;
//  - separated Hermite-Simpson: states cubic Hermite, controls quadratic through the midpoint;
//  - compressed Hermite-Simpson: states cubic Hermite, controls linear.
// Times are absolute; queries outside [t0, tf] are clamped to the ends. The NLP enforces control
// bounds only at its points: a quadratic control through a bang-bang switch overshoots between
// them. control() is the scheme's own interpolant (what the collocation equations integrate, and
// what simulation and error estimates use); admissible_control() clamps it into the bounds.
#pragma once

#include <string>
#include <vector>

#include "dcol/core/types.hpp"
#include "dcol/transcription/mesh.hpp"
#include "dcol/transcription/scheme.hpp"

namespace dcol::solution {

class PhaseTrajectory {
 public:
  std::string name;
  transcription::Scheme scheme = transcription::Scheme::kHermiteSimpsonSeparated;
  transcription::Mesh mesh;
  double t0 = 0.0;
  double tf = 1.0;
  std::vector<std::string> state_names;
  std::vector<std::string> control_names;
  MatrixXd states;         // nx x (N + 1), at the nodes
  MatrixXd controls;       // nu x (N + 1)
  MatrixXd derivatives;    // nx x (N + 1): f at the nodes
  MatrixXd mid_states;     // nx x N: Hermite-Simpson midpoint states (separated: variables)
  MatrixXd mid_controls;   // nu x N: separated: variables; compressed: node averages
  VectorXd control_lower;  // bounds for the interpolant (empty: none)
  VectorXd control_upper;
  // Estimates from the NLP's multipliers (adjoints.hpp); empty when there were none.
  MatrixXd costates;          // nx x (N + 1): lambda at the nodes
  VectorXd hamiltonian;       // N + 1: H = L + lambda^T f at the nodes
  MatrixXd path_multipliers;  // (path outputs) x (N + 1): multiplier densities at the nodes
  // Densities of the bound multipliers of (x, u) at the nodes (multiplier / (T w)), and of the
  // separated scheme's interpolation-defect multipliers per interval (multiplier / h): what a
  // warm start on another mesh needs.
  MatrixXd bound_lower_density;  // (nx + nu) x (N + 1)
  MatrixXd bound_upper_density;
  MatrixXd interpolation_density;  // nx x N
  VectorXd boundary_multipliers;   // the phase's boundary rows, then the duration row if any

  int num_states() const { return static_cast<int>(states.rows()); }
  int num_controls() const { return static_cast<int>(controls.rows()); }
  int intervals() const { return mesh.intervals(); }
  double time_of(double tau) const { return t0 + tau * (tf - t0); }
  VectorXd node_times() const;

  VectorXd state(double t) const;
  VectorXd control(double t) const;
  // control(t) clamped into the control bounds (when known).
  VectorXd admissible_control(double t) const;
  // The interpolant's time derivative (for defect estimates).
  VectorXd state_rate(double t) const;
  void sample(const VectorXd& times, MatrixXd& states_out, MatrixXd& controls_out) const;
  // Linear between nodes; empty vectors without estimates.
  VectorXd costate(double t) const;
  double hamiltonian_at(double t) const;

 private:
  // Interval and local coordinate s in [0, 1] of time t.
  int locate(double t, double& s) const;
};

// Times spread uniformly over [t0, tf] plus every node, sorted: a dense grid for reports.
VectorXd dense_times(const PhaseTrajectory& phase, int per_interval);

}  // namespace dcol::solution
