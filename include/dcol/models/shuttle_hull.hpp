// The shuttle's hull as a collision constraint set for the shuttle problems (shuttle_problems.hpp):
// links 2 and 3 (capsules along the link axes) and the satellite (a sphere) kept off a box fixed in
// frame S, through geometry::BodyDistance (analytic capsule-box and sphere-box routes, exact).
//
// The hull geometry. The spec's cuboid (8 x 37.19 x 6.5 m, centred at the CoM) is the shuttle's
// mass model, not its outline: it contains the mount point p_M = (0.71, 4.23, 0.30) (its top is
// at x3 = 3.25), so link 2 would start 2.55 m deep inside it; and its half-width 4 m reaches past
// the bay wall W (x1 < 2.5), so the paper's first starts of Table 1, where the satellite just
// touches the wall (0.007 m at q3(0) = 2.205), would have the satellite 0.29 m inside the hull.
// The geometry consistent with the paper's wall and mount is a box whose lateral faces are the
// wall's outer face x1 = +-wall.x1_max, whose top is the wall top x3 = wall.x3_max (the sill that
// carries link 1, so link 1 stands on the hull and is left out), with the spec's height below it
// and the spec's length centred on the CoM:
//   [-2.5, 2.5] x [-18.595, 18.595] x [-6.2, 0.3] in frame S.
// The bay is closed over by the box's top face: the arm may not reach into the open bay, a
// conservative reading. The wall constraint W is this box's side face below the sill; against the
// satellite the two coincide there (both may be active together: same value and gradient).
//
// Shapes and margins. Link i (i = 2, 3) is the capsule of radius links[i].radius around its axis
// from its joint to the next (the link's cylinder with hemispherical ends, so conservative by up
// to the radius at the ends); the satellite the sphere of satellite_radius. Joint 2 is 0.6 m above
// the top, so link 2's capsule clears the hull by 0.4 m at its root: the links' margin (default
// 0.1 m) must stay below that. The satellite's margin defaults to 0, the wall's default, since the
// paper's starts touch the wall to within 0.007 m.
//
// Constraint rows, in this order and each >= 0: "link2", "link3", "satellite" (those enabled):
// signed distance to the hull minus the margin, functions of q = x[3..5] only.
#pragma once

#include <Eigen/Core>

#include "dcol/geometry/body_distance.hpp"
#include "dcol/models/shuttle_arm.hpp"
#include "dcol/ocp/phase.hpp"

namespace dcol::models {

struct ShuttleHullOptions {
  bool link2 = true;
  bool link3 = true;
  bool satellite = true;
  double link_margin = 0.1;       // m
  double satellite_margin = 0.0;  // m
  // The hull box in frame S; when lower == upper (the default, zero) it is shuttle_hull_box's.
  Eigen::Vector3d lower = Eigen::Vector3d::Zero();
  Eigen::Vector3d upper = Eigen::Vector3d::Zero();
  geometry::DistanceHessian hessian = geometry::DistanceHessian::kExact;
};

// The hull box of the header, from the parameters: x1 within +-wall.x1_max, x2 within
// +-shuttle_size[1] / 2, x3 in [wall.x3_max - shuttle_size[2], wall.x3_max].
struct ShuttleHullBox {
  Eigen::Vector3d lower;
  Eigen::Vector3d upper;
};
ShuttleHullBox shuttle_hull_box(const ShuttleArmParameters& parameters);

// The distances of the enabled pairs (configuration: the arm's multibody model with the shuttle
// at rest at the origin of S). Throws InputError when no pair is enabled, a margin is negative
// or not finite, or the box is empty.
geometry::BodyDistance shuttle_hull_distance(const ShuttleArm& arm,
                                             const ShuttleHullOptions& options = {});

// Adds the path constraint "hull" (the rows above, >= 0) to a phase in the shuttle problems'
// state layout (12 states, q = x[3..5]). Throws InputError for a phase of another size.
void add_shuttle_hull_constraints(ocp::Phase& phase, const ShuttleArm& arm,
                                  const ShuttleHullOptions& options = {});

}  // namespace dcol::models
