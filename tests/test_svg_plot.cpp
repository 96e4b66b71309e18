// The SVG figures of the CLI's plots: axes and ticks, where the curves are drawn, breaks at
// non-finite values, thinning of long curves that keeps their extremes, escaping, the legend.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "svg_plot.hpp"

namespace dcol::cli {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::Not;

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) {
    ++n;
  }
  return n;
}

// The d attribute of the first curve's path (the first colour).
std::string first_curve(const std::string& svg) {
  const std::size_t end = svg.find("\" stroke=\"#1f77b4\" stroke-width=\"1.5\"");
  if (end == std::string::npos) return "";
  const std::size_t begin = svg.rfind("<path d=\"", end) + 9;
  return svg.substr(begin, end - begin);
}

TEST(SvgAxis, TicksAtOneTwoOrFiveTimesAPowerOfTen) {
  const SvgAxis torque = nice_axis(-725, 725);
  EXPECT_DOUBLE_EQ(torque.lo, -1000);
  EXPECT_DOUBLE_EQ(torque.hi, 1000);
  EXPECT_THAT(torque.ticks, ElementsAre(-1000, -500, 0, 500, 1000));
  // Time keeps its own range; the ticks lie inside it.
  const SvgAxis time = nice_axis(0, 83.82, 6, false);
  EXPECT_DOUBLE_EQ(time.lo, 0);
  EXPECT_DOUBLE_EQ(time.hi, 83.82);
  EXPECT_THAT(time.ticks, ElementsAre(0, 20, 40, 60, 80));
  const SvgAxis small = nice_axis(0.0012, 0.0093);
  EXPECT_NEAR(small.lo, 0.0, 1e-15);
  EXPECT_NEAR(small.hi, 0.01, 1e-15);
  EXPECT_EQ(small.ticks.size(), 6u);  // step 0.002
  // A distance held at zero to the solver's tolerance starts the axis at zero.
  const SvgAxis distance = nice_axis(-1e-8, 11.5);
  EXPECT_DOUBLE_EQ(distance.lo, 0);
  EXPECT_DOUBLE_EQ(distance.hi, 15);
}

TEST(SvgAxis, EmptyAndNonFiniteRanges) {
  const SvgAxis zero = nice_axis(0, 0);
  EXPECT_DOUBLE_EQ(zero.lo, -1);
  EXPECT_DOUBLE_EQ(zero.hi, 1);
  const SvgAxis constant = nice_axis(-648.6, -648.6);
  EXPECT_LT(constant.lo, -648.6);
  EXPECT_GT(constant.hi, -648.6);
  EXPECT_LT(constant.hi - constant.lo, 0.05 * 648.6);
  const SvgAxis bad = nice_axis(std::numeric_limits<double>::quiet_NaN(), 1);
  EXPECT_DOUBLE_EQ(bad.lo, 0);
  EXPECT_DOUBLE_EQ(bad.hi, 1);
}

TEST(SvgAxis, ExtremeMagnitudesGiveFiniteAxes) {
  for (const auto& [lo, hi] : {std::pair{-1e300, 1e300}, std::pair{5e-324, 5e-324},
                               std::pair{0.0, 5e-324}, std::pair{1e300, 1e300}}) {
    SCOPED_TRACE(std::to_string(lo) + " " + std::to_string(hi));
    const SvgAxis a = nice_axis(lo, hi);
    EXPECT_TRUE(std::isfinite(a.lo) && std::isfinite(a.hi));
    EXPECT_LT(a.lo, a.hi);
    EXPECT_LE(a.lo, lo);
    EXPECT_GE(a.hi, hi);
    EXPECT_GE(a.ticks.size(), 2u);
    EXPECT_LE(a.ticks.size(), 12u);  // about the five asked for
  }
  // Beyond 1e300 a value is not drawn (its axis arithmetic would overflow).
  const SvgAxis beyond = nice_axis(0, 1.7e308);
  EXPECT_DOUBLE_EQ(beyond.hi, 1);
}

TEST(SvgFigure, CurvesAreDrawnWhereTheirValuesAre) {
  // One panel: the plot area spans x 78..502 and y 66..330 (title band 36, margins 30 and 46).
  const std::string svg = svg_figure("diagonal", "t", {{"y", {{"", {0, 1}, {0, 1}}}}});
  EXPECT_THAT(svg, HasSubstr("<path d=\"M78.0 330.0L502.0 66.0\" stroke=\"#1f77b4\""));
  EXPECT_THAT(svg, HasSubstr(">diagonal</text>"));
  EXPECT_THAT(svg, HasSubstr(">0.2</text>"));  // a y tick
  EXPECT_THAT(svg, Not(HasSubstr("0.20000")));
  EXPECT_EQ(count(svg, "<svg"), 1);
  EXPECT_THAT(svg, HasSubstr("</svg>\n"));
}

TEST(SvgFigure, NonFiniteValuesBreakTheCurve) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::string svg =
      svg_figure("gaps", "t", {{"y", {{"", {0, 1, 2, 3, 4}, {0, 1, nan, 1, 0}}}}});
  // Two pieces in one path.
  const std::string path = first_curve(svg);
  EXPECT_EQ(count(path, "M"), 2);
  EXPECT_EQ(count(path, "L"), 2);
  // A lone finite point is a dot.
  const std::string dot = svg_figure("dot", "t", {{"y", {{"", {0, 1, 2}, {nan, 5, nan}}}}});
  EXPECT_THAT(dot, HasSubstr("<circle"));
  const std::string none = svg_figure("none", "t", {{"y", {{"", {0, 1}, {nan, nan}}}}});
  EXPECT_THAT(none, HasSubstr("no finite values"));
}

