// Signed distance between two convex shapes through FCL 0.7 (libccd GJK/EPA), double only, with
// nearest points, the contact normal and the gradient of the distance with respect to both
// shapes' poses. FCL stays inside src/geometry/fcl_distance.cpp.
//
// Frames and signs. Each shape is defined in its own frame (see CollisionShape) and placed by a
// pose world_from_shape; every result is in the world frame. distance > 0: separated, the
// Euclidean distance; distance < 0: penetrating, minus the penetration depth. The normal is the
// unit vector from shape A toward shape B (moving B along it increases the distance), and
// point_b - point_a = distance * normal: the nearest points when separated, the deepest points of
// each shape inside the other when penetrating.
//
// Pose gradients are 6-vectors [translation; rotation] in the world frame, for perturbations
// t <- t + dt and R <- exp([dw]x) R (a rotation about the shape's own origin, world axes). For B:
// d distance / dt = normal and d distance / dw = (point_b - origin_b) x normal, the moment of the
// normal applied at the witness point; for A the same with -normal and point_a. They are exact
// first derivatives wherever the nearest points are unique (envelope theorem). has_gradient says
// whether they were computed: for every separated pair, and for penetrating pairs unless the depth
// came from EPA or no normal is defined (below).
//
// How. Spheres and capsules are a point or a segment swept by a ball, so their signed distance to
// anything is the core's distance minus the radius, exactly, while the core is clear. That query,
// and every separated query, runs without EPA: FCL's closed forms (a point against a sphere, box,
// capsule or cylinder; two segments) are exact, GJK does the rest. When the cores meet each other
// the depth is the sum of the radii (no normal: the direction is undefined); a sphere's centre
// inside a box, cylinder or mesh gets its exact depth from the nearest face. Only a capsule's
// segment meeting a box, cylinder or mesh, and penetrating pairs of those three, go to EPA.
//
// EPA is slow, and FCL 0.7's is fragile near degenerate contacts (measured here, sphere against a
// large box, before the exact route above took that pair over): 10-30 us typically, but up to
// 1 s per query with the core just inside an edge (0.05 s at epa_tolerance 1e-5, 0.3 s at 1e-6,
// 1.1 s at 1e-7); no end at all at tolerances below about 1e-8 with the core exactly on an edge;
// a nonsense depth (reported as EvaluationError when it exceeds what the shapes allow); or an
// assertion failure inside FCL, which aborts the process in Debian's build. For capsules against
// boxes prefer capsule_box_signed_distance (capsule_box_distance.hpp), which is exact.
//
// Accuracy. GJK on curved shapes stops when the distance improves by less than the tolerance; its
// witness points are then off by about sqrt(tolerance * curvature radius), so the normal (and the
// gradient) is much less accurate than the distance: measured on two unit spheres through GJK,
// 2e-5 at tolerance 1e-9 and 7e-7 at 1e-12. Polytope pairs and FCL's closed forms are exact. The
// analytic distances (point_box_distance.hpp, capsule_box_distance.hpp, sphere_distance.hpp) are
// exact everywhere and 10-100x cheaper where they apply.
//
// Hessian. FCL gives no second derivatives. A caller handing this to the derivative engine
// (ad::FunctionImpl) should drop the distance's own curvature, i.e. use the first-order model
// d + g . dx in the Lagrangian's Hessian (zero curvature; for a squared-distance cost the
// Gauss-Newton term g g^T). The missing term depends on the surfaces' curvature at the witness
// points and on how the witness points slide; it is zero for translations of polytopes in
// face-vertex contact and of order 1/r for spheres. Composed with kinematics, the second
// derivatives of the witness points' motion (through the point Jacobians' derivatives) are exact
// and may be kept; or use a quasi-Newton Hessian.
//
// Cost: see bench/bench_geometry.cpp; each query allocates inside FCL.
#pragma once

#include <memory>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace dcol::geometry {

using Vector6d = Eigen::Matrix<double, 6, 1>;

// An immutable convex shape; copies share it. Shape frames:
//  - sphere: centred on the origin;
//  - box: centred, edges along the axes, given by its half extents;
//  - capsule, cylinder: axis z, centred; `length` is the capsule's segment (between the centres
//    of its end spheres) and the cylinder's height;
//  - convex mesh: vertices in the shape frame, faces as vertex index lists, counter-clockwise seen
//    from outside. The mesh must be a closed convex polytope.
// The factories throw InputError on non-positive or non-finite sizes, bad indices, faces with
// fewer than three vertices, non-planar faces or a non-convex vertex set.
class CollisionShape {
 public:
  enum class Kind { kSphere, kBox, kCapsule, kCylinder, kConvexMesh };

  static CollisionShape sphere(double radius);
  static CollisionShape box(const Eigen::Vector3d& half_extents);
  static CollisionShape capsule(double radius, double length);
  static CollisionShape cylinder(double radius, double length);
  static CollisionShape convex_mesh(std::vector<Eigen::Vector3d> vertices,
                                    const std::vector<std::vector<int>>& faces);

  Kind kind() const;

  struct Impl;  // defined with the implementation; holds the FCL geometry

 private:
  explicit CollisionShape(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}
  std::shared_ptr<const Impl> impl_;

  friend struct FclAccess;
};

struct DistanceOptions {
  // GJK stops when an iteration improves the distance by less than this [length units].
  double gjk_tolerance = 1e-9;
  // EPA stops when its bounds on the depth are this close; the distance is then within it.
  double epa_tolerance = 1e-6;
};

struct DistanceResult {
  double distance = 0.0;
  Eigen::Vector3d point_a = Eigen::Vector3d::Zero();
  Eigen::Vector3d point_b = Eigen::Vector3d::Zero();
  // Zero when no direction is defined: |distance| below rounding, or the balls' cores meeting.
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  bool separated = false;
  bool has_gradient = false;
  // d distance / d(pose of A), d distance / d(pose of B), when has_gradient; zero otherwise.
  Vector6d gradient_a = Vector6d::Zero();
  Vector6d gradient_b = Vector6d::Zero();
};

// Throws InputError on a non-finite pose or a non-positive tolerance, EvaluationError when FCL
// fails (EPA not converging or returning an impossible depth).
DistanceResult signed_distance(const CollisionShape& a, const Eigen::Isometry3d& world_from_a,
                               const CollisionShape& b, const Eigen::Isometry3d& world_from_b,
                               const DistanceOptions& options = DistanceOptions());

}  // namespace dcol::geometry
