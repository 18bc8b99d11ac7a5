#include "render/scene/vehicle_path.h"

#include <algorithm>
#include <cmath>

namespace loopscope {

namespace {

bool is_movement(VehiclePhase kind) {
  return kind == VehiclePhase::kMoving || kind == VehiclePhase::kBacktracking;
}

void add_point(double x, double y, double t, std::vector<PathPoint>* out) {
  if (!out->empty() && out->back().x == x && out->back().y == y) {
    out->back().t = t;  // standing still: only when it was last there
    return;
  }
  out->push_back({x, y, t});
}

}  // namespace

void vehicle_path(const Timeline& timeline, int vehicle, double t0, double t1, double max_step_s,
                  std::vector<PathPoint>* out) {
  out->clear();
  if (!timeline.header().traces_vehicle(vehicle) || t1 < t0) return;
  const Network& g = timeline.header().network;
  const std::span<const Segment> segments = timeline.segments(vehicle);
  const size_t first = timeline.segment_index_at(vehicle, t0);
  const size_t last = timeline.segment_index_at(vehicle, t1);
  for (size_t k = first; k <= last; ++k) {
    const Segment& s = segments[k];
    if (s.kind == VehiclePhase::kNotDeparted) continue;
    // The segment holds from its t0 until the next one starts.
    const double holds_until = k + 1 < segments.size() ? segments[k + 1].t0 : t1;
    const double a = std::max(t0, s.t0);
    const double b = std::min(t1, holds_until);
    if (!is_movement(s.kind)) {
      const Node& n = g.node(s.to);
      add_point(n.x, n.y, std::max(a, b), out);
      continue;
    }
    if (b < a) continue;
    const Node& from = g.node(s.from);
    const Node& to = g.node(s.to);
    const double span = s.t1 - s.t0;
    // As replay/state.cpp interpolates, so the trail ends exactly under the vehicle.
    const auto at = [&](double t) {
      const double f = span > 0 ? std::clamp((t - s.t0) / span, 0.0, 1.0) : 1.0;
      add_point(from.x + (to.x - from.x) * f, from.y + (to.y - from.y) * f, t, out);
    };
    const double e = std::max(a, std::min(b, s.t1));  // past arrival it stands at `to`
    const int pieces = std::isfinite(max_step_s) && e - a > max_step_s
                           ? static_cast<int>(std::ceil((e - a) / max_step_s))
                           : 1;
    for (int p = 0; p <= pieces; ++p) at(a + (e - a) * p / pieces);
  }
}

}  // namespace loopscope
