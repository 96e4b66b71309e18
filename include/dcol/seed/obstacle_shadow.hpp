// How the family of unconstrained time-optimal trajectories (return_family.hpp) meets circular
// obstacles in the plane: which members intersect a circle, the dynamic obstacle shadow test, the
// member tangent to a circle, and the choice of a member that avoids a set of circles.
//
// "Intersects" means some point of the path lies more than `tolerance` inside the circle, so a
// path that touches the boundary (a tangency, or a start or end on it) does not intersect it.
// The family index lambda follows return_family.hpp: lambda = 1 is extremal 1 (+a, -a, +a),
// lambda = 0 is extremal 2.
#pragma once

#include <optional>
#include <vector>

#include "dcol/seed/circle.hpp"
#include "dcol/seed/control_segment.hpp"
#include "dcol/seed/return_family.hpp"

namespace dcol::seed {

inline constexpr double kContactTolerance = 1e-9;

// Indices of the circles a planar segment intersects, in increasing index order.
std::vector<Index> intersected_obstacles(const ControlSegment& path,
                                         const std::vector<Circle>& obstacles,
                                         double tolerance = kContactTolerance);

// The spec's dynamic obstacle shadow test: both extremal paths intersect the circle, from which
// (spec section 3) every unconstrained time-optimal trajectory does; exact for states off the
// circle's boundary (see tangent_members for states on it).
bool in_dynamic_shadow(const ReturnFamily& family, const Circle& circle,
                       double tolerance = kContactTolerance);

struct TangentMember {
  double lambda;
  double touch_time;  // when the member touches the circle
  double clearance;   // its clearance from the circle there: >= -tolerance, ~0
  ControlSegment path;
};

// Outside the shadow with one extremal intersecting the circle: the member that just touches it,
// found by bisection on lambda between the free and the intersecting extremal (a member starting
// on the circle's boundary is judged by clearance_after_start, so its starting contact does not
// count). nullopt unless exactly one extremal intersects the circle.
std::optional<TangentMember> tangent_member(const ReturnFamily& family, const Circle& circle,
                                            double tolerance = kContactTolerance);

// Every member that just touches the circle: lambda is tried on `grid` >= 2 equally spaced values
// and, for each maximal run of values whose members avoid the circle, the ends of the run next to
// a blocked value are refined by bisection. Beyond tangent_member this covers a start on the
// circle's boundary (after a tangency), where both extremals can intersect the circle while the
// members between them do not: the spec's two-extremal shadow test is exact only off the
// boundary. Empty if every grid member intersects the circle (the shadow, on this grid) or none
// does. Ordered by decreasing touch time.
std::vector<TangentMember> tangent_members(const ReturnFamily& family, const Circle& circle,
                                           double tolerance = kContactTolerance, int grid = 17);

struct FreeMember {
  double lambda;
  ControlSegment path;
};

// A member intersecting none of the circles: lambda is tried on `grid` >= 2 equally spaced values
// and the centre of the widest run of free values is returned, the member farthest (in lambda)
// from the blocked ones. nullopt if no grid value is free.
std::optional<FreeMember> free_member(const ReturnFamily& family,
                                      const std::vector<Circle>& obstacles,
                                      double tolerance = kContactTolerance, int grid = 17);

}  // namespace dcol::seed
