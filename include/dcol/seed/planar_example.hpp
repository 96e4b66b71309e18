// The paper's planar example (spec section 6), as a reusable definition: two decoupled double
// integrators x'' = u1, y'' = u2 with |u_i| <= 1, from (x, x', y, y') = (0, 0, 4, -0.2) to the
// origin at rest, among three circular obstacles.
//
// The paper's obstacle data is only in a lost figure; these are ours. Obstacle 0 is centred on the
// straight path x = 0, so it has two mirror detours; obstacle 1 also crosses the straight path, low
// on the left, and obstacle 2 flanks the right detour. They do not overlap and contain neither end
// point. The left detour is the worse one (the paper's "numerical noise picked the worse side"):
// greedily it takes 4.86 s, the right one 4.17 s, against 3.81 s with no obstacles; the seeder's
// tie look-ahead picks the right one.
#pragma once

#include <Eigen/Core>

#include "dcol/seed/circle.hpp"
#include "dcol/seed/planar_problem.hpp"
#include "dcol/seed/state.hpp"

namespace dcol::seed {

struct PlanarExampleObstacle {
  double x;
  double y;
  double radius;
};

inline constexpr PlanarExampleObstacle kPlanarExampleObstacles[] = {
    {0.0, 2.4, 0.9},
    {-0.35, 0.6, 0.4},
    {1.1, 1.0, 0.45},
};
// (x, x', y, y'): the paper's interleaved order.
inline constexpr double kPlanarExampleStart[4] = {0.0, 0.0, 4.0, -0.2};
inline constexpr double kPlanarExampleTarget[4] = {0.0, 0.0, 0.0, 0.0};
inline constexpr double kPlanarExampleControlBound = 1.0;

inline PlanarProblem planar_example() {
  PlanarProblem p;
  p.start = {Eigen::Vector2d(kPlanarExampleStart[0], kPlanarExampleStart[2]),
             Eigen::Vector2d(kPlanarExampleStart[1], kPlanarExampleStart[3])};
  p.target = {Eigen::Vector2d(kPlanarExampleTarget[0], kPlanarExampleTarget[2]),
              Eigen::Vector2d(kPlanarExampleTarget[1], kPlanarExampleTarget[3])};
  p.accel_bound = Eigen::Vector2d::Constant(kPlanarExampleControlBound);
  for (const PlanarExampleObstacle& o : kPlanarExampleObstacles) {
    p.obstacles.push_back({Eigen::Vector2d(o.x, o.y), o.radius});
  }
  return p;
}

}  // namespace dcol::seed
