// One axis of a double integrator x'' = u driven by a piecewise-constant control.
//
// A profile is a start state (position, velocity) and a list of pieces (duration, control), run
// one after the other from t = 0. Zero-length pieces are dropped on construction. Sampling clamps t
// to [0, duration()]; at a switch time the control reported is that of the piece that starts there
// (at the very end, the last piece's).
#pragma once

#include <vector>

namespace dcol::seed {

struct ControlPiece {
  double duration;
  double control;
};

struct AxisSample {
  double position;
  double velocity;
  double control;
};

class AxisProfile {
 public:
  AxisProfile() = default;
  // Throws InputError on a negative or non-finite duration or a non-finite control.
  AxisProfile(double position, double velocity, std::vector<ControlPiece> pieces);

  double start_position() const { return x0_; }
  double start_velocity() const { return v0_; }
  const std::vector<ControlPiece>& pieces() const { return pieces_; }
  double duration() const { return start_time_.empty() ? 0.0 : start_time_.back(); }

  AxisSample sample(double t) const;
  AxisSample end() const { return sample(duration()); }
  // The interior switch times (where the control changes), in increasing order.
  std::vector<double> switch_times() const;
  // The part of the profile on [0, t_end] (t_end clamped to [0, duration()]).
  AxisProfile truncated(double t_end) const;

 private:
  double x0_ = 0.0;
  double v0_ = 0.0;
  std::vector<ControlPiece> pieces_;
  // Cumulative data at the start of each piece, plus one entry for the end, so sampling is a
  // binary search and a short polynomial rather than a sum over all earlier pieces.
  std::vector<double> start_time_;
  std::vector<double> start_position_;
  std::vector<double> start_velocity_;
};

// The profile with control lambda u_a(t) + (1 - lambda) u_b(t). Both must start from the same state
// and last equally long (InputError otherwise); by linearity its state is the same convex
// combination of theirs at every t, so it reaches a common target at the common end time.
AxisProfile blend(const AxisProfile& a, const AxisProfile& b, double lambda);

}  // namespace dcol::seed
