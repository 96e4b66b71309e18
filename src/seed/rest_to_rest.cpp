#include "dcol/seed/rest_to_rest.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "dcol/core/error.hpp"
#include "dcol/seed/return_family.hpp"

namespace dcol::seed {

namespace {

struct Extent {
  double lowest;
  double highest;
  double peak_speed;
  double peak_accel;
};

// Exact extent of a piecewise-constant-acceleration profile: positions are extreme at piece ends
// or where the velocity crosses zero, speeds at piece ends.
Extent extent(const AxisProfile& p) {
  double x = p.start_position(), v = p.start_velocity();
  Extent e{x, x, std::abs(v), 0.0};
  for (const ControlPiece& piece : p.pieces()) {
    const double u = piece.control, h = piece.duration;
    if (u != 0.0) {
      const double t = -v / u;
      if (t > 0.0 && t < h) {
        const double vertex = x + v * t + 0.5 * u * t * t;
        e.lowest = std::min(e.lowest, vertex);
        e.highest = std::max(e.highest, vertex);
      }
    }
    x += v * h + 0.5 * u * h * h;
    v += u * h;
    e.lowest = std::min(e.lowest, x);
    e.highest = std::max(e.highest, x);
    e.peak_speed = std::max(e.peak_speed, std::abs(v));
    if (h > 0.0) e.peak_accel = std::max(e.peak_accel, std::abs(u));
  }
  return e;
}

std::vector<AxisProfile> profiles(const VectorXd& start, const VectorXd& goal, const VectorXd& a,
                                  const RestToRestOptions& o, double& time, Index& slowest) {
  const Index n = start.size();
  VectorXd times(n);
  for (Index j = 0; j < n; ++j) times[j] = 2.0 * std::sqrt(std::abs(goal[j] - start[j]) / a[j]);
  time = times.maxCoeff(&slowest);
  std::vector<AxisProfile> axes;
  if (o.synchronisation == JointSynchronisation::kFamilyMember) {
    const State from{start, VectorXd::Zero(n)};
    const State to{goal, VectorXd::Zero(n)};
    const ReturnFamily family(from, to, a);
    time = family.time();
    slowest = family.slowest_axis();
    return family.member(o.lambda).axes();
  }
  for (Index j = 0; j < n; ++j) {
    const double d = goal[j] - start[j];
    if (d == 0.0) {
      axes.emplace_back(start[j], 0.0, std::vector<ControlPiece>{{time, 0.0}});
      continue;
    }
    // A joint that sets T uses exactly its own bound; the others scale down to arrive with it.
    const double alpha = j == slowest ? std::copysign(a[j], d) : 4.0 * d / (time * time);
    axes.emplace_back(start[j], 0.0,
                      std::vector<ControlPiece>{{0.5 * time, alpha}, {0.5 * time, -alpha}});
  }
  return axes;
}

}  // namespace

RestToRestSeed rest_to_rest_seed(const ManipulatorLimits& limits,
                                 const JointAccelerationBounds& bounds, const VectorXd& start,
                                 const VectorXd& goal, const RestToRestOptions& options) {
  const Index n = limits.torque_limit.size();
  if (start.size() != n || goal.size() != n || bounds.acceleration.size() != n) {
    throw InputError("rest to rest: start, goal and acceleration bounds need " + std::to_string(n) +
                     " entries");
  }
  if (!(bounds.acceleration.minCoeff() > 0.0)) {
    throw InputError("rest to rest: acceleration bounds must be positive");
  }
  for (Index j = 0; j < n; ++j) {
    for (double q : {start[j], goal[j]}) {
      if (!(q >= limits.joint_lower[j] && q <= limits.joint_upper[j])) {
        throw InputError("rest to rest: joint " + std::to_string(j) + " position " +
                         std::to_string(q) + " lies outside its range [" +
                         std::to_string(limits.joint_lower[j]) + ", " +
                         std::to_string(limits.joint_upper[j]) + "]");
      }
    }
  }
  RestToRestSeed seed;
  seed.trajectory = Trajectory(State{start, VectorXd::Zero(n)});
  seed.acceleration = bounds.acceleration;
  seed.peak_speed = VectorXd::Zero(n);
  seed.torque_ratio = VectorXd::Zero(n);
  seed.velocity_term_ratio = VectorXd::Zero(n);
  if (start == goal) return seed;

  VectorXd a = bounds.acceleration;
  for (int pass = 0; pass < 2; ++pass) {
    double time = 0.0;
    Index slowest = 0;
    const std::vector<AxisProfile> axes = profiles(start, goal, a, options, time, slowest);
    VectorXd lower(n), upper(n), speed(n), accel(n);
    for (Index j = 0; j < n; ++j) {
      const Extent e = extent(axes[j]);
      lower[j] = e.lowest;
      upper[j] = e.highest;
      speed[j] = e.peak_speed;
      accel[j] = e.peak_accel;
    }
    VectorXd velocity;
    const VectorXd bound =
        torque_bound(limits, lower, upper, accel, speed, options.sampling, &velocity);
    const double worst = bound.cwiseQuotient(limits.torque_limit).maxCoeff();
    const bool slow_down = options.allow_time_scaling && worst > 1.0;
    const bool speed_up = options.speed_up && worst < 1.0 && worst > 0.0;
    if (pass == 0 && (slow_down || speed_up)) {
      // Homogeneity: slowing by sigma divides every torque bound by sigma^2.
      // (A hair more: the bound of the slowed motion is recomputed, and rounding in its extent
      // and difference quotients could leave the ratio a few 1e-12 above 1.)
      const double factor = worst * (1.0 + 1e-9);
      seed.time_scale = std::sqrt(factor);
      a /= factor;
      continue;
    }
    seed.trajectory = Trajectory(State{start, VectorXd::Zero(n)});
    seed.trajectory.append(ControlSegment(axes));
    seed.time = time;
    seed.slowest_joint = slowest;
    seed.acceleration = a;
    seed.peak_speed = speed;
    seed.torque_ratio = bound.cwiseQuotient(limits.torque_limit);
    seed.velocity_term_ratio = velocity.cwiseQuotient(limits.torque_limit);
    seed.within_joint_limits = true;
    for (Index j = 0; j < n; ++j) {
      const double slack = 1e-12 * (1.0 + std::abs(limits.joint_upper[j] - limits.joint_lower[j]));
      seed.within_joint_limits = seed.within_joint_limits &&
                                 lower[j] >= limits.joint_lower[j] - slack &&
                                 upper[j] <= limits.joint_upper[j] + slack;
    }
    break;
  }
  return seed;
}

std::function<VectorXd(const Sample&)> joint_torques(MassMatrixFunction mass_matrix,
                                                     BiasFunction bias) {
  if (!mass_matrix) throw InputError("joint torques: no mass matrix function");
  return [m = std::move(mass_matrix), c = std::move(bias)](const Sample& s) -> VectorXd {
    VectorXd tau = m(s.position) * s.control;
    if (c) tau += c(s.position, s.velocity);
    return tau;
  };
}

}  // namespace dcol::seed
