// A planar motion along a circle with a tangential speed that is linear in time (constant
// tangential acceleration), the constrained arc of the spec's section 3.
//
// Convention of the spec's (18)-(19): the point at arc length s is c + r (sin(s/r), cos(s/r)), so s
// = 0 is the top of the circle and increasing s runs clockwise. direction = +1 moves with s
// increasing (clockwise), -1 with s decreasing; speeds are magnitudes >= 0, the spec's signed
// s' is direction * speed. The control on the arc is the acceleration
//   u = direction * s'' * (cos(s/r), -sin(s/r)) + (speed^2 / r) * (-sin(s/r), -cos(s/r)).
#pragma once

#include <Eigen/Core>

#include "dcol/seed/state.hpp"

namespace dcol::seed {

class ArcSegment {
 public:
  ArcSegment() = default;
  // length >= 0 is the arc length travelled. A zero-length arc needs equal speeds; a positive
  // length needs a positive speed at one end at least. Throws InputError otherwise.
  ArcSegment(const Eigen::Vector2d& centre, double radius, double s_start, double speed_start,
             double speed_end, double length, int direction);

  const Eigen::Vector2d& centre() const { return centre_; }
  double radius() const { return radius_; }
  double s_start() const { return s_start_; }
  double s_end() const { return s_start_ + direction_ * length_; }
  double speed_start() const { return speed_start_; }
  double speed_end() const { return speed_end_; }
  double length() const { return length_; }
  int direction() const { return direction_; }
  double duration() const { return duration_; }
  double tangential_acceleration() const { return accel_; }
  // The largest acceleration magnitude on the arc (at the faster end).
  double peak_acceleration() const;

  // Arc length coordinate s at time t in [0, duration()] (clamped).
  double s_at(double t) const;
  // The time at which the arc length travelled reaches `travelled` (clamped to [0, length()]).
  double time_at_length(double travelled) const;
  Sample sample(double t) const;
  State start_state() const;
  State end_state() const;

 private:
  Eigen::Vector2d centre_ = Eigen::Vector2d::Zero();
  double radius_ = 1.0;
  double s_start_ = 0.0;
  double speed_start_ = 0.0;
  double speed_end_ = 0.0;
  double length_ = 0.0;
  int direction_ = 1;
  double duration_ = 0.0;
  double accel_ = 0.0;
};

}  // namespace dcol::seed
