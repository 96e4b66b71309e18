// SVG figures of curves, written directly: a grid of panels (a panel per quantity, a curve per
// phase), each with its own axes, ticks at 1, 2 and 5 times powers of ten, and a legend when the
// curves are named. No external program: a figure of a few thousand points takes about a
// millisecond, so the results of every solve and every member of a sweep get their plots.
//
// Non-finite values (and magnitudes beyond 1e300) break a curve; a curve with more than four
// points per pixel column of its panel keeps each column's first, lowest, highest and last point
// (the drawing is the same, the file small). Text is escaped for XML, control characters and
// bytes that are not UTF-8 replaced.
#pragma once

#include <string>
#include <vector>

namespace dcol::cli {

struct SvgCurve {
  std::string label;  // shown in the legend; unlabelled curves have no legend
  std::vector<double> x, y;
  bool markers = false;  // a dot at every point as well (a few points, such as a sweep's members)
};

struct SvgPanel {
  std::string title;
  std::vector<SvgCurve> curves;
};

struct SvgAxis {
  double lo = 0.0, hi = 1.0;
  std::vector<double> ticks;  // within [lo, hi]
};

// The axis for data in [lo, hi]: about `target` ticks at a step of 1, 2 or 5 times a power of
// ten, the range widened to whole ticks when `widen`. An empty range is first widened around its
// value (by 1 % of it, or by 1 around 0); non-finite bounds give [0, 1].
SvgAxis nice_axis(double lo, double hi, int target = 5, bool widen = true);

// The whole SVG document.
std::string svg_figure(const std::string& title, const std::string& x_label,
                       const std::vector<SvgPanel>& panels);

}  // namespace dcol::cli
