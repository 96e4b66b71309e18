// The multibody layer on a branched floating-base tree (coordinate and general joint axes, tilted
// joint placements, a rigidly attached body), checked against an independent reference written
// here: every body's pose from plain rotation matrices, its velocity by forward-mode
// differentiation in time, the kinetic energy summed over the bodies, the mass matrix as the
// Hessian of that energy in the rates (exact by polarization, the energy being quadratic in
// them) and the velocity terms from Lagrange's equations by central differences.
//
// Tolerances: algebraic identities (M a + c = rnea, M ddq + c = tau, symmetry) to 1e-10 relative
// to the size of the terms (round-off of a few hundred operations); reference values that need no
// differences to 1e-10 relative; central differences (h = 1e-5 on quantities of order one) to
// 1e-6 relative (truncation ~h^2, round-off ~1e-16/h).
// Eigen's own allocations are caught by its runtime no-malloc check, made to throw here.
#define EIGEN_RUNTIME_NO_MALLOC
#include <stdexcept>
#define eigen_assert(x)                                         \
  do {                                                          \
    if (!(x)) throw std::runtime_error("Eigen assertion: " #x); \
  } while (false)

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <random>
#include <string>
#include <vector>

#include "dcol/ad/dual.hpp"
#include "dcol/ad/dual2.hpp"
#include "dcol/ad/tracer.hpp"
#include "dcol/core/error.hpp"
#include "dcol/multibody/algorithm/crba.hpp"
#include "dcol/multibody/algorithm/forward_dynamics.hpp"
#include "dcol/multibody/algorithm/free_floating.hpp"
#include "dcol/multibody/algorithm/jacobian.hpp"
#include "dcol/multibody/algorithm/kinematics.hpp"
#include "dcol/multibody/algorithm/momentum.hpp"
#include "dcol/multibody/algorithm/rnea.hpp"
#include "dcol/multibody/data.hpp"
#include "dcol/multibody/model.hpp"

// Heap allocations while `g_count_allocations` is set, to check that evaluation allocates nothing.
namespace {
std::atomic<bool> g_count_allocations{false};
std::atomic<long> g_allocations{0};
}  // namespace

// A replacement operator new must pair with this delete; GCC's mismatch warning cannot see that.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t size) {
  if (g_count_allocations) ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
// The nothrow forms too (std::stable_sort's buffer uses them): a sanitizer's own would not pair
// with the replaced delete.
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  if (g_count_allocations) ++g_allocations;
  return std::malloc(size == 0 ? 1 : size);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
#pragma GCC diagnostic pop

namespace {

using namespace dcol::multibody;
using Eigen::Matrix3d;
using Eigen::MatrixXd;
using Eigen::Vector3d;
using Eigen::VectorXd;
using D1 = dcol::ad::Dual<1>;

constexpr double kIdentity = 1e-10;
constexpr double kDifference = 1e-6;

// The tree as the test describes it, independent of how Model stores it.
struct BodySpec {
  int parent;
  Matrix3d rotation;
  Vector3d translation;
  Vector3d axis;  // zero for a rigidly attached body
  Inertiad inertia;
};

std::vector<BodySpec> tree_spec() {
  std::vector<BodySpec> spec;
  spec.push_back({-1, Matrix3d::Identity(), Vector3d::Zero(), Vector3d::Zero(),
                  solid_cuboid_inertia(50.0, Vector3d(2.0, 3.0, 1.5), Vector3d(0.1, -0.2, 0.05))});
  spec.push_back({0, Matrix3d::Identity(), Vector3d(0.5, 0.2, 0.3), Vector3d(0, 0, 1),
                  solid_cylinder_inertia(3.0, 0.1, 1.0, Vector3d::UnitY(), Vector3d(0, 0.5, 0))});
  spec.push_back({1, rot_x(0.4) * rot_z(0.2), Vector3d(0, 1.0, 0), Vector3d(1, 2, -0.5),
                  solid_cylinder_inertia(2.0, 0.1, 0.8, Vector3d::UnitY(), Vector3d(0, 0.4, 0.1))});
  spec.push_back({0, Matrix3d::Identity(), Vector3d(-0.5, 0.0, 0.2), Vector3d(0, -1, 0),
                  solid_cuboid_inertia(4.0, Vector3d(0.3, 0.2, 0.6), Vector3d(0, 0, 0.3))});
  spec.push_back({3, Matrix3d::Identity(), Vector3d(0, 0, 0.7), Vector3d(-1, 0, 0),
                  solid_sphere_inertia(2.0, 0.3, Vector3d(0.2, 0.1, 0.3))});
  // A tool rigidly attached to body 2.
  spec.push_back({2, rot_y(0.3), Vector3d(0, 0.9, 0), Vector3d::Zero(),
                  solid_sphere_inertia(1.5, 0.2, Vector3d(0.05, 0, 0))});
  return spec;
}

Model tree_model() {
  const std::vector<BodySpec> spec = tree_spec();
  Model model("base", spec[0].inertia);
  const char* names[] = {"base", "a1", "a2", "b1", "b2", "tool"};
  for (std::size_t i = 1; i < spec.size(); ++i) {
    const SE3d placement(spec[i].rotation, spec[i].translation);
    if (spec[i].axis.norm() > 0) {
      model.add_revolute_body(names[i], spec[i].parent, placement, spec[i].axis, spec[i].inertia);
    } else {
      model.add_fixed_body(names[i], spec[i].parent, placement, spec[i].inertia);
    }
  }
  return model;
}

// Reference kinematics: Rodrigues' formula written out, no library code.
template <class S>
Eigen::Matrix<S, 3, 3> ref_rotation(const Vector3d& axis, const S& angle) {
  using std::cos;
  using std::sin;
  const Vector3d a = axis.normalized();
  const S c = cos(angle), s = sin(angle);
  Eigen::Matrix<S, 3, 3> k;
  k << S(0.0), S(-a[2]), S(a[1]), S(a[2]), S(0.0), S(-a[0]), S(-a[1]), S(a[0]), S(0.0);
  Eigen::Matrix<S, 3, 3> r = Eigen::Matrix<S, 3, 3>::Identity();
  r += s * k + (1.0 - c) * (k * k);
  return r;
}

template <class S>
struct RefPose {
  Eigen::Matrix<S, 3, 3> rotation;
  Eigen::Matrix<S, 3, 1> origin;
};

// Poses of every body of tree_spec() (including the tool) from q = (r, phi, theta).
template <class S>
std::vector<RefPose<S>> ref_poses(const Eigen::Matrix<S, Eigen::Dynamic, 1>& q) {
  const std::vector<BodySpec> spec = tree_spec();
  std::vector<RefPose<S>> pose(spec.size());
  pose[0].rotation = ref_rotation(Vector3d::UnitX(), q[3]) * ref_rotation(Vector3d::UnitY(), q[4]) *
                     ref_rotation(Vector3d::UnitZ(), q[5]);
  pose[0].origin = q.template head<3>();
  int joint = 0;
  for (std::size_t i = 1; i < spec.size(); ++i) {
    const RefPose<S>& parent = pose[spec[i].parent];
    Eigen::Matrix<S, 3, 3> joint_rotation = Eigen::Matrix<S, 3, 3>::Identity();
    if (spec[i].axis.norm() > 0) joint_rotation = ref_rotation(spec[i].axis, q[6 + joint++]);
    pose[i].rotation = parent.rotation * spec[i].rotation.template cast<S>() * joint_rotation;
    pose[i].origin = parent.origin + parent.rotation * spec[i].translation.template cast<S>();
  }
  return pose;
}

// Kinetic energy from every body's velocity, for configuration q and configuration rates qdot
// (so r_dot and phi_dot, not the body-frame velocities). With `centred`, r is replaced by the
// base position that puts the system's centre of mass at the origin.
double ref_energy(const VectorXd& q, const VectorXd& qdot, bool centred = false) {
  Eigen::Matrix<D1, Eigen::Dynamic, 1> qs(q.size());
  for (int i = 0; i < q.size(); ++i) {
    qs[i] = D1(q[i]);
    qs[i].d[0] = qdot[i];
  }
  const std::vector<BodySpec> spec = tree_spec();
  std::vector<RefPose<D1>> pose = ref_poses(qs);
  std::vector<Eigen::Matrix<D1, 3, 1>> com(spec.size());
  Eigen::Matrix<D1, 3, 1> total = Eigen::Matrix<D1, 3, 1>::Zero();
  double mass = 0;
  for (std::size_t i = 0; i < spec.size(); ++i) {
    com[i] = pose[i].origin + pose[i].rotation * spec[i].inertia.lever.cast<D1>();
    total += com[i] * spec[i].inertia.mass;
    mass += spec[i].inertia.mass;
  }
  double energy = 0;
  for (std::size_t i = 0; i < spec.size(); ++i) {
    Vector3d velocity;
    Matrix3d r, dr;
    for (int k = 0; k < 3; ++k) {
      velocity[k] = com[i][k].d[0] - (centred ? total[k].d[0] / mass : 0.0);
      for (int l = 0; l < 3; ++l) {
        r(k, l) = pose[i].rotation(k, l).v;
        dr(k, l) = pose[i].rotation(k, l).d[0];
      }
    }
    const Matrix3d w = dr * r.transpose();  // [omega]x in inertial axes
    const Vector3d omega(w(2, 1), w(0, 2), w(1, 0));
    const Matrix3d inertia = r * spec[i].inertia.rotational * r.transpose();
    energy +=
        0.5 * spec[i].inertia.mass * velocity.squaredNorm() + 0.5 * omega.dot(inertia * omega);
  }
  return energy;
}

// The Hessian of a quadratic form in the rates, by polarization.
template <class Energy>
MatrixXd hessian_of_quadratic(int n, Energy energy) {
  MatrixXd m(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const VectorXd ei = VectorXd::Unit(n, i), ej = VectorXd::Unit(n, j);
      m(i, j) = energy(VectorXd(ei + ej)) - energy(ei) - energy(ej);
    }
  }
  return 0.5 * (m + m.transpose());
}

// Lagrange's velocity terms d/dt(dT/dqdot) - dT/dq at zero acceleration, by central differences.
template <class Energy>
VectorXd lagrange_bias(const VectorXd& q, const VectorXd& qdot, Energy energy) {
  const int n = static_cast<int>(q.size());
  const double h = 1e-5;
  auto mass_matrix = [&](const VectorXd& at) {
    return hessian_of_quadratic(n, [&](const VectorXd& rate) { return energy(at, rate); });
  };
  VectorXd out = (mass_matrix(q + h * qdot) - mass_matrix(q - h * qdot)) * qdot / (2 * h);
  for (int k = 0; k < n; ++k) {
    const VectorXd e = VectorXd::Unit(n, k) * h;
    out[k] -= (energy(q + e, qdot) - energy(q - e, qdot)) / (2 * h);
  }
  return out;
}

Matrix3d ref_rate_matrix(const Vector3d& phi) {
  const Matrix3d rz = ref_rotation(Vector3d::UnitZ(), phi[2]);
  const Matrix3d ry = ref_rotation(Vector3d::UnitY(), phi[1]);
  Matrix3d e;
  e << rz.transpose() * ry.transpose() * Vector3d::UnitX(), rz.transpose() * Vector3d::UnitY(),
      Vector3d::UnitZ();
  return e;
}

// v = A(q) qdot: v_B = R^T r_dot, omega_B = E(phi) phi_dot, theta_dot.
MatrixXd velocity_map(const VectorXd& q) {
  const int n = static_cast<int>(q.size());
  MatrixXd a = MatrixXd::Identity(n, n);
  const Matrix3d r = ref_rotation(Vector3d::UnitX(), q[3]) * ref_rotation(Vector3d::UnitY(), q[4]) *
                     ref_rotation(Vector3d::UnitZ(), q[5]);
  a.topLeftCorner<3, 3>() = r.transpose();
  a.block<3, 3>(3, 3) = ref_rate_matrix(q.segment<3>(3));
  return a;
}

std::mt19937 rng(2024);
VectorXd random_vector(int n, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = u(rng);
  return v;
}

struct FloatingBase : ::testing::Test {
  Model model = tree_model();
  Data<double> data{model};
  int nq = model.nq();
};

TEST_F(FloatingBase, ModelStructure) {
  EXPECT_EQ(model.num_bodies(), 5);
  EXPECT_EQ(model.num_joints(), 4);
  EXPECT_EQ(model.nq(), 10);
  EXPECT_NEAR(model.total_mass(), 50 + 3 + 2 + 4 + 2 + 1.5, 1e-12);
  EXPECT_EQ(model.body(1).axis_index, 2);
  EXPECT_EQ(model.body(2).axis_index, -1);
  EXPECT_EQ(model.body(3).axis_index, 1);
  EXPECT_EQ(model.body(3).axis_sign, -1.0);
  EXPECT_EQ(model.frame(model.frame_id("tool")).body, 2);
  EXPECT_EQ(model.body_id("b2"), 4);
  EXPECT_THROW(model.body_id("nope"), dcol::InputError);
  EXPECT_THROW(model.add_revolute_body("a1", 0, SE3d(), Vector3d::UnitX(), Inertiad()),
               dcol::InputError);
  EXPECT_THROW(model.add_revolute_body("c", 7, SE3d(), Vector3d::UnitX(), Inertiad()),
               dcol::InputError);
  EXPECT_THROW(model.add_revolute_body("c", 0, SE3d(), Vector3d::Zero(), Inertiad()),
               dcol::InputError);
}

TEST_F(FloatingBase, ForwardKinematicsMatchesReference) {
  for (int trial = 0; trial < 5; ++trial) {
    const VectorXd q = random_vector(nq, 1.2);
    forward_kinematics(model, data, q);
    const std::vector<RefPose<double>> ref = ref_poses<double>(q);
    for (int i = 0; i < model.num_bodies(); ++i) {
      EXPECT_LT((data.placement[i].rotation - ref[i].rotation).norm(), kIdentity);
      EXPECT_LT((data.placement[i].translation - ref[i].origin).norm(), kIdentity);
    }
    // The tool frame (on body 2) and a body-fixed point expressed through it.
    const Frame& tool = model.frame(model.frame_id("tool"));
    EXPECT_LT(
        (point_position(model, data, tool.body, tool.placement.translation) - ref[5].origin).norm(),
        kIdentity);
    // The base-frame position needs only the joint angles.
    const Vector3d point(0.1, -0.3, 0.2);
    const Vector3d in_base = point_position_in_base<double>(model, q.tail(4), 4, point);
    const Vector3d inertial = point_position(model, data, 4, point);
    EXPECT_LT((data.placement[0].act(in_base) - inertial).norm(), kIdentity);
  }
}

TEST_F(FloatingBase, PointJacobianMatchesFiniteDifferences) {
  const double h = 1e-6;
  for (int trial = 0; trial < 5; ++trial) {
    const VectorXd q = random_vector(nq, 1.2), qdot = random_vector(nq, 1.0);
    for (int body = 0; body < model.num_bodies(); ++body) {
      const Vector3d point(0.2, -0.1, 0.4);
      forward_kinematics(model, data, VectorXd(q + h * qdot));
      const Vector3d plus = point_position(model, data, body, point);
      forward_kinematics(model, data, VectorXd(q - h * qdot));
      const Vector3d minus = point_position(model, data, body, point);
      forward_kinematics(model, data, q);
      const VectorXd v = velocity_map(q) * qdot;
      const Vector3d predicted = point_jacobian(model, data, body, point) * v;
      EXPECT_LT((predicted - (plus - minus) / (2 * h)).norm(), 1e-7) << "body " << body;
    }
  }
}

TEST_F(FloatingBase, BodyVelocitiesMatchReference) {
  const VectorXd q = random_vector(nq, 1.2), qdot = random_vector(nq, 1.0);
  const VectorXd v = velocity_map(q) * qdot;
  EXPECT_NEAR(kinetic_energy(model, data, q, v), ref_energy(q, qdot), kIdentity * 100);
}

TEST_F(FloatingBase, MassMatrixIsTheHessianOfTheKineticEnergy) {
  for (int trial = 0; trial < 5; ++trial) {
    const VectorXd q = random_vector(nq, 1.2);
    const MatrixXd m = crba(model, data, q);
    EXPECT_LT((m - m.transpose()).norm(), kIdentity * m.norm());
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<MatrixXd>(m).eigenvalues().minCoeff(), 0.0);
    const MatrixXd a = velocity_map(q);
    const MatrixXd reference =
        hessian_of_quadratic(nq, [&](const VectorXd& rate) { return ref_energy(q, rate); });
    EXPECT_LT((a.transpose() * m * a - reference).norm(), kIdentity * reference.norm());
    // The base block depends only on the total mass, first moment and inertia: check the mass.
    EXPECT_NEAR(m(0, 0), model.total_mass(), 1e-12);
  }
}