TEST(SvgFigure, MarkersDotEveryDrawnPoint) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  SvgCurve c{"", {1, 2, 3, 4}, {5, nan, 7, 8}};
  c.markers = true;
  const std::string svg = svg_figure("members", "q", {{"J", {c}}});
  EXPECT_EQ(count(svg, "<circle"), 3);
  EXPECT_EQ(count(svg, ">q</text>"), 1);  // the x label
}

TEST(SvgFigure, HugeValuesAreGaps) {
  const std::string svg = svg_figure("big", "t", {{"y", {{"", {0, 1, 2}, {0, 1.7e308, 1}}}}});
  EXPECT_EQ(count(svg, "<circle"), 2);  // the two finite points, apart
  EXPECT_THAT(svg, Not(HasSubstr("nan")));
  EXPECT_THAT(svg, Not(HasSubstr("inf")));
}

TEST(SvgFigure, LongCurvesKeepEveryPixelColumnsExtremes) {
  SvgCurve c;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / (n - 1);
    c.x.push_back(t);
    // A spike one sample wide still reaches the top of the axis.
    c.y.push_back(i == n / 3 ? 10.0 : std::sin(20 * t));
  }
  const std::string svg = svg_figure("long", "t", {{"y", {c}}});
  const int points = count(first_curve(svg), "L") + 1;
  EXPECT_LT(points, 4 * 425);
  EXPECT_GT(points, 424);
  // The y axis is [-2, 10]; the spike is drawn at y = 66 (the top).
  EXPECT_THAT(svg, HasSubstr(" 66.0L"));
}

TEST(SvgFigure, TextIsEscapedAndNamedCurvesGetALegend) {
  const std::string svg = svg_figure("a<b & \"c\"", "t",
                                     {{"x", {{"go", {0, 1}, {0, 1}}, {"stop", {1, 2}, {1, 0}}}},
                                      {"v", {{"go", {0, 1}, {0, 1}}, {"stop", {1, 2}, {1, 1}}}}});
  EXPECT_THAT(svg, HasSubstr(">a&lt;b &amp; &quot;c&quot;</text>"));
  EXPECT_EQ(count(svg, ">go</text>"), 1);
  EXPECT_EQ(count(svg, ">stop</text>"), 1);
  // The same phase has the same colour in every panel.
  EXPECT_EQ(count(svg, "stroke=\"#d62728\" stroke-width=\"1.5\""), 2);
  // Two panels side by side: 1040 wide.
  EXPECT_THAT(svg, HasSubstr("width=\"1040.0\""));
}

TEST(SvgFigure, ControlCharactersAndBrokenUtf8AreReplaced) {
  const std::string svg = svg_figure("acc\x01\xff \xce\x94t", "t", {{"x", {{"", {0, 1}, {0, 1}}}}});
  EXPECT_THAT(svg, HasSubstr(">acc\xef\xbf\xbd\xef\xbf\xbd \xce\x94t</text>"));
  EXPECT_THAT(svg, Not(HasSubstr("\x01")));
  // Overlong forms, surrogates, U+FFFF and bytes beyond U+10FFFF are not characters either; a
  // four-byte character is.
  for (const char* bad : {"\xc0\xaf", "\xed\xa0\x80", "\xef\xbf\xbf", "\xf5\x80\x80\x80"}) {
    const std::string t = svg_figure(std::string("a") + bad + "b", "t", {});
    EXPECT_THAT(t, Not(HasSubstr(bad))) << bad;
    EXPECT_THAT(t, HasSubstr(">a\xef\xbf\xbd")) << bad;
  }
  EXPECT_THAT(svg_figure("\xf0\x9f\x9a\x80", "t", {}), HasSubstr(">\xf0\x9f\x9a\x80</text>"));
}

TEST(SvgFigure, TheLegendFitsTheFigureAndListsWhatIsDrawn) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<SvgCurve> curves;
  for (const char* name : {"accelerate_to_cruise", "cruise_at_constant_speed", "brake_to_rest",
                           "hold_position_until_the_end"}) {
    curves.push_back({name, {0, 1}, {0, 1}});
  }
  curves.push_back({"empty_phase", {0, 1}, {nan, nan}});
  const std::string svg = svg_figure("legend", "t", {{"x", curves}});
  for (const char* name : {"accelerate_to_cruise", "hold_position_until_the_end"}) {
    EXPECT_EQ(count(svg, std::string(">") + name + "</text>"), 1) << name;
  }
  EXPECT_EQ(count(svg, ">empty_phase</text>"), 0);
  // One panel is 520 wide: the names take two rows, none starts left of the figure.
  EXPECT_THAT(svg, Not(HasSubstr("<path d=\"M-")));
  EXPECT_THAT(svg, HasSubstr("height=\"426.0\""));  // 36 + 340 + 30 + 20
}

}  // namespace
}  // namespace dcol::cli
