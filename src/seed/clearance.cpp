#include "dcol/seed/clearance.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "dcol/core/error.hpp"

namespace dcol::seed {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Relative position to the centre on one constant-control interval: e(tau) = d + v tau + u tau^2/2.
// g = |e|^2; g1 = g'/2 = e . e'; g2 = g''/2 = |e'|^2 + e . u. Evaluating through e rather than
// expanded polynomial coefficients keeps the values accurate near the roots we look for.
struct Relative {
  Eigen::Vector2d d;
  Eigen::Vector2d v;
  Eigen::Vector2d u;
  Eigen::Vector2d e(double t) const { return d + t * (v + 0.5 * t * u); }
  double g(double t) const { return e(t).squaredNorm(); }
  double g1(double t) const { return e(t).dot(v + t * u); }
};

// Root of f on [a, b] given a sign change (fa, f(b) of opposite signs); f monotone there.
template <class F>
double bisect(const F& f, double a, double b, double fa) {
  for (int it = 0; it < 80 && b - a > 1e-16 * (1.0 + std::abs(b)); ++it) {
    const double m = 0.5 * (a + b);
    const double fm = f(m);
    if (fm == 0.0) return m;
    if ((fm < 0.0) == (fa < 0.0)) {
      a = m;
      fa = fm;
    } else {
      b = m;
    }
  }
  return 0.5 * (a + b);
}

// Real roots of c0 + c1 t + c2 t^2 strictly inside (lo, hi), sorted; returns the count.
int quadratic_roots_inside(double c0, double c1, double c2, double lo, double hi, double* out) {
  double r[2];
  int n = 0;
  if (c2 == 0.0) {
    if (c1 != 0.0) r[n++] = -c0 / c1;
  } else {
    const double disc = c1 * c1 - 4.0 * c2 * c0;
    if (disc >= 0.0) {
      const double q = -0.5 * (c1 + std::copysign(std::sqrt(disc), c1));
      if (q != 0.0) {
        r[n++] = q / c2;
        r[n++] = c0 / q;
      } else {
        r[n++] = 0.0;  // c1 = c0 = 0
      }
    }
  }
  int m = 0;
  for (int i = 0; i < n; ++i) {
    if (r[i] > lo && r[i] < hi) out[m++] = r[i];
  }
  if (m == 2 && out[0] > out[1]) std::swap(out[0], out[1]);
  return m;
}

// Split [0, h] at the points where g' changes sign (the critical points of g); writes the sorted
// partition 0 = x_0 < ... < x_k = h into `grid` (room for 5) and returns k + 1. g is monotone
// between consecutive entries.
int monotone_partition(const Relative& r, double h, double* grid) {
  // g2 = (|v|^2 + d.u) + 3 (v.u) t + 1.5 |u|^2 t^2; g1 is monotone between its roots.
  double split[2];
  const int ns = quadratic_roots_inside(r.v.squaredNorm() + r.d.dot(r.u), 3.0 * r.v.dot(r.u),
                                        1.5 * r.u.squaredNorm(), 0.0, h, split);
  double edges[4] = {0.0, 0.0, 0.0, 0.0};
  int ne = 0;
  edges[ne++] = 0.0;
  for (int i = 0; i < ns; ++i) edges[ne++] = split[i];
  edges[ne++] = h;
  int k = 0;
  grid[k++] = 0.0;
  const auto g1 = [&r](double t) { return r.g1(t); };
  for (int i = 0; i + 1 < ne; ++i) {
    const double a = edges[i];
    const double b = edges[i + 1];
    const double fa = g1(a);
    const double fb = g1(b);
    if ((fa < 0.0 && fb > 0.0) || (fa > 0.0 && fb < 0.0)) {
      const double root = bisect(g1, a, b, fa);
      if (root > grid[k - 1] && root < h) grid[k++] = root;
    }
  }
  grid[k++] = h;
  return k;
}

}  // namespace

ParabolicPath::ParabolicPath(const ControlSegment& segment) : duration_(segment.duration()) {
  if (segment.dimension() != 2) {
    throw InputError("seed: clearance needs a planar segment, got dimension " +
                     std::to_string(segment.dimension()));
  }
  const std::vector<double> t = segment.breakpoints();
  bounds_.setEmpty();
  for (std::size_t j = 0; j + 1 < t.size(); ++j) {
    const double h = t[j + 1] - t[j];
    if (!(h > 0.0)) continue;
    // Controls at the interval's midpoint avoid the convention at the switch instants.
    const Sample mid = segment.sample(t[j] + 0.5 * h);
    const Sample s = segment.sample(t[j]);
    Piece p{t[j], h, s.position, s.velocity, mid.control, Eigen::AlignedBox2d()};
    p.box.setEmpty();
    p.box.extend(p.p);
    p.box.extend(Eigen::Vector2d(p.p + h * (p.v + 0.5 * h * p.u)));
    for (int i = 0; i < 2; ++i) {
      if (p.u[i] != 0.0) {
        const double tv = -p.v[i] / p.u[i];
        if (tv > 0.0 && tv < h) {
          Eigen::Vector2d q = p.p + tv * (p.v + 0.5 * tv * p.u);
          p.box.extend(q);
        }
      }
    }
    bounds_.extend(p.box);
    pieces_.push_back(p);
  }
  if (pieces_.empty()) {
    const Eigen::Vector2d q = segment.start_state().position;
    bounds_.extend(q);
  }
}

