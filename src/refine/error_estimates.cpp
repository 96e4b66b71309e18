#include "dcol/refine/error_estimates.hpp"

#include <algorithm>
#include <cmath>

#include "dcol/ocp/evaluator.hpp"

namespace dcol::refine {

namespace {

constexpr int kSimpsonPanels = 16;

double violation_of(const VectorXd& v, const VectorXd& lower, const VectorXd& upper) {
  double worst = 0.0;
  for (Index i = 0; i < v.size(); ++i) {
    worst = std::max({worst, lower[i] - v[i], v[i] - upper[i]});
  }
  return worst;
}

}  // namespace

double PhaseEstimates::max_relative() const {
  double m = 0.0;
  for (const auto& e : intervals) m = std::max(m, e.relative);
  return m;
}
double PhaseEstimates::max_defect() const {
  double m = 0.0;
  for (const auto& e : intervals) m = std::max(m, e.defect);
  return m;
}
double PhaseEstimates::max_violation() const {
  double m = 0.0;
  for (const auto& e : intervals) m = std::max(m, e.violation);
  return m;
}
double PhaseEstimates::optimality_bound() const {
  double m = 0.0;
  for (const auto& e : intervals) m += e.optimality_bound;
  return m;
}

std::vector<PhaseEstimates> estimate_errors(const ocp::Problem& problem,
                                            const solution::Solution& solution) {
  std::vector<PhaseEstimates> all;
  const VectorXd& p = solution.parameters;
  for (std::size_t ph = 0; ph < solution.phases.size(); ++ph) {
    const solution::PhaseTrajectory& traj = solution.phases[ph];
    const ocp::Phase& phase = problem.phase(static_cast<int>(ph));
    ocp::PhaseEvaluator eval(phase);
    const int nx = traj.num_states(), n = traj.intervals();
    VectorXd f(nx), g(eval.num_path_outputs());
    // Betts' weights: the largest |x_i| and |f_i| over the nodes.
    VectorXd weight = VectorXd::Ones(nx);
    for (int k = 0; k <= n; ++k) {
      weight = weight.cwiseMax(VectorXd::Ones(nx) + traj.states.col(k).cwiseAbs());
      weight = weight.cwiseMax(VectorXd::Ones(nx) + traj.derivatives.col(k).cwiseAbs());
    }
    auto residual = [&](double t) -> VectorXd {
      const VectorXd x = traj.state(t), u = traj.control(t);
      eval.dynamics(x, u, p, t, f);
      return traj.state_rate(t) - f;
    };
    PhaseEstimates pe;
    pe.intervals.resize(n);
    const bool have_costates = traj.costates.cols() == n + 1;
    for (int k = 0; k < n; ++k) {
      IntervalEstimate& e = pe.intervals[k];
      const double ta = traj.time_of(traj.mesh.node(k)), tb = traj.time_of(traj.mesh.node(k + 1));
      const double h = tb - ta;
      // Check points, nudged inside so that the interval's own interpolant is used at the ends.
      const double nudge = 1e-12 * std::max(1.0, std::abs(h));
      double signed_sum = 0.0, abs_sum = 0.0;
      const bool have_bounds = traj.bound_lower_density.cols() == n + 1;
      const bool have_path = traj.path_multipliers.cols() == n + 1;
      for (int l = 0; l <= 4; ++l) {
        const double t = std::clamp(ta + 0.25 * l * h, ta + nudge, tb - nudge);
        const double s = 0.25 * l;
        const VectorXd r = residual(t);
        e.defect = std::max(e.defect, r.cwiseAbs().maxCoeff());
        // Control bounds are left out: between the nodes only the interpolant overshoots them
        // (the NLP's controls meet them), and refining does not remove that.
        const VectorXd x = traj.state(t), u = traj.control(t);
        double viol = violation_of(x, phase.state_lower(), phase.state_upper());
        // Complementarity between the nodes: a multiplier density (interpolated) times the
        // slack of the bound it belongs to. Zero at the nodes of a converged solve; large where
        // a constraint turns on or off inside the interval (junctions, switches).
        double complementarity = 0.0;
        if (have_bounds) {
          const VectorXd zl =
              (1 - s) * traj.bound_lower_density.col(k) + s * traj.bound_lower_density.col(k + 1);
          const VectorXd zu =
              (1 - s) * traj.bound_upper_density.col(k) + s * traj.bound_upper_density.col(k + 1);
          for (int i = 0; i < nx + traj.num_controls(); ++i) {
            const double v = i < nx ? x[i] : u[i - nx];
            const double lo = i < nx ? phase.state_lower()[i] : phase.control_lower()[i - nx];
            const double hi = i < nx ? phase.state_upper()[i] : phase.control_upper()[i - nx];
            if (std::isfinite(lo)) complementarity += std::abs(zl[i]) * std::abs(v - lo);
            if (std::isfinite(hi)) complementarity += std::abs(zu[i]) * std::abs(hi - v);
          }
        }
        if (g.size() > 0) {
          eval.path(x, u, p, t, g);
          viol = std::max(viol, violation_of(g, eval.path_lower(), eval.path_upper()));
          if (have_path) {
            const VectorXd mu =
                (1 - s) * traj.path_multipliers.col(k) + s * traj.path_multipliers.col(k + 1);
            for (Index i = 0; i < g.size(); ++i) {
              // Ipopt's sign: positive multipliers belong to the upper bound.
              const double bound = mu[i] >= 0 ? eval.path_upper()[i] : eval.path_lower()[i];
              if (std::isfinite(bound)) complementarity += std::abs(mu[i]) * std::abs(g[i] - bound);
            }
          }
        }
        e.violation = std::max(e.violation, std::max(0.0, viol));
        if (have_costates) {
          const double w = (l == 0 || l == 4) ? 0.125 : 0.25;  // trapezoidal rule on 5 points
          const VectorXd lambda = traj.costate(t);
          signed_sum += w * h * (lambda.dot(r) + complementarity);
          abs_sum += w * h * (lambda.cwiseAbs().dot(r.cwiseAbs()) + complementarity);
        }
      }
      e.optimality = signed_sum;
      e.optimality_bound = abs_sum;
      // Betts: the defect integrated by composite Simpson.
      VectorXd integral = VectorXd::Zero(nx);
      for (int j = 0; j <= 2 * kSimpsonPanels; ++j) {
        const double t = std::clamp(ta + h * j / (2.0 * kSimpsonPanels), ta + nudge, tb - nudge);
        const double w = (j == 0 || j == 2 * kSimpsonPanels) ? 1.0 : (j % 2 ? 4.0 : 2.0);
        integral += w * residual(t).cwiseAbs();
      }
      integral *= h / (6.0 * kSimpsonPanels);
      e.relative = integral.cwiseQuotient(weight).maxCoeff();
    }
    all.push_back(std::move(pe));
  }
  return all;
}

}  // namespace dcol::refine
