// The one-axis return function: minimum time for x1' = x2, x2' = u, |u| <= a, from (x1, x2) to
// (x1f, x2f), its bang-bang switching structure, and the two-switch extremal controls that reach
// the same target at a prescribed later time T.
//
// Time-optimal control has one switch (spec section 1, paper (15)-(16)):
//   accelerate first (+a, -a): w = +sqrt(a (x1f - x1) + (x2^2 + x2f^2) / 2), time (2w - x2 -
//   x2f)/a; decelerate first (-a, +a): w = -sqrt(a (x1 - x1f) + (x2^2 + x2f^2) / 2), time (x2 + x2f
//   - 2w)/a;
// w is the velocity at the switch. Off the switching curve exactly one case is valid; on it both
// coincide (one arc has zero length) and the accelerate-first case is reported.
//
// Exact arrival at a later time T is not always possible. With D = x1f - x1 - x2 T, the end
// positions reachable at T with the right end velocity form [D_min(T), D_max(T)], reached by
// (-a, +a) and (+a, -a); the T that fail are those in up to two open intervals,
//   ((-2 w_a - x2 - x2f)/a, (2 w_a - x2 - x2f)/a)  if w_a^2 = a (x1f - x1) + (x2^2 + x2f^2)/2 >= 0,
//   ((-2 w_d + x2 + x2f)/a, (2 w_d + x2 + x2f)/a)  if w_d^2 = a (x1 - x1f) + (x2^2 + x2f^2)/2 >= 0,
// whose upper ends are the two bang-bang times. With x2f = 0 (a target at rest) no gap lies above
// the minimum time; with a moving target one can (from (0, 10) to (10, 10) with a = 1 the times
// (1.026, 38.97) are impossible), which is why several axes cannot always share the slowest
// axis's time (return_family.hpp).
//
// Extremals at a feasible time T (spec section 2): (+a, -a, +a) with arc lengths (t1, t2, t3), or
// (-a, +a, -a). With q = (x2f - x2) / a, for (+a, -a, +a)
//   t2 = (T - q) / 2,  t1 + t3 = S = (T + q) / 2,  t1 = (D/a - S^2/2 + t2 T - t2^2/2) / (T - q),
// and (-a, +a, -a) is the same with a replaced by -a. The quadratic terms in t1 cancel, so t1 is
// linear in D; t1 = S gives D_max and t1 = 0 gives D_min, so each extremal exists at every
// feasible T. Degenerate cases: T = q (only u = +a reaches x2f; t2 = 0), T at the minimum time or
// at a gap's end (t1 = S or t1 = 0: one arc vanishes and both extremals are the same bang-bang
// control), T = 0 (already at the target).
#pragma once

#include "dcol/seed/axis_profile.hpp"

namespace dcol::seed {

enum class AxisCase { kAccelerateFirst, kDecelerateFirst };

struct AxisReturn {
  double time;           // minimum time to the target
  double switch_time;    // when the control changes sign (0 <= switch_time <= time)
  double peak_velocity;  // w, the velocity at the switch
  AxisCase arc_case;
  double first_control;   // +a (accelerate first) or -a
  double second_control;  // -first_control
};

// Throws InputError unless a > 0 and all values are finite.
AxisReturn axis_return(double x, double v, double xf, double vf, double a);
double axis_return_time(double x, double v, double xf, double vf, double a);
// The time-optimal control as a two-piece profile starting at (x, v).
AxisProfile axis_time_optimal_profile(double x, double v, double xf, double vf, double a);

// The arrival times of one axis: the minimum time and the gaps above it (open intervals of times
// at which the target cannot be reached exactly), in increasing order.
struct AxisTimes {
  double min_time;
  int gap_count;
  double gap_lo[2];
  double gap_hi[2];
};

AxisTimes axis_arrival_times(double x, double v, double xf, double vf, double a);
// True if T is the minimum time or later and in no gap (a relative slack of 1e-9 on each end).
bool axis_time_feasible(const AxisTimes& times, double time);
// The earliest time at which every axis can arrive: the largest minimum time, moved up to the end
// of any gap it falls in until it falls in none.
double common_arrival_time(const AxisTimes* axes, int count);

// The sign pattern of a two-switch extremal control.
enum class Extremal { kPlusMinusPlus, kMinusPlusMinus };

struct ExtremalArcs {
  double t1;  // first arc, control first_control
  double t2;  // second arc, control -first_control
  double t3;  // third arc, control first_control
  double first_control;
};

// Arc lengths of an extremal control reaching (xf, vf) at exactly T. Throws InputError if T is
// not feasible (axis_time_feasible; within the slack the arcs are clamped to the nearest
// feasible control).
ExtremalArcs axis_extremal_arcs(double x, double v, double xf, double vf, double a, double time,
                                Extremal which);
AxisProfile axis_extremal_profile(double x, double v, double xf, double vf, double a, double time,
                                  Extremal which);

}  // namespace dcol::seed
