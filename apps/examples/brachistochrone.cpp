// The brachistochrone, stated and solved in a few lines: a bead slides without friction from
// rest at the origin to x = 1 in least time (y points down, g = 1). Prints the final time and
// compares it with the cycloid's pi sqrt(r / g), r = 1 / pi.
#include <cmath>
#include <cstdio>

#include "dcol/solve.hpp"

struct Slide {
  template <class T>
  void operator()(const dcol::VecIn<T>& x, const dcol::VecIn<T>& u, const dcol::VecIn<T>&, const T&,
                  dcol::VecOut<T>& dx) const {
    using std::cos;
    using std::sin;
    dx[0] = x[2] * cos(u[0]);  // x' = v cos(theta)
    dx[1] = x[2] * sin(u[0]);  // y' = v sin(theta)
    dx[2] = sin(u[0]);         // v' = g sin(theta)
  }
};

int main() {
  const double inf = dcol::ocp::kInf;
  dcol::ocp::Problem problem;
  problem.add_phase("slide", {"x", "y", "v"}, {"theta"})
      .set_dynamics(Slide{})
      .set_mayer([](const auto&, const auto&, const auto& tf, const auto&, const auto&) {
        return tf;  // minimise the final time
      })
      .fix_initial_state(Eigen::Vector3d(0, 0, 0))
      .set_final_state_bounds(Eigen::Vector3d(1, -inf, -inf), Eigen::Vector3d(1, inf, inf))
      .set_control_bounds(Eigen::VectorXd::Constant(1, -1.6), Eigen::VectorXd::Constant(1, 3.2))
      .set_initial_time(0.0)
      .set_final_time_bounds(0.1, 10.0, 2.0);

  dcol::SolveOptions options;
  options.grid = {dcol::transcription::Scheme::kHermiteSimpsonSeparated,
                  dcol::transcription::Mesh::uniform(40)};
  const dcol::solution::Solution s = dcol::solve(problem, options);

  const double exact = std::sqrt(M_PI * 1.0);
  std::printf("status %s, tf = %.9f (cycloid %.9f), %d iterations, %.1f ms\n", s.message.c_str(),
              s.objective, exact, s.iterations, 1e3 * (s.setup_seconds + s.wall_seconds));
  return s.succeeded() ? 0 : 1;
}
