// Per-query cost of the signed distances: the analytic ones in double and with Dual<16> (as the
// derivative engine runs them for a 16-input block), and the FCL bridge for separated, shallowly
// penetrating (a sphere's or capsule's core still clear: no EPA) and deeply penetrating (EPA)
// pairs (a sphere's centre inside: computed by the bridge; a capsule's segment inside, box-box,
// cylinder-box: FCL's EPA). Each benchmark cycles through 256 precomputed configurations.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include <Eigen/Geometry>

#include "dcol/ad/dual.hpp"
#include "dcol/geometry/box.hpp"
#include "dcol/geometry/capsule_box_distance.hpp"
#include "dcol/geometry/fcl_distance.hpp"
#include "dcol/geometry/point_box_distance.hpp"
#include "dcol/geometry/sphere_distance.hpp"

namespace {

using dcol::geometry::Box;
using dcol::geometry::CollisionShape;
using dcol::geometry::kInfinity;
using dcol::geometry::Vector3;
using Eigen::Isometry3d;
using Eigen::Vector3d;
using D16 = dcol::ad::Dual<16>;

constexpr int kConfigurations = 256;

Isometry3d random_pose(std::mt19937& rng, double spread) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Quaterniond q(u(rng), u(rng), u(rng), u(rng));
  q.normalize();
  Isometry3d pose = Isometry3d::Identity();
  pose.linear() = q.toRotationMatrix();
  pose.translation() = spread * Vector3d(u(rng), u(rng), u(rng));
  return pose;
}

Isometry3d translation(const Vector3d& t) {
  Isometry3d pose = Isometry3d::Identity();
  pose.translation() = t;
  return pose;
}

Vector3<D16> seeded(const Vector3d& p, int first) {
  return Vector3<D16>(D16(p[0], first), D16(p[1], first + 1), D16(p[2], first + 2));
}

const Box& bay_wall() {
  static const Box wall({2.3, -kInfinity, -kInfinity}, {2.5, kInfinity, 0.3});
  return wall;
}

// Satellite centres around the wall: outside, in the corner regions, and inside.
const std::vector<Vector3d>& wall_points() {
  static const std::vector<Vector3d> points = [] {
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> x1(-0.5, 5.0), x3(-2.0, 3.0), x2(-5.0, 5.0);
    std::vector<Vector3d> p;
    for (int k = 0; k < kConfigurations; ++k) p.emplace_back(x1(rng), x2(rng), x3(rng));
    return p;
  }();
  return points;
}

struct Segment {
  Vector3d a, b;
};

// Capsules (radius 0.1) around a unit-ish oriented box, about half of them penetrating.
const Box& capsule_box() {
  static const Box box = [] {
    std::mt19937 rng(2);
    return Box::centered(Vector3d(0.5, 0.3, 0.8), random_pose(rng, 0.2));
  }();
  return box;
}
const std::vector<Segment>& capsule_segments() {
  static const std::vector<Segment> segments = [] {
    std::mt19937 rng(3);
    std::vector<Segment> s;
    for (int k = 0; k < kConfigurations; ++k) {
      const Vector3d c = random_pose(rng, 1.0).translation();
      const Vector3d d = 0.6 * random_pose(rng, 1.0).translation();
      s.push_back({c - d, c + d});
    }
    return s;
  }();
  return segments;
}

void BM_WallDistance_Double(benchmark::State& state) {
  const auto& points = wall_points();
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        dcol::geometry::sphere_box_signed_distance<double>(bay_wall(), points[k], 2.0));
    k = (k + 1) % points.size();
  }
}
BENCHMARK(BM_WallDistance_Double);

void BM_WallDistance_Dual16(benchmark::State& state) {
  const auto& points = wall_points();
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        dcol::geometry::sphere_box_signed_distance(bay_wall(), seeded(points[k], 0), 2.0));
    k = (k + 1) % points.size();
  }
}
BENCHMARK(BM_WallDistance_Dual16);

void BM_OrientedBoxPoint_Double(benchmark::State& state) {
  const auto& segments = capsule_segments();
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        dcol::geometry::sphere_box_signed_distance<double>(capsule_box(), segments[k].a, 0.1));
    k = (k + 1) % segments.size();
  }
}
BENCHMARK(BM_OrientedBoxPoint_Double);

void BM_CapsuleBox_Double(benchmark::State& state) {
  const auto& segments = capsule_segments();
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(dcol::geometry::capsule_box_signed_distance<double>(
        capsule_box(), segments[k].a, segments[k].b, 0.1));
    k = (k + 1) % segments.size();
  }
}
BENCHMARK(BM_CapsuleBox_Double);

void BM_CapsuleBox_Dual16(benchmark::State& state) {
  const auto& segments = capsule_segments();
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(dcol::geometry::capsule_box_signed_distance(
        capsule_box(), seeded(segments[k].a, 0), seeded(segments[k].b, 3), 0.1));
    k = (k + 1) % segments.size();
  }
}
BENCHMARK(BM_CapsuleBox_Dual16);

void BM_SphereSphere_Double(benchmark::State& state) {
  const auto& segments = capsule_segments();
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(dcol::geometry::sphere_sphere_signed_distance<double>(
        segments[k].a, 0.3, segments[k].b, 0.4));
    k = (k + 1) % segments.size();
  }
}
BENCHMARK(BM_SphereSphere_Double);

