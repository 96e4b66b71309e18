#include "svg_plot.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>

namespace dcol::cli {

namespace {

constexpr double kPanelWidth = 520, kPanelHeight = 340;
constexpr double kLeft = 78, kRight = 18, kTop = 30, kBottom = 46;  // the plot area's margins
constexpr double kTitleHeight = 36, kLegendHeight = 30;
constexpr const char* kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e",
                                    "#9467bd", "#8c564b", "#e377c2", "#7f7f7f"};
constexpr int kNumColours = sizeof(kColours) / sizeof(kColours[0]);
// Beyond this magnitude a value is drawn as a gap: axis arithmetic on it would overflow.
constexpr double kLargest = 1e300;
constexpr int kMaxTicks = 100;

bool drawable(double v) {
  return std::isfinite(v) && std::abs(v) <= kLargest;
}

// The length of the UTF-8 sequence that starts at s[i] when it encodes a character XML allows,
// else 0: overlong forms, surrogates, code points above U+10FFFF, U+FFFE and U+FFFF and the
// control characters other than tab, newline and carriage return are refused.
int xml_char_length(const std::string& s, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = byte(i);
  int n = 0;
  std::uint32_t cp = 0;
  if (c < 0x80) {
    n = 1;
    cp = c;
  } else if ((c >> 5) == 0x6) {
    n = 2;
    cp = c & 0x1Fu;
  } else if ((c >> 4) == 0xE) {
    n = 3;
    cp = c & 0x0Fu;
  } else if ((c >> 3) == 0x1E) {
    n = 4;
    cp = c & 0x07u;
  } else {
    return 0;
  }
  if (i + static_cast<std::size_t>(n) > s.size()) return 0;
  for (int k = 1; k < n; ++k) {
    const unsigned char b = byte(i + static_cast<std::size_t>(k));
    if ((b >> 6) != 0x2) return 0;
    cp = (cp << 6) | (b & 0x3Fu);
  }
  constexpr std::uint32_t kSmallest[] = {0, 0, 0x80, 0x800, 0x10000};
  if (cp < kSmallest[n] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF) || cp == 0xFFFE ||
      cp == 0xFFFF || (cp < 0x20 && cp != '\t' && cp != '\n' && cp != '\r')) {
    return 0;
  }
  return n;
}

// Text as XML character data on one line: markup characters escaped; line breaks, characters XML
// does not allow and bytes that are not UTF-8 replaced by U+FFFD, one per byte.
std::string escaped(const std::string& s) {
  std::string r;
  for (std::size_t i = 0; i < s.size();) {
    const char c = s[i];
    const int n = xml_char_length(s, i);
    if (n == 0 || c == '\n' || c == '\r') {
      r += "\xEF\xBF\xBD";
      i += 1;
      continue;
    }
    if (c == '&') {
      r += "&amp;";
    } else if (c == '<') {
      r += "&lt;";
    } else if (c == '>') {
      r += "&gt;";
    } else if (c == '"') {
      r += "&quot;";
    } else {
      r.append(s, i, static_cast<std::size_t>(n));
    }
    i += static_cast<std::size_t>(n);
  }
  return r;
}

// Pixel coordinates to a tenth: to_chars, as a figure has thousands of them.
std::string fixed(double v) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 1);
  return ec == std::errc() ? std::string(buf, end) : std::string("0");
}

// A tick value with the digits its step needs: fixed-point for moderate magnitudes ("0.3", not
// 0.30000000000000004), else scientific ("-1.5e+09").
std::string tick_label(double v, double step, double magnitude) {
  if (std::abs(v) < 1e-9 * step) v = 0.0;
  const int step_exponent = static_cast<int>(std::floor(std::log10(step) + 1e-9));
  char buf[40];
  if (magnitude >= 1e-3 && magnitude < 1e5) {
    std::snprintf(buf, sizeof buf, "%.*f", std::max(0, -step_exponent), v);
  } else {
    const int magnitude_exponent = static_cast<int>(std::floor(std::log10(magnitude) + 1e-9));
    std::snprintf(buf, sizeof buf, "%.*e", std::clamp(magnitude_exponent - step_exponent, 0, 14),
                  v);
  }
  return buf;
}

