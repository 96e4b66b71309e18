// The shuttle problems end to end, for the peer comparison (bench/peers/casadi_shuttle.py):
// Table 1's eleven minimum-energy problems (t_f = 100 s) on 23 uniform intervals of separated
// Hermite-Simpson, exact Hessian, Ipopt tolerance 1e-8, each solved
//   - cold: from dcol's default guess (states linear between the fixed end values, controls 0),
//   - warm: from its neighbour's solution (q3(0) = 2.205 first, from the linear guess),
// and the minimum-time problem for q3(0) = 1.9 from the cold minimum-energy solution on the same
// grid (the paper's route: energy at 100 s, then time).
//
//   shuttle_table                     a markdown table
//   shuttle_table --json              one JSON object per row, with Ipopt's iterates' objectives
//                                     ("history"); --iterates adds the final x, z_L, z_U, lambda
//   shuttle_table --dynamics-check N  N random states: x, u, dx/dt, M, b, p_cs and the wall
//                                     distance as JSON lines, for an independent model to match
//   shuttle_table --nlp-dump          the transcribed NLPs (minimum energy for q3(0) = 2.205,
//                                     minimum time for 1.9): bounds, scaling, the default start,
//                                     and f, g, the Jacobian and the Hessian of the Lagrangian at
//                                     a perturbed point, one JSON object per problem, so that a
//                                     peer's transcription can be checked value by value
//
// Exit code 0 when every solve converged (or the check printed), 1 otherwise, 2 on bad arguments.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "dcol/models/shuttle_problems.hpp"
#include "dcol/solve.hpp"

namespace {

using dcol::VectorXd;
using dcol::models::ShuttleArm;
using dcol::models::ShuttleProblemOptions;

struct Row {
  std::string problem;  // "energy q3(0)=2.205", "time q3(0)=1.9"
  std::string mode;     // cold, warm, route
  std::string guess;    // what the solve started from
  double q3 = 0.0;
  dcol::solution::Solution s;
  std::vector<dcol::nlp::IterationInfo> history;  // Ipopt's iterates, for path comparisons
};

dcol::SolveOptions table_options() {
  dcol::SolveOptions o;
  o.grid = {dcol::transcription::Scheme::kHermiteSimpsonSeparated,
            dcol::transcription::Mesh::uniform(23)};
  o.solver.tolerance = 1e-8;
  o.solver.constraint_tolerance = 1e-8;
  o.solver.exact_hessian = true;
  o.solver.max_iterations = 3000;
  // Post-processing (re-simulation, dense constraint check) is not part of either tool's solve;
  // leaving it out keeps the timings comparable with CasADi's.
  o.verify_by_simulation = false;
  o.check_between_nodes = false;
  return o;
}

// Runs `solve` with a callback that records Ipopt's iterates into the row.
template <class Solve>
Row run(std::string problem, std::string mode, std::string guess, double q3, Solve&& solve) {
  Row r{std::move(problem), std::move(mode), std::move(guess), q3, {}, {}};
  dcol::SolveOptions o = table_options();
  o.callback = [&r](const dcol::nlp::IterationInfo& info) {
    r.history.push_back(info);
    return true;
  };
  r.s = solve(o);
  return r;
}

// Infinite bounds as Python's json reads them (Infinity), which strict JSON has no word for.
void print_number(double v) {
  if (std::isfinite(v)) {
    std::printf("%.17g", v);
  } else {
    std::printf("%s", std::isnan(v) ? "NaN" : (v > 0 ? "Infinity" : "-Infinity"));
  }
}

void print_vector(const char* name, const double* v, int n, bool comma = true) {
  std::printf("\"%s\": [", name);
  for (int i = 0; i < n; ++i) {
    if (i) std::printf(", ");
    print_number(v[i]);
  }
  std::printf("]%s", comma ? ", " : "");
}

// Random states spread over the joint box, with attitudes and rates larger than any manoeuvre
// reaches, so that every term of M and b shows up in the comparison.
int dynamics_check(int count) {
  const ShuttleArm arm;
  const dcol::models::ShuttleWallDistance wall(arm);
  const auto& p = arm.parameters();
  std::mt19937 rng(20240601);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int c = 0; c < count; ++c) {
    VectorXd x(12), u(3), dx(12), none(0), g(1);
    for (int i = 0; i < 3; ++i) {
      x[i] = 0.5 * unit(rng);
      x[3 + i] = p.joint_lower[i] + 0.5 * (unit(rng) + 1.0) * (p.joint_upper[i] - p.joint_lower[i]);
      x[6 + i] = 0.05 * unit(rng);
      x[9 + i] = 0.5 * unit(rng);
      u[i] = p.torque_bound * unit(rng);
    }
    dcol::VecIn<double> xi(x.data(), 12), ui(u.data(), 3), pi(none.data(), 0);
    dcol::VecOut<double> dxo(dx.data(), 12), go(g.data(), 1);
    arm(xi, ui, pi, 0.0, dxo);
    wall(xi, ui, pi, 0.0, go);
    const Eigen::Matrix<double, 6, 6> m = arm.mass_matrix(x);
    const Eigen::Matrix<double, 6, 1> b = arm.bias(x);
    const Eigen::Vector3d pcs = arm.satellite_centre(x.segment<3>(3));
    std::printf("{");
    print_vector("x", x.data(), 12);
    print_vector("u", u.data(), 3);
    print_vector("dx", dx.data(), 12);
    print_vector("M", m.data(), 36);  // column-major; M is symmetric anyway
    print_vector("b", b.data(), 6);
    print_vector("p_cs", pcs.data(), 3);
    std::printf("\"wall\": %.17g}\n", g[0]);
  }
  return 0;
}

