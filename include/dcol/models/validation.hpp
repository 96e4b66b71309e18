// The classic validation problems, each with a known optimum, as ready-made ocp::Problems.
//
//  - double_integrator_min_time: x'' = u, |u| <= 1, (0,0) -> (1,0) at rest, min tf. tf* = 2,
//    u = +1 then -1, costates lambda_x = -1, lambda_v = t - 1 (Mayer form, H = -1).
//  - double_integrator_min_energy: x'' = u, (0,0) -> (1,0) in tf = 1, min 1/2 int u^2. J* = 6,
//    u = 6 - 12 t, x = 3t^2 - 2t^3, lambda_x = -12, lambda_v = 12 t - 6, H = -18.
//  - bryson_denham: x'' = u, x(0)=0, v(0)=1, x(1)=0, v(1)=-1, x <= l, min 1/2 int u^2.
//    For l <= 1/6: J* = 4 / (9 l), the constraint active on [3l, 1 - 3l].
//  - brachistochrone: x' = v cos(theta), y' = v sin(theta), v' = g sin(theta) (y downward), from
//    rest at the origin to x(tf) = xf with y(tf) free, min tf. The cycloid with phi_f = pi:
//    r = xf / pi, tf* = pi sqrt(r / g), theta = pi/2 - t sqrt(g / r) / 2.
//  - two_phase_min_time: the minimum-time double integrator in two phases with u in [0, 1] in
//    the first and [-1, 0] in the second, the switching time free. t1* = 1, tf* = 2.
//  - hypersensitive: x' = -x^3 + u, x(0) = 1, x(tf) = 1.5, min 1/2 int (x^2 + u^2); boundary
//    layers at both ends.
#pragma once

#include <cmath>

#include "dcol/ocp/problem.hpp"

