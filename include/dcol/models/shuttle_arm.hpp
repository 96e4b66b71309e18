// The shuttle-arm-satellite model of specs/shuttle_arm.md: a three-joint arm on a freely floating
// shuttle, carrying a satellite, without gravity and with zero momentum.
//
// Frame S is the shuttle body frame: origin at its centre of gravity, e1 lateral (toward the bay
// wall), e2 toward the nose, e3 up out of the bay. The inertial frame has its origin at the
// system's centre of mass, which never moves. Units: kg, m, s, rad, N m.
//
// State x = (phi, q, phi_dot, q_dot) in R^12: phi the shuttle attitude as x-y-z Tait-Bryan angles
// (R_IS = Rx(phi1) Ry(phi2) Rz(phi3)), q the joint angles (shoulder yaw about -e3, shoulder pitch
// about +e1, elbow about -e1 in the zero configuration). Control u in R^3: the joint torques, each
// acting on the outer body and reacting on the inner one. The dynamics are
//   M(phi, q) [phi_ddot; q_ddot] = b(phi, q, phi_dot, q_dot) + [0; u]
// from the general free-floating reduction (multibody/algorithm/free_floating.hpp) of the tree
// built from ShuttleArmParameters.
//
// A ShuttleArm is immutable and cheap to copy (it shares its multibody model). Evaluation uses one
// multibody::Data per thread and scalar type (multibody::thread_data), so concurrent calls from
// different threads are safe and evaluation allocates nothing after a thread's first call.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "dcol/core/error.hpp"
#include "dcol/core/types.hpp"
#include "dcol/multibody/algorithm/free_floating.hpp"
#include "dcol/multibody/algorithm/kinematics.hpp"
#include "dcol/multibody/algorithm/momentum.hpp"
#include "dcol/multibody/data.hpp"
#include "dcol/multibody/model.hpp"

namespace dcol::models {

// The spec's bounds and boundary values, for problem definitions.
namespace shuttle_arm {
inline constexpr int kNumStates = 12;
inline constexpr int kNumControls = 3;
inline constexpr double kTorqueBound = 725.0;  // |u_i| <= kTorqueBound, N m
inline constexpr std::array<double, 3> kJointLower{-1.6, -0.1, 0.3};
inline constexpr std::array<double, 3> kJointUpper{1.6, 1.6, 2.8};
inline constexpr std::array<double, 3> kInitialJoints{0.9, 0.4683, 1.9};  // q(0)
inline constexpr std::array<double, 3> kFinalJoints{0.0, 0.994, 1.153};   // q(t_f)
inline constexpr double kMinEnergyFinalTime = 100.0;                      // s
// Table 1's family of initial elbow angles q3(0).
inline constexpr std::array<double, 11> kTable1InitialQ3{2.205, 2.204, 2.202, 2.150, 2.100, 2.050,
                                                         2.000, 1.950, 1.930, 1.925, 1.900};
}  // namespace shuttle_arm

// Every number of the spec; the defaults are the spec's values and equal
// data/models/shuttle_arm.yaml, which gives each number's source.
struct ShuttleArmParameters {
  struct Link {
    double mass = 0.0;
    double length = 0.0;
    double radius = 0.0;
    Eigen::Vector3d direction = Eigen::Vector3d::Zero();  // in the zero configuration, frame S
    bool operator==(const Link& o) const {
      return mass == o.mass && length == o.length && radius == o.radius && direction == o.direction;
    }
  };
  struct Wall {  // W = {x : x1_min < x1 < x1_max, x3 < x3_max} in S; Delta >= safety_margin
    double x1_min = 2.3;
    double x1_max = 2.5;
    double x3_max = 0.3;
    double safety_margin = 0.0;
    bool operator==(const Wall& o) const {
      return x1_min == o.x1_min && x1_max == o.x1_max && x3_max == o.x3_max &&
             safety_margin == o.safety_margin;
    }
  };

  // Bodies: the shuttle a solid cuboid (edge lengths along e1, e2, e3), the links solid
  // cylinders, the satellite a solid sphere whose centre lies satellite_offset beyond link 3's end.
  double shuttle_mass = 104325.0;
  Eigen::Vector3d shuttle_size{8.0, 37.19, 6.5};
  std::array<Link, 3> links{Link{18.9, 0.6, 0.2, Eigen::Vector3d(0.0, 0.0, 1.0)},
                            Link{200.0, 7.12, 0.2, Eigen::Vector3d(0.0, 1.0, 0.0)},
                            Link{200.0, 7.12, 0.2, Eigen::Vector3d(0.0, 1.0, 0.0)}};
  double satellite_mass = 2500.0;
  double satellite_radius = 2.0;
  double satellite_offset = 2.0;