void print_triplets(const char* name, const dcol::SparsityPattern& pattern,
                    const std::vector<double>& values) {
  std::printf("\"%s\": [", name);
  for (std::size_t k = 0; k < pattern.size(); ++k) {
    std::printf("%s[%d, %d, %.17g]", k ? ", " : "", pattern[k].row, pattern[k].col, values[k]);
  }
  std::printf("], ");
}

int nlp_dump() {
  const ShuttleArm arm;
  const dcol::SolveOptions options = table_options();
  ShuttleProblemOptions energy;
  energy.q3_initial = 2.205;
  ShuttleProblemOptions time = energy;
  time.q3_initial = 1.9;
  const dcol::ocp::Problem problems[2] = {dcol::models::shuttle_min_energy(arm, energy),
                                          dcol::models::shuttle_min_time(arm, time)};
  const char* names[2] = {"energy q3(0)=2.205", "time q3(0)=1.900"};
  std::mt19937 rng(11);
  std::normal_distribution<double> normal;
  for (int i = 0; i < 2; ++i) {
    dcol::transcription::Transcription nlp(problems[i], dcol::grids_for(problems[i], options));
    const int n = nlp.num_variables(), m = nlp.num_constraints();
    VectorXd xl(n), xu(n), gl(m), gu(m), xs(n), gs(m);
    double fs = 1.0;
    nlp.bounds(xl, xu, gl, gu);
    nlp.scaling(fs, xs, gs);
    const VectorXd x0 = nlp.initial_point();
    // Away from the guess, where the dynamics and the wall distance are far from trivial: a
    // random step of about a tenth of each variable's typical size.
    VectorXd x1 = x0, lambda(m);
    for (int k = 0; k < n; ++k) x1[k] += 0.1 * normal(rng) / xs[k];
    for (int k = 0; k < m; ++k) lambda[k] = normal(rng);
    double f0 = 0, f1 = 0;
    std::vector<double> g0(m), g1(m), grad(n), jac(nlp.jacobian_pattern().size()),
        hess(nlp.hessian_pattern().size());
    const double sigma = 0.7;
    nlp.objective(x0.data(), f0);
    nlp.constraints(x0.data(), g0.data());
    nlp.objective(x1.data(), f1);
    nlp.constraints(x1.data(), g1.data());
    nlp.gradient(x1.data(), grad.data());
    nlp.jacobian(x1.data(), jac.data());
    nlp.hessian(x1.data(), sigma, lambda.data(), hess.data());
    std::printf("{\"problem\": \"%s\", \"objective_scale\": %.17g, \"sigma\": %.17g, ", names[i],
                fs, sigma);
    print_vector("x_lower", xl.data(), n);
    print_vector("x_upper", xu.data(), n);
    print_vector("g_lower", gl.data(), m);
    print_vector("g_upper", gu.data(), m);
    print_vector("x_scale", xs.data(), n);
    print_vector("g_scale", gs.data(), m);
    print_vector("x0", x0.data(), n);
    print_vector("g0", g0.data(), m);
    print_vector("x1", x1.data(), n);
    print_vector("g1", g1.data(), m);
    print_vector("grad1", grad.data(), n);
    print_vector("lambda", lambda.data(), m);
    print_triplets("jac1", nlp.jacobian_pattern(), jac);
    print_triplets("hess1", nlp.hessian_pattern(), hess);
    std::printf("\"f0\": %.17g, \"f1\": %.17g}\n", f0, f1);
  }
  return 0;
}

