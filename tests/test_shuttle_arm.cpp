// The shuttle-arm-satellite model against specs/shuttle_arm.md, with an independent derivation
// written here from the spec's closed-form geometry (not from the multibody tree): body
// positions and orientations, velocities by forward-mode differentiation in time, the kinetic
// energy, the mass matrix as its Hessian in the rates (exact by polarization) and the velocity
// terms from Lagrange's equations by central differences.
//
// Tolerances, each relative to the size of the compared quantity:
// - reference values without differences: 1e-10 (round-off over the masses' 1e5 range);
// - central differences with h = 1e-5 (Lagrange) or h = 1e-6 (AD checks): 1e-6 (truncation
//   ~h^2, round-off ~1e-16/h, times the 1e5 spread of the masses for the Lagrange terms);
// - the 100 s simulations at rtol 1e-12: momenta below 1e-8 of the motion's momentum scale and
//   the energy balance to 1e-8 of the largest kinetic energy (global errors of a few thousand
//   steps at 1e-12 each), and the reduced and the whole-system runs agree to 1e-7.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "dcol/ad/dual.hpp"
#include "dcol/ad/function.hpp"
#include "dcol/core/error.hpp"
#include "dcol/models/shuttle_arm.hpp"
#include "dcol/multibody/algorithm/forward_dynamics.hpp"
#include "dcol/multibody/algorithm/momentum.hpp"
#include "dcol/sim/integrator.hpp"

