#include "dcol/models/shuttle_problems.hpp"

namespace dcol::models {

namespace {

struct ControlEnergy {
  template <class T>
  T operator()(const VecIn<T>&, const VecIn<T>& u, const VecIn<T>&, const T&) const {
    return u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
  }
};

struct FinalTimeCost {
  template <class T>
  T operator()(const T&, const VecIn<T>&, const T& tf, const VecIn<T>&, const VecIn<T>&) const {
    return tf;
  }
};

ocp::Phase& common(ocp::Problem& problem, const ShuttleArm& arm,
                   const ShuttleProblemOptions& options) {
  const ShuttleArmParameters& p = arm.parameters();
  ocp::Phase& phase = problem.add_phase("manoeuvre",
                                        {"phi1", "phi2", "phi3", "q1", "q2", "q3", "phi1_dot",
                                         "phi2_dot", "phi3_dot", "q1_dot", "q2_dot", "q3_dot"},
                                        {"u1", "u2", "u3"});
  phase.set_dynamics(arm);
  const double inf = ocp::kInf;
  VectorXd lower = VectorXd::Constant(12, -inf), upper = VectorXd::Constant(12, inf);
  lower.segment<3>(3) = p.joint_lower;
  upper.segment<3>(3) = p.joint_upper;
  phase.set_state_bounds(lower, upper);
  VectorXd x0(12), xf(12);
  Eigen::Vector3d q0 = p.q_initial;
  q0[2] = options.q3_initial;
  x0 << p.phi_initial, q0, p.rates_initial;
  xf << p.phi_final, p.q_final, p.rates_final;
  phase.fix_initial_state(x0).fix_final_state(xf);
  phase.set_control_bounds(VectorXd::Constant(3, -p.torque_bound),
                           VectorXd::Constant(3, p.torque_bound));
  phase.set_control_scale(VectorXd::Constant(3, p.torque_bound));
  // Typical sizes along the manoeuvres (the attitude moves by hundredths of a radian, the joints
  // by about a radian in 100 s): unbounded states would otherwise be scaled as if of size 1.
  VectorXd scale(12);
  scale << Eigen::Vector3d::Constant(0.05), Eigen::Vector3d::Constant(1.0),
      Eigen::Vector3d::Constant(2e-3), Eigen::Vector3d::Constant(0.03);
  phase.set_state_scale(scale);
  phase.set_initial_time(0.0);
  if (options.wall) {
    phase.add_path_constraint("wall", VectorXd::Zero(1), VectorXd::Constant(1, inf),
                              ShuttleWallDistance(arm));
  }
  return phase;
}

}  // namespace

ocp::Problem shuttle_min_energy(const ShuttleArm& arm, const ShuttleProblemOptions& options) {
  ocp::Problem problem;
  ocp::Phase& phase = common(problem, arm, options);
  phase.set_lagrange(ControlEnergy{});
  phase.set_final_time(options.final_time);
  const double tb = arm.parameters().torque_bound;
  problem.set_objective_scale(1.0 / (tb * tb * options.final_time));
  return problem;
}

ocp::Problem shuttle_min_time(const ShuttleArm& arm, const ShuttleProblemOptions& options) {
  ocp::Problem problem;
  ocp::Phase& phase = common(problem, arm, options);
  phase.set_mayer(FinalTimeCost{});
  phase.set_final_time_bounds(options.final_time_min, options.final_time_max, options.final_time);
  problem.set_objective_scale(1.0 / options.final_time);
  return problem;
}

std::string shuttle_arm_tape_source() {
  const ocp::Problem problem = shuttle_min_energy(ShuttleArm(), ShuttleProblemOptions());
  return problem.phase(0).dynamics().tape_source(
      "the shuttle-arm dynamics of data/models/shuttle_arm.yaml");
}

}  // namespace dcol::models
