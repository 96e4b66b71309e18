// Analytic signed distances (point/sphere-box, capsule-box, sphere-sphere): values worked out by
// hand, gradients and Hessians against central finite differences away from kinks, continuity
// across kinks, and branch-independent sparsity patterns under tracing.
//
// Tolerances: hand values 1e-12; gradients 1e-6 against central differences with step 1e-6;
// Hessians 1e-5 against central differences of the gradient with step 1e-5; continuity: a step s
// along a path of speed at most v changes the value by at most v s (distances are 1-Lipschitz)
// plus 1e-12.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <random>
#include <type_traits>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "dcol/ad/dual.hpp"
#include "dcol/ad/dual2.hpp"
#include "dcol/ad/function.hpp"
#include "dcol/geometry/box.hpp"
#include "dcol/geometry/capsule_box_distance.hpp"
#include "dcol/geometry/point_box_distance.hpp"
#include "dcol/geometry/sphere_distance.hpp"

namespace {

using dcol::geometry::Box;
using dcol::geometry::kInfinity;
using dcol::geometry::Vector3;
using Eigen::Vector3d;
using Vec = Eigen::VectorXd;

constexpr double kWallRadius = 2.0;
constexpr double kPi = 3.14159265358979323846;

Box bay_wall() {
  return Box({2.3, -kInfinity, -kInfinity}, {2.5, kInfinity, 0.3});
}

Eigen::Isometry3d random_pose(std::mt19937& rng, double spread) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Quaterniond q(u(rng), u(rng), u(rng), u(rng));
  q.normalize();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = q.toRotationMatrix();
  pose.translation() = spread * Vector3d(u(rng), u(rng), u(rng));
  return pose;
}

Vector3d random_point(std::mt19937& rng, const Vector3d& centre, double spread) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  return centre + spread * Vector3d(u(rng), u(rng), u(rng));
}

// A scalar function of a flat input vector, in double, and its gradient by forward-mode AD.
using ScalarFn = std::function<double(const Vec&)>;
using GradientFn = std::function<Vec(const Vec&)>;

// Compares the AD gradient with central differences at each point, skipping points within one
// step of a kink (where the one-sided differences disagree). Returns the number checked.
int check_gradient(const ScalarFn& f, const GradientFn& grad, const std::vector<Vec>& points) {
  const double h = 1e-6;
  int checked = 0;
  for (const Vec& z : points) {
    const Vec g = grad(z);
    bool smooth = true;
    Vec central(z.size());
    for (int i = 0; i < z.size(); ++i) {
      Vec zp = z, zm = z;
      zp[i] += h;
      zm[i] -= h;
      const double f0 = f(z), fp = f(zp), fm = f(zm);
      const double forward = (fp - f0) / h, backward = (f0 - fm) / h;
      if (std::abs(forward - backward) > 1e-4) smooth = false;
      central[i] = (fp - fm) / (2 * h);
    }
    if (!smooth) continue;
    ++checked;
    for (int i = 0; i < z.size(); ++i) {
      EXPECT_NEAR(g[i], central[i], 1e-6) << "component " << i << " at " << z.transpose();
    }
  }
  return checked;
}

Vector3d head3(const Vec& z, int offset) {
  return z.segment<3>(offset);
}

// ---------------------------------------------------------------------------------------------
// Hand values

