#include "render/scene/scene_draw_list.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "render/scene/vehicle_labels.h"

namespace loopscope {

namespace {

CircleShape disc(Point c, double r, Color fill, Stroke edge = Stroke()) {
  CircleShape s;
  s.center = c;
  s.radius = r;
  s.fill = fill;
  s.stroke = std::move(edge);
  return s;
}

CircleShape ring(Point c, double r, Color color, double width) {
  return disc(c, r, kNoColor, solid_stroke(color, width));
}

void append_trail(const Scene& scene, const SceneTrail& trail, const Camera& camera,
                  const SceneStyle& style, DrawList* out) {
  if (!scene.fade_trails) {
    PathShape p;
    for (const PathPoint& q : trail.points) p.points.push_back(camera.to_page(q.x, q.y));
    p.stroke = solid_stroke(trail.color, style.u(style.trajectory_width), true);
    out->add(std::move(p));
    return;
  }
  if (trail.points.size() < 2) return;
  // Piece by piece, oldest first, each mixed towards white by its age: opaque colours, so
  // overlapping round caps neither darken nor differ between Cairo and GL.
  TrailShape shape;
  shape.width = style.u(style.trail_width);
  shape.points.reserve(trail.points.size());
  shape.colors.reserve(trail.points.size() - 1);
  for (size_t k = 0; k < trail.points.size(); ++k) {
    const PathPoint& a = trail.points[k];
    shape.points.push_back(camera.to_page(a.x, a.y));
    if (k + 1 == trail.points.size()) break;
    const PathPoint& b = trail.points[k + 1];
    const double age = scene.t_s - 0.5 * (a.t + b.t);
    const double fade = scene.trail_s > 0 ? std::clamp(age / scene.trail_s, 0.0, 1.0) : 0.0;
    shape.colors.push_back(lighten(trail.color, fade * style.trail_oldest));
  }
  out->add(std::move(shape));
}

void append_route(const Scene& scene, const SceneRoute& route, const Camera& camera,
                  const SceneStyle& style, DrawList* out) {
  PathShape p;
  p.points.push_back(camera.to_page(route.from_x, route.from_y));
  for (int node : route.nodes) {
    const Point w = scene.nodes[static_cast<size_t>(node)];
    const Point q = camera.to_page(w.x, w.y);
    if (q == p.points.back()) continue;  // the route starts where the vehicle stands
    p.points.push_back(q);
  }
  if (p.points.size() < 2) return;
  p.stroke = solid_stroke(route.color, style.u(style.route_width), true);
  for (double d : style.route_dash) p.stroke.dash.push_back(style.u(d));
  out->add(std::move(p));
}

void append_vehicle(const SceneVehicle& v, const Camera& camera, const SceneStyle& style,
                    DrawList* out) {
  // Focused vehicles stand out; muted ones recede.
  const double grow = v.focused ? 1.35 : v.muted ? 0.8 : 1.0;
  const Color fill = v.muted ? style.muted_vehicle : v.color;
  const Color edge = v.muted ? lighten(style.vehicle_edge, 0.5) : style.vehicle_edge;
  out->add(vehicle_arrow(camera.to_page(v.x, v.y), v.heading, style.u(style.vehicle_length) * grow,
                         style.u(style.vehicle_width) * grow, fill,
                         solid_stroke(edge, style.u(style.vehicle_edge_width), true)));
}

}  // namespace

PathShape vehicle_arrow(Point at, double heading, double length, double width, Color fill,
                        Stroke edge) {
  const double dx = std::cos(heading), dy = -std::sin(heading);  // page y grows downwards
  const double nx = -dy, ny = dx;
  const double front = 0.55 * length, back = 0.45 * length, half = 0.5 * width;
  PathShape p;
  p.points = {{at.x + dx * front, at.y + dy * front},
              {at.x - dx * back + nx * half, at.y - dy * back + ny * half},
              {at.x - dx * back - nx * half, at.y - dy * back - ny * half}};
  p.closed = true;
  p.fill = fill;
  p.stroke = std::move(edge);
  return p;
}

void append_obstacle(Point at, double radius, const SceneStyle& style, DrawList* out) {
  out->add(disc(at, radius, style.obstacle, solid_stroke(style.obstacle_edge, 0.11 * radius)));
  const double half = 0.55 * radius;
  out->add(line_shape({at.x - half, at.y}, {at.x + half, at.y},
                      solid_stroke(style.obstacle_bar, 0.34 * radius)));
}

void append_map_base(const Scene& scene, const Camera& camera, const SceneStyle& style,
                     DrawList* out) {
  const auto page = [&](int node) {
    const Point w = scene.nodes[static_cast<size_t>(node)];
    return camera.to_page(w.x, w.y);
  };
  const Stroke road = solid_stroke(style.road, style.u(style.road_width), true);
  for (const SceneRoad& r : scene.roads) {
    if (r.via.empty()) {
      out->add(line_shape(page(r.a), page(r.b), road));
      continue;
    }
    PathShape curve = line_shape(page(r.a), page(r.b), road);  // a curved road: its polyline
    curve.points.clear();
    curve.points.push_back(page(r.a));
    for (const Point& p : r.via) curve.points.push_back(camera.to_page(p.x, p.y));
    curve.points.push_back(page(r.b));
    out->add(std::move(curve));
  }

  std::vector<char> covered(scene.nodes.size(), 0);  // under an active obstacle's disc
  for (const SceneObstacle& o : scene.obstacles) {
    if (o.active) {
      covered[static_cast<size_t>(o.node)] = 1;
    } else {
      out->add(ring(page(o.node), style.u(style.obstacle_radius), style.cleared_obstacle,
                    style.u(style.cleared_width)));
    }
  }
  for (size_t v = 0; v < scene.nodes.size(); ++v) {
    if (!covered[v])
      out->add(disc(page(static_cast<int>(v)), style.u(style.node_radius), style.node));
  }
}

void append_map_over_base(const Scene& scene, const Camera& camera, const SceneStyle& style,
                          DrawList* out) {
  const auto page = [&](int node) {
    const Point w = scene.nodes[static_cast<size_t>(node)];
    return camera.to_page(w.x, w.y);
  };
  // False reports: dashed rings, apart from the real obstacles' discs and rings.
  for (int node : scene.false_obstacles) {
    CircleShape c = ring(page(node), style.u(style.obstacle_radius), style.false_obstacle,
                         style.u(style.false_obstacle_width));
    for (double d : style.false_dash) c.stroke.dash.push_back(style.u(d));
    out->add(std::move(c));
  }
  // Memories as rings, one size per focused vehicle so that two never hide each other.
  for (size_t k = 0; k < scene.memories.size(); ++k) {
    const SceneMemory& m = scene.memories[k];
    const double r =
        style.u(style.memory_radius + 1.8 * style.memory_width * static_cast<double>(k));
    for (size_t n = 0; n < m.nodes.size(); ++n) {
      // A decaying entry pales as it ages; a false report's ring is dashed.
      const Color color =
          m.fade.empty() ? m.color : lighten(m.color, style.memory_faded * m.fade[n]);
      CircleShape c = ring(page(m.nodes[n]), r, color, style.u(style.memory_width));
      if (!m.false_report.empty() && m.false_report[n]) {
        for (double d : style.false_dash) c.stroke.dash.push_back(style.u(d));
      }
      out->add(std::move(c));
    }
  }
  for (const SceneObstacle& o : scene.obstacles) {
    if (!o.active) continue;
    append_obstacle(page(o.node), style.u(style.obstacle_radius), style, out);
  }
  for (const SceneTrail& t : scene.trails) append_trail(scene, t, camera, style, out);
  for (const SceneRoute& r : scene.routes) append_route(scene, r, camera, style, out);
  // Muted vehicles lowest, focused ones on top.
  for (int pass = 0; pass < 3; ++pass) {
    for (const SceneVehicle& v : scene.vehicles) {
      const int level = v.focused ? 2 : v.muted ? 0 : 1;
      if (level == pass) append_vehicle(v, camera, style, out);
    }
  }
}

void append_scene_map(const Scene& scene, const Camera& camera, const SceneStyle& style,
                      DrawList* out) {
  out->add(PushClip{camera.viewport()});
  append_map_base(scene, camera, style, out);
  append_map_over_base(scene, camera, style, out);
  out->add(PopClip{});
}

void append_scene_labels(const Scene& scene, const Camera& camera, const SceneStyle& style,
                         DrawList* out) {
  if (!scene.node_labels && !scene.vehicle_labels) return;
  out->add(PushClip{camera.viewport()});
  if (scene.node_labels) {
    for (size_t v = 0; v < scene.nodes.size(); ++v) {
      const Point p = camera.to_page(scene.nodes[v].x, scene.nodes[v].y);
      TextShape t;
      t.text = scene.node_names ? (*scene.node_names)(static_cast<int>(v)) : std::to_string(v);
      t.position = {p.x + style.u(2.2), p.y - style.u(1.6)};
      t.size = style.u(style.label_size);
      t.color = style.label;
      t.valign = VAlign::kBottom;
      out->add(std::move(t));
    }
  }
  if (scene.vehicle_labels) {
    std::vector<LabelledVehicle> shown;
    for (const SceneVehicle& v : scene.vehicles) {
      if (!v.muted) shown.push_back({v.id, camera.to_page(v.x, v.y)});
    }
    // Labels closer than about three digits sideways or a line and a half up or down overlap.
    const double size = style.u(style.label_size);
    for (const VehicleLabel& label : group_vehicle_labels(shown, 1.8 * size, 1.4 * size)) {
      const Point p = label.at;
      TextShape t;
      t.text = label.text;
      t.position = {p.x, p.y - style.u(style.vehicle_length) * 0.75};
      t.size = style.u(style.label_size);
      t.weight = FontWeight::kBold;
      t.color = style.hud_text;
      t.halign = HAlign::kCenter;
      t.valign = VAlign::kBottom;
      out->add(std::move(t));
    }
  }
  out->add(PopClip{});
}

}  // namespace loopscope
