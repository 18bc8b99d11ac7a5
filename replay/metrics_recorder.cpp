#include "replay/metrics_recorder.h"

#include <algorithm>

#include "sim/io/trace_format.h"
#include "sim/router.h"

namespace loopscope {

MetricsRecorder::MetricsRecorder(const TraceHeader& header)
    : header_(header), v_(header.scenario.vehicles.size()) {
  for (int i = 0; i < header.vehicle_count(); ++i) traced_ += header.traces_vehicle(i) ? 1 : 0;
}

void MetricsRecorder::on_event(const Event& e) {
  last_t_ = e.t;
  if (is_message_event(e.type)) ++messages_;
  // Which messages carry a false report: the attackers', and what relays pass on of them.
  if (e.type == EventType::kFalseReport ||
      (e.type == EventType::kRelay && false_sends_.count({e.sender, e.node}))) {
    false_sends_.insert({e.vehicle, e.node});
  }
  if (e.vehicle < 0 || !header_.traces_vehicle(e.vehicle)) return;
  Vehicle& v = v_[e.vehicle];
  switch (e.type) {
    case EventType::kDepart:
      v.departed = true;
      break;
    case EventType::kMove:
    case EventType::kBacktrack:
      v.moving = true;
      v.arc_from = e.from;
      v.arc_to = e.to;
      v.arc_t0 = e.t;
      v.arc_t1 = e.arrive_s;
      if (e.type == EventType::kBacktrack) ++v.m.backtracks;
      break;
    case EventType::kArrive:
      v.moving = false;
      v.m.distance_m += header_.network.distance_m(v.arc_from, v.arc_to);
      break;
    case EventType::kBlocked: {
      ++v.m.encounters;
      auto it = std::lower_bound(v.blocked_at.begin(), v.blocked_at.end(), e.node);
      if (it != v.blocked_at.end() && *it == e.node) {
        ++v.m.repeat_encounters;
      } else {
        v.blocked_at.insert(it, e.node);
      }
      v.blocked = true;
      v.blocked_since = e.t;
      break;
    }
    case EventType::kUnblocked:
      v.blocked = false;
      v.m.wait_s += e.t - v.blocked_since;
      break;
    case EventType::kReroute:
      ++v.m.recalculations;
      break;
    case EventType::kFinish:
      v.m.finished = true;
      v.m.travel_s = e.t - header_.scenario.vehicles[e.vehicle].depart_s;
      ++finished_;
      break;
    case EventType::kReceive:
      if (false_sends_.count({e.sender, e.node})) ++v.m.false_avoidances;
      break;
    default:
      break;
  }
}

RunMetrics MetricsRecorder::finish(double horizon_s) const {
  RunMetrics run;
  Router router(header_.network);
  std::vector<int> path;
  for (size_t i = 0; i < v_.size(); ++i) {
    if (!header_.traces_vehicle(static_cast<int>(i))) continue;
    const Vehicle& v = v_[i];
    VehicleMetrics m = v.m;
    if (!m.finished) {  // as the engine's finish_at_horizon
      m.travel_s = std::max(0.0, horizon_s - header_.scenario.vehicles[i].depart_s);
      if (v.blocked) {
        m.wait_s += horizon_s - v.blocked_since;
      } else if (v.moving && v.arc_t1 > v.arc_t0) {
        const double part = (horizon_s - v.arc_t0) / (v.arc_t1 - v.arc_t0);
        m.distance_m +=
            header_.network.distance_m(v.arc_from, v.arc_to) * std::clamp(part, 0.0, 1.0);
      }
    }
    // The engine's detour: travel time against the free-flow time of the trip.
    const VehicleSpec& trip = header_.scenario.vehicles[i];
    double free_flow = 0.0;
    if (router.shortest_path(trip.source, trip.destination, {}, &path)) {
      for (size_t k = 0; k + 1 < path.size(); ++k) {
        free_flow += header_.network.arc_travel_s(path[k], path[k + 1]);
      }
    }
    m.detour_s = m.travel_s - free_flow;
    run.vehicles.push_back(m);
  }
  run.end_s = all_finished() ? last_t_ : horizon_s;
  run.messages = messages_;
  compute_run_means(&run);
  return run;
}

}  // namespace loopscope
