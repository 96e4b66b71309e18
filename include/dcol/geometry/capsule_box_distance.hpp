// Signed distance from a segment [a, b], or a capsule (the segment swept by a sphere of radius r),
// to a Box (box.hpp), templated on the scalar type so that automatic differentiation goes through
// it. Exact on both sides of contact.
//
// Sign: positive when separated (the Euclidean distance between the sets), negative when they
// overlap (minus the penetration depth: the shortest translation that separates them). The
// capsule's value is the segment's minus r. Segment ends and the result are in the box's parent
// frame; the box and the radius are constants (double). A degenerate segment (a = b) is a point.
//
// Method, in the box frame. Separated: the squared distance from a + t (b - a) to the box is a
// convex, piecewise quadratic function of t in [0, 1], with breaks where a coordinate crosses a
// finite bound; the minimum is found on each piece. The minimiser t* is re-expressed in the
// scalar type when it is a stationary point inside a piece, so first and second derivatives are
// exact (not only the envelope-theorem first derivative). Overlapping: the Minkowski difference
// of box and segment is a polyhedron whose facet normals are the box axes and the cross products
// of the box axes with the segment's direction, so the separating-axis overlap minimised over
// those directions is the exact penetration depth.
//
// Kinks and the generalized gradient. The function is continuous (the two methods meet at zero)
// and 1-Lipschitz in each end. It has kinks where the minimising piece or axis changes, on the
// box's edges and corners, and where the nearest point of the segment is not unique (a segment
// parallel to a face). There the gradient returned is one-sided, by fixed tie-breaks: the smallest
// t among equal minima; among equal overlaps the first of the box axes 0, 1, 2 (upper side, then
// lower side), then the cross axes with box axes 0, 1, 2. The point-box tie-breaks
// (point_box_distance.hpp) apply at the nearest segment point.
#pragma once

#include <cmath>
#include <utility>

#include <Eigen/Core>

#include "dcol/ad/dual.hpp"
#include "dcol/geometry/box.hpp"
#include "dcol/geometry/point_box_distance.hpp"
#include "dcol/geometry/scalar.hpp"

