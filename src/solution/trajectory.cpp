#include "dcol/solution/trajectory.hpp"

#include <algorithm>
#include <cmath>

namespace dcol::solution {

using transcription::Scheme;

VectorXd PhaseTrajectory::node_times() const {
  VectorXd t(mesh.nodes().size());
  for (Index k = 0; k < t.size(); ++k) t[k] = time_of(mesh.node(static_cast<int>(k)));
  return t;
}

int PhaseTrajectory::locate(double t, double& s) const {
  const double duration = tf - t0;
  const double tau = duration != 0.0 ? (t - t0) / duration : 0.0;
  const int k = mesh.interval_of(tau);
  s = std::clamp((tau - mesh.node(k)) / mesh.width(k), 0.0, 1.0);
  return k;
}

VectorXd PhaseTrajectory::state(double t) const {
  double s = 0.0;
  const int k = locate(t, s);
  const double h = (tf - t0) * mesh.width(k);
  const auto xa = states.col(k), xb = states.col(k + 1);
  const auto fa = derivatives.col(k), fb = derivatives.col(k + 1);
  if (scheme == Scheme::kTrapezoidal) {
    return xa + h * (s * fa + 0.5 * s * s * (fb - fa));
  }
  const double h00 = 2 * s * s * s - 3 * s * s + 1, h10 = s * s * s - 2 * s * s + s;
  const double h01 = -2 * s * s * s + 3 * s * s, h11 = s * s * s - s * s;
  return h00 * xa + h10 * h * fa + h01 * xb + h11 * h * fb;
}

VectorXd PhaseTrajectory::state_rate(double t) const {
  double s = 0.0;
  const int k = locate(t, s);
  const double h = (tf - t0) * mesh.width(k);
  const auto xa = states.col(k), xb = states.col(k + 1);
  const auto fa = derivatives.col(k), fb = derivatives.col(k + 1);
  if (scheme == Scheme::kTrapezoidal) return fa + s * (fb - fa);
  const double d00 = 6 * s * s - 6 * s, d10 = 3 * s * s - 4 * s + 1;
  const double d01 = -6 * s * s + 6 * s, d11 = 3 * s * s - 2 * s;
  return (d00 * xa + d01 * xb) / h + d10 * fa + d11 * fb;
}

VectorXd PhaseTrajectory::admissible_control(double t) const {
  VectorXd u = control(t);
  if (control_lower.size() == u.size()) u = u.cwiseMax(control_lower).cwiseMin(control_upper);
  return u;
}

VectorXd PhaseTrajectory::control(double t) const {
  double s = 0.0;
  const int k = locate(t, s);
  const auto ua = controls.col(k), ub = controls.col(k + 1);
  VectorXd u;
  if (scheme == Scheme::kHermiteSimpsonSeparated) {
    const auto um = mid_controls.col(k);
    // Lagrange basis on s = 0, 1/2, 1.
    u = (2 * s - 1) * (s - 1) * ua + 4 * s * (1 - s) * um + s * (2 * s - 1) * ub;
  } else {
    u = (1 - s) * ua + s * ub;
  }
  if (control_lower.size() == u.size()) u = u.cwiseMax(control_lower).cwiseMin(control_upper);
  return u;
}

VectorXd PhaseTrajectory::costate(double t) const {
  if (costates.cols() == 0) return {};
  double s = 0.0;
  const int k = locate(t, s);
  return (1 - s) * costates.col(k) + s * costates.col(k + 1);
}

double PhaseTrajectory::hamiltonian_at(double t) const {
  if (hamiltonian.size() == 0) return std::nan("");
  double s = 0.0;
  const int k = locate(t, s);
  return (1 - s) * hamiltonian[k] + s * hamiltonian[k + 1];
}

void PhaseTrajectory::sample(const VectorXd& times, MatrixXd& states_out,
                             MatrixXd& controls_out) const {
  states_out.resize(num_states(), times.size());
  controls_out.resize(num_controls(), times.size());
  for (Index i = 0; i < times.size(); ++i) {
    states_out.col(i) = state(times[i]);
    controls_out.col(i) = control(times[i]);
  }
}

VectorXd dense_times(const PhaseTrajectory& phase, int per_interval) {
  const int n = phase.intervals();
  std::vector<double> t;
  t.reserve(static_cast<std::size_t>(n) * per_interval + 1);
  for (int k = 0; k < n; ++k) {
    for (int j = 0; j < per_interval; ++j) {
      t.push_back(phase.time_of(phase.mesh.node(k) + phase.mesh.width(k) * j / per_interval));
    }
  }
  t.push_back(phase.tf);
  return Eigen::Map<VectorXd>(t.data(), static_cast<Index>(t.size()));
}

}  // namespace dcol::solution
