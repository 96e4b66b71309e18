// The shuttle-arm-satellite model: building its multibody tree and reading its parameter file.
// yaml-cpp stays in this translation unit.
#include "dcol/models/shuttle_arm.hpp"

#include <initializer_list>
#include <set>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "../internal/yaml_file.hpp"
#include "dcol/core/error.hpp"
#include "dcol/multibody/spatial/inertia.hpp"

namespace dcol::models {

bool ShuttleArmParameters::operator==(const ShuttleArmParameters& o) const {
  return shuttle_mass == o.shuttle_mass && shuttle_size == o.shuttle_size && links == o.links &&
         satellite_mass == o.satellite_mass && satellite_radius == o.satellite_radius &&
         satellite_offset == o.satellite_offset && mount_point == o.mount_point &&
         mount_distance == o.mount_distance && joint_axes == o.joint_axes &&
         torque_bound == o.torque_bound && joint_lower == o.joint_lower &&
         joint_upper == o.joint_upper && wall == o.wall && q_initial == o.q_initial &&
         q_final == o.q_final && phi_initial == o.phi_initial && phi_final == o.phi_final &&
         rates_initial == o.rates_initial && rates_final == o.rates_final &&
         min_energy_final_time == o.min_energy_final_time &&
         table1_q3_initial == o.table1_q3_initial && table1_grid_points == o.table1_grid_points &&
         table1_cpu_time == o.table1_cpu_time && table1_wall_distance == o.table1_wall_distance &&
         min_time_paper == o.min_time_paper && min_time_grid_points == o.min_time_grid_points &&
         min_time_wall_active == o.min_time_wall_active &&
         min_time_reconstruction == o.min_time_reconstruction &&
         small_torque_bound == o.small_torque_bound;
}

ShuttleArm::ShuttleArm(const ShuttleArmParameters& parameters) : parameters_(parameters) {
  using multibody::SE3d;
  const ShuttleArmParameters& p = parameters_;
  auto model = std::make_shared<multibody::Model>(
      "shuttle", multibody::solid_cuboid_inertia(p.shuttle_mass, p.shuttle_size));
  int parent = 0;
  Eigen::Vector3d joint_position = p.mount_point;
  const char* names[3] = {"link1", "link2", "link3"};
  for (int i = 0; i < 3; ++i) {
    const ShuttleArmParameters::Link& link = p.links[i];
    if (!(link.direction.norm() > 0.0)) {
      throw InputError(std::string("shuttle arm: ") + names[i] + " has a zero direction");
    }
    const Eigen::Vector3d d = link.direction.normalized();
    const multibody::Inertiad inertia = multibody::solid_cylinder_inertia(
        link.mass, link.radius, link.length, d, 0.5 * link.length * d);
    parent = model->add_revolute_body(names[i], parent,
                                      SE3d(Eigen::Matrix3d::Identity(), joint_position),
                                      p.joint_axes[i], inertia);
    joint_position = link.length * d;
  }
  const Eigen::Vector3d d3 = p.links[2].direction.normalized();
  satellite_point_ = (p.links[2].length + p.satellite_offset) * d3;
  model->add_fixed_body("satellite", parent, SE3d(Eigen::Matrix3d::Identity(), satellite_point_),
                        multibody::solid_sphere_inertia(p.satellite_mass, p.satellite_radius));
  satellite_body_ = parent;
  model_ = std::move(model);
}

namespace {

// Reads typed values from one parameter file, reporting the file, line and field on error.
class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& field,
                         const std::string& message) const {
    std::string where = path_;
    const YAML::Mark mark = node.Mark();
    if (mark.line >= 0) where += ":" + std::to_string(mark.line + 1);
    throw InputError(where + ": " + field + ": " + message);
  }

  YAML::Node map(const YAML::Node& parent, const std::string& key, const std::string& field,
                 std::initializer_list<const char*> keys) const {
    const YAML::Node node = child(parent, key, field);
    check_map(node, field, keys);
    return node;
  }

