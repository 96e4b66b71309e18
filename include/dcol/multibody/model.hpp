// A kinematic tree of rigid bodies on a floating base (a space robot: no gravity).
//
// Body 0 is the floating base; every other body hangs from its parent by one revolute joint, so
// body i (i >= 1) carries joint i - 1. Bodies rigidly fixed to another body (add_fixed_body) are
// merged into it and leave a Frame behind. Bodies are numbered in the order they are added and a
// parent is always added before its children.
//
// Generalized coordinates of the whole system (size nq() = 6 + num_joints()):
//   q = (r, phi, theta): r the base origin in the inertial frame, phi the base attitude as x-y-z
//   Tait-Bryan angles (spatial/tait_bryan.hpp), theta the joint angles.
// Generalized velocities (size nv() = nq()):
//   v = (v_B, omega_B, theta_dot): the base origin's velocity and the base angular velocity, both
//   in base coordinates, then the joint rates. So r_dot = R_IB v_B and omega_B = E(phi) phi_dot.
//
// Joint i rotates body i relative to its parent: X_parent,i(theta) = placement * Rot(axis, theta),
// with `axis` a unit vector in body i's frame. Units SI, angles in radians.
//
// A Model is immutable once built and may be shared between threads; scratch space for the
// algorithms lives in Data (data.hpp).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "dcol/core/error.hpp"
#include "dcol/multibody/spatial/inertia.hpp"
#include "dcol/multibody/spatial/se3.hpp"

namespace dcol::multibody {

struct Body {
  std::string name;
  int parent = -1;
  SE3d placement;                                  // body frame at theta = 0, in the parent's frame
  Eigen::Vector3d axis = Eigen::Vector3d::Zero();  // joint axis, unit, in this body's frame
  int axis_index = -1;                             // k when axis = +-e_k, else -1
  double axis_sign = 1.0;                          // the sign of that +-e_k
  bool placement_rotation_is_identity = true;
  Inertiad inertia;           // in this body's frame, fixed bodies merged
  double subtree_mass = 0.0;  // this body and all its descendants
};

// A named frame rigidly attached to a body: `placement` is X_body,frame.
struct Frame {
  std::string name;
  int body = 0;
  SE3d placement;
};

class Model {
 public:
  Model(std::string base_name, const Inertiad& base_inertia) {
    if (!(base_inertia.mass > 0.0)) {
      throw InputError("multibody model: the floating base '" + base_name +
                       "' needs a positive mass");
    }
    Body base;
    base.name = std::move(base_name);
    base.inertia = base_inertia;
    base.subtree_mass = base_inertia.mass;
    add_frame_unchecked(base.name, 0, SE3d::Identity());
    bodies_.push_back(std::move(base));
  }

  // Adds a body moved by a revolute joint about `axis` (in the new body's frame, normalized here)
  // and returns its index.
  int add_revolute_body(std::string name, int parent, const SE3d& placement,
                        const Eigen::Vector3d& axis, const Inertiad& inertia) {
    check_parent(name, parent);
    check_new_name(name);
    if (!(axis.norm() > 1e-12)) {
      throw InputError("multibody model: body '" + name + "' has a zero joint axis");
    }
    if (inertia.mass < 0.0) {
      throw InputError("multibody model: body '" + name + "' has a negative mass");
    }
    Body b;
    b.name = std::move(name);
    b.parent = parent;
    b.placement = placement;
    b.axis = axis.normalized();
    for (int k = 0; k < 3; ++k) {
      const int i = (k + 1) % 3, j = (k + 2) % 3;
      if (b.axis[i] == 0.0 && b.axis[j] == 0.0) {
        b.axis_index = k;
        b.axis_sign = b.axis[k] > 0.0 ? 1.0 : -1.0;
        b.axis = Eigen::Vector3d::Unit(k) * b.axis_sign;
      }
    }
    b.placement_rotation_is_identity = placement.rotation == Eigen::Matrix3d::Identity();
    b.inertia = inertia;
    const int index = static_cast<int>(bodies_.size());
    add_frame_unchecked(b.name, index, SE3d::Identity());
    bodies_.push_back(std::move(b));
    add_subtree_mass(index, inertia.mass);
    return index;
  }

  // Rigidly attaches a body to `parent` at `placement` (X_parent,new): its inertia is merged into
  // the parent's and a frame of that name is returned.
  int add_fixed_body(std::string name, int parent, const SE3d& placement, const Inertiad& inertia) {
    check_parent(name, parent);
    check_new_name(name);
    if (inertia.mass < 0.0) {
      throw InputError("multibody model: body '" + name + "' has a negative mass");
    }
    Body& p = bodies_[parent];
    if (inertia.mass > 0.0) p.inertia += inertia.transformed(placement);
    add_subtree_mass(parent, inertia.mass);
    return add_frame_unchecked(std::move(name), parent, placement);
  }

  int add_frame(std::string name, int body, const SE3d& placement) {
    check_parent(name, body);
    check_new_name(name);
    return add_frame_unchecked(std::move(name), body, placement);
  }

  int num_bodies() const { return static_cast<int>(bodies_.size()); }
  int num_joints() const { return num_bodies() - 1; }
  int nq() const { return 6 + num_joints(); }
  int nv() const { return 6 + num_joints(); }
  double total_mass() const { return bodies_[0].subtree_mass; }

  const Body& body(int i) const { return bodies_.at(i); }
  const std::vector<Body>& bodies() const { return bodies_; }
  const Frame& frame(int i) const { return frames_.at(i); }
  int num_frames() const { return static_cast<int>(frames_.size()); }

  int frame_id(const std::string& name) const {
    for (int i = 0; i < num_frames(); ++i) {
      if (frames_[i].name == name) return i;
    }
    throw InputError("multibody model: no frame or body named '" + name + "'");
  }
  int body_id(const std::string& name) const {
    for (int i = 0; i < num_bodies(); ++i) {
      if (bodies_[i].name == name) return i;
    }
    throw InputError("multibody model: no body named '" + name + "'");
  }

 private:
  void check_parent(const std::string& name, int parent) const {
    if (parent < 0 || parent >= num_bodies()) {
      throw InputError("multibody model: '" + name + "' names parent body " +
                       std::to_string(parent) + ", but there are " + std::to_string(num_bodies()) +
                       " bodies");
    }
  }
  void check_new_name(const std::string& name) const {
    for (const Frame& f : frames_) {
      if (f.name == name) throw InputError("multibody model: the name '" + name + "' is taken");
    }
  }
  int add_frame_unchecked(std::string name, int body, const SE3d& placement) {
    frames_.push_back(Frame{std::move(name), body, placement});
    return num_frames() - 1;
  }
  void add_subtree_mass(int body, double mass) {
    for (int i = body; i >= 0; i = bodies_[i].parent) bodies_[i].subtree_mass += mass;
  }

  std::vector<Body> bodies_;
  std::vector<Frame> frames_;
};

}  // namespace dcol::multibody
