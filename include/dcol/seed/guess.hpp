// A seeder trajectory as a phase's initial guess: the trajectory sampled at chosen times, its
// states and controls routed to the phase's named states and controls by an explicit map, and the
// phase's final time guess set from the motion time.
//
// The seeder's state order is interleaved by axis: (position 0, velocity 0, position 1,
// velocity 1, ...), which for the planar seeder is the paper's (x, x', y, y'). Positions and
// velocities are those the trajectory reports (through its output map, so an inertia-transformed
// seed gives theta and theta'); its controls are the seeder's u. Times in the guess are absolute:
// the seed's time 0 is the phase's initial time guess.
//
// Any sampling works because the transcription interpolates the guess linearly between its
// times; sampling also at a mesh's nodes and midpoints (GuessSampling::mesh) makes the NLP start
// reproduce the seed exactly there.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "dcol/ocp/phase.hpp"
#include "dcol/seed/pseudo_return.hpp"
#include "dcol/seed/trajectory.hpp"
#include "dcol/transcription/mesh.hpp"
#include "dcol/transcription/scheme.hpp"

namespace dcol::seed {

// Where each seeder quantity goes in the phase. Phase states and controls that nothing maps to are
// filled with 0 clamped into their bounds (the phase's state bounds, control bounds).
struct GuessMap {
  // 2 n entries for an n-axis seed, in the interleaved order above: the phase state that receives
  // each seeder state, or "" to drop it.
  std::vector<std::string> states;
  // Without control_function: n entries, the phase control that receives each seeder control, or
  // "" to drop it. With control_function: one name per output of that function.
  std::vector<std::string> controls;
  // Optional: the phase's controls computed from a sample instead of copied, e.g. joint torques
  // from the inverse dynamics M(q) q'' + C(q, q') q' of a joint-space seed. Returns
  // controls.size() values.
  std::function<VectorXd(const Sample&)> control_function;

  // The identity map for a phase whose states are named in the seeder's interleaved order.
  static GuessMap interleaved(std::vector<std::string> state_names,
                              std::vector<std::string> control_names);
};

struct GuessSampling {
  int samples = 201;  // equally spaced times on [0, duration], >= 2
  // Also every segment junction and bang-bang switch, where the controls change.
  bool include_breakpoints = true;
  // Also the nodes of this mesh, stretched over the motion, and with `midpoints` its intervals'
  // midpoints (set it to transcription::has_midpoints(scheme) for the phase's scheme).
  std::optional<transcription::Mesh> mesh;
  bool midpoints = true;
};

// The sample times (relative to the seed's start), sorted, without near-duplicates (closer than
// 1e-12 of the duration). Throws InputError on an empty trajectory or samples < 2.
VectorXd guess_times(const Trajectory& trajectory, const GuessSampling& sampling = {});

// The guess for `phase` from `trajectory` at `times` (relative, strictly increasing), shifted by
// the phase's initial time guess. Throws InputError on an unknown or repeated name, a map of the
// wrong size, or a control_function returning the wrong size.
ocp::Guess seed_guess(const Trajectory& trajectory, const ocp::Phase& phase, const GuessMap& map,
                      const VectorXd& times);

// Sets the phase's guess from the trajectory and, when the final time is free, its final time
// guess to t0 + duration (clamped into the final time bounds). Returns the guess it set.
ocp::Guess apply_seed(ocp::Phase& phase, const Trajectory& trajectory, const GuessMap& map,
                      const GuessSampling& sampling = {});
// The same from a seeder result; throws InputError unless the seed reached its target.
ocp::Guess apply_seed(ocp::Phase& phase, const SeedResult& seed, const GuessMap& map,
                      const GuessSampling& sampling = {});

}  // namespace dcol::seed