  void check_map(const YAML::Node& node, const std::string& field,
                 std::initializer_list<const char*> keys) const {
    if (!node.IsMap()) fail(node, field, "expected a map");
    const std::set<std::string> allowed(keys.begin(), keys.end());
    for (const auto& entry : node) {
      const std::string key = entry.first.as<std::string>();
      if (allowed.count(key) == 0) fail(entry.first, join(field, key), "unknown field");
    }
    for (const char* key : keys) {
      if (!node[key].IsDefined()) fail(node, join(field, key), "missing field");
    }
  }

  YAML::Node child(const YAML::Node& parent, const std::string& key,
                   const std::string& field) const {
    const YAML::Node node = parent[key];
    if (!node.IsDefined()) fail(parent, field, "missing field");
    return node;
  }

  double number(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar()) fail(node, field, "expected a number");
    try {
      return node.as<double>();
    } catch (const YAML::Exception&) {
      fail(node, field, "expected a number, got '" + node.Scalar() + "'");
    }
  }

  int integer(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar()) fail(node, field, "expected an integer");
    try {
      return node.as<int>();
    } catch (const YAML::Exception&) {
      fail(node, field, "expected an integer, got '" + node.Scalar() + "'");
    }
  }

  std::vector<double> list(const YAML::Node& node, const std::string& field, int size = -1) const {
    if (!node.IsSequence()) fail(node, field, "expected a list of numbers");
    if (size >= 0 && static_cast<int>(node.size()) != size) {
      fail(node, field,
           "expected " + std::to_string(size) + " numbers, got " + std::to_string(node.size()));
    }
    std::vector<double> out;
    for (std::size_t i = 0; i < node.size(); ++i) {
      out.push_back(number(node[i], field + "[" + std::to_string(i) + "]"));
    }
    return out;
  }

  template <int N>
  Eigen::Matrix<double, N, 1> vector(const YAML::Node& node, const std::string& field) const {
    const std::vector<double> values = list(node, field, N);
    return Eigen::Map<const Eigen::Matrix<double, N, 1>>(values.data());
  }

  static std::string join(const std::string& a, const std::string& b) {
    return a.empty() ? b : a + "." + b;
  }

 private:
  std::string path_;
};

}  // namespace

