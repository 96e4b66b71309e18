#include "dcol/solution/simulation.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "dcol/ocp/evaluator.hpp"
#include "dcol/sim/integrator.hpp"

namespace dcol::solution {

void verify_by_simulation(const ocp::Problem& problem, Solution& solution,
                          const SimulationOptions& options) {
  SimulationCheck check;
  check.done = true;
  check.integrated = true;
  auto add_failure = [&check](const std::string& what) {
    check.message += (check.message.empty() ? "" : "; ") + what;
  };
  for (std::size_t ph = 0; ph < solution.phases.size(); ++ph) {
    const PhaseTrajectory& traj = solution.phases[ph];
    if (!(traj.tf > traj.t0)) continue;
    ocp::PhaseEvaluator eval(problem.phase(static_cast<int>(ph)));
    const VectorXd times = dense_times(traj, std::max(1, options.samples_per_interval));
    sim::IntegratorOptions io;
    io.relative_tolerance = options.relative_tolerance;
    io.absolute_tolerance = options.absolute_tolerance;
    io.output_times.assign(times.data(), times.data() + times.size());
    const VectorXd nodes = traj.node_times();
    io.breakpoints.assign(nodes.data(), nodes.data() + nodes.size());
    VectorXd x(traj.num_states()), f(traj.num_states());
    auto rhs = [&](double t, const VecIn<double>& state, VecOut<double>& dxdt) {
      x = state;
      eval.dynamics(x, traj.control(t), solution.parameters, t, f);
      dxdt = f;
    };
    sim::IntegrationResult r;
    try {
      r = sim::integrate(rhs, traj.states.col(0), traj.t0, traj.tf, io);
    } catch (const std::exception& e) {
      check.integrated = false;
      add_failure("phase '" + traj.name + "': " + e.what());
      continue;
    }
    if (r.status != sim::IntegrationStatus::kSuccess) {
      check.integrated = false;
      char at[32];
      std::snprintf(at, sizeof at, "%.6g", r.final_time);
      add_failure("phase '" + traj.name + "': the integration stopped at t = " + at + " (" +
                  sim::to_string(r.status) + ")");
    }
    VectorXd scale = VectorXd::Ones(traj.num_states());
    for (Index k = 0; k < traj.states.cols(); ++k) {
      scale = scale.cwiseMax(VectorXd::Ones(traj.num_states()) + traj.states.col(k).cwiseAbs());
    }
    for (std::size_t k = 0; k < r.times.size(); ++k) {
      const VectorXd d = (r.states.col(static_cast<Index>(k)) - traj.state(r.times[k])).cwiseAbs();
      Index i = 0;
      const double worst = d.maxCoeff(&i);
      if (worst > check.max_deviation || std::isnan(worst)) {
        check.max_deviation = worst;
        check.phase = static_cast<int>(ph);
        check.state = traj.state_names[static_cast<std::size_t>(i)];
        check.time = r.times[k];
      }
      check.max_relative = std::max(check.max_relative, d.cwiseQuotient(scale).maxCoeff());
      if (k + 1 == r.times.size() && r.status == sim::IntegrationStatus::kSuccess) {
        check.final_deviation = std::max(check.final_deviation, worst);
      }
    }
  }
  // A phase that stopped early has no end to compare.
  if (!check.integrated) check.final_deviation = std::numeric_limits<double>::quiet_NaN();
  solution.simulation = check;
}

}  // namespace dcol::solution