namespace dcol::geometry {

namespace detail {

// Segment q(t) = qa + t d, t in [0, 1], against [lower, upper], all in the box frame; requires
// that the segment does not meet the box's interior or boundary for the result to be a distance
// (it returns 0 otherwise, and touching is reported through `touches`).
template <class T>
inline T aligned_segment_box_distance(const Eigen::Vector3d& lower, const Eigen::Vector3d& upper,
                                      const Vector3<T>& qa, const Vector3<T>& d, bool* touches) {
  using ad::value;
  const double a[3] = {value(qa[0]), value(qa[1]), value(qa[2])};
  const double dv[3] = {value(d[0]), value(d[1]), value(d[2])};

  // Breakpoints: at most one crossing per finite bound.
  double breaks[8];
  int count = 0;
  breaks[count++] = 0.0;
  for (int i = 0; i < 3; ++i) {
    if (dv[i] == 0.0) continue;
    for (const double bound : {lower[i], upper[i]}) {
      if (!std::isfinite(bound)) continue;
      const double t = (bound - a[i]) / dv[i];
      if (t > 0.0 && t < 1.0) breaks[count++] = t;
    }
  }
  breaks[count++] = 1.0;
  for (int i = 1; i < count; ++i) {
    for (int j = i; j > 0 && breaks[j] < breaks[j - 1]; --j) std::swap(breaks[j], breaks[j - 1]);
  }

  double best_f2 = kInfinity, best_t = 0.0;
  bool best_stationary = false;
  double best_bound[3] = {0.0, 0.0, 0.0};
  bool best_active[3] = {false, false, false};
  for (int k = 0; k + 1 < count; ++k) {
    const double t0 = breaks[k], t1 = breaks[k + 1];
    const double mid = 0.5 * (t0 + t1);
    double bound[3] = {0.0, 0.0, 0.0};
    bool active[3] = {false, false, false};
    double quad = 0.0, lin = 0.0;  // f2(t) = quad t^2 + 2 lin t + const on this piece
    for (int i = 0; i < 3; ++i) {
      const double qi = a[i] + mid * dv[i];
      if (qi < lower[i]) {
        bound[i] = lower[i];
      } else if (qi > upper[i]) {
        bound[i] = upper[i];
      } else {
        continue;
      }
      active[i] = true;
      quad += dv[i] * dv[i];
      lin += dv[i] * (a[i] - bound[i]);
    }
    double t = t0;
    bool stationary = false;
    if (quad > 0.0) {
      const double ts = -lin / quad;
      if (ts > t0 && ts < t1) {
        t = ts;
        stationary = true;
      } else if (ts >= t1) {
        t = t1;
      }
    }
    double f2 = 0.0;
    for (int i = 0; i < 3; ++i) {
      if (!active[i]) continue;
      const double e = a[i] + t * dv[i] - bound[i];
      f2 += e * e;
    }
    if (f2 < best_f2) {
      best_f2 = f2;
      best_t = t;
      best_stationary = stationary;
      for (int i = 0; i < 3; ++i) {
        best_bound[i] = bound[i];
        best_active[i] = active[i];
      }
    }
  }

  *touches = !(best_f2 > 0.0);
  if (*touches) return T(0.0);
  T t(best_t);
  if (best_stationary) {
    T quad(0.0), lin(0.0);
    for (int i = 0; i < 3; ++i) {
      if (!best_active[i]) continue;
      quad += d[i] * d[i];
      lin += d[i] * (qa[i] - best_bound[i]);
    }
    t = -lin / quad;
  }
  const Vector3<T> nearest(qa[0] + t * d[0], qa[1] + t * d[1], qa[2] + t * d[2]);
  return aligned_box_signed_distance(lower, upper, nearest);
}

// Minus the penetration depth of the segment qa + t d into [lower, upper] (box frame), by the
// separating-axis overlaps; meaningful when the segment meets the box.
template <class T>
inline T aligned_segment_box_overlap(const Eigen::Vector3d& lower, const Eigen::Vector3d& upper,
                                     const Vector3<T>& qa, const Vector3<T>& d) {
  using ad::value;
  using std::sqrt;
  T depth(0.0);
  double depth_value = kInfinity;
  auto consider = [&](const T& overlap) {
    if (value(overlap) < depth_value) {
      depth = overlap;
      depth_value = value(overlap);
    }
  };
  for (int k = 0; k < 3; ++k) {
    const T qb = qa[k] + d[k];
    const bool a_low = value(qa[k]) <= value(qb);
    const T& low = a_low ? qa[k] : qb;
    const T& high = a_low ? qb : qa[k];
    if (std::isfinite(upper[k])) consider(upper[k] - low);
    if (std::isfinite(lower[k])) consider(high - lower[k]);
  }
  const double d2 =
      value(d[0]) * value(d[0]) + value(d[1]) * value(d[1]) + value(d[2]) * value(d[2]);
  for (int i = 0; i < 3; ++i) {
    // u = e_i x d, exactly zero in component i.
    const int j = (i + 1) % 3, k = (i + 2) % 3;
    Vector3<T> u;
    u[i] = T(0.0);
    u[j] = -d[k];
    u[k] = d[j];
    const double n2 = value(u[j]) * value(u[j]) + value(u[k]) * value(u[k]);
    // A segment (nearly) parallel to axis i adds no facet; its direction would be noise.
    if (!(n2 > 1e-20 * d2)) continue;
    const T inv_norm = 1.0 / sqrt(u[j] * u[j] + u[k] * u[k]);
    u[j] *= inv_norm;
    u[k] *= inv_norm;
    // The segment projects to one point on u (u is orthogonal to d).
    const T projection = qa[j] * u[j] + qa[k] * u[k];
    // Support of the box along +u and -u; an unbounded side makes that overlap infinite.
    T support_plus(0.0), support_minus(0.0);
    bool plus_finite = true, minus_finite = true;
    for (const int m : {j, k}) {
      const double um = value(u[m]);
      if (um == 0.0) continue;
      const double hi = um > 0.0 ? upper[m] : lower[m];
      const double lo = um > 0.0 ? lower[m] : upper[m];
      if (std::isfinite(hi)) {
        support_plus += hi * u[m];
      } else {
        plus_finite = false;
      }
      if (std::isfinite(lo)) {
        support_minus -= lo * u[m];
      } else {
        minus_finite = false;
      }
    }
    if (plus_finite) consider(support_plus - projection);
    if (minus_finite) consider(support_minus + projection);
  }
  return -depth;
}

}  // namespace detail

template <class T>
T segment_box_signed_distance(const Box& box, const Vector3<T>& a, const Vector3<T>& b) {
  const Vector3<T> qa = detail::to_box_frame(box, a);
  const Vector3<T> qb = detail::to_box_frame(box, b);
  const Vector3<T> d(qb[0] - qa[0], qb[1] - qa[1], qb[2] - qa[2]);
  bool touches = false;
  T result = detail::aligned_segment_box_distance(box.lower(), box.upper(), qa, d, &touches);
  if (touches) result = detail::aligned_segment_box_overlap(box.lower(), box.upper(), qa, d);
  detail::declare_dependence(result, a, b);
  return result;
}

template <class T>
T capsule_box_signed_distance(const Box& box, const Vector3<T>& a, const Vector3<T>& b,
                              double radius) {
  return segment_box_signed_distance(box, a, b) - radius;
}

// Double version that also returns the gradients with respect to the segment ends, by
// forward-mode differentiation of the function above; either gradient may be null.
inline double capsule_box_signed_distance(const Box& box, const Eigen::Vector3d& a,
                                          const Eigen::Vector3d& b, double radius,
                                          Eigen::Vector3d* gradient_a,
                                          Eigen::Vector3d* gradient_b) {
  using D = ad::Dual<6>;
  const D d = capsule_box_signed_distance(box, Vector3<D>(D(a[0], 0), D(a[1], 1), D(a[2], 2)),
                                          Vector3<D>(D(b[0], 3), D(b[1], 4), D(b[2], 5)), radius);
  if (gradient_a != nullptr) *gradient_a = Eigen::Vector3d(d.d[0], d.d[1], d.d[2]);
  if (gradient_b != nullptr) *gradient_b = Eigen::Vector3d(d.d[3], d.d[4], d.d[5]);
  return d.v;
}

}  // namespace dcol::geometry
