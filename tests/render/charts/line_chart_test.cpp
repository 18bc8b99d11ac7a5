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
  spec.show_bands = false;
  EXPECT_EQ(count_bands(build_line_chart(spec, test_fonts())), 0u);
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
  high_left.show_bands = false;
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