namespace {

using dcol::VecIn;
using dcol::VecOut;
using dcol::models::ShuttleArm;
using dcol::models::ShuttleArmParameters;
using Eigen::Matrix3d;
using Eigen::MatrixXd;
using Eigen::Vector3d;
using Eigen::VectorXd;
using D1 = dcol::ad::Dual<1>;
using Vector6d = Eigen::Matrix<double, 6, 1>;
using Vector12d = Eigen::Matrix<double, 12, 1>;

const std::string kParameterFile = std::string(DCOL_DATA_DIR) + "/models/shuttle_arm.yaml";

// ---- The spec, written out independently -------------------------------------------------------

template <class S>
Eigen::Matrix<S, 3, 3> rotation_about(int axis, const S& angle) {
  using std::cos;
  using std::sin;
  Eigen::Matrix<S, 3, 3> r = Eigen::Matrix<S, 3, 3>::Identity();
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;
  r(i, i) = cos(angle);
  r(i, j) = -sin(angle);
  r(j, i) = sin(angle);
  r(j, j) = cos(angle);
  return r;
}

template <class S>
Eigen::Matrix<S, 3, 1> spec_satellite_centre(const Eigen::Matrix<S, 3, 1>& q) {
  using std::cos;
  using std::sin;
  const Eigen::Matrix<S, 3, 1> h(sin(q[0]), cos(q[0]), S(0.0));
  const Eigen::Matrix<S, 3, 1> e3(S(0.0), S(0.0), S(1.0));
  const Eigen::Matrix<S, 3, 1> d2 = cos(q[1]) * h + sin(q[1]) * e3;
  const Eigen::Matrix<S, 3, 1> d3 = cos(q[1] - q[2]) * h + sin(q[1] - q[2]) * e3;
  return Vector3d(0.71, 4.23, 0.30).cast<S>() + 0.6 * e3 + 7.12 * d2 + 9.12 * d3;
}

struct SpecBody {
  double mass;
  Matrix3d inertia;  // about the centre of mass, body axes
};

Matrix3d cylinder(double m, double r, double l, int axis) {
  Matrix3d i = Matrix3d::Identity() * m * (3 * r * r + l * l) / 12.0;
  i(axis, axis) = m * r * r / 2.0;
  return i;
}

std::vector<SpecBody> spec_bodies() {
  const double m = 104325, a = 8.0, b = 37.19, c = 6.5;
  Matrix3d shuttle = Vector3d(b * b + c * c, a * a + c * c, a * a + b * b).asDiagonal();
  shuttle *= m / 12.0;
  return {{m, shuttle},
          {18.9, cylinder(18.9, 0.2, 0.6, 2)},
          {200, cylinder(200, 0.2, 7.12, 1)},
          {200, cylinder(200, 0.2, 7.12, 1)},
          {2500, Matrix3d::Identity() * 0.4 * 2500 * 4.0}};
}

// Centre of mass and orientation of every body in frame S, from q.
template <class S>
void spec_geometry(const Eigen::Matrix<S, 3, 1>& q, std::vector<Eigen::Matrix<S, 3, 1>>& com,
                   std::vector<Eigen::Matrix<S, 3, 3>>& rot) {
  using std::cos;
  using std::sin;
  const Eigen::Matrix<S, 3, 1> pm = Vector3d(0.71, 4.23, 0.30).cast<S>();
  const Eigen::Matrix<S, 3, 1> e3(S(0.0), S(0.0), S(1.0));
  const Eigen::Matrix<S, 3, 1> h(sin(q[0]), cos(q[0]), S(0.0));
  const Eigen::Matrix<S, 3, 1> d2 = cos(q[1]) * h + sin(q[1]) * e3;
  const Eigen::Matrix<S, 3, 1> d3 = cos(q[1] - q[2]) * h + sin(q[1] - q[2]) * e3;
  com = {Eigen::Matrix<S, 3, 1>::Zero(), pm + 0.3 * e3, pm + 0.6 * e3 + 3.56 * d2,
         pm + 0.6 * e3 + 7.12 * d2 + 3.56 * d3, spec_satellite_centre(q)};
  const Eigen::Matrix<S, 3, 3> r1 = rotation_about(2, S(-q[0]));
  const Eigen::Matrix<S, 3, 3> r2 = r1 * rotation_about(0, q[1]);
  const Eigen::Matrix<S, 3, 3> r3 = r1 * rotation_about(0, S(q[1] - q[2]));
  rot = {Eigen::Matrix<S, 3, 3>::Identity(), r1, r2, r3, r3};
}

// Inertial positions, velocities, orientations and angular velocities of the bodies for state
// x = (phi, q, phi_dot, q_dot), with the system's centre of mass at the origin.
struct Motion {
  std::vector<Vector3d> position, velocity, omega;
  std::vector<Matrix3d> rotation;
};

Motion spec_motion(const Vector12d& x) {
  Eigen::Matrix<D1, 6, 1> s;
  for (int i = 0; i < 6; ++i) {
    s[i] = D1(x[i]);
    s[i].d[0] = x[6 + i];
  }
  const Eigen::Matrix<D1, 3, 1> phi = s.head<3>(), q = s.tail<3>();
  const Eigen::Matrix<D1, 3, 3> r_is =
      rotation_about(0, phi[0]) * rotation_about(1, phi[1]) * rotation_about(2, phi[2]);
  std::vector<Eigen::Matrix<D1, 3, 1>> com;
  std::vector<Eigen::Matrix<D1, 3, 3>> rot;
  spec_geometry(q, com, rot);
  const std::vector<SpecBody> bodies = spec_bodies();
  Eigen::Matrix<D1, 3, 1> centre = Eigen::Matrix<D1, 3, 1>::Zero();
  double total = 0;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    centre += com[i] * bodies[i].mass;
    total += bodies[i].mass;
  }
  centre = centre / total;
  Motion out;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const Eigen::Matrix<D1, 3, 1> p = r_is * Eigen::Matrix<D1, 3, 1>(com[i] - centre);
    const Eigen::Matrix<D1, 3, 3> r = r_is * rot[i];
    Vector3d pv, vv;
    Matrix3d rv, dr;
    for (int k = 0; k < 3; ++k) {
      pv[k] = p[k].v;
      vv[k] = p[k].d[0];
      for (int l = 0; l < 3; ++l) {
        rv(k, l) = r(k, l).v;
        dr(k, l) = r(k, l).d[0];
      }
    }
    const Matrix3d w = dr * rv.transpose();
    out.position.push_back(pv);
    out.velocity.push_back(vv);
    out.rotation.push_back(rv);
    out.omega.push_back(Vector3d(w(2, 1), w(0, 2), w(1, 0)));
  }
  return out;
}

double spec_energy(const Vector12d& x) {
  const Motion m = spec_motion(x);
  const std::vector<SpecBody> bodies = spec_bodies();
  double energy = 0;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const Matrix3d inertia = m.rotation[i] * bodies[i].inertia * m.rotation[i].transpose();
    energy += 0.5 * bodies[i].mass * m.velocity[i].squaredNorm() +
              0.5 * m.omega[i].dot(inertia * m.omega[i]);
  }
  return energy;
}

