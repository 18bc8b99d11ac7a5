#include "render/scene/paper_figures.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <set>
#include <tuple>

#include "render/draw/palette.h"
#include "render/scene/camera.h"
#include "render/scene/scene.h"
#include "render/scene/scene_draw_list.h"
#include "render/scene/scene_style.h"
#include "replay/state.h"
#include "sim/node_names.h"

namespace loopscope {

namespace {

constexpr double kLegendHeight = 18.0;  // points
constexpr double kMargin = 8.0;
constexpr double kMapMargin = 14.0;  // room for node labels at the network's edge

// Figures are read on paper: fixed sizes in points, a little heavier than frames'.
SceneStyle figure_style() {
  SceneStyle s;
  s.unit = 1.0;
  s.road_width = 1.1;
  s.node_radius = 2.1;
  s.obstacle_radius = 3.6;
  s.vehicle_length = 7.5;
  s.vehicle_width = 5.4;
  s.trail_width = 2.0;
  s.label_size = 5.5;
  return s;
}

// Colours of Figure 2's trajectories: strong, distinct, never the obstacles' vermillion.
Color trajectory_color(size_t k) {
  static constexpr Color kColors[] = {okabe_ito::kBlue,    okabe_ito::kBluishGreen,
                                      okabe_ito::kOrange,  okabe_ito::kReddishPurple,
                                      okabe_ito::kSkyBlue, okabe_ito::kBlack};
  return kColors[k % (sizeof kColors / sizeof kColors[0])];
}

TextShape text_at(std::string s, Point p, double size, Color color, HAlign h = HAlign::kLeft,
                  VAlign v = VAlign::kMiddle, FontWeight w = FontWeight::kRegular) {
  return text_shape(std::move(s), p, size, color, h, v, w);
}

std::string fmt_seconds(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f s", t);
  return buf;
}

// A row of legend entries centred in `bar`: each a symbol drawn by `symbol` and a label.
struct LegendItem {
  std::string label;
  std::function<void(Rect box, DrawList* out)> symbol;
};

void append_legend(const std::vector<LegendItem>& items, Rect bar, const FontSet& fonts,
                   double size, DrawList* out) {
  double symbol_w = 14.0, gap = 3.5, spacing = 11.0;
  std::vector<double> widths;
  double total = -spacing;
  for (const LegendItem& item : items) {
    widths.push_back(fonts.regular->text_width(item.label, size));
    total += symbol_w + gap + widths.back() + spacing;
  }
  // Too wide for the page: everything smaller, down to 60%.
  const double fit = std::clamp((bar.width - 2.0 * kMargin) / total, 0.6, 1.0);
  size *= fit;
  symbol_w *= fit;
  gap *= fit;
  spacing *= fit;
  double x = bar.x + 0.5 * (bar.width - total * fit);
  const double cy = bar.y + 0.5 * bar.height;
  for (size_t k = 0; k < items.size(); ++k) {
    items[k].symbol({x, cy - 5.0 * fit, symbol_w, 10.0 * fit}, out);
    x += symbol_w + gap;
    out->add(text_at(items[k].label, {x, cy}, size, chart_colors::kText));
    x += widths[k] * fit + spacing;
  }
}

void node_symbol(const SceneStyle& st, Rect b, DrawList* out) {
  CircleShape c;
  c.center = {b.x + 0.5 * b.width, b.y + 0.5 * b.height};
  c.radius = st.node_radius;
  c.fill = st.node;
  out->add(c);
}

void obstacle_symbol(const SceneStyle& st, Rect b, DrawList* out) {
  append_obstacle({b.x + 0.5 * b.width, b.y + 0.5 * b.height}, st.obstacle_radius, st, out);
}

void line_symbol(Color color, double width, std::vector<double> dash, Rect b, DrawList* out) {
  Stroke s = solid_stroke(color, width, true);
  s.dash = std::move(dash);
  const double y = b.y + 0.5 * b.height;
  out->add(line_shape({b.x, y}, {b.right(), y}, s));
}

// `points` moved `offset` points to the left of the direction of travel, mitred at bends
// (at most 3x), with a U-turn where the path turns back: trajectories that share a road
// run side by side, like lines on a transit map, and a vehicle going back and forth shows
// both ways.
std::vector<Point> offset_polyline(const std::vector<Point>& input, double offset) {
  std::vector<Point> p;
  for (const Point& q : input) {
    if (p.empty() || std::hypot(q.x - p.back().x, q.y - p.back().y) > 1e-6) p.push_back(q);
  }
  if (p.size() < 2 || offset == 0.0) return p;
  const auto normal = [&](size_t i) {  // of segment i -> i + 1, to the left on the page
    const double dx = p[i + 1].x - p[i].x, dy = p[i + 1].y - p[i].y;
    const double len = std::hypot(dx, dy);
    return Point{dy / len, -dx / len};
  };
  std::vector<Point> out;
  out.reserve(p.size() + 4);
  for (size_t i = 0; i < p.size(); ++i) {
    const Point n_in = i > 0 ? normal(i - 1) : normal(0);
    const Point n_out = i + 1 < p.size() ? normal(i) : n_in;
    const double cosine = n_in.x * n_out.x + n_in.y * n_out.y;
    if (cosine < -0.5) {  // turning back: round the end of the road
      out.push_back({p[i].x + n_in.x * offset, p[i].y + n_in.y * offset});
      out.push_back({p[i].x + n_out.x * offset, p[i].y + n_out.y * offset});
      continue;
    }
    Point m{0.5 * (n_in.x + n_out.x), 0.5 * (n_in.y + n_out.y)};
    const double len2 = m.x * m.x + m.y * m.y;
    const double k = std::min(1.0 / len2, 9.0);
    out.push_back({p[i].x + m.x * k * offset, p[i].y + m.y * k * offset});
  }
  return out;
}

bool departed(const Timeline& timeline, int v) {
  for (const Segment& s : timeline.segments(v)) {
    if (s.kind != VehiclePhase::kNotDeparted) return true;
  }
  return false;
}

bool finished(const Timeline& timeline, int v) {
  const auto segs = timeline.segments(v);
  return !segs.empty() && segs.back().kind == VehiclePhase::kFinished;
}

std::string range_error(const char* what, int v, const Timeline& timeline) {
  return std::string(what) + " " + std::to_string(v) + ": no such vehicle (" + timeline.path() +
         " has " + std::to_string(timeline.vehicle_count()) + " vehicles)";
}

}  // namespace

std::vector<int> figure2_vehicles(const Timeline& timeline, int count) {
  const int n = timeline.vehicle_count();
  const auto& specs = timeline.header().scenario.vehicles;
  std::vector<int> picked;
  std::set<std::pair<int, int>> trips;
  // Finished vehicles first, then any that departed; within each, spread over the
  // indices (0, n/count, 2n/count, ... then the next free index after each).
  for (int pass = 0; pass < 2 && static_cast<int>(picked.size()) < count; ++pass) {
    for (int k = 0; k < n && static_cast<int>(picked.size()) < count; ++k) {
      const int slot = static_cast<int>(picked.size());
      for (int step = 0; step < n; ++step) {
        const int v = (slot * n / std::max(1, count) + step) % n;
        if (std::find(picked.begin(), picked.end(), v) != picked.end()) continue;
        if (!timeline.header().traces_vehicle(v) || !departed(timeline, v)) continue;
        if (pass == 0 && !finished(timeline, v)) continue;
        const std::pair<int, int> trip{specs[v].source, specs[v].destination};
        if (trips.count(trip)) continue;
        trips.insert(trip);
        picked.push_back(v);
        break;
      }
      if (static_cast<int>(picked.size()) == slot) break;  // nothing more in this pass
    }
  }
  std::sort(picked.begin(), picked.end());
  return picked;
}

namespace {

// A blank page of the figure's size in points.
void begin_page(double width_pt, double height_pt, const SceneStyle& style, DrawList* out) {
  out->width = width_pt;
  out->height = height_pt;
  out->background = style.background;
  out->commands.clear();
}

Status check_figure2(const Timeline& timeline, const Figure2Options& options) {
  if (timeline.vehicle_count() == 0) {
    return Status::NotFound(timeline.path() +
                            ": the trace has no vehicles: no trajectories to draw");
  }
  for (int v : options.vehicles) {
    if (v < 0 || v >= timeline.vehicle_count())
      return Status::InvalidArgument(range_error("--vehicles", v, timeline));
  }
  return Status::Ok();
}

// The network at the run's end with the whole trips of `vehicles` as trails, each in its
// trajectory colour, every obstacle node of the scenario (whenever its window was) and no
// vehicles.
Scene figure2_scene(const Timeline& timeline, const Figure2Options& options,
                    const std::vector<int>& vehicles) {
  SceneOptions so;
  so.trail_s = timeline.end_s() + 1.0;  // the whole trip
  so.trail_vehicles = vehicles;
  so.fade_trails = false;
  so.node_labels = options.node_labels;
  SceneBuilder builder(timeline);
  Scene scene;
  builder.build(timeline.end_s(), so, &scene);
  scene.vehicles.clear();
  std::set<int> obstacle_nodes;
  for (const ObstacleSpec& o : timeline.header().scenario.obstacles) obstacle_nodes.insert(o.node);
  scene.obstacles.clear();
  for (int node : obstacle_nodes) scene.obstacles.push_back({node, true});
  for (size_t k = 0; k < scene.trails.size(); ++k) {
    const auto it = std::find(vehicles.begin(), vehicles.end(), scene.trails[k].vehicle);
    scene.trails[k].color = trajectory_color(static_cast<size_t>(it - vehicles.begin()));
  }
  return scene;
}

// The trajectories side by side (offset across their direction), as drawn on the page.
std::vector<std::vector<Point>> append_trajectories(const std::vector<SceneTrail>& trails,
                                                    const Camera& camera, DrawList* out) {
  const size_t count = trails.size();
  constexpr double kSpacing = 2.3, kWidth = 1.9;  // points between trajectories; their width
  std::vector<std::vector<Point>> drawn(count);
  for (size_t k = 0; k < count; ++k) {
    std::vector<Point> page_points;
    for (const PathPoint& q : trails[k].points) page_points.push_back(camera.to_page(q.x, q.y));
    const double offset =
        kSpacing * (static_cast<double>(k) - 0.5 * static_cast<double>(count - 1));
    drawn[k] = offset_polyline(page_points, offset);
    PathShape p;
    p.points = drawn[k];
    p.stroke = solid_stroke(trails[k].color, kWidth, true);
    out->add(std::move(p));
  }
  return drawn;
}

// A dot at each drawn trajectory's start, an arrow at its end.
void append_trajectory_ends(const std::vector<SceneTrail>& trails,
                            const std::vector<std::vector<Point>>& drawn, const SceneStyle& style,
                            DrawList* out) {
  for (size_t k = 0; k < drawn.size(); ++k) {
    const std::vector<Point>& p = drawn[k];
    if (p.size() < 2) continue;
    CircleShape start;
    start.center = p.front();
    start.radius = 2.6;
    start.fill = trails[k].color;
    start.stroke = solid_stroke(Color::rgb(0xFFFFFF), 0.8);
    out->add(start);
    const Point& last = p.back();
    const Point& before = p[p.size() - 2];
    // Page y grows downwards; vehicle_arrow takes a heading in the network's sense.
    out->add(vehicle_arrow(last, std::atan2(before.y - last.y, last.x - before.x),
                           style.vehicle_length, style.vehicle_width, trails[k].color,
                           solid_stroke(style.vehicle_edge, 0.5, true)));
  }
}

void append_figure2_legend(const std::vector<SceneTrail>& trails, const SceneStyle& style,
                           const Figure2Options& options, const FontSet& fonts, DrawList* out) {
  std::vector<LegendItem> items;
  items.push_back({"intersection", [&](Rect b, DrawList* o) { node_symbol(style, b, o); }});
  items.push_back({"obstacle node", [&](Rect b, DrawList* o) { obstacle_symbol(style, b, o); }});
  for (const SceneTrail& t : trails) {
    const Color c = t.color;
    items.push_back({"vehicle " + std::to_string(t.vehicle),
                     [c](Rect b, DrawList* o) { line_symbol(c, 2.0, {}, b, o); }});
  }
  append_legend(items, {0, options.height_pt - kLegendHeight, options.width_pt, kLegendHeight},
                fonts, 7.5, out);
}

}  // namespace

Status figure2(const Timeline& timeline, const FontSet& fonts, const Figure2Options& options,
               DrawList* out) {
  if (Status s = check_figure2(timeline, options); !s.ok()) return s;
  const std::vector<int> vehicles =
      options.vehicles.empty() ? figure2_vehicles(timeline, 4) : options.vehicles;
  const SceneStyle style = figure_style();
  Scene scene = figure2_scene(timeline, options, vehicles);

  begin_page(options.width_pt, options.height_pt, style, out);
  CameraOptions co;
  co.viewport = {0, 0, options.width_pt, options.height_pt - kLegendHeight};
  co.margin = kMapMargin;
  const Camera camera = Camera::fit({scene.min_x, scene.min_y, scene.max_x, scene.max_y}, co);

  // The map without its trajectories, then the trajectories widest first, then their ends.
  std::vector<SceneTrail> trails = std::move(scene.trails);
  scene.trails.clear();
  append_scene_map(scene, camera, style, out);
  out->add(PushClip{camera.viewport()});
  const std::vector<std::vector<Point>> drawn = append_trajectories(trails, camera, out);
  append_trajectory_ends(trails, drawn, style, out);
  out->add(PopClip{});
  append_scene_labels(scene, camera, style, out);
  append_figure2_legend(trails, style, options, fonts, out);
  return Status::Ok();
}

namespace {

struct Encounter {
  int node;
  double t0, t1;   // blocked from t0 until t1 (the trace's end if still blocked)
  double leave_s;  // a moment after t1: on its way out, clear of the obstacle's sign
  double back_s;   // the middle of the last forward move that brought it here
};

std::vector<Encounter> encounters_in(const Timeline& timeline, const LoopEpisode& e) {
  std::vector<Encounter> out;
  const auto segs = timeline.segments(e.vehicle);
  for (size_t k = 0; k < segs.size(); ++k) {
    const Segment& s = segs[k];
    if (s.kind != VehiclePhase::kBlocked || s.t0 < e.start_s || s.t0 > e.end_s) continue;
    Encounter enc{s.to, s.t0, std::isfinite(s.t1) ? s.t1 : timeline.end_s(), 0.0, s.t0};
    enc.leave_s = enc.t1;
    for (size_t j = k + 1; j < segs.size(); ++j) {  // the movement that takes it away
      if (segs[j].kind == VehiclePhase::kMoving || segs[j].kind == VehiclePhase::kBacktracking) {
        if (std::isfinite(segs[j].t1))
          enc.leave_s += std::min(1.5, 0.3 * (segs[j].t1 - segs[j].t0));
        break;
      }
    }
    for (size_t j = k; j-- > 0;) {
      if (segs[j].kind == VehiclePhase::kMoving) {
        enc.back_s = 0.5 * (segs[j].t0 + std::min(segs[j].t1, s.t0));
        break;
      }
    }
    out.push_back(enc);
  }
  return out;
}

double departure_of(const Timeline& timeline, int v) {
  return timeline.header().scenario.vehicles[static_cast<size_t>(v)].depart_s;
}

// The episode Figure 4 tells: oscillations first, then the most cycles, then the most
// encounters, then the earliest (find_loops orders by vehicle, then start).
const LoopEpisode* pick_episode(const std::vector<LoopEpisode>& episodes) {
  const LoopEpisode* best = nullptr;
  for (const LoopEpisode& e : episodes) {
    if (!best) {
      best = &e;
      continue;
    }
    const auto key = [](const LoopEpisode& x) {
      return std::make_tuple(x.oscillation() ? 1 : 0, x.cycles, x.encounters, -x.start_s);
    };
    if (key(e) > key(*best)) best = &e;
  }
  return best;
}

int second_vehicle(const Timeline& timeline, const std::vector<LoopEpisode>& episodes,
                   const LoopEpisode& chosen) {
  // Another looping vehicle at the same time, sharing an obstacle if one does.
  int best = -1;
  int best_shared = -1;
  for (const LoopEpisode& e : episodes) {
    if (e.vehicle == chosen.vehicle) continue;
    if (e.end_s < chosen.start_s || e.start_s > chosen.end_s) continue;
    int shared = 0;
    for (int o : e.obstacles) {
      shared += std::count(chosen.obstacles.begin(), chosen.obstacles.end(), o) > 0 ? 1 : 0;
    }
    if (shared > best_shared) {
      best = e.vehicle;
      best_shared = shared;
    }
  }
  if (best >= 0) return best;
  // Else the vehicle on the road nearest the first obstacle when the episode starts.
  TraceState state;
  state_at(timeline, chosen.start_s, &state);
  const Node& o = timeline.header().network.node(chosen.obstacles.front());
  double nearest = INFINITY;
  for (int v = 0; v < static_cast<int>(state.vehicles.size()); ++v) {
    const VehicleState& s = state.vehicles[static_cast<size_t>(v)];
    if (v == chosen.vehicle) continue;
    if (s.status == VehiclePhase::kNotDeparted || s.status == VehiclePhase::kFinished ||
        s.status == VehiclePhase::kNotInTrace) {
      continue;
    }
    const double d = std::hypot(s.x - o.x, s.y - o.y);
    if (d < nearest) {
      nearest = d;
      best = v;
    }
  }
  return best;
}

}  // namespace

Status plan_figure4(const Timeline& timeline, const Figure4Options& options, Figure4Plan* out) {
  const int n = timeline.vehicle_count();
  if (n == 0)
    return Status::NotFound(timeline.path() + ": the trace has no vehicles: no loop to draw");
  if (options.vehicles.size() > 2) {
    return Status::InvalidArgument("--vehicles: Figure 4 highlights one or two vehicles, not " +
                                   std::to_string(options.vehicles.size()));
  }
  for (int v : options.vehicles) {
    if (v < 0 || v >= n) return Status::InvalidArgument(range_error("--vehicles", v, timeline));
  }
  if (!options.times.empty() && options.times.size() != 6) {
    return Status::InvalidArgument("--times: Figure 4 has six panels: give six times, not " +
                                   std::to_string(options.times.size()));
  }
  for (double t : options.times) {
    if (!(t >= 0.0 && t <= timeline.end_s())) {
      return Status::InvalidArgument("--times: " + fmt_seconds(t) + " is outside the run (0 to " +
                                     fmt_seconds(timeline.end_s()) + ")");
    }
  }
  Figure4Plan plan;
  const std::vector<LoopEpisode> episodes = find_loops(timeline);
  // The episode: of the first given vehicle if one is given, else the whole trace's pick.
  std::vector<LoopEpisode> candidates;
  for (const LoopEpisode& e : episodes) {
    if (options.vehicles.empty() || e.vehicle == options.vehicles.front()) candidates.push_back(e);
  }
  if (const LoopEpisode* e = pick_episode(candidates)) {
    plan.has_episode = true;
    plan.episode = *e;
  }
  if (!plan.has_episode && options.times.empty()) {
    return Status::NotFound(
        timeline.path() +
        ": no routing loop in this trace (no vehicle is blocked twice at one "
        "obstacle" +
        (options.vehicles.empty() ? std::string() : " among those given to --vehicles") +
        "): Figure 4 needs one, as Config 4 makes; or give --times");
  }
  if (!options.vehicles.empty()) {
    plan.vehicles = options.vehicles;
  } else if (plan.has_episode) {
    plan.vehicles = {plan.episode.vehicle};
    const int other = second_vehicle(timeline, episodes, plan.episode);
    if (other >= 0) plan.vehicles.push_back(other);
  } else {
    plan.vehicles = {0};
  }

  if (!options.times.empty()) {
    std::copy(options.times.begin(), options.times.end(), plan.times.begin());
  } else {
    const std::vector<Encounter> enc = encounters_in(timeline, plan.episode);
    const int v = plan.episode.vehicle;
    const double first = enc.empty() ? plan.episode.start_s : enc.front().t0;
    const double approach =
        first - std::min(3.0, 0.5 * std::max(0.0, first - departure_of(timeline, v)));
    if (enc.size() >= 3) {
      // The caption's story: on the way to A; leaving A on a new route; leaving B on
      // another; on the way back to A; blocked at A again; the cycle repeating.
      plan.times[0] = approach;
      plan.times[1] = enc[0].leave_s;
      plan.times[2] = enc[1].leave_s;
      plan.times[3] = std::max(enc[2].back_s, enc[1].leave_s);
      plan.times[4] = 0.5 * (enc[2].t0 + enc[2].t1);
      plan.times[5] = enc.size() >= 4 ? enc[3].leave_s : enc[2].leave_s;
    } else {  // a repeat at one obstacle: six even steps over the episode
      const double end = std::min(plan.episode.end_s, timeline.end_s());
      for (int k = 0; k < 6; ++k)
        plan.times[static_cast<size_t>(k)] = approach + (end - approach) * k / 5.0;
    }
    for (double& t : plan.times) t = std::clamp(t, 0.0, timeline.end_s());
  }
  *out = std::move(plan);
  return Status::Ok();
}

std::string figure4_caption(const Timeline& timeline, const Figure4Plan& plan, int k) {
  TraceState state;
  const double t = plan.times[static_cast<size_t>(k)];
  state_at(timeline, t, &state);
  const int v = plan.vehicles.front();
  const VehicleState& s = state.vehicles[static_cast<size_t>(v)];
  const NodeNames names(timeline.header().network);
  std::string what;
  switch (s.status) {
    case VehiclePhase::kMoving:
      what = "to node " + names(s.to);
      break;
    case VehiclePhase::kBacktracking:
      what = "backing off to node " + names(s.to);
      break;
    case VehiclePhase::kBlocked:
      what = "blocked at node " + names(s.node);
      break;
    case VehiclePhase::kFinished:
      what = "arrived";
      break;
    case VehiclePhase::kNotDeparted:
      what = "not yet departed";
      break;
    default:
      what = "at node " + names(s.node);
      break;
  }
  return std::to_string(k + 1) + "   t = " + fmt_seconds(t) + "   vehicle " + std::to_string(v) +
         " " + what;
}

namespace {

// The six panels' scenes: the highlighted vehicles in focus with their trails and routes,
// the others muted.
std::array<Scene, 6> figure4_scenes(const Timeline& timeline, const Figure4Plan& plan,
                                    const Figure4Options& options) {
  SceneOptions so;
  so.trail_s = options.trail_s;
  so.trail_vehicles = plan.vehicles;
  so.focus = plan.vehicles;
  so.focus_colors = {kHighlightColors[0], kHighlightColors[1]};
  so.mute_unfocused = true;
  SceneBuilder builder(timeline);
  std::array<Scene, 6> scenes;
  for (size_t k = 0; k < 6; ++k) builder.build(plan.times[k], so, &scenes[k]);
  return scenes;
}

// One view for all six panels: what the highlighted vehicles do (trails, focused vehicles,
// routes, the episode's obstacles), at least a third of the network each way and a tenth
// more round it, within the network.
WorldBox figure4_view(const Network& g, const Figure4Plan& plan,
                      const std::array<Scene, 6>& scenes) {
  WorldBox box{INFINITY, INFINITY, -INFINITY, -INFINITY};
  const auto include = [&](double x, double y) {
    box.min_x = std::min(box.min_x, x);
    box.max_x = std::max(box.max_x, x);
    box.min_y = std::min(box.min_y, y);
    box.max_y = std::max(box.max_y, y);
  };
  for (const Scene& scene : scenes) {
    for (const SceneTrail& t : scene.trails) {
      for (const PathPoint& p : t.points) include(p.x, p.y);
    }
    for (const SceneVehicle& v : scene.vehicles) {
      if (v.focused) include(v.x, v.y);
    }
    for (const SceneRoute& r : scene.routes) {
      for (int node : r.nodes) include(g.node(node).x, g.node(node).y);
    }
  }
  if (plan.has_episode) {
    for (int o : plan.episode.obstacles) include(g.node(o).x, g.node(o).y);
  }
  const double net_w = g.max_x() - g.min_x(), net_h = g.max_y() - g.min_y();
  if (!std::isfinite(box.min_x)) box = {g.min_x(), g.min_y(), g.max_x(), g.max_y()};
  const double want_w = std::max(box.width() * 1.2, net_w / 3.0);
  const double want_h = std::max(box.height() * 1.2, net_h / 3.0);
  const double cx = 0.5 * (box.min_x + box.max_x), cy = 0.5 * (box.min_y + box.max_y);
  return {std::max(g.min_x(), cx - 0.5 * want_w), std::max(g.min_y(), cy - 0.5 * want_h),
          std::min(g.max_x(), cx + 0.5 * want_w), std::min(g.max_y(), cy + 0.5 * want_h)};
}

// Where panel k goes: the paper's order, the top row left to right, then the bottom row
// right to left.
Rect figure4_panel(size_t k, const Figure4Options& options) {
  static constexpr int kRow[6] = {0, 0, 0, 1, 1, 1};
  static constexpr int kCol[6] = {0, 1, 2, 2, 1, 0};
  const double gap = 6.0;
  const double grid_h = options.height_pt - kLegendHeight - kMargin;
  const double panel_w = (options.width_pt - 2 * kMargin - 2 * gap) / 3.0;
  const double panel_h = (grid_h - kMargin - gap) / 2.0;
  return {kMargin + kCol[k] * (panel_w + gap), kMargin + kRow[k] * (panel_h + gap), panel_w,
          panel_h};
}

// Panel k: its caption, its map in the shared view, the `labelled` obstacles' node ids and
// a frame round the map.
void append_figure4_panel(const Timeline& timeline, const Figure4Plan& plan, size_t k,
                          const Scene& scene, const WorldBox& view, const std::set<int>& labelled,
                          const Figure4Options& options, const SceneStyle& style, DrawList* out) {
  const Network& g = timeline.header().network;
  const double caption_h = 11.0;
  const Rect panel = figure4_panel(k, options);
  out->add(text_at(figure4_caption(timeline, plan, static_cast<int>(k)),
                   {panel.x + 2.0, panel.y + 0.5 * caption_h}, 6.5, chart_colors::kText,
                   HAlign::kLeft, VAlign::kMiddle));
  const Rect map{panel.x, panel.y + caption_h, panel.width, panel.height - caption_h};
  CameraOptions co;
  co.viewport = map;
  co.margin = 6.0;
  const Camera camera = Camera::fit(view, co);
  append_scene_map(scene, camera, style, out);
  out->add(PushClip{map});
  const NodeNames names(g);
  for (int node : labelled) {
    const Point p = camera.to_page(g.node(node).x, g.node(node).y);
    out->add(text_at(names(node), {p.x + style.obstacle_radius + 1.0, p.y - style.obstacle_radius},
                     6.0, style.obstacle_edge, HAlign::kLeft, VAlign::kBottom, FontWeight::kBold));
  }
  out->add(PopClip{});
  RectShape frame;
  frame.rect = map;
  frame.stroke = solid_stroke(Color::rgb(0xBBBBBB), 0.6);
  out->add(frame);
}

void append_figure4_legend(const Figure4Plan& plan, const Figure4Options& options,
                           const SceneStyle& style, const FontSet& fonts, DrawList* out) {
  std::vector<LegendItem> items;
  for (size_t k = 0; k < plan.vehicles.size(); ++k) {
    const Color c = kHighlightColors[k];
    items.push_back(
        {"vehicle " + std::to_string(plan.vehicles[k]), [c, &style](Rect b, DrawList* o) {
           o->add(vehicle_arrow({b.x + 0.5 * b.width, b.y + 0.5 * b.height}, 0.0,
                                style.vehicle_length * 1.35, style.vehicle_width * 1.35, c,
                                solid_stroke(style.vehicle_edge, 0.6, true)));
         }});
  }
  items.push_back(
      {"other vehicles", [&](Rect b, DrawList* o) {
         o->add(vehicle_arrow({b.x + 0.5 * b.width, b.y + 0.5 * b.height}, 0.0,
                              style.vehicle_length, style.vehicle_width, style.muted_vehicle,
                              solid_stroke(lighten(style.vehicle_edge, 0.5), 0.6, true)));
       }});
  items.push_back({"obstacle", [&](Rect b, DrawList* o) { obstacle_symbol(style, b, o); }});
  items.push_back({"trail (" + fmt_seconds(options.trail_s) + ")", [&](Rect b, DrawList* o) {
                     for (int p = 0; p < 4; ++p) {
                       const double x0 = b.x + b.width * p / 4, x1 = b.x + b.width * (p + 1) / 4;
                       line_symbol(
                           lighten(kHighlightColors[0], (1.0 - (p + 0.5) / 4) * style.trail_oldest),
                           style.trail_width, {}, {x0, b.y, x1 - x0, b.height}, o);
                     }
                   }});
  items.push_back({"planned route", [&](Rect b, DrawList* o) {
                     line_symbol(kHighlightColors[0], style.route_width, style.route_dash, b, o);
                   }});
  append_legend(items, {0, options.height_pt - kLegendHeight, options.width_pt, kLegendHeight},
                fonts, 7.5, out);
}

}  // namespace

Status figure4(const Timeline& timeline, const FontSet& fonts, const Figure4Plan& plan,
               const Figure4Options& options, DrawList* out) {
  const SceneStyle style = figure_style();
  begin_page(options.width_pt, options.height_pt, style, out);
  const std::array<Scene, 6> scenes = figure4_scenes(timeline, plan, options);
  const WorldBox view = figure4_view(timeline.header().network, plan, scenes);
  std::set<int> labelled;
  if (plan.has_episode)
    labelled.insert(plan.episode.obstacles.begin(), plan.episode.obstacles.end());
  for (size_t k = 0; k < 6; ++k) {
    append_figure4_panel(timeline, plan, k, scenes[k], view, labelled, options, style, out);
  }
  append_figure4_legend(plan, options, style, fonts, out);
  return Status::Ok();
}

}  // namespace loopscope
