// Per-query cost of BodyDistance (geometry/body_distance.hpp): one pair's value and configuration
// gradient (forward kinematics of the shuttle-arm model included), for each pair kind and route,
// separated and penetrating; the same with the kExact Hessian for the analytic kinds; the FCL
// route forced on the analytic kinds, for comparison; and the shuttle hull's path-constraint
// function (3 rows) per collocation point.
//
// A shape on link 3 is brought near a shape on the inertial frame by the base translation, with
// random joints, base angles and offsets; each benchmark cycles through 128 configurations of its
// class (separated or penetrating).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "dcol/geometry/body_distance.hpp"
#include "dcol/models/shuttle_arm.hpp"
#include "dcol/models/shuttle_hull.hpp"
#include "dcol/multibody/algorithm/kinematics.hpp"
#include "dcol/multibody/data.hpp"

namespace {

using dcol::MatrixXd;
using dcol::VectorXd;
using dcol::geometry::BodyDistance;
using dcol::geometry::BodyDistanceOptions;
using dcol::geometry::BodyShape;
using dcol::geometry::DistanceHessian;
using dcol::geometry::kWorldBody;
using Eigen::Isometry3d;
using Eigen::Vector3d;

constexpr int kConfigurations = 128;

const dcol::models::ShuttleArm& shuttle() {
  static const dcol::models::ShuttleArm arm;
  return arm;
}

Isometry3d pose(const Vector3d& t, const Eigen::AngleAxisd& r = Eigen::AngleAxisd::Identity()) {
  Isometry3d x = Isometry3d::Identity();
  x.linear() = r.toRotationMatrix();
  x.translation() = t;
  return x;
}

// Shapes of comparable size (about 1 m), the moving one on link 3 at the satellite's point.
BodyShape shape(const std::string& kind, int body) {
  const Isometry3d placement =
      body == kWorldBody
          ? pose(Vector3d::Zero(), Eigen::AngleAxisd(0.3, Vector3d(1, 1, 0).normalized()))
          : pose(shuttle().satellite_point(),
                 Eigen::AngleAxisd(0.7, Vector3d(0, 1, 2).normalized()));
  if (kind == "sphere") return BodyShape::sphere(body, placement, 1.0);
  if (kind == "box") return BodyShape::box(body, placement, {1.0, 0.7, 0.5});
  if (kind == "capsule") return BodyShape::capsule(body, placement, 0.4, 2.0);
  if (kind == "cylinder") return BodyShape::cylinder(body, placement, 0.5, 2.0);
  const std::vector<Vector3d> v = {
      {-1, -0.8, -0.6}, {1.4, -0.8, -0.6}, {-1, 1.0, -0.6}, {0.2, 0.1, 1.2}};
  return BodyShape::convex_mesh(body, placement, v, {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}});
}

struct Scenario {
  BodyDistance distance;
  std::vector<VectorXd> separated;
  std::vector<VectorXd> penetrating;
};

Scenario make_scenario(const std::string& fixed, const std::string& moving,
                       const BodyDistanceOptions& options) {
  Scenario s{BodyDistance(shuttle().model(),
                          {{fixed + "-" + moving, shape(fixed, kWorldBody), shape(moving, 3), 0.0}},
                          options),
             {},
             {}};
  BodyDistance::Workspace ws = s.distance.make_workspace();
  dcol::multibody::Data<double> data(shuttle().model());
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const dcol::models::ShuttleArmParameters& p = shuttle().parameters();
  for (int trial = 0; trial < 200000; ++trial) {
    if (static_cast<int>(s.separated.size()) >= kConfigurations &&
        static_cast<int>(s.penetrating.size()) >= kConfigurations) {
      break;
    }
    VectorXd q(9);
    q.head<3>().setZero();
    q.segment<3>(3) = 0.3 * Vector3d(u(rng), u(rng), u(rng));
    for (int i = 0; i < 3; ++i) {
      q[6 + i] = p.joint_lower[i] + 0.5 * (u(rng) + 1.0) * (p.joint_upper[i] - p.joint_lower[i]);
    }
    dcol::multibody::forward_kinematics(shuttle().model(), data, q);
    const Vector3d centre = data.placement[3].act(shuttle().satellite_point());
    q.head<3>() = -centre + 2.0 * Vector3d(u(rng), u(rng), u(rng));
    const double d = s.distance.evaluate(ws, q, 0).distance;
    std::vector<VectorXd>& bucket = d > 0.0 ? s.separated : s.penetrating;
    if (static_cast<int>(bucket.size()) < kConfigurations) bucket.push_back(q);
  }
  return s;
}

void run_pair(benchmark::State& state, const Scenario& s, bool penetrating, bool hessian) {
  const std::vector<VectorXd>& qs = penetrating ? s.penetrating : s.separated;
  if (qs.empty()) {
    state.SkipWithError("no configuration of this class");
    return;
  }
  BodyDistance::Workspace ws = s.distance.make_workspace();
  VectorXd gradient(9);
  MatrixXd h(9, 9);
  std::size_t i = 0;
  for (auto _ : state) {
    const dcol::geometry::PairDistance r =
        s.distance.evaluate(ws, qs[i], 0, &gradient, hessian ? &h : nullptr);
    benchmark::DoNotOptimize(r.value);
    benchmark::DoNotOptimize(gradient.data());
    i = (i + 1) % qs.size();
  }
}

