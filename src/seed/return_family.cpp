#include "dcol/seed/return_family.hpp"

#include <algorithm>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "dcol/core/error.hpp"

namespace dcol::seed {

namespace {

void check_sizes(const State& from, const State& to, const VectorXd& bound) {
  const Index n = bound.size();
  if (n == 0 || from.position.size() != n || from.velocity.size() != n || to.position.size() != n ||
      to.velocity.size() != n) {
    throw InputError("seed: state and bound sizes differ (bound has " + std::to_string(n) +
                     ", start position " + std::to_string(from.position.size()) +
                     ", target position " + std::to_string(to.position.size()) + ")");
  }
}

}  // namespace

UnconstrainedReturn unconstrained_return(const State& from, const State& to,
                                         const VectorXd& accel_bound) {
  check_sizes(from, to, accel_bound);
  const Index n = accel_bound.size();
  std::vector<AxisTimes> times;
  times.reserve(static_cast<std::size_t>(n));
  UnconstrainedReturn r{0.0, 0, VectorXd(n)};
  for (Index i = 0; i < n; ++i) {
    times.push_back(axis_arrival_times(from.position[i], from.velocity[i], to.position[i],
                                       to.velocity[i], accel_bound[i]));
    r.axis_times[i] = times.back().min_time;
  }
  r.time = common_arrival_time(times.data(), static_cast<int>(n));
  // The axis that sets T: the one whose minimum time or gap end is T (closest, on rounding).
  double best = std::numeric_limits<double>::infinity();
  for (Index i = 0; i < n; ++i) {
    const AxisTimes& t = times[static_cast<std::size_t>(i)];
    double d = std::abs(t.min_time - r.time);
    for (int g = 0; g < t.gap_count; ++g) d = std::min(d, std::abs(t.gap_hi[g] - r.time));
    if (d < best) {
      best = d;
      r.slowest_axis = i;
    }
  }
  return r;
}

double unconstrained_return_time(const State& from, const State& to, const VectorXd& accel_bound) {
  return unconstrained_return(from, to, accel_bound).time;
}

ReturnFamily::ReturnFamily(const State& from, const State& to, const VectorXd& accel_bound)
    : from_(from), to_(to), accel_bound_(accel_bound) {
  const UnconstrainedReturn r = unconstrained_return(from, to, accel_bound);
  time_ = r.time;
  slowest_axis_ = r.slowest_axis;
  for (int k = 0; k < 2; ++k) {
    const Extremal which = k == 0 ? Extremal::kPlusMinusPlus : Extremal::kMinusPlusMinus;
    std::vector<AxisProfile> axes;
    axes.reserve(static_cast<std::size_t>(accel_bound.size()));
    for (Index i = 0; i < accel_bound.size(); ++i) {
      const double x = from.position[i];
      const double v = from.velocity[i];
      const double xf = to.position[i];
      const double vf = to.velocity[i];
      // The axis that sets T moves time-optimally if T is its minimum time; at a gap's end the
      // extremal formula gives its unique control.
      if (i == slowest_axis_ && r.axis_times[i] == time_) {
        axes.push_back(axis_time_optimal_profile(x, v, xf, vf, accel_bound[i]));
      } else {
        axes.push_back(axis_extremal_profile(x, v, xf, vf, accel_bound[i], time_, which));
      }
    }
    extremal_[k] = ControlSegment(std::move(axes));
  }
}

ExtremalArcs ReturnFamily::arcs(Index axis, Extremal which) const {
  if (axis < 0 || axis >= dimension()) throw InputError("seed: axis index out of range");
  const double x = from_.position[axis];
  const double v = from_.velocity[axis];
  const double xf = to_.position[axis];
  const double vf = to_.velocity[axis];
  if (axis == slowest_axis_) {
    const AxisReturn r = axis_return(x, v, xf, vf, accel_bound_[axis]);
    if (r.time == time_) return {r.switch_time, r.time - r.switch_time, 0.0, r.first_control};
  }
  return axis_extremal_arcs(x, v, xf, vf, accel_bound_[axis], time_, which);
}

ControlSegment ReturnFamily::member(double lambda) const {
  return blend(extremal_[0], extremal_[1], std::clamp(lambda, 0.0, 1.0));
}

MatrixXd ReturnFamily::extremal_path(Extremal which, Index count) const {
  if (count < 2) throw InputError("seed: extremal_path needs at least 2 samples");
  const ControlSegment& e = extremal(which);
  MatrixXd out(dimension(), count);
  for (Index j = 0; j < count; ++j) {
    out.col(j) = e.sample(time_ * static_cast<double>(j) / static_cast<double>(count - 1)).position;
  }
  return out;
}

}  // namespace dcol::seed
