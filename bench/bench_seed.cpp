// The pseudo-return-function seeder's time per trajectory against the number of obstacles.
//
// BM_SeedRandomField/m: random non-overlapping fields of m circles between the start (0, 8) and
// the target (0, 0), both at rest, |u_i| <= 1. Obstacle 0 is centred on the straight path, so
// every field must be crossed; the radii shrink as 1/sqrt(m) so the covered fraction (about a
// quarter of the box) stays the same, and the path meets more, smaller obstacles as m grows.
// 16 fields per m are cycled. Counters: switching points of the result, pieces tried over all
// branches (look-ahead at mirror ties and backtracking included), backtracks, success rate, and
// the time per piece tried.
//
// BM_SeedDistractors/m: the paper example's three obstacles plus m - 3 circles far off the path.
// The switching points are the same for every m, so any growth is the O(m) work at switching
// points (the free-member and verification checks); the constrained searches do not depend on m.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "dcol/seed/planar_example.hpp"
#include "dcol/seed/pseudo_return.hpp"

namespace {

using dcol::seed::Circle;
using dcol::seed::PlanarProblem;
using Eigen::Vector2d;

constexpr double kPi = 3.14159265358979323846;
constexpr int kFields = 16;

bool fits(const std::vector<Circle>& placed, const Circle& c, double gap) {
  for (const Circle& o : placed) {
    if ((o.centre - c.centre).norm() < o.radius + c.radius + gap) return false;
  }
  return true;
}

PlanarProblem random_field(int m, unsigned seed) {
  std::mt19937 rng(seed);
  const double x_lo = -3.0, x_hi = 3.0, y_lo = 0.6, y_hi = 7.4;
  const double area = (x_hi - x_lo) * (y_hi - y_lo);
  const double mean_r = std::sqrt(0.25 * area / (kPi * m));
  std::uniform_real_distribution<double> ux(x_lo, x_hi);
  std::uniform_real_distribution<double> uy(y_lo, y_hi);
  std::uniform_real_distribution<double> ur(0.6 * mean_r, 1.4 * mean_r);
  PlanarProblem p;
  p.start = {Vector2d(0.0, 8.0), Vector2d::Zero()};
  p.target = {Vector2d::Zero(), Vector2d::Zero()};
  p.obstacles.push_back({Vector2d(0.0, 4.0), std::min(1.4 * mean_r, 1.5)});
  for (int tries = 0; static_cast<int>(p.obstacles.size()) < m && tries < 200000; ++tries) {
    const Circle c{Vector2d(ux(rng), uy(rng)), ur(rng)};
    if (c.distance(p.start.position) < 0.1 || c.distance(p.target.position) < 0.1) continue;
    if (fits(p.obstacles, c, 0.02 * mean_r)) p.obstacles.push_back(c);
  }
  return p;
}

void BM_SeedRandomField(benchmark::State& state) {
  const int m = static_cast<int>(state.range(0));
  std::vector<PlanarProblem> fields;
  for (int f = 0; f < kFields; ++f) fields.push_back(random_field(m, 1000u * m + f));
  double steps = 0.0;
  double pieces = 0.0;
  double backtracks = 0.0;
  double successes = 0.0;
  double runs = 0.0;
  std::size_t next = 0;
  for (auto _ : state) {
    const auto r = dcol::seed::pseudo_return_seed(fields[next]);
    benchmark::DoNotOptimize(r.trajectory.duration());
    next = (next + 1) % fields.size();
    steps += static_cast<double>(r.steps.size());
    pieces += static_cast<double>(r.steps_used);
    backtracks += static_cast<double>(r.backtracks);
    successes += r.ok() ? 1.0 : 0.0;
    runs += 1.0;
  }
  state.counters["obstacles"] = static_cast<double>(fields[0].obstacles.size());
  state.counters["switch_points"] = steps / runs;
  // Pieces committed over all branches (look-ahead and backtracking included).
  state.counters["pieces_tried"] = pieces / runs;
  state.counters["backtracks"] = backtracks / runs;
  state.counters["success"] = successes / runs;
  state.counters["per_piece"] =
      benchmark::Counter(pieces, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_SeedRandomField)
    ->Arg(1)
    ->Arg(2)
    ->Arg(5)
    ->Arg(10)
    ->Arg(20)
    ->Arg(50)
    ->Arg(100)
    ->Unit(benchmark::kMicrosecond);

void BM_SeedDistractors(benchmark::State& state) {
  const int m = static_cast<int>(state.range(0));
  PlanarProblem p = dcol::seed::planar_example();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(6.0, 16.0);
  std::uniform_real_distribution<double> uy(-6.0, 10.0);
  std::uniform_real_distribution<double> ur(0.2, 0.5);
  for (int tries = 0; static_cast<int>(p.obstacles.size()) < m && tries < 200000; ++tries) {
    const Circle c{Vector2d(ux(rng), uy(rng)), ur(rng)};
    if (fits(p.obstacles, c, 0.05)) p.obstacles.push_back(c);
  }
  double steps = 0.0;
  double runs = 0.0;
  for (auto _ : state) {
    const auto r = dcol::seed::pseudo_return_seed(p);
    benchmark::DoNotOptimize(r.trajectory.duration());
    steps += static_cast<double>(r.steps.size());
    runs += 1.0;
  }
  state.counters["obstacles"] = static_cast<double>(p.obstacles.size());
  state.counters["switch_points"] = steps / runs;
}
BENCHMARK(BM_SeedDistractors)
    ->Arg(3)
    ->Arg(5)
    ->Arg(10)
    ->Arg(20)
    ->Arg(50)
    ->Arg(100)
    ->Unit(benchmark::kMicrosecond);

void BM_SeedPaperExample(benchmark::State& state) {
  const PlanarProblem p = dcol::seed::planar_example();
  double motion_time = 0.0;
  for (auto _ : state) {
    const auto r = dcol::seed::pseudo_return_seed(p);
    motion_time = r.motion_time();
    benchmark::DoNotOptimize(motion_time);
  }
  state.counters["motion_time_s"] = motion_time;
}
BENCHMARK(BM_SeedPaperExample)->Unit(benchmark::kMicrosecond);

}  // namespace
