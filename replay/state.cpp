#include "replay/state.h"

#include <algorithm>
#include <cmath>

namespace loopscope {

namespace {

double heading_of(const Network& g, int from, int to) {
  const Node& a = g.node(from);
  const Node& b = g.node(to);
  if (a.x == b.x && a.y == b.y) return 0.0;
  return std::atan2(b.y - a.y, b.x - a.x);
}

}  // namespace

void state_at(const Timeline& timeline, double t, TraceState* out) {
  const TraceHeader& h = timeline.header();
  const Network& g = h.network;
  out->t = t;
  out->vehicles.resize(static_cast<size_t>(timeline.vehicle_count()));
  for (int i = 0; i < timeline.vehicle_count(); ++i) {
    VehicleState& v = out->vehicles[static_cast<size_t>(i)];
    v.route.clear();
    v.memory.clear();
    v.memory_learned_s.clear();
    v.from = v.to = -1;
    v.t0 = v.t1 = 0.0;
    if (!h.traces_vehicle(i)) {
      v.status = VehiclePhase::kNotInTrace;
      v.node = h.scenario.vehicles[static_cast<size_t>(i)].source;
      v.x = g.node(v.node).x;
      v.y = g.node(v.node).y;
      v.heading = 0.0;
      v.recalculations = v.encounters = 0;
      continue;
    }
    const std::span<const Segment> segments = timeline.segments(i);
    const size_t k = timeline.segment_index_at(i, t);
    const Segment& s = segments[k];
    v.status = s.kind;
    if (is_moving(s.kind)) {
      // The engine's own interpolation, term for term, so positions agree to the bit.
      v.node = -1;
      v.from = s.from;
      v.to = s.to;
      v.t0 = s.t0;
      v.t1 = s.t1;
      const double span = s.t1 - s.t0;
      const double f = span > 0 ? std::clamp((t - s.t0) / span, 0.0, 1.0) : 1.0;
      const Node& a = g.node(s.from);
      const Node& b = g.node(s.to);
      v.x = a.x + (b.x - a.x) * f;
      v.y = a.y + (b.y - a.y) * f;
      v.heading = heading_of(g, s.from, s.to);
    } else {
      v.node = s.to;
      v.x = g.node(s.to).x;
      v.y = g.node(s.to).y;
      v.heading = 0.0;
      if (s.from >= 0) {
        v.heading = heading_of(g, s.from, s.to);
      } else {  // not moved yet: face along its first movement
        for (size_t n = k + 1; n < segments.size(); ++n) {
          if (is_moving(segments[n].kind)) {
            v.heading = heading_of(g, segments[n].from, segments[n].to);
            break;
          }
        }
      }
    }
    const std::span<const int> route = timeline.route_at(i, t);
    v.route.assign(route.begin(), route.end());
    thread_local std::vector<Timeline::MemoryEntry> entries;
    timeline.memory_entries_at(i, t, &entries);
    for (const Timeline::MemoryEntry& m : entries) {
      v.memory.push_back(m.node);
      v.memory_learned_s.push_back(m.learned_s);
    }
    v.recalculations = timeline.recalculations_at(i, t);
    v.encounters = static_cast<int>(s.encounters);
  }
  timeline.active_obstacles_at(t, &out->active_obstacles);
  out->counters = timeline.counters_at(t);
}

}  // namespace loopscope