  // Kinematic chain: joint 1 at the mount point, each further joint at the end of the link
  // before it; axes in the zero configuration, frame S.
  Eigen::Vector3d mount_point{0.71, 4.23, 0.30};
  double mount_distance = 4.30;  // the paper's "about 4.3 m", a check on mount_point
  std::array<Eigen::Vector3d, 3> joint_axes{Eigen::Vector3d(0.0, 0.0, -1.0),
                                            Eigen::Vector3d(1.0, 0.0, 0.0),
                                            Eigen::Vector3d(-1.0, 0.0, 0.0)};

  // Bounds.
  double torque_bound = shuttle_arm::kTorqueBound;
  Eigen::Vector3d joint_lower{shuttle_arm::kJointLower[0], shuttle_arm::kJointLower[1],
                              shuttle_arm::kJointLower[2]};
  Eigen::Vector3d joint_upper{shuttle_arm::kJointUpper[0], shuttle_arm::kJointUpper[1],
                              shuttle_arm::kJointUpper[2]};
  Wall wall;

  // Boundary values (rates are zero at both ends).
  Eigen::Vector3d q_initial{shuttle_arm::kInitialJoints[0], shuttle_arm::kInitialJoints[1],
                            shuttle_arm::kInitialJoints[2]};
  Eigen::Vector3d q_final{shuttle_arm::kFinalJoints[0], shuttle_arm::kFinalJoints[1],
                          shuttle_arm::kFinalJoints[2]};
  Eigen::Vector3d phi_initial = Eigen::Vector3d::Zero();
  Eigen::Vector3d phi_final = Eigen::Vector3d::Zero();
  Eigen::Matrix<double, 6, 1> rates_initial = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 1> rates_final = Eigen::Matrix<double, 6, 1>::Zero();

  // The problems and the published results.
  double min_energy_final_time = shuttle_arm::kMinEnergyFinalTime;
  std::vector<double> table1_q3_initial{shuttle_arm::kTable1InitialQ3.begin(),
                                        shuttle_arm::kTable1InitialQ3.end()};
  int table1_grid_points = 24;
  double table1_cpu_time = 826.0;                           // s, all 11 problems, 150 MHz R4400
  std::array<double, 2> table1_wall_distance{0.007, 0.03};  // first three rows' Delta at t = 0
  double min_time_paper = 83.77;                            // s
  int min_time_grid_points = 54;
  std::array<double, 2> min_time_wall_active{36.0, 59.0};  // s
  double min_time_reconstruction = 83.8;                   // s, this model, independent solver
  double small_torque_bound = 200.0;  // N m: min time > 100 s, min energy at 100 s infeasible

  bool operator==(const ShuttleArmParameters& o) const;
  bool operator!=(const ShuttleArmParameters& o) const { return !(*this == o); }
};

// Reads a parameter file in the format of data/models/shuttle_arm.yaml. Every field is required;
// an unknown or missing field or a malformed value throws InputError naming the file, line and
// field.
ShuttleArmParameters load_shuttle_arm_parameters(const std::string& path);

class ShuttleArm {
 public:
  static constexpr int kNumStates = shuttle_arm::kNumStates;
  static constexpr int kNumControls = shuttle_arm::kNumControls;
  // The dynamics depend on 14 of the point function's 16 inputs (not on phi1, nor on time):
  // automatic differentiation compiles that capacity only (ad/function.hpp).
  static constexpr int kAdCapacity = 14;

  // Builds the multibody tree; throws InputError for non-physical parameters.
  explicit ShuttleArm(const ShuttleArmParameters& parameters = ShuttleArmParameters());

  const ShuttleArmParameters& parameters() const { return parameters_; }
  const multibody::Model& model() const { return *model_; }
  // The body that carries the satellite (link 3) and the satellite centre in its frame.
  int satellite_body() const { return satellite_body_; }
  const Eigen::Vector3d& satellite_point() const { return satellite_point_; }

