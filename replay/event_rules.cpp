#include "replay/event_rules.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "sim/io/trace_format.h"

namespace loopscope {

namespace {

// Times that the model computes as sums (arrive_s = t + travel_s) are compared with a
// relative tolerance, so a trace from another correct implementation is not refused for
// its last bit.
bool near(double a, double b) {
  return std::fabs(a - b) <= 1e-9 * std::max({1.0, std::fabs(a), std::fabs(b)});
}

std::string num(double x) {
  std::string s;
  append_json_number(&s, x);
  return s;
}
std::string str(int64_t x) { return std::to_string(x); }

enum class Phase : uint8_t { kNotDeparted, kAtNode, kMoving, kBlocked, kFinished };
// What the vehicle's next event must be, when the model says so (MODEL.md's sequences
// happen inside one engine step: nothing of that vehicle comes between).
enum class Expect : uint8_t { kAny, kMove, kFinish, kBlocked, kUnblockedRerouted, kBacktrack };

struct VehicleRules {
  Phase phase = Phase::kNotDeparted;
  Expect expect = Expect::kAny;
  int node = -1;  // kAtNode, kBlocked: where it is; kMoving: the head of its arc
  int arc_from = -1;
  bool backtracking = false;
  double arrive_s = 0.0;
  int64_t since_line = 0;  // the line that put it in its phase
  double blocked_t = 0.0;
  int prev_node = -1;        // p_prev: where its last movement came from
  double last_move_s = 0.0;  // travel time of its last move (a backtrack takes it)
  std::vector<int> route;    // planned route; route[next] is the decision node
  size_t next = 0;
};

}  // namespace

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

