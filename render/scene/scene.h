#pragma once
// One moment of a trace as a plain description of what to draw: roads, intersections,
// obstacles, vehicles with their headings, trails, the routes and memories of focused
// vehicles, and what the HUD says. The drawing chain (docs/rendering.md): replay state ->
// scene (here) -> draw list (render/scene/scene_draw_list.h) -> pixels (Cairo or GL).
//
// A scene is in the network's coordinates (metres, y up). It knows nothing of pages,
// pixels, Cairo or GL, so tests compare scenes exactly.

#include <memory>
#include <string>
#include <vector>

#include "render/draw/draw_list.h"
#include "render/scene/vehicle_path.h"
#include "replay/state.h"
#include "replay/timeline.h"
#include "sim/node_names.h"

namespace loopscope {

struct SceneOptions {
  double trail_s = 10.0;            // each trail: the last trail_s seconds; 0: no trails
  std::vector<int> trail_vehicles;  // trails of these only; empty: of every vehicle
  bool fade_trails = true;          // false: whole trajectories in one colour
  std::vector<int> focus;           // vehicles whose planned route and memory are drawn
  std::vector<Color> focus_colors;  // colours of the focused vehicles, in order (optional)
  bool mute_unfocused = false;      // the others grey and without trails
  bool node_labels = false;         // node indices
  bool vehicle_labels = false;      // vehicle ids
};

struct SceneRoad {
  int a = 0, b = 0;  // node indices; a two-way road is one road
  bool two_way = false;
  // World points between a and b, from a: the first arc's shape (docs/model.md, "Network");
  // empty for a straight road.
  std::vector<Point> via;
  bool operator==(const SceneRoad&) const = default;
};

struct SceneObstacle {
  int node = 0;
  bool active = false;  // false: its window has closed (pending windows are not drawn)
  bool operator==(const SceneObstacle&) const = default;
};

struct SceneVehicle {
  int id = 0;
  double x = 0.0, y = 0.0;  // metres
  double heading = 0.0;     // radians, counter-clockwise from east
  VehiclePhase status = VehiclePhase::kMoving;
  Color color;
  bool focused = false;
  bool muted = false;
  bool operator==(const SceneVehicle&) const = default;
};

struct SceneTrail {
  int vehicle = 0;
  Color color;
  std::vector<PathPoint> points;  // oldest first; the last one is under the vehicle
  bool operator==(const SceneTrail&) const = default;
};

// A focused vehicle's planned route, from where it is through the route's nodes.
struct SceneRoute {
  int vehicle = 0;
  Color color;
  std::vector<int> nodes;
  double from_x = 0.0, from_y = 0.0;  // the vehicle's position: where the line starts
  bool operator==(const SceneRoute&) const = default;
};

// A focused vehicle's known obstacles O_i.
struct SceneMemory {
  int vehicle = 0;
  Color color;
  std::vector<int> nodes;
  // Memory that fades (a decaying memory policy): per node, 0 just learned .. 1 about to be
  // forgotten; empty when memory is kept for the whole trip (the paper's).
  std::vector<double> fade;
  // Per node (when the trace has false reports): 1 where the node is a false report.
  std::vector<char> false_report;
  bool operator==(const SceneMemory&) const = default;
};

struct SceneHud {
  double t_s = 0.0;
  double end_s = 0.0;  // when the run ended
  int config_id = 0;
  std::string config_name;
  int vehicle_count = 0;
  TimelineCounters counters;  // finished, blocked (now), recalculations so far, ...
};

struct Scene {
  double t_s = 0.0;
  double min_x = 0.0, min_y = 0.0, max_x = 0.0, max_y = 0.0;  // the network's extent
  std::vector<Point> nodes;                                   // by index, metres
  std::shared_ptr<const NodeNames> node_names;  // what node labels say (sim/node_names.h)
  std::vector<SceneRoad> roads;
  std::vector<SceneObstacle> obstacles;  // ascending nodes
  std::vector<int> false_obstacles;      // ascending nodes falsely reported by t (attackers)
  std::vector<SceneTrail> trails;        // by vehicle
  std::vector<SceneRoute> routes;        // focused vehicles, in focus order
  std::vector<SceneMemory> memories;     // focused vehicles with memory, in focus order
  std::vector<SceneVehicle> vehicles;    // on the road at t (departed, not finished)
  double trail_s = 0.0;
  bool fade_trails = true;
  bool node_labels = false;
  bool vehicle_labels = false;
  SceneHud hud;
};

// A typical road's length (the median, metres, along its shape); 0 without roads. How
// dense the map is: frames size their marks by it (scene_style.h, style_for_road_length).
double median_road_length(const Scene& scene);

// Builds scenes of one trace. Keeps the network's part and its buffers between calls:
// one builder per thread.
class SceneBuilder {
 public:
  // `timeline` must outlive the builder.
  explicit SceneBuilder(const Timeline& timeline);

  // The scene at time t (the state after every event with time <= t).
  void build(double t, const SceneOptions& options, Scene* out);
  // The replay state build() used last.
  const TraceState& state() const { return state_; }

 private:
  const Timeline& timeline_;
  std::vector<Point> nodes_;
  std::shared_ptr<const NodeNames> node_names_;
  std::vector<SceneRoad> roads_;
  TraceState state_;
  std::vector<int> active_;
};

}  // namespace loopscope