struct Momenta {
  Vector3d linear, angular;  // angular about the centre of mass (the origin)
  double linear_scale, angular_scale;
};

Momenta spec_momenta(const Vector12d& x) {
  const Motion m = spec_motion(x);
  const std::vector<SpecBody> bodies = spec_bodies();
  Momenta out{Vector3d::Zero(), Vector3d::Zero(), 0.0, 0.0};
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    const Vector3d p = bodies[i].mass * m.velocity[i];
    const Vector3d spin =
        m.rotation[i] * bodies[i].inertia * m.rotation[i].transpose() * m.omega[i];
    out.linear += p;
    out.angular += m.position[i].cross(p) + spin;
    out.linear_scale += p.norm();
    out.angular_scale += m.position[i].norm() * p.norm() + spin.norm();
  }
  return out;
}

Vector12d with_rates(const Vector6d& config, const Vector6d& rates) {
  Vector12d x;
  x << config, rates;
  return x;
}

Eigen::Matrix<double, 6, 6> spec_mass_matrix(const Vector6d& config) {
  Eigen::Matrix<double, 6, 6> m;
  auto energy = [&](const Vector6d& rate) { return spec_energy(with_rates(config, rate)); };
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) {
      const Vector6d ei = Vector6d::Unit(i), ej = Vector6d::Unit(j);
      m(i, j) = energy(ei + ej) - energy(ei) - energy(ej);
    }
  }
  return 0.5 * (m + m.transpose());
}

// Lagrange: M xddot = -(Mdot xdot - dT/dx) + Q, so b = dT/dx - Mdot xdot.
Vector6d spec_bias(const Vector12d& x) {
  const double h = 1e-5;
  const Vector6d config = x.head<6>(), rate = x.tail<6>();
  Vector6d b =
      -(spec_mass_matrix(config + h * rate) - spec_mass_matrix(config - h * rate)) * rate / (2 * h);
  for (int k = 0; k < 6; ++k) {
    const Vector6d e = Vector6d::Unit(k) * h;
    b[k] +=
        (spec_energy(with_rates(config + e, rate)) - spec_energy(with_rates(config - e, rate))) /
        (2 * h);
  }
  return b;
}

// The spec's Delta(W, p) with W = {2.3 < x1 < 2.5, x3 < 0.3} and r = 2.
double wall_distance(const Vector3d& p) {
  const double lo = 2.3, hi = 2.5, top = 0.3, r = 2.0;
  const bool inside = p[0] > lo && p[0] < hi && p[2] < top;
  if (inside) return -std::min({p[0] - lo, hi - p[0], top - p[2]}) - r;
  const double dx = std::max({lo - p[0], 0.0, p[0] - hi});
  const double dz = std::max(p[2] - top, 0.0);
  return std::hypot(dx, dz) - r;
}