namespace dcol::models {

constexpr double kPi = 3.14159265358979323846;

struct DoubleIntegratorDynamics {
  template <class T>
  void operator()(const VecIn<T>& x, const VecIn<T>& u, const VecIn<T>&, const T&,
                  VecOut<T>& dx) const {
    dx[0] = x[1];
    dx[1] = u[0];
  }
};

struct FinalTime {
  template <class T>
  T operator()(const T&, const VecIn<T>&, const T& tf, const VecIn<T>&, const VecIn<T>&) const {
    return tf;
  }
};

struct HalfControlSquared {
  template <class T>
  T operator()(const VecIn<T>&, const VecIn<T>& u, const VecIn<T>&, const T&) const {
    return 0.5 * u[0] * u[0];
  }
};

inline ocp::Problem double_integrator_min_time() {
  ocp::Problem problem;
  auto& phase = problem.add_phase("motion", {"x", "v"}, {"u"});
  phase.set_dynamics(DoubleIntegratorDynamics{})
      .set_mayer(FinalTime{})
      .set_control_bounds(VectorXd::Constant(1, -1.0), VectorXd::Constant(1, 1.0))
      .fix_initial_state(Eigen::Vector2d(0.0, 0.0))
      .fix_final_state(Eigen::Vector2d(1.0, 0.0))
      .set_initial_time(0.0)
      .set_final_time_bounds(0.1, 10.0, 1.5);
  return problem;
}

inline ocp::Problem double_integrator_min_energy() {
  ocp::Problem problem;
  auto& phase = problem.add_phase("motion", {"x", "v"}, {"u"});
  phase.set_dynamics(DoubleIntegratorDynamics{})
      .set_lagrange(HalfControlSquared{})
      .fix_initial_state(Eigen::Vector2d(0.0, 0.0))
      .fix_final_state(Eigen::Vector2d(1.0, 0.0))
      .set_initial_time(0.0)
      .set_final_time(1.0);
  return problem;
}

inline ocp::Problem bryson_denham(double l = 1.0 / 9.0) {
  ocp::Problem problem;
  auto& phase = problem.add_phase("motion", {"x", "v"}, {"u"});
  phase.set_dynamics(DoubleIntegratorDynamics{})
      .set_lagrange(HalfControlSquared{})
      .set_state_bounds(Eigen::Vector2d(-ocp::kInf, -ocp::kInf), Eigen::Vector2d(l, ocp::kInf))
      .fix_initial_state(Eigen::Vector2d(0.0, 1.0))
      .fix_final_state(Eigen::Vector2d(0.0, -1.0))
      .set_initial_time(0.0)
      .set_final_time(1.0);
  return problem;
}

struct BrachistochroneDynamics {
  double g = 1.0;
  template <class T>
  void operator()(const VecIn<T>& x, const VecIn<T>& u, const VecIn<T>&, const T&,
                  VecOut<T>& dx) const {
    using std::cos;
    using std::sin;
    dx[0] = x[2] * cos(u[0]);
    dx[1] = x[2] * sin(u[0]);
    dx[2] = g * sin(u[0]);
  }
};

struct BrachistochroneOptimum {
  double xf = 1.0;
  double g = 1.0;
  double radius() const { return xf / kPi; }
  double final_time() const { return kPi * std::sqrt(radius() / g); }
};

inline ocp::Problem brachistochrone(double xf = 1.0, double g = 1.0) {
  ocp::Problem problem;
  auto& phase = problem.add_phase("slide", {"x", "y", "v"}, {"theta"});
  const double inf = ocp::kInf;
  const BrachistochroneOptimum opt{xf, g};
  phase.set_dynamics(BrachistochroneDynamics{g})
      .set_mayer(FinalTime{})
      .set_state_bounds(Eigen::Vector3d(-inf, -inf, 0.0), Eigen::Vector3d(inf, inf, inf))
      .set_control_bounds(VectorXd::Constant(1, -0.5 * kPi), VectorXd::Constant(1, kPi))
      .fix_initial_state(Eigen::Vector3d(0.0, 0.0, 0.0))
      .set_final_state_bounds(Eigen::Vector3d(xf, -inf, -inf), Eigen::Vector3d(xf, inf, inf))
      .set_initial_time(0.0)
      .set_final_time_bounds(0.01, 10.0 * opt.final_time(), 1.2 * opt.final_time());
  ocp::Guess guess;
  guess.time = Eigen::Vector2d(0.0, 1.2 * opt.final_time());
  guess.states.resize(3, 2);
  guess.states << 0.0, xf, 0.0, 0.5 * xf, 0.0, std::sqrt(g * xf);
  guess.controls = Eigen::RowVector2d(0.5, 0.5);
  phase.set_guess(guess);
  return problem;
}

inline ocp::Problem two_phase_min_time() {
  ocp::Problem problem;
  auto& accelerate = problem.add_phase("accelerate", {"x", "v"}, {"u"});
  accelerate.set_dynamics(DoubleIntegratorDynamics{})
      .set_control_bounds(VectorXd::Constant(1, 0.0), VectorXd::Constant(1, 1.0))
      .fix_initial_state(Eigen::Vector2d(0.0, 0.0))
      .set_initial_time(0.0)
      .set_final_time_bounds(0.05, 5.0, 0.7);
  auto& brake = problem.add_phase("brake", {"x", "v"}, {"u"});
  brake.set_dynamics(DoubleIntegratorDynamics{})
      .set_mayer(FinalTime{})
      .set_control_bounds(VectorXd::Constant(1, -1.0), VectorXd::Constant(1, 0.0))
      .fix_final_state(Eigen::Vector2d(1.0, 0.0))
      .set_initial_time_bounds(0.05, 5.0, 0.7)
      .set_final_time_bounds(0.1, 10.0, 1.6);
  return problem;
}

struct HypersensitiveDynamics {
  template <class T>
  void operator()(const VecIn<T>& x, const VecIn<T>& u, const VecIn<T>&, const T&,
                  VecOut<T>& dx) const {
    dx[0] = -x[0] * x[0] * x[0] + u[0];
  }
};

struct HypersensitiveCost {
  template <class T>
  T operator()(const VecIn<T>& x, const VecIn<T>& u, const VecIn<T>&, const T&) const {
    return 0.5 * (x[0] * x[0] + u[0] * u[0]);
  }
};

inline ocp::Problem hypersensitive(double tf = 10000.0) {
  ocp::Problem problem;
  auto& phase = problem.add_phase("hyper", {"x"}, {"u"});
  phase.set_dynamics(HypersensitiveDynamics{})
      .set_lagrange(HypersensitiveCost{})
      .fix_initial_state(VectorXd::Constant(1, 1.0))
      .fix_final_state(VectorXd::Constant(1, 1.5))
      .set_initial_time(0.0)
      .set_final_time(tf);
  return problem;
}

}  // namespace dcol::models
