// Spatial algebra: rotations, Tait-Bryan attitude rates, rigid transforms, motion and force
// vectors, spatial inertia and the solid-body inertia helpers. Identities are checked at random
// values to 1e-12 (round-off of a few dozen operations on numbers of order one); finite
// differences to 1e-7 (central differences with h = 1e-6: truncation ~h^2, round-off ~1e-16/h);
// numerical integration of solids to 1e-4 relative (midpoint rule, 200^3 cells: error ~1/200^2).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "dcol/core/error.hpp"
#include "dcol/multibody/spatial/force.hpp"
#include "dcol/multibody/spatial/inertia.hpp"
#include "dcol/multibody/spatial/motion.hpp"
#include "dcol/multibody/spatial/rotation.hpp"
#include "dcol/multibody/spatial/se3.hpp"
#include "dcol/multibody/spatial/tait_bryan.hpp"

namespace {

using namespace dcol::multibody;
using Eigen::Matrix3d;
using Eigen::Vector3d;

constexpr double kExact = 1e-12;
constexpr double kFiniteDifference = 1e-7;

std::mt19937 rng(12345);
double uniform(double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}
Vector3d random_vector(double scale = 1.0) {
  return Vector3d(uniform(-scale, scale), uniform(-scale, scale), uniform(-scale, scale));
}
SE3d random_transform() {
  return SE3d(axis_rotation(random_vector().normalized(), uniform(-3, 3)), random_vector(2.0));
}
Motion<double> random_motion() {
  return Motion<double>(random_vector(), random_vector());
}
Force<double> random_force() {
  return Force<double>(random_vector(), random_vector());
}
Inertiad random_inertia() {
  const Matrix3d r = axis_rotation(random_vector().normalized(), uniform(-3, 3));
  const Vector3d moments(uniform(1, 2), uniform(1, 2), uniform(1, 2));
  return Inertiad(uniform(1, 5), random_vector(), r * moments.asDiagonal() * r.transpose());
}

TEST(Rotation, ElementaryRotationsAreProperAndRightHanded) {
  for (int axis = 0; axis < 3; ++axis) {
    const double angle = uniform(-3, 3);
    const Matrix3d r = rot_axis(axis, angle);
    EXPECT_LT((r.transpose() * r - Matrix3d::Identity()).norm(), kExact);
    EXPECT_NEAR(r.determinant(), 1.0, kExact);
    const Matrix3d reference = Eigen::AngleAxisd(angle, Vector3d::Unit(axis)).toRotationMatrix();
    EXPECT_LT((r - reference).norm(), kExact);
  }
  // A quarter turn about e3 takes e1 to e2.
  EXPECT_LT((rot_z(M_PI / 2) * Vector3d::UnitX() - Vector3d::UnitY()).norm(), kExact);
  EXPECT_LT((rot_x(0.3) - rot_axis(0, 0.3)).norm(), kExact);
  EXPECT_LT((rot_y(0.3) - rot_axis(1, 0.3)).norm(), kExact);
}

TEST(Rotation, AxisRotationMatchesAngleAxis) {
  for (int trial = 0; trial < 10; ++trial) {
    const Vector3d axis = random_vector().normalized();
    const double angle = uniform(-3, 3);
    const Matrix3d reference = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
    EXPECT_LT((axis_rotation(axis, angle) - reference).norm(), kExact);
    EXPECT_LT((axis_rotation(axis, angle) * axis - axis).norm(), kExact);
  }
}

TEST(Rotation, SkewIsTheCrossProduct) {
  const Vector3d a = random_vector(), b = random_vector();
  EXPECT_LT((skew(a) * b - a.cross(b)).norm(), kExact);
  EXPECT_LT((cross(a, b) - a.cross(b)).norm(), kExact);
  EXPECT_LT((skew(a) + skew(a).transpose()).norm(), kExact);
}

TEST(TaitBryan, RotationIsXThenYThenZ) {
  const Vector3d phi = random_vector();
  const Matrix3d expected = rot_x(phi[0]) * rot_y(phi[1]) * rot_z(phi[2]);
  EXPECT_LT((TaitBryanXyz<double>(phi).rotation() - expected).norm(), kExact);
}

TEST(TaitBryan, RateMatrixGivesBodyAngularVelocity) {
  for (int trial = 0; trial < 5; ++trial) {
    const Vector3d phi = random_vector(), dphi = random_vector();
    const TaitBryanXyz<double> attitude(phi);
    const double h = 1e-6;
    const Matrix3d r = attitude.rotation();
    const Matrix3d dr = (TaitBryanXyz<double>(Vector3d(phi + h * dphi)).rotation() -
                         TaitBryanXyz<double>(Vector3d(phi - h * dphi)).rotation()) /
                        (2 * h);
    const Matrix3d w = r.transpose() * dr;  // [omega_B]x
    const Vector3d omega(w(2, 1), w(0, 2), w(1, 0));
    EXPECT_LT((attitude.rate_matrix() * dphi - omega).norm(), kFiniteDifference);
    EXPECT_LT((attitude.angular_velocity(dphi) - omega).norm(), kFiniteDifference);
    EXPECT_NEAR(attitude.rate_matrix().determinant(), std::cos(phi[1]), kExact);
  }
}

TEST(TaitBryan, AccelerationBiasIsTheDerivativeOfTheRateMatrix) {
  for (int trial = 0; trial < 5; ++trial) {
    const Vector3d phi = random_vector(), dphi = random_vector();
    const double h = 1e-6;
    // d/dt (E(phi(t)) phi_dot) with phi_ddot = 0.
    const Vector3d expected =
        (TaitBryanXyz<double>(Vector3d(phi + h * dphi)).angular_velocity(dphi) -
         TaitBryanXyz<double>(Vector3d(phi - h * dphi)).angular_velocity(dphi)) /
        (2 * h);
    const TaitBryanXyz<double> attitude(phi);
    const Vector3d omega = attitude.angular_velocity(dphi);
    EXPECT_LT((attitude.angular_acceleration_bias(dphi, omega) - expected).norm(),
              kFiniteDifference);
    const Vector3d y = random_vector();
    EXPECT_LT((attitude.rate_matrix() * attitude.solve(y) - y).norm(), kExact);
    // angle_acceleration inverts omega_dot = E phi_ddot + Edot phi_dot.
    const Vector3d ddphi = random_vector();
    const Vector3d domega = attitude.rate_matrix() * ddphi + expected;
    EXPECT_LT((attitude.angle_acceleration(dphi, omega, domega) - ddphi).norm(), 1e-8);
  }
}

TEST(SE3, CompositionInverseAndPoints) {
  const SE3d a = random_transform(), b = random_transform();
  const Vector3d x = random_vector();
  EXPECT_LT(((a * b).act(x) - a.act(b.act(x))).norm(), kExact);
  EXPECT_LT((a.inverse().act(a.act(x)) - x).norm(), kExact);
  EXPECT_LT((a.act_inverse(x) - a.inverse().act(x)).norm(), kExact);
  EXPECT_LT((a.act(x) - (a.rotation * x + a.translation)).norm(), kExact);
}

TEST(SE3, MotionActionMatchesItsMatrixAndRigidBodyVelocity) {
  const SE3d x = random_transform();
  const Motion<double> m = random_motion();
  EXPECT_LT((x.act(m).to_vector() - x.action_matrix() * m.to_vector()).norm(), kExact);
  EXPECT_LT((x.act_inverse(x.act(m)).to_vector() - m.to_vector()).norm(), kExact);
  // The same rigid motion in A's coordinates gives every body point the velocity it has in B,
  // rotated: v_A + omega_A x x_A = R (v_B + omega_B x x_B).
  const Vector3d point_b = random_vector();
  const Vector3d velocity_in_b = m.linear + m.angular.cross(point_b);
  const Motion<double> ma = x.act(m);
  const Vector3d point_a = x.act(point_b);
  EXPECT_LT((ma.linear + ma.angular.cross(point_a) - x.rotation * velocity_in_b).norm(), kExact);
}

TEST(SE3, PowerIsInvariant) {
  const SE3d x = random_transform();
  const Motion<double> m = random_motion();
  const Force<double> f = random_force();
  EXPECT_NEAR(dot(x.act(f), x.act(m)), dot(f, m), kExact);
  EXPECT_LT((x.act_inverse(x.act(f)).to_vector() - f.to_vector()).norm(), kExact);
}

TEST(Spatial, CrossProductsAreDual) {
  const Motion<double> v = random_motion(), m = random_motion();
  const Force<double> f = random_force();
  EXPECT_NEAR(dot(cross(v, f), m), -dot(f, cross(v, m)), kExact);
  EXPECT_LT(cross(v, v).to_vector().norm(), kExact);
  // Motion cross product as the derivative of the adjoint action: d/dt X(t) m with X' = X [v].
  const double h = 1e-6;
  auto flow = [&](double t) {
    const Vector3d w = v.angular * t;
    const Matrix3d r =
        w.norm() > 0 ? Matrix3d(Eigen::AngleAxisd(w.norm(), w.normalized())) : Matrix3d::Identity();
    // For small t the screw motion is X(t) ~ (R(t), v.linear t) to first order.
    return SE3d(r, Vector3d(v.linear * t));
  };
  const Eigen::Matrix<double, 6, 1> derivative =
      (flow(h).act(m).to_vector() - flow(-h).act(m).to_vector()) / (2 * h);
  EXPECT_LT((derivative - cross(v, m).to_vector()).norm(), kFiniteDifference);
}

TEST(Inertia, MatrixMomentumAndEnergyAgree) {
  const Inertiad inertia = random_inertia();
  const Motion<double> v = random_motion();
  const Eigen::Matrix<double, 6, 6> m = inertia.matrix();
  EXPECT_LT((m - m.transpose()).norm(), kExact);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eigen(m);
  EXPECT_GT(eigen.eigenvalues().minCoeff(), 0.0);
  EXPECT_LT(((inertia * v).to_vector() - m * v.to_vector()).norm(), kExact);
  EXPECT_NEAR(inertia.kinetic_energy(v), 0.5 * v.to_vector().dot(m * v.to_vector()), kExact);
  // Kinetic energy from the centre of mass: m |v_c|^2 / 2 + omega^T I_c omega / 2.
  const Vector3d vc = v.linear + v.angular.cross(inertia.lever);
  EXPECT_NEAR(
      inertia.kinetic_energy(v),
      0.5 * inertia.mass * vc.squaredNorm() + 0.5 * v.angular.dot(inertia.rotational * v.angular),
      kExact);
}

TEST(Inertia, TransformKeepsMomentumAndSumAddsIt) {
  const Inertiad a = random_inertia(), b = random_inertia();
  const SE3d x = random_transform();
  const Motion<double> v = random_motion();
  EXPECT_LT((x.act(a * v).to_vector() - (a.transformed(x) * x.act(v)).to_vector()).norm(), 1e-11);
  EXPECT_LT((((a + b) * v).to_vector() - (a * v + b * v).to_vector()).norm(), 1e-11);
  const Inertiad sum = a + b;
  EXPECT_NEAR(sum.mass, a.mass + b.mass, kExact);
  EXPECT_LT((sum.first_moment() - a.first_moment() - b.first_moment()).norm(), kExact);
  EXPECT_LT(
      (sum.rotational_about_origin() - a.rotational_about_origin() - b.rotational_about_origin())
          .norm(),
      1e-11);
}

TEST(Inertia, PointMassAboutOrigin) {
  const Vector3d c(1.0, 2.0, -0.5);
  const Inertiad point(3.0, c, Matrix3d::Zero());
  const Matrix3d expected = 3.0 * (c.squaredNorm() * Matrix3d::Identity() - c * c.transpose());
  EXPECT_LT((point.rotational_about_origin() - expected).norm(), kExact);
}

TEST(InertiaHelpers, TextbookFormulas) {
  // Cuboid m = 12, edges (1, 2, 3): diag(4 + 9, 1 + 9, 1 + 4).
  const Inertiad box = solid_cuboid_inertia(12.0, Vector3d(1, 2, 3), Vector3d(0.5, 0, 0));
  EXPECT_LT((box.rotational - Vector3d(13, 10, 5).asDiagonal().toDenseMatrix()).norm(), kExact);
  EXPECT_LT((box.lever - Vector3d(0.5, 0, 0)).norm(), kExact);
  EXPECT_EQ(box.mass, 12.0);
  // Cylinder m = 6, r = 1, l = 2 along e3: axial 3, transverse 6 (3 + 4) / 12 = 3.5.
  const Inertiad rod = solid_cylinder_inertia(6.0, 1.0, 2.0, Vector3d::UnitZ());
  EXPECT_LT((rod.rotational - Vector3d(3.5, 3.5, 3.0).asDiagonal().toDenseMatrix()).norm(), kExact);
  // The same cylinder along any axis is the rotated one.
  const Vector3d axis = random_vector().normalized();
  const Matrix3d r = Eigen::Quaterniond::FromTwoVectors(Vector3d::UnitZ(), axis).toRotationMatrix();
  const Inertiad tilted = solid_cylinder_inertia(6.0, 1.0, 2.0, 5.0 * axis);
  EXPECT_LT((tilted.rotational - r * rod.rotational * r.transpose()).norm(), kExact);
  // Sphere m = 5, r = 2: 2/5 m r^2 = 8.
  const Inertiad ball = solid_sphere_inertia(5.0, 2.0);
  EXPECT_LT((ball.rotational - 8.0 * Matrix3d::Identity()).norm(), kExact);
  // The spec's link 2: m = 200, l = 7.12, r = 0.2: axial 4, transverse 200 (0.12 + 50.6944) / 12.
  const Inertiad link = solid_cylinder_inertia(200.0, 0.2, 7.12, Vector3d::UnitY());
  EXPECT_NEAR(link.rotational(1, 1), 4.0, kExact);
  EXPECT_NEAR(link.rotational(0, 0), 200.0 * (3 * 0.04 + 7.12 * 7.12) / 12.0, 1e-10);
}

// Midpoint-rule integral of r r^T-type moments over a solid given by its indicator function.
Matrix3d integrate_inertia(double mass, const Vector3d& half, bool (*inside)(const Vector3d&)) {
  const int n = 200;
  Matrix3d sum = Matrix3d::Zero();
  long count = 0;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      for (int k = 0; k < n; ++k) {
        const Vector3d x((2.0 * (i + 0.5) / n - 1.0) * half[0],
                         (2.0 * (j + 0.5) / n - 1.0) * half[1],
                         (2.0 * (k + 0.5) / n - 1.0) * half[2]);
        if (!inside(x)) continue;
        sum += x.squaredNorm() * Matrix3d::Identity() - x * x.transpose();
        ++count;
      }
    }
  }
  return mass * sum / static_cast<double>(count);
}

