#include "replay/event_rules.h"

#include <algorithm>
#include <cmath>
#include <span>
#include <string>
#include <vector>

#include "sim/base/number_text.h"
#include "sim/io/trace_format.h"
#include "sim/vehicle_phase.h"

namespace loopscope {

namespace {

// Times that the model computes as sums (arrive_s = t + travel_s) are compared with a
// relative tolerance, so a trace from another correct implementation is not refused for
// its last bit.
bool near(double a, double b) {
  return std::fabs(a - b) <= 1e-9 * std::max({1.0, std::fabs(a), std::fabs(b)});
}

std::string num(double x) { return json_number(x); }
std::string str(int64_t x) { return std::to_string(x); }

// What the vehicle's next event must be, when the model says so (docs/model.md's sequences
// happen inside one engine step: nothing of that vehicle comes between).
enum class Expect : uint8_t { kAny, kMove, kFinish, kBlocked, kUnblockedRerouted, kBacktrack };

// The event type each expectation waits for.
EventType expected_type(Expect e) {
  switch (e) {
    case Expect::kMove:
      return EventType::kMove;
    case Expect::kFinish:
      return EventType::kFinish;
    case Expect::kBlocked:
      return EventType::kBlocked;
    case Expect::kUnblockedRerouted:
      return EventType::kUnblocked;
    case Expect::kBacktrack:
    case Expect::kAny:
      break;
  }
  return EventType::kBacktrack;
}

struct VehicleRules {
  // kNotDeparted, kAtNode, kMoving, kBacktracking, kBlocked or kFinished.
  VehiclePhase phase = VehiclePhase::kNotDeparted;
  Expect expect = Expect::kAny;
  int node = -1;  // kAtNode, kBlocked: where it is; moving: the head of its movement
  int arc_from = -1;
  double arrive_s = 0.0;
  int64_t since_line = 0;  // the line that put it in its phase
  double blocked_t = 0.0;
  int prev_node = -1;        // p_prev: where its last movement came from
  double last_move_s = 0.0;  // travel time of its last move (a backtrack takes it)
  std::vector<int> route;    // planned route; route[next] is the decision node
  size_t next = 0;
};

std::string where(const VehicleRules& r) {
  switch (r.phase) {
    case VehiclePhase::kNotDeparted:
      return "has not departed";
    case VehiclePhase::kAtNode:
      return "is at node " + str(r.node) + " (line " + str(r.since_line) + ")";
    case VehiclePhase::kMoving:
    case VehiclePhase::kBacktracking:
      return std::string("is ") +
             (r.phase == VehiclePhase::kBacktracking ? "backtracking" : "on its way") + " from " +
             str(r.arc_from) + " to " + str(r.node) + " (line " + str(r.since_line) + ")";
    case VehiclePhase::kBlocked:
      return "is blocked at node " + str(r.node) + " (line " + str(r.since_line) + ")";
    case VehiclePhase::kFinished:
      return "has finished (line " + str(r.since_line) + ")";
    case VehiclePhase::kNotInTrace:
      break;
  }
  return "?";
}

const char* expected_word(Expect e) {
  switch (e) {
    case Expect::kMove:
      return "move";
    case Expect::kFinish:
      return "finish";
    case Expect::kBlocked:
      return "blocked";
    case Expect::kUnblockedRerouted:
      return "unblocked (rerouted)";
    case Expect::kBacktrack:
      return "backtrack";
    case Expect::kAny:
      break;
  }
  return "?";
}

Status fail(const Event& e, const char* field, const std::string& what) {
  std::string name = event_type_name(e.type);
  if (field) name += std::string(".") + field;
  return Status::Corrupt(name + ": " + what);
}

}  // namespace

// One handler per event type, as the engine has one per step: each checks the event
// against the vehicle's rules and takes it in.
struct EventRules::Impl {
  explicit Impl(const TraceHeader& header) : h(header), g(header.network) {
    v.resize(h.scenario.vehicles.size());
    const size_t n = static_cast<size_t>(g.node_count());
    active.assign(n, 0);
    open_window.assign(n, -1);
    const size_t k = h.scenario.obstacles.size();
    opened.assign(k, 0);
    closed.assign(k, 0);
    broadcast_line.assign(k, 0);
  }

  const TraceHeader& h;
  const Network& g;
  std::vector<VehicleRules> v;
  std::vector<int> active;       // per node: open obstacle windows
  std::vector<int> open_window;  // per node: the window opened last
  std::vector<char> opened, closed;
  std::vector<int64_t> broadcast_line;  // per window: the line of its broadcast, 0: none
  double broadcast_t = -1.0;
  int broadcast_node = -1, broadcast_sender = -1;
  int64_t broadcast_at = 0;

