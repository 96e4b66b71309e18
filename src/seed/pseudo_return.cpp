#include "dcol/seed/pseudo_return.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <utility>

#include "dcol/core/error.hpp"
#include "dcol/seed/clearance.hpp"
#include "dcol/seed/return_family.hpp"

namespace dcol::seed {

void validate(const PlanarProblem& problem, double tolerance) {
  const auto planar = [](const State& s) {
    return s.position.size() == 2 && s.velocity.size() == 2 && s.position.allFinite() &&
           s.velocity.allFinite();
  };
  if (!planar(problem.start)) throw InputError("seed: start state must be planar and finite");
  if (!planar(problem.target)) throw InputError("seed: target state must be planar and finite");
  if (!(problem.accel_bound.minCoeff() > 0.0) || !problem.accel_bound.allFinite()) {
    throw InputError("seed: acceleration bounds must be positive and finite");
  }
  for (std::size_t j = 0; j < problem.obstacles.size(); ++j) {
    const Circle& c = problem.obstacles[j];
    if (!(c.radius > 0.0) || !std::isfinite(c.radius) || !c.centre.allFinite()) {
      throw InputError("seed: obstacle " + std::to_string(j) +
                       " needs a finite centre and radius > 0");
    }
    if (c.distance(problem.start.position) < -tolerance) {
      throw InputError("seed: the start lies inside obstacle " + std::to_string(j));
    }
    if (c.distance(problem.target.position) < -tolerance) {
      throw InputError("seed: the target lies inside obstacle " + std::to_string(j));
    }
  }
}

const char* to_string(SeedStatus status) {
  switch (status) {
    case SeedStatus::kSuccess:
      return "success";
    case SeedStatus::kBlocked:
      return "blocked";
    case SeedStatus::kStepLimit:
      return "step limit";
  }
  return "unknown";
}

namespace {

constexpr Index kNone = -1;

// A verified piece ready to be appended, with its step record (start time filled in on commit).
struct Piece {
  std::vector<Segment> segments;
  SeedStep step;
};

SeedStep make_step(SeedStepKind kind, Index obstacle, double duration, double lambda, int direction,
                   double estimate) {
  SeedStep step;
  step.kind = kind;
  step.obstacle = obstacle;
  step.start = 0.0;  // set on commit
  step.duration = duration;
  step.lambda = lambda;
  step.direction = direction;
  step.estimate = estimate;
  return step;
}

struct Branch {
  Trajectory trajectory;
  std::vector<SeedStep> steps;
};

class Planner {
 public:
  Planner(const PlanarProblem& problem, const SeedOptions& options)
      : problem_(problem),
        options_(options),
        steps_left_(options.max_steps),
        backtracks_left_(options.max_backtracks) {
    constrained_ = options.constrained;
    constrained_.contact_tolerance = options.contact_tolerance;
    constrained_.member_grid = options.member_grid;
  }

  SeedResult run() {
    SeedResult result = plan(Branch{Trajectory(problem_.start), {}}, options_.max_lookahead);
    result.steps_used = options_.max_steps - steps_left_;
    result.backtracks = options_.max_backtracks - backtracks_left_;
    return result;
  }

 private:
  double tol() const { return options_.contact_tolerance; }
  const std::vector<Circle>& obstacles() const { return problem_.obstacles; }
  const Circle& obstacle(Index k) const { return problem_.obstacles[static_cast<std::size_t>(k)]; }
  // A piece shorter than this makes no real progress; taking it invites a Zeno sequence of ever
  // shorter tangent and arc pieces along the same obstacle.
  double min_progress(double scale) const {
    return std::max(1e-9, options_.min_step_fraction * scale);
  }

  // The obstacle a segment enters first, or kNone.
  Index first_blocker(const ControlSegment& segment) const {
    const ParabolicPath path(segment);
    Index best = kNone;
    double first = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < obstacles().size(); ++j) {
      const auto t = path.first_entry(obstacles()[j], tol());
      if (t && *t < first) {
        first = *t;
        best = static_cast<Index>(j);
      }
    }
    return best;
  }

  Index nearest(const std::vector<Index>& hits, const Eigen::Vector2d& p) const {
    Index best = kNone;
    for (Index j : hits) {
      if (best == kNone || obstacle(j).distance(p) < obstacle(best).distance(p)) best = j;
    }
    return best;
  }