Clearance ParabolicPath::clearance(const Circle& circle) const {
  if (pieces_.empty()) return {(bounds_.min() - circle.centre).norm() - circle.radius, 0.0};
  Clearance best{kInf, 0.0};
  double grid[6];
  for (const Piece& p : pieces_) {
    if (p.box.exteriorDistance(circle.centre) - circle.radius >= best.distance) continue;
    const Relative r{p.p - circle.centre, p.v, p.u};
    const int k = monotone_partition(r, p.h, grid);
    for (int i = 0; i < k; ++i) {
      const double dist = std::sqrt(r.g(grid[i])) - circle.radius;
      if (dist < best.distance) best = {dist, p.t0 + grid[i]};
    }
  }
  return best;
}

Clearance ParabolicPath::clearance_after_start(const Circle& circle, double tolerance) const {
  if (pieces_.empty()) return clearance(circle);
  const Piece& first = pieces_.front();
  const bool touching = circle.distance(first.p) <= tolerance;
  // Critical points this close to t = 0 belong to the starting contact.
  const double skip = 1e-9 * (1.0 + duration_);
  Clearance best{kInf, 0.0};
  double grid[6];
  for (const Piece& p : pieces_) {
    if (p.box.exteriorDistance(circle.centre) - circle.radius >= best.distance) continue;
    const Relative r{p.p - circle.centre, p.v, p.u};
    const int k = monotone_partition(r, p.h, grid);
    for (int i = 0; i < k; ++i) {
      const double t = p.t0 + grid[i];
      if (touching && t < skip) continue;
      // Interval end points that are not critical points are not local minima, except the path's
      // start and end, which always count.
      const bool boundary = (i == 0 || i == k - 1);
      const bool path_end = (i == k - 1 && &p == &pieces_.back()) || (i == 0 && &p == &first);
      if (boundary && !path_end) {
        // g' is continuous across junctions, so a junction is a local minimum only where it
        // vanishes there (up to rounding).
        const double slope = r.g1(grid[i]);
        const double scale = r.e(grid[i]).norm() * (r.v + grid[i] * r.u).norm();
        if (std::abs(slope) > 1e-10 * (1.0 + scale)) continue;
      }
      const double dist = std::sqrt(r.g(grid[i])) - circle.radius;
      if (dist < best.distance) best = {dist, t};
    }
  }
  return best;
}

std::optional<double> ParabolicPath::first_entry(const Circle& circle, double tolerance) const {
  const double radius = circle.radius - tolerance;
  if (!(radius > 0.0)) return std::nullopt;
  const double r2 = radius * radius;
  if (bounds_.exteriorDistance(circle.centre) >= radius) return std::nullopt;
  if (pieces_.empty()) {
    if ((bounds_.min() - circle.centre).squaredNorm() < r2) return 0.0;
    return std::nullopt;
  }
  double grid[6];
  for (const Piece& p : pieces_) {
    if (p.box.exteriorDistance(circle.centre) >= radius) continue;
    const Relative r{p.p - circle.centre, p.v, p.u};
    const auto f = [&r, r2](double t) { return r.g(t) - r2; };
    const int k = monotone_partition(r, p.h, grid);
    for (int i = 0; i + 1 < k; ++i) {
      const double fa = f(grid[i]);
      if (fa < 0.0) return p.t0 + grid[i];
      if (f(grid[i + 1]) < 0.0) return p.t0 + bisect(f, grid[i], grid[i + 1], fa);
    }
  }
  return std::nullopt;
}

Clearance clearance(const ArcSegment& arc, const Circle& circle) {
  const double big_r = arc.radius();
  const Eigen::Vector2d rel = circle.centre - arc.centre();
  const double d = rel.norm();
  const double sweep = arc.length() / big_r;
  const double phi0 = arc.s_start() / big_r;
  if (d == 0.0) return {big_r - circle.radius, 0.0};
  const double phi_star = std::atan2(rel.x(), rel.y());
  const auto dist_at = [&](double offset) {
    const double phi = phi0 + arc.direction() * offset;
    const double c = std::cos(phi - phi_star);
    return std::sqrt(std::max(0.0, d * d + big_r * big_r - 2.0 * d * big_r * c)) - circle.radius;
  };
  Clearance best{dist_at(0.0), 0.0};
  const double end = dist_at(sweep);
  if (end < best.distance) best = {end, arc.duration()};
  // Offset of the nearest point along the direction of travel, in [0, 2 pi).
  double offset = std::fmod(arc.direction() * (phi_star - phi0), 2.0 * kPi);
  if (offset < 0.0) offset += 2.0 * kPi;
  if (offset <= sweep) {
    const double mid = std::abs(d - big_r) - circle.radius;
    if (mid < best.distance) best = {mid, arc.time_at_length(offset * big_r)};
  }
  return best;
}

}  // namespace dcol::seed
