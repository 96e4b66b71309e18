#include "dcol/seed/constrained_return.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "dcol/core/error.hpp"
#include "dcol/seed/axis_return.hpp"
#include "dcol/seed/return_family.hpp"
#include "nelder_mead.hpp"

namespace dcol::seed {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;
constexpr double kInf = std::numeric_limits<double>::infinity();

void check_planar(const State& from, const State& to, const Eigen::Vector2d& bound) {
  if (from.position.size() != 2 || from.velocity.size() != 2 || to.position.size() != 2 ||
      to.velocity.size() != 2) {
    throw InputError("seed: the constrained return function is planar (2 axes)");
  }
  if (!(bound.minCoeff() > 0.0) || !bound.allFinite()) {
    throw InputError("seed: acceleration bounds must be positive and finite");
  }
}

// w_u between two planar states given as fixed-size vectors: unconstrained_return_time without
// the allocations of State, since the search evaluates it thousands of times.
double planar_return_time(const Eigen::Vector2d& p0, const Eigen::Vector2d& v0,
                          const Eigen::Vector2d& p1, const Eigen::Vector2d& v1,
                          const Eigen::Vector2d& a) {
  const AxisTimes t[2] = {axis_arrival_times(p0.x(), v0.x(), p1.x(), v1.x(), a.x()),
                          axis_arrival_times(p0.y(), v0.y(), p1.y(), v1.y(), a.y())};
  return common_arrival_time(t, 2);
}

struct Junctions {
  double s1;
  double speed1;
  double s2;
  double speed2;
  double length;
};

// One side's search problem.
struct Side {
  Eigen::Vector2d p0;
  Eigen::Vector2d v0;
  Eigen::Vector2d pf;
  Eigen::Vector2d vf;
  Eigen::Vector2d bound;
  Circle arc;
  int direction;
  double a_min;
  double v_max;

  void boundary(double s, double speed, Eigen::Vector2d& p, Eigen::Vector2d& v) const {
    const double phi = s / arc.radius;
    const double sn = std::sin(phi);
    const double cs = std::cos(phi);
    p = arc.centre + arc.radius * Eigen::Vector2d(sn, cs);
    v = direction * speed * Eigen::Vector2d(cs, -sn);
  }

  // z = (phi1, dphi, mu, nu), already inside the box.
  Junctions decode(const Eigen::Vector4d& z) const {
    const double length = arc.radius * z[1];
    const double mu = z[2];
    const double nu = z[3];
    const double fast = mu * v_max;
    const double tangential = a_min * std::sqrt(std::max(0.0, 1.0 - mu * mu * mu * mu));
    const double change =
        std::abs(nu) * 2.0 * length * tangential;  // allowed |speed2^2 - speed1^2|
    const double slow = std::sqrt(std::max(0.0, fast * fast - change));
    const double s1 = arc.radius * z[0];
    const double s2 = s1 + direction * length;
    return nu >= 0.0 ? Junctions{s1, slow, s2, fast, length}
                     : Junctions{s1, fast, s2, slow, length};
  }