TEST(PointBox, BayWallValuesByHand) {
  const Box wall = bay_wall();
  Vector3d g;
  // Outside, nearest the side face x1 = 2.3.
  EXPECT_NEAR(dcol::geometry::point_box_signed_distance(wall, Vector3d(2.0, 5.0, 0.0), &g), 0.3,
              1e-12);
  EXPECT_TRUE(g.isApprox(Vector3d(-1, 0, 0), 1e-12));
  // Outside above the top edge (2.3, *, 0.3): corner region in x1-x3.
  EXPECT_NEAR(dcol::geometry::point_box_signed_distance(wall, Vector3d(2.0, -7.0, 1.0), &g),
              std::sqrt(0.3 * 0.3 + 0.7 * 0.7), 1e-12);
  EXPECT_TRUE(g.isApprox(Vector3d(-0.3, 0, 0.7) / std::sqrt(0.58), 1e-12));
  // Above the top face.
  EXPECT_NEAR(dcol::geometry::point_box_signed_distance(wall, Vector3d(2.45, 0.0, 0.8), &g), 0.5,
              1e-12);
  EXPECT_TRUE(g.isApprox(Vector3d(0, 0, 1), 1e-12));
  // Inside, nearest the top face.
  EXPECT_NEAR(dcol::geometry::point_box_signed_distance(wall, Vector3d(2.42, 3.0, 0.25), &g), -0.05,
              1e-12);
  EXPECT_TRUE(g.isApprox(Vector3d(0, 0, 1), 1e-12));
  // Inside on the medial plane x1 = 2.4: the tie-break picks the lower x1 face.
  EXPECT_NEAR(dcol::geometry::point_box_signed_distance(wall, Vector3d(2.4, 0.0, -4.0), &g), -0.1,
              1e-12);
  EXPECT_TRUE(g.isApprox(Vector3d(-1, 0, 0), 1e-12));
  // The spec's Delta: the satellite (r = 2) just clear of the wall.
  EXPECT_NEAR(dcol::geometry::sphere_box_signed_distance(wall, Vector3d(0.29, 0.0, 0.0), 2.0, &g),
              0.01, 1e-12);
  // On the boundary: zero, gradient the outward normal of the face touched.
  EXPECT_NEAR(dcol::geometry::point_box_signed_distance(wall, Vector3d(2.5, 1.0, -1.0), &g), 0.0,
              1e-15);
  EXPECT_TRUE(g.isApprox(Vector3d(1, 0, 0), 1e-12));
}

TEST(PointBox, OrientedBoxValuesByHand) {
  // Half extents (1, 2, 3), rotated 90 degrees about z and moved to (5, 0, 0): its local x axis is
  // world y.
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(kPi / 2, Vector3d::UnitZ()).toRotationMatrix();
  pose.translation() = Vector3d(5, 0, 0);
  const Box box = Box::centered(Vector3d(1, 2, 3), pose);
  Vector3d g;
  // World point (5, 4, 0) is local (4, 0, 0): 3 beyond the local x face.
  EXPECT_NEAR(dcol::geometry::point_box_signed_distance(box, Vector3d(5, 4, 0), &g), 3.0, 1e-12);
  EXPECT_TRUE(g.isApprox(Vector3d(0, 1, 0), 1e-12));
  // World (8, 0, 0) is local (0, -3, 0): 1 beyond the local -y face (world +x).
  EXPECT_NEAR(dcol::geometry::point_box_signed_distance(box, Vector3d(8, 0, 0), &g), 1.0, 1e-12);
  EXPECT_TRUE(g.isApprox(Vector3d(1, 0, 0), 1e-12));
  // The centre: 1 from the nearest (local x) faces.
  EXPECT_NEAR(dcol::geometry::point_box_signed_distance(box, Vector3d(5, 0, 0), &g), -1.0, 1e-12);
}

