// The built-in models a problem file can name (`model: {builtin: NAME, parameters: {...}}`): each
// is a factory of a complete ocp::Problem from a few named arguments with defaults.
//
// The registry starts with the validation problems of models/validation.hpp. Other components
// add theirs with ModelRegistry::builtin().add(...) (or by adding a line to the registration list
// in src/io/model_registry.cpp); problem files see every model registered before they are parsed.
// Arguments are numbers or paths; paths in a problem file are resolved relative to the file's
// folder before the factory sees them.
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "dcol/ocp/problem.hpp"

namespace dcol::io {

struct ModelArgument {
  enum class Kind { kNumber, kPath };
  std::string name;
  Kind kind = Kind::kNumber;
  double default_number = 0.0;
  std::string default_path;
  std::string description;  // one line, with units
};

// The values a factory receives: every declared argument, overridden or defaulted.
class ModelArguments {
 public:
  void set_number(const std::string& name, double value) { numbers_[name] = value; }
  void set_path(const std::string& name, std::string value) { paths_[name] = std::move(value); }
  // Throw dcol::Error when the model did not declare `name` with that kind.
  double number(const std::string& name) const;
  const std::string& path(const std::string& name) const;

 private:
  std::map<std::string, double> numbers_;
  std::map<std::string, std::string> paths_;
};

struct BuiltinModel {
  std::string name;  // an identifier-like name, unique in the registry
  std::string description;
  std::vector<ModelArgument> arguments;
  // Builds the problem; may throw InputError for argument values it cannot use.
  std::function<ocp::Problem(const ModelArguments&)> make;
  // Optional: the model's seeder, a near-time-optimal guess per phase (with the final time guess
  // in the guess's last time), used by `seed:` in problem files and by `dcol seed`.
  std::function<std::vector<ocp::Guess>(const ModelArguments&)> seed;
};

class ModelRegistry {
 public:
  // The process-wide registry, holding the validation problems from the start.
  static ModelRegistry& builtin();

  // Throws InputError when the name is taken or the model has no factory.
  void add(BuiltinModel model);
  // nullptr when there is no model of that name.
  const BuiltinModel* find(const std::string& name) const;
  // In registration order.
  std::vector<std::string> names() const;

 private:
  std::vector<BuiltinModel> models_;
};

}  // namespace dcol::io
