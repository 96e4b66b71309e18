#include "dcol/io/model_registry.hpp"

#include <utility>

#include "dcol/core/error.hpp"
#include "dcol/models/planar_obstacles.hpp"
#include "dcol/models/shuttle_hull.hpp"
#include "dcol/models/shuttle_problems.hpp"
#include "dcol/models/shuttle_seed.hpp"
#include "dcol/models/validation.hpp"
#include "dcol/seed/guess.hpp"
#include "dcol/seed/pseudo_return.hpp"

namespace dcol::io {

double ModelArguments::number(const std::string& name) const {
  const auto it = numbers_.find(name);
  if (it == numbers_.end()) throw Error("model argument '" + name + "' is not a declared number");
  return it->second;
}

const std::string& ModelArguments::path(const std::string& name) const {
  const auto it = paths_.find(name);
  if (it == paths_.end()) throw Error("model argument '" + name + "' is not a declared path");
  return it->second;
}

namespace {

ModelArgument number_argument(std::string name, double value, std::string description) {
  ModelArgument a;
  a.name = std::move(name);
  a.kind = ModelArgument::Kind::kNumber;
  a.default_number = value;
  a.description = std::move(description);
  return a;
}

ModelArgument path_argument(std::string name, std::string description) {
  ModelArgument a;
  a.name = std::move(name);
  a.kind = ModelArgument::Kind::kPath;
  a.description = std::move(description);
  return a;
}

std::vector<ModelArgument> shuttle_arguments(bool minimum_time) {
  std::vector<ModelArgument> a = {
      path_argument("parameters",
                    "a model parameter file like data/models/shuttle_arm.yaml; "
                    "empty: the spec's values"),
      number_argument("q3_initial", 1.9, "the elbow angle q3(0), rad"),
      number_argument("wall", 1.0, "1: the bay-wall constraint Delta >= safety_margin; 0: off"),
      number_argument("safety_margin", 0.0, "added to the satellite's radius, m"),
      number_argument("hull", 0.0, "1: keep links 2, 3 and the satellite off the hull; 0: off"),
  };
  if (minimum_time) {
    a.push_back(number_argument("final_time", 90.0, "the final time's guess, s"));
    a.push_back(number_argument("final_time_min", 10.0, "the final time's lower bound, s"));
    a.push_back(number_argument("final_time_max", 300.0, "the final time's upper bound, s"));
  } else {
    a.push_back(number_argument("final_time", 100.0, "the fixed final time, s"));
  }
  return a;
}

models::ShuttleArm shuttle_arm_from(const ModelArguments& a) {
  const std::string& path = a.path("parameters");
  models::ShuttleArmParameters p =
      path.empty() ? models::ShuttleArmParameters() : models::load_shuttle_arm_parameters(path);
  p.wall.safety_margin = a.number("safety_margin");
  return models::ShuttleArm(p);
}

models::ShuttleProblemOptions shuttle_options_from(const ModelArguments& a, bool minimum_time) {
  models::ShuttleProblemOptions o;
  o.q3_initial = a.number("q3_initial");
  o.final_time = a.number("final_time");
  o.wall = a.number("wall") != 0.0;
  if (minimum_time) {
    o.final_time_min = a.number("final_time_min");
    o.final_time_max = a.number("final_time_max");
  }
  if (!(o.final_time > 0.0)) throw InputError("the shuttle problems need final_time > 0");
  return o;
}

ocp::Problem shuttle_problem(const ModelArguments& a, bool minimum_time) {
  const models::ShuttleArm arm = shuttle_arm_from(a);
  const models::ShuttleProblemOptions o = shuttle_options_from(a, minimum_time);
  ocp::Problem problem =
      minimum_time ? models::shuttle_min_time(arm, o) : models::shuttle_min_energy(arm, o);
  if (a.number("hull") != 0.0) models::add_shuttle_hull_constraints(problem.phase(0), arm, {});
  return problem;
}

std::vector<ocp::Guess> shuttle_seed(const ModelArguments& a) {
  const models::ShuttleArm arm = shuttle_arm_from(a);
  return {models::shuttle_rest_to_rest_seed(arm, a.number("q3_initial")).guess};
}

// The registration list of models that ship with the library.
ModelRegistry make_builtin_registry() {
  ModelRegistry r;
  r.add({"double_integrator_min_time",
         "x'' = u, |u| <= 1, from (0, 0) to (1, 0) at rest in minimum time (tf* = 2)",
         {},
         [](const ModelArguments&) { return models::double_integrator_min_time(); },
         {}});
  r.add({"double_integrator_min_energy",
         "x'' = u, from (0, 0) to (1, 0) in tf = 1 minimising 1/2 int u^2 (J* = 6)",
         {},
         [](const ModelArguments&) { return models::double_integrator_min_energy(); },
         {}});
  r.add({"bryson_denham",
         "x'' = u with the state bound x <= l, minimising 1/2 int u^2 (J* = 4/(9 l) for l <= 1/6)",
         {number_argument("l", 1.0 / 9.0, "the bound on x")},
         [](const ModelArguments& a) { return models::bryson_denham(a.number("l")); },
         {}});
  r.add({"brachistochrone",
         "fastest slide from rest at the origin to x = xf under gravity g (y downward)",
         {number_argument("xf", 1.0, "the final x"),
          number_argument("g", 1.0, "the gravitational acceleration")},
         [](const ModelArguments& a) {
           const double xf = a.number("xf"), g = a.number("g");
           if (!(xf > 0.0) || !(g > 0.0)) {
             throw InputError("brachistochrone needs xf > 0 and g > 0");
           }
           return models::brachistochrone(xf, g);
         },
         {}});
  r.add({"two_phase_min_time",
         "the minimum-time double integrator in two phases with a free switching time (tf* = 2)",
         {},
         [](const ModelArguments&) { return models::two_phase_min_time(); },
         {}});
  r.add({"hypersensitive",
         "x' = -x^3 + u, x(0) = 1, x(tf) = 1.5, minimising 1/2 int (x^2 + u^2)",
         {number_argument("tf", 10000.0, "the final time")},
         [](const ModelArguments& a) {
           const double tf = a.number("tf");
           if (!(tf > 0.0)) throw InputError("hypersensitive needs tf > 0");
           return models::hypersensitive(tf);
         },
         {}});
  r.add({"shuttle_min_energy",
         "the shuttle-arm-satellite manoeuvre minimising int u^T u over a fixed final time "
         "(specs/shuttle_arm.md)",
         shuttle_arguments(false),
         [](const ModelArguments& a) { return shuttle_problem(a, false); }, shuttle_seed});
  r.add({"shuttle_min_time",
         "the shuttle-arm-satellite manoeuvre in minimum time (specs/shuttle_arm.md)",
         shuttle_arguments(true), [](const ModelArguments& a) { return shuttle_problem(a, true); },
         shuttle_seed});
  r.add({"planar_obstacles_example",
         "minimum time for a planar double integrator (|u| <= 1) from (x, vx, y, vy) = "
         "(0, 0, 4, -0.2) to the origin at rest around three circular obstacles",
         {},
         [](const ModelArguments&) { return models::planar_obstacles_example(); },
         [](const ModelArguments&) {
           const ocp::Problem problem = models::planar_obstacles_example();
           const seed::SeedResult s = seed::pseudo_return_seed(seed::planar_example());
           if (!s.ok()) throw InputError("the seeder failed on the planar example: " + s.message);
           return std::vector<ocp::Guess>{seed::seed_guess(s.trajectory, problem.phase(0),
                                                           models::planar_obstacles_guess_map(),
                                                           seed::guess_times(s.trajectory))};
         }});
  return r;
}

}  // namespace

ModelRegistry& ModelRegistry::builtin() {
  static ModelRegistry registry = make_builtin_registry();
  return registry;
}

void ModelRegistry::add(BuiltinModel model) {
  if (!model.make) throw InputError("built-in model '" + model.name + "' has no factory");
  if (find(model.name) != nullptr) {
    throw InputError("a built-in model named '" + model.name + "' is already registered");
  }
  models_.push_back(std::move(model));
}

const BuiltinModel* ModelRegistry::find(const std::string& name) const {
  for (const BuiltinModel& m : models_) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

std::vector<std::string> ModelRegistry::names() const {
  std::vector<std::string> names;
  for (const BuiltinModel& m : models_) names.push_back(m.name);
  return names;
}

}  // namespace dcol::io
