// BodyDistance (geometry/body_distance.hpp): distances between shapes on the shuttle-arm model's
// bodies, their configuration gradients and Hessians, and the path-constraint function.
//
// Oracles: the spec's closed-form kinematics (specs/shuttle_arm.md) with the analytic distances of
// geometry/ (values, 1e-9); FCL's own signed distance (other routes, 1e-6); central differences
// with step 1e-6 for gradients (1e-6 relative on the exact routes, 1e-4 on FCL's GJK routes, whose
// normals are accurate to about 1e-6 at GJK tolerance 1e-12) and for Hessians from the exact
// gradients (1e-5 relative).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <Eigen/Geometry>

#include "dcol/core/error.hpp"
#include "dcol/geometry/body_distance.hpp"
#include "dcol/geometry/box.hpp"
#include "dcol/geometry/capsule_box_distance.hpp"
#include "dcol/geometry/fcl_distance.hpp"
#include "dcol/geometry/point_box_distance.hpp"
#include "dcol/models/shuttle_arm.hpp"
#include "dcol/models/shuttle_hull.hpp"

namespace {

using dcol::MatrixXd;
using dcol::VectorXd;
using dcol::geometry::BodyDistance;
using dcol::geometry::BodyDistanceOptions;
using dcol::geometry::BodyShape;
using dcol::geometry::BodyShapePair;
using dcol::geometry::ConfigurationMap;
using dcol::geometry::DistanceHessian;
using dcol::geometry::DistanceRoute;
using dcol::geometry::kWorldBody;
using dcol::geometry::PairDistance;
using dcol::models::ShuttleArm;
using Eigen::Isometry3d;
using Eigen::Vector3d;

const ShuttleArm& shuttle() {
  static const ShuttleArm arm;
  return arm;
}

Vector3d random_joints(std::mt19937& rng) {
  const dcol::models::ShuttleArmParameters& p = shuttle().parameters();
  Vector3d q;
  for (int i = 0; i < 3; ++i) {
    q[i] = std::uniform_real_distribution<double>(p.joint_lower[i], p.joint_upper[i])(rng);
  }
  return q;
}

// The model's configuration with the shuttle at rest at the origin of S.
VectorXd configuration(const Vector3d& theta) {
  VectorXd q = VectorXd::Zero(9);
  q.tail<3>() = theta;
  return q;
}

// A floating configuration: base position, angles and joints all random.
VectorXd floating_configuration(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  VectorXd q(9);
  q << u(rng), u(rng), u(rng), 0.4 * u(rng), 0.4 * u(rng), 0.4 * u(rng), random_joints(rng);
  return q;
}

Isometry3d pose(const Vector3d& t, const Eigen::AngleAxisd& r = Eigen::AngleAxisd::Identity()) {
  Isometry3d x = Isometry3d::Identity();
  x.linear() = r.toRotationMatrix();
  x.translation() = t;
  return x;
}

// The spec's closed form in S: joint 2, elbow, link 3's tip and the satellite centre.
struct ArmPoints {
  Vector3d shoulder, elbow, tip, satellite;
};
ArmPoints closed_form(const Vector3d& q) {
  const Vector3d h(std::sin(q[0]), std::cos(q[0]), 0.0), e3 = Vector3d::UnitZ();
  const Vector3d d2 = std::cos(q[1]) * h + std::sin(q[1]) * e3;
  const Vector3d d3 = std::cos(q[1] - q[2]) * h + std::sin(q[1] - q[2]) * e3;
  ArmPoints p;
  p.shoulder = Vector3d(0.71, 4.23, 0.30) + 0.6 * e3;
  p.elbow = p.shoulder + 7.12 * d2;
  p.tip = p.elbow + 7.12 * d3;
  p.satellite = p.elbow + 9.12 * d3;
  return p;
}

dcol::models::ShuttleHullOptions no_margins(DistanceHessian hessian = DistanceHessian::kExact) {
  dcol::models::ShuttleHullOptions options;
  options.link_margin = 0.0;
  options.hessian = hessian;
  return options;
}

// Central differences of pair k's value along every configuration entry.
VectorXd difference_gradient(const BodyDistance& d, BodyDistance::Workspace& ws, const VectorXd& q,
                             int k, double h = 1e-6) {
  VectorXd g(q.size());
  for (int i = 0; i < q.size(); ++i) {
    VectorXd qp = q, qm = q;
    qp[i] += h;
    qm[i] -= h;
    g[i] = (d.evaluate(ws, qp, k).value - d.evaluate(ws, qm, k).value) / (2.0 * h);
  }
  return g;
}

// Central differences of pair k's gradient: a Hessian.
MatrixXd difference_hessian(const BodyDistance& d, BodyDistance::Workspace& ws, const VectorXd& q,
                            int k, double h = 1e-6) {
  MatrixXd hess(q.size(), q.size());
  VectorXd gp, gm;
  for (int i = 0; i < q.size(); ++i) {
    VectorXd qp = q, qm = q;
    qp[i] += h;
    qm[i] -= h;
    d.evaluate(ws, qp, k, &gp);
    d.evaluate(ws, qm, k, &gm);
    hess.col(i) = (gp - gm) / (2.0 * h);
  }
  return hess;
}

double relative_error(const VectorXd& a, const VectorXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}
double relative_error(const MatrixXd& a, const MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

// Every route on the shuttle's bodies, with shapes on the inertial frame so that the base
// coordinates take part. Body indices: 0 shuttle, 1..3 links 1..3.
std::vector<BodyShapePair> every_route_pairs() {
  const Isometry3d satellite = pose(shuttle().satellite_point());
  const Eigen::AngleAxisd tilt(0.4, Vector3d(1, 2, 3).normalized());
  const Eigen::AngleAxisd along_y(-M_PI / 2, Vector3d::UnitX());  // z to +y: along the links
  const std::vector<Vector3d> wedge = {{0, 0, 0}, {4.8, 0, 0}, {0, 3.2, 0}, {0.8, 1.2, 3.6}};
  const std::vector<std::vector<int>> wedge_faces = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  std::vector<BodyShapePair> pairs;
  // Analytic.
  pairs.push_back({"sphere-sphere", BodyShape::sphere(kWorldBody, pose({5, 9, -3}), 2.5),
                   BodyShape::sphere(3, satellite, 2.0), 0.0});
  pairs.push_back({"sphere-box", BodyShape::sphere(3, satellite, 2.0),
                   BodyShape::box(kWorldBody, pose({4, 8, -2}, tilt), {2.0, 3.0, 1.5}), 0.1});
  pairs.push_back({"box-capsule", BodyShape::box(0, pose({0, 0, -3}), {2.5, 18, 3.2}),
                   BodyShape::capsule(3, pose({0, 3.56, 0}, along_y), 0.2, 7.12), 0.0});
  pairs.push_back({"capsule-box", BodyShape::capsule(2, pose({0, 3.56, 0}, along_y), 0.2, 7.12),
                   BodyShape::box(kWorldBody, pose({3, 7, 3}, tilt), {1.5, 1.0, 2.0}), 0.0});
  // Polytopes: the separating-axis test, GJK when separated.
  pairs.push_back({"box-box", BodyShape::box(3, pose({0, 6, 0}, tilt), {0.8, 1.5, 0.6}),
                   BodyShape::box(kWorldBody, pose({4, 9, -3}), {2.0, 2.0, 2.0}), 0.0});
  pairs.push_back({"mesh-box",
                   BodyShape::convex_mesh(kWorldBody, pose({3, 8, -4}), wedge, wedge_faces),
                   BodyShape::box(3, pose({0, 7, 0}), {0.7, 1.2, 0.9}), 0.0});
  // FCL.
  pairs.push_back({"capsule-capsule", BodyShape::capsule(kWorldBody, pose({5, 6, -2}), 1.0, 8.0),
                   BodyShape::capsule(3, pose({0, 3.56, 0}, along_y), 0.2, 7.12), 0.0});
  pairs.push_back({"sphere-capsule", BodyShape::sphere(3, satellite, 2.0),
                   BodyShape::capsule(kWorldBody, pose({6, 10, -2}, tilt), 0.6, 5.0), 0.0});
  pairs.push_back({"mesh-sphere",
                   BodyShape::convex_mesh(kWorldBody, pose({4, 9, -5}), wedge, wedge_faces),
                   BodyShape::sphere(3, satellite, 2.0), 0.0});
  pairs.push_back({"cylinder-box", BodyShape::cylinder(2, pose({0, 3.56, 0}, along_y), 0.3, 7.12),
                   BodyShape::box(kWorldBody, pose({3, 6, 4}, tilt), {1.5, 1.0, 1.0}), 0.0});
  return pairs;
}

BodyDistanceOptions tight() {
  BodyDistanceOptions options;
  options.fcl.gjk_tolerance = 1e-12;
  options.fcl.epa_tolerance = 1e-7;
  return options;
}

// ---------------------------------------------------------------------------------------------
// Values

TEST(BodyDistance, HullValuesMatchTheClosedFormKinematics) {
  const dcol::models::ShuttleHullBox hull = dcol::models::shuttle_hull_box(shuttle().parameters());
  const dcol::geometry::Box box(hull.lower, hull.upper);
  const BodyDistance distance = dcol::models::shuttle_hull_distance(shuttle(), no_margins());
  ASSERT_EQ(distance.num_pairs(), 3);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(distance.route(k), DistanceRoute::kAnalytic);
  BodyDistance::Workspace ws = distance.make_workspace();
  std::mt19937 rng(7);
  int separated = 0, penetrating = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Vector3d theta = random_joints(rng);
    const ArmPoints p = closed_form(theta);
    const double expected[3] = {
        dcol::geometry::capsule_box_signed_distance(box, p.shoulder, p.elbow, 0.2, nullptr,
                                                    nullptr),
        dcol::geometry::capsule_box_signed_distance(box, p.elbow, p.tip, 0.2, nullptr, nullptr),
        dcol::geometry::sphere_box_signed_distance(box, p.satellite, 2.0, nullptr)};
    for (int k = 0; k < 3; ++k) {
      const PairDistance r = distance.evaluate(ws, configuration(theta), k);
      EXPECT_NEAR(r.value, expected[k], 1e-9) << "pair " << k << " at " << theta.transpose();
      (r.distance > 0.0 ? separated : penetrating)++;
    }
  }
  EXPECT_GT(separated, 200);
  EXPECT_GT(penetrating, 100);
}

TEST(BodyDistance, MarginsShiftTheValue) {
  dcol::models::ShuttleHullOptions options;
  options.link_margin = 0.25;
  options.satellite_margin = 0.5;
  const BodyDistance with = dcol::models::shuttle_hull_distance(shuttle(), options);
  const BodyDistance without = dcol::models::shuttle_hull_distance(shuttle(), no_margins());
  BodyDistance::Workspace ws = with.make_workspace();
  const VectorXd q = configuration(Vector3d(0.9, 0.4683, 1.9));
  const double margins[3] = {0.25, 0.25, 0.5};
  for (int k = 0; k < 3; ++k) {
    const PairDistance a = with.evaluate(ws, q, k), b = without.evaluate(ws, q, k);
    EXPECT_DOUBLE_EQ(a.distance, b.distance);
    EXPECT_DOUBLE_EQ(a.value, b.distance - margins[k]);
  }
}

// The analytic and separating-axis routes against FCL on the same shapes and poses.
TEST(BodyDistance, RoutesAgreeWithFcl) {
  const std::vector<BodyShapePair> pairs = every_route_pairs();
  BodyDistanceOptions fcl_only = tight();
  fcl_only.analytic = false;
  const BodyDistance routed(shuttle().model(), pairs, tight());
  const BodyDistance reference(shuttle().model(), pairs, fcl_only);
  BodyDistance::Workspace ws = routed.make_workspace();
  std::mt19937 rng(11);
  std::vector<int> separated(pairs.size(), 0), penetrating(pairs.size(), 0);
  int fallbacks = 0;
  for (int trial = 0; trial < 500; ++trial) {
    const VectorXd q = floating_configuration(rng);
    for (int k = 0; k < routed.num_pairs(); ++k) {
      const PairDistance a = routed.evaluate(ws, q, k);
      const PairDistance b = reference.evaluate(ws, q, k);
      if (b.route == DistanceRoute::kFallback) {
        ++fallbacks;
        continue;
      }
      EXPECT_NEAR(a.distance, b.distance, 1e-6) << pairs[k].name << " at " << q.transpose();
      (a.distance > 0.0 ? separated : penetrating)[k]++;
      if (a.has_gradient && std::abs(a.distance) > 1e-6) {
        EXPECT_NEAR(a.normal.norm(), 1.0, 1e-9) << pairs[k].name;
      }
    }
  }
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    EXPECT_GT(separated[k], 10) << pairs[k].name;
    EXPECT_GT(penetrating[k], 10) << pairs[k].name;
  }
  EXPECT_LT(fallbacks, 20);
}

