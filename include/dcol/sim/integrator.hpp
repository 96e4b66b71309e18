// Simulation of dx/dt = rhs(t, x) by Boost.Odeint's Dormand-Prince 5(4) pair with step-size
// control and its dense output, for checks of optimal-control results and for simulation.
//
// The interval [t0, tf] is cut at the breakpoints (times where the right-hand side may jump, e.g.
// piecewise controls): every segment [a, b] ends with a step that lands exactly on b and the next
// segment restarts there, so no step straddles a jump. Within a segment the right-hand side is
// called at times clamped to the open interval (a, b) by one rounding unit, so a function that
// picks its piece by comparing t with the breakpoints sees the segment's own piece at both ends.
// A right-hand side that also takes the segment index, rhs(t, x, dxdt, segment), gets it.
//
// Local errors are controlled per component, |err_i| <= atol + rtol (|x_i| + dt |dxdt_i|)
// (Odeint's default error checker). States at the requested output times come from the dense
// output of the step that contains them (fifth order except at the step ends, which are exact).
// A step count limit and non-finite states end the run with a status, keeping what was computed.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include <Eigen/Core>
#include <boost/numeric/odeint.hpp>

#include "dcol/core/error.hpp"
#include "dcol/core/types.hpp"

namespace dcol::sim {

struct IntegratorOptions {
  double relative_tolerance = 1e-8;
  double absolute_tolerance = 1e-10;
  double initial_step = 0.0;         // 0: chosen from the initial state and derivative
  double max_step = 0.0;             // 0: unbounded
  long max_steps = 1000000;          // accepted plus rejected steps
  std::vector<double> breakpoints;   // any order; those outside (t0, tf) are ignored
  std::vector<double> output_times;  // nondecreasing, within [t0, tf]; empty: t0 and tf
};

enum class IntegrationStatus { kSuccess, kMaxStepsReached, kStepSizeUnderflow, kNonFinite };

// Why an integration stopped, as a phrase for messages.
inline const char* to_string(IntegrationStatus s) {
  switch (s) {
    case IntegrationStatus::kSuccess:
      return "success";
    case IntegrationStatus::kMaxStepsReached:
      return "the step limit was reached";
    case IntegrationStatus::kStepSizeUnderflow:
      return "the step size underflowed";
    case IntegrationStatus::kNonFinite:
      return "the state or its derivative became non-finite";
  }
  return "";
}

struct IntegrationStats {
  long accepted_steps = 0;
  long rejected_steps = 0;
  long rhs_evaluations = 0;
  long segments = 0;                                               // restarts + 1
  double smallest_step = std::numeric_limits<double>::infinity();  // accepted steps only
  double largest_step = 0.0;
};

struct IntegrationResult {
  IntegrationStatus status = IntegrationStatus::kSuccess;
  std::vector<double> times;  // the output times reached, in order
  Eigen::MatrixXd states;     // column k: the state at times[k]
  double final_time = 0.0;    // where the run ended (tf on success)
  Eigen::VectorXd final_state;
  IntegrationStats stats;
};

namespace detail {

template <class Rhs>
void call_rhs(Rhs& rhs, double t, const VecIn<double>& x, VecOut<double>& dxdt, int segment) {
  if constexpr (std::is_invocable_v<Rhs&, double, const VecIn<double>&, VecOut<double>&, int>) {
    rhs(t, x, dxdt, segment);
  } else {
    (void)segment;
    rhs(t, x, dxdt);
  }
}

// Hairer, Norsett, Wanner (II.4): a first step of about 1% of the scale over which the state
// changes, measured in the tolerances' units.
inline double starting_step(const std::vector<double>& x, const std::vector<double>& dxdt,
                            double atol, double rtol) {
  double d0 = 0.0, d1 = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double scale = atol + rtol * std::abs(x[i]);
    d0 += (x[i] / scale) * (x[i] / scale);
    d1 += (dxdt[i] / scale) * (dxdt[i] / scale);
  }
  if (d0 < 1e-10 || d1 < 1e-10) return 1e-6;
  return 0.01 * std::sqrt(d0 / d1);
}

}  // namespace detail