  static std::string where(const VehicleRules& r) {
    switch (r.phase) {
      case Phase::kNotDeparted:
        return "has not departed";
      case Phase::kAtNode:
        return "is at node " + str(r.node) + " (line " + str(r.since_line) + ")";
      case Phase::kMoving:
        return std::string("is ") + (r.backtracking ? "backtracking" : "on its way") + " from " +
               str(r.arc_from) + " to " + str(r.node) + " (line " + str(r.since_line) + ")";
      case Phase::kBlocked:
        return "is blocked at node " + str(r.node) + " (line " + str(r.since_line) + ")";
      case Phase::kFinished:
        return "has finished (line " + str(r.since_line) + ")";
    }
    return "?";
  }
  static const char* expected_word(Expect e) {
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
  static Status fail(const Event& e, const char* field, const std::string& what) {
    std::string name = event_type_name(e.type);
    if (field) name += std::string(".") + field;
    return Status::Error(name + ": " + what);
  }
  Status out_of_sequence(const Event& e, int i, const VehicleRules& r) const {
    if (r.expect != Expect::kAny) {
      return fail(e, nullptr,
                  "vehicle " + str(i) + " " + where(r) + ": its next event must be " +
                      expected_word(r.expect));
    }
    return fail(e, nullptr, "vehicle " + str(i) + " " + where(r));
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

  Status obstacle(const Event& e, int64_t line) {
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
    (void)line;
    return fail(e, "node",
                std::string("no obstacle window of the header ") + (on ? "opens" : "closes") +
                    " at node " + str(e.node) + " at t " + num(e.t));
  }

  Status apply(const Event& e, int64_t line) {
    if (e.type == EventType::kObstacleOn || e.type == EventType::kObstacleOff) {
      return obstacle(e, line);
    }
    const int i = e.vehicle;
    const bool traced = h.traces_vehicle(i);
    if (!traced && e.type != EventType::kBroadcast) {
      return fail(e, "vehicle",
                  "vehicle " + str(i) + " is not in this clip (header.clip.vehicles)");
    }
    VehicleRules& r = v[i];
    const VehicleSpec& spec = h.scenario.vehicles[i];
    const Config& c = h.config;
    // Blocked where nothing is: say that, rather than what should have come instead.
    if (traced && e.type == EventType::kBlocked && r.phase == Phase::kAtNode && e.node == r.node &&
        active[e.node] == 0) {
      return fail(e, "node", "no obstacle is active at node " + str(e.node) + " at t " + num(e.t));
    }
    // Sequences that must not be interrupted (MODEL.md, one engine step each).
    if (traced && r.expect != Expect::kAny) {
      const bool fits =
          (r.expect == Expect::kMove && e.type == EventType::kMove) ||
          (r.expect == Expect::kFinish && e.type == EventType::kFinish) ||
          (r.expect == Expect::kBlocked && e.type == EventType::kBlocked) ||
          (r.expect == Expect::kUnblockedRerouted && e.type == EventType::kUnblocked) ||
          (r.expect == Expect::kBacktrack && e.type == EventType::kBacktrack);
      if (!fits) return out_of_sequence(e, i, r);
    }
    switch (e.type) {
      case EventType::kDepart: {
        if (r.phase != Phase::kNotDeparted) return out_of_sequence(e, i, r);
        if (e.node != spec.source) {
          return fail(e, "node",
                      str(e.node) + " is not vehicle " + str(i) + "'s source " + str(spec.source));
        }
        if (!near(e.t, spec.depart_s)) {
          return fail(e, "t",
                      num(e.t) + " is not vehicle " + str(i) + "'s depart_s " + num(spec.depart_s));
        }
        if (Status s = check_route(e, "route", spec.source, spec.destination); !s.ok()) return s;
        r.route.assign(e.route.begin(), e.route.end());
        r.next = 0;
        r.phase = Phase::kAtNode;
        r.node = spec.source;
        r.expect = Expect::kMove;
        break;
      }
      case EventType::kMove: {
        if (r.expect != Expect::kMove) return out_of_sequence(e, i, r);
        if (e.from != r.node) {
          return fail(e, "from",
                      "vehicle " + str(i) + " is at node " + str(r.node) + ", not " + str(e.from));
        }
        const double travel = g.arc_travel_s(e.from, e.to);
        if (travel < 0) {
          return fail(e, nullptr, "no arc " + str(e.from) + "->" + str(e.to) + " in the network");
        }
        if (r.next + 1 >= r.route.size() || r.route[r.next] != e.from) {
          return fail(
              e, "from",
              "vehicle " + str(i) + "'s planned route does not go on from node " + str(e.from));
        }
        if (r.route[r.next + 1] != e.to) {
          return fail(e, "to",
                      "vehicle " + str(i) + "'s planned route goes " + str(e.from) + "->" +
                          str(r.route[r.next + 1]) + ", not to " + str(e.to));
        }
        if (!near(e.arrive_s, e.t + travel)) {
          return fail(e, "arrive_s",
                      num(e.arrive_s) + " is not t + the travel_s of arc " + str(e.from) + "->" +
                          str(e.to) + " (" + num(e.t + travel) + ")");
        }
        ++r.next;
        r.phase = Phase::kMoving;
        r.backtracking = false;
        r.arc_from = e.from;
        r.node = e.to;
        r.arrive_s = e.arrive_s;
        r.prev_node = e.from;
        r.last_move_s = travel;
        r.expect = Expect::kAny;
        break;
      }
      case EventType::kBacktrack: {
        if (r.expect != Expect::kBacktrack) return out_of_sequence(e, i, r);
        if (e.from != r.node) {
          return fail(e, "from",
                      "vehicle " + str(i) + " is at node " + str(r.node) + ", not " + str(e.from));
        }
        if (e.to != r.prev_node) {
          return fail(e, "to",
                      "vehicle " + str(i) + " came to node " + str(r.node) + " from " +
                          str(r.prev_node) + ", not from " + str(e.to));
        }
        if (!near(e.arrive_s, e.t + r.last_move_s)) {
          return fail(e, "arrive_s",
                      num(e.arrive_s) +
                          " is not t + the travel time of the movement that brought "
                          "it here (" +
                          num(e.t + r.last_move_s) + ")");
        }
        r.phase = Phase::kMoving;
        r.backtracking = true;
        r.arc_from = e.from;
        r.node = e.to;
        r.arrive_s = e.arrive_s;
        r.prev_node = e.from;
        r.expect = Expect::kAny;
        break;
      }
      case EventType::kArrive: {
        if (r.phase != Phase::kMoving) return out_of_sequence(e, i, r);
        if (e.node != r.node) {
          return fail(e, "node",
                      "vehicle " + str(i) + " is on its way to " + str(r.node) + " (line " +
                          str(r.since_line) + "), not " + str(e.node));
        }
        if (!near(e.t, r.arrive_s)) {
          return fail(e, "t",
                      num(e.t) + " is not the arrive_s " + num(r.arrive_s) +
                          " of its movement at line " + str(r.since_line));
        }
        r.phase = Phase::kAtNode;
        r.expect = e.node == spec.destination ? Expect::kFinish
                   : active[e.node] > 0       ? Expect::kBlocked
                                              : Expect::kMove;
        break;
      }
      case EventType::kBlocked: {
        if (r.expect != Expect::kBlocked) return out_of_sequence(e, i, r);
        if (e.node != r.node) {
          return fail(
              e, "node",
              "vehicle " + str(i) + " arrived at node " + str(r.node) + ", not " + str(e.node));
        }
        r.phase = Phase::kBlocked;
        r.blocked_t = e.t;
        r.expect = Expect::kAny;
        break;
      }
      case EventType::kBroadcast: {
        if (!c.comm) return fail(e, nullptr, "the header's config has comm off");
        if (active[e.node] == 0) {
          return fail(e, "node", "no obstacle is active at node " + str(e.node));
        }
        if (traced && !(r.phase == Phase::kBlocked && r.node == e.node && near(r.blocked_t, e.t))) {
          return fail(e, nullptr,
                      "vehicle " + str(i) + " was not blocked at node " + str(e.node) +
                          " at this t: it " + where(r));
        }
        const int window = open_window[e.node];
        if (broadcast_line[window]) {
          return fail(e, "node",
                      "the obstacle at node " + str(e.node) + " was already broadcast (line " +
                          str(broadcast_line[window]) + ")");
        }
        broadcast_line[window] = line;
        broadcast_t = e.t;
        broadcast_node = e.node;
        broadcast_sender = i;
        broadcast_at = line;
        return Status::Ok();  // the sender's own phase is unchanged
      }
      case EventType::kReceive: {
        if (!h.receive_events) {
          return fail(e, nullptr, "the header says \"receive_events\":false");
        }
        if (e.sender == i) return fail(e, "sender", "vehicle " + str(i) + " is the sender");
        if (!(broadcast_at > 0 && near(broadcast_t, e.t) && broadcast_node == e.node &&
              broadcast_sender == e.sender)) {
          return fail(e, nullptr,
                      "no broadcast of node " + str(e.node) + " by vehicle " + str(e.sender) +
                          " at t " + num(e.t));
        }
        if (r.phase == Phase::kFinished) return out_of_sequence(e, i, r);
        return Status::Ok();
      }
      case EventType::kReroute: {
        if (r.phase == Phase::kNotDeparted || r.phase == Phase::kFinished) {
          return out_of_sequence(e, i, r);
        }
        if (e.reroute_reason == RerouteReason::kSelf) {
          if (!c.self_reroute) return fail(e, "reason", "the header's config has self_reroute off");
          if (r.phase != Phase::kBlocked) return out_of_sequence(e, i, r);
          if (!near(e.t, r.blocked_t + c.reroute_after_s)) {
            return fail(e, "t",
                        num(e.t) + " is not reroute_after_s after the blocking arrival at " +
                            num(r.blocked_t));
          }
          if (e.node != r.prev_node) {
            return fail(
                e, "at",
                "a self reroute starts from p_prev " + str(r.prev_node) + ", not " + str(e.node));
          }
        } else {
          if (!c.comm) return fail(e, "reason", "the header's config has comm off");
          if (r.phase != Phase::kMoving && r.phase != Phase::kBlocked) {
            return out_of_sequence(e, i, r);
          }
          if (!(broadcast_at > 0 && near(broadcast_t, e.t))) {
            return fail(e, "reason", "a message reroute needs a broadcast at its t " + num(e.t));
          }
          if (e.node != r.node) {
            return fail(e, "at",
                        "vehicle " + str(i) + "'s decision node is " + str(r.node) + ", not " +
                            str(e.node));
          }
        }
        for (size_t k = 0; k < e.excluded.size(); ++k) {
          const int x = e.excluded[k];
          if (k > 0 && x <= e.excluded[k - 1]) {
            return fail(e, "excluded", "must be ascending and distinct");
          }
          if (x == e.node || x == spec.destination) {
            return fail(
                e, "excluded",
                "holds node " + str(x) + ": the start and the destination are never excluded");
          }
        }
        if (e.route_found) {
          if (Status s = check_route(e, "route", e.node, spec.destination); !s.ok()) return s;
          r.route.assign(e.route.begin(), e.route.end());
          r.next = 0;
          if (e.reroute_reason == RerouteReason::kSelf) r.expect = Expect::kUnblockedRerouted;
        }
        return Status::Ok();  // the phase is unchanged
      }
      case EventType::kUnblocked: {
        if (r.phase != Phase::kBlocked) return out_of_sequence(e, i, r);
        if (e.node != r.node) {
          return fail(
              e, "node",
              "vehicle " + str(i) + " is blocked at node " + str(r.node) + ", not " + str(e.node));
        }
        const bool rerouted = r.expect == Expect::kUnblockedRerouted;
        switch (e.unblock_reason) {
          case UnblockReason::kRerouted:
            if (!rerouted) {
              return fail(e, "reason", "\"rerouted\" without a self reroute that found a route");
            }
            break;
          case UnblockReason::kWaited:
          case UnblockReason::kCleared:
            if (rerouted) {
              return fail(e, "reason",
                          "the self reroute before it found a route: must be "
                          "\"rerouted\"");
            }
            if (e.unblock_reason == UnblockReason::kWaited &&
                !near(e.t, r.blocked_t + c.clearance_s)) {
              return fail(e, "t",
                          num(e.t) + " is not clearance_s after the blocking arrival at " +
                              num(r.blocked_t));
            }
            if (e.unblock_reason == UnblockReason::kCleared && active[e.node] > 0) {
              return fail(e, "reason",
                          "\"cleared\", but an obstacle is still active at node " + str(e.node));
            }
            break;
        }
        r.phase = Phase::kAtNode;
        r.expect = rerouted ? Expect::kBacktrack : Expect::kMove;
        break;
      }
      case EventType::kFinish: {
        if (r.expect != Expect::kFinish) return out_of_sequence(e, i, r);
        if (e.node != spec.destination) {
          return fail(e, "node",
                      str(e.node) + " is not vehicle " + str(i) + "'s destination " +
                          str(spec.destination));
        }
        r.phase = Phase::kFinished;
        r.expect = Expect::kAny;
        break;
      }
      case EventType::kObstacleOn:
      case EventType::kObstacleOff:
        break;
    }
    r.since_line = line;
    return Status::Ok();
  }

  Status check_end() const {
    for (size_t i = 0; i < v.size(); ++i) {
      if (!h.traces_vehicle(static_cast<int>(i))) continue;
      const VehicleRules& r = v[i];
      if (r.expect != Expect::kAny) {
        return Status::Error("vehicle " + str(static_cast<int64_t>(i)) + " " + where(r) +
                             ": its next event must be " + expected_word(r.expect) +
                             ", but the events end");
      }
      const double depart = h.scenario.vehicles[i].depart_s;
      if (r.phase == Phase::kNotDeparted && depart <= h.config.horizon_s) {
        return Status::Error("vehicle " + str(static_cast<int64_t>(i)) + " departs at " +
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
