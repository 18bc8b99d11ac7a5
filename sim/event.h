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
  // Beyond the paper (docs/model.md): only mechanisms that are off by default make these.
  kForget,       // an entry leaves O_i (it lapsed, or was refuted)
  kLost,         // a message that did not reach a receiver (out of range, lost)
  kReject,       // a report a receiver heard and did not believe (consensus, reputation)
  kRelay,        // a receiver passes a report on (one hop)
  kFalseReport,  // an attacker reports an obstacle that is not there
  kRefute,       // a vehicle finds a remembered node open and says so
};
inline constexpr int kEventTypeCount = static_cast<int>(EventType::kRefute) + 1;

enum class RerouteReason { kMessage, kSelf };
enum class UnblockReason { kWaited, kCleared, kRerouted, kPassed };  // kPassed: a partial obstacle
enum class ForgetReason { kExpired, kRefuted };
enum class LostReason { kRange, kLoss };
enum class RejectReason { kConsensus, kReputation };

struct Event {
  EventType type = EventType::kArrive;
  double t = 0.0;
  int vehicle = -1;  // -1 for obstacle_on/off
  // depart, arrive, blocked, broadcast, receive, unblocked, finish, obstacle_on/off, forget,
  // lost, reject, relay, false_report, refute: the node; reroute: `at`, the node the
  // recalculation starts from.
  int node = -1;
  int from = -1, to = -1;  // move, backtrack
  double arrive_s = 0.0;   // move, backtrack
  int sender = -1;         // receive, lost, reject: who sent it; relay: who sent it first
  RerouteReason reroute_reason = RerouteReason::kMessage;
  UnblockReason unblock_reason = UnblockReason::kWaited;
  ForgetReason forget_reason = ForgetReason::kExpired;
  LostReason lost_reason = LostReason::kRange;
  RejectReason reject_reason = RejectReason::kConsensus;
  // depart and reroute. Views into the engine's buffers, valid only during the call.
  std::span<const int> route;
  bool route_found = true;         // reroute: false means route is null
  std::span<const int> excluded;   // reroute: ascending, start and destination removed
  std::span<const int> penalized;  // reroute: nodes that cost instead (ascending; often none)
};

class EventSink {
 public:
  virtual ~EventSink() = default;
  virtual void on_event(const Event& event) = 0;
};

}  // namespace loopscope
