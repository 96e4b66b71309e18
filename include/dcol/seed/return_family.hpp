// The unconstrained return function of n independent double-integrator axes, |u_i| <= a_i, and
// the one-parameter family of time-optimal trajectories it admits (spec section 2).
//
// The slowest axis sets the time, T = max_i (axis minimum time), paper (17), and moves
// time-optimally (one switch). Every other axis must arrive at exactly T: its extremal controls
// are (+a, -a, +a) and (-a, +a, -a) (axis_return.hpp). Paper (17) takes for granted that every
// axis can arrive at T; toward a moving target an axis may be unable to (a gap of arrival times,
// axis_return.hpp), and then T is the first time after max_i that every axis can meet; the axis
// whose gap ends there is the one that sets T, and its two extremals coincide. Extremal 1 uses (+a,
// -a, +a) on every non-slowest axis, extremal 2 uses (-a, +a, -a); the family member
//   u(lambda) = lambda u_e1 + (1 - lambda) u_e2,  lambda in [0, 1],
// stays within the bounds and, each axis being linear, its state is the same convex combination of
// the extremals' states at every time, so it reaches the target at T. lambda = 1 is extremal 1.
#pragma once

#include "dcol/seed/axis_return.hpp"
#include "dcol/seed/control_segment.hpp"
#include "dcol/seed/state.hpp"

namespace dcol::seed {

struct UnconstrainedReturn {
  double time;          // T: the slowest axis's minimum time, or the end of a gap above it
  Index slowest_axis;   // the axis that sets T (the lowest index on a tie)
  VectorXd axis_times;  // every axis's own minimum time
};

// Throws InputError on mismatched sizes or a bound that is not positive.
UnconstrainedReturn unconstrained_return(const State& from, const State& to,
                                         const VectorXd& accel_bound);
double unconstrained_return_time(const State& from, const State& to, const VectorXd& accel_bound);

class ReturnFamily {
 public:
  // The family arriving at the unconstrained return time.
  ReturnFamily(const State& from, const State& to, const VectorXd& accel_bound);

  double time() const { return time_; }
  Index slowest_axis() const { return slowest_axis_; }
  Index dimension() const { return extremal_[0].dimension(); }
  const State& from() const { return from_; }
  const State& to() const { return to_; }
  const VectorXd& accel_bound() const { return accel_bound_; }

  // The extremal trajectory; kPlusMinusPlus is extremal 1 (lambda = 1).
  const ControlSegment& extremal(Extremal which) const {
    return extremal_[which == Extremal::kPlusMinusPlus ? 0 : 1];
  }
  // The arcs of axis i's extremal control (for the slowest axis, its time-optimal arcs, t3 = 0).
  ExtremalArcs arcs(Index axis, Extremal which) const;
  // lambda in [0, 1] (clamped).
  ControlSegment member(double lambda) const;
  // `count` >= 2 positions along an extremal at equally spaced times, one per column: the
  // extremal path Gamma_1 or Gamma_2 in position space.
  MatrixXd extremal_path(Extremal which, Index count) const;

 private:
  State from_;
  State to_;
  VectorXd accel_bound_;
  double time_ = 0.0;
  Index slowest_axis_ = 0;
  ControlSegment extremal_[2];
};

}  // namespace dcol::seed
