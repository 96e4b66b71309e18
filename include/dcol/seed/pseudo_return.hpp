// The pseudo-return-function seeder (spec section 4, Algorithm 1): a complete, collision-free
// trajectory within the control bounds, made of bang-bang segments and arcs along obstacles,
// avoiding one obstacle at a time.
//
// At the current state: integrate both extremal trajectories to the target; J1, J2 are the
// obstacles they intersect; from each the one closest to the current position is kept, and the
// nearest obstacle k is the closer of those two.
//  - If some member of the unconstrained family avoids every obstacle, follow it to the target
//    and stop (step 4). This contains the spec's "J1 and J2 both empty" and goes further: any free
//    member arrives at the unconstrained minimum time, so nothing is lost by taking it, and the
//    member chosen is the centre of the widest free range of lambda (obstacle_shadow.hpp).
//  - Otherwise, if some members avoid k, follow a member tangent to k up to the tangency point
//    (step 2); if every member meets k (its dynamic shadow), follow the constrained return
//    function's path around k up to its exit point (step 3), searching both sides. Repeat.
// The spec chooses between steps 2 and 3 by whether the nearest obstacles of J1 and J2 differ,
// i.e. by the two extremals alone. That test is exact away from obstacle boundaries, but at a
// tangency or exit point both extremals can meet the obstacle just touched while members between
// them do not, so the members are sampled instead (tangent_members: the tangents sit at the ends
// of every range of lambda whose members avoid k); step 3 is also the fallback when no tangent
// verifies.
//
// Every piece is checked against all obstacles before it is taken (exactly, see clearance.hpp),
// so the result is collision-free by construction. When a piece fails, the obstacle it runs into
// first is tried as k; when a constrained path's segments dip into its own obstacle (at speed the
// bang-bang junctions can turn tighter than the arc), the arc is retried on slightly larger
// concentric circles (SeedOptions::arc_inflations). An obstacle the current state touches (just
// left at a tangency or exit point) is tried as k last: it is always the nearest by distance,
// but the spec means the next one ahead.
//
// Dead ends. The spec's special cases (section 4) are states from which no piece verifies, most
// often a fast approach to an obstacle in its shadow that cannot slow to the arc's speed bound in
// time. Rather than intermediate goals, the seeder backtracks: the verified alternatives at each
// state (other tangents, the other side, other candidate obstacles) are tried depth first, within
// SeedOptions::max_backtracks and max_steps, so the work is bounded. Where the two sides of an
// obstacle are equally good (the spec's mirror detours, section 6), both continuations are planned
// to the end and the faster is kept. When the budget runs out the seeder returns kBlocked or
// kStepLimit with the collision-free part of the first path it tried; it never loops or throws.
//
// Work. At each switching point: O(m) for m obstacles (free-member and verification checks, with
// bounding-box rejection) plus the single-obstacle searches, whose cost does not depend on m.
#pragma once

#include <string>
#include <vector>

#include "dcol/seed/constrained_return.hpp"
#include "dcol/seed/obstacle_shadow.hpp"
#include "dcol/seed/planar_problem.hpp"
#include "dcol/seed/trajectory.hpp"

namespace dcol::seed {

struct SeedOptions {
  double contact_tolerance = kContactTolerance;  // depth below which touching is not a collision
  int max_steps = 200;                           // committed pieces over all branches
  int max_backtracks = 24;                       // alternatives tried after a dead end
  int max_candidates = 6;                        // obstacles tried as k at one state
  int member_grid = 17;                          // lambda values tried for a free member
  std::vector<double> arc_inflations = {0.0, 0.01, 0.05, 0.15};  // relative radius increase
  double tie_tolerance = 1e-3;  // relative: sides this close are a tie
  int max_lookahead = 3;        // nested tie resolutions
  // A tangent or constrained piece must last at least this fraction of the return function's
  // value at its start: shorter ones make no real progress and invite a Zeno sequence of ever
  // shorter pieces along one obstacle.
  double min_step_fraction = 1e-3;
  // The constrained searches; their contact_tolerance and member_grid are taken from above.
  ConstrainedReturnOptions constrained;
};

enum class SeedStatus {
  kSuccess,    // reached the target
  kBlocked,    // no verified piece, or the backtrack budget spent: needs intermediate goals
  kStepLimit,  // max_steps spent before reaching the target
};

const char* to_string(SeedStatus status);

enum class SeedStepKind { kFinal, kTangent, kConstrained };

struct SeedStep {
  SeedStepKind kind;
  Index obstacle;   // k, or -1 for the final step
  double start;     // time at which the piece starts
  double duration;  // of the committed piece (approach + arc for kConstrained)
  double lambda;    // family member (approach member for kConstrained)
  int direction;    // kConstrained: +1 clockwise, -1 counter-clockwise; 0 otherwise
  double estimate;  // the return function's value at the step: T, or w_c for kConstrained
};

struct SeedResult {
  SeedStatus status = SeedStatus::kBlocked;
  Trajectory trajectory;        // complete on success; the collision-free part found otherwise
  std::vector<SeedStep> steps;  // the switching points, in order
  int steps_used = 0;           // committed pieces over all branches, including discarded ones
  int backtracks = 0;           // alternatives tried after dead ends
  std::string message;          // empty on success

  bool ok() const { return status == SeedStatus::kSuccess; }
  double motion_time() const { return trajectory.duration(); }
};

// Throws InputError on a malformed problem (validate()); a problem it cannot solve gives a status.
SeedResult pseudo_return_seed(const PlanarProblem& problem, const SeedOptions& options = {});

}  // namespace dcol::seed
