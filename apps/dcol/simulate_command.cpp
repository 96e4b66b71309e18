// dcol simulate: integrate each phase's dynamics under the result's controls and compare the
// simulated states with the collocated ones.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <yaml-cpp/yaml.h>

#include "commands.hpp"
#include "dcol/core/error.hpp"
#include "dcol/io/result_file.hpp"
#include "dcol/sim/integrator.hpp"
#include "dcol/solution/writers.hpp"

namespace dcol::cli {

int simulate_command(const SimulateArgs& args, std::ostream& out, std::ostream& err) {
  namespace fs = std::filesystem;
  const std::string json = result_json_path(args.result);
  std::error_code ec;
  if (!fs::is_regular_file(json, ec)) {
    throw InputError(args.result + ": not a result folder or result file (no result.json)");
  }
  const io::ResultSummary summary = io::read_result_summary(json);
  if (summary.input_file.empty()) {
    throw InputError(json + ": the result does not name the problem file it came from");
  }
  const solution::Solution s = solution::read_json(json);
  // A sweep member's result comes from its member's problem.
  io::ParseOptions options;
  try {
    const YAML::Node root = YAML::LoadFile(json);
    const YAML::Node sweep = root["sweep"];
    if (sweep && sweep.IsMap() && sweep["member"] && sweep["member"].IsScalar()) {
      options.sweep_member = sweep["member"].as<int>() - 1;
      options.check_sweep_members = false;
    }
  } catch (const YAML::Exception&) {
    // read_result_summary has read the file; a malformed sweep section means no member.
  }
  const io::ProblemFile file = io::load_problem_file(summary.input_file, options);
  if (!summary.input_hash.empty() && summary.input_hash != file.hash && !args.verbosity.quiet) {
    err << "note: " << summary.input_file << " has changed since the result was written; "
        << "simulating the file as it is now\n";
  }
  const ocp::Problem& problem = file.problem;
  if (problem.num_phases() != static_cast<int>(s.phases.size())) {
    throw InputError(json + ": the result has " + std::to_string(s.phases.size()) +
                     " phases; its problem file has " + std::to_string(problem.num_phases()));
  }
  const fs::path folder =
      args.output.empty() ? fs::path(json).parent_path() : fs::path(args.output);
  fs::create_directories(folder, ec);
  const std::string csv_path = (folder / "simulation.csv").string();
  std::ofstream csv(csv_path, std::ios::binary);
  if (!csv) throw InputError("cannot write '" + csv_path + "'");

  bool all_ok = true;
  bool header = false;
  char buf[40];
  for (int ph = 0; ph < problem.num_phases(); ++ph) {
    const ocp::Phase& phase = problem.phase(ph);
    const solution::PhaseTrajectory& traj = s.phases[static_cast<std::size_t>(ph)];
    if (traj.num_states() != phase.num_states() || traj.num_controls() != phase.num_controls()) {
      throw InputError(json + ": phase '" + traj.name +
                       "' has other state or control counts than the problem file's");
    }
    if (!header) {
      csv << "phase,t";
      for (const auto& n : traj.state_names) csv << ',' << n;
      for (const auto& n : traj.state_names) csv << ",dev." << n;
      csv << '\n';
      header = true;
    }
    if (!(traj.tf > traj.t0)) {
      out << "phase " << traj.name << ": zero duration, nothing to simulate\n";
      continue;
    }
    const ad::VectorFunction& f = phase.dynamics();
    ad::VectorFunction::Workspace ws = f.make_workspace();
    std::vector<double> z(static_cast<std::size_t>(phase.point_inputs()), 0.0);
    const int nx = phase.num_states(), nu = phase.num_controls();
    const Index np = std::min<Index>(s.parameters.size(), phase.num_parameters());
    auto rhs = [&](double t, const VecIn<double>& x, VecOut<double>& dx) {
      const VectorXd u = traj.control(t);
      std::copy(x.data(), x.data() + nx, z.begin());
      std::copy(u.data(), u.data() + nu, z.begin() + nx);
      std::copy(s.parameters.data(), s.parameters.data() + np, z.begin() + nx + nu);
      z.back() = t;
      f.eval(ws, z.data(), dx.data());
    };
    sim::IntegratorOptions options;
    options.relative_tolerance = args.relative_tolerance;
    options.absolute_tolerance = args.absolute_tolerance;
    const VectorXd times = solution::dense_times(traj, args.samples_per_interval);
    options.output_times.assign(times.data(), times.data() + times.size());
    const VectorXd nodes = traj.node_times();
    options.breakpoints.assign(nodes.data(), nodes.data() + nodes.size());
    const sim::IntegrationResult r =
        sim::integrate(rhs, traj.states.col(0), traj.t0, traj.tf, options);
    VectorXd worst = VectorXd::Zero(nx);
    VectorXd worst_t = VectorXd::Constant(nx, traj.t0);
    for (std::size_t k = 0; k < r.times.size(); ++k) {
      const double t = r.times[k];
      const VectorXd dev = r.states.col(static_cast<Index>(k)) - traj.state(t);
      std::snprintf(buf, sizeof buf, "%.12g", t);
      csv << traj.name << ',' << buf;
      for (int i = 0; i < nx; ++i) {
        std::snprintf(buf, sizeof buf, ",%.12g", r.states(i, static_cast<Index>(k)));
        csv << buf;
      }
      for (int i = 0; i < nx; ++i) {
        std::snprintf(buf, sizeof buf, ",%.12g", dev[i]);
        csv << buf;
        if (!(std::abs(dev[i]) <= worst[i])) {
          worst[i] = std::abs(dev[i]);
          worst_t[i] = t;
        }
      }
      csv << '\n';
    }
    const bool ok = r.status == sim::IntegrationStatus::kSuccess;
    all_ok = all_ok && ok;
    out << "phase " << traj.name << ": " << (ok ? "integrated" : "integration stopped")
        << " from t = " << format_number(traj.t0) << " to " << format_number(r.final_time) << " in "
        << r.stats.accepted_steps << " steps"
        << (ok ? "" : std::string(": ") + sim::to_string(r.status)) << "\n";
    for (int i = 0; i < nx; ++i) {
      out << "  largest deviation of " << traj.state_names[static_cast<std::size_t>(i)] << ": "
          << format_number(worst[i], 3) << " at t = " << format_number(worst_t[i], 6) << "\n";
    }
  }
  csv.flush();
  if (!csv) throw InputError("cannot write '" + csv_path + "'");
  if (!args.verbosity.quiet) err << "wrote " << csv_path << "\n";
  return all_ok ? kSolved : kNotSolved;
}

}  // namespace dcol::cli