  // The dynamics dx/dt = f(x, u) in the optimal-control layer's signature; p and t are unused.
  template <class T>
  void operator()(const VecIn<T>& x, const VecIn<T>& u, const VecIn<T>& p, const T& t,
                  VecOut<T>& dx) const {
    (void)p;
    (void)t;
    multibody::detail::check_size("x", kNumStates, x.size());
    multibody::detail::check_size("u", kNumControls, u.size());
    multibody::detail::check_size("dx", kNumStates, dx.size());
    multibody::Data<T>& data = multibody::thread_data<T>(*model_);
    const VectorX<T>& acc = multibody::free_floating_forward_dynamics(
        *model_, data, x.segment(0, 3), x.segment(3, 3), x.segment(6, 3), x.segment(9, 3), u);
    for (int i = 0; i < 6; ++i) dx[i] = x[6 + i];
    for (int i = 0; i < 6; ++i) dx[6 + i] = acc[i];
  }

  // p_cs(q): the satellite centre in frame S from the joint angles q (3 entries).
  template <class Derived>
  Eigen::Matrix<typename Derived::Scalar, 3, 1> satellite_centre(
      const Eigen::MatrixBase<Derived>& q) const {
    using T = typename Derived::Scalar;
    multibody::detail::check_size("q", 3, q.size());
    const Eigen::Matrix<T, 3, 1> angles = q;
    return multibody::point_position_in_base<T>(*model_, angles, satellite_body_, satellite_point_);
  }

  // Helpers for checks, all from the state x (12 entries).

  // M(phi, q), 6 x 6.
  template <class Derived>
  Eigen::Matrix<typename Derived::Scalar, 6, 6> mass_matrix(
      const Eigen::MatrixBase<Derived>& x) const {
    auto& data = terms(x);
    return data.reduced_mass_matrix;
  }
  // b(phi, q, phi_dot, q_dot).
  template <class Derived>
  Eigen::Matrix<typename Derived::Scalar, 6, 1> bias(const Eigen::MatrixBase<Derived>& x) const {
    auto& data = terms(x);
    return data.reduced_bias;
  }
  // The state of the whole 9-degree-of-freedom floating system (multibody/model.hpp's
  // coordinates: shuttle position, attitude, joints; then velocities) that x stands for.
  template <class Derived>
  Eigen::Matrix<typename Derived::Scalar, 18, 1> full_state(
      const Eigen::MatrixBase<Derived>& x) const {
    auto& data = full(x);
    Eigen::Matrix<typename Derived::Scalar, 18, 1> out;
    out << data.full_q, data.full_v;
    return out;
  }
  // Total linear momentum, inertial frame.
  template <class Derived>
  Eigen::Matrix<typename Derived::Scalar, 3, 1> linear_momentum(
      const Eigen::MatrixBase<Derived>& x) const {
    auto& data = full(x);
    return multibody::momentum(*model_, data, data.full_q, data.full_v).linear;
  }
  // Total angular momentum about the system's centre of mass, inertial frame.
  template <class Derived>
  Eigen::Matrix<typename Derived::Scalar, 3, 1> angular_momentum(
      const Eigen::MatrixBase<Derived>& x) const {
    auto& data = full(x);
    return multibody::angular_momentum_about_com(*model_, data, data.full_q, data.full_v);
  }
  template <class Derived>
  typename Derived::Scalar kinetic_energy(const Eigen::MatrixBase<Derived>& x) const {
    auto& data = full(x);
    return multibody::kinetic_energy(*model_, data, data.full_q, data.full_v);
  }

 private:
  template <class Derived>
  multibody::Data<typename Derived::Scalar>& terms(const Eigen::MatrixBase<Derived>& x) const {
    using T = typename Derived::Scalar;
    multibody::detail::check_size("x", kNumStates, x.size());
    const Eigen::Matrix<T, 12, 1> s = x;
    auto& data = multibody::thread_data<T>(*model_);
    multibody::free_floating_dynamics_terms(*model_, data, s.template segment<3>(0),
                                            s.template segment<3>(3), s.template segment<3>(6),
                                            s.template segment<3>(9));
    return data;
  }
  template <class Derived>
  multibody::Data<typename Derived::Scalar>& full(const Eigen::MatrixBase<Derived>& x) const {
    using T = typename Derived::Scalar;
    multibody::detail::check_size("x", kNumStates, x.size());
    const Eigen::Matrix<T, 12, 1> s = x;
    auto& data = multibody::thread_data<T>(*model_);
    multibody::free_floating_state(*model_, data, s.template segment<3>(0),
                                   s.template segment<3>(3), s.template segment<3>(6),
                                   s.template segment<3>(9));
    return data;
  }

  ShuttleArmParameters parameters_;
  std::shared_ptr<const multibody::Model> model_;
  int satellite_body_ = 3;
  Eigen::Vector3d satellite_point_ = Eigen::Vector3d::Zero();
};

}  // namespace dcol::models
