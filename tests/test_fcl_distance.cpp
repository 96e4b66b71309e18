// The FCL bridge (geometry/fcl_distance.hpp), and the analytic distances checked against it.
//
// Tolerances: analytic vs FCL 1e-6 in distance (FCL's GJK run with tolerance 1e-9, EPA with
// 1e-7); values by hand 1e-6; nearest points 1e-5; normals 1e-5 (EPA) to 1e-12 (closed forms);
// pose gradients 1e-5 against central differences with step 1e-5 (the GJK tolerance 1e-12 keeps
// noise near 1e-7); shapes built two ways (box and its mesh) 1e-6.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "dcol/core/error.hpp"
#include "dcol/geometry/box.hpp"
#include "dcol/geometry/capsule_box_distance.hpp"
#include "dcol/geometry/fcl_distance.hpp"
#include "dcol/geometry/point_box_distance.hpp"
#include "dcol/geometry/sphere_distance.hpp"

namespace {

using dcol::geometry::Box;
using dcol::geometry::CollisionShape;
using dcol::geometry::DistanceOptions;
using dcol::geometry::DistanceResult;
using dcol::geometry::kInfinity;
using dcol::geometry::Vector6d;
using Eigen::Isometry3d;
using Eigen::Vector3d;

DistanceOptions tight(double gjk_tolerance = 1e-9) {
  DistanceOptions options;
  options.gjk_tolerance = gjk_tolerance;
  options.epa_tolerance = 1e-7;
  return options;
}

Isometry3d translation(const Vector3d& t) {
  Isometry3d pose = Isometry3d::Identity();
  pose.translation() = t;
  return pose;
}

Isometry3d random_pose(std::mt19937& rng, double spread) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Quaterniond q(u(rng), u(rng), u(rng), u(rng));
  q.normalize();
  Isometry3d pose = Isometry3d::Identity();
  pose.linear() = q.toRotationMatrix();
  pose.translation() = spread * Vector3d(u(rng), u(rng), u(rng));
  return pose;
}

// The cube [-h, h]^3 as a convex mesh: 8 vertices, 6 quadrilateral faces, counter-clockwise seen
// from outside.
CollisionShape cube_mesh(double h) {
  std::vector<Vector3d> v;
  for (int i = 0; i < 8; ++i) v.emplace_back(i & 1 ? h : -h, i & 2 ? h : -h, i & 4 ? h : -h);
  const std::vector<std::vector<int>> faces = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                               {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  return CollisionShape::convex_mesh(v, faces);
}

// A regular tetrahedron-like convex mesh with a non-symmetric shape.
CollisionShape wedge_mesh() {
  const std::vector<Vector3d> v = {{0, 0, 0}, {1.2, 0, 0}, {0, 0.8, 0}, {0.2, 0.3, 0.9}};
  const std::vector<std::vector<int>> faces = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}};
  return CollisionShape::convex_mesh(v, faces);
}

// A sphere whose centre is inside a box no longer reaches FCL's EPA (the bridge computes that
// depth itself). To keep FCL as an independent oracle there, the sphere is also given to it as a
// capsule of negligible length, whose segment inside the box does go through EPA.
double epa_sphere_distance(const CollisionShape& box, const Isometry3d& box_pose,
                           const Vector3d& centre, double radius) {
  DistanceOptions options;
  options.epa_tolerance = 1e-7;
  return signed_distance(box, box_pose, CollisionShape::capsule(radius, 1e-9), translation(centre),
                         options)
      .distance;
}

void expect_consistent(const DistanceResult& r) {
  EXPECT_NEAR(r.normal.norm(), 1.0, 1e-9);
  EXPECT_TRUE((r.point_b - r.point_a).isApprox(r.distance * r.normal, 1e-6))
      << (r.point_b - r.point_a).transpose() << " vs " << (r.distance * r.normal).transpose();
  EXPECT_EQ(r.separated, r.distance > 0.0);
}

// ---------------------------------------------------------------------------------------------
// The bridge on its own

