// A motion of n decoupled double integrators over one common duration, each axis with its own
// piecewise-constant control (bang-bang for the seeder's segments). Time runs from 0 within the
// segment.
#pragma once

#include <vector>

#include "dcol/seed/axis_profile.hpp"
#include "dcol/seed/state.hpp"

namespace dcol::seed {

class ControlSegment {
 public:
  ControlSegment() = default;
  // Throws InputError if the axes' durations differ by more than 1e-9 (relative).
  explicit ControlSegment(std::vector<AxisProfile> axes);

  Index dimension() const { return static_cast<Index>(axes_.size()); }
  double duration() const { return duration_; }
  const AxisProfile& axis(Index i) const { return axes_.at(static_cast<std::size_t>(i)); }
  const std::vector<AxisProfile>& axes() const { return axes_; }

  Sample sample(double t) const;
  State start_state() const;
  State end_state() const;
  // 0, every axis's switch times, and duration(), sorted, without duplicates: on each interval
  // between consecutive entries all controls are constant.
  std::vector<double> breakpoints() const;
  // The part on [0, t_end].
  ControlSegment truncated(double t_end) const;

 private:
  std::vector<AxisProfile> axes_;
  double duration_ = 0.0;
};

// Axis by axis blend(a_i, b_i, lambda): control lambda u_a + (1 - lambda) u_b.
ControlSegment blend(const ControlSegment& a, const ControlSegment& b, double lambda);

}  // namespace dcol::seed