void text(std::string& out, double x, double y, const char* anchor, const std::string& s,
          const char* extra = "") {
  out += "<text x=\"" + fixed(x) + "\" y=\"" + fixed(y) + "\" text-anchor=\"" + anchor + "\"" +
         extra + ">" + escaped(s) + "</text>\n";
}

void dot(std::string& out, double x, double y, double radius, int colour) {
  out += "<circle cx=\"" + fixed(x) + "\" cy=\"" + fixed(y) + "\" r=\"" + fixed(radius) +
         "\" fill=\"" + kColours[colour % kNumColours] + "\"/>\n";
}

// Indices of the points of [begin, end) to draw: all of them, or when there are more than four
// per pixel column each column's first, lowest, highest and last.
std::vector<int> drawn_points(const std::vector<double>& px, const std::vector<double>& py,
                              int begin, int end, double width) {
  std::vector<int> keep;
  if (end - begin <= 4 * static_cast<int>(width)) {
    for (int i = begin; i < end; ++i) keep.push_back(i);
    return keep;
  }
  int i = begin;
  while (i < end) {
    const long column = std::lround(std::floor(px[i]));
    int first = i, low = i, high = i, last = i;
    for (; i < end && std::lround(std::floor(px[i])) == column; ++i) {
      if (py[i] < py[low]) low = i;
      if (py[i] > py[high]) high = i;
      last = i;
    }
    int picked[] = {first, low, high, last};
    std::sort(std::begin(picked), std::end(picked));
    for (int k = 0; k < 4; ++k) {
      if (k == 0 || picked[k] != picked[k - 1]) keep.push_back(picked[k]);
    }
  }
  return keep;
}

