// The seeding benchmark: Ipopt on the planar obstacle problem started from a straight line, from
// the pseudo-return seed, and from the seed projected onto the collocation equations, on the
// paper's example and on random fields, with Ipopt's default options and with
// seed::seeded_solver_options(). Prints a markdown table.
//
//   seeding_table [fields=50] [example intervals=80] [field intervals=60]
//
// "best" counts the solves that reach the best objective any of the six runs found for that
// problem (within 1e-4 relative): a start that converges quickly to a worse local optimum shows up
// there, not in the iteration counts. Times are wall-clock means per problem: Ipopt's run, and
// the set-up before it (transcription, plus the projection when used); the seeder's own time is
// listed once. Exit code 0 unless an argument is malformed.
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "dcol/models/planar_obstacles.hpp"
#include "dcol/seed/guess.hpp"
#include "dcol/seed/planar_example.hpp"
#include "dcol/seed/projection.hpp"
#include "dcol/seed/pseudo_return.hpp"
#include "dcol/solve.hpp"

namespace {

enum Start { kStraight, kSeed, kProjected, kStarts };
const char* const kStartNames[] = {"straight line", "seed", "seed + projection"};
enum Options { kDefault, kSeeded, kOptionSets };
const char* const kOptionNames[] = {"Ipopt defaults", "seeded_solver_options()"};

struct Run {
  bool solved = false;
  double objective = 0.0;
  int iterations = 0;
  double solve_seconds = 0.0;
  double setup_seconds = 0.0;
};

struct Cell {
  int runs = 0;
  int solved = 0;
  int best = 0;
  double iterations = 0.0;
  double solve_seconds = 0.0;
  double setup_seconds = 0.0;
};

int parse(const char* arg, const char* what) {
  char* end = nullptr;
  const long v = std::strtol(arg, &end, 10);
  if (end == arg || *end != '\0' || v < 0 || v > 100000) {
    std::fprintf(stderr, "seeding_table: bad %s '%s'\n", what, arg);
    std::exit(2);
  }
  return static_cast<int>(v);
}

Run run(const dcol::seed::PlanarProblem& p, const dcol::seed::SeedResult& seed, Start start,
        Options options, int intervals) {
  dcol::SolveOptions o;
  o.grid = {dcol::transcription::Scheme::kHermiteSimpsonSeparated,
            dcol::transcription::Mesh::uniform(intervals)};
  o.solver.max_iterations = 1000;
  if (options == kSeeded) o.solver = dcol::seed::seeded_solver_options(o.solver);
  o.verify_by_simulation = false;
  o.check_between_nodes = false;
  dcol::ocp::Problem problem = dcol::models::planar_obstacles(p);
  Run r;
  if (start != kStraight) {
    if (!seed.ok()) return r;
    dcol::seed::GuessSampling sampling;
    sampling.mesh = o.grid.mesh;
    dcol::seed::apply_seed(problem.phase(0), seed, dcol::models::planar_obstacles_guess_map(),
                           sampling);
  }
  const dcol::solution::Solution s = start == kProjected
                                         ? dcol::seed::solve_projected(problem, o).solution
                                         : dcol::solve(problem, o);
  r.solved = s.succeeded();
  r.objective = s.objective;
  r.iterations = s.iterations;
  r.solve_seconds = s.wall_seconds;
  r.setup_seconds = s.setup_seconds;
  return r;
}

void print_rows(const char* label, const std::array<std::array<Cell, kStarts>, kOptionSets>& c) {
  for (int op = 0; op < kOptionSets; ++op) {
    for (int st = 0; st < kStarts; ++st) {
      const Cell& cell = c[op][st];
      const double n = std::max(1, cell.runs);
      std::printf("| %s | %s | %s | %d / %d | %d | %.1f | %.1f | %.1f |\n", label, kOptionNames[op],
                  kStartNames[st], cell.solved, cell.runs, cell.best, cell.iterations / n,
                  1e3 * cell.solve_seconds / n, 1e3 * cell.setup_seconds / n);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  const int fields = argc > 1 ? parse(argv[1], "field count") : 50;
  const int example_intervals = argc > 2 ? parse(argv[2], "interval count") : 80;
  const int field_intervals = argc > 3 ? parse(argv[3], "interval count") : 60;

  std::vector<dcol::seed::PlanarProblem> problems = {dcol::seed::planar_example()};
  for (int f = 0; f < fields; ++f) {
    problems.push_back(
        dcol::models::planar_obstacles_field(1000 + static_cast<std::uint32_t>(f), 4 + f % 4));
  }
  std::array<std::array<Cell, kStarts>, kOptionSets> example{}, random{};
  int seeds = 0;
  double seed_seconds = 0.0;
  for (std::size_t i = 0; i < problems.size(); ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    const dcol::seed::SeedResult seed = dcol::seed::pseudo_return_seed(problems[i]);
    seed_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    seeds += seed.ok();
    const int intervals = i == 0 ? example_intervals : field_intervals;
    Run runs[kOptionSets][kStarts];
    double best = 1e300;
    for (int op = 0; op < kOptionSets; ++op) {
      for (int st = 0; st < kStarts; ++st) {
        runs[op][st] =
            run(problems[i], seed, static_cast<Start>(st), static_cast<Options>(op), intervals);
        if (runs[op][st].solved) best = std::min(best, runs[op][st].objective);
      }
    }
    auto& table = i == 0 ? example : random;
    for (int op = 0; op < kOptionSets; ++op) {
      for (int st = 0; st < kStarts; ++st) {
        const Run& r = runs[op][st];
        Cell& c = table[op][st];
        ++c.runs;
        c.solved += r.solved;
        c.best += r.solved && r.objective <= best * (1.0 + 1e-4);
        c.iterations += r.iterations;
        c.solve_seconds += r.solve_seconds;
        c.setup_seconds += r.setup_seconds;
      }
    }
  }
  std::printf(
      "Planar obstacle problem, separated Hermite-Simpson, %d intervals (example) and %d "
      "(fields); seeder: %d of %zu reached the target, %.2f ms on average.\n\n",
      example_intervals, field_intervals, seeds, problems.size(),
      1e3 * seed_seconds / static_cast<double>(problems.size()));
  std::printf(
      "| problems | Ipopt options | start | solved | best | mean iterations | mean solve "
      "time (ms) | mean set-up time (ms) |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  print_rows("example", example);
  const std::string label = std::to_string(fields) + " random fields";
  print_rows(label.c_str(), random);
  return 0;
}
