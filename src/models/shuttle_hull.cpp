// The shuttle hull constraint set (models/shuttle_hull.hpp).
#include "dcol/models/shuttle_hull.hpp"

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "dcol/core/error.hpp"

namespace dcol::models {

namespace {

// A capsule's frame on a link: its axis z along the link's direction, centred on the link.
Eigen::Isometry3d link_capsule_placement(const ShuttleArmParameters::Link& link) {
  const Eigen::Vector3d d = link.direction.normalized();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d).toRotationMatrix();
  pose.translation() = 0.5 * link.length * d;
  return pose;
}

void require_margin(const char* what, double margin) {
  if (!(std::isfinite(margin) && margin >= 0.0)) {
    throw InputError(std::string("shuttle hull: the ") + what +
                     " margin must be finite and non-negative, got " + std::to_string(margin));
  }
}

}  // namespace

ShuttleHullBox shuttle_hull_box(const ShuttleArmParameters& parameters) {
  const ShuttleArmParameters::Wall& wall = parameters.wall;
  const Eigen::Vector3d& size = parameters.shuttle_size;
  return ShuttleHullBox{Eigen::Vector3d(-wall.x1_max, -0.5 * size[1], wall.x3_max - size[2]),
                        Eigen::Vector3d(wall.x1_max, 0.5 * size[1], wall.x3_max)};
}

geometry::BodyDistance shuttle_hull_distance(const ShuttleArm& arm,
                                             const ShuttleHullOptions& options) {
  using geometry::BodyShape;
  const ShuttleArmParameters& p = arm.parameters();
  require_margin("link", options.link_margin);
  require_margin("satellite", options.satellite_margin);
  ShuttleHullBox hull{options.lower, options.upper};
  if (options.lower == options.upper) hull = shuttle_hull_box(p);
  if (!(hull.lower.array() < hull.upper.array()).all() || !hull.lower.allFinite() ||
      !hull.upper.allFinite()) {
    throw InputError("shuttle hull: the hull box needs finite lower < upper in every axis");
  }
  Eigen::Isometry3d hull_pose = Eigen::Isometry3d::Identity();
  hull_pose.translation() = 0.5 * (hull.lower + hull.upper);
  const BodyShape box = BodyShape::box(0, hull_pose, 0.5 * (hull.upper - hull.lower));

  const multibody::Model& model = arm.model();
  std::vector<geometry::BodyShapePair> pairs;
  const char* names[2] = {"link2", "link3"};
  const bool enabled[2] = {options.link2, options.link3};
  for (int i = 0; i < 2; ++i) {
    if (!enabled[i]) continue;
    const ShuttleArmParameters::Link& link = p.links[i + 1];
    const int body = model.body_id(names[i]);
    pairs.push_back(
        {names[i], box,
         BodyShape::capsule(body, link_capsule_placement(link), link.radius, link.length),
         options.link_margin});
  }
  if (options.satellite) {
    Eigen::Isometry3d centre = Eigen::Isometry3d::Identity();
    centre.translation() = arm.satellite_point();
    pairs.push_back({"satellite", box,
                     BodyShape::sphere(arm.satellite_body(), centre, p.satellite_radius),
                     options.satellite_margin});
  }
  if (pairs.empty()) throw InputError("shuttle hull: no pair is enabled");
  geometry::BodyDistanceOptions distance_options;
  distance_options.hessian = options.hessian;
  return geometry::BodyDistance(model, std::move(pairs), distance_options);
}

void add_shuttle_hull_constraints(ocp::Phase& phase, const ShuttleArm& arm,
                                  const ShuttleHullOptions& options) {
  if (phase.num_states() != ShuttleArm::kNumStates ||
      phase.num_controls() != ShuttleArm::kNumControls) {
    throw InputError("add_shuttle_hull_constraints: phase '" + phase.name() + "' has " +
                     std::to_string(phase.num_states()) + " states and " +
                     std::to_string(phase.num_controls()) +
                     " controls; the shuttle problems have 12 and 3");
  }
  const geometry::BodyDistance distance = shuttle_hull_distance(arm, options);
  const geometry::ConfigurationMap map =
      geometry::ConfigurationMap::joints(distance.model(), phase.point_inputs(), 3);
  const int rows = distance.num_pairs();
  phase.add_path_constraint(
      "hull", VectorXd::Zero(rows), VectorXd::Constant(rows, ocp::kInf),
      geometry::make_body_distance_function(phase.name() + ".hull", distance, map));
}

}  // namespace dcol::models