TEST(FclDistance, SphereSphereSeparatedAndPenetrating) {
  const CollisionShape a = CollisionShape::sphere(1.0), b = CollisionShape::sphere(0.5);
  EXPECT_EQ(a.kind(), CollisionShape::Kind::kSphere);
  const DistanceResult sep =
      signed_distance(a, translation({0, 0, 0}), b, translation({3, 4, 0}), tight());
  EXPECT_NEAR(sep.distance, 3.5, 1e-6);
  EXPECT_TRUE(sep.separated);
  EXPECT_TRUE(sep.normal.isApprox(Vector3d(0.6, 0.8, 0), 1e-6));
  EXPECT_TRUE(sep.point_a.isApprox(Vector3d(0.6, 0.8, 0), 1e-5));
  EXPECT_TRUE(sep.point_b.isApprox(Vector3d(3, 4, 0) - 0.5 * Vector3d(0.6, 0.8, 0), 1e-5));
  expect_consistent(sep);
  EXPECT_TRUE(sep.gradient_b.head<3>().isApprox(sep.normal, 1e-12));
  EXPECT_TRUE(sep.gradient_a.head<3>().isApprox(-sep.normal, 1e-12));

  const DistanceResult pen =
      signed_distance(a, translation({0, 0, 0}), b, translation({0.8, 0, 0.6}), tight());
  EXPECT_NEAR(pen.distance, 1.0 - 1.5, 1e-6);
  EXPECT_FALSE(pen.separated);
  EXPECT_TRUE(pen.normal.isApprox(Vector3d(0.8, 0, 0.6), 1e-12)) << pen.normal.transpose();
  expect_consistent(pen);
  // Shallower than the radii: from the cores, with gradients.
  EXPECT_TRUE(pen.has_gradient);
  EXPECT_TRUE(pen.gradient_b.head<3>().isApprox(pen.normal, 1e-12));
}

TEST(FclDistance, DeepPenetration) {
  // A sphere whose centre is inside a box: the depth is the radius plus the centre's distance to
  // the nearest face, exact and with gradients (no EPA).
  const CollisionShape box = CollisionShape::box(Vector3d(1.0, 2.0, 3.0));
  const CollisionShape sphere = CollisionShape::sphere(0.5);
  const DistanceResult r =
      signed_distance(box, Isometry3d::Identity(), sphere, translation({0.7, 0.2, -0.4}), tight());
  EXPECT_NEAR(r.distance, -(0.5 + 0.3), 1e-12);
  EXPECT_FALSE(r.separated);
  EXPECT_TRUE(r.has_gradient);
  EXPECT_TRUE(r.normal.isApprox(Vector3d(1, 0, 0), 1e-12)) << r.normal.transpose();
  expect_consistent(r);
  // The same with the sphere as shape A: the normal flips.
  const DistanceResult flipped =
      signed_distance(sphere, translation({0.7, 0.2, -0.4}), box, Isometry3d::Identity(), tight());
  EXPECT_NEAR(flipped.distance, r.distance, 1e-12);
  EXPECT_TRUE(flipped.normal.isApprox(-r.normal, 1e-12));
  expect_consistent(flipped);
  // Concentric spheres: the cores meet, the depth is the sum of the radii, no direction.
  const DistanceResult concentric =
      signed_distance(sphere, translation({1, 2, 3}), CollisionShape::sphere(0.25),
                      translation({1, 2, 3}), tight());
  EXPECT_NEAR(concentric.distance, -0.75, 1e-12);
  EXPECT_FALSE(concentric.has_gradient);
  EXPECT_TRUE(concentric.normal.isZero(0.0));
  // Centres inside a cylinder (nearest its side) and a cube mesh (nearest the +x face).
  const DistanceResult in_cylinder =
      signed_distance(CollisionShape::cylinder(0.5, 2.0), Isometry3d::Identity(),
                      CollisionShape::sphere(0.1), translation({0.0, 0.3, 0.2}), tight());
  EXPECT_NEAR(in_cylinder.distance, -0.3, 1e-12);
  EXPECT_TRUE(in_cylinder.normal.isApprox(Vector3d(0, 1, 0), 1e-12));
  expect_consistent(in_cylinder);
  const DistanceResult in_mesh =
      signed_distance(cube_mesh(0.7), Isometry3d::Identity(), CollisionShape::sphere(0.1),
                      translation({0.5, 0.1, 0.0}), tight());
  EXPECT_NEAR(in_mesh.distance, -0.3, 1e-12);
  EXPECT_TRUE(in_mesh.normal.isApprox(Vector3d(1, 0, 0), 1e-12));
  expect_consistent(in_mesh);
  // Through EPA: two boxes overlapping by 0.25 along y, and a capsule piercing a box.
  const CollisionShape small = CollisionShape::box(Vector3d(0.5, 0.5, 0.5));
  const DistanceResult boxes =
      signed_distance(box, Isometry3d::Identity(), small, translation({0.2, 2.25, 0.1}), tight());
  EXPECT_NEAR(boxes.distance, -0.25, 1e-6);
  EXPECT_FALSE(boxes.has_gradient);
  EXPECT_TRUE(boxes.normal.isApprox(Vector3d(0, 1, 0), 1e-5)) << boxes.normal.transpose();
  expect_consistent(boxes);
  // Capsule along z through the box's centre, shifted 0.6 in x: escape along +x by 0.4 + 0.1.
  const DistanceResult pierced =
      signed_distance(box, Isometry3d::Identity(), CollisionShape::capsule(0.1, 10.0),
                      translation({0.6, 0.0, 0.0}), tight());
  EXPECT_NEAR(pierced.distance, -0.5, 1e-6);
  EXPECT_FALSE(pierced.has_gradient);
  EXPECT_TRUE(pierced.normal.isApprox(Vector3d(1, 0, 0), 1e-5)) << pierced.normal.transpose();
}

