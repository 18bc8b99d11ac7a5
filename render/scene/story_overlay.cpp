#include "render/scene/story_overlay.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>

#include "render/draw/palette.h"
#include "render/scene/scene_draw_list.h"

namespace loopscope {

namespace {

constexpr double kStrip = 18.0;  // style units: the timeline strip's height
constexpr double kPad = 8.0;
constexpr Color kPanel{22, 27, 34, 215};  // the caption's dark, translucent lower third
constexpr Color kPanelText = Color::rgb(0xFFFFFF);
constexpr Color kStripBar = Color::rgb(0xDDE1E6);
constexpr Color kPlayhead = Color::rgb(0x1F2933);

RectShape filled(Rect r, Color fill) {
  RectShape s;
  s.rect = r;
  s.fill = fill;
  return s;
}

CircleShape ring(Point c, double radius, Color color, double width) {
  CircleShape s;
  s.center = c;
  s.radius = radius;
  s.stroke = solid_stroke(color, width);
  return s;
}

// A darker tone of `c` for text on white.
Color deepen(Color c) {
  const auto d = [](uint8_t v) { return static_cast<uint8_t>(std::lround(v * 0.7)); };
  return Color{d(c.r), d(c.g), d(c.b), 255};
}

// `size` shrunk (to 60% at least) so that `s` fits in `room` points.
double fitted(const FontSet& fonts, const std::string& s, double size, double room,
              FontWeight weight = FontWeight::kRegular) {
  const double w = fonts.get(weight).text_width(s, size);
  return w > room && w > 0 ? std::max(0.6 * size, size * room / w) : size;
}

Point node_on_page(const Scene& scene, const Camera& camera, int node) {
  const Point w = scene.nodes[static_cast<size_t>(node)];
  return camera.to_page(w.x, w.y);
}

const SceneVehicle* followed(const FrameStory& story, const Scene& scene) {
  for (const SceneVehicle& v : scene.vehicles) {
    if (v.id == story.vehicle) return &v;
  }
  return nullptr;
}

void append_flashes(const FrameStory& story, const Scene& scene, const Camera& camera,
                    const SceneStyle& style, DrawList* shapes) {
  const double r = style.u(style.obstacle_radius);
  for (const FrameStory::Encounter& e : story.encounters) {
    const double age = scene.t_s - e.t;
    if (age < 0 || age >= story.flash_s || story.flash_s <= 0) continue;
    const double p = age / story.flash_s;  // 0 at the encounter, 1 when it has faded
    const auto alpha = static_cast<uint8_t>(std::lround(230.0 * (1.0 - p)));
    const Point c = node_on_page(scene, camera, e.node);
    shapes->add(ring(c, r * (1.3 + 1.9 * p), style.obstacle.with_alpha(alpha), style.u(2.6)));
    shapes->add(ring(c, r * (1.1 + 0.9 * p), style.obstacle.with_alpha(alpha), style.u(1.4)));
  }
}

// What its latest recalculation excluded: each node crossed out in its colour.
void append_exclusions(const FrameStory& story, const Scene& scene, const Camera& camera,
                       const SceneStyle& style, DrawList* shapes) {
  const FrameStory::Exclusion* latest = nullptr;
  for (const FrameStory::Exclusion& x : story.exclusions) {
    if (x.t <= scene.t_s) latest = &x;
  }
  if (!latest) return;
  const double r = style.u(style.memory_radius + 3.0), arm = 0.62 * r;
  const Stroke cross = solid_stroke(story.color, style.u(2.0), true);
  for (int node : latest->nodes) {
    const Point c = node_on_page(scene, camera, node);
    shapes->add(ring(c, r, story.color, style.u(1.3)));
    shapes->add(line_shape({c.x - arm, c.y - arm}, {c.x + arm, c.y + arm}, cross));
    shapes->add(line_shape({c.x - arm, c.y + arm}, {c.x + arm, c.y - arm}, cross));
  }
}

void append_vehicle_mark(const FrameStory& story, const Scene& scene, const Camera& camera,
                         const SceneStyle& style, const FontSet& fonts, DrawList* shapes,
                         DrawList* text) {
  const SceneVehicle* v = followed(story, scene);
  if (!v) return;
  const Point c = camera.to_page(v->x, v->y);
  const double r = style.u(style.vehicle_length) * 1.05;
  shapes->add(ring(c, r, story.color.with_alpha(150), style.u(3.2)));
  const std::string label = "vehicle " + std::to_string(story.vehicle);
  const double size = style.u(style.label_size + 1.5);
  const double w = fonts.bold->text_width(label, size);
  const Point at{c.x, c.y - r - style.u(3.0)};
  shapes->add(
      filled({at.x - 0.5 * w - style.u(2.5), at.y - size * 1.05, w + style.u(5.0), size * 1.25},
             Color{255, 255, 255, 220}));
  text->add(text_shape(label, at, size, deepen(story.color), HAlign::kCenter, VAlign::kBottom,
                       FontWeight::kBold));
}

void append_obstacle_labels(const FrameStory& story, const Scene& scene, const Camera& camera,
                            const SceneStyle& style, DrawList* text) {
  const double r = style.u(style.obstacle_radius);
  for (const auto& [node, label] : story.obstacle_labels) {
    const bool drawn =
        std::any_of(scene.obstacles.begin(), scene.obstacles.end(),
                    [node = node](const SceneObstacle& o) { return o.node == node; });
    if (!drawn) continue;
    const Point p = node_on_page(scene, camera, node);
    text->add(text_shape(label, {p.x + r + style.u(1.5), p.y - r}, style.u(style.label_size + 1.0),
                         style.obstacle_edge, HAlign::kLeft, VAlign::kBottom, FontWeight::kBold));
  }
}

void append_cycle_counter(const FrameStory& story, const Scene& scene, const Rect& map,
                          const SceneStyle& style, const FontSet& fonts, DrawList* shapes,
                          DrawList* text) {
  const int k = story_cycle_at(story, scene.t_s);
  if (k <= 0) return;
  const std::string s = "loop cycle " + std::to_string(k);
  const double size = style.u(style.hud_size);
  const double w = fonts.bold->text_width(s, size), pad = style.u(kPad);
  const Rect box{map.x + pad, map.y + pad, w + 2.0 * style.u(6.0), size * 1.9};
  shapes->add(filled(box, Color{255, 255, 255, 225}));
  RectShape edge;
  edge.rect = box;
  edge.stroke = solid_stroke(style.obstacle, style.u(1.2));
  shapes->add(edge);
  text->add(text_shape(s, {box.x + style.u(6.0), box.y + 0.5 * box.height}, size,
                       style.obstacle_edge, HAlign::kLeft, VAlign::kMiddle, FontWeight::kBold));
}

void append_caption(const FrameStory& story, const Scene& scene, const Rect& map,
                    const SceneStyle& style, const FontSet& fonts, DrawList* shapes,
                    DrawList* text) {
  const StoryCaption* c = story_caption_at(story, scene.t_s);
  if (!c) return;
  const double pad = style.u(kPad), inner = style.u(7.0);
  const double h = std::min(style.u(24.0), 0.3 * map.height);
  const Rect box{map.x + pad, map.bottom() - pad - h, std::max(1.0, map.width - 2.0 * pad), h};
  shapes->add(filled(box, kPanel));
  shapes->add(filled({box.x, box.y, style.u(3.0), box.height}, story.color));
  const double size =
      fitted(fonts, c->text, style.u(style.hud_size + 1.0), box.width - 2.0 * inner - style.u(3.0));
  text->add(text_shape(c->text, {box.x + style.u(3.0) + inner, box.y + 0.5 * box.height}, size,
                       kPanelText, HAlign::kLeft, VAlign::kMiddle));
}

// Once the followed vehicle has arrived its map would be empty: say so instead.
void append_arrival(const FrameStory& story, const TraceState& state, const Rect& map,
                    const SceneStyle& style, const FontSet& fonts, DrawList* shapes,
                    DrawList* text) {
  if (story.vehicle < 0 || story.vehicle >= static_cast<int>(state.vehicles.size())) return;
  if (state.vehicles[static_cast<size_t>(story.vehicle)].status != VehiclePhase::kFinished) return;
  shapes->add(filled(map, Color{255, 255, 255, 200}));
  const double cx = map.x + 0.5 * map.width, cy = map.y + 0.5 * map.height;
  const std::string title =
      "vehicle " + std::to_string(story.vehicle) + " " + story_outcome_text(story.outcome);
  const double room = 0.9 * map.width;
  const double big =
      fitted(fonts, title, std::min(style.u(20.0), 0.12 * map.height), room, FontWeight::kBold);
  text->add(text_shape(title, {cx, cy - 0.3 * big}, big, deepen(story.color), HAlign::kCenter,
                       VAlign::kBaseline, FontWeight::kBold));
  if (!story.arrival_note.empty()) {
    const double small = fitted(fonts, story.arrival_note, 0.62 * big, room);
    text->add(text_shape(story.arrival_note, {cx, cy + 0.5 * big}, small, style.hud_text,
                         HAlign::kCenter, VAlign::kTop));
  }
}

void append_strip(const FrameStory& story, const Scene& scene, const Rect& strip,
                  const SceneStyle& style, const FontSet& fonts, DrawList* shapes, DrawList* text) {
  if (strip.height <= 0) return;
  shapes->add(filled(strip, style.hud_panel));
  const double size = std::min(style.u(style.hud_small_size), 0.6 * strip.height);
  const std::string left = story_clock(story.window_from_s);
  const std::string right = story_clock(story.window_to_s).substr(4);  // "67.3 s"
  const double pad = style.u(kPad);
  const double lw = fonts.regular->text_width(left, size),
               rw = fonts.regular->text_width(right, size);
  const double x0 = strip.x + pad + lw + style.u(6.0), x1 = strip.right() - pad - rw - style.u(6.0);
  const double cy = strip.y + 0.5 * strip.height;
  text->add(
      text_shape(left, {strip.x + pad, cy}, size, style.hud_muted, HAlign::kLeft, VAlign::kMiddle));
  text->add(text_shape(right, {strip.right() - pad, cy}, size, style.hud_muted, HAlign::kRight,
                       VAlign::kMiddle));
  if (x1 <= x0) return;
  const double span = story.window_to_s - story.window_from_s;
  const auto x_of = [&](double t) {
    const double f = span > 0 ? std::clamp((t - story.window_from_s) / span, 0.0, 1.0) : 0.0;
    return x0 + f * (x1 - x0);
  };
  const double bar = std::max(1.0, 0.16 * strip.height);
  shapes->add(filled({x0, cy - 0.5 * bar, x1 - x0, bar}, kStripBar));
  const auto inside = [&](double t) { return t >= story.window_from_s && t <= story.window_to_s; };
  const double tick = 0.36 * strip.height;
  for (const FrameStory::Exclusion& x : story.exclusions) {
    if (!inside(x.t)) continue;
    shapes->add(line_shape({x_of(x.t), cy - tick}, {x_of(x.t), cy},
                           solid_stroke(story.color, style.u(1.6))));
  }
  for (const FrameStory::Encounter& e : story.encounters) {
    if (!inside(e.t)) continue;
    shapes->add(line_shape({x_of(e.t), cy}, {x_of(e.t), cy + tick},
                           solid_stroke(style.obstacle, style.u(1.6))));
  }
  const double px = x_of(scene.t_s);
  shapes->add(
      filled({x0, cy - 0.5 * bar, std::max(0.0, px - x0), bar}, lighten(story.color, 0.35)));
  shapes->add(line_shape({px, strip.y + 0.12 * strip.height},
                         {px, strip.bottom() - 0.12 * strip.height},
                         solid_stroke(kPlayhead, style.u(1.6), true)));
}

struct LegendItem {
  std::string label;
  std::function<void(Rect box, DrawList* out)> symbol;
};

void append_legend(const FrameStory& story, const Scene& scene, const Rect& bar,
                   const SceneStyle& style, const FontSet& fonts, DrawList* shapes,
                   DrawList* text) {
  if (bar.height <= 0) return;
  std::vector<LegendItem> items;
  const Stroke edge = solid_stroke(style.vehicle_edge, style.u(style.vehicle_edge_width), true);
  items.push_back({"vehicle " + std::to_string(story.vehicle), [&](Rect b, DrawList* o) {
                     o->add(vehicle_arrow({b.x + 0.5 * b.width, b.y + 0.5 * b.height}, 0.0,
                                          style.u(style.vehicle_length),
                                          style.u(style.vehicle_width), story.color, edge));
                   }});
  if (!story.colour_all) {
    items.push_back({"other vehicles", [&](Rect b, DrawList* o) {
                       o->add(vehicle_arrow({b.x + 0.5 * b.width, b.y + 0.5 * b.height}, 0.0,
                                            style.u(style.vehicle_length) * 0.8,
                                            style.u(style.vehicle_width) * 0.8, style.muted_vehicle,
                                            solid_stroke(lighten(style.vehicle_edge, 0.5),
                                                         style.u(style.vehicle_edge_width), true)));
                     }});
  }
  items.push_back({"obstacle", [&](Rect b, DrawList* o) {
                     append_obstacle({b.x + 0.5 * b.width, b.y + 0.5 * b.height},
                                     std::min(style.u(style.obstacle_radius), 0.45 * b.height),
                                     style, o);
                   }});
  items.push_back(
      {"planned route", [&](Rect b, DrawList* o) {
         Stroke s = solid_stroke(story.color, style.u(style.route_width), true);
         for (double d : style.route_dash) s.dash.push_back(style.u(d));
         o->add(line_shape({b.x, b.y + 0.5 * b.height}, {b.right(), b.y + 0.5 * b.height}, s));
       }});
  items.push_back({"excluded by its last recalculation", [&](Rect b, DrawList* o) {
                     const Point c{b.x + 0.5 * b.width, b.y + 0.5 * b.height};
                     const double arm = 0.3 * b.height;
                     const Stroke s = solid_stroke(story.color, style.u(1.6), true);
                     o->add(line_shape({c.x - arm, c.y - arm}, {c.x + arm, c.y + arm}, s));
                     o->add(line_shape({c.x - arm, c.y + arm}, {c.x + arm, c.y - arm}, s));
                   }});
  if (!scene.memories.empty()) {
    items.push_back({"remembered obstacles", [&](Rect b, DrawList* o) {
                       o->add(ring({b.x + 0.5 * b.width, b.y + 0.5 * b.height},
                                   std::min(style.u(style.memory_radius), 0.45 * b.height),
                                   story.color, style.u(style.memory_width)));
                     }});
  }
  shapes->add(filled(bar, style.hud_panel));
  shapes->add(
      line_shape({bar.x, bar.y}, {bar.right(), bar.y}, solid_stroke(style.hud_rule, style.u(0.6))));
  double size = style.u(style.hud_small_size);
  double symbol_w = style.u(18.0), gap = style.u(4.0), spacing = style.u(14.0);
  std::vector<double> widths;
  double total = -spacing;
  for (const LegendItem& item : items) {
    widths.push_back(fonts.regular->text_width(item.label, size));
    total += symbol_w + gap + widths.back() + spacing;
  }
  const double fit = std::clamp((bar.width - 2.0 * style.u(kPad)) / total, 0.5, 1.0);
  size *= fit;
  symbol_w *= fit;
  gap *= fit;
  spacing *= fit;
  double x = bar.x + 0.5 * (bar.width - total * fit);
  const double cy = bar.y + 0.5 * bar.height, symbol_h = 0.8 * bar.height;
  for (size_t k = 0; k < items.size(); ++k) {
    items[k].symbol({x, cy - 0.5 * symbol_h, symbol_w, symbol_h}, shapes);
    x += symbol_w + gap;
    text->add(
        text_shape(items[k].label, {x, cy}, size, style.hud_text, HAlign::kLeft, VAlign::kMiddle));
    x += widths[k] * fit + spacing;
  }
}

}  // namespace

bool loop_episode_during(const Timeline& timeline, int vehicle, double from, double to,
                         LoopEpisode* out) {
  std::vector<LoopEpisode> during;
  for (const LoopEpisode& e : find_loops(timeline)) {
    if (e.vehicle == vehicle && e.start_s <= to && e.end_s >= from) during.push_back(e);
  }
  const int k = clearest_loop_episode(during, vehicle);
  if (k < 0) return false;
  *out = during[static_cast<size_t>(k)];
  return true;
}

FrameStory make_frame_story(const Timeline& timeline, const VehicleStory& story,
                            const FrameStoryOptions& o) {
  const TraceHeader& h = timeline.header();
  FrameStory s;
  s.vehicle = o.vehicle;
  s.colour_all = o.colour_all;
  s.color = o.colour_all ? vehicle_color(o.vehicle) : kHighlightColors[0];
  const NodeNames names(h.network);  // one for the whole story (captions, labels, card)
  s.captions = story_captions(story, h, names);
  s.window_from_s = o.window_from_s;
  s.window_to_s = o.window_to_s;
  s.flash_s = o.flash_s;
  std::set<int> met;
  for (const StoryEvent& e : story.events) {
    if (e.kind == StoryKind::kBlocked) {
      s.encounters.push_back({e.t, e.node});
      met.insert(e.node);
    } else if (e.kind == StoryKind::kReroute) {
      s.exclusions.push_back({e.t, e.excluded});
    }
  }
  for (int node : met)
    s.obstacle_labels.emplace_back(node, story_node_name(h.network, names, node));
  if (o.episode && !o.episode->obstacles.empty()) {
    const int first = o.episode->obstacles.front();
    bool started = false;
    for (const FrameStory::Encounter& e : s.encounters) {
      if (e.t < o.episode->start_s || e.t > o.episode->end_s) continue;
      if (started && e.node == first) s.returns_s.push_back(e.t);
      started = true;
    }
  }
  s.outcome = story_outcome(story, timeline.end_s(), o.episode);
  s.title_card = story_title_card(h, names, o.vehicle, o.episode);
  s.end_card = story_end_card(h, story, s.outcome);
  return s;
}

StoryLayout story_layout(const FrameLayout& frame, const SceneStyle& style) {
  StoryLayout l;
  l.frame = frame;
  const double h = std::min(style.u(kStrip), 0.15 * frame.map.height);
  l.frame.map.height = std::max(1.0, frame.map.height - h);
  l.strip = {frame.map.x, l.frame.map.bottom(), frame.map.width, h};
  return l;
}

void apply_story_scene_options(const FrameStory& story, SceneOptions* o) {
  if (std::find(o->focus.begin(), o->focus.end(), story.vehicle) == o->focus.end()) {
    o->focus.push_back(story.vehicle);
  }
  o->focus_colors.clear();
  for (int v : o->focus)
    o->focus_colors.push_back(v == story.vehicle ? story.color : vehicle_color(v));
  o->mute_unfocused = !story.colour_all;
}

void append_story(const FrameStory& story, const Scene& scene, const TraceState& state,
                  const Camera& camera, const StoryLayout& layout, const SceneStyle& style,
                  const FontSet& fonts, DrawList* shapes, DrawList* text) {
  const Rect& map = layout.frame.map;
  shapes->add(PushClip{camera.viewport()});
  text->add(PushClip{camera.viewport()});
  append_flashes(story, scene, camera, style, shapes);
  const bool on_road = followed(story, scene) != nullptr;
  if (on_road) append_exclusions(story, scene, camera, style, shapes);
  append_obstacle_labels(story, scene, camera, style, text);
  append_vehicle_mark(story, scene, camera, style, fonts, shapes, text);
  append_arrival(story, state, map, style, fonts, shapes, text);
  append_cycle_counter(story, scene, map, style, fonts, shapes, text);
  append_caption(story, scene, map, style, fonts, shapes, text);
  shapes->add(PopClip{});
  text->add(PopClip{});
  append_strip(story, scene, layout.strip, style, fonts, shapes, text);
  append_legend(story, scene, layout.frame.legend_bar, style, fonts, shapes, text);
}

const StoryCaption* story_caption_at(const FrameStory& story, double t) {
  const auto it = std::upper_bound(story.captions.begin(), story.captions.end(), t,
                                   [](double x, const StoryCaption& c) { return x < c.t; });
  return it == story.captions.begin() ? nullptr : &*(it - 1);
}

int story_cycle_at(const FrameStory& story, double t) {
  return static_cast<int>(std::upper_bound(story.returns_s.begin(), story.returns_s.end(), t) -
                          story.returns_s.begin());
}

}  // namespace loopscope
