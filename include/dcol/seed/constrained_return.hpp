// The constrained return function of one circular obstacle (spec section 3, paper (18)-(27)):
// the near-time-optimal motion from a state inside the obstacle's dynamic shadow.
//
// The path has three parts: an unconstrained segment to the entry state p(s1, s1') on the circle,
// an arc along the circle with a tangential speed linear in time, and an unconstrained segment from
// the exit state p(s2, s2') to the target (circle.hpp gives p). With speeds as magnitudes and
// direction = +1 (clockwise, s increasing) or -1,
//   tau1 = w_u(x0, p(s1, s1')),  tau2 = 2 |s2 - s1| / (speed1 + speed2),  tau3 = w_u(p(s2, s2'),
//   xf),
// and w_c = min tau1 + tau2 + tau3 over (s1, speed1, s2, speed2).
//
// Bounds on the arc. The speed bound is speed <= sqrt(a r) (the spec's lower estimate of the true
// limit) with a = min_i a_i: the centripetal acceleration turns through both axes, so with unequal
// bounds the smaller one is the one that holds everywhere. Beyond the spec, the tangential
// acceleration is limited to |s''| <= sqrt(a^2 - (v^2 / r)^2) with v the faster end speed, so the
// whole acceleration vector has norm <= a and the arc honours the bound on every axis; the spec's
// speed bound alone guarantees that only at constant speed.
//
// The search. The cost is algebraic but not smooth: w_u is a maximum over axes and each axis time
// has a kink on its switching curve, and the optimum often lies on the speed bound. Nelder-Mead
// copes with both and needs no derivatives, so it is used instead of a (projected) Newton method.
// It runs over z = (phi1, dphi, mu, nu) in which the arc bounds become a box: phi1 = s1/r, dphi =
// |s2 - s1| / r in [0, 2 pi], mu in [0, 1] the faster end speed as a fraction of sqrt(a r), nu in
// [-1, 1] the fraction of the allowed speed change (nu > 0: the speed rises along the arc). Points
// outside the box are clamped onto it and pay their distance to it, so every evaluated arc is
// feasible. Starts: on each side, the entry and exit angles where the straight lines from the
// start and to the target are tangent to the circle, at several arc speeds, each run restarted
// once from its result (Nelder-Mead can stall); distinct local minima are all returned, best first.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "dcol/seed/arc_segment.hpp"
#include "dcol/seed/circle.hpp"
#include "dcol/seed/control_segment.hpp"
#include "dcol/seed/obstacle_shadow.hpp"
#include "dcol/seed/state.hpp"
#include "dcol/seed/trajectory.hpp"

namespace dcol::seed {

struct ConstrainedReturnOptions {
  // Arc speed levels (fractions of the speed bound) of the starts on each side.
  std::vector<double> start_speeds = {0.95, 0.65, 0.35};
  int max_evaluations = 1500;  // per Nelder-Mead run
  double cost_tolerance = 1e-12;
  double parameter_tolerance = 1e-9;
  double contact_tolerance = kContactTolerance;
  int member_grid = 17;  // lambda values tried for the two unconstrained segments
};

struct ConstrainedReturn {
  double time;  // tau1 + tau2 + tau3
  double tau1;
  double tau2;
  double tau3;
  int direction;  // +1 clockwise (s increasing), -1 counter-clockwise
  double s1;
  double speed1;
  double s2;
  double speed2;
  Circle arc_circle;  // the circle the arc runs on (the obstacle, or a slightly larger one)
  State entry;
  State exit;
  ControlSegment approach;  // start -> entry, a family member chosen to avoid the obstacle
  ArcSegment arc;
  ControlSegment departure;  // exit -> target, likewise
  bool approach_clear;       // false: every tried member of the approach family enters the obstacle
  bool departure_clear;

  // approach, arc, departure.
  Trajectory trajectory() const;
};

// The speed bound sqrt(min_i a_i r).
double arc_speed_limit(const Eigen::Vector2d& accel_bound, double radius);

// tau1 + tau2 + tau3 for the given junctions on `arc_circle`, or +infinity if they break the arc's
// bounds or order (direction * (s2 - s1) must lie in [0, 2 pi r]).
double constrained_cost(const State& from, const State& to, const Eigen::Vector2d& accel_bound,
                        const Circle& arc_circle, int direction, double s1, double speed1,
                        double s2, double speed2);

// Distinct local minima on one side (direction +1 or -1), best first, around `obstacle` with the
// arc on a concentric circle of radius arc_radius >= obstacle.radius (0: the obstacle's own).
std::vector<ConstrainedReturn> constrained_return_candidates(
    const State& from, const State& to, const Eigen::Vector2d& accel_bound, const Circle& obstacle,
    int direction, const ConstrainedReturnOptions& options = {}, double arc_radius = 0.0);

// The best candidate over both sides whose approach and departure avoid the obstacle; nullopt if
// there is none. Throws InputError if the start or target lies inside the obstacle.
std::optional<ConstrainedReturn> constrained_return(const State& from, const State& to,
                                                    const Eigen::Vector2d& accel_bound,
                                                    const Circle& obstacle,
                                                    const ConstrainedReturnOptions& options = {});

}  // namespace dcol::seed
