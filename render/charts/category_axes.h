#pragma once
// The frame of a chart over categories (the six configurations): a title, a y axis with
// nice ticks and light horizontal grid lines, category ticks on x with one or more lines of
// label each, and the axis titles. Both chart kinds draw their data inside it.

#include <string>
#include <vector>

#include "render/charts/axis_ticks.h"
#include "render/charts/chart_style.h"
#include "render/draw/draw_list.h"
#include "render/draw/font.h"

namespace loopscope {

struct CategoryAxesSpec {
  std::string title;    // empty: no title
  std::string x_label;  // empty: none
  std::string y_label;
  // The lines under each category's tick: the first at tick size, the rest as muted notes.
  std::vector<std::vector<std::string>> category_lines;
  double y_data_lo = 0.0;  // the data's range on y (NaN-free)
  double y_data_hi = 1.0;
  bool y_from_zero = true;  // the axis starts at 0 when the data is not negative
};

struct CategoryAxes {
  Rect plot;  // the data area
  AxisTicks y;
  int categories = 0;

  double slot_width() const { return categories > 0 ? plot.width / categories : plot.width; }
  double x_of(int category) const { return plot.x + (category + 0.5) * slot_width(); }
  double y_of(double value) const {
    return plot.bottom() - (value - y.lo) / (y.hi - y.lo) * plot.height;
  }
};

// Places the frame on a page of `page_width` x `page_height` points, leaving room for
// every label.
CategoryAxes layout_category_axes(const CategoryAxesSpec& spec, const ChartStyle& style,
                                  const FontSet& fonts, double page_width, double page_height);

// The grid lines, drawn before the data so the data covers them.
void draw_axes_grid(const CategoryAxes& axes, const ChartStyle& style, DrawList* out);
// Axis lines, ticks, tick labels, axis titles and the title, drawn after the data.
void draw_axes_frame(const CategoryAxes& axes, const CategoryAxesSpec& spec,
                     const ChartStyle& style, const FontSet& fonts, DrawList* out);

}  // namespace loopscope