TEST_F(FloatingBase, VelocityTermsFollowLagrangesEquations) {
  for (int trial = 0; trial < 3; ++trial) {
    const VectorXd q = random_vector(nq, 1.2), qdot = random_vector(nq, 1.0);
    const MatrixXd a = velocity_map(q);
    const VectorXd v = a * qdot;
    const double h = 1e-6;
    const VectorXd adot_qdot =
        (velocity_map(q + h * qdot) - velocity_map(q - h * qdot)) * qdot / (2 * h);
    const MatrixXd m = crba(model, data, q);
    const VectorXd c = nonlinear_effects(model, data, q, v);
    // In the rates qdot the equations read A^T (M (A qddot + Adot qdot) + c) = A^T tau.
    const VectorXd predicted = a.transpose() * (m * adot_qdot + c);
    const VectorXd reference = lagrange_bias(
        q, qdot, [](const VectorXd& at, const VectorXd& rate) { return ref_energy(at, rate); });
    EXPECT_LT((predicted - reference).norm(), kDifference * (1.0 + reference.norm()));
  }
}

TEST_F(FloatingBase, InverseAndForwardDynamicsAgreeWithMassMatrix) {
  for (int trial = 0; trial < 5; ++trial) {
    const VectorXd q = random_vector(nq, 1.2), v = random_vector(nq, 1.0),
                   acc = random_vector(nq, 1.0), tau = random_vector(nq, 5.0);
    const MatrixXd m = crba(model, data, q);
    const VectorXd c = nonlinear_effects(model, data, q, v);
    const VectorXd inverse = rnea(model, data, q, v, acc);
    EXPECT_LT((inverse - (m * acc + c)).norm(), kIdentity * (1.0 + inverse.norm()));
    const VectorXd ddq = forward_dynamics(model, data, q, v, tau);
    EXPECT_LT((m * ddq + c - tau).norm(), kIdentity * (1.0 + tau.norm() + c.norm()));
    EXPECT_LT((ddq - m.ldlt().solve(tau - c)).norm(), kIdentity * (1.0 + ddq.norm()));
  }
}

