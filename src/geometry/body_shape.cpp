// BodyShape (geometry/body_shape.hpp): the factories keep the sizes and the separating axes next
// to the FCL shape.
#include "dcol/geometry/body_shape.hpp"

#include <cmath>
#include <string>
#include <utility>

#include "dcol/core/error.hpp"

namespace dcol::geometry {

namespace {

void require_placement(const char* kind, int body, const Eigen::Isometry3d& pose) {
  const std::string where = std::string("BodyShape::") + kind;
  if (body < kWorldBody) {
    throw InputError(where + ": body index " + std::to_string(body) +
                     " is invalid (kWorldBody = -1 is the inertial frame)");
  }
  if (!pose.matrix().allFinite()) throw InputError(where + ": the placement is not finite");
  const Eigen::Matrix3d r = pose.linear();
  const double orthogonality =
      (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (orthogonality > 1e-9 || r.determinant() < 0.0) {
    throw InputError(where + ": the placement's rotation is not orthonormal and right-handed");
  }
}

// Adds u to `directions` unless it is parallel to one already there (edges count once per
// parallel class; their sign is irrelevant to the separating-axis test).
void add_direction(std::vector<Eigen::Vector3d>& directions, const Eigen::Vector3d& u) {
  const Eigen::Vector3d unit = u.normalized();
  for (const Eigen::Vector3d& d : directions) {
    if (d.cross(unit).norm() < 1e-9) return;
  }
  directions.push_back(unit);
}

}  // namespace

BodyShape BodyShape::sphere(int body, const Eigen::Isometry3d& body_from_shape, double radius) {
  require_placement("sphere", body, body_from_shape);
  BodyShape s(Kind::kSphere, body, body_from_shape, CollisionShape::sphere(radius));
  s.radius_ = radius;
  return s;
}

BodyShape BodyShape::box(int body, const Eigen::Isometry3d& body_from_shape,
                         const Eigen::Vector3d& half_extents) {
  require_placement("box", body, body_from_shape);
  BodyShape s(Kind::kBox, body, body_from_shape, CollisionShape::box(half_extents));
  s.half_extents_ = half_extents;
  for (int i = 0; i < 3; ++i) {
    s.face_normals_.push_back(Eigen::Vector3d::Unit(i));
    s.edge_directions_.push_back(Eigen::Vector3d::Unit(i));
  }
  return s;
}

BodyShape BodyShape::capsule(int body, const Eigen::Isometry3d& body_from_shape, double radius,
                             double length) {
  require_placement("capsule", body, body_from_shape);
  BodyShape s(Kind::kCapsule, body, body_from_shape, CollisionShape::capsule(radius, length));
  s.radius_ = radius;
  s.length_ = length;
  s.edge_directions_.push_back(Eigen::Vector3d::UnitZ());
  return s;
}

BodyShape BodyShape::cylinder(int body, const Eigen::Isometry3d& body_from_shape, double radius,
                              double length) {
  require_placement("cylinder", body, body_from_shape);
  BodyShape s(Kind::kCylinder, body, body_from_shape, CollisionShape::cylinder(radius, length));
  s.radius_ = radius;
  s.length_ = length;
  s.face_normals_.push_back(Eigen::Vector3d::UnitZ());
  s.edge_directions_.push_back(Eigen::Vector3d::UnitZ());
  return s;
}

BodyShape BodyShape::convex_mesh(int body, const Eigen::Isometry3d& body_from_shape,
                                 std::vector<Eigen::Vector3d> vertices,
                                 const std::vector<std::vector<int>>& faces) {
  require_placement("convex_mesh", body, body_from_shape);
  // The FCL factory validates the mesh (closed, convex, planar faces, counter-clockwise).
  CollisionShape shape = CollisionShape::convex_mesh(vertices, faces);
  BodyShape s(Kind::kConvexMesh, body, body_from_shape, std::move(shape));
  for (const std::vector<int>& face : faces) {
    const std::size_t count = face.size();
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    for (std::size_t k = 0; k < count; ++k) {
      const Eigen::Vector3d& p = vertices[face[k]];
      const Eigen::Vector3d& q = vertices[face[(k + 1) % count]];
      normal += p.cross(q);
      add_direction(s.edge_directions_, q - p);
    }
    // Only the axis matters to the separating-axis test, which tries both signs: parallel faces
    // count once.
    add_direction(s.face_normals_, normal);
  }
  s.vertices_ = std::move(vertices);
  return s;
}

Eigen::Vector3d BodyShape::support(const Eigen::Vector3d& u) const {
  const double norm = u.norm();
  switch (kind_) {
    case Kind::kSphere:
      return norm > 0.0 ? Eigen::Vector3d(radius_ / norm * u) : Eigen::Vector3d::Zero();
    case Kind::kBox:
      return Eigen::Vector3d(u.x() < 0.0 ? -half_extents_.x() : half_extents_.x(),
                             u.y() < 0.0 ? -half_extents_.y() : half_extents_.y(),
                             u.z() < 0.0 ? -half_extents_.z() : half_extents_.z());
    case Kind::kCapsule: {
      Eigen::Vector3d p(0.0, 0.0, u.z() < 0.0 ? -0.5 * length_ : 0.5 * length_);
      if (norm > 0.0) p += radius_ / norm * u;
      return p;
    }
    case Kind::kCylinder: {
      Eigen::Vector3d p(0.0, 0.0, u.z() < 0.0 ? -0.5 * length_ : 0.5 * length_);
      const double radial = std::hypot(u.x(), u.y());
      // Along the axis the whole cap supports; its centre is as good as any of its points.
      if (radial > 0.0) {
        p.x() = radius_ * u.x() / radial;
        p.y() = radius_ * u.y() / radial;
      }
      return p;
    }
    case Kind::kConvexMesh: {
      std::size_t best = 0;
      for (std::size_t v = 1; v < vertices_.size(); ++v) {
        if (vertices_[v].dot(u) > vertices_[best].dot(u)) best = v;
      }
      return vertices_[best];
    }
  }
  return Eigen::Vector3d::Zero();
}

}  // namespace dcol::geometry