  // Step 2: the members tangent to k, each up to its tangency point, verified against every
  // obstacle; from the ends of every free range of lambda, latest touch first.
  std::vector<Piece> tangent_steps(const ReturnFamily& family, Index k, Index& blocker) const {
    std::vector<Piece> out;
    for (const TangentMember& tangent :
         tangent_members(family, obstacle(k), tol(), options_.member_grid)) {
      if (tangent.touch_time < min_progress(family.time())) continue;
      ControlSegment part = tangent.path.truncated(tangent.touch_time);
      const Index b = first_blocker(part);
      if (b != kNone) {
        if (blocker == kNone) blocker = b;
        continue;
      }
      const SeedStep step =
          make_step(SeedStepKind::kTangent, k, part.duration(), tangent.lambda, 0, family.time());
      out.push_back(Piece{{Segment(std::move(part))}, step});
    }
    return out;
  }

  // Step 3: the verified constrained paths around k, at most one per side, best first.
  std::vector<Piece> constrained_step(const State& x, Index k, Index& blocker) const {
    const Circle& ob = obstacle(k);
    std::vector<Piece> out;
    for (int direction : {1, -1}) {
      bool found = false;
      for (double inflation : options_.arc_inflations) {
        const auto candidates =
            constrained_return_candidates(x, problem_.target, problem_.accel_bound, ob, direction,
                                          constrained_, ob.radius * (1.0 + inflation));
        for (const ConstrainedReturn& c : candidates) {
          if (!c.departure_clear) continue;
          // Re-choose the approach member against every obstacle, not only k.
          const ReturnFamily approach_family(x, c.entry, problem_.accel_bound);
          const auto approach =
              free_member(approach_family, obstacles(), tol(), options_.member_grid);
          if (!approach) {
            if (blocker == kNone) {
              const Index b = first_blocker(c.approach);
              blocker = b == kNone ? k : b;
            }
            continue;
          }
          bool arc_free = true;
          for (std::size_t j = 0; j < obstacles().size() && arc_free; ++j) {
            if (clearance(c.arc, obstacles()[j]).distance < -tol()) {
              arc_free = false;
              if (blocker == kNone) blocker = static_cast<Index>(j);
            }
          }
          if (!arc_free) continue;
          const double progress = approach->path.duration() + c.arc.duration();
          if (progress < min_progress(c.time)) continue;
          const SeedStep step = make_step(SeedStepKind::kConstrained, k, progress, approach->lambda,
                                          direction, c.time);
          out.push_back(Piece{{Segment(approach->path), Segment(c.arc)}, step});
          found = true;
          break;
        }
        if (found) break;
      }
    }
    std::sort(out.begin(), out.end(),
              [](const Piece& a, const Piece& b) { return a.step.estimate < b.step.estimate; });
    return out;
  }

  static void commit(Branch& branch, const Piece& piece) {
    for (const Segment& s : piece.segments) branch.trajectory.append(s);
    branch.steps.push_back(piece.step);
    branch.steps.back().start = branch.trajectory.duration() - piece.step.duration;
  }

  SeedResult finish(Branch branch, SeedStatus status, std::string message) const {
    SeedResult r;
    r.status = status;
    r.trajectory = std::move(branch.trajectory);
    r.steps = std::move(branch.steps);
    r.message = std::move(message);
    return r;
  }

  SeedResult step_limit(const Branch& branch) const {
    return finish(branch, SeedStatus::kStepLimit,
                  "step limit of " + std::to_string(options_.max_steps) + " pieces reached");
  }

  // Commits one piece on a copy of the branch and plans on from there.
  SeedResult follow(const Branch& branch, const Piece& piece, int lookahead) {
    if (steps_left_ <= 0) return step_limit(branch);
    --steps_left_;
    Branch next = branch;
    commit(next, piece);
    return plan(next, lookahead);
  }

  // Tries the options in order, depth first. Trying a second option at the same state is a
  // backtrack and spends the backtrack budget. A tie between the two sides of an obstacle is
  // resolved by planning both to the end. Returns a success, or nullopt with the first failure
  // kept in `failure`.
  std::optional<SeedResult> explore(const Branch& branch, const std::vector<Piece>& options,
                                    bool sides, int lookahead, int& attempts,
                                    std::optional<SeedResult>& failure) {
    const auto keep = [&failure](SeedResult r) {
      if (!failure) failure = std::move(r);
    };
    const auto may_try = [&]() {
      if (steps_left_ <= 0) return false;
      if (attempts++ == 0) return true;
      if (backtracks_left_ <= 0) return false;
      --backtracks_left_;
      return true;
    };
    if (sides && options.size() == 2 && lookahead > 0 &&
        options[1].step.estimate - options[0].step.estimate <=
            options_.tie_tolerance * options[0].step.estimate) {
      if (!may_try()) return std::nullopt;
      SeedResult a = follow(branch, options[0], lookahead - 1);
      SeedResult b = follow(branch, options[1], lookahead - 1);
      if (a.ok() && (!b.ok() || a.motion_time() <= b.motion_time())) return a;
      if (b.ok()) return b;
      keep(std::move(a));
      return std::nullopt;
    }
    for (const Piece& option : options) {
      if (!may_try()) return std::nullopt;
      SeedResult r = follow(branch, option, lookahead);
      if (r.ok()) return r;
      keep(std::move(r));
    }
    return std::nullopt;
  }