TEST_F(FloatingBase, MomentumIsTheMassMatrixTimesVelocity) {
  const VectorXd q = random_vector(nq, 1.2), v = random_vector(nq, 1.0);
  const MatrixXd m = crba(model, data, q);
  const Eigen::Matrix<double, 6, 1> base_momentum = m.topRows<6>() * v;  // base frame, at origin
  forward_kinematics(model, data, q);
  const SE3d base = data.placement[0];
  const Force<double> expected =
      base.act(Force<double>(base_momentum.head<3>(), base_momentum.tail<3>()));
  const Force<double> h = momentum(model, data, q, v);
  EXPECT_LT((h.to_vector() - expected.to_vector()).norm(),
            kIdentity * (1.0 + h.to_vector().norm()));
  EXPECT_NEAR(kinetic_energy(model, data, q, v), 0.5 * v.dot(m * v), kIdentity * v.dot(m * v));
}

// The reduced model against the reference energy with the centre of mass held at the origin.
double reduced_ref_energy(const VectorXd& x, const VectorXd& rate) {
  const int n = static_cast<int>(x.size());
  VectorXd q(3 + n), qdot(3 + n);
  q << 0, 0, 0, x;
  qdot << 0, 0, 0, rate;
  return ref_energy(q, qdot, true);
}

