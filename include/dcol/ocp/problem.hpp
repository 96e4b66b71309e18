// An optimal control problem: static parameters shared by all phases, one or more phases, and
// linkage constraints between phases.
//
// Parameters are declared before the first phase (phase functions take them as an input).
// Consecutive phases are linked by state and time continuity unless a linkage is given for that
// pair; a given linkage replaces the default (continuity() builds the default explicitly).
#pragma once

#include <deque>
#include <string>
#include <vector>

#include "dcol/ocp/phase.hpp"

namespace dcol::ocp {

struct Parameter {
  std::string name;
  double lower = -kInf;
  double upper = kInf;
  double guess = 0.0;
  double scale = 0.0;  // typical magnitude; 0: derive from bounds and guess
};

struct Linkage {
  int phase_a = 0;
  int phase_b = 1;
  BoundedFunction constraint;  // inputs [xf_a, tf_a, x0_b, t0_b, p]
};

class Problem {
 public:
  Problem& add_parameter(std::string name, double lower, double upper, double guess,
                         double scale = 0.0);
  Phase& add_phase(std::string name, std::vector<std::string> state_names,
                   std::vector<std::string> control_names);

  template <class F>
  Problem& add_linkage(int phase_a, int phase_b, std::string name, const VectorXd& lower,
                       const VectorXd& upper, F f) {
    check_phase_index(phase_a);
    check_phase_index(phase_b);
    auto fn =
        make_linkage_function(name, phases_[phase_a].num_states(), phases_[phase_b].num_states(),
                              num_parameters(), static_cast<int>(lower.size()), std::move(f));
    return add_linkage(phase_a, phase_b, std::move(name), lower, upper, std::move(fn));
  }
  Problem& add_linkage(int phase_a, int phase_b, std::string name, const VectorXd& lower,
                       const VectorXd& upper, ad::VectorFunction f);
  // State continuity x0_b = xf_a and time continuity t0_b = tf_a between phase_a and phase_b.
  Problem& add_continuity(int phase_a, int phase_b);

  int num_parameters() const { return static_cast<int>(parameters_.size()); }
  int num_phases() const { return static_cast<int>(phases_.size()); }
  const std::vector<Parameter>& parameters() const { return parameters_; }
  Phase& phase(int i) {
    check_phase_index(i);
    return phases_[i];
  }
  const Phase& phase(int i) const {
    check_phase_index(i);
    return phases_[i];
  }
  // User linkages plus the default continuity of consecutive pairs that have none.
  std::vector<Linkage> linkages() const;
  // Multiplies the objective by this factor inside the solver; 0: derive automatically.
  Problem& set_objective_scale(double scale);
  double objective_scale() const { return objective_scale_; }

  void validate() const;

 private:
  void check_phase_index(int i) const;

  std::vector<Parameter> parameters_;
  std::deque<Phase> phases_;  // stable references for add_phase's callers
  std::vector<Linkage> linkages_;
  double objective_scale_ = 0.0;
};

}  // namespace dcol::ocp