// Evaluation from several threads, each with its own workspace, as a transcription's points are:
// every FCL query and analytic route gives what it gives in one thread.
TEST(BodyDistance, ConcurrentQueriesAgreeWithSerialOnes) {
  const std::vector<BodyShapePair> pairs = every_route_pairs();
  BodyDistanceOptions fcl_only = tight();
  fcl_only.analytic = false;
  for (const BodyDistanceOptions& options : {tight(), fcl_only}) {
    const BodyDistance distance(shuttle().model(), pairs, options);
    std::mt19937 rng(5);
    std::vector<VectorXd> configurations;
    for (int trial = 0; trial < 200; ++trial) configurations.push_back(floating_configuration(rng));
    auto sweep = [&](std::vector<double>& values) {
      BodyDistance::Workspace ws = distance.make_workspace();
      for (const VectorXd& q : configurations) {
        for (int k = 0; k < distance.num_pairs(); ++k) {
          const PairDistance d = distance.evaluate(ws, q, k);
          values.push_back(d.distance);
          values.push_back(d.normal.sum());
        }
      }
    };
    std::vector<double> serial, first, second;
    sweep(serial);
    std::thread a([&] { sweep(first); });
    std::thread b([&] { sweep(second); });
    a.join();
    b.join();
    EXPECT_TRUE(first == serial);
    EXPECT_TRUE(second == serial);
  }
}

