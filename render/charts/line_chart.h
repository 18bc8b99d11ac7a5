#pragma once
// Lines over categories (the paper's Figures 7 and 8: mean travel time across the six
// configurations, one line per vehicle count), with markers, a legend and optional
// confidence bands.

#include <string>
#include <vector>

#include "render/charts/chart_style.h"
#include "render/draw/draw_list.h"
#include "render/draw/font.h"

namespace loopscope {

enum class MarkerShape { kCircle, kSquare, kTriangle, kDiamond };

// The marker of the k-th series: circle, square, triangle, diamond, then again.
MarkerShape series_marker(int k);

struct LineSeries {
  std::string label;       // in the legend, e.g. "55 vehicles"
  std::vector<double> y;   // one per category; NaN: no point (the line breaks)
  std::vector<double> lo;  // the band, one per category, or empty; NaN: no band there
  std::vector<double> hi;
  Color color;
  MarkerShape marker = MarkerShape::kCircle;
};

enum class LegendPlace { kBest, kTopLeft, kTopRight, kBottomLeft, kBottomRight, kNone };

// How the lo..hi intervals are drawn: shaded bands, error bars with caps, or not at all.
enum class CiStyle { kBands, kBars, kNone };

struct LineChartSpec {
  std::string title;
  std::string x_label = "Configuration";
  std::string y_label;
  std::vector<std::vector<std::string>> categories;  // the label lines under each tick
  std::vector<LineSeries> series;
  CiStyle ci = CiStyle::kBands;  // how lo..hi is drawn where given
  // Shift each series' points a little sideways, so lines, markers and bars that fall on
  // one another stay visible (ggplot's position_dodge).
  bool dodge = false;
  LegendPlace legend = LegendPlace::kBest;  // kBest: the first corner clear of the data
  double width_in = 8.0;
  double height_in = 5.0;
};

// Whether two series' intervals overlap at some category: shaded bands would then merge into
// one mass and hide which line they belong to.
bool intervals_overlap(const LineChartSpec& spec);

DrawList build_line_chart(const LineChartSpec& spec, const FontSet& fonts,
                          const ChartStyle& style = ChartStyle());

}  // namespace loopscope
