#include "render/charts/line_chart.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "render/cairo/cairo_canvas.h"
#include "tests/render/chart_test_support.h"
#include "tests/render/golden_image.h"

namespace loopscope {
namespace {

using testing::synthetic_line_chart;
using testing::test_fonts;

template <typename T>
std::vector<const T*> all_of(const DrawList& list) {
  std::vector<const T*> out;
  for (const DrawCommand& c : list.commands) {
    if (const T* t = std::get_if<T>(&c)) out.push_back(t);
  }
  return out;
}

// The polylines of the data: open paths with round caps.
std::vector<const PathShape*> data_lines(const DrawList& list) {
  std::vector<const PathShape*> out;
  for (const PathShape* p : all_of<PathShape>(list)) {
    if (!p->closed && p->stroke.round_caps) out.push_back(p);
  }
  return out;
}

TEST(LineChart, OneLinePerSeriesThroughEveryCategory) {
  const DrawList list = build_line_chart(synthetic_line_chart(), test_fonts());
  const auto lines = data_lines(list);
  ASSERT_EQ(lines.size(), 3u);
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(lines[k]->points.size(), 6u);
    EXPECT_EQ(lines[k]->stroke.color, series_color(static_cast<int>(k)));
    for (size_t i = 1; i < 6; ++i) EXPECT_GT(lines[k]->points[i].x, lines[k]->points[i - 1].x);
  }
  // Config 4 is the highest point of every line (smallest y on the page).
  for (const PathShape* line : lines) {
    const auto top = std::min_element(line->points.begin(), line->points.end(),
                                      [](Point a, Point b) { return a.y < b.y; });
    EXPECT_EQ(top - line->points.begin(), 3);
  }
}

TEST(LineChart, MissingPointBreaksTheLine) {
  LineChartSpec spec = synthetic_line_chart();
  spec.series[0].y[2] = std::numeric_limits<double>::quiet_NaN();
  const DrawList list = build_line_chart(spec, test_fonts());
  const auto lines = data_lines(list);
  ASSERT_EQ(lines.size(), 4u);  // series 0 in two pieces
  EXPECT_EQ(lines[0]->points.size(), 2u);
  EXPECT_EQ(lines[1]->points.size(), 3u);
}

TEST(LineChart, BandsOnlyWhenAsked) {
  LineChartSpec spec = synthetic_line_chart();
  const auto count_bands = [](const DrawList& list) {
    size_t n = 0;
    for (const PathShape* p : all_of<PathShape>(list)) n += p->closed && p->points.size() == 12;
    return n;
  };
  EXPECT_EQ(count_bands(build_line_chart(spec, test_fonts())), 3u);
  spec.ci = CiStyle::kNone;
  EXPECT_EQ(count_bands(build_line_chart(spec, test_fonts())), 0u);
}

TEST(LineChart, ErrorBarsDodgedApartShowEverySeries) {
  LineChartSpec spec = synthetic_line_chart();
  // Two series with the same values: undodged, their markers fall on one another.
  spec.series[1].y = spec.series[0].y;
  spec.series[1].lo = spec.series[0].lo;
  spec.series[1].hi = spec.series[0].hi;
  EXPECT_TRUE(intervals_overlap(spec));
  spec.ci = CiStyle::kBars;
  spec.dodge = true;
  const DrawList list = build_line_chart(spec, test_fonts());
  size_t bands = 0, bars = 0;
  for (const PathShape* p : all_of<PathShape>(list)) {
    bands += p->closed && p->points.size() == 12;
    bars += !p->closed && p->points.size() == 2 && p->points[0].x == p->points[1].x &&
            p->stroke.width == 1.2;
  }
  EXPECT_EQ(bands, 0u);
  EXPECT_EQ(bars, 3u * 6u);  // one vertical bar per series and category
  // The first two series' lines run side by side, not on one another.
  const auto lines = data_lines(list);
  ASSERT_GE(lines.size(), 2u);
  EXPECT_NE(lines[0]->points[0].x, lines[1]->points[0].x);
  EXPECT_EQ(lines[0]->points[0].y, lines[1]->points[0].y);
}

TEST(LineChart, IntervalsThatDoNotOverlapAreSaidSo) {
  LineChartSpec spec = synthetic_line_chart();
  for (size_t k = 0; k < spec.series.size(); ++k) {
    for (size_t i = 0; i < spec.series[k].y.size(); ++i) {
      spec.series[k].lo[i] = 100.0 * static_cast<double>(k);
      spec.series[k].hi[i] = 100.0 * static_cast<double>(k) + 50.0;
    }
  }
  EXPECT_FALSE(intervals_overlap(spec));
}

TEST(LineChart, EmptyTitleDrawsNoTitleAndGivesThePlotTheRoom) {
  LineChartSpec spec = synthetic_line_chart();
  const DrawList titled = build_line_chart(spec, test_fonts());
  const std::string title = spec.title;
  ASSERT_FALSE(title.empty());
  spec.title.clear();
  const DrawList untitled = build_line_chart(spec, test_fonts());
  auto has_text = [](const DrawList& list, const std::string& s) {
    for (const TextShape* t : all_of<TextShape>(list)) {
      if (t->text == s) return true;
    }
    return false;
  };
  EXPECT_TRUE(has_text(titled, title));
  EXPECT_FALSE(has_text(untitled, title));
  EXPECT_EQ(all_of<TextShape>(untitled).size() + 1, all_of<TextShape>(titled).size());
}

TEST(LineChart, BandBelowZeroKeepsTheAxisAtZero) {
  // A 95% t interval over three trials can reach below zero for a positive quantity.
  LineChartSpec spec = synthetic_line_chart();
  spec.series[0].lo[3] = -60.0;
  const DrawList list = build_line_chart(spec, test_fonts());
  for (const TextShape* t : all_of<TextShape>(list)) {
    EXPECT_NE(t->text.front(), '-') << "negative tick " << t->text;
  }
  // The band is still drawn (and clipped to the plot): its corner lies below the x axis.
  double lowest_corner = 0.0, axis_y = 0.0;
  for (const PathShape* p : all_of<PathShape>(list)) {
    if (p->closed && p->points.size() == 12) {
      for (const Point& q : p->points) lowest_corner = std::max(lowest_corner, q.y);
    }
  }
  for (const PushClip* c : all_of<PushClip>(list)) axis_y = c->rect.bottom();
  EXPECT_GT(lowest_corner, axis_y);
}

TEST(LineChart, LegendAvoidsTheData) {
  // Paper-like data is low on the left: the legend goes top-left, clear of every point.
  const LineChartSpec spec = synthetic_line_chart();
  const DrawList list = build_line_chart(spec, test_fonts());
  const auto rects = all_of<RectShape>(list);
  ASSERT_EQ(rects.size(), 1u);
  const Rect legend = rects[0]->rect;
  for (const PathShape* line : data_lines(list)) {
    for (const Point& p : line->points) {
      const bool inside =
          p.x >= legend.x && p.x <= legend.right() && p.y >= legend.y && p.y <= legend.bottom();
      EXPECT_FALSE(inside) << p.x << "," << p.y;
    }
  }
  // Data high on the left instead: the legend moves right.
  LineChartSpec high_left = spec;
  high_left.ci = CiStyle::kNone;
  for (LineSeries& s : high_left.series) s.y = {100, 100, 30, 20, 10, 10};
  const DrawList moved_list = build_line_chart(high_left, test_fonts());
  const auto moved = all_of<RectShape>(moved_list);
  ASSERT_EQ(moved.size(), 1u);
  EXPECT_GT(moved[0]->rect.x, legend.x);
}

TEST(LineChart, LegendNamesEverySeries) {
  const DrawList list = build_line_chart(synthetic_line_chart(), test_fonts());
  int found = 0;
  for (const TextShape* t : all_of<TextShape>(list)) {
    found += t->text == "15 vehicles" || t->text == "35 vehicles" || t->text == "55 vehicles";
  }
  EXPECT_EQ(found, 3);
}

TEST(golden_charts, LineChartMatchesItsGoldenImage) {
  CairoCanvas canvas(test_fonts());
  canvas.rasterize(build_line_chart(synthetic_line_chart(), test_fonts()), scale_for_dpi(100));
  EXPECT_TRUE(testing::matches_golden(canvas.rgba(), "charts/lines"));
}

}  // namespace
}  // namespace loopscope
