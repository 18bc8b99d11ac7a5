#include "render/scene/scene.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <utility>

#include "render/scene/scene_style.h"

namespace loopscope {

namespace {

bool on_the_road(VehiclePhase s) {
  return s == VehiclePhase::kMoving || s == VehiclePhase::kBacktracking ||
         s == VehiclePhase::kBlocked || s == VehiclePhase::kAtNode;
}

bool contains(const std::vector<int>& list, int value) {
  return std::find(list.begin(), list.end(), value) != list.end();
}

// Where `vehicle` is in options.focus; -1 if it is not focused.
int focus_index(const SceneOptions& options, int vehicle) {
  const auto it = std::find(options.focus.begin(), options.focus.end(), vehicle);
  return it == options.focus.end() ? -1 : static_cast<int>(it - options.focus.begin());
}

// A focused vehicle's colour from options.focus_colors, else the vehicle's own.
Color color_of(const SceneOptions& options, int vehicle) {
  const int k = focus_index(options, vehicle);
  if (k >= 0 && k < static_cast<int>(options.focus_colors.size())) {
    return options.focus_colors[static_cast<size_t>(k)];
  }
  return vehicle_color(vehicle);
}

// Obstacles: active when a window is open at t; cleared when one has closed and none is
// open. Windows still to come are not drawn.
void build_obstacles(const TraceHeader& h, const TraceState& state, double t, Scene* out) {
  out->obstacles.clear();
  std::map<int, bool> looks;  // node -> active
  for (const ObstacleSpec& o : h.scenario.obstacles) {
    if (o.appear_s <= t) looks.try_emplace(o.node, false);
  }
  for (int node : state.active_obstacles) looks[node] = true;
  for (const auto& [node, active] : looks) out->obstacles.push_back({node, active});
  // What attackers have reported by t: drawn apart from the real obstacles.
  out->false_obstacles.clear();
  for (const FalseReport& r : h.scenario.false_reports) {
    if (r.t <= t) out->false_obstacles.push_back(r.node);
  }
  std::sort(out->false_obstacles.begin(), out->false_obstacles.end());
  out->false_obstacles.erase(std::unique(out->false_obstacles.begin(), out->false_obstacles.end()),
                             out->false_obstacles.end());
}

// A focused vehicle's memory: how far each entry has faded (a decaying policy) and which are
// false reports.
SceneMemory make_memory(const TraceHeader& h, const VehicleState& v, int vehicle, Color color,
                        double t) {
  SceneMemory m{vehicle, color, v.memory, {}, {}};
  const MemoryRules& rules = h.config.mechanisms.memory;
  if (rules.decays()) {
    for (double learned : v.memory_learned_s) {
      m.fade.push_back(std::clamp((t - learned) / rules.delta_s, 0.0, 1.0));
    }
  }
  if (!h.scenario.false_reports.empty()) {
    for (int node : v.memory) {
      const bool fake =
          std::any_of(h.scenario.false_reports.begin(), h.scenario.false_reports.end(),
                      [&](const FalseReport& r) { return r.node == node; });
      m.false_report.push_back(fake ? 1 : 0);
    }
  }
  return m;
}

// Vehicle i's trail over the last options.trail_s before t, into *trail (its buffer
// reused); false if it has under two points.
bool build_trail(const Timeline& timeline, int i, double t, const SceneOptions& options,
                 SceneTrail* trail) {
  trail->vehicle = i;
  trail->color = color_of(options, i);
  // Pieces of a sixteenth of the trail let its colour fade smoothly along one long arc.
  const double step = options.fade_trails ? options.trail_s / 16.0 : INFINITY;
  vehicle_path(timeline, i, t - options.trail_s, t, step, &trail->points);
  return trail->points.size() >= 2;
}

// Trails (of the vehicles options.trail_vehicles names, or all; never of muted ones) and
// the vehicles on the road.
void build_vehicles(const Timeline& timeline, const TraceState& state, double t,
                    const SceneOptions& options, Scene* out) {
  out->vehicles.clear();
  // out->trails[0, trails) are this scene's; the rest, last scene's, lend their buffers.
  size_t trails = 0;
  const int n = static_cast<int>(state.vehicles.size());
  for (int i = 0; i < n; ++i) {
    const VehicleState& v = state.vehicles[static_cast<size_t>(i)];
    const bool focused = focus_index(options, i) >= 0;
    const bool muted = options.mute_unfocused && !focused;
    if (options.trail_s > 0 && !muted &&
        (options.trail_vehicles.empty() || contains(options.trail_vehicles, i))) {
      if (trails == out->trails.size()) out->trails.emplace_back();
      if (build_trail(timeline, i, t, options, &out->trails[trails])) ++trails;
    }
    if (!on_the_road(v.status)) continue;
    SceneVehicle sv;
    sv.id = i;
    sv.x = v.x;
    sv.y = v.y;
    sv.heading = v.heading;
    sv.status = v.status;
    sv.color = color_of(options, i);  // muted ones are drawn in the style's grey
    sv.focused = focused;
    sv.muted = muted;
    out->vehicles.push_back(sv);
  }
  out->trails.resize(trails);
}

// The focused vehicles' planned routes and memories, in focus order.
void build_focus(const TraceHeader& h, const TraceState& state, const SceneOptions& options,
                 Scene* out) {
  out->routes.clear();
  out->memories.clear();
  const int n = static_cast<int>(state.vehicles.size());
  for (int vehicle : options.focus) {
    if (vehicle < 0 || vehicle >= n) continue;
    const VehicleState& v = state.vehicles[static_cast<size_t>(vehicle)];
    if (on_the_road(v.status) && !v.route.empty()) {
      SceneRoute route;
      route.vehicle = vehicle;
      route.color = color_of(options, vehicle);
      route.nodes = v.route;
      route.from_x = v.x;
      route.from_y = v.y;
      out->routes.push_back(std::move(route));
    }
    if (!v.memory.empty() && v.status != VehiclePhase::kFinished) {
      out->memories.push_back(make_memory(h, v, vehicle, color_of(options, vehicle), state.t));
    }
  }
}

}  // namespace

SceneBuilder::SceneBuilder(const Timeline& timeline) : timeline_(timeline) {
  const Network& g = timeline.header().network;
  nodes_.reserve(static_cast<size_t>(g.node_count()));
  for (const Node& n : g.nodes()) nodes_.push_back({n.x, n.y});
  node_names_ = std::make_shared<const NodeNames>(g);
  // Each road once, in the order of its first arc; two-way when both directions exist.
  std::map<std::pair<int, int>, size_t> seen;
  for (int i = 0; i < g.arc_count(); ++i) {
    const Arc& arc = g.arcs()[static_cast<size_t>(i)];
    if (arc.from == arc.to) continue;
    const std::pair<int, int> key{std::min(arc.from, arc.to), std::max(arc.from, arc.to)};
    auto [it, inserted] = seen.try_emplace(key, roads_.size());
    if (inserted) {
      SceneRoad road{arc.from, arc.to, false, {}};
      for (const ShapePoint& p : g.arc_via(i)) road.via.push_back({p.x, p.y});
      roads_.push_back(std::move(road));
    } else if (roads_[it->second].a != arc.from) {
      roads_[it->second].two_way = true;
    }
  }
}

double median_road_length(const Scene& scene) {
  if (scene.roads.empty()) return 0.0;
  std::vector<double> lengths;
  lengths.reserve(scene.roads.size());
  for (const SceneRoad& r : scene.roads) {
    Point at = scene.nodes[static_cast<size_t>(r.a)];
    double length = 0.0;
    for (const Point& p : r.via) {
      length += std::hypot(p.x - at.x, p.y - at.y);
      at = p;
    }
    const Point& b = scene.nodes[static_cast<size_t>(r.b)];
    lengths.push_back(length + std::hypot(b.x - at.x, b.y - at.y));
  }
  const auto middle = lengths.begin() + static_cast<std::ptrdiff_t>(lengths.size() / 2);
  std::nth_element(lengths.begin(), middle, lengths.end());
  return *middle;
}

void SceneBuilder::build(double t, const SceneOptions& options, Scene* out) {
  const TraceHeader& h = timeline_.header();
  const Network& g = h.network;
  state_at(timeline_, t, &state_);

  out->t_s = t;
  out->min_x = g.min_x();
  out->min_y = g.min_y();
  out->max_x = g.max_x();
  out->max_y = g.max_y();
  out->nodes = nodes_;
  out->node_names = node_names_;
  out->roads = roads_;
  out->trail_s = options.trail_s;
  out->fade_trails = options.fade_trails;
  out->node_labels = options.node_labels;
  out->vehicle_labels = options.vehicle_labels;
  build_obstacles(h, state_, t, out);
  build_vehicles(timeline_, state_, t, options, out);
  build_focus(h, state_, options, out);

  SceneHud& hud = out->hud;
  hud.t_s = t;
  hud.end_s = timeline_.end_s();
  hud.config_id = h.config.id;
  hud.config_name = h.config.name;
  hud.vehicle_count = static_cast<int>(state_.vehicles.size());
  hud.counters = state_.counters;
}

}  // namespace loopscope