// FCL: shape B placed around shape A, keeping the configurations whose signed distance d falls
// in the band: separated (d > 0), shallow (-margin < d < 0: the sphere's or capsule's core still
// clear) or deep (d < -margin), where margin is the sum of the ball radii.
enum class Band { kSeparated, kShallow, kDeep };

struct FclCase {
  CollisionShape a, b;
  std::vector<Isometry3d> poses_a, poses_b;
};

FclCase make_case(const CollisionShape& a, const CollisionShape& b, double margin, Band band) {
  FclCase c{a, b, {}, {}};
  std::mt19937 rng(4);
  while (static_cast<int>(c.poses_a.size()) < kConfigurations) {
    const Isometry3d pa = random_pose(rng, 0.3);
    const Isometry3d pb = random_pose(rng, 1.2);
    const double d = dcol::geometry::signed_distance(a, pa, b, pb).distance;
    const bool keep = band == Band::kSeparated ? d > 0.0
                      : band == Band::kShallow ? d < 0.0 && d > -margin
                                               : d < -margin;
    if (keep) {
      c.poses_a.push_back(pa);
      c.poses_b.push_back(pb);
    }
  }
  return c;
}

void run_fcl(benchmark::State& state, const FclCase& c) {
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(dcol::geometry::signed_distance(c.a, c.poses_a[k], c.b, c.poses_b[k]));
    k = (k + 1) % c.poses_a.size();
  }
}

const CollisionShape& unit_box() {
  static const CollisionShape box = CollisionShape::box(Vector3d(0.5, 0.3, 0.8));
  return box;
}

void BM_Fcl_SphereBox(benchmark::State& state) {
  static const FclCase cases[] = {
      make_case(unit_box(), CollisionShape::sphere(0.4), 0.4, Band::kSeparated),
      make_case(unit_box(), CollisionShape::sphere(0.4), 0.4, Band::kShallow),
      make_case(unit_box(), CollisionShape::sphere(0.4), 0.4, Band::kDeep)};
  run_fcl(state, cases[state.range(0)]);
}
BENCHMARK(BM_Fcl_SphereBox)->ArgName("separated0_shallow1_deep2")->DenseRange(0, 2);

void BM_Fcl_CapsuleBox(benchmark::State& state) {
  static const FclCase cases[] = {
      make_case(unit_box(), CollisionShape::capsule(0.2, 1.0), 0.2, Band::kSeparated),
      make_case(unit_box(), CollisionShape::capsule(0.2, 1.0), 0.2, Band::kShallow),
      make_case(unit_box(), CollisionShape::capsule(0.2, 1.0), 0.2, Band::kDeep)};
  run_fcl(state, cases[state.range(0)]);
}
BENCHMARK(BM_Fcl_CapsuleBox)->ArgName("separated0_shallow1_deep2")->DenseRange(0, 2);

void BM_Fcl_BoxBox(benchmark::State& state) {
  static const FclCase cases[] = {
      make_case(unit_box(), CollisionShape::box(Vector3d(0.2, 0.4, 0.3)), 0.0, Band::kSeparated),
      make_case(unit_box(), CollisionShape::box(Vector3d(0.2, 0.4, 0.3)), 0.0, Band::kDeep)};
  run_fcl(state, cases[state.range(0)]);
}
BENCHMARK(BM_Fcl_BoxBox)->ArgName("separated0_penetrating1")->DenseRange(0, 1);

void BM_Fcl_CylinderBox(benchmark::State& state) {
  static const FclCase cases[] = {
      make_case(unit_box(), CollisionShape::cylinder(0.2, 1.0), 0.0, Band::kSeparated),
      make_case(unit_box(), CollisionShape::cylinder(0.2, 1.0), 0.0, Band::kDeep)};
  run_fcl(state, cases[state.range(0)]);
}
BENCHMARK(BM_Fcl_CylinderBox)->ArgName("separated0_penetrating1")->DenseRange(0, 1);

// The bay wall as FCL sees it in the tests: a 0.2 x 100 x 100 box against the satellite, outside
// (FCL's closed form) and with the centre inside (the bridge's own depth).
void BM_Fcl_WallAsLargeBox(benchmark::State& state) {
  static const CollisionShape slab = CollisionShape::box(Vector3d(0.1, 50.0, 50.0));
  static const CollisionShape satellite = CollisionShape::sphere(2.0);
  const Isometry3d slab_pose = translation({2.4, 0.0, 0.3 - 50.0});
  // Outside the wall (core route) or the centre inside it (EPA).
  const bool inside = state.range(0) == 1;
  std::vector<Isometry3d> poses;
  for (const Vector3d& p : wall_points()) {
    const bool in_wall = bay_wall().lower().x() < p.x() && p.x() < bay_wall().upper().x() &&
                         p.z() < bay_wall().upper().z();
    if (!inside && !in_wall) poses.push_back(translation(p));
  }
  if (inside) {
    for (int k = 0; k < 16; ++k) poses.push_back(translation({2.31 + 0.011 * k, 0.5, -0.1 * k}));
  }
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(dcol::geometry::signed_distance(slab, slab_pose, satellite, poses[k]));
    k = (k + 1) % poses.size();
  }
}
BENCHMARK(BM_Fcl_WallAsLargeBox)->ArgName("outside0_inside1")->DenseRange(0, 1);

}  // namespace
