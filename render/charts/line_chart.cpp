#include "render/charts/line_chart.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "render/charts/category_axes.h"
#include "render/draw/palette.h"

namespace loopscope {

MarkerShape series_marker(int k) {
  static constexpr std::array<MarkerShape, 4> kMarkers = {
      MarkerShape::kCircle, MarkerShape::kSquare, MarkerShape::kTriangle, MarkerShape::kDiamond};
  return kMarkers[static_cast<size_t>(k) % kMarkers.size()];
}

namespace {

constexpr double kLineWidth = 1.8;
constexpr double kMarkerRadius = 3.6;
const Color kWhite{255, 255, 255, 255};

void add_marker(MarkerShape shape, Point c, Color color, DrawList* out) {
  const Stroke edge = solid_stroke(kWhite, 0.9);
  const double r = kMarkerRadius;
  if (shape == MarkerShape::kCircle) {
    out->add(CircleShape{c, r, color, edge});
    return;
  }
  PathShape p;
  p.closed = true;
  p.fill = color;
  p.stroke = edge;
  switch (shape) {
    case MarkerShape::kSquare: {
      const double h = 0.88 * r;  // about the circle's area
      p.points = {{c.x - h, c.y - h}, {c.x + h, c.y - h}, {c.x + h, c.y + h}, {c.x - h, c.y + h}};
      break;
    }
    case MarkerShape::kTriangle: {
      const double h = 1.2 * r;
      p.points = {
          {c.x, c.y - h}, {c.x + 0.866 * h, c.y + 0.5 * h}, {c.x - 0.866 * h, c.y + 0.5 * h}};
      break;
    }
    default: {
      const double h = 1.2 * r;
      p.points = {{c.x, c.y - h}, {c.x + h, c.y}, {c.x, c.y + h}, {c.x - h, c.y}};
      break;
    }
  }
  out->add(std::move(p));
}

bool finite(double v) { return std::isfinite(v); }

// Series k's sideways shift when the chart dodges: the series spread over a tenth of a slot
// each side of the tick, at most 6 points apart.
double dodge_offset(const LineChartSpec& spec, const CategoryAxes& axes, size_t k) {
  const size_t n = spec.series.size();
  if (!spec.dodge || n < 2) return 0.0;
  const double step = std::min(6.0, 0.2 * axes.slot_width() / static_cast<double>(n - 1));
  return (static_cast<double>(k) - 0.5 * static_cast<double>(n - 1)) * step;
}

// The runs of consecutive finite points of a series, as page points, shifted by `dx`.
std::vector<std::vector<Point>> segments_of(const LineSeries& s, const CategoryAxes& axes,
                                            double dx = 0.0) {
  std::vector<std::vector<Point>> runs(1);
  for (size_t i = 0; i < s.y.size(); ++i) {
    if (!finite(s.y[i])) {
      if (!runs.back().empty()) runs.emplace_back();
      continue;
    }
    runs.back().push_back({axes.x_of(static_cast<int>(i)) + dx, axes.y_of(s.y[i])});
  }
  if (runs.back().empty()) runs.pop_back();
  return runs;
}

// The band lo..hi between consecutive categories where both ends have one, as polygons.
std::vector<std::vector<Point>> bands_of(const LineSeries& s, const CategoryAxes& axes) {
  std::vector<std::vector<Point>> polygons;
  std::vector<size_t> run;
  const auto flush = [&] {
    if (run.size() >= 2) {
      std::vector<Point> poly;
      for (size_t i : run) poly.push_back({axes.x_of(static_cast<int>(i)), axes.y_of(s.hi[i])});
      for (auto it = run.rbegin(); it != run.rend(); ++it) {
        poly.push_back({axes.x_of(static_cast<int>(*it)), axes.y_of(s.lo[*it])});
      }
      polygons.push_back(std::move(poly));
    }
    run.clear();
  };
  for (size_t i = 0; i < s.lo.size() && i < s.hi.size(); ++i) {
    if (finite(s.lo[i]) && finite(s.hi[i])) {
      run.push_back(i);
    } else {
      flush();
    }
  }
  flush();
  return polygons;
}

struct LegendLayout {
  double width = 0.0, height = 0.0, row = 0.0, swatch = 22.0, pad = 6.0;
};

LegendLayout measure_legend(const LineChartSpec& spec, const ChartStyle& style,
                            const FontSet& fonts) {
  LegendLayout l;
  l.row = style.tick_size * 1.55;
  double widest = 0.0;
  for (const LineSeries& s : spec.series) {
    widest = std::max(widest, fonts.regular->text_width(s.label, style.tick_size));
  }
  l.width = 2.0 * l.pad + l.swatch + style.gap + widest;
  l.height = 2.0 * l.pad + l.row * static_cast<double>(spec.series.size()) - 0.3 * style.tick_size;
  return l;
}

Rect legend_rect(LegendPlace place, const LegendLayout& l, const Rect& plot, double inset) {
  const bool left = place == LegendPlace::kTopLeft || place == LegendPlace::kBottomLeft;
  const bool top = place == LegendPlace::kTopLeft || place == LegendPlace::kTopRight;
  return Rect{left ? plot.x + inset : plot.right() - inset - l.width,
              top ? plot.y + inset : plot.bottom() - inset - l.height, l.width, l.height};
}

bool inside(const Rect& r, Point p, double margin) {
  return p.x >= r.x - margin && p.x <= r.right() + margin && p.y >= r.y - margin &&
         p.y <= r.bottom() + margin;
}

// How much of the data a legend at `r` would hide: points of lines (sampled along each
// segment) and band corners inside it.
int legend_overlap(const Rect& r, const LineChartSpec& spec, const CategoryAxes& axes) {
  int hits = 0;
  for (size_t k = 0; k < spec.series.size(); ++k) {
    const LineSeries& s = spec.series[k];
    for (const auto& run : segments_of(s, axes, dodge_offset(spec, axes, k))) {
      for (size_t i = 0; i < run.size(); ++i) {
        if (inside(r, run[i], kMarkerRadius)) ++hits;
        if (i + 1 == run.size()) break;
        for (int step = 1; step < 16; ++step) {
          const double t = step / 16.0;
          const Point q{run[i].x + t * (run[i + 1].x - run[i].x),
                        run[i].y + t * (run[i + 1].y - run[i].y)};
          if (inside(r, q, 0.5 * kLineWidth)) ++hits;
        }
      }
    }
    if (spec.ci != CiStyle::kNone) {
      for (const auto& poly : bands_of(s, axes)) {
        for (const Point& q : poly) hits += inside(r, q, 0.0) ? 1 : 0;
      }
    }
  }
  return hits;
}

// Error bars: lo..hi at each category with caps, shifted as the series' points are.
void add_error_bars(const LineSeries& s, const CategoryAxes& axes, double dx, DrawList* out) {
  const Stroke stroke = solid_stroke(s.color, 1.2);
  const double cap = 3.0;
  for (size_t i = 0; i < s.lo.size() && i < s.hi.size(); ++i) {
    if (!finite(s.lo[i]) || !finite(s.hi[i])) continue;
    const double x = axes.x_of(static_cast<int>(i)) + dx;
    const double y0 = axes.y_of(s.lo[i]), y1 = axes.y_of(s.hi[i]);
    out->add(line_shape({x, y0}, {x, y1}, stroke));
    out->add(line_shape({x - cap, y0}, {x + cap, y0}, stroke));
    out->add(line_shape({x - cap, y1}, {x + cap, y1}, stroke));
  }
}

void draw_legend(const LineChartSpec& spec, const ChartStyle& style, const FontSet& fonts,
                 const CategoryAxes& axes, DrawList* out) {
  if (spec.legend == LegendPlace::kNone || spec.series.empty()) return;
  const LegendLayout l = measure_legend(spec, style, fonts);
  const double inset = 8.0;
  LegendPlace place = spec.legend;
  if (place == LegendPlace::kBest) {
    // The first corner hiding the least data, in the paper's preference (top left first).
    int best = std::numeric_limits<int>::max();
    for (LegendPlace candidate : {LegendPlace::kTopLeft, LegendPlace::kTopRight,
                                  LegendPlace::kBottomRight, LegendPlace::kBottomLeft}) {
      const int hits = legend_overlap(legend_rect(candidate, l, axes.plot, inset), spec, axes);
      if (hits < best) {
        best = hits;
        place = candidate;
      }
    }
  }
  const Rect box = legend_rect(place, l, axes.plot, inset);
  out->add(RectShape{box, Color{255, 255, 255, 235}, solid_stroke(chart_colors::kGrid, 0.8), true});
  for (size_t k = 0; k < spec.series.size(); ++k) {
    const LineSeries& s = spec.series[k];
    const double y =
        box.y + l.pad + l.row * (static_cast<double>(k) + 0.5) - 0.15 * style.tick_size;
    const double x0 = box.x + l.pad;
    out->add(line_shape({x0, y}, {x0 + l.swatch, y}, solid_stroke(s.color, kLineWidth)));
    add_marker(s.marker, {x0 + 0.5 * l.swatch, y}, s.color, out);
    TextShape t;
    t.text = s.label;
    t.position = {x0 + l.swatch + style.gap, y};
    t.size = style.tick_size;
    t.valign = VAlign::kMiddle;
    t.color = chart_colors::kText;
    out->add(std::move(t));
  }
}

}  // namespace

bool intervals_overlap(const LineChartSpec& spec) {
  for (size_t a = 0; a < spec.series.size(); ++a) {
    for (size_t b = a + 1; b < spec.series.size(); ++b) {
      const LineSeries &p = spec.series[a], &q = spec.series[b];
      for (size_t i = 0; i < p.lo.size() && i < p.hi.size() && i < q.lo.size() && i < q.hi.size();
           ++i) {
        if (!finite(p.lo[i]) || !finite(p.hi[i]) || !finite(q.lo[i]) || !finite(q.hi[i])) continue;
        if (p.lo[i] <= q.hi[i] && q.lo[i] <= p.hi[i]) return true;
      }
    }
  }
  return false;
}

DrawList build_line_chart(const LineChartSpec& spec, const FontSet& fonts,
                          const ChartStyle& style) {
  CategoryAxesSpec frame;
  frame.title = spec.title;
  frame.x_label = spec.x_label;
  frame.y_label = spec.y_label;
  frame.category_lines = spec.categories;
  double lo = std::numeric_limits<double>::infinity();
  double hi = -lo;
  const auto widen = [&](const std::vector<double>& values, double floor) {
    for (double v : values) {
      if (finite(v)) {
        lo = std::min(lo, std::max(v, floor));
        hi = std::max(hi, v);
      }
    }
  };
  for (const LineSeries& s : spec.series) widen(s.y, -std::numeric_limits<double>::infinity());
  // A band of a quantity that is never negative (times, counts) may reach below zero (a t
  // interval over few trials); the axis still starts at zero and the band is clipped there.
  const double band_floor = lo >= 0.0 ? 0.0 : -std::numeric_limits<double>::infinity();
  if (spec.ci != CiStyle::kNone) {
    for (const LineSeries& s : spec.series) {
      widen(s.lo, band_floor);
      widen(s.hi, band_floor);
    }
  }
  if (!(lo <= hi)) lo = hi = 0.0;
  frame.y_data_lo = lo;
  frame.y_data_hi = hi;

  DrawList list;
  list.width = spec.width_in * 72.0;
  list.height = spec.height_in * 72.0;
  const CategoryAxes axes = layout_category_axes(frame, style, fonts, list.width, list.height);
  draw_axes_grid(axes, style, &list);

  list.add(PushClip{axes.plot});
  if (spec.ci == CiStyle::kBands) {
    for (const LineSeries& s : spec.series) {
      for (auto& poly : bands_of(s, axes)) {
        PathShape band;
        band.points = std::move(poly);
        band.closed = true;
        band.fill = s.color.with_alpha(46);
        list.add(std::move(band));
      }
    }
  }
  if (spec.ci == CiStyle::kBars) {
    for (size_t k = 0; k < spec.series.size(); ++k) {
      add_error_bars(spec.series[k], axes, dodge_offset(spec, axes, k), &list);
    }
  }
  for (size_t k = 0; k < spec.series.size(); ++k) {
    for (auto& run : segments_of(spec.series[k], axes, dodge_offset(spec, axes, k))) {
      PathShape line;
      line.points = std::move(run);
      line.stroke = solid_stroke(spec.series[k].color, kLineWidth, true);
      list.add(std::move(line));
    }
  }
  list.add(PopClip{});
  // Markers over every line, unclipped so a point on the frame shows whole. Lines are drawn
  // in series order, so the first series' line is the one others hide: markers go in
  // reverse, and the hidden line's markers end up on top.
  for (size_t k = spec.series.size(); k-- > 0;) {
    const LineSeries& s = spec.series[k];
    for (const auto& run : segments_of(s, axes, dodge_offset(spec, axes, k))) {
      for (const Point& p : run) add_marker(s.marker, p, s.color, &list);
    }
  }

  draw_axes_frame(axes, frame, style, fonts, &list);
  draw_legend(spec, style, fonts, axes, &list);
  return list;
}

}  // namespace loopscope
