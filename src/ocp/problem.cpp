#include "dcol/ocp/problem.hpp"

#include <cmath>
#include <set>

namespace dcol::ocp {

namespace {

// x0_b - xf_a = 0 and t0_b - tf_a = 0.
struct Continuity {
  template <class T>
  void operator()(const VecIn<T>& xf_a, const T& tf_a, const VecIn<T>& x0_b, const T& t0_b,
                  const VecIn<T>&, VecOut<T>& out) const {
    for (Index i = 0; i < xf_a.size(); ++i) out[i] = x0_b[i] - xf_a[i];
    out[xf_a.size()] = t0_b - tf_a;
  }
};

Linkage continuity_linkage(const Phase& a, const Phase& b, int index_a, int index_b,
                           int num_parameters) {
  const int nx = a.num_states();
  if (b.num_states() != nx) {
    throw InputError("phases '" + a.name() + "' and '" + b.name() +
                     "' have different state counts; state continuity needs a custom linkage");
  }
  const VectorXd zero = VectorXd::Zero(nx + 1);
  std::string name = a.name() + "->" + b.name() + " continuity";
  auto fn = make_linkage_function(name, nx, nx, num_parameters, nx + 1, Continuity{});
  return {index_a, index_b, {std::move(name), std::move(fn), zero, zero}};
}

}  // namespace

Problem& Problem::add_parameter(std::string name, double lower, double upper, double guess,
                                double scale) {
  if (!phases_.empty()) {
    throw InputError("parameter '" + name + "': parameters must be declared before any phase");
  }
  if (std::isnan(lower) || std::isnan(upper) || lower > upper) {
    throw InputError("parameter '" + name + "': invalid bounds");
  }
  if (!std::isfinite(guess) || guess < lower || guess > upper) {
    throw InputError("parameter '" + name + "': guess outside its bounds or not finite");
  }
  for (const auto& p : parameters_) {
    if (p.name == name) throw InputError("parameter '" + name + "' declared twice");
  }
  parameters_.push_back({std::move(name), lower, upper, guess, scale});
  return *this;
}

Phase& Problem::add_phase(std::string name, std::vector<std::string> state_names,
                          std::vector<std::string> control_names) {
  for (const auto& p : phases_) {
    if (p.name() == name) throw InputError("phase '" + name + "' declared twice");
  }
  phases_.emplace_back(std::move(name), std::move(state_names), std::move(control_names),
                       num_parameters());
  return phases_.back();
}

Problem& Problem::add_linkage(int phase_a, int phase_b, std::string name, const VectorXd& lower,
                              const VectorXd& upper, ad::VectorFunction f) {
  check_phase_index(phase_a);
  check_phase_index(phase_b);
  const int inputs =
      phases_[phase_a].num_states() + phases_[phase_b].num_states() + num_parameters() + 2;
  if (f.num_inputs() != inputs || f.num_outputs() != lower.size() || upper.size() != lower.size()) {
    throw InputError("linkage '" + name + "': sizes do not match the phases it links");
  }
  for (Index i = 0; i < lower.size(); ++i) {
    if (!(lower[i] <= upper[i])) {
      throw InputError("linkage '" + name + "': lower bound exceeds upper bound at index " +
                       std::to_string(i));
    }
  }
  linkages_.push_back({phase_a, phase_b, {std::move(name), std::move(f), lower, upper}});
  return *this;
}

Problem& Problem::add_continuity(int phase_a, int phase_b) {
  check_phase_index(phase_a);
  check_phase_index(phase_b);
  linkages_.push_back(
      continuity_linkage(phases_[phase_a], phases_[phase_b], phase_a, phase_b, num_parameters()));
  return *this;
}

std::vector<Linkage> Problem::linkages() const {
  std::vector<Linkage> all = linkages_;
  std::set<std::pair<int, int>> linked;
  for (const auto& l : linkages_) linked.insert({l.phase_a, l.phase_b});
  for (int a = 0; a + 1 < num_phases(); ++a) {
    if (linked.count({a, a + 1}) == 0) {
      all.push_back(continuity_linkage(phases_[a], phases_[a + 1], a, a + 1, num_parameters()));
    }
  }
  return all;
}

Problem& Problem::set_objective_scale(double scale) {
  if (!(scale >= 0) || !std::isfinite(scale)) {
    throw InputError("objective scale must be finite and non-negative");
  }
  objective_scale_ = scale;
  return *this;
}

void Problem::check_phase_index(int i) const {
  if (i < 0 || i >= num_phases()) {
    throw InputError("phase index " + std::to_string(i) + " out of range (the problem has " +
                     std::to_string(num_phases()) + " phases)");
  }
}

void Problem::validate() const {
  if (phases_.empty()) throw InputError("the problem has no phase");
  for (const auto& p : phases_) p.validate();
}

}  // namespace dcol::ocp
