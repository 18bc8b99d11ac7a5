#include "replay/vehicle_story.h"

#include <algorithm>
#include <utility>

#include "replay/trace_reader.h"

namespace loopscope {

std::vector<double> VehicleStory::encounter_times() const {
  std::vector<double> out;
  for (const StoryEvent& e : events) {
    if (e.kind == StoryKind::kBlocked) out.push_back(e.t);
  }
  return out;
}

std::vector<double> VehicleStory::reroute_times() const {
  std::vector<double> out;
  for (const StoryEvent& e : events) {
    if (e.kind == StoryKind::kReroute) out.push_back(e.t);
  }
  return out;
}

double VehicleStory::finish_s() const {
  for (const StoryEvent& e : events) {
    if (e.kind == StoryKind::kFinish) return e.t;
  }
  return -1.0;
}

StoryRecorder::StoryRecorder(int vehicle_count, std::vector<int> vehicles)
    : slot_(static_cast<size_t>(std::max(0, vehicle_count)), -1) {
  if (vehicles.empty()) {
    for (int v = 0; v < vehicle_count; ++v) vehicles.push_back(v);
  }
  for (int v : vehicles) {
    if (v < 0 || v >= vehicle_count || slot_[static_cast<size_t>(v)] >= 0) continue;
    slot_[static_cast<size_t>(v)] = static_cast<int>(tracked_.size());
    tracked_.emplace_back();
    tracked_.back().story.vehicle = v;
  }
}

StoryRecorder::Tracked* StoryRecorder::tracked(int vehicle) {
  if (vehicle < 0 || vehicle >= static_cast<int>(slot_.size())) return nullptr;
  const int k = slot_[static_cast<size_t>(vehicle)];
  return k < 0 ? nullptr : &tracked_[static_cast<size_t>(k)];
}

const VehicleStory& StoryRecorder::story(int vehicle) const {
  return tracked_[static_cast<size_t>(slot_[static_cast<size_t>(vehicle)])].story;
}

void StoryRecorder::on_event(const Event& e) {
  Tracked* v = tracked(e.vehicle);
  if (!v) return;
  std::vector<StoryEvent>& events = v->story.events;
  const int heard = std::exchange(v->heard, -1);
  StoryEvent s;
  s.t = e.t;
  s.node = e.node;
  switch (e.type) {
    case EventType::kDepart:
      s.kind = StoryKind::kDepart;
      s.destination = e.route.empty() ? -1 : e.route.back();
      break;
    case EventType::kBlocked: {
      s.kind = StoryKind::kBlocked;
      auto it = std::lower_bound(v->blocked.begin(), v->blocked.end(), std::make_pair(e.node, 0));
      if (it == v->blocked.end() || it->first != e.node) it = v->blocked.insert(it, {e.node, 0});
      s.nth = ++it->second;
      break;
    }
    case EventType::kReceive:
      v->heard = e.node;  // told with the reroute it may cause next
      return;
    case EventType::kReroute:
      s.kind = StoryKind::kReroute;
      s.reason = e.reroute_reason;
      s.route_found = e.route_found;
      s.excluded.assign(e.excluded.begin(), e.excluded.end());
      if (e.route_found) s.route.assign(e.route.begin(), e.route.end());
      if (e.reroute_reason == RerouteReason::kMessage) s.heard = heard;
      break;
    case EventType::kUnblocked:
      if (e.unblock_reason == UnblockReason::kRerouted) return;  // part of the reroute before
      s.kind = StoryKind::kUnblocked;
      s.unblock = e.unblock_reason;
      break;
    case EventType::kBacktrack:
      // The self trigger's move back: the reroute just before, at the same t, tells it.
      if (!events.empty() && events.back().kind == StoryKind::kReroute && events.back().t == e.t) {
        events.back().backtrack_to = e.to;
      }
      return;
    case EventType::kFinish:
      s.kind = StoryKind::kFinish;
      break;
    case EventType::kMove:
    case EventType::kArrive:
    case EventType::kBroadcast:
    case EventType::kObstacleOn:
    case EventType::kObstacleOff:
    // The mechanisms beyond the paper (docs/model.md) are not captioned: a loop video tells
    // the paper's story, and replay events lists these.
    case EventType::kForget:
    case EventType::kLost:
    case EventType::kReject:
    case EventType::kRelay:
    case EventType::kFalseReport:
    case EventType::kRefute:
      return;
  }
  events.push_back(std::move(s));
}

Status read_vehicle_story(const std::string& path, int vehicle, VehicleStory* out) {
  TraceReader reader;
  if (Status s = reader.open(path); !s.ok()) return s;
  const int n = reader.header().vehicle_count();
  if (vehicle < 0 || vehicle >= n) {
    return Status::NotFound(path + ": no vehicle " + std::to_string(vehicle) + " (" +
                            std::to_string(n) + " vehicles)");
  }
  StoryRecorder recorder(n, {vehicle});
  TraceEventLine line;
  while (reader.next(&line)) recorder.on_event(line.event);
  if (!reader.status().ok()) return reader.status();
  *out = recorder.story(vehicle);
  return Status::Ok();
}

}  // namespace loopscope