  // What a handler sees: the event, its vehicle's rules and trip.
  struct Step {
    const Event& e;
    int64_t line;
    int i;
    VehicleRules& r;
    const VehicleSpec& spec;
    bool traced;
  };

  Status out_of_sequence(const Step& s) const {
    if (s.r.expect != Expect::kAny) {
      return fail(s.e, nullptr,
                  "vehicle " + str(s.i) + " " + where(s.r) + ": its next event must be " +
                      expected_word(s.r.expect));
    }
    return fail(s.e, nullptr, "vehicle " + str(s.i) + " " + where(s.r));
  }

  Status check_route(const Event& e, const char* field, int start, int destination) const {
    const std::span<const int> route = e.route;
    if (route.front() != start) {
      return fail(e, field, "starts at node " + str(route.front()) + ", not at " + str(start));
    }
    if (route.back() != destination) {
      return fail(
          e, field,
          "ends at node " + str(route.back()) + ", not at the destination " + str(destination));
    }
    for (size_t k = 0; k + 1 < route.size(); ++k) {
      if (g.arc_travel_s(route[k], route[k + 1]) < 0) {
        return fail(e, field,
                    "no arc " + str(route[k]) + "->" + str(route[k + 1]) + " (route[" +
                        str(static_cast<int64_t>(k)) + "], route[" +
                        str(static_cast<int64_t>(k + 1)) + "])");
      }
    }
    return Status::Ok();
  }

  Status obstacle(const Event& e) {
    const bool on = e.type == EventType::kObstacleOn;
    const auto& windows = h.scenario.obstacles;
    for (size_t k = 0; k < windows.size(); ++k) {
      const ObstacleSpec& w = windows[k];
      if (w.node != e.node) continue;
      if (on && !opened[k] && near(w.appear_s, e.t)) {
        opened[k] = 1;
        ++active[e.node];
        open_window[e.node] = static_cast<int>(k);
        return Status::Ok();
      }
      if (!on && opened[k] && !closed[k] && std::isfinite(w.clear_s) && near(w.clear_s, e.t)) {
        closed[k] = 1;
        --active[e.node];
        return Status::Ok();
      }
    }
    return fail(e, "node",
                std::string("no obstacle window of the header ") + (on ? "opens" : "closes") +
                    " at node " + str(e.node) + " at t " + num(e.t));
  }

  Status depart(const Step& s) {
    const Event& e = s.e;
    VehicleRules& r = s.r;
    if (r.phase != VehiclePhase::kNotDeparted) return out_of_sequence(s);
    if (e.node != s.spec.source) {
      return fail(e, "node",
                  str(e.node) + " is not vehicle " + str(s.i) + "'s source " + str(s.spec.source));
    }
    if (!near(e.t, s.spec.depart_s)) {
      return fail(e, "t",
                  num(e.t) + " is not vehicle " + str(s.i) + "'s depart_s " + num(s.spec.depart_s));
    }
    if (Status st = check_route(e, "route", s.spec.source, s.spec.destination); !st.ok()) {
      return st;
    }
    r.route.assign(e.route.begin(), e.route.end());
    r.next = 0;
    r.phase = VehiclePhase::kAtNode;
    r.node = s.spec.source;
    r.expect = Expect::kMove;
    return Status::Ok();
  }

  Status move(const Step& s) {
    const Event& e = s.e;
    VehicleRules& r = s.r;
    if (r.expect != Expect::kMove) return out_of_sequence(s);
    if (e.from != r.node) {
      return fail(e, "from",
                  "vehicle " + str(s.i) + " is at node " + str(r.node) + ", not " + str(e.from));
    }
    const double travel = g.arc_travel_s(e.from, e.to);
    if (travel < 0) {
      return fail(e, nullptr, "no arc " + str(e.from) + "->" + str(e.to) + " in the network");
    }
    if (r.next + 1 >= r.route.size() || r.route[r.next] != e.from) {
      return fail(
          e, "from",
          "vehicle " + str(s.i) + "'s planned route does not go on from node " + str(e.from));
    }
    if (r.route[r.next + 1] != e.to) {
      return fail(e, "to",
                  "vehicle " + str(s.i) + "'s planned route goes " + str(e.from) + "->" +
                      str(r.route[r.next + 1]) + ", not to " + str(e.to));
    }
    if (!near(e.arrive_s, e.t + travel)) {
      return fail(e, "arrive_s",
                  num(e.arrive_s) + " is not t + the travel_s of arc " + str(e.from) + "->" +
                      str(e.to) + " (" + num(e.t + travel) + ")");
    }
    ++r.next;
    r.phase = VehiclePhase::kMoving;
    r.arc_from = e.from;
    r.node = e.to;
    r.arrive_s = e.arrive_s;
    r.prev_node = e.from;
    r.last_move_s = travel;
    r.expect = Expect::kAny;
    return Status::Ok();
  }