void draw_panel(std::string& out, const SvgPanel& panel, const std::string& x_label, double ox,
                double oy, const std::vector<std::string>& labels) {
  const double x0 = ox + kLeft, x1 = ox + kPanelWidth - kRight;
  const double y0 = oy + kTop, y1 = oy + kPanelHeight - kBottom;
  text(out, ox + kPanelWidth / 2, oy + 20, "middle", panel.title, " font-weight=\"bold\"");
  const double inf = std::numeric_limits<double>::infinity();
  double xlo = inf, xhi = -inf, ylo = inf, yhi = -inf;
  for (const SvgCurve& c : panel.curves) {
    for (std::size_t i = 0; i < c.x.size() && i < c.y.size(); ++i) {
      if (!drawable(c.x[i]) || !drawable(c.y[i])) continue;
      xlo = std::min(xlo, c.x[i]);
      xhi = std::max(xhi, c.x[i]);
      ylo = std::min(ylo, c.y[i]);
      yhi = std::max(yhi, c.y[i]);
    }
  }
  out += "<rect x=\"" + fixed(x0) + "\" y=\"" + fixed(y0) + "\" width=\"" + fixed(x1 - x0) +
         "\" height=\"" + fixed(y1 - y0) + "\" fill=\"none\" stroke=\"#000\"/>\n";
  if (!(xlo <= xhi)) {
    text(out, (x0 + x1) / 2, (y0 + y1) / 2, "middle", "no finite values");
    return;
  }
  // Time runs over exactly its range; values get room up to whole ticks.
  const SvgAxis ax = nice_axis(xlo, xhi, 6, false), ay = nice_axis(ylo, yhi);
  auto sx = [&](double x) { return x0 + (x - ax.lo) / (ax.hi - ax.lo) * (x1 - x0); };
  auto sy = [&](double y) { return y1 - (y - ay.lo) / (ay.hi - ay.lo) * (y1 - y0); };
  const double xstep = ax.ticks.size() > 1 ? ax.ticks[1] - ax.ticks[0] : ax.hi - ax.lo;
  const double ystep = ay.ticks.size() > 1 ? ay.ticks[1] - ay.ticks[0] : ay.hi - ay.lo;
  const double xmag = std::max(std::abs(ax.lo), std::abs(ax.hi));
  const double ymag = std::max(std::abs(ay.lo), std::abs(ay.hi));
  std::string grid;
  for (const double t : ax.ticks) {
    grid += "M" + fixed(sx(t)) + " " + fixed(y0) + "V" + fixed(y1);
    text(out, sx(t), y1 + 16, "middle", tick_label(t, xstep, xmag));
  }
  for (const double t : ay.ticks) {
    grid += "M" + fixed(x0) + " " + fixed(sy(t)) + "H" + fixed(x1);
    text(out, x0 - 6, sy(t) + 4, "end", tick_label(t, ystep, ymag));
  }
  out += "<path d=\"" + grid + "\" stroke=\"#ddd\" fill=\"none\"/>\n";
  text(out, (x0 + x1) / 2, y1 + 36, "middle", x_label);
  for (std::size_t c = 0; c < panel.curves.size(); ++c) {
    const SvgCurve& curve = panel.curves[c];
    const auto at = std::find(labels.begin(), labels.end(), curve.label);
    const int colour =
        at == labels.end() ? static_cast<int>(c) : static_cast<int>(at - labels.begin());
    const int n = static_cast<int>(std::min(curve.x.size(), curve.y.size()));
    std::vector<double> px(n), py(n);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (int i = 0; i < n; ++i) {
      const bool ok = drawable(curve.x[i]) && drawable(curve.y[i]);
      px[i] = ok ? sx(curve.x[i]) : nan;
      py[i] = ok ? sy(curve.y[i]) : nan;
    }
    std::string d;
    for (int i = 0; i < n;) {
      while (i < n && !(std::isfinite(px[i]) && std::isfinite(py[i]))) ++i;
      const int begin = i;
      while (i < n && std::isfinite(px[i]) && std::isfinite(py[i])) ++i;
      const std::vector<int> keep = drawn_points(px, py, begin, i, x1 - x0);
      for (std::size_t k = 0; k < keep.size(); ++k) {
        d += (k == 0 ? "M" : "L") + fixed(px[keep[k]]) + " " + fixed(py[keep[k]]);
      }
      // A single point would draw nothing as a path: a dot instead.
      if (keep.size() == 1 && !curve.markers) dot(out, px[keep[0]], py[keep[0]], 2.0, colour);
    }
    if (!d.empty()) {
      out += "<path d=\"" + d + "\" stroke=\"" + kColours[colour % kNumColours] +
             "\" stroke-width=\"1.5\" fill=\"none\" stroke-linejoin=\"round\"/>\n";
    }
    for (int i = 0; curve.markers && i < n; ++i) {
      if (std::isfinite(px[i])) dot(out, px[i], py[i], 2.5, colour);
    }
  }
}

}  // namespace

SvgAxis nice_axis(double lo, double hi, int target, bool widen) {
  SvgAxis axis;
  if (!drawable(lo) || !drawable(hi)) {
    axis.ticks = {0.0, 0.5, 1.0};
    return axis;
  }
  if (lo > hi) std::swap(lo, hi);
  // An empty range (or one too narrow for doubles to divide) is widened around its value.
  if (hi - lo <= std::max(1e-12 * std::max(std::abs(lo), std::abs(hi)), 1e-290)) {
    const double pad = std::abs(lo) > 1e-280 ? 0.01 * std::abs(lo) : 1.0;
    lo -= pad;
    hi += pad;
  }
  const double raw = (hi - lo) / std::max(target, 1);
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10.0 * power;
  for (const double m : {1.0, 2.0, 5.0}) {
    if (m * power >= raw) {
      step = m * power;
      break;
    }
  }
  axis.lo = lo;
  axis.hi = hi;
  if (widen) {
    // Data a millionth of a step beyond a tick (a bound met to the solver's tolerance) does
    // not add a tick.
    axis.lo = std::floor(lo / step + 1e-6) * step;
    axis.hi = std::ceil(hi / step - 1e-6) * step;
  }
  const double first = std::ceil(axis.lo / step - 1e-6);
  const int count = static_cast<int>(std::floor(axis.hi / step + 1e-6) - first) + 1;
  for (int k = 0; k < std::min(count, kMaxTicks); ++k) axis.ticks.push_back((first + k) * step);
  return axis;
}