// The shuttle hull as the transcription calls it: the Jacobian (values included) and the Hessian
// of the weighted rows at one collocation point.
void run_hull_function(benchmark::State& state, DistanceHessian hessian, bool second_order) {
  dcol::models::ShuttleHullOptions options;
  options.hessian = hessian;
  const BodyDistance distance = dcol::models::shuttle_hull_distance(shuttle(), options);
  const dcol::ad::VectorFunction f = dcol::geometry::make_body_distance_function(
      "hull", distance, dcol::geometry::ConfigurationMap::joints(distance.model(), 16, 3));
  dcol::ad::VectorFunction::Workspace ws = f.make_workspace();
  std::mt19937 rng(5);
  const dcol::models::ShuttleArmParameters& p = shuttle().parameters();
  std::vector<VectorXd> zs;
  for (int k = 0; k < kConfigurations; ++k) {
    VectorXd z = VectorXd::Zero(16);
    for (int i = 0; i < 3; ++i) {
      z[3 + i] = std::uniform_real_distribution<double>(p.joint_lower[i], p.joint_upper[i])(rng);
    }
    zs.push_back(z);
  }
  VectorXd out(3), jac(f.jacobian_pattern().size()), hess(f.hessian_pattern().size());
  const VectorXd weights = VectorXd::Constant(3, 0.5);
  std::size_t i = 0;
  for (auto _ : state) {
    if (second_order) {
      f.hessian(ws, zs[i].data(), weights.data(), hess.data());
      benchmark::DoNotOptimize(hess.data());
    } else {
      f.jacobian(ws, zs[i].data(), out.data(), jac.data());
      benchmark::DoNotOptimize(jac.data());
    }
    i = (i + 1) % zs.size();
  }
}

const bool kRegistered = [] {
  struct Kind {
    const char* fixed;
    const char* moving;
  };
  const std::vector<Kind> kinds = {
      {"sphere", "sphere"},    {"box", "sphere"},      {"box", "capsule"},    {"box", "box"},
      {"mesh", "box"},         {"capsule", "capsule"}, {"capsule", "sphere"}, {"mesh", "sphere"},
      {"cylinder", "capsule"}, {"box", "cylinder"},    {"mesh", "capsule"},
  };
  BodyDistanceOptions plain;
  plain.hessian = DistanceHessian::kNone;
  BodyDistanceOptions fcl_only = plain;
  fcl_only.analytic = false;
  for (const Kind& k : kinds) {
    const std::string name = std::string(k.fixed) + "-" + k.moving;
    auto scenario = std::make_shared<Scenario>(make_scenario(k.fixed, k.moving, plain));
    std::string route = dcol::geometry::to_string(scenario->distance.route(0));
    std::replace(route.begin(), route.end(), ' ', '-');
    for (const bool penetrating : {false, true}) {
      const std::string label =
          "BodyDistance/" + name + "/" + route + "/" + (penetrating ? "penetrating" : "separated");
      benchmark::RegisterBenchmark(label.c_str(), [scenario, penetrating](benchmark::State& st) {
        run_pair(st, *scenario, penetrating, false);
      });
    }
    if (scenario->distance.route(0) != dcol::geometry::DistanceRoute::kAnalytic) continue;
    // The analytic kinds: with their exact Hessian, and through FCL instead.
    BodyDistanceOptions exact;
    exact.hessian = DistanceHessian::kExact;
    auto with_hessian = std::make_shared<Scenario>(make_scenario(k.fixed, k.moving, exact));
    auto through_fcl = std::make_shared<Scenario>(make_scenario(k.fixed, k.moving, fcl_only));
    for (const bool penetrating : {false, true}) {
      const std::string suffix = penetrating ? "penetrating" : "separated";
      benchmark::RegisterBenchmark(("BodyDistance/" + name + "/analytic+hessian/" + suffix).c_str(),
                                   [with_hessian, penetrating](benchmark::State& st) {
                                     run_pair(st, *with_hessian, penetrating, true);
                                   });
      benchmark::RegisterBenchmark(("BodyDistance/" + name + "/forced-fcl/" + suffix).c_str(),
                                   [through_fcl, penetrating](benchmark::State& st) {
                                     run_pair(st, *through_fcl, penetrating, false);
                                   });
    }
  }
  benchmark::RegisterBenchmark("ShuttleHullFunction/jacobian", [](benchmark::State& st) {
    run_hull_function(st, DistanceHessian::kExact, false);
  });
  for (const auto& [name, h] :
       {std::pair<const char*, DistanceHessian>{"kinematic", DistanceHessian::kKinematic},
        {"exact", DistanceHessian::kExact}}) {
    benchmark::RegisterBenchmark((std::string("ShuttleHullFunction/hessian/") + name).c_str(),
                                 [h = h](benchmark::State& st) { run_hull_function(st, h, true); });
  }
  return true;
}();

}  // namespace