  Status backtrack(const Step& s) {
    const Event& e = s.e;
    VehicleRules& r = s.r;
    if (r.expect != Expect::kBacktrack) return out_of_sequence(s);
    if (e.from != r.node) {
      return fail(e, "from",
                  "vehicle " + str(s.i) + " is at node " + str(r.node) + ", not " + str(e.from));
    }
    if (e.to != r.prev_node) {
      return fail(e, "to",
                  "vehicle " + str(s.i) + " came to node " + str(r.node) + " from " +
                      str(r.prev_node) + ", not from " + str(e.to));
    }
    if (!near(e.arrive_s, e.t + r.last_move_s)) {
      return fail(e, "arrive_s",
                  num(e.arrive_s) +
                      " is not t + the travel time of the movement that brought it here (" +
                      num(e.t + r.last_move_s) + ")");
    }
    r.phase = VehiclePhase::kBacktracking;
    r.arc_from = e.from;
    r.node = e.to;
    r.arrive_s = e.arrive_s;
    r.prev_node = e.from;
    r.expect = Expect::kAny;
    return Status::Ok();
  }

  Status arrive(const Step& s) {
    const Event& e = s.e;
    VehicleRules& r = s.r;
    if (!is_moving(r.phase)) return out_of_sequence(s);
    if (e.node != r.node) {
      return fail(e, "node",
                  "vehicle " + str(s.i) + " is on its way to " + str(r.node) + " (line " +
                      str(r.since_line) + "), not " + str(e.node));
    }
    if (!near(e.t, r.arrive_s)) {
      return fail(e, "t",
                  num(e.t) + " is not the arrive_s " + num(r.arrive_s) +
                      " of its movement at line " + str(r.since_line));
    }
    r.phase = VehiclePhase::kAtNode;
    r.expect = e.node == s.spec.destination ? Expect::kFinish
               : active[e.node] > 0         ? Expect::kBlocked
                                            : Expect::kMove;
    return Status::Ok();
  }

  Status blocked(const Step& s) {
    const Event& e = s.e;
    VehicleRules& r = s.r;
    if (r.expect != Expect::kBlocked) return out_of_sequence(s);
    if (e.node != r.node) {
      return fail(
          e, "node",
          "vehicle " + str(s.i) + " arrived at node " + str(r.node) + ", not " + str(e.node));
    }
    r.phase = VehiclePhase::kBlocked;
    r.blocked_t = e.t;
    r.expect = Expect::kAny;
    return Status::Ok();
  }

  // The sender's own phase is unchanged.
  Status broadcast(const Step& s) {
    const Event& e = s.e;
    const VehicleRules& r = s.r;
    if (!h.config.comm) return fail(e, nullptr, "the header's config has comm off");
    if (active[e.node] == 0) return fail(e, "node", "no obstacle is active at node " + str(e.node));
    if (s.traced &&
        !(r.phase == VehiclePhase::kBlocked && r.node == e.node && near(r.blocked_t, e.t))) {
      return fail(e, nullptr,
                  "vehicle " + str(s.i) + " was not blocked at node " + str(e.node) +
                      " at this t: it " + where(r));
    }
    const int window = open_window[e.node];
    if (broadcast_line[window]) {
      return fail(e, "node",
                  "the obstacle at node " + str(e.node) + " was already broadcast (line " +
                      str(broadcast_line[window]) + ")");
    }
    broadcast_line[window] = s.line;
    broadcast_t = e.t;
    broadcast_node = e.node;
    broadcast_sender = s.i;
    broadcast_at = s.line;
    return Status::Ok();
  }

