#include "dcol/seed/obstacle_shadow.hpp"

#include <algorithm>
#include <utility>

#include "dcol/core/error.hpp"
#include "dcol/seed/clearance.hpp"

namespace dcol::seed {

namespace {

bool path_intersects_any(const ControlSegment& path, const std::vector<Circle>& obstacles,
                         double tolerance) {
  const ParabolicPath geometry(path);
  for (const Circle& c : obstacles) {
    if (geometry.intersects(c, tolerance)) return true;
  }
  return false;
}

// The member at the boundary between a free lambda and a blocked one. The free side of the
// bracket is kept and blocked means any penetration at all, so the member returned touches the
// circle without entering it (up to rounding). 60 halvings take lambda to rounding level.
TangentMember touching_member(const ReturnFamily& family, const Circle& circle, double tolerance,
                              double free, double hit) {
  const auto blocked = [&](double lambda) {
    const ParabolicPath p(family.member(lambda));
    return p.clearance_after_start(circle, tolerance).distance < 0.0;
  };
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (free + hit);
    if (mid == free || mid == hit) break;
    if (blocked(mid)) {
      hit = mid;
    } else {
      free = mid;
    }
  }
  ControlSegment path = family.member(free);
  const Clearance c = ParabolicPath(path).clearance_after_start(circle, tolerance);
  return TangentMember{free, c.time, c.distance, std::move(path)};
}

}  // namespace

std::vector<Index> intersected_obstacles(const ControlSegment& path,
                                         const std::vector<Circle>& obstacles, double tolerance) {
  const ParabolicPath geometry(path);
  std::vector<Index> out;
  for (std::size_t j = 0; j < obstacles.size(); ++j) {
    if (geometry.intersects(obstacles[j], tolerance)) out.push_back(static_cast<Index>(j));
  }
  return out;
}

bool in_dynamic_shadow(const ReturnFamily& family, const Circle& circle, double tolerance) {
  return ParabolicPath(family.extremal(Extremal::kPlusMinusPlus)).intersects(circle, tolerance) &&
         ParabolicPath(family.extremal(Extremal::kMinusPlusMinus)).intersects(circle, tolerance);
}

std::optional<TangentMember> tangent_member(const ReturnFamily& family, const Circle& circle,
                                            double tolerance) {
  const bool hit1 =
      ParabolicPath(family.extremal(Extremal::kPlusMinusPlus)).intersects(circle, tolerance);
  const bool hit2 =
      ParabolicPath(family.extremal(Extremal::kMinusPlusMinus)).intersects(circle, tolerance);
  if (hit1 == hit2) return std::nullopt;
  return touching_member(family, circle, tolerance, hit1 ? 0.0 : 1.0, hit1 ? 1.0 : 0.0);
}

std::vector<TangentMember> tangent_members(const ReturnFamily& family, const Circle& circle,
                                           double tolerance, int grid) {
  if (grid < 2) throw InputError("seed: tangent_members needs a grid of at least 2 values");
  std::vector<double> lambda(static_cast<std::size_t>(grid));
  std::vector<bool> free(static_cast<std::size_t>(grid));
  for (int j = 0; j < grid; ++j) {
    lambda[j] = static_cast<double>(j) / (grid - 1);
    const ParabolicPath p(family.member(lambda[j]));
    free[j] = p.clearance_after_start(circle, tolerance).distance >= -tolerance;
  }
  std::vector<TangentMember> out;
  for (int j = 0; j + 1 < grid; ++j) {
    if (free[j] == free[j + 1]) continue;
    out.push_back(free[j] ? touching_member(family, circle, tolerance, lambda[j], lambda[j + 1])
                          : touching_member(family, circle, tolerance, lambda[j + 1], lambda[j]));
  }
  std::sort(out.begin(), out.end(), [](const TangentMember& a, const TangentMember& b) {
    return a.touch_time > b.touch_time;
  });
  return out;
}

std::optional<FreeMember> free_member(const ReturnFamily& family,
                                      const std::vector<Circle>& obstacles, double tolerance,
                                      int grid) {
  if (grid < 2) throw InputError("seed: free_member needs a grid of at least 2 values");
  const auto lambda_at = [grid](int j) { return static_cast<double>(j) / (grid - 1); };
  int best_start = -1;
  int best_length = 0;
  int run_start = -1;
  for (int j = 0; j <= grid; ++j) {
    const bool free =
        j < grid && !path_intersects_any(family.member(lambda_at(j)), obstacles, tolerance);
    if (free && run_start < 0) run_start = j;
    if (!free && run_start >= 0) {
      if (j - run_start > best_length) {
        best_length = j - run_start;
        best_start = run_start;
      }
      run_start = -1;
    }
  }
  if (best_start < 0) return std::nullopt;
  // The middle grid value of the run (for an even run, the lower of the two middle ones) is known
  // to be free; the exact midpoint of an even run is used only if it is free too.
  const int mid = best_start + (best_length - 1) / 2;
  double lambda = lambda_at(mid);
  if (best_length % 2 == 0) {
    const double centre = 0.5 * (lambda_at(mid) + lambda_at(mid + 1));
    if (!path_intersects_any(family.member(centre), obstacles, tolerance)) lambda = centre;
  }
  return FreeMember{lambda, family.member(lambda)};
}

}  // namespace dcol::seed
