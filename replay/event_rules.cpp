#include "replay/event_rules.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <span>
#include <string>
#include <utility>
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
  bool comm = false, self_reroute = false;  // its configuration's (mixed adoption)
  Expect expect = Expect::kAny;
  int node = -1;  // kAtNode, kBlocked: where it is; moving: the head of its movement
  int arc_from = -1;
  double arrive_s = 0.0;
  int64_t since_line = 0;  // the line that put it in its phase
  double blocked_t = 0.0;
  double blocked_hold_s = 0.0;  // how long the obstacle holds it (clearance_s, or less: partial)
  double received_t = -1.0;     // when it last believed a report (receive)
  int received_node = -1;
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
  explicit Impl(const TraceHeader& header)
      : h(header), g(header.network), rules(header.config.mechanisms) {
    v.resize(h.scenario.vehicles.size());
    for (size_t i = 0; i < v.size(); ++i) {
      const Config c = h.vehicle_config(static_cast<int>(i));
      v[i].comm = c.comm;
      v[i].self_reroute = c.self_reroute;
    }
    const size_t n = static_cast<size_t>(g.node_count());
    active.assign(n, 0);
    open_window.assign(n, -1);
    const size_t k = h.scenario.obstacles.size();
    opened.assign(k, 0);
    closed.assign(k, 0);
    reporters.assign(k, {});
  }

  const TraceHeader& h;
  const Network& g;
  const Mechanisms& rules;
  std::vector<std::vector<int>> reporters;  // per window: who broadcast it
  // Every message sent so far, by (sender, node): when (receives follow latency_s later).
  std::map<std::pair<int, int>, std::vector<double>> sends;
  std::vector<VehicleRules> v;
  std::vector<int> active;       // per node: open obstacle windows
  std::vector<int> open_window;  // per node: the window opened last
  std::vector<char> opened, closed;
  double broadcast_t = -1.0;  // the last report sent (what a trace without receive lines heard)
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
    const double severity = h.scenario.obstacles[static_cast<size_t>(open_window[e.node])].severity;
    r.blocked_hold_s = severity < 1.0 ? severity * h.config.clearance_s : h.config.clearance_s;
    r.expect = Expect::kAny;
    return Status::Ok();
  }

  // The sender's own phase is unchanged.
  Status broadcast(const Step& s) {
    const Event& e = s.e;
    const VehicleRules& r = s.r;
    if (!r.comm) return fail(e, nullptr, "vehicle " + str(s.i) + "'s configuration has comm off");
    if (active[e.node] == 0) return fail(e, "node", "no obstacle is active at node " + str(e.node));
    if (s.traced &&
        !(r.phase == VehiclePhase::kBlocked && r.node == e.node && near(r.blocked_t, e.t))) {
      return fail(e, nullptr,
                  "vehicle " + str(s.i) + " was not blocked at node " + str(e.node) +
                      " at this t: it " + where(r));
    }
    // One message per window (the paper); the first k reporters under consensus k; every
    // encounter under confirmation.
    std::vector<int>& who = reporters[static_cast<size_t>(open_window[e.node])];
    if (rules.memory.policy != MemoryPolicy::kConfirmation) {
      if (static_cast<int>(who.size()) >= rules.trust.reporters_per_window() ||
          std::find(who.begin(), who.end(), s.i) != who.end()) {
        return fail(e, "node",
                    "the obstacle at node " + str(e.node) + " was already broadcast " +
                        (who.size() == 1 ? "by vehicle " + str(who[0]) : "enough times"));
      }
    }
    who.push_back(s.i);
    sent(s, s.i);
    return Status::Ok();
  }

  // A message goes out: receives may follow. The last report's t stands for what a trace
  // without receive lines heard.
  void sent(const Step& s, int sender) {
    sends[{sender, s.e.node}].push_back(s.e.t);
    if (s.e.type == EventType::kRefute) return;
    broadcast_t = s.e.t;
    broadcast_at = s.line;
  }

  // Whether `sender` sent a message of `node` `delay` before t.
  bool was_sent(int sender, int node, double t, double delay) const {
    auto it = sends.find({sender, node});
    if (it == sends.end()) return false;
    return std::any_of(it->second.rbegin(), it->second.rend(),
                       [&](double at) { return near(at + delay, t); });
  }

  // A message line about one receiver (receive, reject: at delivery; lost: at sending).
  Status heard(const Step& s, double delay) const {
    const Event& e = s.e;
    if (e.sender == s.i) return fail(e, "sender", "vehicle " + str(s.i) + " is the sender");
    if (!was_sent(e.sender, e.node, e.t, delay)) {
      return fail(e, nullptr,
                  "no broadcast of node " + str(e.node) + " by vehicle " + str(e.sender) +
                      (delay > 0 ? " at t " + num(e.t - delay) + " (latency_s before)"
                                 : " at t " + num(e.t)));
    }
    if (s.r.phase == VehiclePhase::kFinished) return out_of_sequence(s);
    if (!s.r.comm) return fail(e, nullptr, "vehicle " + str(s.i) + "'s configuration has comm off");
    return Status::Ok();
  }

  // The receiver's phase is unchanged.
  Status receive(const Step& s) {
    const Event& e = s.e;
    if (!h.receive_events) return fail(e, nullptr, "the header says \"receive_events\":false");
    if (Status st = heard(s, rules.comm.latency_s); !st.ok()) return st;
    s.r.received_t = e.t;
    s.r.received_node = e.node;
    return Status::Ok();
  }

  // The messages beyond the paper. None changes a phase.
  Status message_line(const Step& s) {
    const Event& e = s.e;
    switch (e.type) {
      case EventType::kReject:
        return heard(s, rules.comm.latency_s);
      case EventType::kLost:
        return heard(s, 0.0);
      case EventType::kRelay:
        if (!rules.comm.relay) return fail(e, nullptr, "the header's comm.relay is off");
        if (s.traced && !(near(s.r.received_t, e.t) && s.r.received_node == e.node)) {
          return fail(e, nullptr,
                      "vehicle " + str(s.i) + " did not hear node " + str(e.node) + " at this t");
        }
        sent(s, s.i);
        return Status::Ok();
      case EventType::kFalseReport: {
        const auto& reports = h.scenario.false_reports;
        const bool listed = std::any_of(reports.begin(), reports.end(), [&](const FalseReport& r) {
          return r.vehicle == s.i && r.node == e.node && near(r.t, e.t);
        });
        if (!listed) {
          return fail(e, nullptr,
                      "header.false_reports has no report of node " + str(e.node) + " by vehicle " +
                          str(s.i) + " at t " + num(e.t));
        }
        sent(s, s.i);
        return Status::Ok();
      }
      case EventType::kRefute:
        if (!rules.trust.refutes())
          return fail(e, nullptr, "the header's trust.defence refutes nothing");
        if (s.traced &&
            !(s.r.phase == VehiclePhase::kAtNode && s.r.node == e.node && active[e.node] == 0)) {
          return fail(e, "node",
                      "vehicle " + str(s.i) + " does not stand on an open node " + str(e.node) +
                          ": it " + where(s.r));
        }
        sent(s, s.i);
        return Status::Ok();
      default:  // forget: any moment of the trip
        if (s.r.phase == VehiclePhase::kFinished) return out_of_sequence(s);
        return Status::Ok();
    }
  }

  // A self reroute: from p_prev, reroute_after_s after the blocking arrival.
  Status self_reroute(const Step& s) const {
    const Event& e = s.e;
    const VehicleRules& r = s.r;
    if (!r.self_reroute) {
      return fail(e, "reason", "vehicle " + str(s.i) + "'s configuration has self_reroute off");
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
    if (!r.comm) return fail(e, "reason", "vehicle " + str(s.i) + "'s configuration has comm off");
    if (!is_moving(r.phase) && r.phase != VehiclePhase::kBlocked) return out_of_sequence(s);
    const bool heard_now =
        h.receive_events ? near(r.received_t, e.t) : broadcast_at > 0 && near(broadcast_t, e.t);
    if (!heard_now) {
      return fail(e, "reason", "a message reroute needs a report heard at its t " + num(e.t));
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
    const bool partial = s.r.blocked_hold_s != h.config.clearance_s;
    if (e.unblock_reason == UnblockReason::kWaited && partial) {
      return fail(e, "reason", "\"waited\" at a partial obstacle: must be \"passed\"");
    }
    if (e.unblock_reason == UnblockReason::kPassed && !partial) {
      return fail(e, "reason", "\"passed\" at an obstacle that blocks: must be \"waited\"");
    }
    if ((e.unblock_reason == UnblockReason::kWaited ||
         e.unblock_reason == UnblockReason::kPassed) &&
        !near(e.t, s.r.blocked_t + s.r.blocked_hold_s)) {
      return fail(e, "t",
                  num(e.t) + " is not " + (partial ? "severity * clearance_s" : "clearance_s") +
                      " after the blocking arrival at " + num(s.r.blocked_t));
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
    if (!s.traced && !is_message_event(e.type)) {
      return fail(e, "vehicle",
                  "vehicle " + str(s.i) + " is not in this clip (header.clip.vehicles)");
    }
    // Blocked where nothing is: say that, rather than what should have come instead.
    if (s.traced && e.type == EventType::kBlocked && s.r.phase == VehiclePhase::kAtNode &&
        e.node == s.r.node && active[e.node] == 0) {
      return fail(e, "node", "no obstacle is active at node " + str(e.node) + " at t " + num(e.t));
    }
    // Sequences that must not be interrupted (docs/model.md, one engine step each), but for
    // a refutation on the way through a node (forget, refute, then the move).
    const bool refuting = s.r.expect == Expect::kMove &&
                          (e.type == EventType::kForget || e.type == EventType::kRefute);
    if (s.traced && s.r.expect != Expect::kAny && e.type != expected_type(s.r.expect) &&
        !refuting) {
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
      case EventType::kForget:
      case EventType::kLost:
      case EventType::kReject:
      case EventType::kRelay:
      case EventType::kFalseReport:
      case EventType::kRefute:
        return message_line(s);
      case EventType::kObstacleOn:
      case EventType::kObstacleOff:
        break;
    }
    return Status::Ok();
  }

  // Only the trip's own steps move the vehicle on: its phase line stays for the others.
  static bool changes_phase(EventType type) {
    switch (type) {
      case EventType::kDepart:
      case EventType::kMove:
      case EventType::kArrive:
      case EventType::kBlocked:
      case EventType::kBacktrack:
      case EventType::kUnblocked:
      case EventType::kFinish:
        return true;
      default:
        return false;
    }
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
