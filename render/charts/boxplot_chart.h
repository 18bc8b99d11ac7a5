#pragma once
// A boxplot per category (the paper's Figures 5 and 6): box from Q1 to Q3, median line,
// whiskers to the most extreme data within 1.5 IQR, outliers as circles, an optional mean
// marker and the sample size under each box. Statistics as in render/charts/box_stats.h.

#include <string>
#include <vector>

#include "render/charts/box_stats.h"
#include "render/charts/chart_style.h"
#include "render/draw/draw_list.h"
#include "render/draw/font.h"

namespace loopscope {

struct BoxSeries {
  std::string label;           // under the tick, e.g. "1 No Obs"
  std::vector<double> values;  // finite
  Color color;
  // How many of `values` belong to trips still travelling at the horizon, whose values are
  // cut off there: shown under the box ("153 at horizon") so a capped box reads as one.
  int at_horizon = 0;
};

struct BoxplotSpec {
  std::string title;
  std::string x_label = "Configuration";
  std::string y_label;
  std::vector<BoxSeries> boxes;
  bool show_mean = true;    // a diamond at the mean
  bool show_counts = true;  // "n = ..." under each label
  bool show_key = true;     // a row saying what the median, mean and outlier marks are
  double whisker_iqr = 1.5;
  double width_in = 8.0;  // page size in inches
  double height_in = 5.0;
};

// The statistics of each box, in order (what the chart draws).
std::vector<BoxStats> boxplot_stats(const BoxplotSpec& spec);

DrawList build_boxplot(const BoxplotSpec& spec, const FontSet& fonts,
                       const ChartStyle& style = ChartStyle());

}  // namespace loopscope
