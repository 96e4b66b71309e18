#include "dcol/solve.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "dcol/core/error.hpp"
#include "dcol/solution/adjoints.hpp"
#include "dcol/solution/constraint_check.hpp"
#include "dcol/solution/simulation.hpp"

namespace dcol {

using transcription::Scheme;
using transcription::Transcription;

std::vector<transcription::PhaseGrid> grids_for(const ocp::Problem& problem,
                                                const SolveOptions& options) {
  if (options.grids.empty()) {
    return std::vector<transcription::PhaseGrid>(problem.num_phases(), options.grid);
  }
  if (static_cast<int>(options.grids.size()) != problem.num_phases()) {
    throw InputError("got " + std::to_string(options.grids.size()) + " grids for " +
                     std::to_string(problem.num_phases()) + " phases");
  }
  return options.grids;
}

namespace {

// The rows of g that lie farthest outside their bounds, worst first.
std::vector<solution::ConstraintViolation> worst_violations(const Transcription& nlp,
                                                            const VectorXd& g) {
  std::vector<solution::ConstraintViolation> worst;
  const int m = nlp.num_constraints();
  if (g.size() != m) return worst;
  VectorXd xl(nlp.num_variables()), xu(nlp.num_variables()), gl(m), gu(m);
  nlp.bounds(xl, xu, gl, gu);
  std::vector<std::pair<double, int>> rows;
  for (int i = 0; i < m; ++i) {
    // NaN compares false: such a row counts as violated by infinity. An infinite bound gives
    // -inf, and 0.0 comes first so that std::max keeps it over the NaN of inf - inf.
    const double v = std::isnan(g[i]) ? std::numeric_limits<double>::infinity()
                                      : std::max({0.0, gl[i] - g[i], g[i] - gu[i]});
    if (v > 0.0) rows.push_back({v, i});
  }
  const auto keep = std::min<std::size_t>(rows.size(), solution::Solution::kWorstViolations);
  std::partial_sort(rows.begin(), rows.begin() + static_cast<std::ptrdiff_t>(keep), rows.end(),
                    [](const auto& a, const auto& b) {
                      return a.first > b.first || (a.first == b.first && a.second < b.second);
                    });
  for (std::size_t k = 0; k < keep; ++k) {
    worst.push_back({nlp.describe_row(rows[k].second), g[rows[k].second], rows[k].first});
  }
  return worst;
}

}  // namespace

solution::Solution extract_solution(const Transcription& nlp, const nlp::SolveResult& result) {
  const transcription::Layout& layout = nlp.layout();
  const ocp::Problem& problem = nlp.problem();
  const VectorXd& x = result.solution.x;
  solution::Solution s;
  s.status = result.status;
  s.message = result.message;
  s.objective = result.objective;
  s.iterations = result.iterations;
  s.wall_seconds = result.wall_seconds;
  s.evaluation_seconds = result.evaluation_seconds;
  s.primal_infeasibility = result.primal_infeasibility;
  // Where an unsolved problem is infeasible; a solved one's rows hold to the tolerance.
  if (!s.succeeded()) s.worst_violations = worst_violations(nlp, result.constraints);
  s.kkt_forecast = result.kkt_forecast;
  s.nlp = result.solution;
  s.parameters = x.segment(layout.parameter, layout.num_parameters);
  for (const auto& p : problem.parameters()) s.parameter_names.push_back(p.name);
  for (int ph = 0; ph < problem.num_phases(); ++ph) {
    const transcription::PhaseLayout& pl = layout.phases[ph];
    const ocp::Phase& phase = problem.phase(ph);
    solution::PhaseTrajectory t;
    t.name = phase.name();
    t.scheme = pl.scheme;
    t.mesh = pl.mesh;
    t.t0 = pl.t0 >= 0 ? x[pl.t0] : pl.t0_fixed;
    t.tf = pl.tf >= 0 ? x[pl.tf] : pl.tf_fixed;
    t.state_names = phase.state_names();
    t.control_names = phase.control_names();
    t.control_lower = phase.control_lower();
    t.control_upper = phase.control_upper();
    const int nx = pl.num_states, nu = pl.num_controls, n = pl.mesh.intervals();
    t.states.resize(nx, n + 1);
    t.controls.resize(nu, n + 1);
    t.derivatives.resize(nx, n + 1);
    for (int k = 0; k <= n; ++k) {
      t.states.col(k) = x.segment(pl.node[k], nx);
      t.controls.col(k) = x.segment(pl.node[k] + nx, nu);
      try {
        nlp.eval_dynamics(ph, x.data() + pl.node[k], x.data() + pl.node[k] + nx,
                          s.parameters.data(), t.time_of(pl.mesh.node(k)),
                          t.derivatives.col(k).data());
      } catch (const std::exception&) {
        // The solve's status already says what went wrong; the interpolant shows NaN there.
        t.derivatives.col(k).setConstant(std::nan(""));
      }
    }
    if (pl.scheme != Scheme::kTrapezoidal) {
      t.mid_states.resize(nx, n);
      t.mid_controls.resize(nu, n);
      for (int k = 0; k < n; ++k) {
        if (pl.scheme == Scheme::kHermiteSimpsonSeparated) {
          t.mid_states.col(k) = x.segment(pl.midpoint[k], nx);
          t.mid_controls.col(k) = x.segment(pl.midpoint[k] + nx, nu);
        } else {
          const double h = (t.tf - t.t0) * pl.mesh.width(k);
          t.mid_states.col(k) = 0.5 * (t.states.col(k) + t.states.col(k + 1)) +
                                h / 8.0 * (t.derivatives.col(k) - t.derivatives.col(k + 1));
          t.mid_controls.col(k) = 0.5 * (t.controls.col(k) + t.controls.col(k + 1));
        }
      }
    }
    s.phases.push_back(std::move(t));
  }
  solution::estimate_adjoints(nlp, result.solution, s.parameters, s.phases);
  const nlp::StartPoint& m = result.solution;
  if (m.constraint_multipliers.size() == nlp.num_constraints()) {
    s.linkage_multipliers =
        m.constraint_multipliers.segment(layout.linkage_row, layout.linkage_rows);
    for (const auto& pl : layout.phases) {
      Eigen::Vector4d z = Eigen::Vector4d::Zero();
      if (pl.t0 >= 0)
        z.head<2>() << m.bound_lower_multipliers[pl.t0], m.bound_upper_multipliers[pl.t0];
      if (pl.tf >= 0)
        z.tail<2>() << m.bound_lower_multipliers[pl.tf], m.bound_upper_multipliers[pl.tf];
      s.time_bound_multipliers.push_back(z);
    }
    s.parameter_lower_multipliers =
        m.bound_lower_multipliers.segment(layout.parameter, layout.num_parameters);
    s.parameter_upper_multipliers =
        m.bound_upper_multipliers.segment(layout.parameter, layout.num_parameters);
  }
  return s;
}

namespace {

// Why a previous solution's multipliers cannot be mapped onto this NLP's layout ("" if they can).
std::string unmappable_multipliers(const Transcription& nlp, const solution::Solution& previous) {
  const transcription::Layout& layout = nlp.layout();
  bool any = !previous.time_bound_multipliers.empty() || previous.linkage_multipliers.size() > 0;
  for (const auto& p : previous.phases) any = any || p.costates.cols() > 0;
  if (!any) return "the previous solution carries no multipliers";
  if (previous.time_bound_multipliers.size() != layout.phases.size()) {
    return "the previous solution has time-bound multipliers for " +
           std::to_string(previous.time_bound_multipliers.size()) + " phases, this problem " +
           std::to_string(layout.phases.size());
  }
  if (previous.linkage_multipliers.size() != layout.linkage_rows) {
    return "the previous solution has " + std::to_string(previous.linkage_multipliers.size()) +
           " linkage multipliers, this problem " + std::to_string(layout.linkage_rows) +
           " linkage rows";
  }
  for (std::size_t ph = 0; ph < previous.phases.size(); ++ph) {
    if (previous.phases[ph].costates.cols() == 0) {
      return "phase " + std::to_string(ph) + " of the previous solution has no costate estimates";
    }
  }
  return "";
}

}  // namespace

nlp::StartPoint warm_start(const Transcription& nlp, const solution::Solution& previous,
                           std::string* note) {
  std::string zeroed = unmappable_multipliers(nlp, previous);
  if (note != nullptr) *note = zeroed;
  nlp::StartPoint start;
  start.x = interpolate_start(nlp, previous);
  if (!zeroed.empty()) return start;
  auto add_zeroed = [&zeroed](const std::string& what) {
    zeroed += (zeroed.empty() ? "" : "; ") + what;
  };
  auto add_zeroed_rows = [&add_zeroed](std::size_t ph, const std::string& what) {
    add_zeroed("phase " + std::to_string(ph) + ": " + what +
               " start at 0 (the previous solution has none for these rows)");
  };
  const transcription::Layout& layout = nlp.layout();
  const int n = nlp.num_variables();
  start.bound_lower_multipliers = VectorXd::Zero(n);
  start.bound_upper_multipliers = VectorXd::Zero(n);
  start.constraint_multipliers = VectorXd::Zero(nlp.num_constraints());
  VectorXd& lam = start.constraint_multipliers;
  for (std::size_t ph = 0; ph < layout.phases.size(); ++ph) {
    const transcription::PhaseLayout& pl = layout.phases[ph];
    const solution::PhaseTrajectory& from = previous.phases[ph];
    const int nx = pl.num_states, nu = pl.num_controls, intervals = pl.mesh.intervals();
    const double T =
        (pl.tf >= 0 ? start.x[pl.tf] : pl.tf_fixed) - (pl.t0 >= 0 ? start.x[pl.t0] : pl.t0_fixed);
    // Linear interpolation of node data of the previous mesh at normalised time tau.
    auto at = [&](const MatrixXd& nodes, double tau) -> VectorXd {
      const int k = from.mesh.interval_of(tau);
      const double s = std::clamp((tau - from.mesh.node(k)) / from.mesh.width(k), 0.0, 1.0);
      return (1 - s) * nodes.col(k) + s * nodes.col(k + 1);
    };
    const int rows = pl.defect_rows_per_interval;
    const bool separated = pl.scheme == Scheme::kHermiteSimpsonSeparated;
    if (separated && from.interpolation_density.cols() == 0) {
      add_zeroed_rows(ph, "the interpolation-defect multipliers");
    }
    for (int k = 0; k < intervals; ++k) {
      const double mid = pl.mesh.midpoint(k);
      lam.segment(pl.defect_row + k * rows, nx) = -at(from.costates, mid);
      if (separated && from.interpolation_density.cols() > 0) {
        lam.segment(pl.defect_row + k * rows + nx, nx) =
            from.interpolation_density.col(from.mesh.interval_of(mid)) * T * pl.mesh.width(k);
      }
    }
    const int np_out = pl.path_rows_per_point;
    const bool path_mapped = np_out > 0 && from.path_multipliers.rows() == np_out;
    const bool bounds_mapped = from.bound_lower_density.rows() == nx + nu;
    if (np_out > 0 && !path_mapped) add_zeroed_rows(ph, "the path-constraint multipliers");
    if (!bounds_mapped) add_zeroed_rows(ph, "the bound multipliers of states and controls");
    auto set_point = [&](int var, int path_row, double tau, double weight) {
      const double w = T * weight;
      if (path_mapped) lam.segment(path_row, np_out) = at(from.path_multipliers, tau) * w;
      if (bounds_mapped) {
        start.bound_lower_multipliers.segment(var, nx + nu) = at(from.bound_lower_density, tau) * w;
        start.bound_upper_multipliers.segment(var, nx + nu) = at(from.bound_upper_density, tau) * w;
      }
    };
    for (int k = 0; k <= intervals; ++k) {
      set_point(pl.node[k], pl.path_row + k * np_out, pl.mesh.node(k),
                solution::node_weight(pl, k));
    }
    for (int k = 0; k < static_cast<int>(pl.midpoint.size()); ++k) {
      set_point(pl.midpoint[k], pl.path_row + (intervals + 1 + k) * np_out, pl.mesh.midpoint(k),
                4.0 * pl.mesh.width(k) / 6.0);
    }
    const int boundary = pl.boundary_rows + (pl.duration_row >= 0);
    if (from.boundary_multipliers.size() == boundary) {
      lam.segment(pl.boundary_row, boundary) = from.boundary_multipliers;
    } else if (boundary > 0) {
      add_zeroed_rows(ph, "the boundary-condition multipliers");
    }
    const Eigen::Vector4d& z = previous.time_bound_multipliers[ph];
    if (pl.t0 >= 0) {
      start.bound_lower_multipliers[pl.t0] = z[0];
      start.bound_upper_multipliers[pl.t0] = z[1];
    }
    if (pl.tf >= 0) {
      start.bound_lower_multipliers[pl.tf] = z[2];
      start.bound_upper_multipliers[pl.tf] = z[3];
    }
  }
  lam.segment(layout.linkage_row, layout.linkage_rows) = previous.linkage_multipliers;
  if (previous.parameter_lower_multipliers.size() == layout.num_parameters) {
    start.bound_lower_multipliers.segment(layout.parameter, layout.num_parameters) =
        previous.parameter_lower_multipliers;
    start.bound_upper_multipliers.segment(layout.parameter, layout.num_parameters) =
        previous.parameter_upper_multipliers;
  } else if (layout.num_parameters > 0) {
    add_zeroed("the parameters' bound multipliers start at 0 (the previous solution has " +
               std::to_string(previous.parameter_lower_multipliers.size()) + ", this problem " +
               std::to_string(layout.num_parameters) + " parameters)");
  }
  if (note != nullptr) *note = zeroed;
  return start;
}

VectorXd interpolate_start(const Transcription& nlp, const solution::Solution& start) {
  const transcription::Layout& layout = nlp.layout();
  if (static_cast<int>(start.phases.size()) != static_cast<int>(layout.phases.size())) {
    throw InputError("the starting solution has " + std::to_string(start.phases.size()) +
                     " phases; the problem has " + std::to_string(layout.phases.size()));
  }
  VectorXd x = nlp.initial_point();
  VectorXd xl(x.size()), xu(x.size()), gl(nlp.num_constraints()), gu(nlp.num_constraints());
  nlp.bounds(xl, xu, gl, gu);
  for (std::size_t ph = 0; ph < layout.phases.size(); ++ph) {
    const transcription::PhaseLayout& pl = layout.phases[ph];
    const solution::PhaseTrajectory& from = start.phases[ph];
    if (from.num_states() != pl.num_states || from.num_controls() != pl.num_controls) {
      throw InputError("the starting solution's phase '" + from.name +
                       "' has different state or control counts");
    }
    if (pl.t0 >= 0) x[pl.t0] = from.t0;
    if (pl.tf >= 0) x[pl.tf] = from.tf;
    // Sample by normalised time so that a start with other times still maps end to end.
    auto fill = [&](int var, double tau) {
      const double t_from = from.time_of(tau);
      x.segment(var, pl.num_states) = from.state(t_from);
      x.segment(var + pl.num_states, pl.num_controls) = from.control(t_from);
    };
    for (int k = 0; k <= pl.mesh.intervals(); ++k) fill(pl.node[k], pl.mesh.node(k));
    for (std::size_t k = 0; k < pl.midpoint.size(); ++k) {
      fill(pl.midpoint[k], pl.mesh.midpoint(static_cast<int>(k)));
    }
  }
  if (start.parameters.size() == layout.num_parameters) {
    x.segment(layout.parameter, layout.num_parameters) = start.parameters;
  }
  return x.cwiseMax(xl).cwiseMin(xu);
}

namespace {

solution::Solution run(Transcription& nlp, const SolveOptions& options,
                       const nlp::StartPoint& start, double setup_seconds) {
  if (options.threads != 1) nlp.set_threads(options.threads);
  nlp::IpoptSolver solver(options.solver);
  if (options.callback) solver.set_callback(options.callback);
  const nlp::SolveResult result = solver.solve(nlp, start);
  solution::Solution s = extract_solution(nlp, result);
  s.setup_seconds = setup_seconds;
  if (options.verify_by_simulation) solution::verify_by_simulation(nlp.problem(), s);
  if (options.check_between_nodes) s.margins = solution::check_constraints(nlp.problem(), s);
  return s;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

solution::Solution solve(const ocp::Problem& problem, const SolveOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  Transcription nlp(problem, grids_for(problem, options));
  nlp::StartPoint start;
  start.x = nlp.initial_point();
  return run(nlp, options, start, seconds_since(t0));
}

solution::Solution solve(const ocp::Problem& problem, const SolveOptions& options,
                         const solution::Solution& previous) {
  const auto t0 = std::chrono::steady_clock::now();
  Transcription nlp(problem, grids_for(problem, options));
  nlp::StartPoint start;
  const auto& phases = nlp.layout().phases;
  bool same_layout = previous.nlp.x.size() == nlp.num_variables() &&
                     previous.nlp.constraint_multipliers.size() == nlp.num_constraints() &&
                     previous.phases.size() == phases.size();
  for (std::size_t ph = 0; same_layout && ph < phases.size(); ++ph) {
    same_layout = previous.phases[ph].mesh == phases[ph].mesh &&
                  previous.phases[ph].scheme == phases[ph].scheme;
  }
  // The NLP's own multipliers only when they all fit; else they are mapped like another mesh's.
  const auto n = nlp.num_variables();
  const bool multipliers_fit = previous.nlp.bound_lower_multipliers.size() == n &&
                               previous.nlp.bound_upper_multipliers.size() == n;
  std::string note;
  if (same_layout && options.warm_start_multipliers && multipliers_fit) {
    start = previous.nlp;
  } else if (same_layout && !options.warm_start_multipliers) {
    start.x = previous.nlp.x;
  } else if (options.warm_start_multipliers) {
    start = warm_start(nlp, previous, &note);
  } else {
    start.x = interpolate_start(nlp, previous);
  }
  solution::Solution s = run(nlp, options, start, seconds_since(t0));
  s.start = start.has_multipliers() ? solution::StartKind::kValuesAndMultipliers
                                    : solution::StartKind::kValues;
  s.start_note = std::move(note);
  return s;
}

}  // namespace dcol