ShuttleArmParameters load_shuttle_arm_parameters(const std::string& path) {
  YAML::Node root = internal::load_yaml_file(path, "shuttle-arm parameter file");
  const Reader r(path);
  r.check_map(
      root, "",
      {"shuttle", "links", "satellite", "joints", "torque_bound", "wall", "boundary", "problems"});
  ShuttleArmParameters p;

  const YAML::Node shuttle = r.map(root, "shuttle", "shuttle", {"mass", "size"});
  p.shuttle_mass = r.number(shuttle["mass"], "shuttle.mass");
  p.shuttle_size = r.vector<3>(shuttle["size"], "shuttle.size");

  const YAML::Node links = r.child(root, "links", "links");
  if (!links.IsSequence() || links.size() != 3)
    r.fail(links, "links", "expected a list of 3 links");
  for (std::size_t i = 0; i < 3; ++i) {
    const std::string field = "links[" + std::to_string(i) + "]";
    r.check_map(links[i], field, {"mass", "length", "radius", "direction"});
    ShuttleArmParameters::Link& link = p.links[i];
    link.mass = r.number(links[i]["mass"], field + ".mass");
    link.length = r.number(links[i]["length"], field + ".length");
    link.radius = r.number(links[i]["radius"], field + ".radius");
    link.direction = r.vector<3>(links[i]["direction"], field + ".direction");
  }

  const YAML::Node satellite = r.map(root, "satellite", "satellite", {"mass", "radius", "offset"});
  p.satellite_mass = r.number(satellite["mass"], "satellite.mass");
  p.satellite_radius = r.number(satellite["radius"], "satellite.radius");
  p.satellite_offset = r.number(satellite["offset"], "satellite.offset");

  const YAML::Node joints =
      r.map(root, "joints", "joints", {"mount_point", "mount_distance", "axes", "lower", "upper"});
  p.mount_point = r.vector<3>(joints["mount_point"], "joints.mount_point");
  p.mount_distance = r.number(joints["mount_distance"], "joints.mount_distance");
  const YAML::Node axes = joints["axes"];
  if (!axes.IsSequence() || axes.size() != 3) r.fail(axes, "joints.axes", "expected 3 axes");
  for (std::size_t i = 0; i < 3; ++i) {
    p.joint_axes[i] = r.vector<3>(axes[i], "joints.axes[" + std::to_string(i) + "]");
  }
  p.joint_lower = r.vector<3>(joints["lower"], "joints.lower");
  p.joint_upper = r.vector<3>(joints["upper"], "joints.upper");

  p.torque_bound = r.number(root["torque_bound"], "torque_bound");

  const YAML::Node wall =
      r.map(root, "wall", "wall", {"x1_min", "x1_max", "x3_max", "safety_margin"});
  p.wall.x1_min = r.number(wall["x1_min"], "wall.x1_min");
  p.wall.x1_max = r.number(wall["x1_max"], "wall.x1_max");
  p.wall.x3_max = r.number(wall["x3_max"], "wall.x3_max");
  p.wall.safety_margin = r.number(wall["safety_margin"], "wall.safety_margin");

  const YAML::Node boundary =
      r.map(root, "boundary", "boundary",
            {"q_initial", "q_final", "phi_initial", "phi_final", "rates_initial", "rates_final"});
  p.q_initial = r.vector<3>(boundary["q_initial"], "boundary.q_initial");
  p.q_final = r.vector<3>(boundary["q_final"], "boundary.q_final");
  p.phi_initial = r.vector<3>(boundary["phi_initial"], "boundary.phi_initial");
  p.phi_final = r.vector<3>(boundary["phi_final"], "boundary.phi_final");
  p.rates_initial = r.vector<6>(boundary["rates_initial"], "boundary.rates_initial");
  p.rates_final = r.vector<6>(boundary["rates_final"], "boundary.rates_final");

  const YAML::Node problems =
      r.map(root, "problems", "problems",
            {"min_energy_final_time", "table1_q3_initial", "table1_grid_points", "table1_cpu_time",
             "table1_wall_distance", "min_time_paper", "min_time_grid_points",
             "min_time_wall_active", "min_time_reconstruction", "small_torque_bound"});
  p.min_energy_final_time =
      r.number(problems["min_energy_final_time"], "problems.min_energy_final_time");
  p.table1_q3_initial = r.list(problems["table1_q3_initial"], "problems.table1_q3_initial");
  p.table1_grid_points = r.integer(problems["table1_grid_points"], "problems.table1_grid_points");
  p.table1_cpu_time = r.number(problems["table1_cpu_time"], "problems.table1_cpu_time");
  const Eigen::Vector2d distance =
      r.vector<2>(problems["table1_wall_distance"], "problems.table1_wall_distance");
  p.table1_wall_distance = {distance[0], distance[1]};
  p.min_time_paper = r.number(problems["min_time_paper"], "problems.min_time_paper");
  p.min_time_grid_points =
      r.integer(problems["min_time_grid_points"], "problems.min_time_grid_points");
  const Eigen::Vector2d active =
      r.vector<2>(problems["min_time_wall_active"], "problems.min_time_wall_active");
  p.min_time_wall_active = {active[0], active[1]};
  p.min_time_reconstruction =
      r.number(problems["min_time_reconstruction"], "problems.min_time_reconstruction");
  p.small_torque_bound = r.number(problems["small_torque_bound"], "problems.small_torque_bound");
  return p;
}

}  // namespace dcol::models