TEST(CapsuleBox, PenetrationDepthByHand) {
  // A long needle through a cube's centre, along local x: the depth is the cube's half width.
  const Box cube = Box::centered(Vector3d(1, 1, 1));
  EXPECT_NEAR(dcol::geometry::segment_box_signed_distance<double>(cube, Vector3d(-5, 0, 0),
                                                                  Vector3d(5, 0, 0)),
              -1.0, 1e-12);
  // A short segment inside: pushing it out along x costs 1 + 0.5.
  const Box tall = Box::centered(Vector3d(1, 2, 3));
  EXPECT_NEAR(dcol::geometry::segment_box_signed_distance<double>(tall, Vector3d(-0.5, 0, 0),
                                                                  Vector3d(0.5, 0, 0)),
              -1.5, 1e-12);
  // A needle along the diagonal of the x-z cross-section of a box deep in y: the cheapest escape
  // is perpendicular to the needle in the x-z plane, by the corner's distance sqrt(2). Only the
  // cross axis e_y x d finds it.
  const Box deep = Box::centered(Vector3d(1, 5, 1));
  const Vector3d d = Vector3d(1, 0, 1).normalized() * 5.0;
  EXPECT_NEAR(dcol::geometry::segment_box_signed_distance<double>(deep, -d, d), -std::sqrt(2.0),
              1e-12);
  // Separated: a segment parallel to the top face at height 4 over a cube.
  EXPECT_NEAR(dcol::geometry::capsule_box_signed_distance<double>(cube, Vector3d(-3, 0, 4),
                                                                  Vector3d(3, 0, 4), 0.5),
              2.5, 1e-12);
  // Separated, nearest to a cube's edge: segment from (2, 2, -3) to (2, 2, 3).
  EXPECT_NEAR(dcol::geometry::segment_box_signed_distance<double>(cube, Vector3d(2, 2, -3),
                                                                  Vector3d(2, 2, 3)),
              std::sqrt(2.0), 1e-12);
  // Degenerate segment: a point.
  EXPECT_NEAR(dcol::geometry::segment_box_signed_distance<double>(cube, Vector3d(0.2, 0, 0),
                                                                  Vector3d(0.2, 0, 0)),
              -0.8, 1e-12);
}

TEST(SphereSphere, ValuesByHand) {
  Vector3d g1, g2;
  EXPECT_NEAR(dcol::geometry::sphere_sphere_signed_distance(Vector3d(0, 0, 0), 1.0,
                                                            Vector3d(3, 4, 0), 2.0, &g1, &g2),
              2.0, 1e-12);
  EXPECT_TRUE(g2.isApprox(Vector3d(0.6, 0.8, 0), 1e-12));
  EXPECT_TRUE(g1.isApprox(-g2, 1e-12));
  // Coincident centres: minus the sum of radii, gradient by the documented tie-break.
  EXPECT_NEAR(dcol::geometry::sphere_sphere_signed_distance(Vector3d(1, 1, 1), 1.0,
                                                            Vector3d(1, 1, 1), 2.0, &g1, &g2),
              -3.0, 1e-12);
  EXPECT_TRUE(g2.isApprox(Vector3d(1, 0, 0), 1e-12));
  EXPECT_TRUE(g1.isApprox(Vector3d(-1, 0, 0), 1e-12));
}

TEST(GeometryBox, RejectsBadInput) {
  EXPECT_THROW(Box(Vector3d(0, 0, 0), Vector3d(1, 0, 1)), dcol::InputError);
  EXPECT_THROW(Box(Vector3d(0, 0, std::nan("")), Vector3d(1, 1, 1)), dcol::InputError);
  EXPECT_THROW(Box(Vector3d::Constant(-kInfinity), Vector3d::Constant(kInfinity)),
               dcol::InputError);
  Eigen::Isometry3d sheared = Eigen::Isometry3d::Identity();
  sheared.linear()(0, 1) = 0.1;
  EXPECT_THROW(Box::centered(Vector3d(1, 1, 1), sheared), dcol::InputError);
  Eigen::Isometry3d mirrored = Eigen::Isometry3d::Identity();
  mirrored.linear()(2, 2) = -1.0;
  EXPECT_THROW(Box::centered(Vector3d(1, 1, 1), mirrored), dcol::InputError);
  EXPECT_NO_THROW(Box(Vector3d(0, -kInfinity, -kInfinity), Vector3d(kInfinity, kInfinity, 1)));
}

// ---------------------------------------------------------------------------------------------
// Gradients against finite differences