TEST_F(FloatingBase, ReducedModelIsTheCentredLagrangian) {
  const int n = 3 + model.num_joints();
  for (int trial = 0; trial < 3; ++trial) {
    const VectorXd x = random_vector(n, 1.0), xdot = random_vector(n, 1.0);
    free_floating_dynamics_terms(model, data, x.head(3), x.tail(n - 3), xdot.head(3),
                                 xdot.tail(n - 3));
    const MatrixXd m = data.reduced_mass_matrix;
    const VectorXd b = data.reduced_bias;
    EXPECT_EQ((m - m.transpose()).norm(), 0.0);
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<MatrixXd>(m).eigenvalues().minCoeff(), 0.0);
    const MatrixXd reference =
        hessian_of_quadratic(n, [&](const VectorXd& rate) { return reduced_ref_energy(x, rate); });
    EXPECT_LT((m - reference).norm(), kIdentity * reference.norm());
    const VectorXd lagrange = lagrange_bias(x, xdot, reduced_ref_energy);
    EXPECT_LT((b + lagrange).norm(), kDifference * (1.0 + lagrange.norm()));
  }
}

TEST_F(FloatingBase, ReducedModelEqualsFullModelWithZeroMomentum) {
  const int nj = model.num_joints();
  for (int trial = 0; trial < 5; ++trial) {
    const Vector3d phi = random_vector(3, 1.0), dphi = random_vector(3, 1.0);
    const VectorXd theta = random_vector(nj, 1.5), dtheta = random_vector(nj, 1.0),
                   u = random_vector(nj, 3.0);
    free_floating_state(model, data, phi, theta, dphi, dtheta);
    const VectorXd q = data.full_q, v = data.full_v;
    EXPECT_LT(center_of_mass(model, data, q).norm(), kIdentity);
    EXPECT_LT(momentum(model, data, q, v).linear.norm(), kIdentity);
    const VectorXd reduced =
        free_floating_forward_dynamics(model, data, phi, theta, dphi, dtheta, u);

    // The same motion in the whole floating system, translation included.
    VectorXd tau = VectorXd::Zero(nq);
    tau.tail(nj) = u;
    const VectorXd full = forward_dynamics(model, data, q, v, tau);
    const TaitBryanXyz<double> attitude(phi);
    const Vector3d omega = v.segment<3>(3);
    const Vector3d ddphi = attitude.angle_acceleration(dphi, omega, full.segment<3>(3));
    const double scale = 1.0 + full.norm();
    EXPECT_LT((reduced.head<3>() - ddphi).norm(), kIdentity * scale);
    EXPECT_LT((reduced.tail(nj) - full.tail(nj)).norm(), kIdentity * scale);

    // And the reduced matrices give the same accelerations.
    free_floating_dynamics_terms(model, data, phi, theta, dphi, dtheta);
    VectorXd rhs = data.reduced_bias;
    rhs.tail(nj) += u;
    EXPECT_LT((data.reduced_mass_matrix.ldlt().solve(rhs) - reduced).norm(), kIdentity * scale);
  }
}