  double cost(const Junctions& j) const {
    double tau2 = 0.0;
    if (j.length > 0.0) {
      if (!(j.speed1 + j.speed2 > 0.0)) return kInf;
      tau2 = 2.0 * j.length / (j.speed1 + j.speed2);
    }
    Eigen::Vector2d pe;
    Eigen::Vector2d ve;
    Eigen::Vector2d px;
    Eigen::Vector2d vx;
    boundary(j.s1, j.speed1, pe, ve);
    boundary(j.s2, j.speed2, px, vx);
    return planar_return_time(p0, v0, pe, ve, bound) + tau2 +
           planar_return_time(px, vx, pf, vf, bound);
  }
};

Eigen::Vector4d clamp_to_box(const Eigen::Vector4d& z) {
  return {z[0], std::clamp(z[1], 0.0, kTwoPi), std::clamp(z[2], 0.0, 1.0),
          std::clamp(z[3], -1.0, 1.0)};
}

double wrap_positive(double angle) {
  double a = std::fmod(angle, kTwoPi);
  if (a < 0.0) a += kTwoPi;
  return a;
}

// The angle of the point where a line through q touches the circle on the given side: +1 gives
// the tangent point that a clockwise motion reaches from q (for the start), and the target's
// tangent point for that motion is the one with sign -direction.
double tangent_angle(const Circle& circle, const Eigen::Vector2d& q, int sign) {
  const double d = (q - circle.centre).norm();
  const double beta = d > circle.radius ? std::acos(circle.radius / d) : 0.0;
  return circle.angle_of(q) + sign * beta;
}

ControlSegment pick_member(const State& from, const State& to, const Eigen::Vector2d& bound,
                           const Circle& obstacle, const ConstrainedReturnOptions& options,
                           bool& clear) {
  const ReturnFamily family(from, to, bound);
  const auto member =
      free_member(family, {obstacle}, options.contact_tolerance, options.member_grid);
  clear = member.has_value();
  return member ? member->path : family.member(0.5);
}

}  // namespace

Trajectory ConstrainedReturn::trajectory() const {
  Trajectory t(approach.start_state());
  t.append(approach);
  t.append(arc);
  t.append(departure);
  return t;
}

double arc_speed_limit(const Eigen::Vector2d& accel_bound, double radius) {
  return std::sqrt(accel_bound.minCoeff() * radius);
}

double constrained_cost(const State& from, const State& to, const Eigen::Vector2d& accel_bound,
                        const Circle& arc_circle, int direction, double s1, double speed1,
                        double s2, double speed2) {
  check_planar(from, to, accel_bound);
  const double a = accel_bound.minCoeff();
  const double r = arc_circle.radius;
  const double v_max = arc_speed_limit(accel_bound, r);
  const double length = direction * (s2 - s1);
  const double slack = 1e-12;
  if (!(length >= 0.0) || length > kTwoPi * r || speed1 < 0.0 || speed2 < 0.0 ||
      std::max(speed1, speed2) > v_max * (1.0 + slack)) {
    return kInf;
  }
  if (length == 0.0 && speed1 != speed2) return kInf;
  if (length > 0.0) {
    const double fast = std::max(speed1, speed2);
    const double tangential = (speed2 * speed2 - speed1 * speed1) / (2.0 * length);
    const double normal = fast * fast / r;
    if (tangential * tangential + normal * normal > a * a * (1.0 + slack)) return kInf;
  }
  const Side side{from.position, from.velocity, to.position, to.velocity, accel_bound,
                  arc_circle,    direction,     a,           v_max};
  return side.cost({s1, speed1, s2, speed2, length});
}