std::string svg_figure(const std::string& title, const std::string& x_label,
                       const std::vector<SvgPanel>& panels) {
  const int n = std::max<int>(1, static_cast<int>(panels.size()));
  const int cols = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  const int rows = (n + cols - 1) / cols;
  // Colours follow the order in which the names first appear, so a phase keeps its colour in
  // every figure; the legend lists the names that have something drawn.
  std::vector<std::string> labels;
  std::vector<char> shown;
  for (const SvgPanel& p : panels) {
    for (const SvgCurve& c : p.curves) {
      if (c.label.empty()) continue;
      auto at = std::find(labels.begin(), labels.end(), c.label);
      if (at == labels.end()) {
        labels.push_back(c.label);
        shown.push_back(0);
        at = labels.end() - 1;
      }
      for (std::size_t i = 0; i < c.x.size() && i < c.y.size(); ++i) {
        if (drawable(c.x[i]) && drawable(c.y[i])) shown[at - labels.begin()] = 1;
      }
    }
  }
  const double width = cols * kPanelWidth;
  // Legend entries (a line and the name, about 7 px a character) in rows that fit the width.
  std::vector<std::vector<int>> legend_rows;
  std::vector<double> row_widths;
  for (std::size_t k = 0; k < labels.size(); ++k) {
    if (!shown[k]) continue;
    const double w = 36 + 7.0 * static_cast<double>(labels[k].size()) + 24;
    if (legend_rows.empty() || row_widths.back() + w > width - 20) {
      legend_rows.emplace_back();
      row_widths.push_back(0);
    }
    legend_rows.back().push_back(static_cast<int>(k));
    row_widths.back() += w;
  }
  const double legend_height =
      legend_rows.empty() ? 0 : kLegendHeight + 20.0 * static_cast<double>(legend_rows.size() - 1);
  const double height = kTitleHeight + rows * kPanelHeight + legend_height;
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + fixed(width) + "\" height=\"" +
         fixed(height) + "\" viewBox=\"0 0 " + fixed(width) + " " + fixed(height) +
         "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  out += "<rect width=\"100%\" height=\"100%\" fill=\"#fff\"/>\n";
  text(out, width / 2, 24, "middle", title, " font-size=\"16\" font-weight=\"bold\"");
  for (int i = 0; i < static_cast<int>(panels.size()); ++i) {
    draw_panel(out, panels[i], x_label, (i % cols) * kPanelWidth,
               kTitleHeight + (i / cols) * kPanelHeight, labels);
  }
  for (std::size_t r = 0; r < legend_rows.size(); ++r) {
    const double y = kTitleHeight + rows * kPanelHeight + kLegendHeight / 2 + 20.0 * r;
    double x = std::max(10.0, (width - row_widths[r]) / 2);
    for (const int k : legend_rows[r]) {
      out += "<path d=\"M" + fixed(x) + " " + fixed(y) + "H" + fixed(x + 30) + "\" stroke=\"" +
             kColours[k % kNumColours] + "\" stroke-width=\"2\"/>\n";
      text(out, x + 36, y + 4, "start", labels[static_cast<std::size_t>(k)]);
      x += 36 + 7.0 * static_cast<double>(labels[static_cast<std::size_t>(k)].size()) + 24;
    }
  }
  out += "</svg>\n";
  return out;
}

}  // namespace dcol::cli
