#include "render/scene/hud.h"

#include <algorithm>
#include <cstdio>
#include <string>

#include "render/scene/scene_draw_list.h"

namespace loopscope {

namespace {

constexpr double kTopBar = 22.0;  // style units
constexpr double kLegendBar = 20.0;
constexpr double kPad = 8.0;

TextShape hud_text(std::string s, Point at, double size, Color color, HAlign h,
                   FontWeight weight = FontWeight::kRegular) {
  return text_shape(std::move(s), at, size, color, h, VAlign::kMiddle, weight);
}

double width_of(const FontSet& fonts, const TextShape& t) { return measure_text(fonts, t).width(); }

struct LegendEntry {
  int symbol;  // 0 vehicle, 1 obstacle, 2 cleared, 3 trail, 4 route, 5 memory
  const char* label;
};

void append_symbol(int symbol, Rect box, const SceneStyle& style, DrawList* out) {
  const Point c{box.x + 0.5 * box.width, box.y + 0.5 * box.height};
  const double r = std::min(style.u(style.obstacle_radius), 0.45 * box.height);
  switch (symbol) {
    case 0:
      out->add(vehicle_arrow(
          c, 0.0, style.u(style.vehicle_length), style.u(style.vehicle_width), vehicle_color(0),
          solid_stroke(style.vehicle_edge, style.u(style.vehicle_edge_width), true)));
      break;
    case 1:
      append_obstacle(c, r, style, out);
      break;
    case 2: {
      CircleShape s;
      s.center = c;
      s.radius = r;
      s.stroke = solid_stroke(style.cleared_obstacle, style.u(style.cleared_width));
      out->add(s);
      break;
    }
    case 3: {  // a trail fading from old (left) to new (right)
      const int pieces = 4;
      for (int k = 0; k < pieces; ++k) {
        const double x0 = box.x + box.width * k / pieces, x1 = box.x + box.width * (k + 1) / pieces;
        const double fade = 1.0 - (k + 0.5) / pieces;
        out->add(line_shape({x0, c.y}, {x1, c.y},
                            solid_stroke(lighten(vehicle_color(0), fade * style.trail_oldest),
                                         style.u(style.trail_width), true)));
      }
      break;
    }
    case 4: {
      Stroke s = solid_stroke(vehicle_color(0), style.u(style.route_width), true);
      for (double d : style.route_dash) s.dash.push_back(style.u(d));
      out->add(line_shape({box.x, c.y}, {box.right(), c.y}, s));
      break;
    }
    case 5: {
      CircleShape s;
      s.center = c;
      s.radius = std::min(style.u(style.memory_radius), 0.48 * box.height);
      s.stroke = solid_stroke(vehicle_color(0), style.u(style.memory_width));
      out->add(s);
      CircleShape n;
      n.center = c;
      n.radius = style.u(style.node_radius);
      n.fill = style.node;
      out->add(n);
      break;
    }
    default:
      break;
  }
}

}  // namespace

FrameLayout frame_layout(double width, double height, const SceneStyle& style, bool hud) {
  FrameLayout l;
  if (!hud) {
    l.map = {0, 0, width, height};
    return l;
  }
  const double top = std::min(style.u(kTopBar), 0.2 * height);
  const double bottom = std::min(style.u(kLegendBar), 0.2 * height);
  l.top_bar = {0, 0, width, top};
  l.legend_bar = {0, height - bottom, width, bottom};
  l.map = {0, top, width, std::max(1.0, height - top - bottom)};
  return l;
}

std::string hud_clock_text(const SceneHud& hud) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "t = %.1f s", hud.t_s);
  return buf;
}

std::string hud_config_text(const SceneHud& hud) {
  return "Config " + std::to_string(hud.config_id) + " \u00B7 " + hud.config_name;
}

std::string hud_counters_text(const SceneHud& hud) {
  const TimelineCounters& c = hud.counters;
  return "finished " + std::to_string(c.finished) + "/" + std::to_string(hud.vehicle_count) +
         " \u00B7 blocked " + std::to_string(c.blocked) + " \u00B7 recalculations " +
         std::to_string(c.recalculations);
}

