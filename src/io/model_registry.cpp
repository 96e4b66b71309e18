#include "dcol/io/model_registry.hpp"

#include <utility>

#include "dcol/core/error.hpp"
#include "dcol/models/validation.hpp"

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

// The registration list of models that ship with the library.
ModelRegistry make_builtin_registry() {
  ModelRegistry r;
  r.add({"double_integrator_min_time",
         "x'' = u, |u| <= 1, from (0, 0) to (1, 0) at rest in minimum time (tf* = 2)",
         {},
         [](const ModelArguments&) { return models::double_integrator_min_time(); }});
  r.add({"double_integrator_min_energy",
         "x'' = u, from (0, 0) to (1, 0) in tf = 1 minimising 1/2 int u^2 (J* = 6)",
         {},
         [](const ModelArguments&) { return models::double_integrator_min_energy(); }});
  r.add({"bryson_denham",
         "x'' = u with the state bound x <= l, minimising 1/2 int u^2 (J* = 4/(9 l) for l <= 1/6)",
         {number_argument("l", 1.0 / 9.0, "the bound on x")},
         [](const ModelArguments& a) { return models::bryson_denham(a.number("l")); }});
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
         }});
  r.add({"two_phase_min_time",
         "the minimum-time double integrator in two phases with a free switching time (tf* = 2)",
         {},
         [](const ModelArguments&) { return models::two_phase_min_time(); }});
  r.add({"hypersensitive",
         "x' = -x^3 + u, x(0) = 1, x(tf) = 1.5, minimising 1/2 int (x^2 + u^2)",
         {number_argument("tf", 10000.0, "the final time")},
         [](const ModelArguments& a) {
           const double tf = a.number("tf");
           if (!(tf > 0.0)) throw InputError("hypersensitive needs tf > 0");
           return models::hypersensitive(tf);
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