template <class Rhs>
IntegrationResult integrate(Rhs&& rhs, const Eigen::VectorXd& x0, double t0, double tf,
                            const IntegratorOptions& options = IntegratorOptions()) {
  namespace odeint = boost::numeric::odeint;
  using State = std::vector<double>;
  if (!(tf > t0) || !std::isfinite(t0) || !std::isfinite(tf)) {
    throw InputError("integrate: need finite t0 < tf, got t0 = " + std::to_string(t0) +
                     ", tf = " + std::to_string(tf));
  }
  if (!(options.relative_tolerance >= 0.0) || !(options.absolute_tolerance >= 0.0) ||
      options.relative_tolerance + options.absolute_tolerance <= 0.0) {
    throw InputError("integrate: tolerances must be nonnegative and not both zero");
  }
  if (!x0.allFinite()) throw InputError("integrate: the initial state is not finite");
  std::vector<double> outputs = options.output_times;
  if (outputs.empty()) outputs = {t0, tf};
  for (std::size_t k = 0; k < outputs.size(); ++k) {
    if (!(outputs[k] >= t0 && outputs[k] <= tf) || (k > 0 && outputs[k] < outputs[k - 1])) {
      throw InputError("integrate: output times must be nondecreasing within [t0, tf]; entry " +
                       std::to_string(k) + " is " + std::to_string(outputs[k]));
    }
  }
  std::vector<double> ends;
  for (double b : options.breakpoints) {
    if (b > t0 && b < tf) ends.push_back(b);
  }
  std::sort(ends.begin(), ends.end());
  ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
  ends.push_back(tf);

  const Index n = x0.size();
  IntegrationResult result;
  result.states.resize(n, static_cast<Index>(outputs.size()));
  IntegrationStats& stats = result.stats;
  std::size_t next_output = 0;
  auto record = [&](double t, const State& x) {
    result.times.push_back(t);
    result.states.col(static_cast<Index>(next_output)) =
        Eigen::Map<const Eigen::VectorXd>(x.data(), n);
    ++next_output;
  };

  State x(x0.data(), x0.data() + n), dxdt(n), x_new(n), dxdt_new(n), x_out(n);
  double t = t0;
  while (next_output < outputs.size() && outputs[next_output] <= t0) record(t0, x);

  auto stepper =
      options.max_step > 0.0
          ? odeint::make_controlled(options.absolute_tolerance, options.relative_tolerance,
                                    options.max_step, odeint::runge_kutta_dopri5<State>())
          : odeint::make_controlled(options.absolute_tolerance, options.relative_tolerance,
                                    odeint::runge_kutta_dopri5<State>());
  double dt = options.initial_step;
  double a = t0;
  int segment = 0;
  auto system = [&](const State& in, State& out, double time) {
    ++stats.rhs_evaluations;
    const double lo = std::nextafter(a, tf), hi = std::nextafter(ends[segment], t0);
    const double clamped = std::min(std::max(time, lo), hi);
    const VecIn<double> xin(in.data(), n);
    VecOut<double> xout(out.data(), n);
    detail::call_rhs(rhs, clamped, xin, xout, segment);
  };

  auto finish = [&](IntegrationStatus status) {
    result.status = status;
    result.final_time = t;
    result.final_state = Eigen::Map<const Eigen::VectorXd>(x.data(), n);
    result.states.conservativeResize(n, static_cast<Index>(result.times.size()));
    return result;
  };

  for (segment = 0; segment < static_cast<int>(ends.size()); ++segment) {
    const double b = ends[segment];
    a = t;
    ++stats.segments;
    system(x, dxdt, t);
    if (!(dt > 0.0)) {
      dt = detail::starting_step(x, dxdt, options.absolute_tolerance, options.relative_tolerance);
    }
    if (options.max_step > 0.0) dt = std::min(dt, options.max_step);
    while (t < b) {
      if (stats.accepted_steps + stats.rejected_steps >= options.max_steps) {
        return finish(IntegrationStatus::kMaxStepsReached);
      }
      // Land on b exactly rather than leave a sliver of a step before it.
      const bool last = t + dt >= b - 1e-12 * std::max(1.0, std::abs(b));
      const double dt_unclamped = dt;
      if (last) dt = b - t;
      const double t_old = t, dt_tried = dt;
      if (stepper.try_step(system, x, dxdt, t, x_new, dxdt_new, dt) == odeint::fail) {
        ++stats.rejected_steps;
        if (!(dt > 1e-14 * std::max(1.0, std::abs(t)))) {
          return finish(IntegrationStatus::kStepSizeUnderflow);
        }
        continue;
      }
      bool finite = true;
      for (double value : x_new) finite = finite && std::isfinite(value);
      if (!finite) {
        t = t_old;
        return finish(IntegrationStatus::kNonFinite);
      }
      if (last) {
        t = b;
        dt = std::max(dt, dt_unclamped);
      }
      ++stats.accepted_steps;
      stats.smallest_step = std::min(stats.smallest_step, dt_tried);
      stats.largest_step = std::max(stats.largest_step, dt_tried);
      while (next_output < outputs.size() && outputs[next_output] <= t) {
        const double to = outputs[next_output];
        if (to >= t) {
          record(to, x_new);
        } else {
          stepper.stepper().calc_state(to, x_out, x, dxdt, t_old, x_new, dxdt_new, t);
          record(to, x_out);
        }
      }
      x.swap(x_new);
      dxdt.swap(dxdt_new);
    }
  }
  return finish(IntegrationStatus::kSuccess);
}

}  // namespace dcol::sim