TEST_F(FloatingBase, SizeChecksThrowWithMessage) {
  const VectorXd short_q = VectorXd::Zero(nq - 1), v = VectorXd::Zero(nq);
  try {
    crba(model, data, short_q);
    FAIL() << "no exception";
  } catch (const dcol::InputError& e) {
    EXPECT_EQ(std::string(e.what()), "check size of q: expected 10, got 9");
  }
  EXPECT_THROW(rnea(model, data, v, short_q, v), dcol::InputError);
  EXPECT_THROW(forward_dynamics(model, data, v, v, short_q), dcol::InputError);
  const VectorXd three = VectorXd::Zero(3), four = VectorXd::Zero(4);
  EXPECT_THROW(free_floating_forward_dynamics(model, data, three, three, three, four, four),
               dcol::InputError);
  EXPECT_THROW(free_floating_forward_dynamics(model, data, three, four, three, four, three),
               dcol::InputError);
}

TEST_F(FloatingBase, EvaluationAllocatesNothing) {
  const int nj = model.num_joints();
  const VectorXd q = random_vector(nq, 1.0), v = random_vector(nq, 1.0),
                 tau = random_vector(nq, 1.0);
  const VectorXd phi = random_vector(3, 1.0), theta = random_vector(nj, 1.0);
  using D2 = dcol::ad::Dual2<8>;
  Data<D2> data2(model);
  dcol::VectorX<D2> phi2(3), theta2(nj);
  for (int i = 0; i < 3; ++i) phi2[i] = D2(phi[i], i);
  for (int i = 0; i < nj; ++i) theta2[i] = D2(theta[i], 3 + i);
  g_allocations = 0;
  g_count_allocations = true;
  Eigen::internal::set_is_malloc_allowed(false);
  EXPECT_NO_THROW({
    forward_dynamics(model, data, q, v, tau);
    free_floating_forward_dynamics(model, data, phi, theta, phi, theta, theta);
    free_floating_dynamics_terms(model, data, phi, theta, phi, theta);
    free_floating_forward_dynamics(model, data2, phi2, theta2, phi2, theta2, theta2);
  });
  Eigen::internal::set_is_malloc_allowed(true);
  g_count_allocations = false;
  EXPECT_EQ(g_allocations.load(), 0);
}

