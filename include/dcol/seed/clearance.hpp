// Clearance of planar paths from circles: the minimum over the path of |p(t) - c| - r (negative
// means the path enters the circle), found exactly rather than by sampling.
//
// A bang-bang segment is piecewise parabolic: on each interval of constant control the squared
// distance to the centre is a quartic in time, so its minimum lies at an end point or a root of
// the cubic derivative; the roots are bracketed on intervals where the cubic is monotone (split
// at the analytic roots of its quadratic derivative) and bisected. Each interval also keeps its
// bounding box, so circles far from the path are rejected without any root finding.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "dcol/seed/arc_segment.hpp"
#include "dcol/seed/circle.hpp"
#include "dcol/seed/control_segment.hpp"

namespace dcol::seed {

struct Clearance {
  double distance;  // min over the path of |p(t) - c| - r
  double time;      // a time where it is attained
};

// A two-axis control segment prepared for repeated circle queries. Throws InputError unless the
// segment is planar.
class ParabolicPath {
 public:
  explicit ParabolicPath(const ControlSegment& segment);

  double duration() const { return duration_; }
  const Eigen::AlignedBox2d& bounds() const { return bounds_; }

  Clearance clearance(const Circle& circle) const;
  // The minimum over the interior local minima of the distance and the end point, and over the
  // start only if the path does not start within `tolerance` of the boundary: a path that starts
  // touching the circle and moves away has a large clearance by this measure, one that dips back
  // in later does not. This is what a tangency search from a point on the boundary needs.
  Clearance clearance_after_start(const Circle& circle, double tolerance) const;
  // The first time the path is more than `tolerance` inside the circle, if ever.
  std::optional<double> first_entry(const Circle& circle, double tolerance) const;
  bool intersects(const Circle& circle, double tolerance) const {
    return first_entry(circle, tolerance).has_value();
  }

 private:
  struct Piece {
    double t0;
    double h;
    Eigen::Vector2d p;
    Eigen::Vector2d v;
    Eigen::Vector2d u;
    Eigen::AlignedBox2d box;
  };
  std::vector<Piece> pieces_;
  Eigen::AlignedBox2d bounds_;
  double duration_ = 0.0;
};

Clearance clearance(const ArcSegment& arc, const Circle& circle);

}  // namespace dcol::seed
