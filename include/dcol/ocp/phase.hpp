// One phase of an optimal control problem: named states and controls, dynamics, path
// constraints, boundary constraints, Mayer and Lagrange costs, bounds, times and a guess.
//
// Bounds are inclusive; +-kInf means unbounded. The state bounds hold at every point of the phase;
// the initial and final state bounds additionally hold at t0 and tf. A fixed time has equal lower
// and upper bound. Functions are written once, templated on the scalar type (functions.hpp gives
// the signatures); prebuilt ad::VectorFunctions with the same input layouts are accepted too.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "dcol/core/error.hpp"
#include "dcol/core/types.hpp"
#include "dcol/ocp/functions.hpp"

namespace dcol::ocp {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A vector function with elementwise bounds lower <= f <= upper.
struct BoundedFunction {
  std::string name;
  ad::VectorFunction function;
  VectorXd lower;
  VectorXd upper;
};

struct TimeBounds {
  double lower = 0.0;
  double upper = 0.0;
  double guess = 0.0;
  bool fixed() const { return lower == upper; }
};

// A guess for one phase at increasing absolute times; states is nx x k, controls nu x k.
struct Guess {
  VectorXd time;
  MatrixXd states;
  MatrixXd controls;
  bool empty() const { return time.size() == 0; }
};

class Phase {
 public:
  Phase(std::string name, std::vector<std::string> state_names,
        std::vector<std::string> control_names, int num_parameters);

  const std::string& name() const { return name_; }
  int num_states() const { return static_cast<int>(state_names_.size()); }
  int num_controls() const { return static_cast<int>(control_names_.size()); }
  int num_parameters() const { return num_parameters_; }
  int point_inputs() const { return num_states() + num_controls() + num_parameters_ + 1; }
  int boundary_inputs() const { return 2 * num_states() + num_parameters_ + 2; }
  const std::vector<std::string>& state_names() const { return state_names_; }
  const std::vector<std::string>& control_names() const { return control_names_; }

  template <class F>
  Phase& set_dynamics(F f) {
    return set_dynamics(make_point_function(name_ + ".dynamics", num_states(), num_controls(),
                                            num_parameters_, num_states(), std::move(f)));
  }
  Phase& set_dynamics(ad::VectorFunction f);

  template <class F>
  Phase& add_path_constraint(std::string name, const VectorXd& lower, const VectorXd& upper, F f) {
    auto fn = make_point_function(name_ + "." + name, num_states(), num_controls(), num_parameters_,
                                  static_cast<int>(lower.size()), std::move(f));
    return add_path_constraint(std::move(name), lower, upper, std::move(fn));
  }
  Phase& add_path_constraint(std::string name, const VectorXd& lower, const VectorXd& upper,
                             ad::VectorFunction f);

  template <class F>
  Phase& set_lagrange(F f) {
    return set_lagrange(make_scalar_point_function(name_ + ".lagrange", num_states(),
                                                   num_controls(), num_parameters_, std::move(f)));
  }
  Phase& set_lagrange(ad::VectorFunction f);

  template <class F>
  Phase& add_boundary_constraint(std::string name, const VectorXd& lower, const VectorXd& upper,
                                 F f) {
    auto fn = make_boundary_function(name_ + "." + name, num_states(), num_parameters_,
                                     static_cast<int>(lower.size()), std::move(f));
    return add_boundary_constraint(std::move(name), lower, upper, std::move(fn));
  }
  Phase& add_boundary_constraint(std::string name, const VectorXd& lower, const VectorXd& upper,
                                 ad::VectorFunction f);

  template <class F>
  Phase& set_mayer(F f) {
    return set_mayer(make_scalar_boundary_function(name_ + ".mayer", num_states(), num_parameters_,
                                                   std::move(f)));
  }
  Phase& set_mayer(ad::VectorFunction f);

  Phase& set_state_bounds(const VectorXd& lower, const VectorXd& upper);
  Phase& set_initial_state_bounds(const VectorXd& lower, const VectorXd& upper);
  Phase& set_final_state_bounds(const VectorXd& lower, const VectorXd& upper);
  Phase& fix_initial_state(const VectorXd& x0) { return set_initial_state_bounds(x0, x0); }
  Phase& fix_final_state(const VectorXd& xf) { return set_final_state_bounds(xf, xf); }
  Phase& set_control_bounds(const VectorXd& lower, const VectorXd& upper);
  Phase& set_initial_time(double t0) { return set_initial_time_bounds(t0, t0, t0); }
  Phase& set_final_time(double tf) { return set_final_time_bounds(tf, tf, tf); }
  Phase& set_initial_time_bounds(double lower, double upper, double guess);
  Phase& set_final_time_bounds(double lower, double upper, double guess);
  Phase& set_guess(Guess guess);
  // Typical magnitudes; 0 means "derive from bounds and guess".
  Phase& set_state_scale(const VectorXd& scale);
  Phase& set_control_scale(const VectorXd& scale);

  const ad::VectorFunction& dynamics() const { return dynamics_; }
  const std::vector<BoundedFunction>& path_constraints() const { return path_; }
  const ad::VectorFunction& lagrange() const { return lagrange_; }
  const std::vector<BoundedFunction>& boundary_constraints() const { return boundary_; }
  const ad::VectorFunction& mayer() const { return mayer_; }
  const VectorXd& state_lower() const { return state_lower_; }
  const VectorXd& state_upper() const { return state_upper_; }
  const VectorXd& initial_state_lower() const { return initial_lower_; }
  const VectorXd& initial_state_upper() const { return initial_upper_; }
  const VectorXd& final_state_lower() const { return final_lower_; }
  const VectorXd& final_state_upper() const { return final_upper_; }
  const VectorXd& control_lower() const { return control_lower_; }
  const VectorXd& control_upper() const { return control_upper_; }
  const TimeBounds& initial_time() const { return t0_; }
  const TimeBounds& final_time() const { return tf_; }
  const Guess& guess() const { return guess_; }
  const VectorXd& state_scale() const { return state_scale_; }
  const VectorXd& control_scale() const { return control_scale_; }

  // Throws InputError naming the phase and the inconsistent field.
  void validate() const;

 private:
  void check_size(const char* what, Index got, Index expected) const;
  void check_bounds(const char* what, const VectorXd& lower, const VectorXd& upper,
                    const std::vector<std::string>& names) const;
  void check_function(const char* what, const ad::VectorFunction& f, int inputs, int outputs) const;

  std::string name_;
  std::vector<std::string> state_names_;
  std::vector<std::string> control_names_;
  int num_parameters_;
  ad::VectorFunction dynamics_;
  std::vector<BoundedFunction> path_;
  ad::VectorFunction lagrange_;
  std::vector<BoundedFunction> boundary_;
  ad::VectorFunction mayer_;
  VectorXd state_lower_, state_upper_;
  VectorXd initial_lower_, initial_upper_;
  VectorXd final_lower_, final_upper_;
  VectorXd control_lower_, control_upper_;
  TimeBounds t0_{0.0, 0.0, 0.0};
  TimeBounds tf_{1.0, 1.0, 1.0};
  Guess guess_;
  VectorXd state_scale_, control_scale_;
};

}  // namespace dcol::ocp
