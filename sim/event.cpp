#include "sim/event.h"

namespace loopscope {

const char* event_type_name(EventType type) {
  switch (type) {
    case EventType::kDepart: return "depart";
    case EventType::kMove: return "move";
    case EventType::kArrive: return "arrive";
    case EventType::kBlocked: return "blocked";
    case EventType::kBroadcast: return "broadcast";
    case EventType::kReceive: return "receive";
    case EventType::kReroute: return "reroute";
    case EventType::kBacktrack: return "backtrack";
    case EventType::kUnblocked: return "unblocked";
    case EventType::kFinish: return "finish";
    case EventType::kObstacleOn: return "obstacle_on";
    case EventType::kObstacleOff: return "obstacle_off";
  }
  return "?";
}

const char* reroute_reason_name(RerouteReason reason) {
  return reason == RerouteReason::kMessage ? "message" : "self";
}

const char* unblock_reason_name(UnblockReason reason) {
  switch (reason) {
    case UnblockReason::kWaited: return "waited";
    case UnblockReason::kCleared: return "cleared";
    case UnblockReason::kRerouted: return "rerouted";
  }
  return "?";
}

}  // namespace loopscope