TEST(FclDistance, CylinderByHand) {
  const CollisionShape cylinder = CollisionShape::cylinder(0.5, 2.0);  // z in [-1, 1]
  const CollisionShape sphere = CollisionShape::sphere(0.25);
  EXPECT_NEAR(
      signed_distance(cylinder, Isometry3d::Identity(), sphere, translation({0, 0, 2}), tight())
          .distance,
      0.75, 1e-6);
  EXPECT_NEAR(
      signed_distance(cylinder, Isometry3d::Identity(), sphere, translation({2, 0, 0.3}), tight())
          .distance,
      1.25, 1e-6);
  // Beyond the rim: nearest the circular edge at (0.5, 0, 1).
  EXPECT_NEAR(
      signed_distance(cylinder, Isometry3d::Identity(), sphere, translation({1.5, 0, 2}), tight())
          .distance,
      std::sqrt(2.0) - 0.25, 1e-6);
}

TEST(FclDistance, CapsuleAlongZByHand) {
  const CollisionShape capsule = CollisionShape::capsule(0.3, 2.0);  // segment z in [-1, 1]
  const CollisionShape sphere = CollisionShape::sphere(0.2);
  EXPECT_NEAR(
      signed_distance(capsule, Isometry3d::Identity(), sphere, translation({0, 0, 3}), tight())
          .distance,
      1.5, 1e-6);
  EXPECT_NEAR(
      signed_distance(capsule, Isometry3d::Identity(), sphere, translation({1, 0, 0.5}), tight())
          .distance,
      0.5, 1e-6);
}

TEST(FclDistance, ConvexMeshCubeMatchesBox) {
  const CollisionShape box = CollisionShape::box(Vector3d(0.7, 0.7, 0.7));
  const CollisionShape mesh = cube_mesh(0.7);
  const CollisionShape capsule = CollisionShape::capsule(0.2, 1.0);
  EXPECT_EQ(mesh.kind(), CollisionShape::Kind::kConvexMesh);
  std::mt19937 rng(3);
  int penetrating = 0;
  for (int k = 0; k < 100; ++k) {
    const Isometry3d pose_box = random_pose(rng, 0.5);
    const Isometry3d pose_other = random_pose(rng, 1.5);
    const DistanceResult with_box = signed_distance(box, pose_box, capsule, pose_other, tight());
    const DistanceResult with_mesh = signed_distance(mesh, pose_box, capsule, pose_other, tight());
    EXPECT_NEAR(with_box.distance, with_mesh.distance, 1e-6);
    if (with_box.separated) {
      EXPECT_TRUE(with_box.normal.isApprox(with_mesh.normal, 1e-5));
    }
    penetrating += with_box.separated ? 0 : 1;
  }
  EXPECT_GE(penetrating, 10);
  EXPECT_LE(penetrating, 90);
}

