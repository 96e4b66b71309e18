// FCL 0.7 behind geometry/fcl_distance.hpp. Signed distances use the libccd solver with
// enable_signed_distance; FCL's own GJK (GST_INDEP) returns wrong nearest points when penetrating
// and aborts on capsule-box penetration in Debian's build, so it is never used.
#include "dcol/geometry/fcl_distance.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <string>
#include <utility>

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/distance.h>

#include "dcol/core/error.hpp"

namespace dcol::geometry {

// Spheres and capsules are a core (a point, a segment) swept by a ball; `core` is that core as an
// FCL shape of radius zero, and null for the other kinds. Boxes, cylinders and meshes keep what
// the depth of a point inside them needs.
struct CollisionShape::Impl {
  Kind kind = Kind::kSphere;
  std::shared_ptr<fcl::CollisionGeometryd> geometry;
  std::shared_ptr<fcl::CollisionGeometryd> core;
  double ball_radius = 0.0;
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();  // box
  double radius = 0.0, half_length = 0.0;                  // cylinder
  std::vector<Eigen::Vector4d> planes;                     // mesh faces: unit normal, offset
};

struct FclAccess {
  static const CollisionShape::Impl& impl(const CollisionShape& shape) { return *shape.impl_; }
  static CollisionShape make(CollisionShape::Impl impl) {
    impl.geometry->computeLocalAABB();
    if (impl.core) impl.core->computeLocalAABB();
    return CollisionShape(std::make_shared<const CollisionShape::Impl>(std::move(impl)));
  }
};

namespace {

const char* kind_name(CollisionShape::Kind kind) {
  switch (kind) {
    case CollisionShape::Kind::kSphere:
      return "sphere";
    case CollisionShape::Kind::kBox:
      return "box";
    case CollisionShape::Kind::kCapsule:
      return "capsule";
    case CollisionShape::Kind::kCylinder:
      return "cylinder";
    case CollisionShape::Kind::kConvexMesh:
      return "convex mesh";
  }
  return "shape";
}

void require_size(const char* shape, const char* what, double value) {
  if (!(std::isfinite(value) && value > 0.0)) {
    throw InputError(std::string("CollisionShape::") + shape + ": " + what +
                     " must be positive and finite, got " + std::to_string(value));
  }
}

// Witness points closer than this (relative to their magnitude) give no direction: their
// difference is rounding noise.
constexpr double kNoiseLength = 1e-12;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

void require_pose(const char* which, const Eigen::Isometry3d& pose) {
  if (!pose.matrix().allFinite()) {
    throw InputError(std::string("signed_distance: the pose of shape ") + which + " is not finite");
  }
}

// An upper bound on the penetration depth of two convex shapes: along any direction u, moving one
// shape by the smaller of the two interval overlaps separates them, and that is at most half the
// sum of the widths. Directions: each shape's own axes, where its width is its local box's and
// the other's at most its bounding diameter. EPA exceeds this when it breaks down.
double largest_depth(const fcl::CollisionGeometryd& a, const fcl::CollisionGeometryd& b) {
  double bound = kInfinity;
  for (int i = 0; i < 3; ++i) {
    const double width_a = a.aabb_local.max_[i] - a.aabb_local.min_[i];
    const double width_b = b.aabb_local.max_[i] - b.aabb_local.min_[i];
    bound = std::min({bound, 0.5 * width_a + b.aabb_radius, 0.5 * width_b + a.aabb_radius});
  }
  return bound;
}

// Newell's normal of a polygon (not normalised): robust for any planar, simple polygon.
Eigen::Vector3d newell_normal(const std::vector<Eigen::Vector3d>& vertices,
                              const std::vector<int>& face) {
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  const std::size_t count = face.size();
  for (std::size_t k = 0; k < count; ++k) {
    const Eigen::Vector3d& p = vertices[face[k]];
    const Eigen::Vector3d& q = vertices[face[(k + 1) % count]];
    n += Eigen::Vector3d((p.y() - q.y()) * (p.z() + q.z()), (p.z() - q.z()) * (p.x() + q.x()),
                         (p.x() - q.x()) * (p.y() + q.y()));
  }
  return n;
}

// The nearest boundary point of a box, cylinder or mesh to a point inside it (or on it), in the
// shape's frame: the depth (distance to the boundary) and the outward normal there. Exact: a
// convex polytope's depth is the least distance to its face planes; a cylinder's the lesser of
// its side's and its caps'. Ties go to the first face in order.
struct InteriorContact {
  double depth = 0.0;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX();
};

InteriorContact interior_contact(const CollisionShape::Impl& shape, const Eigen::Vector3d& q) {
  InteriorContact contact;
  contact.depth = kInfinity;
  auto consider = [&](double depth, const Eigen::Vector3d& normal) {
    if (depth < contact.depth) {
      contact.depth = depth;
      contact.normal = normal;
    }
  };
  switch (shape.kind) {
    case CollisionShape::Kind::kBox:
      for (int i = 0; i < 3; ++i) {
        const double sign = q[i] < 0.0 ? -1.0 : 1.0;
        consider(shape.half_extents[i] - std::abs(q[i]), sign * Eigen::Vector3d::Unit(i));
      }
      break;
    case CollisionShape::Kind::kCylinder: {
      const double rho = std::hypot(q.x(), q.y());
      // On the axis every radial direction is nearest; x by the fixed tie-break.
      const Eigen::Vector3d radial =
          rho > 0.0 ? Eigen::Vector3d(q.x() / rho, q.y() / rho, 0.0) : Eigen::Vector3d::UnitX();
      consider(shape.radius - rho, radial);
      consider(shape.half_length - std::abs(q.z()),
               Eigen::Vector3d(0.0, 0.0, q.z() < 0.0 ? -1.0 : 1.0));
      break;
    }
    case CollisionShape::Kind::kConvexMesh:
      for (const Eigen::Vector4d& plane : shape.planes) {
        consider(plane.w() - plane.head<3>().dot(q), plane.head<3>());
      }
      break;
    case CollisionShape::Kind::kSphere:
    case CollisionShape::Kind::kCapsule:
      break;
  }
  return contact;
}

}  // namespace

CollisionShape CollisionShape::sphere(double radius) {
  require_size("sphere", "radius", radius);
  Impl impl;
  impl.kind = Kind::kSphere;
  impl.geometry = std::make_shared<fcl::Sphered>(radius);
  impl.core = std::make_shared<fcl::Sphered>(0.0);
  impl.ball_radius = radius;
  return FclAccess::make(std::move(impl));
}

CollisionShape CollisionShape::box(const Eigen::Vector3d& half_extents) {
  for (int i = 0; i < 3; ++i) require_size("box", "each half extent", half_extents[i]);
  const Eigen::Vector3d size = 2.0 * half_extents;
  Impl impl;
  impl.kind = Kind::kBox;
  impl.geometry = std::make_shared<fcl::Boxd>(size.x(), size.y(), size.z());
  impl.half_extents = half_extents;
  return FclAccess::make(std::move(impl));
}

CollisionShape CollisionShape::capsule(double radius, double length) {
  require_size("capsule", "radius", radius);
  require_size("capsule", "length", length);
  Impl impl;
  impl.kind = Kind::kCapsule;
  impl.geometry = std::make_shared<fcl::Capsuled>(radius, length);
  impl.core = std::make_shared<fcl::Capsuled>(0.0, length);
  impl.ball_radius = radius;
  return FclAccess::make(std::move(impl));
}

CollisionShape CollisionShape::cylinder(double radius, double length) {
  require_size("cylinder", "radius", radius);
  require_size("cylinder", "length", length);
  Impl impl;
  impl.kind = Kind::kCylinder;
  impl.geometry = std::make_shared<fcl::Cylinderd>(radius, length);
  impl.radius = radius;
  impl.half_length = 0.5 * length;
  return FclAccess::make(std::move(impl));
}

CollisionShape CollisionShape::convex_mesh(std::vector<Eigen::Vector3d> vertices,
                                           const std::vector<std::vector<int>>& faces) {
  const int n = static_cast<int>(vertices.size());
  if (n < 4 || faces.size() < 4) {
    throw InputError(
        "CollisionShape::convex_mesh: a closed polytope needs at least 4 vertices "
        "and 4 faces, got " +
        std::to_string(n) + " and " + std::to_string(faces.size()));
  }
  double scale = 0.0;
  for (int v = 0; v < n; ++v) {
    if (!vertices[v].allFinite()) {
      throw InputError("CollisionShape::convex_mesh: vertex " + std::to_string(v) +
                       " is not finite");
    }
    scale = std::max(scale, vertices[v].cwiseAbs().maxCoeff());
  }
  const double tolerance = 1e-9 * std::max(scale, 1.0);
  auto encoded = std::make_shared<std::vector<int>>();
  std::vector<Eigen::Vector4d> planes;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const std::vector<int>& face = faces[f];
    const std::string where = "CollisionShape::convex_mesh: face " + std::to_string(f);
    if (face.size() < 3) throw InputError(where + " has fewer than 3 vertices");
    for (const int index : face) {
      if (index < 0 || index >= n) {
        throw InputError(where + " has vertex index " + std::to_string(index) + " out of [0, " +
                         std::to_string(n) + ")");
      }
    }
    const Eigen::Vector3d normal = newell_normal(vertices, face);
    if (!(normal.norm() > tolerance * std::max(scale, 1.0))) {
      throw InputError(where + " is degenerate (zero area)");
    }
    const Eigen::Vector3d unit = normal.normalized();
    const double offset = unit.dot(vertices[face[0]]);
    for (const int index : face) {
      if (std::abs(unit.dot(vertices[index]) - offset) > tolerance) {
        throw InputError(where + " is not planar");
      }
    }
    for (int v = 0; v < n; ++v) {
      if (unit.dot(vertices[v]) - offset > tolerance) {
        throw InputError(where + ": vertex " + std::to_string(v) +
                         " lies outside its plane (the mesh is not convex, or the face is not "
                         "counter-clockwise seen from outside)");
      }
    }
    planes.emplace_back(unit.x(), unit.y(), unit.z(), offset);
    encoded->push_back(static_cast<int>(face.size()));
    encoded->insert(encoded->end(), face.begin(), face.end());
  }
  auto points = std::make_shared<std::vector<fcl::Vector3d>>(std::move(vertices));
  Impl impl;
  impl.kind = Kind::kConvexMesh;
  impl.geometry = std::make_shared<fcl::Convexd>(points, static_cast<int>(faces.size()), encoded);
  impl.planes = std::move(planes);
  return FclAccess::make(std::move(impl));
}

