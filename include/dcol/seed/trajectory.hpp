// The seeder's result: a continuous trajectory made of bang-bang segments and circular arcs, one
// after the other from t = 0, with position and velocity continuous at every junction.
//
// The segments live in the coordinates the seeder works in (y, where y'' = u). An optional output
// map P (n x n) reports position and velocity as P y and P y' and leaves the control u unchanged:
// with the inertia transform y = M theta, P = M^-1 gives theta and theta' while u stays the
// actuator effort M theta''. Sampling clamps t to [0, duration()]; an empty trajectory stays at its
// start state with zero control. Samples onto a vector of times are what seeds a collocation mesh.
#pragma once

#include <variant>
#include <vector>

#include "dcol/seed/arc_segment.hpp"
#include "dcol/seed/control_segment.hpp"
#include "dcol/seed/state.hpp"

namespace dcol::seed {

using Segment = std::variant<ControlSegment, ArcSegment>;

double segment_duration(const Segment& segment);
Sample sample_segment(const Segment& segment, double t);
State segment_start_state(const Segment& segment);
State segment_end_state(const Segment& segment);

// Column j holds the sample at time(j).
struct TrajectorySamples {
  VectorXd time;
  MatrixXd position;
  MatrixXd velocity;
  MatrixXd control;
};

class Trajectory {
 public:
  Trajectory() = default;
  // An empty trajectory at `start` (in the seeder's coordinates).
  explicit Trajectory(State start);

  Index dimension() const { return static_cast<Index>(start_.position.size()); }
  double duration() const { return start_times_.empty() ? 0.0 : start_times_.back(); }
  Index segment_count() const { return static_cast<Index>(segments_.size()); }
  const Segment& segment(Index i) const { return segments_.at(static_cast<std::size_t>(i)); }
  double segment_start_time(Index i) const { return start_times_.at(static_cast<std::size_t>(i)); }

  // Appends after the current end. Throws InputError on a dimension mismatch or if the segment
  // does not start at the current end state (tolerance 1e-7, relative to the state's size).
  // Zero-duration segments are skipped.
  void append(Segment segment);

  // Position and velocity through the output map; control as is.
  Sample sample(double t) const;
  TrajectorySamples sample(const VectorXd& times) const;
  // `count` >= 2 equally spaced samples on [0, duration()].
  TrajectorySamples sample_uniform(Index count) const;
  // Start and end in the seeder's coordinates (the output map is not applied).
  const State& start_state() const { return start_; }
  State end_state() const;

  // P must be dimension() x dimension(); InputError otherwise.
  void set_output_map(const MatrixXd& map);
  const MatrixXd& output_map() const { return output_map_; }

 private:
  Sample raw_sample(double t) const;

  State start_;
  std::vector<Segment> segments_;
  // start_times_[i] is when segment i starts; one extra entry holds the end time.
  std::vector<double> start_times_;
  MatrixXd output_map_;  // empty: identity
};

}  // namespace dcol::seed
