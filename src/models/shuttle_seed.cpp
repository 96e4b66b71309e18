#include "dcol/models/shuttle_seed.hpp"

#include <Eigen/Cholesky>

#include "dcol/seed/joint_bounds.hpp"
#include "dcol/seed/rest_to_rest.hpp"

namespace dcol::models {

namespace {

using Matrix6 = Eigen::Matrix<double, 6, 6>;

Matrix6 reduced_mass(const ShuttleArm& arm, const Eigen::Vector3d& phi, const Eigen::Vector3d& q) {
  Eigen::Matrix<double, 12, 1> x = Eigen::Matrix<double, 12, 1>::Zero();
  x.segment<3>(0) = phi;
  x.segment<3>(3) = q;
  return arm.mass_matrix(x);
}

}  // namespace

ShuttleSeed shuttle_rest_to_rest_seed(const ShuttleArm& arm, double q3_initial, int samples,
                                      double motion_time) {
  const ShuttleArmParameters& p = arm.parameters();
  seed::ManipulatorLimits limits;
  limits.mass_matrix = [&arm](const VectorXd& q) -> MatrixXd {
    const Matrix6 m = reduced_mass(arm, Eigen::Vector3d::Zero(), q);
    const Eigen::Matrix3d a = m.topLeftCorner<3, 3>(), c = m.bottomRightCorner<3, 3>();
    const Eigen::Matrix3d b = m.topRightCorner<3, 3>();
    return c - b.transpose() * a.llt().solve(b);
  };
  limits.joint_lower = p.joint_lower;
  limits.joint_upper = p.joint_upper;
  limits.torque_limit = VectorXd::Constant(3, p.torque_bound);
  const seed::JointAccelerationBounds bounds = seed::joint_acceleration_bounds(limits);
  Eigen::Vector3d q0 = p.q_initial;
  q0[2] = q3_initial;
  // Shortened until the torque bound is reached (the per-joint acceleration bounds alone are
  // conservative by a factor of about four here).
  seed::RestToRestOptions options;
  options.speed_up = true;
  const seed::RestToRestSeed r2r = seed::rest_to_rest_seed(limits, bounds, q0, p.q_final, options);

  ShuttleSeed out;
  out.time = r2r.time;
  const int k = std::max(samples, 3);
  seed::TrajectorySamples s = r2r.trajectory.sample_uniform(k);
  if (motion_time > 0.0) {
    const double stretch = motion_time / r2r.time;
    s.time *= stretch;
    s.velocity /= stretch;
    s.control /= stretch * stretch;
    out.time = motion_time;
  }
  ocp::Guess& g = out.guess;
  g.time = s.time;
  g.states = MatrixXd::Zero(12, k);
  g.controls = MatrixXd::Zero(3, k);
  // Attitude rates from zero angular momentum, attitude by the trapezoidal rule.
  Eigen::Vector3d phi = p.phi_initial;
  for (int j = 0; j < k; ++j) {
    const Eigen::Vector3d q = s.position.col(j), qd = s.velocity.col(j);
    const Matrix6 m = reduced_mass(arm, phi, q);
    const Eigen::Vector3d phid =
        -m.topLeftCorner<3, 3>().llt().solve(m.topRightCorner<3, 3>() * qd);
    if (j > 0) {
      const double h = s.time[j] - s.time[j - 1];
      phi += 0.5 * h * (phid + g.states.block<3, 1>(6, j - 1));
    }
    g.states.block<3, 1>(0, j) = phi;
    g.states.block<3, 1>(3, j) = q;
    g.states.block<3, 1>(6, j) = phid;
    g.states.block<3, 1>(9, j) = qd;
  }
  // Torques from the dynamics with the attitude accelerations by central differences.
  for (int j = 0; j < k; ++j) {
    const int a = std::max(j - 1, 0), b = std::min(j + 1, k - 1);
    Eigen::Matrix<double, 6, 1> acc;
    acc.head<3>() =
        (g.states.block<3, 1>(6, b) - g.states.block<3, 1>(6, a)) / (s.time[b] - s.time[a]);
    acc.tail<3>() = s.control.col(j);
    const Eigen::Matrix<double, 12, 1> x = g.states.col(j);
    const Eigen::Matrix<double, 6, 1> tau = arm.mass_matrix(x) * acc - arm.bias(x);
    g.controls.col(j) = tau.tail<3>().cwiseMax(-p.torque_bound).cwiseMin(p.torque_bound);
    out.peak_torque_ratio =
        std::max(out.peak_torque_ratio, tau.tail<3>().cwiseAbs().maxCoeff() / p.torque_bound);
  }
  return out;
}

}  // namespace dcol::models