TEST_F(FloatingBase, AutomaticDifferentiationGoesThrough) {
  // The derivative of the reduced accelerations in theta_1 by Dual<1> against central differences.
  const int nj = model.num_joints();
  const VectorXd phi = random_vector(3, 1.0), theta = random_vector(nj, 1.0),
                 dphi = random_vector(3, 1.0), dtheta = random_vector(nj, 1.0),
                 u = random_vector(nj, 2.0);
  Data<D1> ad(model);
  dcol::VectorX<D1> phi_d = phi.cast<D1>(), theta_d = theta.cast<D1>(), dphi_d = dphi.cast<D1>(),
                    dtheta_d = dtheta.cast<D1>(), u_d = u.cast<D1>();
  theta_d[1].d[0] = 1.0;
  const dcol::VectorX<D1> out =
      free_floating_forward_dynamics(model, ad, phi_d, theta_d, dphi_d, dtheta_d, u_d);
  const double h = 1e-6;
  VectorXd plus = theta, minus = theta;
  plus[1] += h;
  minus[1] -= h;
  const VectorXd fp = free_floating_forward_dynamics(model, data, phi, plus, dphi, dtheta, u);
  const VectorXd fm = free_floating_forward_dynamics(model, data, phi, minus, dphi, dtheta, u);
  const VectorXd fd = (fp - fm) / (2 * h);
  for (int i = 0; i < out.size(); ++i) EXPECT_NEAR(out[i].d[0], fd[i], 1e-6 * (1 + fd.norm()));
  // The tracer sees no dependence on phi1 (the rate matrix does not involve it).
  using dcol::ad::Tracer;
  Data<Tracer> tr(model);
  dcol::VectorX<Tracer> in(3 + 2 * nj + 3 + nj);
  for (int i = 0; i < in.size(); ++i) in[i] = Tracer(0.3 + 0.1 * i, i);
  const dcol::VectorX<Tracer> traced = free_floating_forward_dynamics(
      model, tr, in.segment(0, 3), in.segment(3, nj), in.segment(3 + nj, 3), in.segment(6 + nj, nj),
      in.segment(6 + 2 * nj, nj));
  for (int i = 0; i < traced.size(); ++i) EXPECT_FALSE(traced[i].deps[0]);
  EXPECT_TRUE(traced[0].deps[4]);
}

TEST(ThreadData, OnePerThreadAndSize) {
  const Model a = tree_model();
  Model b("base", solid_sphere_inertia(1.0, 1.0));
  Data<double>& first = thread_data<double>(a);
  EXPECT_EQ(&first, &thread_data<double>(a));
  EXPECT_TRUE(thread_data<double>(b).fits(b));
  EXPECT_FALSE(thread_data<double>(b).fits(a));
}

}  // namespace