void print_row(const Row& r, bool json, bool iterates) {
  const auto& s = r.s;
  if (json) {
    std::printf(
        "{\"problem\": \"%s\", \"mode\": \"%s\", \"q3_initial\": %.6g, \"status\": \"%s\", "
        "\"iterations\": %d, \"setup_s\": %.6g, \"solve_s\": %.6g, \"eval_s\": %.6g, "
        "\"guess\": \"%s\", \"objective\": ",
        r.problem.c_str(), r.mode.c_str(), r.q3, dcol::nlp::to_string(s.status), s.iterations,
        s.setup_seconds, s.wall_seconds, s.evaluation_seconds, r.guess.c_str());
    print_number(s.objective);
    std::printf(", \"tf\": ");
    print_number(s.phases.empty() ? std::nan("") : s.phases[0].tf);
    std::printf(", ");
    // Ipopt's iterates (objective, mu, restoration), so that a peer running the same NLP can see
    // where the two runs part ways.
    std::printf("\"history\": [");
    for (std::size_t k = 0; k < r.history.size(); ++k) {
      const auto& h = r.history[k];
      std::printf("%s[%.17g, %.17g, %d]", k ? ", " : "", h.objective, h.mu, h.restoration ? 1 : 0);
    }
    std::printf("]");
    if (iterates) {  // the final primal-dual point, for starting a peer at dcol's optimum
      const auto& n = s.nlp;
      std::printf(", ");
      print_vector("x", n.x.data(), static_cast<int>(n.x.size()));
      print_vector("z_L", n.bound_lower_multipliers.data(),
                   static_cast<int>(n.bound_lower_multipliers.size()));
      print_vector("z_U", n.bound_upper_multipliers.data(),
                   static_cast<int>(n.bound_upper_multipliers.size()));
      print_vector("lambda", n.constraint_multipliers.data(),
                   static_cast<int>(n.constraint_multipliers.size()), false);
    }
    std::printf("}\n");
  } else {
    std::printf("| %s | %s | %s | %.9g | %d | %.1f | %.1f | %s |\n", r.problem.c_str(),
                r.mode.c_str(), dcol::nlp::to_string(s.status), s.objective, s.iterations,
                1e3 * s.setup_seconds, 1e3 * s.wall_seconds, r.guess.c_str());
  }
  std::fflush(stdout);
}