  // The receiver's phase is unchanged.
  Status receive(const Step& s) {
    const Event& e = s.e;
    if (!h.receive_events) return fail(e, nullptr, "the header says \"receive_events\":false");
    if (e.sender == s.i) return fail(e, "sender", "vehicle " + str(s.i) + " is the sender");
    if (!(broadcast_at > 0 && near(broadcast_t, e.t) && broadcast_node == e.node &&
          broadcast_sender == e.sender)) {
      return fail(e, nullptr,
                  "no broadcast of node " + str(e.node) + " by vehicle " + str(e.sender) +
                      " at t " + num(e.t));
    }
    if (s.r.phase == VehiclePhase::kFinished) return out_of_sequence(s);
    return Status::Ok();
  }

  // A self reroute: from p_prev, reroute_after_s after the blocking arrival.
  Status self_reroute(const Step& s) const {
    const Event& e = s.e;
    const VehicleRules& r = s.r;
    if (!h.config.self_reroute) {
      return fail(e, "reason", "the header's config has self_reroute off");
    }
    if (r.phase != VehiclePhase::kBlocked) return out_of_sequence(s);
    if (!near(e.t, r.blocked_t + h.config.reroute_after_s)) {
      return fail(
          e, "t",
          num(e.t) + " is not reroute_after_s after the blocking arrival at " + num(r.blocked_t));
    }
    if (e.node != r.prev_node) {
      return fail(e, "at",
                  "a self reroute starts from p_prev " + str(r.prev_node) + ", not " + str(e.node));
    }
    return Status::Ok();
  }

  // A message reroute: from the decision node, at a broadcast's t.
  Status message_reroute(const Step& s) const {
    const Event& e = s.e;
    const VehicleRules& r = s.r;
    if (!h.config.comm) return fail(e, "reason", "the header's config has comm off");
    if (!is_moving(r.phase) && r.phase != VehiclePhase::kBlocked) return out_of_sequence(s);
    if (!(broadcast_at > 0 && near(broadcast_t, e.t))) {
      return fail(e, "reason", "a message reroute needs a broadcast at its t " + num(e.t));
    }
    if (e.node != r.node) {
      return fail(
          e, "at",
          "vehicle " + str(s.i) + "'s decision node is " + str(r.node) + ", not " + str(e.node));
    }
    return Status::Ok();
  }

  // The phase is unchanged; a route found replaces the plan.
  Status reroute(const Step& s) {
    const Event& e = s.e;
    VehicleRules& r = s.r;
    if (r.phase == VehiclePhase::kNotDeparted || r.phase == VehiclePhase::kFinished) {
      return out_of_sequence(s);
    }
    const bool self = e.reroute_reason == RerouteReason::kSelf;
    if (Status st = self ? self_reroute(s) : message_reroute(s); !st.ok()) return st;
    for (size_t k = 0; k < e.excluded.size(); ++k) {
      const int x = e.excluded[k];
      if (k > 0 && x <= e.excluded[k - 1]) {
        return fail(e, "excluded", "must be ascending and distinct");
      }
      if (x == e.node || x == s.spec.destination) {
        return fail(e, "excluded",
                    "holds node " + str(x) + ": the start and the destination are never excluded");
      }
    }
    if (e.route_found) {
      if (Status st = check_route(e, "route", e.node, s.spec.destination); !st.ok()) return st;
      r.route.assign(e.route.begin(), e.route.end());
      r.next = 0;
      if (self) r.expect = Expect::kUnblockedRerouted;
    }
    return Status::Ok();
  }

  // Whether the unblocked's reason is the one its spell allows.
  Status unblock_reason(const Step& s, bool rerouted) const {
    const Event& e = s.e;
    if (e.unblock_reason == UnblockReason::kRerouted) {
      if (!rerouted) {
        return fail(e, "reason", "\"rerouted\" without a self reroute that found a route");
      }
      return Status::Ok();
    }
    if (rerouted) {
      return fail(e, "reason", "the self reroute before it found a route: must be \"rerouted\"");
    }
    if (e.unblock_reason == UnblockReason::kWaited &&
        !near(e.t, s.r.blocked_t + h.config.clearance_s)) {
      return fail(
          e, "t",
          num(e.t) + " is not clearance_s after the blocking arrival at " + num(s.r.blocked_t));
    }
    if (e.unblock_reason == UnblockReason::kCleared && active[e.node] > 0) {
      return fail(e, "reason",
                  "\"cleared\", but an obstacle is still active at node " + str(e.node));
    }
    return Status::Ok();
  }

