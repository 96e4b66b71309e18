#include "dcol/seed/guess.hpp"

#include <algorithm>
#include <cmath>
#include <variant>

#include "dcol/core/error.hpp"

namespace dcol::seed {

namespace {

// Row of `name` in `names`; throws naming what was looked for.
int find_name(const std::vector<std::string>& names, const std::string& name, const char* what,
              const std::string& phase) {
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) {
    throw InputError("seed guess: phase '" + phase + "' has no " + what + " named '" + name + "'");
  }
  return static_cast<int>(it - names.begin());
}

// Target rows of a name list; -1 for "". Each phase row may be the target of one entry only.
std::vector<int> resolve(const std::vector<std::string>& entries,
                         const std::vector<std::string>& names, const char* what,
                         const std::string& phase) {
  std::vector<int> rows;
  std::vector<bool> used(names.size(), false);
  for (const std::string& e : entries) {
    if (e.empty()) {
      rows.push_back(-1);
      continue;
    }
    const int r = find_name(names, e, what, phase);
    if (used[r]) {
      throw InputError("seed guess: phase '" + phase + "': " + what + " '" + e +
                       "' is mapped twice");
    }
    used[r] = true;
    rows.push_back(r);
  }
  return rows;
}

double clamp0(double lo, double hi) {
  return std::min(std::max(0.0, lo), hi);
}

}  // namespace

GuessMap GuessMap::interleaved(std::vector<std::string> state_names,
                               std::vector<std::string> control_names) {
  GuessMap m;
  m.states = std::move(state_names);
  m.controls = std::move(control_names);
  return m;
}

VectorXd guess_times(const Trajectory& trajectory, const GuessSampling& sampling) {
  const double T = trajectory.duration();
  if (!(T > 0.0)) throw InputError("seed guess: the trajectory is empty");
  if (sampling.samples < 2) {
    throw InputError("seed guess: need at least 2 samples, got " +
                     std::to_string(sampling.samples));
  }
  std::vector<double> t;
  for (int j = 0; j < sampling.samples; ++j) t.push_back(T * j / (sampling.samples - 1));
  if (sampling.include_breakpoints) {
    for (Index i = 0; i < trajectory.segment_count(); ++i) {
      const double t0 = trajectory.segment_start_time(i);
      t.push_back(t0);
      if (const auto* c = std::get_if<ControlSegment>(&trajectory.segment(i))) {
        for (double b : c->breakpoints()) t.push_back(t0 + b);
      }
    }
  }
  if (sampling.mesh) {
    const transcription::Mesh& mesh = *sampling.mesh;
    for (int k = 0; k <= mesh.intervals(); ++k) t.push_back(T * mesh.node(k));
    if (sampling.midpoints) {
      for (int k = 0; k < mesh.intervals(); ++k) t.push_back(T * mesh.midpoint(k));
    }
  }
  for (double& v : t) v = std::clamp(v, 0.0, T);
  std::sort(t.begin(), t.end());
  std::vector<double> unique;
  const double eps = 1e-12 * T;
  for (double v : t) {
    if (unique.empty() || v - unique.back() > eps) unique.push_back(v);
  }
  // The end is always T exactly, so the guess covers the whole motion.
  unique.back() = T;
  return Eigen::Map<const VectorXd>(unique.data(), static_cast<Index>(unique.size()));
}

ocp::Guess seed_guess(const Trajectory& trajectory, const ocp::Phase& phase, const GuessMap& map,
                      const VectorXd& times) {
  const Index n = trajectory.dimension();
  const std::string& name = phase.name();
  if (static_cast<Index>(map.states.size()) != 2 * n) {
    throw InputError("seed guess: the state map has " + std::to_string(map.states.size()) +
                     " entries; a " + std::to_string(n) + "-axis seed has " +
                     std::to_string(2 * n) + " states (position, velocity per axis)");
  }
  if (!map.control_function && static_cast<Index>(map.controls.size()) != n) {
    throw InputError("seed guess: the control map has " + std::to_string(map.controls.size()) +
                     " entries; a " + std::to_string(n) + "-axis seed has " + std::to_string(n) +
                     " controls");
  }
  if (times.size() < 2) throw InputError("seed guess: need at least 2 times");
  for (Index j = 1; j < times.size(); ++j) {
    if (!(times[j] > times[j - 1])) {
      throw InputError("seed guess: times must increase strictly (at index " + std::to_string(j) +
                       ")");
    }
  }
  const std::vector<int> state_rows = resolve(map.states, phase.state_names(), "state", name);
  const std::vector<int> control_rows =
      resolve(map.controls, phase.control_names(), "control", name);

  const Index k = times.size();
  ocp::Guess g;
  g.time = times.array() + phase.initial_time().guess;
  g.states.resize(phase.num_states(), k);
  g.controls.resize(phase.num_controls(), k);
  for (int i = 0; i < phase.num_states(); ++i) {
    g.states.row(i).setConstant(clamp0(phase.state_lower()[i], phase.state_upper()[i]));
  }
  for (int i = 0; i < phase.num_controls(); ++i) {
    g.controls.row(i).setConstant(clamp0(phase.control_lower()[i], phase.control_upper()[i]));
  }
  for (Index j = 0; j < k; ++j) {
    const Sample s = trajectory.sample(times[j]);
    for (Index a = 0; a < n; ++a) {
      if (state_rows[2 * a] >= 0) g.states(state_rows[2 * a], j) = s.position[a];
      if (state_rows[2 * a + 1] >= 0) g.states(state_rows[2 * a + 1], j) = s.velocity[a];
    }
    if (map.control_function) {
      const VectorXd u = map.control_function(s);
      if (u.size() != static_cast<Index>(control_rows.size())) {
        throw InputError("seed guess: the control function returned " + std::to_string(u.size()) +
                         " values for " + std::to_string(control_rows.size()) + " mapped controls");
      }
      for (std::size_t c = 0; c < control_rows.size(); ++c) {
        if (control_rows[c] >= 0) g.controls(control_rows[c], j) = u[static_cast<Index>(c)];
      }
    } else {
      for (Index a = 0; a < n; ++a) {
        if (control_rows[a] >= 0) g.controls(control_rows[a], j) = s.control[a];
      }
    }
  }
  return g;
}

ocp::Guess apply_seed(ocp::Phase& phase, const Trajectory& trajectory, const GuessMap& map,
                      const GuessSampling& sampling) {
  ocp::Guess g = seed_guess(trajectory, phase, map, guess_times(trajectory, sampling));
  const ocp::TimeBounds tf = phase.final_time();
  if (!tf.fixed()) {
    const double t0 = phase.initial_time().guess;
    const double guess = std::clamp(t0 + trajectory.duration(), tf.lower, tf.upper);
    phase.set_final_time_bounds(tf.lower, tf.upper, guess);
  }
  phase.set_guess(g);
  return g;
}

ocp::Guess apply_seed(ocp::Phase& phase, const SeedResult& seed, const GuessMap& map,
                      const GuessSampling& sampling) {
  if (!seed.ok()) {
    throw InputError(std::string("seed guess: the seed did not reach its target (") +
                     to_string(seed.status) + (seed.message.empty() ? "" : ": " + seed.message) +
                     ")");
  }
  return apply_seed(phase, seed.trajectory, map, sampling);
}

}  // namespace dcol::seed