void append_hud(const Scene& scene, const FrameLayout& layout, const SceneStyle& style,
                const FontSet& fonts, DrawList* shapes, DrawList* text, bool legend) {
  if (layout.top_bar.height <= 0) return;
  const double pad = style.u(kPad);

  // Top bar: clock left, configuration centred, counters right.
  RectShape panel;
  panel.rect = layout.top_bar;
  panel.fill = style.hud_panel;
  shapes->add(panel);
  shapes->add(line_shape({0, layout.top_bar.bottom()},
                         {layout.top_bar.width, layout.top_bar.bottom()},
                         solid_stroke(style.hud_rule, style.u(0.6))));
  const double mid_y = layout.top_bar.y + 0.5 * layout.top_bar.height;
  TextShape clock = hud_text(hud_clock_text(scene.hud), {pad, mid_y}, style.u(style.hud_size),
                             style.hud_text, HAlign::kLeft, FontWeight::kBold);
  TextShape config = hud_text(hud_config_text(scene.hud), {0.5 * layout.top_bar.width, mid_y},
                              style.u(style.hud_size), style.hud_text, HAlign::kCenter);
  TextShape counters = hud_text(hud_counters_text(scene.hud), {layout.top_bar.width - pad, mid_y},
                                style.u(style.hud_small_size), style.hud_muted, HAlign::kRight);
  // The centred text must clear both sides: shrink all three together if it cannot.
  const double half_center = 0.5 * width_of(fonts, config);
  const double need = 2.0 * std::max(width_of(fonts, clock), width_of(fonts, counters)) +
                      2.0 * half_center + 4.0 * pad;
  const double shrink = std::clamp(layout.top_bar.width / need, 0.6, 1.0);
  for (TextShape* t : {&clock, &config, &counters}) {
    t->size *= shrink;
    text->add(*t);
  }
  if (!legend) return;

  // Legend: symbol, label, symbol, label, ... centred in the bottom bar.
  std::vector<LegendEntry> entries = {{0, "vehicle"}, {1, "obstacle"}, {2, "cleared obstacle"}};
  if (scene.trail_s > 0 && scene.fade_trails) entries.push_back({3, "trail"});
  if (!scene.routes.empty()) entries.push_back({4, "planned route"});
  if (!scene.memories.empty()) entries.push_back({5, "remembered obstacles"});
  const Rect bar = layout.legend_bar;
  shapes->add([&] {
    RectShape r;
    r.rect = bar;
    r.fill = style.hud_panel;
    return r;
  }());
  shapes->add(
      line_shape({0, bar.y}, {bar.width, bar.y}, solid_stroke(style.hud_rule, style.u(0.6))));
  double size = style.u(style.hud_small_size);
  double symbol_w = style.u(18.0), gap = style.u(4.0), spacing = style.u(14.0);
  double total = 0.0;
  std::vector<double> widths;
  for (const LegendEntry& e : entries) {
    widths.push_back(width_of(fonts, hud_text(e.label, {}, size, style.hud_text, HAlign::kLeft)));
    total += symbol_w + gap + widths.back() + spacing;
  }
  total -= spacing;
  const double fit = std::clamp((bar.width - 2.0 * pad) / total, 0.6, 1.0);
  size *= fit;
  symbol_w *= fit;
  gap *= fit;
  spacing *= fit;
  double x = 0.5 * (bar.width - total * fit);
  const double cy = bar.y + 0.5 * bar.height;
  const double symbol_h = 0.8 * bar.height;
  for (size_t k = 0; k < entries.size(); ++k) {
    append_symbol(entries[k].symbol, {x, cy - 0.5 * symbol_h, symbol_w, symbol_h}, style, shapes);
    x += symbol_w + gap;
    text->add(hud_text(entries[k].label, {x, cy}, size, style.hud_text, HAlign::kLeft));
    x += widths[k] * fit + spacing;
  }
}

}  // namespace loopscope
