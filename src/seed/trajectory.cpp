#include "dcol/seed/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <string>
#include <utility>

#include "dcol/core/error.hpp"

namespace dcol::seed {

// ---------------------------------------------------------------------------- ControlSegment

ControlSegment::ControlSegment(std::vector<AxisProfile> axes) : axes_(std::move(axes)) {
  for (const AxisProfile& a : axes_) duration_ = std::max(duration_, a.duration());
  for (const AxisProfile& a : axes_) {
    if (std::abs(a.duration() - duration_) > 1e-9 * (1.0 + duration_)) {
      throw InputError("seed: control segment axes last " + std::to_string(a.duration()) + " and " +
                       std::to_string(duration_));
    }
  }
}

Sample ControlSegment::sample(double t) const {
  const Index n = dimension();
  Sample s{VectorXd(n), VectorXd(n), VectorXd(n)};
  for (Index i = 0; i < n; ++i) {
    const AxisSample a = axes_[static_cast<std::size_t>(i)].sample(t);
    s.position[i] = a.position;
    s.velocity[i] = a.velocity;
    s.control[i] = a.control;
  }
  return s;
}

State ControlSegment::start_state() const {
  const Index n = dimension();
  State s{VectorXd(n), VectorXd(n)};
  for (Index i = 0; i < n; ++i) {
    s.position[i] = axes_[static_cast<std::size_t>(i)].start_position();
    s.velocity[i] = axes_[static_cast<std::size_t>(i)].start_velocity();
  }
  return s;
}

State ControlSegment::end_state() const {
  const Sample s = sample(duration_);
  return {s.position, s.velocity};
}

std::vector<double> ControlSegment::breakpoints() const {
  std::vector<double> t{0.0};
  for (const AxisProfile& a : axes_) {
    double acc = 0.0;
    for (const ControlPiece& p : a.pieces()) {
      acc += p.duration;
      t.push_back(std::min(acc, duration_));
    }
  }
  t.push_back(duration_);
  std::sort(t.begin(), t.end());
  // Merge breakpoints closer than rounding so no interval is a sliver.
  std::vector<double> out;
  for (double v : t) {
    if (out.empty() || v - out.back() > 1e-13 * (1.0 + duration_)) out.push_back(v);
  }
  if (out.size() >= 2) out.back() = duration_;
  return out;
}

ControlSegment ControlSegment::truncated(double t_end) const {
  std::vector<AxisProfile> axes;
  axes.reserve(axes_.size());
  for (const AxisProfile& a : axes_) axes.push_back(a.truncated(t_end));
  return ControlSegment(std::move(axes));
}

ControlSegment blend(const ControlSegment& a, const ControlSegment& b, double lambda) {
  if (a.dimension() != b.dimension()) throw InputError("seed: blend of segments of unequal size");
  std::vector<AxisProfile> axes;
  axes.reserve(static_cast<std::size_t>(a.dimension()));
  for (Index i = 0; i < a.dimension(); ++i) axes.push_back(blend(a.axis(i), b.axis(i), lambda));
  return ControlSegment(std::move(axes));
}

// ---------------------------------------------------------------------------- ArcSegment

ArcSegment::ArcSegment(const Eigen::Vector2d& centre, double radius, double s_start,
                       double speed_start, double speed_end, double length, int direction)
    : centre_(centre),
      radius_(radius),
      s_start_(s_start),
      speed_start_(speed_start),
      speed_end_(speed_end),
      length_(length),
      direction_(direction) {
  if (!(radius > 0.0) || !std::isfinite(radius)) throw InputError("seed: arc radius must be > 0");
  if (direction != 1 && direction != -1) throw InputError("seed: arc direction must be +1 or -1");
  if (!(speed_start >= 0.0) || !(speed_end >= 0.0) || !(length >= 0.0) ||
      !std::isfinite(speed_start + speed_end + length + s_start) || !centre.allFinite()) {
    throw InputError("seed: arc speeds and length must be finite and >= 0");
  }
  if (length == 0.0) {
    if (std::abs(speed_end - speed_start) > 1e-9 * (1.0 + speed_start)) {
      throw InputError("seed: a zero-length arc cannot change speed");
    }
    duration_ = 0.0;
    accel_ = 0.0;
    return;
  }
  if (!(speed_start + speed_end > 0.0)) throw InputError("seed: an arc cannot be run at speed 0");
  duration_ = 2.0 * length / (speed_start + speed_end);
  accel_ = (speed_end - speed_start) / duration_;
}

double ArcSegment::peak_acceleration() const {
  const double v = std::max(speed_start_, speed_end_);
  return std::hypot(accel_, v * v / radius_);
}

double ArcSegment::s_at(double t) const {
  const double tc = std::clamp(t, 0.0, duration_);
  const double travelled = std::min(length_, speed_start_ * tc + 0.5 * accel_ * tc * tc);
  return s_start_ + direction_ * travelled;
}

double ArcSegment::time_at_length(double travelled) const {
  const double l = std::clamp(travelled, 0.0, length_);
  if (l >= length_) return duration_;
  // Root of speed_start t + accel t^2 / 2 = l, in the form that stays accurate as accel -> 0.
  const double disc = speed_start_ * speed_start_ + 2.0 * accel_ * l;
  const double den = speed_start_ + std::sqrt(std::max(0.0, disc));
  return den > 0.0 ? std::min(duration_, 2.0 * l / den) : duration_;
}

Sample ArcSegment::sample(double t) const {
  const double tc = std::clamp(t, 0.0, duration_);
  const double phi = s_at(tc) / radius_;
  const double speed = std::max(0.0, speed_start_ + accel_ * tc);
  const double sn = std::sin(phi);
  const double cs = std::cos(phi);
  Sample out{VectorXd(2), VectorXd(2), VectorXd(2)};
  out.position << centre_.x() + radius_ * sn, centre_.y() + radius_ * cs;
  out.velocity << direction_ * speed * cs, -direction_ * speed * sn;
  const double normal = speed * speed / radius_;
  out.control << direction_ * accel_ * cs - normal * sn, -direction_ * accel_ * sn - normal * cs;
  return out;
}

State ArcSegment::start_state() const {
  const Sample s = sample(0.0);
  return {s.position, s.velocity};
}

State ArcSegment::end_state() const {
  const Sample s = sample(duration_);
  return {s.position, s.velocity};
}

// ---------------------------------------------------------------------------- Trajectory

double segment_duration(const Segment& segment) {
  return std::visit([](const auto& s) { return s.duration(); }, segment);
}

Sample sample_segment(const Segment& segment, double t) {
  return std::visit([t](const auto& s) { return s.sample(t); }, segment);
}

State segment_start_state(const Segment& segment) {
  return std::visit([](const auto& s) { return s.start_state(); }, segment);
}

State segment_end_state(const Segment& segment) {
  return std::visit([](const auto& s) { return s.end_state(); }, segment);
}

Trajectory::Trajectory(State start) : start_(std::move(start)) {
  if (start_.position.size() != start_.velocity.size()) {
    throw InputError("seed: start position and velocity differ in size");
  }
}

State Trajectory::end_state() const {
  if (segments_.empty()) return start_;
  return segment_end_state(segments_.back());
}

void Trajectory::append(Segment segment) {
  const State s = segment_start_state(segment);
  if (s.position.size() != dimension()) {
    throw InputError("seed: segment of dimension " + std::to_string(s.position.size()) +
                     " appended to a trajectory of dimension " + std::to_string(dimension()));
  }
  const State e = end_state();
  const double scale =
      1.0 + e.position.lpNorm<Eigen::Infinity>() + e.velocity.lpNorm<Eigen::Infinity>();
  const double gap = std::max((s.position - e.position).lpNorm<Eigen::Infinity>(),
                              (s.velocity - e.velocity).lpNorm<Eigen::Infinity>());
  if (gap > 1e-7 * scale) {
    throw InputError("seed: segment starts " + std::to_string(gap) +
                     " away from the trajectory's end state");
  }
  const double d = segment_duration(segment);
  if (!(d > 0.0)) return;
  if (start_times_.empty()) start_times_.push_back(0.0);
  start_times_.push_back(start_times_.back() + d);
  segments_.push_back(std::move(segment));
}

Sample Trajectory::raw_sample(double t) const {
  if (segments_.empty()) {
    return {start_.position, start_.velocity, VectorXd::Zero(dimension())};
  }
  // The last segment starting at or before t; t past the end samples the last segment's end.
  const auto it = std::upper_bound(start_times_.begin(), start_times_.end() - 1, t);
  std::size_t j = static_cast<std::size_t>(std::distance(start_times_.begin(), it));
  j = j == 0 ? 0 : j - 1;
  return sample_segment(segments_[j], t - start_times_[j]);
}

Sample Trajectory::sample(double t) const {
  Sample s = raw_sample(t);
  if (output_map_.size() != 0) {
    s.position = output_map_ * s.position;
    s.velocity = output_map_ * s.velocity;
  }
  return s;
}

TrajectorySamples Trajectory::sample(const VectorXd& times) const {
  const Index n = dimension();
  const Index m = times.size();
  TrajectorySamples out{times, MatrixXd(n, m), MatrixXd(n, m), MatrixXd(n, m)};
  for (Index j = 0; j < m; ++j) {
    const Sample s = sample(times[j]);
    out.position.col(j) = s.position;
    out.velocity.col(j) = s.velocity;
    out.control.col(j) = s.control;
  }
  return out;
}

TrajectorySamples Trajectory::sample_uniform(Index count) const {
  if (count < 2) throw InputError("seed: sample_uniform needs at least 2 samples");
  return sample(VectorXd::LinSpaced(count, 0.0, duration()));
}

void Trajectory::set_output_map(const MatrixXd& map) {
  if (map.rows() != dimension() || map.cols() != dimension()) {
    throw InputError("seed: output map must be " + std::to_string(dimension()) + " x " +
                     std::to_string(dimension()));
  }
  output_map_ = map;
}

}  // namespace dcol::seed