struct BoxCase {
  const char* name;
  Box box;
  Vector3d centre;  // where to sample
  double spread;
};

std::vector<BoxCase> box_cases() {
  std::mt19937 rng(7);
  const Eigen::Isometry3d pose = random_pose(rng, 1.0);
  return {
      {"bay wall", bay_wall(), Vector3d(2.4, 0.0, 0.3), 1.0},
      {"oriented box", Box::centered(Vector3d(0.5, 1.0, 1.5), pose), pose.translation(), 3.0},
      {"half-space", Box(Vector3d(-kInfinity, -kInfinity, 0.0), Vector3d::Constant(kInfinity)),
       Vector3d::Zero(), 1.0},
      {"quadrant", Box(Vector3d(0.0, 0.0, -kInfinity), Vector3d::Constant(kInfinity), pose),
       pose.translation(), 1.0},
  };
}

TEST(PointBox, GradientMatchesFiniteDifferences) {
  for (const BoxCase& c : box_cases()) {
    std::mt19937 rng(11);
    std::vector<Vec> points;
    for (int k = 0; k < 400; ++k) points.push_back(random_point(rng, c.centre, c.spread));
    const ScalarFn f = [&](const Vec& z) {
      return dcol::geometry::sphere_box_signed_distance<double>(c.box, head3(z, 0), kWallRadius);
    };
    const GradientFn grad = [&](const Vec& z) {
      Vector3d g;
      dcol::geometry::sphere_box_signed_distance(c.box, head3(z, 0), kWallRadius, &g);
      return Vec(g);
    };
    const int checked = check_gradient(f, grad, points);
    EXPECT_GE(checked, 380) << c.name;
  }
}

TEST(CapsuleBox, GradientMatchesFiniteDifferences) {
  for (const BoxCase& c : box_cases()) {
    std::mt19937 rng(13);
    std::vector<Vec> points;
    for (int k = 0; k < 400; ++k) {
      Vec z(6);
      z << random_point(rng, c.centre, c.spread), random_point(rng, c.centre, c.spread);
      points.push_back(z);
    }
    const ScalarFn f = [&](const Vec& z) {
      return dcol::geometry::capsule_box_signed_distance<double>(c.box, head3(z, 0), head3(z, 3),
                                                                 0.25);
    };
    const GradientFn grad = [&](const Vec& z) {
      Vector3d ga, gb;
      dcol::geometry::capsule_box_signed_distance(c.box, head3(z, 0), head3(z, 3), 0.25, &ga, &gb);
      Vec g(6);
      g << ga, gb;
      return g;
    };
    const int checked = check_gradient(f, grad, points);
    EXPECT_GE(checked, 360) << c.name;
  }
}

TEST(CapsuleBox, GradientCoversBothSidesOfContact) {
  // The random cases above must have exercised both methods; count them here so that a change
  // in sampling cannot silently drop one.
  for (const BoxCase& c : box_cases()) {
    std::mt19937 rng(13);
    int inside = 0, outside = 0;
    for (int k = 0; k < 400; ++k) {
      const Vector3d a = random_point(rng, c.centre, c.spread);
      const Vector3d b = random_point(rng, c.centre, c.spread);
      (dcol::geometry::segment_box_signed_distance<double>(c.box, a, b) < 0 ? inside : outside)++;
    }
    EXPECT_GE(inside, 40) << c.name;
    EXPECT_GE(outside, 40) << c.name;
  }
}

