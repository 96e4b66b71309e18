// Box: the set {x : lower_i < x_i < upper_i, i = 1..3} in its own frame B, placed in the world
// (or any parent frame) by the rigid pose world_from_box. Bounds may be infinite, so one type
// covers finite oriented boxes, slabs, half-spaces and quadrants.
//
// The shuttle's bay wall W = {x : 2.3 < x1 < 2.5, x3 < 0.3} in frame S is
//   Box({2.3, -kInfinity, -kInfinity}, {2.5, kInfinity, 0.3})
// with the identity pose, points given in S. The set is open; distances to it and to its closure
// are the same. Units are those of the caller (metres in dcol's models).
#pragma once

#include <cmath>
#include <limits>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "dcol/core/error.hpp"

namespace dcol::geometry {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

class Box {
 public:
  // Throws InputError unless lower_i < upper_i in every axis, no bound is NaN, at least one bound
  // is finite (the whole space has no boundary), and the pose is finite with an orthonormal,
  // right-handed rotation.
  Box(const Eigen::Vector3d& lower, const Eigen::Vector3d& upper,
      const Eigen::Isometry3d& world_from_box = Eigen::Isometry3d::Identity())
      : lower_(lower),
        upper_(upper),
        rotation_(world_from_box.linear()),
        translation_(world_from_box.translation()) {
    for (int i = 0; i < 3; ++i) {
      if (std::isnan(lower[i]) || std::isnan(upper[i]) || !(lower[i] < upper[i])) {
        throw InputError("Box: axis " + std::to_string(i) + " needs lower < upper, got [" +
                         std::to_string(lower[i]) + ", " + std::to_string(upper[i]) + "]");
      }
    }
    if (!lower.array().isFinite().any() && !upper.array().isFinite().any()) {
      throw InputError("Box: every bound is infinite; the whole space has no boundary");
    }
    if (!world_from_box.matrix().allFinite()) throw InputError("Box: the pose is not finite");
    const double orthogonality =
        (rotation_.transpose() * rotation_ - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    if (orthogonality > 1e-9 || rotation_.determinant() < 0.0) {
      throw InputError("Box: the pose's rotation is not orthonormal and right-handed");
    }
    axis_aligned_ = rotation_ == Eigen::Matrix3d::Identity();
  }

  // The finite box of the given half extents, centred on its frame's origin.
  static Box centered(const Eigen::Vector3d& half_extents,
                      const Eigen::Isometry3d& world_from_box = Eigen::Isometry3d::Identity()) {
    return Box(-half_extents, half_extents, world_from_box);
  }

  const Eigen::Vector3d& lower() const { return lower_; }
  const Eigen::Vector3d& upper() const { return upper_; }
  // Columns are the box axes in the world frame.
  const Eigen::Matrix3d& rotation() const { return rotation_; }
  const Eigen::Vector3d& translation() const { return translation_; }
  // The rotation is exactly the identity (frames differ by a translation at most).
  bool axis_aligned() const { return axis_aligned_; }
  Eigen::Isometry3d pose() const {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = rotation_;
    pose.translation() = translation_;
    return pose;
  }

 private:
  Eigen::Vector3d lower_;
  Eigen::Vector3d upper_;
  Eigen::Matrix3d rotation_;
  Eigen::Vector3d translation_;
  bool axis_aligned_ = false;
};

}  // namespace dcol::geometry