std::string energy_name(double q3) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "energy q3(0)=%.3f", q3);
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  bool json = false, iterates = false;
  for (int a = 1; a < argc; ++a) {
    if (std::strcmp(argv[a], "--json") == 0) {
      json = true;
    } else if (std::strcmp(argv[a], "--iterates") == 0) {
      iterates = true;
    } else if (std::strcmp(argv[a], "--dynamics-check") == 0) {
      const int count = a + 1 < argc ? std::atoi(argv[a + 1]) : 20;
      if (count <= 0 || count > 100000) {
        std::fprintf(stderr, "shuttle_table: bad count for --dynamics-check\n");
        return 2;
      }
      return dynamics_check(count);
    } else if (std::strcmp(argv[a], "--nlp-dump") == 0) {
      return nlp_dump();
    } else {
      std::fprintf(
          stderr, "usage: shuttle_table [--json [--iterates]] [--dynamics-check N] [--nlp-dump]\n");
      return 2;
    }
  }

  const ShuttleArm arm;
  if (!json) {
    std::printf(
        "| member | mode | status | objective | iter | setup ms | solve ms | guess |\n"
        "|---|---|---|---|---|---|---|---|\n");
  }
  bool all_ok = true;
  auto energy = [&](double q3) {
    ShuttleProblemOptions po;
    po.q3_initial = q3;
    return dcol::models::shuttle_min_energy(arm, po);
  };

  // Cold: every member from the linear guess. The solution for q3(0) = 1.9 starts the
  // minimum-time solve below.
  dcol::solution::Solution energy_19;
  for (double q3 : dcol::models::shuttle_arm::kTable1InitialQ3) {
    const Row r = run(energy_name(q3), "cold", "linear", q3,
                      [&](const dcol::SolveOptions& o) { return dcol::solve(energy(q3), o); });
    all_ok = all_ok && r.s.succeeded();
    if (q3 == 1.9) energy_19 = r.s;
    print_row(r, json, iterates);
  }

  // Warm: the family in Table 1's order, each member from its neighbour's solution. The layout is
  // the same, so dcol restarts Ipopt from the raw iterate and multipliers (solve.cpp).
  dcol::solution::Solution previous;
  bool have_previous = false;
  double previous_q3 = 0.0;
  for (double q3 : dcol::models::shuttle_arm::kTable1InitialQ3) {
    char guess[64];
    std::snprintf(guess, sizeof guess, "neighbour q3(0)=%.3f", previous_q3);
    const Row r = run(energy_name(q3), "warm", have_previous ? guess : "linear (chain start)", q3,
                      [&](const dcol::SolveOptions& o) {
                        return have_previous ? dcol::solve(energy(q3), o, previous)
                                             : dcol::solve(energy(q3), o);
                      });
    all_ok = all_ok && r.s.succeeded();
    // A failed member would poison the rest of the chain; go on from the last good one.
    if (r.s.succeeded()) {
      previous = r.s;
      previous_q3 = q3;
      have_previous = true;
    }
    print_row(r, json, iterates);
  }

  // Minimum time for q3(0) = 1.9 from the cold minimum-energy solution, t_f's guess 100 s. The
  // layouts differ (t_f is a variable), and the energy problem's multipliers belong to another
  // objective: primal start only, as the continuation's objective-change stages do.
  ShuttleProblemOptions po;
  po.q3_initial = 1.9;
  Row r =
      run("time q3(0)=1.900", "route", "energy q3(0)=1.900 (cold)", 1.9, [&](dcol::SolveOptions o) {
        o.warm_start_multipliers = false;
        if (!energy_19.succeeded()) {
          dcol::solution::Solution none;
          none.message = "the minimum-energy solve failed";
          return none;
        }
        return dcol::solve(dcol::models::shuttle_min_time(arm, po), o, energy_19);
      });
  all_ok = all_ok && r.s.succeeded();
  print_row(r, json, iterates);
  return all_ok ? 0 : 1;
}