TEST(FclDistance, RejectsBadInput) {
  EXPECT_THROW(CollisionShape::sphere(0.0), dcol::InputError);
  EXPECT_THROW(CollisionShape::capsule(0.1, -1.0), dcol::InputError);
  EXPECT_THROW(CollisionShape::cylinder(std::nan(""), 1.0), dcol::InputError);
  EXPECT_THROW(CollisionShape::box(Vector3d(1, 0, 1)), dcol::InputError);
  const std::vector<Vector3d> v = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  // Index out of range.
  EXPECT_THROW(CollisionShape::convex_mesh(v, {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 7}}),
               dcol::InputError);
  // One face clockwise seen from outside.
  EXPECT_THROW(CollisionShape::convex_mesh(v, {{0, 1, 2}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}}),
               dcol::InputError);
  // A face with two vertices.
  EXPECT_THROW(CollisionShape::convex_mesh(v, {{0, 2}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}}),
               dcol::InputError);
  // A non-convex vertex set: the fourth vertex pushed inside.
  const std::vector<Vector3d> dented = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.1, 0.1, -0.5}};
  EXPECT_THROW(CollisionShape::convex_mesh(dented, {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}}),
               dcol::InputError);
  EXPECT_NO_THROW(CollisionShape::convex_mesh(v, {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}}));
  Isometry3d bad = Isometry3d::Identity();
  bad.translation().x() = std::nan("");
  const CollisionShape s = CollisionShape::sphere(1.0);
  EXPECT_THROW(signed_distance(s, bad, s, Isometry3d::Identity()), dcol::InputError);
  EXPECT_THROW(signed_distance(s, Isometry3d::Identity(), s, translation({3, 0, 0}), tight(0.0)),
               dcol::InputError);
}

// Pose gradients against central differences: translations along world axes, rotations about
// the shape's origin about world axes. Every pair of shape kinds separated, and the penetrating
// pairs that carry gradients (a sphere or capsule whose core is clear, a sphere's centre inside).
void expect_pose_gradients(const CollisionShape& a, const Isometry3d& pose_a,
                           const CollisionShape& b, const Isometry3d& pose_b,
                           const DistanceResult& r, const std::string& what) {
  const DistanceOptions options = tight(1e-12);
  const double h = 1e-5;
  auto perturbed = [&](bool move_b, int k, double step) {
    Isometry3d pa = pose_a, pb = pose_b;
    Isometry3d& p = move_b ? pb : pa;
    if (k < 3) {
      p.translation()[k] += step;
    } else {
      p.linear() = Eigen::AngleAxisd(step, Vector3d::Unit(k - 3)).toRotationMatrix() * p.linear();
    }
    return signed_distance(a, pa, b, pb, options).distance;
  };
  for (const bool move_b : {false, true}) {
    const Vector6d& g = move_b ? r.gradient_b : r.gradient_a;
    for (int k = 0; k < 6; ++k) {
      const double fd = (perturbed(move_b, k, h) - perturbed(move_b, k, -h)) / (2 * h);
      EXPECT_NEAR(g[k], fd, 1e-5) << what << (move_b ? " B" : " A") << " component " << k;
    }
  }
}

std::vector<CollisionShape> all_kinds() {
  return {CollisionShape::sphere(0.4), CollisionShape::box(Vector3d(0.3, 0.5, 0.2)),
          CollisionShape::capsule(0.2, 0.8), CollisionShape::cylinder(0.3, 0.6), wedge_mesh()};
}