  Status unblocked(const Step& s) {
    const Event& e = s.e;
    VehicleRules& r = s.r;
    if (r.phase != VehiclePhase::kBlocked) return out_of_sequence(s);
    if (e.node != r.node) {
      return fail(
          e, "node",
          "vehicle " + str(s.i) + " is blocked at node " + str(r.node) + ", not " + str(e.node));
    }
    const bool rerouted = r.expect == Expect::kUnblockedRerouted;
    if (Status st = unblock_reason(s, rerouted); !st.ok()) return st;
    r.phase = VehiclePhase::kAtNode;
    r.expect = rerouted ? Expect::kBacktrack : Expect::kMove;
    return Status::Ok();
  }

  Status finish(const Step& s) {
    const Event& e = s.e;
    VehicleRules& r = s.r;
    if (r.expect != Expect::kFinish) return out_of_sequence(s);
    if (e.node != s.spec.destination) {
      return fail(e, "node",
                  str(e.node) + " is not vehicle " + str(s.i) + "'s destination " +
                      str(s.spec.destination));
    }
    r.phase = VehiclePhase::kFinished;
    r.expect = Expect::kAny;
    return Status::Ok();
  }

  // What every vehicle event is checked against before its own handler runs.
  Status check_common(const Step& s) const {
    const Event& e = s.e;
    if (!s.traced && e.type != EventType::kBroadcast) {
      return fail(e, "vehicle",
                  "vehicle " + str(s.i) + " is not in this clip (header.clip.vehicles)");
    }
    // Blocked where nothing is: say that, rather than what should have come instead.
    if (s.traced && e.type == EventType::kBlocked && s.r.phase == VehiclePhase::kAtNode &&
        e.node == s.r.node && active[e.node] == 0) {
      return fail(e, "node", "no obstacle is active at node " + str(e.node) + " at t " + num(e.t));
    }
    // Sequences that must not be interrupted (docs/model.md, one engine step each).
    if (s.traced && s.r.expect != Expect::kAny && e.type != expected_type(s.r.expect)) {
      return out_of_sequence(s);
    }
    return Status::Ok();
  }

  Status handle(const Step& s) {
    switch (s.e.type) {
      case EventType::kDepart:
        return depart(s);
      case EventType::kMove:
        return move(s);
      case EventType::kBacktrack:
        return backtrack(s);
      case EventType::kArrive:
        return arrive(s);
      case EventType::kBlocked:
        return blocked(s);
      case EventType::kBroadcast:
        return broadcast(s);
      case EventType::kReceive:
        return receive(s);
      case EventType::kReroute:
        return reroute(s);
      case EventType::kUnblocked:
        return unblocked(s);
      case EventType::kFinish:
        return finish(s);
      case EventType::kObstacleOn:
      case EventType::kObstacleOff:
        break;
    }
    return Status::Ok();
  }

  // Broadcast, receive and reroute leave the vehicle where it was: its phase line stays.
  static bool changes_phase(EventType type) {
    return type != EventType::kBroadcast && type != EventType::kReceive &&
           type != EventType::kReroute;
  }

  Status apply(const Event& e, int64_t line) {
    if (e.type == EventType::kObstacleOn || e.type == EventType::kObstacleOff) return obstacle(e);
    const int i = e.vehicle;
    const Step s{e, line, i, v[i], h.scenario.vehicles[i], h.traces_vehicle(i)};
    if (Status st = check_common(s); !st.ok()) return st;
    if (Status st = handle(s); !st.ok()) return st;
    if (changes_phase(e.type)) s.r.since_line = line;
    return Status::Ok();
  }

  Status check_end() const {
    for (size_t i = 0; i < v.size(); ++i) {
      if (!h.traces_vehicle(static_cast<int>(i))) continue;
      const VehicleRules& r = v[i];
      if (r.expect != Expect::kAny) {
        return Status::Corrupt("vehicle " + str(static_cast<int64_t>(i)) + " " + where(r) +
                               ": its next event must be " + expected_word(r.expect) +
                               ", but the events end");
      }
      const double depart = h.scenario.vehicles[i].depart_s;
      if (r.phase == VehiclePhase::kNotDeparted && depart <= h.config.horizon_s) {
        return Status::Corrupt("vehicle " + str(static_cast<int64_t>(i)) + " departs at " +
                               num(depart) + ", within the horizon, but has no depart event");
      }
    }
    return Status::Ok();
  }
};

EventRules::EventRules(const TraceHeader& header) : impl_(std::make_unique<Impl>(header)) {}
EventRules::~EventRules() = default;
Status EventRules::apply(const Event& event, int64_t line) { return impl_->apply(event, line); }
Status EventRules::check_end() const { return impl_->check_end(); }

}  // namespace loopscope