TEST(SphereSphere, GradientMatchesFiniteDifferences) {
  std::mt19937 rng(17);
  std::vector<Vec> points;
  for (int k = 0; k < 200; ++k) {
    Vec z(6);
    z << random_point(rng, Vector3d::Zero(), 2.0), random_point(rng, Vector3d::Zero(), 2.0);
    points.push_back(z);
  }
  const ScalarFn f = [](const Vec& z) {
    return dcol::geometry::sphere_sphere_signed_distance<double>(head3(z, 0), 0.5, head3(z, 3),
                                                                 1.0);
  };
  const GradientFn grad = [](const Vec& z) {
    Vector3d g1, g2;
    dcol::geometry::sphere_sphere_signed_distance(head3(z, 0), 0.5, head3(z, 3), 1.0, &g1, &g2);
    Vec g(6);
    g << g1, g2;
    return g;
  };
  EXPECT_EQ(check_gradient(f, grad, points), 200);
}

// Second derivatives through Dual2: the corner region of the wall (sqrt of squares) and capsules
// whose nearest segment point is a stationary point inside a piece (t* depends on the ends).
TEST(CapsuleBox, HessianMatchesFiniteDifferencesOfGradient) {
  using D2 = dcol::ad::Dual2<6>;
  const Box cube = Box::centered(Vector3d(1, 1, 1));
  // The segment's nearest point is interior and faces an edge: t* moves with both ends.
  const std::vector<Vec> points = {
      (Vec(6) << 3.0, 2.5, -1.5, 2.0, 1.5, 2.5).finished(),
      (Vec(6) << -2.0, 1.8, 0.3, 2.2, 2.4, -0.2).finished(),
      (Vec(6) << 1.7, -3.0, 2.1, 1.9, 3.0, 1.6).finished(),
  };
  const double h = 1e-5;
  for (const Vec& z : points) {
    std::array<D2, 6> in;
    for (int i = 0; i < 6; ++i) in[i] = D2(z[i], i);
    const D2 r = dcol::geometry::capsule_box_signed_distance(cube, Vector3<D2>(in[0], in[1], in[2]),
                                                             Vector3<D2>(in[3], in[4], in[5]), 0.1);
    auto gradient = [&](const Vec& p) {
      Vector3d ga, gb;
      dcol::geometry::capsule_box_signed_distance(cube, head3(p, 0), head3(p, 3), 0.1, &ga, &gb);
      Vec g(6);
      g << ga, gb;
      return g;
    };
    double largest = 0.0;
    for (int j = 0; j < 6; ++j) {
      Vec zp = z, zm = z;
      zp[j] += h;
      zm[j] -= h;
      const Vec column = (gradient(zp) - gradient(zm)) / (2 * h);
      for (int i = 0; i < 6; ++i) {
        const int a = std::max(i, j), b = std::min(i, j);
        EXPECT_NEAR(r.h[a * (a + 1) / 2 + b], column[i], 1e-5) << "entry " << i << "," << j;
        largest = std::max(largest, std::abs(column[i]));
      }
    }
    EXPECT_GT(largest, 1e-2) << "the check needs curvature to be meaningful";
  }
}

TEST(PointBox, HessianMatchesFiniteDifferencesOfGradient) {
  using D2 = dcol::ad::Dual2<3>;
  const Box wall = bay_wall();
  const Vector3d p(1.6, 0.4, 1.1);  // beyond the top edge: sqrt of two squares
  const D2 r = dcol::geometry::point_box_signed_distance(
      wall, Vector3<D2>(D2(p[0], 0), D2(p[1], 1), D2(p[2], 2)));
  const double h = 1e-5;
  for (int j = 0; j < 3; ++j) {
    Vector3d pp = p, pm = p, gp, gm;
    pp[j] += h;
    pm[j] -= h;
    dcol::geometry::point_box_signed_distance(wall, pp, &gp);
    dcol::geometry::point_box_signed_distance(wall, pm, &gm);
    const Vector3d column = (gp - gm) / (2 * h);
    for (int i = 0; i < 3; ++i) {
      const int a = std::max(i, j), b = std::min(i, j);
      EXPECT_NEAR(r.h[a * (a + 1) / 2 + b], column[i], 1e-5);
    }
  }
  EXPECT_GT(std::abs(r.h[0]), 0.1);
}