TEST(FclDistance, PoseGradientsMatchFiniteDifferencesWhenSeparated) {
  const std::vector<CollisionShape> shapes = all_kinds();
  std::mt19937 rng(5);
  int checked = 0;
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    for (std::size_t j = 0; j < shapes.size(); ++j) {
      for (int trial = 0; trial < 4; ++trial) {
        const Isometry3d pose_a = random_pose(rng, 0.3);
        Isometry3d pose_b = random_pose(rng, 0.3);
        pose_b.translation() += Vector3d(2.0, 0.5, -0.3);
        const DistanceResult r =
            signed_distance(shapes[i], pose_a, shapes[j], pose_b, tight(1e-12));
        ASSERT_TRUE(r.separated);
        ASSERT_TRUE(r.has_gradient);
        expect_consistent(r);
        expect_pose_gradients(shapes[i], pose_a, shapes[j], pose_b, r,
                              "shapes " + std::to_string(i) + ", " + std::to_string(j));
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 100);
}

TEST(FclDistance, PoseGradientsMatchFiniteDifferencesWhenPenetrating) {
  const std::vector<CollisionShape> shapes = all_kinds();
  std::mt19937 rng(19);
  int checked = 0;
  for (std::size_t i = 0; i < shapes.size(); ++i) {
    for (std::size_t j = 0; j < shapes.size(); ++j) {
      const bool ball = shapes[i].kind() == CollisionShape::Kind::kSphere ||
                        shapes[i].kind() == CollisionShape::Kind::kCapsule ||
                        shapes[j].kind() == CollisionShape::Kind::kSphere ||
                        shapes[j].kind() == CollisionShape::Kind::kCapsule;
      if (!ball) continue;
      int found = 0;
      for (int attempt = 0; attempt < 400 && found < 3; ++attempt) {
        const Isometry3d pose_a = random_pose(rng, 0.2);
        const Isometry3d pose_b = random_pose(rng, 0.6);
        const DistanceResult r =
            signed_distance(shapes[i], pose_a, shapes[j], pose_b, tight(1e-12));
        if (r.separated || !r.has_gradient) continue;
        expect_consistent(r);
        expect_pose_gradients(shapes[i], pose_a, shapes[j], pose_b, r,
                              "penetrating shapes " + std::to_string(i) + ", " + std::to_string(j));
        ++found;
      }
      EXPECT_EQ(found, 3) << "shapes " << i << ", " << j;
      checked += found;
    }
  }
  EXPECT_EQ(checked, 3 * 16);
}

// ---------------------------------------------------------------------------------------------
// Analytic distances against FCL

TEST(AnalyticVsFcl, BayWallMatchesLargeBox) {
  // The slab W = {2.3 < x1 < 2.5, x3 < 0.3} and the satellite (r = 2), with FCL's box
  // [2.3, 2.5] x [-L, L] x [0.3 - 2L, 0.3] standing for W; L is far beyond the grid.
  const Box wall({2.3, -kInfinity, -kInfinity}, {2.5, kInfinity, 0.3});
  const double big = 50.0;
  const CollisionShape slab = CollisionShape::box(Vector3d(0.1, big, big));
  const Isometry3d slab_pose = translation({2.4, 0.0, 0.3 - big});
  const CollisionShape satellite = CollisionShape::sphere(2.0);
  int inside = 0, outside = 0, near_corner = 0;
  std::vector<Vector3d> points;
  for (double x1 = -0.47; x1 <= 5.3001; x1 += 0.2) {
    for (double x3 = -3.0; x3 <= 3.0001; x3 += 0.25) {
      for (const double x2 : {0.0, 1.7}) points.emplace_back(x1, x2, x3);
    }
  }
  // Inside the wall, near each face and in the middle.
  for (const double x1 : {2.31, 2.35, 2.4, 2.45, 2.49}) {
    for (const double x3 : {-2.0, -0.5, 0.0, 0.2, 0.29}) points.emplace_back(x1, -0.3, x3);
  }
  // Near the top edges (2.3, *, 0.3) and (2.5, *, 0.3), on both sides. Not on them: with the
  // sphere's centre exactly on the box's surface FCL's EPA can loop or abort (see the header).
  for (const double dx : {-1e-3, -1e-6, 1e-6, 1e-3}) {
    for (const double dz : {-1e-3, -1e-6, 1e-6, 1e-3}) {
      points.emplace_back(2.3 + dx, 0.3, 0.3 + dz);
      points.emplace_back(2.5 + dx, -0.4, 0.3 + dz);
      near_corner += 2;
    }
  }
  for (const Vector3d& p : points) {
    const double analytic = dcol::geometry::sphere_box_signed_distance<double>(wall, p, 2.0);
    const DistanceResult fcl = signed_distance(slab, slab_pose, satellite, translation(p), tight());
    EXPECT_NEAR(analytic, fcl.distance, 1e-6) << "at " << p.transpose();
    const double point = analytic + 2.0;
    (point < 0 ? inside : outside)++;
    if (point < 0) {
      EXPECT_NEAR(analytic, epa_sphere_distance(slab, slab_pose, p, 2.0), 1e-6)
          << "EPA at " << p.transpose();
    }
  }
  EXPECT_GE(inside, 40);
  EXPECT_GE(outside, 1000);
  EXPECT_EQ(near_corner, 32);
}

TEST(AnalyticVsFcl, SphereBoxRandomPoses) {
  std::mt19937 rng(29);
  const Vector3d half(0.4, 0.7, 1.1);
  const CollisionShape box = CollisionShape::box(half);
  int inside = 0, penetrating = 0, separated = 0;
  for (int k = 0; k < 300; ++k) {
    const Isometry3d pose = random_pose(rng, 1.0);
    const Box analytic_box = Box::centered(half, pose);
    const double radius = 0.05 + 0.5 * (k % 7) / 7.0;
    const Vector3d centre = pose.translation() + random_pose(rng, 1.6).translation();
    const CollisionShape sphere = CollisionShape::sphere(radius);
    Vector3d gradient;
    const double analytic =
        dcol::geometry::sphere_box_signed_distance(analytic_box, centre, radius, &gradient);
    const DistanceResult fcl = signed_distance(box, pose, sphere, translation(centre), tight());
    EXPECT_NEAR(analytic, fcl.distance, 1e-6) << "trial " << k;
    // The analytic gradient is FCL's normal (from the box toward the sphere).
    if (std::abs(fcl.distance) > 1e-3) {
      EXPECT_TRUE(gradient.isApprox(fcl.normal, 1e-4)) << "trial " << k;
    }
    if (analytic + radius < 0) {
      ++inside;
      EXPECT_NEAR(analytic, epa_sphere_distance(box, pose, centre, radius), 1e-6)
          << "EPA, trial " << k;
    }
    (analytic < 0 ? penetrating : separated)++;
  }
  EXPECT_GE(inside, 20);
  EXPECT_GE(penetrating, 60);
  EXPECT_GE(separated, 60);
}

TEST(AnalyticVsFcl, CapsuleBoxRandomPoses) {
  std::mt19937 rng(31);
  const Vector3d half(0.5, 0.3, 0.8);
  const CollisionShape box = CollisionShape::box(half);
  int segment_inside = 0, penetrating = 0, separated = 0;
  for (int k = 0; k < 300; ++k) {
    const Isometry3d pose_box = random_pose(rng, 1.0);
    Isometry3d pose_capsule = random_pose(rng, 1.0);
    pose_capsule.translation() += pose_box.translation();
    const double radius = 0.05 + 0.3 * (k % 5) / 5.0;
    const double length = 0.2 + 1.5 * (k % 11) / 11.0;
    const Vector3d axis = pose_capsule.linear().col(2);
    const Vector3d a = pose_capsule.translation() - 0.5 * length * axis;
    const Vector3d b = pose_capsule.translation() + 0.5 * length * axis;
    const double analytic = dcol::geometry::capsule_box_signed_distance<double>(
        Box::centered(half, pose_box), a, b, radius);
    const DistanceResult fcl = signed_distance(
        box, pose_box, CollisionShape::capsule(radius, length), pose_capsule, tight());
    EXPECT_NEAR(analytic, fcl.distance, 1e-6) << "trial " << k;
    if (analytic + radius < 0) ++segment_inside;
    (analytic < 0 ? penetrating : separated)++;
  }
  EXPECT_GE(segment_inside, 20);
  EXPECT_GE(penetrating, 60);
  EXPECT_GE(separated, 60);
}

TEST(AnalyticVsFcl, SphereSphereRandomPoses) {
  std::mt19937 rng(37);
  for (int k = 0; k < 100; ++k) {
    const Vector3d c1 = random_pose(rng, 1.0).translation(),
                   c2 = random_pose(rng, 1.0).translation();
    const double r1 = 0.2 + 0.05 * (k % 4), r2 = 0.3 + 0.1 * (k % 3);
    const DistanceResult fcl =
        signed_distance(CollisionShape::sphere(r1), translation(c1), CollisionShape::sphere(r2),
                        translation(c2), tight());
    EXPECT_NEAR(dcol::geometry::sphere_sphere_signed_distance<double>(c1, r1, c2, r2), fcl.distance,
                1e-6);
  }
}

}  // namespace