std::mt19937 rng(77);
double uniform(double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

Vector12d random_state(double rate_scale = 0.05) {
  Vector12d x;
  for (int i = 0; i < 3; ++i) x[i] = uniform(-0.3, 0.3);
  x[3] = uniform(-1.6, 1.6);
  x[4] = uniform(-0.1, 1.6);
  x[5] = uniform(0.3, 2.8);
  for (int i = 6; i < 12; ++i) x[i] = uniform(-rate_scale, rate_scale);
  return x;
}

Vector12d dynamics(const ShuttleArm& arm, const Vector12d& x, const Vector3d& u) {
  Vector12d dx;
  const VecIn<double> xin(x.data(), 12), uin(u.data(), 3), p(nullptr, 0);
  VecOut<double> out(dx.data(), 12);
  arm(xin, uin, p, 0.0, out);
  return dx;
}

// ---- Parameters ---------------------------------------------------------------------------------

TEST(ShuttleArmParameters, FileEqualsDefaults) {
  const ShuttleArmParameters loaded = dcol::models::load_shuttle_arm_parameters(kParameterFile);
  EXPECT_TRUE(loaded == ShuttleArmParameters());
  ShuttleArmParameters changed;
  changed.links[1].length = 7.0;
  EXPECT_FALSE(loaded == changed);
}

TEST(ShuttleArmParameters, SpecNumbers) {
  const ShuttleArmParameters p;
  namespace c = dcol::models::shuttle_arm;
  EXPECT_EQ(c::kTorqueBound, 725.0);
  EXPECT_EQ(p.torque_bound, 725.0);
  EXPECT_EQ(p.joint_lower, Vector3d(-1.6, -0.1, 0.3));
  EXPECT_EQ(p.joint_upper, Vector3d(1.6, 1.6, 2.8));
  EXPECT_EQ(p.q_initial, Vector3d(0.9, 0.4683, 1.9));
  EXPECT_EQ(p.q_final, Vector3d(0.0, 0.994, 1.153));
  EXPECT_EQ(p.table1_q3_initial.size(), 11u);
  EXPECT_EQ(p.table1_q3_initial.front(), 2.205);
  EXPECT_EQ(p.table1_q3_initial.back(), 1.900);
  // The mount point is "about 4.3 m" from the shuttle's centre of gravity.
  EXPECT_NEAR(p.mount_point.norm(), p.mount_distance, 0.005);
}

void expect_load_error(const std::string& text, const std::string& needle) {
  const std::string path = testing::TempDir() + "shuttle_arm_broken.yaml";
  std::ofstream(path) << text;
  try {
    dcol::models::load_shuttle_arm_parameters(path);
    ADD_FAILURE() << "no error for: " << needle;
  } catch (const dcol::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
}

TEST(ShuttleArmParameters, LoadErrorsNameFileLineAndField) {
  std::ifstream in(kParameterFile);
  const std::string good((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto replace = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    const auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return s.replace(at, from.size(), to);
  };
  expect_load_error(replace("torque_bound: 725", "torque_bound: lots"), "torque_bound");
  expect_load_error(replace("  x3_max: 0.3", "  x3_mx: 0.3"), "wall.x3_mx: unknown field");
  expect_load_error(replace("  q_final: [0.0, 0.994, 1.153]", "  q_final: [0.0, 0.994]"),
                    "boundary.q_final: expected 3 numbers");
  expect_load_error(replace("  offset: 2.0", "  #"), "satellite.offset: missing field");
  expect_load_error(replace("torque_bound: 725", "torque_bound: lots"), ":");
  EXPECT_THROW(dcol::models::load_shuttle_arm_parameters("/nonexistent/shuttle.yaml"),
               dcol::InputError);
}

// ---- Geometry
// -------------------------------------------------------------------------------------

TEST(ShuttleArm, SatelliteCentreIsTheSpecsClosedForm) {
  const ShuttleArm arm;
  for (int trial = 0; trial < 20; ++trial) {
    const Vector3d q(uniform(-3, 3), uniform(-3, 3), uniform(-3, 3));
    EXPECT_LT((arm.satellite_centre(q) - spec_satellite_centre(q)).norm(), 1e-12);
  }
  // At q = 0 links 2 and 3 point along +e2.
  EXPECT_LT((arm.satellite_centre(Vector3d::Zero()) - Vector3d(0.71, 4.23 + 16.24, 0.9)).norm(),
            1e-12);
  // Through a state vector segment and with an AD scalar.
  const Vector12d x = random_state();
  EXPECT_LT(
      (arm.satellite_centre(x.segment<3>(3)) - spec_satellite_centre(Vector3d(x.segment<3>(3))))
          .norm(),
      1e-12);
  Eigen::Matrix<D1, 3, 1> qd(D1(0.3), D1(0.5), D1(1.2));
  qd[2].d[0] = 1.0;
  const auto pd = arm.satellite_centre(qd);
  const double h = 1e-6;
  const Vector3d dp = (spec_satellite_centre(Vector3d(0.3, 0.5, 1.2 + h)) -
                       spec_satellite_centre(Vector3d(0.3, 0.5, 1.2 - h))) /
                      (2 * h);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(pd[k].d[0], dp[k], 1e-8);
}

TEST(ShuttleArm, InitialSatelliteTouchesTheWallAndTheStraightPathHitsIt) {
  const ShuttleArm arm;
  const ShuttleArmParameters& p = arm.parameters();
  Vector3d q0 = p.q_initial;
  q0[2] = 2.205;
  const double delta = wall_distance(arm.satellite_centre(q0));
  EXPECT_LT(std::abs(delta), 0.01) << delta;
  // The first three rows of Table 1 all start just off the wall: the spec's 0.007 to 0.03 m
  // (to the 5e-4 m of its rounding).
  for (double q3 : {2.205, 2.204, 2.202}) {
    q0[2] = q3;
    const double d = wall_distance(arm.satellite_centre(q0));
    EXPECT_GT(d, p.table1_wall_distance[0] - 5e-4) << q3;
    EXPECT_LT(d, p.table1_wall_distance[1] + 5e-4) << q3;
  }
  // The straight joint-space path from q(0) to q(tf) runs through the wall.
  q0[2] = 2.205;
  double deepest = 1e9;
  for (int k = 0; k <= 1000; ++k) {
    const Vector3d q = q0 + (p.q_final - q0) * (k / 1000.0);
    deepest = std::min(deepest, wall_distance(arm.satellite_centre(q)));
  }
  EXPECT_LT(deepest, -0.1);
}

// ---- Dynamics
// ------------------------------------------------------------------------------------

TEST(ShuttleArm, MassMatrixIsSymmetricPositiveDefinite) {
  const ShuttleArm arm;
  for (int trial = 0; trial < 50; ++trial) {
    const Vector12d x = random_state();
    const Eigen::Matrix<double, 6, 6> m = arm.mass_matrix(x);
    EXPECT_EQ((m - m.transpose()).norm(), 0.0);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eigen(m);
    EXPECT_GT(eigen.eigenvalues().minCoeff(), 0.0);
  }
}

TEST(ShuttleArm, MassMatrixAndBiasMatchTheSpecsLagrangian) {
  const ShuttleArm arm;
  for (int trial = 0; trial < 5; ++trial) {
    const Vector12d x = random_state(0.1);
    const Eigen::Matrix<double, 6, 6> reference = spec_mass_matrix(x.head<6>());
    EXPECT_LT((arm.mass_matrix(x) - reference).norm(), 1e-10 * reference.norm());
    const Vector6d b = spec_bias(x);
    const Vector6d scale = reference * x.tail<6>().cwiseAbs() * x.tail<6>().norm();
    EXPECT_LT((arm.bias(x) - b).norm(), 1e-6 * scale.norm()) << arm.bias(x).transpose() << "\n"
                                                             << b.transpose();
    EXPECT_NEAR(arm.kinetic_energy(x), spec_energy(x), 1e-10 * spec_energy(x));
  }
}

TEST(ShuttleArm, DynamicsSolvesTheEquationsOfMotion) {
  const ShuttleArm arm;
  for (int trial = 0; trial < 10; ++trial) {
    const Vector12d x = random_state(0.1);
    const Vector3d u(uniform(-725, 725), uniform(-725, 725), uniform(-725, 725));
    const Vector12d dx = dynamics(arm, x, u);
    EXPECT_EQ(dx.head<6>(), x.tail<6>());
    Vector6d rhs = arm.bias(x);
    rhs.tail<3>() += u;
    const Vector6d residual = arm.mass_matrix(x) * dx.tail<6>() - rhs;
    EXPECT_LT(residual.norm(), 1e-10 * rhs.norm());
  }
}

TEST(ShuttleArm, ReducedModelEqualsWholeFloatingSystemWithZeroMomentum) {
  const ShuttleArm arm;
  const dcol::multibody::Model& model = arm.model();
  dcol::multibody::Data<double> data(model);
  for (int trial = 0; trial < 10; ++trial) {
    const Vector12d x = random_state(0.1);
    const Vector3d u(uniform(-725, 725), uniform(-725, 725), uniform(-725, 725));
    const Eigen::Matrix<double, 18, 1> full = arm.full_state(x);
    const VectorXd q = full.head<9>(), v = full.tail<9>();
    // The state the reduced one stands for: centre of mass at rest at the origin.
    EXPECT_LT(dcol::multibody::center_of_mass(model, data, q).norm(), 1e-12);
    EXPECT_LT(dcol::multibody::momentum(model, data, q, v).linear.norm(), 1e-9);
    VectorXd tau = VectorXd::Zero(9);
    tau.tail<3>() = u;
    const VectorXd a = dcol::multibody::forward_dynamics(model, data, q, v, tau);
    const dcol::multibody::TaitBryanXyz<double> attitude(Vector3d(x.head<3>()));
    const Vector3d ddphi = attitude.angle_acceleration(Vector3d(x.segment<3>(6)),
                                                       Vector3d(v.segment<3>(3)), a.segment<3>(3));
    const Vector12d dx = dynamics(arm, x, u);
    const double scale = dx.tail<6>().norm();
    EXPECT_LT((dx.segment<3>(6) - ddphi).norm(), 1e-10 * scale);
    EXPECT_LT((dx.tail<3>() - a.tail<3>()).norm(), 1e-10 * scale);
  }
}

TEST(ShuttleArm, FunctorChecksSizes) {
  const ShuttleArm arm;
  Vector12d x = Vector12d::Zero(), dx;
  const Vector3d u = Vector3d::Zero();
  const VecIn<double> short_x(x.data(), 11), xin(x.data(), 12), uin(u.data(), 3), p(nullptr, 0);
  VecOut<double> out(dx.data(), 12);
  EXPECT_THROW(arm(short_x, uin, p, 0.0, out), dcol::InputError);
  const VecIn<double> short_u(u.data(), 2);
  EXPECT_THROW(arm(xin, short_u, p, 0.0, out), dcol::InputError);
  EXPECT_THROW(arm.mass_matrix(Eigen::VectorXd::Zero(5)), dcol::InputError);
}

TEST(ShuttleArm, ConcurrentEvaluationFromThreads) {
  // Each thread has its own scratch (multibody::thread_data), so results do not interfere.
  const ShuttleArm arm;
  std::vector<Vector12d> states;
  for (int k = 0; k < 64; ++k) states.push_back(random_state(0.1));
  const Vector3d u(100.0, -200.0, 300.0);
  std::vector<Vector12d> serial;
  for (const Vector12d& x : states) serial.push_back(dynamics(arm, x, u));
  std::vector<Vector12d> first(states.size()), second(states.size());
  auto work = [&](std::vector<Vector12d>& out) {
    for (int repeat = 0; repeat < 20; ++repeat) {
      for (std::size_t k = 0; k < states.size(); ++k) out[k] = dynamics(arm, states[k], u);
    }
  };
  std::thread a(work, std::ref(first)), b(work, std::ref(second));
  a.join();
  b.join();
  for (std::size_t k = 0; k < states.size(); ++k) {
    EXPECT_EQ(first[k], serial[k]);
    EXPECT_EQ(second[k], serial[k]);
  }
}

// ---- Derivatives through automatic differentiation
// ------------------------------------------------

// The optimal-control layer's point layout: z = [x (12), u (3), t].
struct PointFunction {
  // Only the model's own capacity is compiled for the duals (a build-time saving).
  static constexpr int kAdCapacity = ShuttleArm::kAdCapacity;
  ShuttleArm arm;
  template <class T>
  void operator()(const VecIn<T>& z, VecOut<T>& out) const {
    const VecIn<T> x(z.data(), 12), u(z.data() + 12, 3), p(z.data() + 15, 0);
    arm(x, u, p, z[15], out);
  }
};

VectorXd eval_point(const dcol::ad::VectorFunction& f, dcol::ad::VectorFunction::Workspace& ws,
                    const VectorXd& z) {
  VectorXd out(12);
  f.eval(ws, z.data(), out.data());
  return out;
}

TEST(ShuttleArm, AdJacobianAndHessianMatchFiniteDifferences) {
  const auto f = dcol::ad::make_ad_function("shuttle_arm", 16, 12, PointFunction{ShuttleArm()});
  auto ws = f.make_workspace();
  for (const auto& e : f.jacobian_pattern()) {
    EXPECT_NE(e.col, 0) << "phi1 does not enter the dynamics";
    EXPECT_NE(e.col, 15) << "t does not enter the dynamics";
  }
  for (const auto& e : f.hessian_pattern()) {
    EXPECT_TRUE(e.row != 0 && e.col != 0 && e.row != 15 && e.col != 15);
    EXPECT_FALSE(e.row >= 12 && e.col >= 12) << "the dynamics are affine in u";
  }
  for (int trial = 0; trial < 3; ++trial) {
    VectorXd z(16);
    z << random_state(0.1), uniform(-725, 725), uniform(-725, 725), uniform(-725, 725), 3.0;
    VectorXd out(12), jac(f.jacobian_pattern().size());
    f.jacobian(ws, z.data(), out.data(), jac.data());
    EXPECT_LT((out - eval_point(f, ws, z)).norm(), 1e-14 * (1 + out.norm()));
    MatrixXd dense = MatrixXd::Zero(12, 16);
    for (Eigen::Index k = 0; k < jac.size(); ++k) {
      dense(f.jacobian_pattern()[k].row, f.jacobian_pattern()[k].col) = jac[k];
    }
    // Central differences with steps scaled to each input.
    MatrixXd fd(12, 16);
    for (int j = 0; j < 16; ++j) {
      const double h = 1e-6 * std::max(1.0, std::abs(z[j]));
      VectorXd zp = z, zm = z;
      zp[j] += h;
      zm[j] -= h;
      fd.col(j) = (eval_point(f, ws, zp) - eval_point(f, ws, zm)) / (2 * h);
    }
    for (int j = 0; j < 16; ++j) {
      const double scale = 1e-6 * (1.0 + fd.col(j).norm());
      EXPECT_LT((dense.col(j) - fd.col(j)).norm(), scale) << "column " << j;
    }
    // Hessian of lambda^T f against differences of the exact gradient.
    VectorXd lambda(12);
    for (int i = 0; i < 12; ++i) lambda[i] = uniform(-1, 1);
    VectorXd hess(f.hessian_pattern().size());
    f.hessian(ws, z.data(), lambda.data(), hess.data());
    MatrixXd h_ad = MatrixXd::Zero(16, 16);
    for (Eigen::Index k = 0; k < hess.size(); ++k) {
      const auto& e = f.hessian_pattern()[k];
      h_ad(e.row, e.col) = h_ad(e.col, e.row) = hess[k];
    }
    auto gradient = [&](const VectorXd& at) {
      VectorXd o(12), values(jac.size());
      f.jacobian(ws, at.data(), o.data(), values.data());
      VectorXd g = VectorXd::Zero(16);
      for (Eigen::Index k = 0; k < values.size(); ++k) {
        const auto& e = f.jacobian_pattern()[k];
        g[e.col] += lambda[e.row] * values[k];
      }
      return g;
    };
    MatrixXd h_fd(16, 16);
    for (int j = 0; j < 16; ++j) {
      const double h = 1e-6 * std::max(1.0, std::abs(z[j]));
      VectorXd zp = z, zm = z;
      zp[j] += h;
      zm[j] -= h;
      h_fd.col(j) = (gradient(zp) - gradient(zm)) / (2 * h);
    }
    EXPECT_LT((h_ad - h_fd).norm(), 1e-6 * (1.0 + h_fd.norm())) << (h_ad - h_fd).norm();
  }
}

// ---- Conservation over 100 s
// ------------------------------------------------------------------------

// Bounded smooth torques: sums of three sinusoids per joint, |u_i| <= 725.
struct Torques {
  double amplitude[3][3], frequency[3][3], phase[3][3];
  explicit Torques(unsigned seed) {
    std::mt19937 g(seed);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    for (int i = 0; i < 3; ++i) {
      double sum = 0;
      for (int k = 0; k < 3; ++k) {
        amplitude[i][k] = u01(g);
        sum += amplitude[i][k];
        frequency[i][k] = 2 * M_PI / (10.0 + 40.0 * u01(g));
        phase[i][k] = 2 * M_PI * u01(g);
      }
      for (int k = 0; k < 3; ++k) amplitude[i][k] *= 725.0 / sum;
    }
  }
  Vector3d operator()(double t) const {
    Vector3d u = Vector3d::Zero();
    for (int i = 0; i < 3; ++i) {
      for (int k = 0; k < 3; ++k)
        u[i] += amplitude[i][k] * std::sin(frequency[i][k] * t + phase[i][k]);
    }
    return u;
  }
};

TEST(ShuttleArm, MomentumAndEnergyOverOneHundredSeconds) {
  const ShuttleArm arm;
  const Torques torques(5);
  // State (x, W): W the work of the joint torques, W' = u . q_dot.
  auto rhs = [&](double t, const VecIn<double>& s, VecOut<double>& ds) {
    const Vector12d x = s.head<12>();
    const Vector3d u = torques(t);
    ds.head<12>() = dynamics(arm, x, u);
    ds[12] = u.dot(x.tail<3>());
  };
  dcol::sim::IntegratorOptions options;
  options.relative_tolerance = 1e-12;
  options.absolute_tolerance = 1e-14;
  for (int k = 0; k <= 200; ++k) options.output_times.push_back(0.5 * k);
  VectorXd s0 = VectorXd::Zero(13);
  s0.segment<3>(3) = arm.parameters().q_initial;
  const auto run = dcol::sim::integrate(rhs, s0, 0.0, 100.0, options);
  ASSERT_EQ(run.status, dcol::sim::IntegrationStatus::kSuccess);

  double linear = 0, angular = 0, linear_scale = 0, angular_scale = 0, energy_error = 0,
         energy_scale = 0, library_linear = 0, library_angular = 0;
  for (int k = 0; k < run.states.cols(); ++k) {
    const Vector12d x = run.states.col(k).head<12>();
    const Momenta m = spec_momenta(x);
    linear = std::max(linear, m.linear.norm());
    angular = std::max(angular, m.angular.norm());
    linear_scale = std::max(linear_scale, m.linear_scale);
    angular_scale = std::max(angular_scale, m.angular_scale);
    library_linear = std::max(library_linear, arm.linear_momentum(x).norm());
    library_angular = std::max(library_angular, (arm.angular_momentum(x) - m.angular).norm());
    const double energy = spec_energy(x);
    energy_scale = std::max(energy_scale, energy);
    energy_error = std::max(energy_error, std::abs(energy - run.states(12, k)));
  }
  // The motion is substantial: the arm turns and the shuttle reacts.
  const Vector12d final_state = run.states.col(run.states.cols() - 1).head<12>();
  EXPECT_GT((final_state.segment<3>(3) - arm.parameters().q_initial).norm(), 0.5);
  EXPECT_GT(final_state.head<3>().norm(), 1e-3);
  // In the reduced run the linear momentum vanishes by construction (the centre of mass is held
  // at the origin); the whole-system run below is the real test of it.
  EXPECT_LT(linear, 1e-8 * linear_scale);
  EXPECT_LT(angular, 1e-8 * angular_scale) << angular << " of " << angular_scale;
  EXPECT_LT(library_linear, 1e-8 * linear_scale);
  EXPECT_LT(library_angular, 1e-8 * angular_scale);
  EXPECT_LT(energy_error, 1e-8 * energy_scale) << energy_error << " of " << energy_scale;

  // The whole floating system, shuttle translation integrated as coordinates, from the same rest
  // state: its linear momentum stays zero and it follows the reduced run.
  const dcol::multibody::Model& model = arm.model();
  dcol::multibody::Data<double> data(model);
  auto full_rhs = [&](double t, const VecIn<double>& s, VecOut<double>& ds) {
    const VectorXd q = s.head<9>(), v = s.tail<9>();
    VectorXd tau = VectorXd::Zero(9);
    tau.tail<3>() = torques(t);
    const dcol::multibody::TaitBryanXyz<double> attitude(Vector3d(q.segment<3>(3)));
    ds.head<3>() = attitude.rotation() * v.head<3>();
    ds.segment<3>(3) = attitude.solve(Vector3d(v.segment<3>(3)));
    ds.segment<3>(6) = v.tail<3>();
    ds.tail<9>() = dcol::multibody::forward_dynamics(model, data, q, v, tau);
  };
  const Eigen::Matrix<double, 18, 1> start = arm.full_state(s0.head<12>());
  const auto full = dcol::sim::integrate(full_rhs, start, 0.0, 100.0, options);
  ASSERT_EQ(full.status, dcol::sim::IntegrationStatus::kSuccess);
  double full_linear = 0, full_com = 0, deviation = 0;
  for (int k = 0; k < full.states.cols(); ++k) {
    const VectorXd q = full.states.col(k).head<9>(), v = full.states.col(k).tail<9>();
    full_linear = std::max(full_linear, dcol::multibody::momentum(model, data, q, v).linear.norm());
    full_com = std::max(full_com, dcol::multibody::center_of_mass(model, data, q).norm());
    Vector6d reduced = run.states.col(k).head<6>();
    deviation = std::max(deviation, (q.tail<6>() - reduced).norm());
  }
  EXPECT_LT(full_linear, 1e-8 * linear_scale);
  EXPECT_LT(full_com, 1e-8);
  EXPECT_LT(deviation, 1e-7);
}

}  // namespace
