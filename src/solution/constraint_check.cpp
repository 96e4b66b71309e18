#include "dcol/solution/constraint_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "dcol/ocp/evaluator.hpp"

namespace dcol::solution {

namespace {

double margin(double v, double lo, double hi) {
  double m = std::numeric_limits<double>::infinity();
  if (std::isfinite(lo)) m = std::min(m, v - lo);
  if (std::isfinite(hi)) m = std::min(m, hi - v);
  return m;
}

}  // namespace

std::vector<ConstraintMargin> check_constraints(const ocp::Problem& problem,
                                                const Solution& solution,
                                                int samples_per_interval) {
  std::vector<ConstraintMargin> report;
  for (std::size_t ph = 0; ph < solution.phases.size(); ++ph) {
    const PhaseTrajectory& traj = solution.phases[ph];
    const ocp::Phase& phase = problem.phase(static_cast<int>(ph));
    ocp::PhaseEvaluator eval(phase);
    // One entry per path-constraint output and per bounded state and control.
    std::vector<ConstraintMargin> entries;
    for (const auto& c : phase.path_constraints()) {
      for (Index i = 0; i < c.lower.size(); ++i) {
        entries.push_back(
            {"path '" + c.name + "'" + (c.lower.size() > 1 ? "[" + std::to_string(i) + "]" : ""),
             static_cast<int>(ph), std::numeric_limits<double>::infinity(), 0.0,
             std::numeric_limits<double>::infinity()});
      }
    }
    const std::size_t first_bound = entries.size();
    std::vector<int> bounded;  // index into (x, u)
    const int nx = phase.num_states(), nu = phase.num_controls();
    for (int i = 0; i < nx + nu; ++i) {
      const double lo = i < nx ? phase.state_lower()[i] : phase.control_lower()[i - nx];
      const double hi = i < nx ? phase.state_upper()[i] : phase.control_upper()[i - nx];
      if (!std::isfinite(lo) && !std::isfinite(hi)) continue;
      bounded.push_back(i);
      entries.push_back({i < nx ? "state '" + phase.state_names()[i] + "' bounds"
                                : "control '" + phase.control_names()[i - nx] + "' bounds",
                         static_cast<int>(ph), std::numeric_limits<double>::infinity(), 0.0,
                         std::numeric_limits<double>::infinity()});
    }
    if (entries.empty()) continue;
    const VectorXd times = dense_times(traj, std::max(1, samples_per_interval));
    const VectorXd nodes = traj.node_times();
    VectorXd g(eval.num_path_outputs());
    auto visit = [&](double t, bool node) {
      const VectorXd x = traj.state(t), u = traj.control(t);
      if (g.size() > 0) eval.path(x, u, solution.parameters, t, g);
      for (Index i = 0; i < g.size(); ++i) {
        const double m = margin(g[i], eval.path_lower()[i], eval.path_upper()[i]);
        ConstraintMargin& e = entries[static_cast<std::size_t>(i)];
        if (m < e.min_margin || std::isnan(m)) {
          e.min_margin = m;
          e.time = t;
        }
        if (node) e.min_margin_nodes = std::min(e.min_margin_nodes, m);
      }
      for (std::size_t b = 0; b < bounded.size(); ++b) {
        const int i = bounded[b];
        const double v = i < nx ? x[i] : u[i - nx];
        const double lo = i < nx ? phase.state_lower()[i] : phase.control_lower()[i - nx];
        const double hi = i < nx ? phase.state_upper()[i] : phase.control_upper()[i - nx];
        const double m = margin(v, lo, hi);
        ConstraintMargin& e = entries[first_bound + b];
        if (m < e.min_margin || std::isnan(m)) {
          e.min_margin = m;
          e.time = t;
        }
        if (node) e.min_margin_nodes = std::min(e.min_margin_nodes, m);
      }
    };
    for (Index k = 0; k < times.size(); ++k) visit(times[k], false);
    for (Index k = 0; k < nodes.size(); ++k) visit(nodes[k], true);
    report.insert(report.end(), entries.begin(), entries.end());
  }
  return report;
}

}  // namespace dcol::solution