CollisionShape::Kind CollisionShape::kind() const {
  return impl_->kind;
}

DistanceResult signed_distance(const CollisionShape& a, const Eigen::Isometry3d& world_from_a,
                               const CollisionShape& b, const Eigen::Isometry3d& world_from_b,
                               const DistanceOptions& options) {
  require_pose("A", world_from_a);
  require_pose("B", world_from_b);
  if (!(options.gjk_tolerance > 0.0) || !(options.epa_tolerance > 0.0)) {
    throw InputError("signed_distance: the tolerances must be positive, got " +
                     std::to_string(options.gjk_tolerance) + " and " +
                     std::to_string(options.epa_tolerance));
  }
  const CollisionShape::Impl& shape_a = FclAccess::impl(a);
  const CollisionShape::Impl& shape_b = FclAccess::impl(b);
  auto failure = [&](const std::string& what) {
    return EvaluationError(std::string("signed_distance(") + kind_name(shape_a.kind) + ", " +
                           kind_name(shape_b.kind) + "): " + what);
  };
  auto query = [&](const fcl::CollisionGeometryd& geometry_a,
                   const fcl::CollisionGeometryd& geometry_b, bool signed_distance,
                   double tolerance) {
    fcl::DistanceRequestd request;
    request.enable_nearest_points = true;
    request.enable_signed_distance = signed_distance;
    request.gjk_solver_type = fcl::GST_LIBCCD;
    request.distance_tolerance = tolerance;
    fcl::DistanceResultd fcl_result;
    try {
      fcl::distance(&geometry_a, world_from_a, &geometry_b, world_from_b, request, fcl_result);
    } catch (const std::exception& e) {
      throw failure(std::string("FCL failed: ") + e.what());
    }
    return fcl_result;
  };

  DistanceResult result;
  bool resolved = false;
  if (shape_a.core || shape_b.core) {
    // A sphere or capsule is its core swept by a ball, so the pair's signed distance is the
    // distance between the cores (or core and shape) minus the radii, exactly, as long as the
    // cores are apart. FCL computes that without EPA: by closed forms for a point against a
    // sphere, box, capsule or cylinder and for two segments, by GJK otherwise. Shallow
    // penetrations are then exact and cheap, and EPA only sees pairs whose cores meet, a radius
    // deep, away from the nearly touching configurations where it aborts.
    const double margin = shape_a.ball_radius + shape_b.ball_radius;
    const auto& geometry_a = shape_a.core ? shape_a.core : shape_a.geometry;
    const auto& geometry_b = shape_b.core ? shape_b.core : shape_b.geometry;
    const fcl::DistanceResultd core = query(*geometry_a, *geometry_b, false, options.gjk_tolerance);
    if (core.min_distance > 0.0) {
      result.distance = core.min_distance - margin;
      const Eigen::Vector3d gap = core.nearest_points[1] - core.nearest_points[0];
      const double scale = std::max({1.0, core.nearest_points[0].cwiseAbs().maxCoeff(),
                                     core.nearest_points[1].cwiseAbs().maxCoeff()});
      if (gap.norm() > kNoiseLength * scale) {
        const Eigen::Vector3d n = gap / gap.norm();
        result.point_a = core.nearest_points[0] + shape_a.ball_radius * n;
        result.point_b = core.nearest_points[1] - shape_b.ball_radius * n;
        result.normal = n;
        result.has_gradient = true;
      } else {
        // The cores touch: the distance is still exact, but no direction is defined.
        result.point_a = core.nearest_points[0];
        result.point_b = core.nearest_points[1];
      }
      resolved = true;
    } else if (shape_a.core && shape_b.core) {
      // The cores meet. Points and segments have no interior, so neither has the cores'
      // Minkowski difference: the depth is the radii, exactly, and no normal is defined.
      result.distance = -margin;
      result.point_a = core.nearest_points[0];
      result.point_b = core.nearest_points[1];
      resolved = true;
    } else if (shape_a.kind == CollisionShape::Kind::kSphere ||
               shape_b.kind == CollisionShape::Kind::kSphere) {
      // A sphere's centre inside a box, cylinder or mesh: its depth is the centre's depth plus
      // the radius, with the nearest face's outward normal o. The sphere's deepest point is
      // centre - r o, the other shape's is the nearest face point centre + depth o.
      const bool sphere_is_a = shape_a.kind == CollisionShape::Kind::kSphere;
      const Eigen::Isometry3d& world_from_x = sphere_is_a ? world_from_b : world_from_a;
      const Eigen::Isometry3d& world_from_s = sphere_is_a ? world_from_a : world_from_b;
      const CollisionShape::Impl& x = sphere_is_a ? shape_b : shape_a;
      const double r = sphere_is_a ? shape_a.ball_radius : shape_b.ball_radius;
      const Eigen::Vector3d centre = world_from_s.translation();
      const InteriorContact contact = interior_contact(
          x, world_from_x.linear().transpose() * (centre - world_from_x.translation()));
      const Eigen::Vector3d outward = world_from_x.linear() * contact.normal;
      const Eigen::Vector3d sphere_point = centre - r * outward;
      const Eigen::Vector3d face_point = centre + contact.depth * outward;
      result.distance = -contact.depth - r;
      result.normal = sphere_is_a ? Eigen::Vector3d(-outward) : outward;
      result.point_a = sphere_is_a ? sphere_point : face_point;
      result.point_b = sphere_is_a ? face_point : sphere_point;
      result.has_gradient = true;
      resolved = true;
    }
  } else {
    // Separated pairs are settled by GJK alone (or FCL's closed forms), without EPA.
    const fcl::DistanceResultd unsigned_result =
        query(*shape_a.geometry, *shape_b.geometry, false, options.gjk_tolerance);
    if (unsigned_result.min_distance > 0.0) {
      result.distance = unsigned_result.min_distance;
      result.point_a = unsigned_result.nearest_points[0];
      result.point_b = unsigned_result.nearest_points[1];
      result.has_gradient = true;
      resolved = true;
    }
  }
  if (!resolved) {
    const fcl::DistanceResultd penetration =
        query(*shape_a.geometry, *shape_b.geometry, true, options.epa_tolerance);
    result.distance = penetration.min_distance;
    result.point_a = penetration.nearest_points[0];
    result.point_b = penetration.nearest_points[1];
    // libccd reports an EPA failure as distance -1 with both points left at zero.
    if (result.distance == -1.0 && result.point_a.isZero(0.0) && result.point_b.isZero(0.0)) {
      throw failure("FCL's penetration depth (EPA) did not converge");
    }
    if (-result.distance > largest_depth(*shape_a.geometry, *shape_b.geometry) * (1.0 + 1e-9)) {
      throw failure("FCL's EPA returned a penetration depth of " +
                    std::to_string(-result.distance) +
                    ", more than the shapes allow (they probably just touch)");
    }
  }
  if (!std::isfinite(result.distance) || !result.point_a.allFinite() ||
      !result.point_b.allFinite()) {
    throw failure("FCL returned a non-finite result");
  }
  result.separated = result.distance > 0.0;

  // Without the cores' normal: point_b - point_a = distance * normal, and below this length the
  // difference is rounding noise.
  if (result.normal.isZero(0.0)) {
    const Eigen::Vector3d gap = result.point_b - result.point_a;
    const double scale =
        std::max({1.0, result.point_a.cwiseAbs().maxCoeff(), result.point_b.cwiseAbs().maxCoeff()});
    if (gap.norm() > kNoiseLength * scale && result.distance != 0.0) {
      result.normal = gap / (result.distance > 0.0 ? gap.norm() : -gap.norm());
    }
  }
  if (result.normal.isZero(0.0)) result.has_gradient = false;
  if (result.has_gradient) {
    const Eigen::Vector3d& n = result.normal;
    result.gradient_b.head<3>() = n;
    result.gradient_b.tail<3>() = (result.point_b - world_from_b.translation()).cross(n);
    result.gradient_a.head<3>() = -n;
    result.gradient_a.tail<3>() = (result.point_a - world_from_a.translation()).cross(-n);
  }
  return result;
}

}  // namespace dcol::geometry
