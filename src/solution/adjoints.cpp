#include "dcol/solution/adjoints.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dcol/ocp/evaluator.hpp"

namespace dcol::solution {

using transcription::Scheme;

double node_weight(const transcription::PhaseLayout& pl, int k) {
  const bool simpson = pl.scheme == Scheme::kHermiteSimpsonSeparated;
  const double per_side = simpson ? 1.0 / 6.0 : 0.5;
  double w = 0.0;
  if (k > 0) w += pl.mesh.width(k - 1) * per_side;
  if (k < pl.mesh.intervals()) w += pl.mesh.width(k) * per_side;
  return w;
}

void estimate_adjoints(const transcription::Transcription& nlp, const nlp::StartPoint& point,
                       const VectorXd& parameters, std::vector<PhaseTrajectory>& phases) {
  const VectorXd& nu = point.constraint_multipliers;
  if (nu.size() != nlp.num_constraints()) return;
  const transcription::Layout& layout = nlp.layout();
  for (std::size_t ph = 0; ph < phases.size(); ++ph) {
    const transcription::PhaseLayout& pl = layout.phases[ph];
    PhaseTrajectory& t = phases[ph];
    const int nx = pl.num_states, n = pl.mesh.intervals();
    const double duration = t.tf - t.t0;
    const int rows = pl.defect_rows_per_interval;
    auto simpson = [&](int k) -> VectorXd { return nu.segment(pl.defect_row + k * rows, nx); };
    MatrixXd lambda(nx, n + 1);
    if (pl.scheme == Scheme::kHermiteSimpsonSeparated) {
      auto interp = [&](int k) -> VectorXd {
        return nu.segment(pl.defect_row + k * rows + nx, nx);
      };
      // The one-sided estimates err by O(h) with opposite signs; weighting each by the other
      // side's width cancels that term on non-uniform meshes.
      for (int k = 0; k <= n; ++k) {
        const double wl = k < n ? pl.mesh.width(k) : 0.0;      // weight of the left estimate
        const double wr = k > 0 ? pl.mesh.width(k - 1) : 0.0;  // weight of the right estimate
        VectorXd sum = VectorXd::Zero(nx);
        if (k < n) sum -= (wr > 0 ? wr : 1.0) * (simpson(k) + 0.5 * interp(k));
        if (k > 0) sum -= (wl > 0 ? wl : 1.0) * (simpson(k - 1) - 0.5 * interp(k - 1));
        lambda.col(k) =
            sum / ((k < n ? (wr > 0 ? wr : 1.0) : 0.0) + (k > 0 ? (wl > 0 ? wl : 1.0) : 0.0));
      }
      // The one-sided end estimates are first order; the interior ones are not: extrapolate
      // quadratically from the three nearest interior nodes.
      if (n >= 4) {
        auto extrapolate = [&](int end, int a, int b, int c) {
          const double t = pl.mesh.node(end), ta = pl.mesh.node(a), tb = pl.mesh.node(b),
                       tc = pl.mesh.node(c);
          lambda.col(end) = (t - tb) * (t - tc) / ((ta - tb) * (ta - tc)) * lambda.col(a) +
                            (t - ta) * (t - tc) / ((tb - ta) * (tb - tc)) * lambda.col(b) +
                            (t - ta) * (t - tb) / ((tc - ta) * (tc - tb)) * lambda.col(c);
        };
        extrapolate(0, 1, 2, 3);
        extrapolate(n, n - 1, n - 2, n - 3);
      }
    } else {
      // -nu_k at the interval midpoints, interpolated (extrapolated) to the nodes.
      for (int k = 0; k <= n; ++k) {
        const int a = std::clamp(k - 1, 0, std::max(0, n - 2));
        const int b = std::min(a + 1, n - 1);
        if (a == b) {
          lambda.col(k) = -simpson(a);
          continue;
        }
        const double ta = pl.mesh.midpoint(a), tb = pl.mesh.midpoint(b);
        const double s = (pl.mesh.node(k) - ta) / (tb - ta);
        lambda.col(k) = -((1 - s) * simpson(a) + s * simpson(b));
      }
    }
    t.costates = lambda;

    // Path multiplier densities at the nodes.
    const ocp::Phase& phase = nlp.problem().phase(static_cast<int>(ph));
    ocp::PhaseEvaluator eval(phase);
    const int np_out = eval.num_path_outputs();
    t.path_multipliers.resize(np_out, n + 1);
    for (int k = 0; k <= n && np_out > 0; ++k) {
      t.path_multipliers.col(k) = nu.segment(pl.path_row + k * pl.path_rows_per_point, np_out) /
                                  (duration * node_weight(pl, k));
    }

    // Densities for warm starts on other meshes.
    const int stride = pl.num_states + pl.num_controls;
    t.bound_lower_density.resize(stride, n + 1);
    t.bound_upper_density.resize(stride, n + 1);
    for (int k = 0; k <= n; ++k) {
      const double w = duration * node_weight(pl, k);
      t.bound_lower_density.col(k) = point.bound_lower_multipliers.segment(pl.node[k], stride) / w;
      t.bound_upper_density.col(k) = point.bound_upper_multipliers.segment(pl.node[k], stride) / w;
    }
    if (pl.scheme == Scheme::kHermiteSimpsonSeparated) {
      t.interpolation_density.resize(nx, n);
      for (int k = 0; k < n; ++k) {
        t.interpolation_density.col(k) =
            nu.segment(pl.defect_row + k * rows + nx, nx) / (duration * pl.mesh.width(k));
      }
    }
    t.boundary_multipliers = nu.segment(pl.boundary_row, pl.boundary_rows + (pl.duration_row >= 0));

    t.hamiltonian.resize(n + 1);
    VectorXd f(nx);
    for (int k = 0; k <= n; ++k) {
      const double time = t.time_of(pl.mesh.node(k));
      const VectorXd x = t.states.col(k), u = t.controls.col(k);
      try {
        eval.dynamics(x, u, parameters, time, f);
        t.hamiltonian[k] = eval.lagrange(x, u, parameters, time) + lambda.col(k).dot(f);
      } catch (const std::exception&) {
        t.hamiltonian[k] = std::nan("");
      }
    }
  }
}

HamiltonianSummary summarize_hamiltonian(const PhaseTrajectory& phase) {
  HamiltonianSummary s;
  const VectorXd& h = phase.hamiltonian;
  s.points = static_cast<int>(h.size());
  if (s.points == 0) return s;
  s.not_finite = static_cast<int>((!h.array().isFinite()).count());
  // maxCoeff and minCoeff are undefined with NaN: mean and spread only of a finite H.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  s.mean = s.not_finite == 0 ? h.mean() : nan;
  s.spread = s.not_finite == 0 ? h.maxCoeff() - h.minCoeff() : nan;
  return s;
}

}  // namespace dcol::solution
