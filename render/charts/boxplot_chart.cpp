#include "render/charts/boxplot_chart.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "render/charts/category_axes.h"
#include "render/draw/palette.h"

namespace loopscope {

std::vector<BoxStats> boxplot_stats(const BoxplotSpec& spec) {
  std::vector<BoxStats> stats;
  stats.reserve(spec.boxes.size());
  for (const BoxSeries& box : spec.boxes) {
    stats.push_back(compute_box_stats(box.values, spec.whisker_iqr));
  }
  return stats;
}

namespace {

// The darker edge of a box and its whiskers: the fill's colour, darkened a little so a
// light colour (sky blue, orange) still draws a visible outline.
Color edge_color(Color c) {
  const auto dim = [](uint8_t v) { return static_cast<uint8_t>(std::lround(v * 0.75)); };
  return Color{dim(c.r), dim(c.g), dim(c.b), 255};
}

// Where a box's values stop because trips were cut off by the horizon.
Stroke horizon_cap_stroke() {
  Stroke cap = solid_stroke(chart_colors::kMutedText, 1.2);
  cap.dash = {3.0, 2.0};
  return cap;
}

PathShape diamond(Point c, double r, Color fill, Stroke stroke) {
  PathShape p;
  p.points = {{c.x, c.y - r}, {c.x + r, c.y}, {c.x, c.y + r}, {c.x - r, c.y}};
  p.closed = true;
  p.fill = fill;
  p.stroke = std::move(stroke);
  return p;
}

// The key to the glyphs of a box (median line, mean diamond, outlier circle): one row in a
// top corner of the plot, the one that hides less of the boxes.
void draw_key(const BoxplotSpec& spec, const std::vector<BoxStats>& stats, const CategoryAxes& axes,
              const ChartStyle& style, const FontSet& fonts, DrawList* out) {
  struct Entry {
    int kind;  // 0 median, 1 mean, 2 outlier, 3 the horizon's cap
    std::string label;
  };
  std::vector<Entry> entries{{0, "median"}};
  if (spec.show_mean) entries.push_back({1, "mean"});
  entries.push_back({2, "outlier (beyond 1.5 IQR)"});
  if (spec.whisker_iqr != 1.5) entries.back().label = "outlier";
  if (std::any_of(spec.boxes.begin(), spec.boxes.end(),
                  [](const BoxSeries& b) { return b.at_horizon > 0; })) {
    entries.push_back({3, "cut off at the horizon"});
  }

  const double swatch = 14.0, pad = 5.0, spacing = 12.0;
  double width = 2.0 * pad;
  for (const Entry& e : entries) {
    width += swatch + style.gap + fonts.regular->text_width(e.label, style.note_size) + spacing;
  }
  width -= spacing;
  const double height = 2.0 * pad + fonts.regular->cap_height(style.note_size) + 4.0;
  const double inset = 6.0;

  // Overlap of a key at `r` with the boxes' extents (whisker to whisker, outliers included).
  const auto overlap = [&](const Rect& r) {
    double area = 0.0;
    for (size_t i = 0; i < stats.size(); ++i) {
      if (stats[i].n == 0) continue;
      const double x = axes.x_of(static_cast<int>(i)), half = 0.25 * axes.slot_width();
      const double x0 = std::max(r.x, x - half), x1 = std::min(r.right(), x + half);
      const double y0 = std::max(r.y, axes.y_of(stats[i].max));
      const double y1 = std::min(r.bottom(), axes.y_of(stats[i].min));
      if (x1 > x0 && y1 > y0) area += (x1 - x0) * (y1 - y0);
    }
    return area;
  };
  const Rect right{axes.plot.right() - inset - width, axes.plot.y + inset, width, height};
  const Rect left{axes.plot.x + inset, axes.plot.y + inset, width, height};
  const Rect box = overlap(left) < overlap(right) ? left : right;

  out->add(RectShape{box, Color{255, 255, 255, 235}, solid_stroke(chart_colors::kGrid, 0.8), true});
  double x = box.x + pad;
  const double y = box.y + 0.5 * box.height;
  for (const Entry& e : entries) {
    const Point c{x + 0.5 * swatch, y};
    if (e.kind == 0) {
      out->add(line_shape({x, y}, {x + swatch, y}, solid_stroke(chart_colors::kMedian, 1.8)));
    } else if (e.kind == 1) {
      out->add(
          diamond(c, 3.2, Color{255, 255, 255, 255}, solid_stroke(chart_colors::kMedian, 0.9)));
    } else if (e.kind == 2) {
      out->add(CircleShape{c, 2.3, Color{255, 255, 255, 255},
                           solid_stroke(chart_colors::kMutedText, 0.9)});
    } else {
      out->add(line_shape({x, y}, {x + swatch, y}, horizon_cap_stroke()));
    }
    TextShape t;
    t.text = e.label;
    t.position = {x + swatch + style.gap, y};
    t.size = style.note_size;
    t.valign = VAlign::kMiddle;
    t.color = chart_colors::kMutedText;
    x += swatch + style.gap + fonts.regular->text_width(e.label, style.note_size) + spacing;
    out->add(std::move(t));
  }
}

}  // namespace

DrawList build_boxplot(const BoxplotSpec& spec, const FontSet& fonts, const ChartStyle& style) {
  const std::vector<BoxStats> stats = boxplot_stats(spec);

  CategoryAxesSpec frame;
  frame.title = spec.title;
  frame.x_label = spec.x_label;
  frame.y_label = spec.y_label;
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  for (size_t i = 0; i < spec.boxes.size(); ++i) {
    std::vector<std::string> lines{spec.boxes[i].label};
    if (spec.show_counts) lines.push_back("n = " + std::to_string(stats[i].n));
    if (spec.boxes[i].at_horizon > 0) {
      lines.push_back(std::to_string(spec.boxes[i].at_horizon) + " at horizon");
    }
    frame.category_lines.push_back(std::move(lines));
    if (stats[i].n > 0) {
      lo = std::min(lo, stats[i].min);
      hi = std::max(hi, stats[i].max);
    }
  }
  if (!(lo <= hi)) lo = hi = 0.0;  // no data at all: an empty frame
  frame.y_data_lo = lo;
  frame.y_data_hi = hi;

  DrawList list;
  list.width = spec.width_in * 72.0;
  list.height = spec.height_in * 72.0;
  const CategoryAxes axes = layout_category_axes(frame, style, fonts, list.width, list.height);
  draw_axes_grid(axes, style, &list);

  list.add(PushClip{axes.plot});
  const double box_half = 0.25 * axes.slot_width();  // boxes half a slot wide, as matplotlib
  const double cap_half = 0.5 * box_half;
  for (size_t i = 0; i < spec.boxes.size(); ++i) {
    const BoxStats& s = stats[i];
    if (s.n == 0) continue;
    const Color color = spec.boxes[i].color;
    const Color edge = edge_color(color);
    const double x = axes.x_of(static_cast<int>(i));
    const Stroke whisker = solid_stroke(edge, 1.0);

    // Whiskers and their caps first, so the box covers the whisker's end.
    const double y_q1 = axes.y_of(s.q1), y_q3 = axes.y_of(s.q3);
    const double y_lo = axes.y_of(s.whisker_low), y_hi = axes.y_of(s.whisker_high);
    list.add(line_shape({x, y_q1}, {x, y_lo}, whisker, true));
    list.add(line_shape({x, y_q3}, {x, y_hi}, whisker, true));
    list.add(line_shape({x - cap_half, y_lo}, {x + cap_half, y_lo}, whisker, true));
    list.add(line_shape({x - cap_half, y_hi}, {x + cap_half, y_hi}, whisker, true));

    RectShape box;
    box.rect = Rect{x - box_half, y_q3, 2.0 * box_half, y_q1 - y_q3};
    box.fill = lighten(color, 0.55);
    box.stroke = solid_stroke(edge, 1.1);
    box.snap = true;
    list.add(box);

    const double y_median = axes.y_of(s.median);
    list.add(line_shape({x - box_half, y_median}, {x + box_half, y_median},
                        solid_stroke(chart_colors::kMedian, 1.8), true));

    for (double v : s.outliers) {
      CircleShape dot;
      dot.center = {x, axes.y_of(v)};
      dot.radius = 2.3;
      dot.fill = Color{255, 255, 255, 255};
      dot.stroke = solid_stroke(edge, 0.9);
      list.add(dot);
    }
    if (spec.show_mean) {
      list.add(diamond({x, axes.y_of(s.mean)}, 3.2, Color{255, 255, 255, 255},
                       solid_stroke(chart_colors::kMedian, 0.9)));
    }
    if (spec.boxes[i].at_horizon > 0) {
      // A dashed cap where the box's values stop: trips cut off by the horizon pile up there.
      const double y_cap = axes.y_of(s.max);
      list.add(line_shape({x - 1.4 * box_half, y_cap}, {x + 1.4 * box_half, y_cap},
                          horizon_cap_stroke(), true));
    }
  }
  list.add(PopClip{});

  draw_axes_frame(axes, frame, style, fonts, &list);
  if (spec.show_key) draw_key(spec, stats, axes, style, fonts, &list);
  return list;
}

}  // namespace loopscope
