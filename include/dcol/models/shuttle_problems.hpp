// The shuttle-arm-satellite optimal control problems of specs/shuttle_arm.md.
//
// State (phi1..3, q1..3, phi1..3_dot, q1..3_dot), controls the joint torques u1..3, |u_i| <=
// torque_bound; joint angles within their limits; phi, q fixed at both ends (q(0) with the given
// q3(0)), all rates zero at both ends; the bay-wall constraint Delta(W, p_cs(q)) >= safety margin
// as the path constraint "wall". Minimum energy: J = int u^T u dt with t_f fixed; minimum time:
// J = t_f, t_f free in [t_f_min, t_f_max]. Scales: torques by their bound, energy by
// torque_bound^2 t_f, time by the guess.
#pragma once

#include <string>

#include "dcol/geometry/point_box_distance.hpp"
#include "dcol/models/shuttle_arm.hpp"
#include "dcol/ocp/problem.hpp"

namespace dcol::models {

// Delta(W, p_cs(q)) - margin, a path function of the shuttle's state.
struct ShuttleWallDistance {
  static constexpr int kAdCapacity = 3;  // depends on q only
  ShuttleArm arm;
  geometry::Box wall;
  double radius;
  double margin;
  explicit ShuttleWallDistance(const ShuttleArm& a)
      : arm(a),
        wall(
            Eigen::Vector3d(a.parameters().wall.x1_min, -geometry::kInfinity, -geometry::kInfinity),
            Eigen::Vector3d(a.parameters().wall.x1_max, geometry::kInfinity,
                            a.parameters().wall.x3_max)),
        radius(a.parameters().satellite_radius),
        margin(a.parameters().wall.safety_margin) {}
  template <class T>
  void operator()(const VecIn<T>& x, const VecIn<T>&, const VecIn<T>&, const T&,
                  VecOut<T>& out) const {
    const Eigen::Matrix<T, 3, 1> q(x[3], x[4], x[5]);
    out[0] = geometry::sphere_box_signed_distance(wall, arm.satellite_centre(q), radius) - margin;
  }
};

struct ShuttleProblemOptions {
  double q3_initial = 1.9;
  double final_time = 100.0;      // minimum energy: fixed; minimum time: the guess
  double final_time_min = 10.0;   // minimum time only
  double final_time_max = 300.0;  // minimum time only
  bool wall = true;
};

ocp::Problem shuttle_min_energy(const ShuttleArm& arm, const ShuttleProblemOptions& options);
ocp::Problem shuttle_min_time(const ShuttleArm& arm, const ShuttleProblemOptions& options);

// The C++ source of the compiled sweeps of the default model's dynamics tape, as the problems
// above differentiate it (dcol/ad/compiled_tape.hpp); shipped as src/models/shuttle_arm_tape.cpp.
std::string shuttle_arm_tape_source();

}  // namespace dcol::models