// ---------------------------------------------------------------------------------------------
// Continuity across kinks

// Walks a path through the kinks in fine steps; each step may change the value by at most
// (the path's speed) * step.
void expect_lipschitz_along(const std::function<double(double)>& f, double speed, int steps,
                            const char* what) {
  const double ds = 1.0 / steps;
  double previous = f(0.0);
  double largest = 0.0;
  for (int k = 1; k <= steps; ++k) {
    const double current = f(k * ds);
    largest = std::max(largest, std::abs(current - previous) / (speed * ds));
    previous = current;
  }
  EXPECT_LE(largest, 1.0 + 1e-6) << what;
}

TEST(PointBox, ContinuousAcrossKinks) {
  const Box wall = bay_wall();
  auto delta = [&](const Vector3d& p) {
    return dcol::geometry::sphere_box_signed_distance<double>(wall, p, kWallRadius);
  };
  // Straight paths at unit speed through: the inside medial plane x1 = 2.4; the top edge
  // (2.3, *, 0.3) from outside to inside; the medial set between the top and the side faces; the
  // top face.
  const std::vector<std::pair<Vector3d, Vector3d>> paths = {
      {Vector3d(2.31, 0, -1), Vector3d(2.49, 0, -1)},
      {Vector3d(2.0, 0, 0.6), Vector3d(2.45, 0, 0.15)},
      {Vector3d(2.31, 0, 0.1), Vector3d(2.31, 0, 0.299)},
      {Vector3d(2.35, 0, 0.5), Vector3d(2.42, 0, 0.05)},
      {Vector3d(2.0, 1.0, 0.31), Vector3d(2.6, -1.0, 0.29)},
  };
  for (const auto& [from, to] : paths) {
    const double length = (to - from).norm();
    expect_lipschitz_along([&](double s) { return delta(from + s * (to - from)); }, length, 20000,
                           "point-box path");
  }
  // At a kink the gradient is that of one adjacent piece: on the medial plane, the lower x1 face.
  const double s = 1e-7;
  Vector3d g_kink, g_left, g_right;
  dcol::geometry::point_box_signed_distance(wall, Vector3d(2.4, 0, -1), &g_kink);
  dcol::geometry::point_box_signed_distance(wall, Vector3d(2.4 - s, 0, -1), &g_left);
  dcol::geometry::point_box_signed_distance(wall, Vector3d(2.4 + s, 0, -1), &g_right);
  EXPECT_TRUE(g_kink.isApprox(g_left, 1e-12));
  EXPECT_FALSE(g_kink.isApprox(g_right, 1e-3));
  // Values on both sides of each kink agree to O(step).
  for (const double step : {1e-3, 1e-5, 1e-7}) {
    EXPECT_LE(std::abs(delta(Vector3d(2.4 - step, 0, -1)) - delta(Vector3d(2.4 + step, 0, -1))),
              2 * step + 1e-12);
    EXPECT_LE(std::abs(delta(Vector3d(2.3 - step, 0, 0.3 + step)) -
                       delta(Vector3d(2.3 + step, 0, 0.3 - step))),
              2 * std::sqrt(2.0) * step + 1e-12);
    EXPECT_LE(std::abs(delta(Vector3d(2.5 - step, 0, -1)) - delta(Vector3d(2.5 + step, 0, -1))),
              2 * step + 1e-12);
  }
}

