// BodyShape: a convex collision shape fixed to a body of a multibody model (multibody/model.hpp),
// or to the inertial frame, with the sizes the analytic distances need.
//
// A BodyShape keeps its kind and sizes next to the FCL shape built from them (fcl_distance.hpp's
// CollisionShape, which hides its sizes), so that sphere and capsule pairs can take the exact
// analytic routes (point_box_distance.hpp, capsule_box_distance.hpp, sphere_distance.hpp) and
// polytope pairs the separating-axis test, and only the rest goes to FCL.
//
// Frames. The shape frame is CollisionShape's: spheres and boxes centred on its origin, capsules
// and cylinders centred with their axis along z (`length` the capsule's segment, the cylinder's
// height), meshes in their own vertex coordinates. body_from_shape places the shape frame in the
// frame of body `body` (a body index of the model), or in the inertial frame when body is
// kWorldBody. The placement's rotation must be orthonormal and right-handed.
//
// Immutable; copies share the FCL geometry.
#pragma once

#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "dcol/geometry/fcl_distance.hpp"

namespace dcol::geometry {

// The body index of the inertial frame.
inline constexpr int kWorldBody = -1;

class BodyShape {
 public:
  using Kind = CollisionShape::Kind;

  // Throw InputError on non-positive or non-finite sizes, a body index below kWorldBody, a
  // non-finite or non-rigid placement, and (meshes) what CollisionShape::convex_mesh rejects.
  static BodyShape sphere(int body, const Eigen::Isometry3d& body_from_shape, double radius);
  static BodyShape box(int body, const Eigen::Isometry3d& body_from_shape,
                       const Eigen::Vector3d& half_extents);
  static BodyShape capsule(int body, const Eigen::Isometry3d& body_from_shape, double radius,
                           double length);
  static BodyShape cylinder(int body, const Eigen::Isometry3d& body_from_shape, double radius,
                            double length);
  static BodyShape convex_mesh(int body, const Eigen::Isometry3d& body_from_shape,
                               std::vector<Eigen::Vector3d> vertices,
                               const std::vector<std::vector<int>>& faces);

  Kind kind() const { return kind_; }
  int body() const { return body_; }
  const Eigen::Isometry3d& body_from_shape() const { return body_from_shape_; }
  const CollisionShape& collision_shape() const { return shape_; }

  // Sphere, capsule and cylinder radius; capsule segment and cylinder height; box half extents.
  // Zero for the kinds that have no such size.
  double radius() const { return radius_; }
  double length() const { return length_; }
  const Eigen::Vector3d& half_extents() const { return half_extents_; }

  // A point or a segment swept by a ball of radius(): spheres and capsules.
  bool ball_swept() const { return kind_ == Kind::kSphere || kind_ == Kind::kCapsule; }
  // Boxes and convex meshes.
  bool polytope() const { return kind_ == Kind::kBox || kind_ == Kind::kConvexMesh; }

  // In the shape frame, one per parallel class: the unit normals of the flat faces (a box's 3
  // axes, a mesh's faces, the cylinder's caps: z) and the unit directions of the straight edges
  // (a box's 3 axes, a mesh's edges, the capsule's segment and the cylinder's axis: z). They are
  // the candidate axes of the separating-axis test.
  const std::vector<Eigen::Vector3d>& face_normals() const { return face_normals_; }
  const std::vector<Eigen::Vector3d>& edge_directions() const { return edge_directions_; }

  // A point of the shape farthest along direction u (shape frame, not necessarily unit).
  Eigen::Vector3d support(const Eigen::Vector3d& u) const;

 private:
  BodyShape(Kind kind, int body, const Eigen::Isometry3d& body_from_shape, CollisionShape shape)
      : kind_(kind), body_(body), body_from_shape_(body_from_shape), shape_(std::move(shape)) {}

  Kind kind_;
  int body_;
  Eigen::Isometry3d body_from_shape_;
  CollisionShape shape_;
  double radius_ = 0.0;
  double length_ = 0.0;
  Eigen::Vector3d half_extents_ = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> vertices_;  // meshes
  std::vector<Eigen::Vector3d> face_normals_;
  std::vector<Eigen::Vector3d> edge_directions_;
};

}  // namespace dcol::geometry