// Witness points: point_b - point_a = distance * normal wherever they are exact.
TEST(BodyDistance, WitnessPointsAreConsistent) {
  const std::vector<BodyShapePair> pairs = every_route_pairs();
  const BodyDistance distance(shuttle().model(), pairs, tight());
  BodyDistance::Workspace ws = distance.make_workspace();
  std::mt19937 rng(5);
  for (int trial = 0; trial < 100; ++trial) {
    const VectorXd q = floating_configuration(rng);
    for (int k = 0; k < distance.num_pairs(); ++k) {
      const PairDistance r = distance.evaluate(ws, q, k);
      // Capsule-box depths come from the separating axes of the segment, whose reported points
      // are approximate; everything else is exact.
      const bool capsule_box = pairs[k].name == "box-capsule" || pairs[k].name == "capsule-box";
      if (!r.has_gradient || (capsule_box && r.distance < 0.0)) continue;
      EXPECT_TRUE((r.point_b - r.point_a).isApprox(r.distance * r.normal, 1e-6) ||
                  (r.point_b - r.point_a - r.distance * r.normal).norm() < 1e-6)
          << pairs[k].name << ": " << (r.point_b - r.point_a).transpose() << " vs "
          << (r.distance * r.normal).transpose();
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Derivatives

TEST(BodyDistance, HullGradientMatchesCentralDifferences) {
  const BodyDistance distance = dcol::models::shuttle_hull_distance(shuttle());
  BodyDistance::Workspace ws = distance.make_workspace();
  std::mt19937 rng(3);
  int separated = 0, penetrating = 0;
  VectorXd gradient;
  for (int trial = 0; trial < 200; ++trial) {
    const VectorXd q = configuration(random_joints(rng));
    for (int k = 0; k < 3; ++k) {
      const PairDistance r = distance.evaluate(ws, q, k, &gradient);
      const VectorXd fd = difference_gradient(distance, ws, q, k);
      EXPECT_LT(relative_error(gradient, fd), 1e-6)
          << distance.pair(k).name << " at " << q.tail<3>().transpose() << "\n"
          << gradient.transpose() << "\n"
          << fd.transpose();
      // Only the joints move the arm relative to the hull, and link 2 does not feel joint 3.
      EXPECT_EQ(gradient.head<6>().cwiseAbs().maxCoeff(), 0.0);
      if (k == 0) {
        EXPECT_EQ(gradient[8], 0.0);
      }
      (r.distance > 0.0 ? separated : penetrating)++;
    }
  }
  EXPECT_GT(separated, 100);
  EXPECT_GT(penetrating, 50);
}

TEST(BodyDistance, GradientOfEveryRouteMatchesCentralDifferences) {
  const std::vector<BodyShapePair> pairs = every_route_pairs();
  const BodyDistance distance(shuttle().model(), pairs, tight());
  BodyDistance::Workspace ws = distance.make_workspace();
  std::mt19937 rng(13);
  std::vector<int> checked_separated(pairs.size(), 0), checked_penetrating(pairs.size(), 0);
  VectorXd gradient;
  for (int trial = 0; trial < 400; ++trial) {
    const VectorXd q = floating_configuration(rng);
    for (int k = 0; k < distance.num_pairs(); ++k) {
      const PairDistance r = distance.evaluate(ws, q, k, &gradient);
      if (!r.has_gradient || r.route == DistanceRoute::kFallback) continue;
      // Exact routes: the analytic ones, the separating-axis depth, and FCL's closed forms. FCL's
      // GJK on curved shapes (a sphere against a mesh) has normals good to about 1e-6; EPA's (a
      // cylinder inside a box) are rougher, and its depth too noisy for steps below 1e-4.
      const bool exact = r.route != DistanceRoute::kFcl || pairs[k].name == "capsule-capsule" ||
                         pairs[k].name == "sphere-capsule";
      const bool epa = pairs[k].name == "cylinder-box" && r.distance < 0.0;
      const VectorXd fd = difference_gradient(distance, ws, q, k, epa ? 1e-4 : 1e-6);
      EXPECT_LT(relative_error(gradient, fd), exact ? 1e-6
                                              : epa ? 1e-3
                                                    : 1e-4)
          << pairs[k].name << " (" << dcol::geometry::to_string(r.route) << ", distance "
          << r.distance << ") at " << q.transpose() << "\n"
          << gradient.transpose() << "\n"
          << fd.transpose();
      (r.distance > 0.0 ? checked_separated : checked_penetrating)[k]++;
      // Zero outside the relative coordinates.
      const std::vector<int>& relative = distance.relative_coordinates(k);
      for (int i = 0; i < 9; ++i) {
        if (std::find(relative.begin(), relative.end(), i) == relative.end()) {
          EXPECT_EQ(gradient[i], 0.0) << pairs[k].name << " coordinate " << i;
        }
      }
    }
  }
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    EXPECT_GT(checked_separated[k], 10) << pairs[k].name;
    EXPECT_GT(checked_penetrating[k], 10) << pairs[k].name;
  }
}

TEST(BodyDistance, RelativeCoordinatesFollowTheTree) {
  const BodyDistance distance(shuttle().model(), every_route_pairs(), tight());
  const std::vector<int> base_and_all = {0, 1, 2, 3, 4, 5, 6, 7, 8};
  EXPECT_EQ(distance.relative_coordinates(0), base_and_all);                 // world - link 3
  EXPECT_EQ(distance.relative_coordinates(2), (std::vector<int>{6, 7, 8}));  // shuttle - link 3
  EXPECT_EQ(distance.relative_coordinates(3), (std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7}));
}

// kExact is the exact Hessian on the analytic routes: against differences of the exact gradient.
TEST(BodyDistance, ExactHessianOfAnalyticRoutesMatchesDifferences) {
  std::vector<BodyShapePair> pairs = every_route_pairs();
  pairs.erase(pairs.begin() + 4, pairs.end());  // the analytic ones
  const BodyDistance floating(shuttle().model(), pairs, tight());
  const BodyDistance hull = dcol::models::shuttle_hull_distance(shuttle());
  BodyDistance::Workspace ws = floating.make_workspace();
  std::mt19937 rng(17);
  int separated = 0, penetrating = 0;
  VectorXd gradient;
  MatrixXd hessian;
  for (int trial = 0; trial < 100; ++trial) {
    for (const BodyDistance* d : {&floating, &hull}) {
      const VectorXd q =
          d == &hull ? configuration(random_joints(rng)) : floating_configuration(rng);
      for (int k = 0; k < d->num_pairs(); ++k) {
        const PairDistance r = d->evaluate(ws, q, k, &gradient, &hessian);
        const MatrixXd fd = difference_hessian(*d, ws, q, k);
        EXPECT_LT((hessian - hessian.transpose()).cwiseAbs().maxCoeff(), 1e-12);
        EXPECT_LT(relative_error(hessian, fd), 1e-5)
            << d->pair(k).name << " at " << q.transpose() << ", distance " << r.distance << "\n"
            << hessian << "\n\n"
            << fd;
        (r.distance > 0.0 ? separated : penetrating)++;
      }
    }
  }
  EXPECT_GT(separated, 200);
  EXPECT_GT(penetrating, 50);
}

// kKinematic is exact where the distance is affine in the contact point with the normal fixed in
// the reference: the satellite's centre in a face region of the hull (outside beyond exactly one
// face, or inside). Elsewhere it differs from the exact Hessian by the curvature term only.
TEST(BodyDistance, KinematicHessianIsExactInFaceRegions) {
  const BodyDistance kinematic =
      dcol::models::shuttle_hull_distance(shuttle(), no_margins(DistanceHessian::kKinematic));
  const BodyDistance exact = dcol::models::shuttle_hull_distance(shuttle(), no_margins());
  const dcol::models::ShuttleHullBox hull = dcol::models::shuttle_hull_box(shuttle().parameters());
  BodyDistance::Workspace ws = exact.make_workspace();
  std::mt19937 rng(19);
  int face = 0, edge = 0;
  VectorXd gradient;
  MatrixXd h_kinematic, h_exact;
  for (int trial = 0; trial < 300; ++trial) {
    const Vector3d theta = random_joints(rng);
    const VectorXd q = configuration(theta);
    const Vector3d c = closed_form(theta).satellite;
    int outside = 0;
    for (int i = 0; i < 3; ++i) outside += c[i] < hull.lower[i] || c[i] > hull.upper[i];
    kinematic.evaluate(ws, q, 2, &gradient, &h_kinematic);
    exact.evaluate(ws, q, 2, &gradient, &h_exact);
    if (outside <= 1) {
      EXPECT_LT(relative_error(h_kinematic, h_exact), 1e-12) << theta.transpose();
      EXPECT_LT(relative_error(h_kinematic, difference_hessian(exact, ws, q, 2)), 1e-5);
      ++face;
    } else {
      ++edge;
    }
  }
  EXPECT_GT(face, 100);
  EXPECT_GT(edge, 10);
}

TEST(BodyDistance, NoHessianMeansZero) {
  const BodyDistance none =
      dcol::models::shuttle_hull_distance(shuttle(), no_margins(DistanceHessian::kNone));
  BodyDistance::Workspace ws = none.make_workspace();
  MatrixXd hessian;
  none.evaluate(ws, configuration(Vector3d(0.9, 0.4683, 1.9)), 2, nullptr, &hessian);
  EXPECT_EQ(hessian.rows(), 9);
  EXPECT_EQ(hessian.cwiseAbs().maxCoeff(), 0.0);
}

// ---------------------------------------------------------------------------------------------
// The path-constraint function

TEST(BodyDistanceFunction, PatternsFollowTheRelativeCoordinates) {
  const BodyDistance distance = dcol::models::shuttle_hull_distance(shuttle());
  const ConfigurationMap map = ConfigurationMap::joints(distance.model(), 16, 3);
  const dcol::ad::VectorFunction f =
      dcol::geometry::make_body_distance_function("hull", distance, map);
  EXPECT_EQ(f.num_inputs(), 16);
  EXPECT_EQ(f.num_outputs(), 3);
  const dcol::SparsityPattern jacobian = {{0, 3}, {0, 4}, {1, 3}, {1, 4},
                                          {1, 5}, {2, 3}, {2, 4}, {2, 5}};
  EXPECT_EQ(f.jacobian_pattern(), jacobian);
  const dcol::SparsityPattern hessian = {{3, 3}, {4, 3}, {4, 4}, {5, 3}, {5, 4}, {5, 5}};
  EXPECT_EQ(f.hessian_pattern(), hessian);

  const BodyDistance none =
      dcol::models::shuttle_hull_distance(shuttle(), no_margins(DistanceHessian::kNone));
  const dcol::ad::VectorFunction g = dcol::geometry::make_body_distance_function(
      "hull", none, ConfigurationMap::joints(none.model(), 16, 3));
  EXPECT_EQ(g.jacobian_pattern(), jacobian);
  EXPECT_TRUE(g.hessian_pattern().empty());
}

// Values, Jacobian and Hessian of the function against BodyDistance and central differences in
// z; the map reads q2 and q3 from the same input, so that one input feeds two coordinates.
TEST(BodyDistanceFunction, DerivativesMatchDifferencesInTheInputs) {
  const BodyDistance distance = dcol::models::shuttle_hull_distance(shuttle());
  ConfigurationMap shared = ConfigurationMap::joints(distance.model(), 16, 3);
  shared.input[8] = 4;  // q3 := the input of q2
  for (const ConfigurationMap& map : {ConfigurationMap::joints(distance.model(), 16, 3), shared}) {
    const dcol::ad::VectorFunction f =
        dcol::geometry::make_body_distance_function("hull", distance, map);
    dcol::ad::VectorFunction::Workspace ws = f.make_workspace();
    BodyDistance::Workspace dws = distance.make_workspace();
    std::mt19937 rng(23);
    const int nnz = static_cast<int>(f.jacobian_pattern().size());
    const int hnz = static_cast<int>(f.hessian_pattern().size());
    for (int trial = 0; trial < 50; ++trial) {
      VectorXd z = VectorXd::Random(16);
      z.segment<3>(3) = random_joints(rng);
      VectorXd out(3), out2(3), jac(nnz), hess(hnz);
      f.eval(ws, z.data(), out.data());
      f.jacobian(ws, z.data(), out2.data(), jac.data());
      EXPECT_EQ(out, out2);
      VectorXd q = map.fixed;
      for (int i = 0; i < 9; ++i) {
        if (map.input[i] >= 0) q[i] = z[map.input[i]];
      }
      for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(out[k], distance.evaluate(dws, q, k).value);
      // Jacobian by differences.
      MatrixXd dense = MatrixXd::Zero(3, 16), fd(3, 16);
      for (int e = 0; e < nnz; ++e) {
        dense(f.jacobian_pattern()[e].row, f.jacobian_pattern()[e].col) = jac[e];
      }
      for (int j = 0; j < 16; ++j) {
        VectorXd zp = z, zm = z, op(3), om(3);
        zp[j] += 1e-6;
        zm[j] -= 1e-6;
        f.eval(ws, zp.data(), op.data());
        f.eval(ws, zm.data(), om.data());
        fd.col(j) = (op - om) / 2e-6;
      }
      EXPECT_LT(relative_error(dense, fd), 1e-6) << dense << "\n\n" << fd;
      // Hessian of the weighted sum by differences of the weighted Jacobian.
      const VectorXd w = VectorXd::Random(3);
      f.hessian(ws, z.data(), w.data(), hess.data());
      MatrixXd h = MatrixXd::Zero(16, 16), hfd(16, 16);
      for (int e = 0; e < hnz; ++e) {
        const dcol::SparseEntry& s = f.hessian_pattern()[e];
        h(s.row, s.col) = h(s.col, s.row) = hess[e];
      }
      for (int j = 0; j < 16; ++j) {
        VectorXd zp = z, zm = z, op(3), om(3), jp(nnz), jm(nnz);
        zp[j] += 1e-6;
        zm[j] -= 1e-6;
        f.jacobian(ws, zp.data(), op.data(), jp.data());
        f.jacobian(ws, zm.data(), om.data(), jm.data());
        VectorXd column = VectorXd::Zero(16);
        for (int e = 0; e < nnz; ++e) {
          const dcol::SparseEntry& s = f.jacobian_pattern()[e];
          column[s.col] += w[s.row] * (jp[e] - jm[e]) / 2e-6;
        }
        hfd.col(j) = column;
      }
      EXPECT_LT(relative_error(h, hfd), 1e-5) << h << "\n\n" << hfd;
    }
  }
}

TEST(BodyDistanceFunction, NonFiniteInputsGiveNanWithoutThrowing) {
  const BodyDistance distance = dcol::models::shuttle_hull_distance(shuttle());
  const dcol::ad::VectorFunction f = dcol::geometry::make_body_distance_function(
      "hull", distance, ConfigurationMap::joints(distance.model(), 16, 3));
  dcol::ad::VectorFunction::Workspace ws = f.make_workspace();
  VectorXd z = VectorXd::Zero(16);
  z[4] = std::numeric_limits<double>::quiet_NaN();
  VectorXd out(3), jac(f.jacobian_pattern().size());
  EXPECT_NO_THROW(f.jacobian(ws, z.data(), out.data(), jac.data()));
  EXPECT_TRUE(std::isnan(out[0]));
  EXPECT_TRUE(std::isnan(jac[0]));
}

// ---------------------------------------------------------------------------------------------
// Penetration and bad input

// Every route deep inside: a large box or mesh around the arm, and shapes whose cores are inside
// each other. No query throws; the values are finite and negative.
TEST(BodyDistance, DeepPenetrationsDoNotThrow) {
  const Eigen::AngleAxisd tilt(0.3, Vector3d(1, -1, 2).normalized());
  const Eigen::AngleAxisd along_y(-M_PI / 2, Vector3d::UnitX());
  std::vector<Vector3d> cube;
  for (int i = 0; i < 8; ++i)
    cube.emplace_back(i & 1 ? 25 : -25, i & 2 ? 25 : -25, i & 4 ? 25 : -25);
  const std::vector<std::vector<int>> cube_faces = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                                    {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  const Isometry3d around = pose({2, 10, 0}, tilt);
  const Isometry3d link = pose({0, 3.56, 0}, along_y);
  std::vector<BodyShapePair> pairs;
  pairs.push_back({"box-capsule", BodyShape::box(kWorldBody, around, {25, 25, 25}),
                   BodyShape::capsule(3, link, 0.2, 7.12), 0.0});
  pairs.push_back({"box-sphere", BodyShape::box(kWorldBody, around, {25, 25, 25}),
                   BodyShape::sphere(3, pose(shuttle().satellite_point()), 2.0), 0.0});
  pairs.push_back({"box-box", BodyShape::box(kWorldBody, around, {25, 25, 25}),
                   BodyShape::box(2, link, {0.3, 0.3, 3.5}), 0.0});
  pairs.push_back({"mesh-capsule", BodyShape::convex_mesh(kWorldBody, around, cube, cube_faces),
                   BodyShape::capsule(2, link, 0.2, 7.12), 0.0});
  pairs.push_back({"box-cylinder", BodyShape::box(kWorldBody, around, {25, 25, 25}),
                   BodyShape::cylinder(3, link, 0.2, 7.12), 0.0});
  pairs.push_back({"capsule-capsule", BodyShape::capsule(2, link, 0.2, 7.12),
                   BodyShape::capsule(kWorldBody, pose({0.71, 6, 1}), 0.5, 4.0), 0.0});
  const BodyDistance distance(shuttle().model(), pairs);
  BodyDistance::Workspace ws = distance.make_workspace();
  std::mt19937 rng(29);
  VectorXd gradient;
  MatrixXd hessian;
  for (int trial = 0; trial < 50; ++trial) {
    const VectorXd q = configuration(random_joints(rng));
    for (int k = 0; k < distance.num_pairs(); ++k) {
      PairDistance r;
      EXPECT_NO_THROW(r = distance.evaluate(ws, q, k, &gradient, &hessian)) << pairs[k].name;
      EXPECT_TRUE(std::isfinite(r.value)) << pairs[k].name;
      EXPECT_TRUE(gradient.allFinite() && hessian.allFinite()) << pairs[k].name;
      if (k < 5) {
        EXPECT_LT(r.value, 0.0) << pairs[k].name << " at " << q.transpose();
      }
    }
  }
}

TEST(BodyDistance, SeparatingAxesGiveTheExactPolytopeDepth) {
  const dcol::geometry::CollisionShape big = dcol::geometry::CollisionShape::box({2.0, 1.5, 1.0});
  const dcol::geometry::CollisionShape small = dcol::geometry::CollisionShape::box({0.5, 0.8, 0.6});
  std::vector<BodyShapePair> pairs;
  pairs.push_back({"box-box", BodyShape::box(kWorldBody, Isometry3d::Identity(), {2.0, 1.5, 1.0}),
                   BodyShape::box(3, pose({0, 7, 0}), {0.5, 0.8, 0.6}), 0.0});
  const BodyDistance distance(shuttle().model(), pairs, tight());
  BodyDistance::Workspace ws = distance.make_workspace();
  dcol::multibody::Data<double> data(shuttle().model());
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  dcol::geometry::DistanceOptions epa;
  epa.epa_tolerance = 1e-8;
  int compared = 0;
  for (int trial = 0; trial < 300 && compared < 60; ++trial) {
    // Base poses that bring link 3's box into the world box.
    VectorXd q = configuration(random_joints(rng));
    dcol::multibody::forward_kinematics(shuttle().model(), data, q);
    const Vector3d centre = data.placement[3].act(Vector3d(0, 7, 0));
    q.head<3>() = -centre + Vector3d(u(rng), u(rng), u(rng));
    const PairDistance r = distance.evaluate(ws, q, 0);
    if (r.distance >= 0.0) continue;
    EXPECT_EQ(r.route, DistanceRoute::kSeparatingAxes);
    dcol::multibody::forward_kinematics(shuttle().model(), data, q);
    Isometry3d x = Isometry3d::Identity();
    x.linear() = data.placement[3].rotation;
    x.translation() = data.placement[3].act(Vector3d(0, 7, 0));
    try {
      const double expected =
          dcol::geometry::signed_distance(big, Isometry3d::Identity(), small, x, epa).distance;
      EXPECT_NEAR(r.distance, expected, 1e-6);
      ++compared;
    } catch (const dcol::EvaluationError&) {
      // EPA failed; the separating axes did not.
    }
  }
  EXPECT_GE(compared, 30);
}

TEST(BodyDistance, RejectsBadInput) {
  const Isometry3d id = Isometry3d::Identity();
  EXPECT_THROW(BodyShape::sphere(-2, id, 1.0), dcol::InputError);
  EXPECT_THROW(BodyShape::sphere(0, id, 0.0), dcol::InputError);
  Isometry3d sheared = id;
  sheared.linear()(0, 1) = 0.5;
  EXPECT_THROW(BodyShape::box(0, sheared, {1, 1, 1}), dcol::InputError);
  const dcol::multibody::Model& model = shuttle().model();
  EXPECT_THROW(BodyDistance(model, {}), dcol::InputError);
  EXPECT_THROW(BodyDistance(model, {{"far", BodyShape::sphere(7, id, 1.0),
                                     BodyShape::sphere(0, id, 1.0), 0.0}}),
               dcol::InputError);
  EXPECT_THROW(BodyDistance(model, {{"nan", BodyShape::sphere(1, id, 1.0),
                                     BodyShape::sphere(0, id, 1.0), std::nan("")}}),
               dcol::InputError);
  const BodyDistance distance = dcol::models::shuttle_hull_distance(shuttle());
  BodyDistance::Workspace ws = distance.make_workspace();
  EXPECT_THROW(distance.evaluate(ws, VectorXd::Zero(3), 0), dcol::InputError);
  EXPECT_THROW(distance.evaluate(ws, VectorXd::Zero(9), 3), dcol::InputError);
  ConfigurationMap map = ConfigurationMap::joints(model, 16, 3);
  map.input[7] = 16;
  EXPECT_THROW(dcol::geometry::make_body_distance_function("hull", distance, map),
               dcol::InputError);
  EXPECT_THROW(ConfigurationMap::joints(model, 16, 14), dcol::InputError);
}

}  // namespace