  SeedResult plan(const Branch& branch, int lookahead) {
    if (steps_left_ <= 0) return step_limit(branch);
    const State x = branch.trajectory.end_state();
    const ReturnFamily family(x, problem_.target, problem_.accel_bound);
    if (const auto free = free_member(family, obstacles(), tol(), options_.member_grid)) {
      --steps_left_;
      const SeedStep step = make_step(SeedStepKind::kFinal, kNone, free->path.duration(),
                                      free->lambda, 0, family.time());
      Branch done = branch;
      commit(done, Piece{{Segment(free->path)}, step});
      return finish(std::move(done), SeedStatus::kSuccess, "");
    }
    const std::vector<Index> hits1 =
        intersected_obstacles(family.extremal(Extremal::kPlusMinusPlus), obstacles(), tol());
    const std::vector<Index> hits2 =
        intersected_obstacles(family.extremal(Extremal::kMinusPlusMinus), obstacles(), tol());
    const Eigen::Vector2d p = x.position;
    const Index k1 = nearest(hits1, p);
    const Index k2 = nearest(hits2, p);
    std::vector<Index> queue;
    if (k1 != kNone && k2 != kNone) {
      const bool first = obstacle(k1).distance(p) <= obstacle(k2).distance(p);
      queue = {first ? k1 : k2, first ? k2 : k1};
    } else {
      queue = {k1 != kNone ? k1 : k2};
    }
    // At a tangency or exit point the obstacle just left is at distance 0 and would always be
    // the nearest; the spec means the next obstacle ahead, so one in contact is tried last.
    const auto in_contact = [&](Index j) { return obstacle(j).distance(p) <= 10.0 * tol(); };
    if (queue.size() == 2 && in_contact(queue[0]) && !in_contact(queue[1])) {
      std::swap(queue[0], queue[1]);
    }
    const auto contains = [](const std::vector<Index>& v, Index j) {
      return std::find(v.begin(), v.end(), j) != v.end();
    };
    std::vector<Index> tried;
    std::optional<SeedResult> failure;
    int attempts = 0;
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const Index k = queue[q];
      if (k == kNone || contains(tried, k)) continue;
      if (static_cast<int>(tried.size()) >= options_.max_candidates) break;
      if (steps_left_ <= 0 || (attempts > 0 && backtracks_left_ <= 0)) break;
      tried.push_back(k);
      Index blocker = kNone;
      // Tangents first (step 2), then the constrained path (step 3); the constrained search is
      // the expensive one, so it runs only when no tangent leads to the target.
      const std::vector<Piece> tangents = tangent_steps(family, k, blocker);
      if (auto r = explore(branch, tangents, false, lookahead, attempts, failure)) return *r;
      if (steps_left_ <= 0 || (attempts > 0 && backtracks_left_ <= 0)) break;
      const std::vector<Piece> sides = constrained_step(x, k, blocker);
      if (auto r = explore(branch, sides, true, lookahead, attempts, failure)) return *r;
      if (blocker != kNone && !contains(queue, blocker)) {
        // A blocker in contact goes last, for the same reason.
        const auto at = std::find_if(queue.begin() + static_cast<std::ptrdiff_t>(q) + 1,
                                     queue.end(), in_contact);
        if (!in_contact(blocker) && at != queue.end()) {
          queue.insert(at, blocker);
        } else {
          queue.push_back(blocker);
        }
      }
    }
    if (failure) return std::move(*failure);
    std::string list;
    for (Index j : tried) list += (list.empty() ? "" : ", ") + std::to_string(j);
    return finish(branch, SeedStatus::kBlocked,
                  "no verified avoidance at t = " + std::to_string(branch.trajectory.duration()) +
                      " (obstacles tried: " + list + "); this state needs an intermediate goal");
  }

  const PlanarProblem& problem_;
  const SeedOptions& options_;
  ConstrainedReturnOptions constrained_;
  int steps_left_;
  int backtracks_left_;
};

}  // namespace

SeedResult pseudo_return_seed(const PlanarProblem& problem, const SeedOptions& options) {
  validate(problem, options.contact_tolerance);
  if (options.max_steps < 1 || options.member_grid < 2 || options.max_candidates < 1) {
    throw InputError("seed: max_steps and max_candidates must be >= 1 and member_grid >= 2");
  }
  for (double inflation : options.arc_inflations) {
    if (!(inflation >= 0.0) || !std::isfinite(inflation)) {
      throw InputError("seed: arc inflations must be finite and >= 0");
    }
  }
  return Planner(problem, options).run();
}

}  // namespace dcol::seed
