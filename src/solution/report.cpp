#include "dcol/solution/report.hpp"

#include <algorithm>
#include <cmath>

#include "dcol/ocp/evaluator.hpp"

namespace dcol::solution {

Report make_report(const ocp::Problem& problem, const Solution& solution,
                   const ReportOptions& options) {
  Report report;
  for (std::size_t ph = 0; ph < solution.phases.size(); ++ph) {
    const PhaseTrajectory& traj = solution.phases[ph];
    const ocp::Phase& phase = problem.phase(static_cast<int>(ph));
    PhaseReport r;
    r.name = traj.name;
    r.intervals = traj.intervals();
    r.points = r.intervals + 1;
    r.t0 = traj.t0;
    r.tf = traj.tf;
    ocp::PhaseEvaluator eval(phase);
    const VectorXd times = dense_times(traj, std::max(1, options.samples_per_interval));
    const int ng = eval.num_path_outputs(), nu = traj.num_controls(), nx = traj.num_states();
    std::vector<std::string> names;
    for (const auto& c : phase.path_constraints()) {
      for (Index i = 0; i < c.lower.size(); ++i) {
        names.push_back(c.lower.size() > 1 ? c.name + "[" + std::to_string(i) + "]" : c.name);
      }
    }
    std::vector<PhaseReport::Active> active(ng);
    for (int i = 0; i < ng; ++i) active[i].constraint = names[i];
    std::vector<bool> was_active(ng, false);
    std::vector<double> at_bound(nu, 0.0);
    VectorXd g(ng);
    for (Index k = 0; k < times.size(); ++k) {
      const double t = times[k];
      const double dt = k + 1 < times.size() ? times[k + 1] - t : 0.0;
      const VectorXd x = traj.state(t), u = traj.admissible_control(t);
      if (ng > 0) eval.path(x, u, solution.parameters, t, g);
      for (int i = 0; i < ng; ++i) {
        const double lo = eval.path_lower()[i], hi = eval.path_upper()[i];
        const bool on = (std::isfinite(lo) && g[i] - lo < options.active_tolerance) ||
                        (std::isfinite(hi) && hi - g[i] < options.active_tolerance);
        if (on && !was_active[i]) active[i].intervals.push_back({t, t});
        if (on) active[i].intervals.back().second = t;
        was_active[i] = on;
      }
      for (int i = 0; i < nu; ++i) {
        const double lo = phase.control_lower()[i], hi = phase.control_upper()[i];
        double size = 0.0;
        if (std::isfinite(lo)) size = std::max(size, std::abs(lo));
        if (std::isfinite(hi)) size = std::max(size, std::abs(hi));
        if (size == 0.0) continue;
        const double tol = options.bound_tolerance * size;
        if ((std::isfinite(lo) && u[i] - lo < tol) || (std::isfinite(hi) && hi - u[i] < tol)) {
          at_bound[i] += dt;
        }
      }
    }
    // The controls along each active interval.
    for (auto& a : active) {
      for (const auto& [from, to] : a.intervals) {
        std::vector<PhaseReport::Active::ControlRange> stats(nu);
        for (int i = 0; i < nu; ++i) stats[i] = {traj.control_names[i], 0.0, ocp::kInf, -ocp::kInf};
        const int samples = 50;
        for (int j = 0; j <= samples; ++j) {
          const VectorXd u = traj.admissible_control(from + (to - from) * j / samples);
          for (int i = 0; i < nu; ++i) {
            stats[i].mean += u[i] / (samples + 1);
            stats[i].min = std::min(stats[i].min, u[i]);
            stats[i].max = std::max(stats[i].max, u[i]);
          }
        }
        a.controls.push_back(stats);
      }
      if (!a.intervals.empty()) r.active.push_back(a);
    }
    const double duration = traj.tf - traj.t0;
    for (int i = 0; i < nu; ++i) {
      r.control_at_bound.push_back(
          {traj.control_names[i], duration > 0 ? at_bound[i] / duration : 0.0});
    }
    for (int i = 0; i < nx; ++i) {
      r.final_state.push_back({traj.state_names[i], traj.states(i, traj.states.cols() - 1)});
      r.max_abs_state.push_back({traj.state_names[i], traj.states.row(i).cwiseAbs().maxCoeff()});
    }
    r.hamiltonian = summarize_hamiltonian(traj);
    report.phases.push_back(std::move(r));
  }
  return report;
}

}  // namespace dcol::solution
