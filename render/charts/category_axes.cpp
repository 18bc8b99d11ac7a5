#include "render/charts/category_axes.h"

#include <algorithm>
#include <cmath>

#include "render/draw/palette.h"

namespace loopscope {

namespace {

TextShape text(std::string s, Point at, double size, HAlign h, VAlign v, Color color,
               FontWeight weight = FontWeight::kRegular) {
  return text_shape(std::move(s), at, size, color, h, v, weight);
}

double line_size(const ChartStyle& style, size_t k) {
  return k == 0 ? style.tick_size : style.note_size;
}

// A stack of category label lines: the capitals' top of each line below the first (at 0),
// and the height of the whole stack down to the last line's descenders.
struct LineStack {
  std::vector<double> tops;
  double height = 0.0;
};

LineStack stack_lines(size_t count, const ChartStyle& style, const Font& font) {
  LineStack s;
  double y = 0.0;
  for (size_t k = 0; k < count; ++k) {
    const double size = line_size(style, k);
    if (k > 0) y += 0.45 * size;  // room for the previous line's descenders, and air
    s.tops.push_back(y);
    y += font.cap_height(size);
    s.height = y - font.descent(size);
  }
  return s;
}

double tallest_stack(const CategoryAxesSpec& spec, const ChartStyle& style, const Font& font) {
  double h = 0.0;
  for (const auto& lines : spec.category_lines) {
    h = std::max(h, stack_lines(lines.size(), style, font).height);
  }
  return h;
}

}  // namespace

CategoryAxes layout_category_axes(const CategoryAxesSpec& spec, const ChartStyle& style,
                                  const FontSet& fonts, double page_width, double page_height) {
  const Font& regular = *fonts.regular;
  const Font& bold = *fonts.bold;
  CategoryAxes axes;
  axes.categories = static_cast<int>(spec.category_lines.size());

  double lo = std::min(spec.y_data_lo, spec.y_data_hi);
  double hi = std::max(spec.y_data_lo, spec.y_data_hi);
  if (spec.y_from_zero && lo >= 0.0) lo = 0.0;
  // Headroom, so the highest point (often an outlier) does not sit on the frame.
  hi += style.top_padding * (hi - lo);
  axes.y = nice_ticks(lo, hi, style.y_ticks);

  // Left: the rotated y title, then the widest tick label, then the ticks.
  double left = style.margin;
  if (!spec.y_label.empty()) {
    left += regular.cap_height(style.label_size) - regular.descent(style.label_size) + style.gap;
  }
  double widest = 0.0;
  for (double v : axes.y.values) {
    widest = std::max(widest, regular.text_width(format_tick(v, axes.y.decimals), style.tick_size));
  }
  left += widest + style.gap + style.tick_length;

  // Top: the title, then room for half the top tick label.
  double top = style.margin + 0.5 * regular.cap_height(style.tick_size);
  if (!spec.title.empty()) {
    top = style.margin + bold.cap_height(style.title_size) - bold.descent(style.title_size) +
          2.0 * style.gap;
  }

  // Bottom: ticks, the stacks of category lines, the x title.
  double bottom =
      style.margin + style.tick_length + style.gap + tallest_stack(spec, style, regular);
  if (!spec.x_label.empty()) {
    bottom += style.gap + regular.cap_height(style.label_size) - regular.descent(style.label_size);
  }

  const double right = 1.5 * style.margin;
  axes.plot = Rect{left, top, std::max(1.0, page_width - left - right),
                   std::max(1.0, page_height - top - bottom)};
  return axes;
}

void draw_axes_grid(const CategoryAxes& axes, const ChartStyle& style, DrawList* out) {
  const Stroke grid = solid_stroke(chart_colors::kGrid, style.grid_width);
  for (double v : axes.y.values) {
    if (v == axes.y.lo) continue;  // the x axis line covers it
    const double y = axes.y_of(v);
    out->add(line_shape({axes.plot.x, y}, {axes.plot.right(), y}, grid, true));
  }
}

void draw_axes_frame(const CategoryAxes& axes, const CategoryAxesSpec& spec,
                     const ChartStyle& style, const FontSet& fonts, DrawList* out) {
  const Rect& p = axes.plot;
  const Stroke axis = solid_stroke(chart_colors::kAxis, style.axis_width);
  out->add(line_shape({p.x, p.y}, {p.x, p.bottom()}, axis, true));
  out->add(line_shape({p.x, p.bottom()}, {p.right(), p.bottom()}, axis, true));

  for (double v : axes.y.values) {
    const double y = axes.y_of(v);
    out->add(line_shape({p.x - style.tick_length, y}, {p.x, y}, axis, true));
    out->add(text(format_tick(v, axes.y.decimals), {p.x - style.tick_length - style.gap, y},
                  style.tick_size, HAlign::kRight, VAlign::kMiddle, chart_colors::kText));
  }

  // Category ticks and their stacked labels.
  const double labels_top = p.bottom() + style.tick_length + style.gap;
  for (int i = 0; i < axes.categories; ++i) {
    const double x = axes.x_of(i);
    out->add(line_shape({x, p.bottom()}, {x, p.bottom() + style.tick_length}, axis, true));
    const auto& lines = spec.category_lines[static_cast<size_t>(i)];
    const LineStack stack = stack_lines(lines.size(), style, *fonts.regular);
    for (size_t k = 0; k < lines.size(); ++k) {
      out->add(text(lines[k], {x, labels_top + stack.tops[k]}, line_size(style, k), HAlign::kCenter,
                    VAlign::kTop, k == 0 ? chart_colors::kText : chart_colors::kMutedText));
    }
  }

  if (!spec.x_label.empty()) {
    const double y = labels_top + tallest_stack(spec, style, *fonts.regular) + style.gap;
    out->add(text(spec.x_label, {p.x + 0.5 * p.width, y}, style.label_size, HAlign::kCenter,
                  VAlign::kTop, chart_colors::kText));
  }
  if (!spec.y_label.empty()) {
    TextShape t = text(spec.y_label, {style.margin, p.y + 0.5 * p.height}, style.label_size,
                       HAlign::kCenter, VAlign::kTop, chart_colors::kText);
    t.rotation_deg = 90.0;
    out->add(std::move(t));
  }
  if (!spec.title.empty()) {
    out->add(text(spec.title, {p.x + 0.5 * p.width, style.margin}, style.title_size,
                  HAlign::kCenter, VAlign::kTop, chart_colors::kText, FontWeight::kBold));
  }
}

}  // namespace loopscope
