// A small Nelder-Mead simplex minimiser (Lagarias et al. coefficients: reflection 1, expansion 2,
// contraction 1/2, shrink 1/2) for the seeder's four-parameter searches. Private to src/seed.
//
// Non-finite values are treated as +infinity, so an extreme barrier works as long as the start is
// finite. Convergence: the spread of the simplex's values is below f_tolerance (relative to 1 +
// |f_best|) and its extent below x_tolerance, or the evaluation budget is spent.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <Eigen/Core>

namespace dcol::seed::detail {

template <int N>
struct NelderMeadResult {
  Eigen::Matrix<double, N, 1> x;
  double value;
  int evaluations;
  bool converged;
};

template <int N, class F>
NelderMeadResult<N> nelder_mead(const F& f, const Eigen::Matrix<double, N, 1>& start,
                                const Eigen::Matrix<double, N, 1>& step, int max_evaluations,
                                double f_tolerance, double x_tolerance) {
  using Vec = Eigen::Matrix<double, N, 1>;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  int evaluations = 0;
  const auto eval = [&](const Vec& x) {
    ++evaluations;
    const double v = f(x);
    return std::isfinite(v) ? v : kInf;
  };
  std::array<Vec, N + 1> x;
  std::array<double, N + 1> fx;
  x[0] = start;
  fx[0] = eval(start);
  for (int i = 0; i < N; ++i) {
    x[i + 1] = start;
    x[i + 1][i] += step[i];
    fx[i + 1] = eval(x[i + 1]);
    // A vertex outside the feasible set is mirrored, then pulled in, so the simplex starts with
    // finite values wherever possible.
    constexpr double kRetry[] = {-1.0, 0.5, -0.5, 0.25, -0.25};
    for (double factor : kRetry) {
      if (std::isfinite(fx[i + 1])) break;
      x[i + 1][i] = start[i] + factor * step[i];
      fx[i + 1] = eval(x[i + 1]);
    }
  }
  std::array<int, N + 1> order;
  bool converged = false;
  while (evaluations < max_evaluations) {
    for (int i = 0; i <= N; ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](int a, int b) { return fx[a] < fx[b]; });
    const int best = order[0];
    const int worst = order[N];
    const int second = order[N - 1];
    double extent = 0.0;
    for (int i = 0; i <= N; ++i) {
      extent = std::max(extent, (x[i] - x[best]).template lpNorm<Eigen::Infinity>());
    }
    if (std::isfinite(fx[worst]) &&
        fx[worst] - fx[best] <= f_tolerance * (1.0 + std::abs(fx[best])) && extent <= x_tolerance) {
      converged = true;
      break;
    }
    Vec centroid = Vec::Zero();
    for (int i = 0; i <= N; ++i) {
      if (i != worst) centroid += x[i];
    }
    centroid /= N;
    const Vec xr = centroid + (centroid - x[worst]);
    const double fr = eval(xr);
    if (fr < fx[best]) {
      const Vec xe = centroid + 2.0 * (centroid - x[worst]);
      const double fe = eval(xe);
      if (fe < fr) {
        x[worst] = xe;
        fx[worst] = fe;
      } else {
        x[worst] = xr;
        fx[worst] = fr;
      }
      continue;
    }
    if (fr < fx[second]) {
      x[worst] = xr;
      fx[worst] = fr;
      continue;
    }
    // Contraction: outside if the reflection improved on the worst point, inside otherwise.
    const bool outside = fr < fx[worst];
    const Vec xc = outside ? Vec(centroid + 0.5 * (xr - centroid))
                           : Vec(centroid + 0.5 * (x[worst] - centroid));
    const double fc = eval(xc);
    if (fc < (outside ? fr : fx[worst])) {
      x[worst] = xc;
      fx[worst] = fc;
      continue;
    }
    for (int i = 0; i <= N; ++i) {
      if (i == best) continue;
      x[i] = x[best] + 0.5 * (x[i] - x[best]);
      fx[i] = eval(x[i]);
    }
  }
  int best = 0;
  for (int i = 1; i <= N; ++i) {
    if (fx[i] < fx[best]) best = i;
  }
  return {x[best], fx[best], evaluations, converged};
}

}  // namespace dcol::seed::detail
