// The planar obstacle problem as a built-in model: a point mass x'' = ux, y'' = uy with
// |ux| <= ax, |uy| <= ay, from a start state to a target state in minimum time (Mayer tf) among
// circular obstacles.
//
// States are in the seeder's interleaved order (x, vx, y, vy) = the paper's (x, x', y, y'), so a
// pseudo-return seed maps onto them one to one (planar_obstacles_guess_map()); controls (ux, uy).
// Start and target are fixed; t0 = 0.
//
// Each obstacle (centre c, radius r) is one output of the path constraint "obstacles",
//   ((x - c_x)^2 + (y - c_y)^2) / r^2 - 1 >= 0.
// The squared form rather than the signed distance |p - c| - r: it is smooth everywhere, while the
// distance's gradient is undefined at the centre, exactly where a straight-line guess through an
// obstacle puts a node; dividing by r^2 makes every obstacle's row dimensionless, so big and
// small obstacles are equally well scaled. Its zero set is the circle, as for the distance.
//
// planar_obstacles_example() is the paper's set-up with the obstacles of seed/planar_example.hpp;
// planar_obstacles_field() makes reproducible random instances for tests and benchmarks.
#pragma once

#include <algorithm>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "dcol/core/error.hpp"
#include "dcol/models/validation.hpp"
#include "dcol/ocp/problem.hpp"
#include "dcol/seed/circle.hpp"
#include "dcol/seed/guess.hpp"
#include "dcol/seed/planar_example.hpp"
#include "dcol/seed/planar_problem.hpp"
#include "dcol/seed/return_family.hpp"

namespace dcol::models {

struct PlanarDoubleIntegratorDynamics {
  template <class T>
  void operator()(const VecIn<T>& x, const VecIn<T>& u, const VecIn<T>&, const T&,
                  VecOut<T>& dx) const {
    dx[0] = x[1];
    dx[1] = u[0];
    dx[2] = x[3];
    dx[3] = u[1];
  }
};

struct CircleClearance {
  std::vector<seed::Circle> obstacles;
  template <class T>
  void operator()(const VecIn<T>& x, const VecIn<T>&, const VecIn<T>&, const T&,
                  VecOut<T>& out) const {
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
      const seed::Circle& c = obstacles[i];
      const T dx = x[0] - c.centre.x();
      const T dy = x[2] - c.centre.y();
      out[static_cast<Index>(i)] = (dx * dx + dy * dy) / (c.radius * c.radius) - 1.0;
    }
  }
};

struct PlanarObstaclesOptions {
  Eigen::Vector2d control_bound = Eigen::Vector2d::Ones();
  // The final time lies in [min_time, max_time_factor * T0], T0 the obstacle-free minimum time;
  // its guess (when no seed is applied) is T0.
  double min_time = 1e-2;
  double max_time_factor = 10.0;
};

inline const std::vector<std::string>& planar_obstacles_state_names() {
  static const std::vector<std::string> names = {"x", "vx", "y", "vy"};
  return names;
}
inline const std::vector<std::string>& planar_obstacles_control_names() {
  static const std::vector<std::string> names = {"ux", "uy"};
  return names;
}

// The seeder's (x, x', y, y') and (u1, u2) onto this model's states and controls.
inline seed::GuessMap planar_obstacles_guess_map() {
  return seed::GuessMap::interleaved(planar_obstacles_state_names(),
                                     planar_obstacles_control_names());
}

