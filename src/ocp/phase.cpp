#include "dcol/ocp/phase.hpp"

#include <cmath>
#include <sstream>

namespace dcol::ocp {

namespace {

VectorXd filled(int n, double v) {
  return VectorXd::Constant(n, v);
}

}  // namespace

Phase::Phase(std::string name, std::vector<std::string> state_names,
             std::vector<std::string> control_names, int num_parameters)
    : name_(std::move(name)),
      state_names_(std::move(state_names)),
      control_names_(std::move(control_names)),
      num_parameters_(num_parameters) {
  const int nx = num_states(), nu = num_controls();
  if (nx == 0) throw InputError("phase '" + name_ + "': a phase needs at least one state");
  state_lower_ = initial_lower_ = final_lower_ = filled(nx, -kInf);
  state_upper_ = initial_upper_ = final_upper_ = filled(nx, kInf);
  control_lower_ = filled(nu, -kInf);
  control_upper_ = filled(nu, kInf);
  state_scale_ = VectorXd::Zero(nx);
  control_scale_ = VectorXd::Zero(nu);
}

void Phase::check_size(const char* what, Index got, Index expected) const {
  if (got != expected) {
    std::ostringstream msg;
    msg << "phase '" << name_ << "': check size of " << what << ": expected " << expected
        << ", got " << got;
    throw InputError(msg.str());
  }
}

void Phase::check_bounds(const char* what, const VectorXd& lower, const VectorXd& upper,
                         const std::vector<std::string>& names) const {
  for (Index i = 0; i < lower.size(); ++i) {
    const std::string label = i < static_cast<Index>(names.size())
                                  ? names[i]
                                  : std::string("[") + std::to_string(i) + "]";
    if (std::isnan(lower[i]) || std::isnan(upper[i])) {
      throw InputError("phase '" + name_ + "': " + what + " of '" + label + "' is NaN");
    }
    if (lower[i] > upper[i]) {
      std::ostringstream msg;
      msg << "phase '" << name_ << "': " << what << " of '" << label << "': lower bound "
          << lower[i] << " exceeds upper bound " << upper[i];
      throw InputError(msg.str());
    }
  }
}

void Phase::check_function(const char* what, const ad::VectorFunction& f, int inputs,
                           int outputs) const {
  if (!f.valid()) throw InputError("phase '" + name_ + "': " + what + " is empty");
  if (f.num_inputs() != inputs) {
    check_size((std::string(what) + " inputs").c_str(), f.num_inputs(), inputs);
  }
  if (outputs >= 0 && f.num_outputs() != outputs) {
    check_size((std::string(what) + " outputs").c_str(), f.num_outputs(), outputs);
  }
}

Phase& Phase::set_dynamics(ad::VectorFunction f) {
  check_function("dynamics", f, point_inputs(), num_states());
  dynamics_ = std::move(f);
  return *this;
}

Phase& Phase::add_path_constraint(std::string name, const VectorXd& lower, const VectorXd& upper,
                                  ad::VectorFunction f) {
  check_function(("path constraint '" + name + "'").c_str(), f, point_inputs(),
                 static_cast<int>(lower.size()));
  check_size(("upper bounds of path constraint '" + name + "'").c_str(), upper.size(),
             lower.size());
  check_bounds(("path constraint '" + name + "'").c_str(), lower, upper, {});
  path_.push_back({std::move(name), std::move(f), lower, upper});
  return *this;
}

Phase& Phase::set_lagrange(ad::VectorFunction f) {
  check_function("Lagrange integrand", f, point_inputs(), 1);
  lagrange_ = std::move(f);
  return *this;
}

Phase& Phase::add_boundary_constraint(std::string name, const VectorXd& lower,
                                      const VectorXd& upper, ad::VectorFunction f) {
  check_function(("boundary constraint '" + name + "'").c_str(), f, boundary_inputs(),
                 static_cast<int>(lower.size()));
  check_size(("upper bounds of boundary constraint '" + name + "'").c_str(), upper.size(),
             lower.size());
  check_bounds(("boundary constraint '" + name + "'").c_str(), lower, upper, {});
  boundary_.push_back({std::move(name), std::move(f), lower, upper});
  return *this;
}

Phase& Phase::set_mayer(ad::VectorFunction f) {
  check_function("Mayer cost", f, boundary_inputs(), 1);
  mayer_ = std::move(f);
  return *this;
}

Phase& Phase::set_state_bounds(const VectorXd& lower, const VectorXd& upper) {
  check_size("state lower bounds", lower.size(), num_states());
  check_size("state upper bounds", upper.size(), num_states());
  check_bounds("state bounds", lower, upper, state_names_);
  state_lower_ = lower;
  state_upper_ = upper;
  return *this;
}

Phase& Phase::set_initial_state_bounds(const VectorXd& lower, const VectorXd& upper) {
  check_size("initial state lower bounds", lower.size(), num_states());
  check_size("initial state upper bounds", upper.size(), num_states());
  check_bounds("initial state bounds", lower, upper, state_names_);
  initial_lower_ = lower;
  initial_upper_ = upper;
  return *this;
}

Phase& Phase::set_final_state_bounds(const VectorXd& lower, const VectorXd& upper) {
  check_size("final state lower bounds", lower.size(), num_states());
  check_size("final state upper bounds", upper.size(), num_states());
  check_bounds("final state bounds", lower, upper, state_names_);
  final_lower_ = lower;
  final_upper_ = upper;
  return *this;
}

Phase& Phase::set_control_bounds(const VectorXd& lower, const VectorXd& upper) {
  check_size("control lower bounds", lower.size(), num_controls());
  check_size("control upper bounds", upper.size(), num_controls());
  check_bounds("control bounds", lower, upper, control_names_);
  control_lower_ = lower;
  control_upper_ = upper;
  return *this;
}

namespace {

TimeBounds make_time_bounds(const std::string& phase, const char* which, double lower, double upper,
                            double guess) {
  std::ostringstream msg;
  msg << "phase '" << phase << "': " << which << " time ";
  if (!std::isfinite(lower) || !std::isfinite(upper) || !std::isfinite(guess)) {
    msg << "bounds and guess must be finite (got [" << lower << ", " << upper << "], guess "
        << guess << ")";
    throw InputError(msg.str());
  }
  if (lower > upper) {
    msg << "lower bound " << lower << " exceeds upper bound " << upper;
    throw InputError(msg.str());
  }
  if (guess < lower || guess > upper) {
    msg << "guess " << guess << " lies outside its bounds [" << lower << ", " << upper << "]";
    throw InputError(msg.str());
  }
  return {lower, upper, guess};
}

}  // namespace

Phase& Phase::set_initial_time_bounds(double lower, double upper, double guess) {
  t0_ = make_time_bounds(name_, "initial", lower, upper, guess);
  return *this;
}

Phase& Phase::set_final_time_bounds(double lower, double upper, double guess) {
  tf_ = make_time_bounds(name_, "final", lower, upper, guess);
  return *this;
}

Phase& Phase::set_guess(Guess guess) {
  const Index k = guess.time.size();
  if (k < 2) throw InputError("phase '" + name_ + "': a guess needs at least two time points");
  check_size("guess states (rows)", guess.states.rows(), num_states());
  check_size("guess states (columns)", guess.states.cols(), k);
  if (guess.controls.size() == 0) guess.controls = MatrixXd::Zero(num_controls(), k);
  check_size("guess controls (rows)", guess.controls.rows(), num_controls());
  check_size("guess controls (columns)", guess.controls.cols(), k);
  for (Index i = 1; i < k; ++i) {
    if (!(guess.time[i] > guess.time[i - 1])) {
      throw InputError("phase '" + name_ + "': guess times must increase strictly (at index " +
                       std::to_string(i) + ")");
    }
  }
  if (!guess.states.allFinite() || !guess.controls.allFinite()) {
    throw InputError("phase '" + name_ + "': the guess contains NaN or Inf");
  }
  guess_ = std::move(guess);
  return *this;
}

Phase& Phase::set_state_scale(const VectorXd& scale) {
  check_size("state scale", scale.size(), num_states());
  if ((scale.array() < 0).any() || !scale.allFinite()) {
    throw InputError("phase '" + name_ + "': scales must be finite and non-negative");
  }
  state_scale_ = scale;
  return *this;
}

Phase& Phase::set_control_scale(const VectorXd& scale) {
  check_size("control scale", scale.size(), num_controls());
  if ((scale.array() < 0).any() || !scale.allFinite()) {
    throw InputError("phase '" + name_ + "': scales must be finite and non-negative");
  }
  control_scale_ = scale;
  return *this;
}

void Phase::validate() const {
  if (!dynamics_.valid()) throw InputError("phase '" + name_ + "': no dynamics given");
  // Initial and final bounds must meet the bounds that hold everywhere.
  auto check_overlap = [&](const char* what, const VectorXd& lo, const VectorXd& hi) {
    for (int i = 0; i < num_states(); ++i) {
      if (std::max(lo[i], state_lower_[i]) > std::min(hi[i], state_upper_[i])) {
        std::ostringstream msg;
        msg << "phase '" << name_ << "': " << what << " of '" << state_names_[i] << "' ([" << lo[i]
            << ", " << hi[i] << "]) lies outside the state bounds ([" << state_lower_[i] << ", "
            << state_upper_[i] << "])";
        throw InputError(msg.str());
      }
    }
  };
  check_overlap("initial value", initial_lower_, initial_upper_);
  check_overlap("final value", final_lower_, final_upper_);
  if (t0_.lower > tf_.upper) {
    throw InputError("phase '" + name_ +
                     "': the initial time's lower bound exceeds the final "
                     "time's upper bound");
  }
  if (tf_.guess <= t0_.guess) {
    throw InputError("phase '" + name_ +
                     "': the final time guess must exceed the initial time "
                     "guess");
  }
}

}  // namespace dcol::ocp