TEST(CapsuleBox, ContinuousAcrossKinks) {
  // Rigid capsule motions through an oriented box: translations cross the touch switch, the SAT
  // axes' changes and the piece changes; rotations about the box centre sweep the ends at a speed
  // bounded by their distance from it.
  std::mt19937 rng(23);
  const Eigen::Isometry3d pose = random_pose(rng, 0.5);
  const Box box = Box::centered(Vector3d(0.6, 1.0, 0.4), pose);
  for (int trial = 0; trial < 30; ++trial) {
    const Vector3d a = random_point(rng, Vector3d::Zero(), 1.0);
    const Vector3d b = random_point(rng, Vector3d::Zero(), 1.0);
    const Vector3d from = random_point(rng, Vector3d::Zero(), 3.0);
    const Vector3d to = -from;
    expect_lipschitz_along(
        [&](double s) {
          const Vector3d shift = from + s * (to - from);
          return dcol::geometry::capsule_box_signed_distance<double>(box, a + shift, b + shift,
                                                                     0.2);
        },
        (to - from).norm(), 4000, "capsule translation");
    const Vector3d axis = random_point(rng, Vector3d::Zero(), 1.0).normalized();
    const double radius_of_motion =
        std::max((a - pose.translation()).norm(), (b - pose.translation()).norm());
    expect_lipschitz_along(
        [&](double s) {
          const Eigen::Matrix3d r = Eigen::AngleAxisd(2 * kPi * s, axis).toRotationMatrix();
          const Vector3d c = pose.translation();
          return dcol::geometry::capsule_box_signed_distance<double>(box, c + r * (a - c),
                                                                     c + r * (b - c), 0.2);
        },
        2 * kPi * radius_of_motion, 4000, "capsule rotation");
  }
}

TEST(SphereSphere, ContinuousThroughCoincidentCentres) {
  expect_lipschitz_along(
      [](double s) {
        return dcol::geometry::sphere_sphere_signed_distance<double>(
            Vector3d::Zero(), 1.0, Vector3d(-1 + 2 * s, 0.5 - s, 0.0), 0.5);
      },
      std::sqrt(5.0), 10001, "sphere-sphere");
}

// ---------------------------------------------------------------------------------------------
// Sparsity patterns do not depend on the branch taken at the tracing points

TEST(GeometryTracing, PatternsAreBranchIndependent) {
  // The point enters through an affine map whose nominal values put it deep inside the wall's
  // x1 = const face region, where the value depends on x1 only.
  const Box wall = bay_wall();
  const auto wall_function =
      dcol::ad::make_ad_function("bay wall", 3, 1, [wall](const auto& z, auto& out) {
        using T = std::decay_t<decltype(z[0])>;
        const Vector3<T> p(T(0.01) * z[0] - 10.0, 0.01 * z[1], 0.01 * z[2] - 5.0);
        out[0] = dcol::geometry::sphere_box_signed_distance(wall, p, kWallRadius);
      });
  EXPECT_EQ(wall_function.jacobian_pattern().size(), 3u);
  EXPECT_EQ(wall_function.hessian_pattern().size(), 6u);

  const Box cube = Box::centered(Vector3d(1, 1, 1));
  const auto capsule_function =
      dcol::ad::make_ad_function("capsule", 6, 1, [cube](const auto& z, auto& out) {
        using T = std::decay_t<decltype(z[0])>;
        const Vector3<T> a(z[0] + 20.0, z[1], z[2]), b(z[3] + 20.0, z[4], z[5]);
        out[0] = dcol::geometry::capsule_box_signed_distance(cube, a, b, 0.1);
      });
  EXPECT_EQ(capsule_function.jacobian_pattern().size(), 6u);
  EXPECT_EQ(capsule_function.hessian_pattern().size(), 21u);

  // And the derivative engine's values agree with the direct gradient at a corner-region point.
  auto ws = wall_function.make_workspace();
  const Vector3d z(1200.0, 30.0, 600.0);  // p = (2.0, 0.3, 1.0)
  double out = 0.0;
  double jac[3];
  wall_function.jacobian(ws, z.data(), &out, jac);
  Vector3d g;
  const double direct =
      dcol::geometry::sphere_box_signed_distance(wall, Vector3d(2.0, 0.3, 1.0), kWallRadius, &g);
  EXPECT_NEAR(out, direct, 1e-12);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(jac[i], 0.01 * g[i], 1e-12);
}

}  // namespace