// Start and target are (x, vx, y, vy). Throws InputError on a radius that is not positive or a
// control bound that is not positive.
inline ocp::Problem planar_obstacles(const std::vector<seed::Circle>& obstacles,
                                     const Eigen::Vector4d& start, const Eigen::Vector4d& target,
                                     const PlanarObstaclesOptions& options = {}) {
  const Eigen::Vector2d& a = options.control_bound;
  if (!(a.minCoeff() > 0.0)) throw InputError("planar_obstacles: control bounds must be positive");
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    if (!(obstacles[i].radius > 0.0)) {
      throw InputError("planar_obstacles: obstacle " + std::to_string(i) +
                       " has a radius that is not positive");
    }
  }
  const seed::State from{Eigen::Vector2d(start[0], start[2]), Eigen::Vector2d(start[1], start[3])};
  const seed::State to{Eigen::Vector2d(target[0], target[2]),
                       Eigen::Vector2d(target[1], target[3])};
  const double free_time = seed::unconstrained_return_time(from, to, a);
  const double t_guess = std::max(free_time, 2.0 * options.min_time);
  const double t_max = std::max(options.max_time_factor * t_guess, 2.0 * t_guess);

  ocp::Problem problem;
  auto& phase =
      problem.add_phase("motion", planar_obstacles_state_names(), planar_obstacles_control_names());
  phase.set_dynamics(PlanarDoubleIntegratorDynamics{})
      .set_mayer(FinalTime{})
      .set_control_bounds(-a, a)
      .fix_initial_state(start)
      .fix_final_state(target)
      .set_initial_time(0.0)
      .set_final_time_bounds(options.min_time, t_max, t_guess);
  if (!obstacles.empty()) {
    const Index m = static_cast<Index>(obstacles.size());
    phase.add_path_constraint("obstacles", VectorXd::Zero(m), VectorXd::Constant(m, ocp::kInf),
                              CircleClearance{obstacles});
  }
  return problem;
}

inline ocp::Problem planar_obstacles(const seed::PlanarProblem& p) {
  PlanarObstaclesOptions options;
  options.control_bound = p.accel_bound;
  const Eigen::Vector4d start(p.start.position[0], p.start.velocity[0], p.start.position[1],
                              p.start.velocity[1]);
  const Eigen::Vector4d target(p.target.position[0], p.target.velocity[0], p.target.position[1],
                               p.target.velocity[1]);
  return planar_obstacles(p.obstacles, start, target, options);
}

// The paper's example (spec section 6): (0, 0, 4, -0.2) to the origin at rest, |u_i| <= 1, the
// three obstacles of seed/planar_example.hpp.
inline ocp::Problem planar_obstacles_example() {
  return planar_obstacles(seed::planar_example());
}

// A random field: from (x0, 8) with x0 in [-1.5, 1.5] to the origin, both at rest, |u_i| <= 1,
// `count` non-overlapping circles (radii in [0.5, 1.3], gaps >= 0.1, clear of both ends by 0.2)
// in [-3, 3] x [0.8, 7.2]; the first two are centred near the straight path, so that the
// straight-line guess is never collision-free and the optimum usually lies above the obstacle-free
// time. The same `seed` gives the same field with the same standard library (the distributions
// are implementation-defined).
inline seed::PlanarProblem planar_obstacles_field(std::uint32_t seed, int count) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(-3.0, 3.0);
  std::uniform_real_distribution<double> uy(0.8, 7.2);
  std::uniform_real_distribution<double> ur(0.5, 1.3);
  std::uniform_real_distribution<double> start_x(-1.5, 1.5);
  std::uniform_real_distribution<double> along(0.15, 0.85);
  std::uniform_real_distribution<double> across(-0.3, 0.3);
  seed::PlanarProblem p;
  p.start = {Eigen::Vector2d(start_x(rng), 8.0), Eigen::Vector2d::Zero()};
  p.target = {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
  p.accel_bound = Eigen::Vector2d::Ones();
  const Eigen::Vector2d line = p.start.position - p.target.position;
  for (int tries = 0; static_cast<int>(p.obstacles.size()) < count && tries < 100000; ++tries) {
    const bool on_line = p.obstacles.size() < 2;
    Eigen::Vector2d centre(ux(rng), uy(rng));
    if (on_line) centre = p.target.position + along(rng) * line + Eigen::Vector2d(across(rng), 0.0);
    const seed::Circle c{centre, ur(rng)};
    bool ok = c.distance(p.start.position) > 0.2 && c.distance(p.target.position) > 0.2;
    for (const seed::Circle& o : p.obstacles) {
      ok = ok && (o.centre - c.centre).norm() > o.radius + c.radius + 0.1;
    }
    if (ok) p.obstacles.push_back(c);
  }
  return p;
}

}  // namespace dcol::models