TEST(InertiaHelpers, MatchNumericalIntegration) {
  const Inertiad box = solid_cuboid_inertia(2.0, Vector3d(1.0, 2.0, 0.5));
  const Matrix3d box_numeric =
      integrate_inertia(2.0, Vector3d(0.5, 1.0, 0.25), [](const Vector3d&) { return true; });
  EXPECT_LT((box.rotational - box_numeric).norm() / box.rotational.norm(), 1e-4);
  // Cylinder of radius 0.5 and length 2 along e1.
  const Inertiad rod = solid_cylinder_inertia(3.0, 0.5, 2.0, Vector3d::UnitX());
  const Matrix3d rod_numeric =
      integrate_inertia(3.0, Vector3d(1.0, 0.5, 0.5),
                        [](const Vector3d& x) { return x[1] * x[1] + x[2] * x[2] <= 0.25; });
  EXPECT_LT((rod.rotational - rod_numeric).norm() / rod.rotational.norm(), 1e-3);
  const Inertiad ball = solid_sphere_inertia(3.0, 1.0);
  const Matrix3d ball_numeric = integrate_inertia(
      3.0, Vector3d(1.0, 1.0, 1.0), [](const Vector3d& x) { return x.squaredNorm() <= 1.0; });
  EXPECT_LT((ball.rotational - ball_numeric).norm() / ball.rotational.norm(), 1e-3);
}

TEST(InertiaHelpers, RejectNonPhysicalInput) {
  EXPECT_THROW(solid_cuboid_inertia(-1.0, Vector3d(1, 1, 1)), dcol::InputError);
  EXPECT_THROW(solid_cuboid_inertia(1.0, Vector3d(1, 0, 1)), dcol::InputError);
  EXPECT_THROW(solid_cylinder_inertia(1.0, 0.1, 1.0, Vector3d::Zero()), dcol::InputError);
  EXPECT_THROW(solid_sphere_inertia(1.0, -2.0), dcol::InputError);
}

}  // namespace
