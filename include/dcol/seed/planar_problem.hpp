// A planar seeding problem in the seeder's coordinates: two decoupled double integrators
// y'' = u, |u_i| <= a_i, from a start state to a target state among non-overlapping circular
// obstacles. Overlapping obstacles are accepted but may make the seeder report failure.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "dcol/seed/circle.hpp"
#include "dcol/seed/state.hpp"

namespace dcol::seed {

struct PlanarProblem {
  State start;
  State target;
  Eigen::Vector2d accel_bound = Eigen::Vector2d::Ones();
  std::vector<Circle> obstacles;
};

// Throws InputError on wrong sizes, non-finite values, bounds or radii that are not positive, or
// a start or target more than `tolerance` inside an obstacle (the message names the obstacle).
void validate(const PlanarProblem& problem, double tolerance);

}  // namespace dcol::seed