std::vector<ConstrainedReturn> constrained_return_candidates(
    const State& from, const State& to, const Eigen::Vector2d& accel_bound, const Circle& obstacle,
    int direction, const ConstrainedReturnOptions& options, double arc_radius) {
  check_planar(from, to, accel_bound);
  if (direction != 1 && direction != -1) throw InputError("seed: direction must be +1 or -1");
  if (!(obstacle.radius > 0.0)) throw InputError("seed: obstacle radius must be positive");
  const double radius = arc_radius > 0.0 ? arc_radius : obstacle.radius;
  if (radius < obstacle.radius) throw InputError("seed: the arc must not run inside the obstacle");
  const Circle arc_circle{obstacle.centre, radius};
  const double a_min = accel_bound.minCoeff();
  const Side side{from.position, from.velocity, to.position,
                  to.velocity,   accel_bound,   arc_circle,
                  direction,     a_min,         arc_speed_limit(accel_bound, radius)};
  const auto objective = [&side](const Eigen::Vector4d& z) {
    const Eigen::Vector4d zc = clamp_to_box(z);
    return side.cost(side.decode(zc)) + (z - zc).lpNorm<1>();
  };

  const double phi1 = tangent_angle(arc_circle, side.p0, direction);
  const double phi2 = tangent_angle(arc_circle, side.pf, -direction);
  const double dphi = std::min(wrap_positive(direction * (phi2 - phi1)), 0.999 * kTwoPi);
  const Eigen::Vector4d step(0.25, 0.25, 0.15, 0.3);

  struct Minimum {
    Eigen::Vector4d z;
    double value;
  };
  std::vector<Minimum> minima;
  for (double speed : options.start_speeds) {
    Eigen::Vector4d z(phi1, dphi, std::clamp(speed, 0.0, 1.0), 0.0);
    double value = kInf;
    for (int run = 0; run < 2; ++run) {
      const auto r = detail::nelder_mead<4>(objective, z, step, options.max_evaluations,
                                            options.cost_tolerance, options.parameter_tolerance);
      if (r.value < value) {
        value = r.value;
        z = clamp_to_box(r.x);
      }
    }
    if (!std::isfinite(value)) continue;
    // Duplicates are judged on the junctions, not on z: nu is arbitrary on a zero-length arc.
    const Junctions j = side.decode(z);
    bool duplicate = false;
    for (const Minimum& m : minima) {
      const Junctions k = side.decode(m.z);
      const double dj = std::max({std::abs(j.s1 - k.s1), std::abs(j.s2 - k.s2),
                                  std::abs(j.speed1 - k.speed1), std::abs(j.speed2 - k.speed2)});
      if (std::abs(m.value - value) <= 1e-7 * (1.0 + value) && dj < 1e-4 * (1.0 + radius)) {
        duplicate = true;
      }
    }
    if (!duplicate) minima.push_back({z, value});
  }
  std::sort(minima.begin(), minima.end(),
            [](const Minimum& a, const Minimum& b) { return a.value < b.value; });

  std::vector<ConstrainedReturn> out;
  for (const Minimum& m : minima) {
    const Junctions j = side.decode(m.z);
    ConstrainedReturn c{};
    c.direction = direction;
    c.s1 = j.s1;
    c.speed1 = j.speed1;
    c.s2 = j.s2;
    c.speed2 = j.speed2;
    c.arc_circle = arc_circle;
    c.entry = arc_circle.boundary_state(j.s1, direction * j.speed1);
    c.exit = arc_circle.boundary_state(j.s2, direction * j.speed2);
    c.approach = pick_member(from, c.entry, accel_bound, obstacle, options, c.approach_clear);
    c.arc = ArcSegment(arc_circle.centre, radius, j.s1, j.speed1, j.speed2, j.length, direction);
    c.departure = pick_member(c.exit, to, accel_bound, obstacle, options, c.departure_clear);
    c.tau1 = c.approach.duration();
    c.tau2 = c.arc.duration();
    c.tau3 = c.departure.duration();
    c.time = c.tau1 + c.tau2 + c.tau3;
    out.push_back(std::move(c));
  }
  return out;
}

std::optional<ConstrainedReturn> constrained_return(const State& from, const State& to,
                                                    const Eigen::Vector2d& accel_bound,
                                                    const Circle& obstacle,
                                                    const ConstrainedReturnOptions& options) {
  check_planar(from, to, accel_bound);
  const double tol = options.contact_tolerance;
  if (obstacle.distance(from.position) < -tol || obstacle.distance(to.position) < -tol) {
    throw InputError("seed: start or target inside the obstacle");
  }
  std::optional<ConstrainedReturn> best;
  for (int direction : {1, -1}) {
    for (ConstrainedReturn& c :
         constrained_return_candidates(from, to, accel_bound, obstacle, direction, options)) {
      if (!c.approach_clear || !c.departure_clear) continue;
      if (!best || c.time < best->time) best = std::move(c);
      break;
    }
  }
  return best;
}

}  // namespace dcol::seed
