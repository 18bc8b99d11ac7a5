#pragma once
// One simulation event as a plain struct, and the handler the engine reports it to.
// The engine never formats anything: the trace writer (sim/io/trace_writer.h) and tests
// are handlers (leveldb's WriteBatch::Handler pattern). The trace's names for the types and
// reasons are the trace format's (sim/io/trace_format.h), not the model's.

#include <span>

namespace loopscope {

enum class EventType {
  kDepart,
  kMove,
  kArrive,
  kBlocked,
  kBroadcast,
  kReceive,
  kReroute,
  kBacktrack,
  kUnblocked,
  kFinish,
  kObstacleOn,
  kObstacleOff,
};
inline constexpr int kEventTypeCount = static_cast<int>(EventType::kObstacleOff) + 1;

enum class RerouteReason { kMessage, kSelf };
enum class UnblockReason { kWaited, kCleared, kRerouted };

struct Event {
  EventType type = EventType::kArrive;
  double t = 0.0;
  int vehicle = -1;  // -1 for obstacle_on/off
  // depart, arrive, blocked, broadcast, receive, unblocked, finish, obstacle_on/off:
  // the node; reroute: `at`, the node the recalculation starts from.
  int node = -1;
  int from = -1, to = -1;  // move, backtrack
  double arrive_s = 0.0;   // move, backtrack
  int sender = -1;         // receive
  RerouteReason reroute_reason = RerouteReason::kMessage;
  UnblockReason unblock_reason = UnblockReason::kWaited;
  // depart and reroute. Views into the engine's buffers, valid only during the call.
  std::span<const int> route;
  bool route_found = true;        // reroute: false means route is null
  std::span<const int> excluded;  // reroute: ascending, start and destination removed
};

class EventSink {
 public:
  virtual ~EventSink() = default;
  virtual void on_event(const Event& event) = 0;
};

}  // namespace loopscope
