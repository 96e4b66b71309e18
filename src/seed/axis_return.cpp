#include "dcol/seed/axis_return.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <string>
#include <utility>

#include "dcol/core/error.hpp"

namespace dcol::seed {

namespace {

void require_finite(double value, const char* what) {
  if (!std::isfinite(value)) throw InputError(std::string("seed: non-finite ") + what);
}

void require_bound(double a) {
  if (!(a > 0.0) || !std::isfinite(a)) {
    throw InputError("seed: acceleration bound must be positive and finite, got " +
                     std::to_string(a));
  }
}

void require_axis(double x, double v, double xf, double vf, double a) {
  require_bound(a);
  require_finite(x, "position");
  require_finite(v, "velocity");
  require_finite(xf, "target position");
  require_finite(vf, "target velocity");
}

// The two cases' radicands and switch velocities (w_a >= 0, w_d <= 0, clamped at 0), shared by
// the return function and the arrival-time gaps.
struct Radicands {
  double ra;
  double rd;
  double wa;
  double wd;
};

Radicands radicands(double x, double v, double xf, double vf, double a) {
  const double dx = xf - x;
  const double h = 0.5 * (v * v + vf * vf);
  const double ra = a * dx + h;
  const double rd = -a * dx + h;
  return {ra, rd, std::sqrt(std::max(0.0, ra)), -std::sqrt(std::max(0.0, rd))};
}

AxisReturn solve(double v, double vf, double a, const Radicands& q) {
  // A case is valid when its radicand and both arcs are >= 0; the score (in time units) is the
  // worst of those, so rounding that leaves a tiny negative arc or radicand on the switching
  // curve still picks a case, and the clamped radicand of an invalid case cannot pass for a
  // zero-length motion.
  const double a1 = (q.wa - v) / a;
  const double a2 = (q.wa - vf) / a;
  const double d1 = (v - q.wd) / a;
  const double d2 = (vf - q.wd) / a;
  const double score_a = std::min(a1, a2) - (q.ra < 0.0 ? std::sqrt(-q.ra) / a : 0.0);
  const double score_d = std::min(d1, d2) - (q.rd < 0.0 ? std::sqrt(-q.rd) / a : 0.0);
  const bool both_valid = score_a >= 0.0 && score_d >= 0.0;
  const bool accelerate = both_valid ? (a1 + a2 <= d1 + d2) : (score_a >= score_d);
  if (accelerate) {
    const double t1 = std::max(0.0, a1);
    const double t2 = std::max(0.0, a2);
    return {t1 + t2, t1, q.wa, AxisCase::kAccelerateFirst, a, -a};
  }
  const double t1 = std::max(0.0, d1);
  const double t2 = std::max(0.0, d2);
  return {t1 + t2, t1, q.wd, AxisCase::kDecelerateFirst, -a, a};
}

}  // namespace

AxisProfile::AxisProfile(double position, double velocity, std::vector<ControlPiece> pieces)
    : x0_(position), v0_(velocity) {
  require_finite(position, "start position");
  require_finite(velocity, "start velocity");
  pieces_.reserve(pieces.size());
  for (const ControlPiece& p : pieces) {
    if (!(p.duration >= 0.0) || !std::isfinite(p.duration)) {
      throw InputError("seed: control piece duration must be finite and >= 0, got " +
                       std::to_string(p.duration));
    }
    require_finite(p.control, "control");
    if (p.duration > 0.0) pieces_.push_back(p);
  }
  const std::size_t n = pieces_.size();
  start_time_.resize(n + 1);
  start_position_.resize(n + 1);
  start_velocity_.resize(n + 1);
  start_time_[0] = 0.0;
  start_position_[0] = x0_;
  start_velocity_[0] = v0_;
  for (std::size_t j = 0; j < n; ++j) {
    const double h = pieces_[j].duration;
    const double u = pieces_[j].control;
    start_time_[j + 1] = start_time_[j] + h;
    start_position_[j + 1] = start_position_[j] + start_velocity_[j] * h + 0.5 * u * h * h;
    start_velocity_[j + 1] = start_velocity_[j] + u * h;
  }
}

AxisSample AxisProfile::sample(double t) const {
  if (pieces_.empty()) return {x0_, v0_, 0.0};
  const std::size_t n = pieces_.size();
  if (!(t < start_time_[n]))
    return {start_position_[n], start_velocity_[n], pieces_[n - 1].control};
  if (!(t > 0.0)) return {x0_, v0_, pieces_[0].control};
  // The last piece whose start time is <= t.
  const auto it = std::upper_bound(start_time_.begin(), start_time_.end(), t);
  const std::size_t j = static_cast<std::size_t>(std::distance(start_time_.begin(), it)) - 1;
  const double tau = t - start_time_[j];
  const double u = pieces_[j].control;
  return {start_position_[j] + start_velocity_[j] * tau + 0.5 * u * tau * tau,
          start_velocity_[j] + u * tau, u};
}

std::vector<double> AxisProfile::switch_times() const {
  std::vector<double> out;
  for (std::size_t j = 1; j < pieces_.size(); ++j) {
    if (pieces_[j].control != pieces_[j - 1].control) out.push_back(start_time_[j]);
  }
  return out;
}

AxisProfile AxisProfile::truncated(double t_end) const {
  std::vector<ControlPiece> out;
  for (std::size_t j = 0; j < pieces_.size(); ++j) {
    if (start_time_[j] >= t_end) break;
    out.push_back({std::min(pieces_[j].duration, t_end - start_time_[j]), pieces_[j].control});
  }
  return AxisProfile(x0_, v0_, std::move(out));
}

AxisProfile blend(const AxisProfile& a, const AxisProfile& b, double lambda) {
  const double scale = 1.0 + std::abs(a.start_position()) + std::abs(a.start_velocity());
  if (std::abs(a.start_position() - b.start_position()) > 1e-9 * scale ||
      std::abs(a.start_velocity() - b.start_velocity()) > 1e-9 * scale) {
    throw InputError("seed: blend of profiles with different start states");
  }
  const double ta = a.duration();
  const double tb = b.duration();
  if (std::abs(ta - tb) > 1e-9 * (1.0 + ta)) {
    throw InputError("seed: blend of profiles with different durations (" + std::to_string(ta) +
                     " vs " + std::to_string(tb) + ")");
  }
  const auto& pa = a.pieces();
  const auto& pb = b.pieces();
  std::vector<ControlPiece> out;
  out.reserve(pa.size() + pb.size());
  std::size_t i = 0;
  std::size_t j = 0;
  double ra = pa.empty() ? 0.0 : pa[0].duration;  // time left in the current piece of a
  double rb = pb.empty() ? 0.0 : pb[0].duration;
  while (i < pa.size() && j < pb.size()) {
    const double h = std::min(ra, rb);
    out.push_back({h, lambda * pa[i].control + (1.0 - lambda) * pb[j].control});
    ra -= h;
    rb -= h;
    // Advance whichever piece ended; the tolerance stops a rounding sliver becoming a piece.
    if (ra <= 1e-15 * (1.0 + ta)) {
      if (++i < pa.size()) ra = pa[i].duration;
    }
    if (rb <= 1e-15 * (1.0 + ta)) {
      if (++j < pb.size()) rb = pb[j].duration;
    }
  }
  return AxisProfile(a.start_position(), a.start_velocity(), std::move(out));
}

AxisReturn axis_return(double x, double v, double xf, double vf, double a) {
  require_axis(x, v, xf, vf, a);
  return solve(v, vf, a, radicands(x, v, xf, vf, a));
}

double axis_return_time(double x, double v, double xf, double vf, double a) {
  return axis_return(x, v, xf, vf, a).time;
}

AxisProfile axis_time_optimal_profile(double x, double v, double xf, double vf, double a) {
  const AxisReturn r = axis_return(x, v, xf, vf, a);
  return AxisProfile(
      x, v, {{r.switch_time, r.first_control}, {r.time - r.switch_time, r.second_control}});
}

AxisTimes axis_arrival_times(double x, double v, double xf, double vf, double a) {
  require_axis(x, v, xf, vf, a);
  const Radicands q = radicands(x, v, xf, vf, a);
  AxisTimes t{solve(v, vf, a, q).time, 0, {0.0, 0.0}, {0.0, 0.0}};
  const auto add = [&t](double lo, double hi) {
    // Only the part above the minimum time matters; rounding can leave the minimum time a hair
    // inside the interval that it ends.
    lo = std::max(lo, t.min_time);
    if (hi > lo * (1.0 + 1e-12) + 1e-15) {
      t.gap_lo[t.gap_count] = lo;
      t.gap_hi[t.gap_count] = hi;
      ++t.gap_count;
    }
  };
  if (q.ra >= 0.0) add((-2.0 * q.wa - v - vf) / a, (2.0 * q.wa - v - vf) / a);
  if (q.rd >= 0.0) add((2.0 * q.wd + v + vf) / a, (-2.0 * q.wd + v + vf) / a);
  if (t.gap_count == 2 && t.gap_lo[1] < t.gap_lo[0]) {
    std::swap(t.gap_lo[0], t.gap_lo[1]);
    std::swap(t.gap_hi[0], t.gap_hi[1]);
  }
  return t;
}

bool axis_time_feasible(const AxisTimes& times, double time) {
  const double slack = 1e-9 * std::max(1.0, time);
  if (time < times.min_time - slack) return false;
  for (int g = 0; g < times.gap_count; ++g) {
    if (time > times.gap_lo[g] + slack && time < times.gap_hi[g] - slack) return false;
  }
  return true;
}

double common_arrival_time(const AxisTimes* axes, int count) {
  double t = 0.0;
  for (int i = 0; i < count; ++i) t = std::max(t, axes[i].min_time);
  // t only moves up to gap ends, so this settles after at most 2 count moves. The slack is at
  // rounding level: a time that only rounding puts inside a gap must not jump to its far end.
  for (int pass = 0; pass <= 2 * count; ++pass) {
    bool moved = false;
    const double slack = 1e-12 * std::max(1.0, t);
    for (int i = 0; i < count; ++i) {
      for (int g = 0; g < axes[i].gap_count; ++g) {
        if (t > axes[i].gap_lo[g] + slack && t < axes[i].gap_hi[g] - slack) {
          t = axes[i].gap_hi[g];
          moved = true;
        }
      }
    }
    if (!moved) break;
  }
  return t;
}

namespace {

// (+a, -a, +a) arcs; the (-a, +a, -a) case is this one applied to the mirrored axis.
ExtremalArcs plus_minus_plus(double x, double v, double xf, double vf, double a, double time) {
  const double q = (vf - v) / a;
  const double d = xf - x - v * time;
  const double t2 = std::max(0.0, 0.5 * (time - q));
  const double s = std::max(0.0, 0.5 * (time + q));
  const double den = time - q;
  double t1 = s;
  // den = 2 t2: when the middle arc vanishes the control is +a throughout and t1 is irrelevant.
  if (den > 1e-14 * (1.0 + time)) {
    t1 = (d / a - 0.5 * s * s + t2 * time - 0.5 * t2 * t2) / den;
  }
  t1 = std::clamp(t1, 0.0, s);
  return {t1, t2, s - t1, a};
}

}  // namespace

ExtremalArcs axis_extremal_arcs(double x, double v, double xf, double vf, double a, double time,
                                Extremal which) {
  const AxisTimes times = axis_arrival_times(x, v, xf, vf, a);
  require_finite(time, "extremal time");
  if (!axis_time_feasible(times, time)) {
    throw InputError("seed: the axis cannot arrive at exactly t = " + std::to_string(time) +
                     " (minimum time " + std::to_string(times.min_time) + ")");
  }
  if (which == Extremal::kPlusMinusPlus) return plus_minus_plus(x, v, xf, vf, a, time);
  ExtremalArcs m = plus_minus_plus(-x, -v, -xf, -vf, a, time);
  m.first_control = -a;
  return m;
}

AxisProfile axis_extremal_profile(double x, double v, double xf, double vf, double a, double time,
                                  Extremal which) {
  const ExtremalArcs e = axis_extremal_arcs(x, v, xf, vf, a, time, which);
  return AxisProfile(x, v,
                     {{e.t1, e.first_control}, {e.t2, -e.first_control}, {e.t3, e.first_control}});
}

}  // namespace dcol::seed
