// The engine follows docs/model.md section by section; the paper's Algorithm 2 maps onto
// it as: encounter() = step 1 (detect, remember, broadcast), deliver() = steps 2-3
// (receive, remember, proactive recalculation), self_trigger() = step 4 (8 s reactive
// reroute with backtrack), clearance() = step 5 (natural clearance after 10 s).

#include "sim/engine.h"

#include <algorithm>
#include <cassert>
#include <cstdint>
#include <limits>
#include <queue>
#include <vector>

#include "sim/route_cache.h"
#include "sim/router.h"
#include "sim/vehicle_phase.h"

namespace loopscope {

namespace {

enum class Kind : uint8_t { kObstacleOn, kObstacleOff, kDepart, kArrive, kSelfTrigger, kClearance };

struct Scheduled {
  double t;
  uint64_t seq;  // order of scheduling breaks ties in t (a stable queue)
  Kind kind;
  int index;       // vehicle, or obstacle for kObstacleOn/Off
  uint32_t spell;  // blocked spell for kSelfTrigger/kClearance: stale ones are dropped
};

struct Later {
  bool operator()(const Scheduled& a, const Scheduled& b) const {
    return a.t > b.t || (a.t == b.t && a.seq > b.seq);
  }
};

// Sorted small set of node indices (O_i, nodes blocked at): sets stay as small as the
// obstacle count, so a vector beats a bitmap the size of the network.
bool insert(std::vector<int>& set, int v) {
  auto it = std::lower_bound(set.begin(), set.end(), v);
  if (it != set.end() && *it == v) return false;
  set.insert(it, v);
  return true;
}

struct Vehicle {
  // kNotDeparted, kMoving, kBacktracking, kBlocked or kFinished between steps; kAtNode only
  // inside one (after departing or unblocking, until the movement that follows).
  VehiclePhase status = VehiclePhase::kNotDeparted;
  int source = 0, destination = 0;
  double depart_s = 0.0;
  std::vector<int> route;  // planned node sequence; route[next] is the decision node
  size_t next = 0;
  int prev_node = -1;              // p_prev: the node the last movement came from
  double last_move_s = 0.0;        // travel time of the last movement (a backtrack reuses it)
  int arc_from = -1, arc_to = -1;  // current movement, for the horizon's partial distance
  double arc_start_s = 0.0, arc_end_s = 0.0;
  int blocked_node = -1;
  double blocked_since = 0.0;
  uint32_t spell = 0;
  std::vector<int> memory;      // O_i (only filled with memory on)
  std::vector<int> blocked_at;  // nodes blocked at on this trip (repeat encounters)
  VehicleMetrics metrics;
};

}  // namespace

struct Engine::Impl {
  explicit Impl(const Network& g) : network(g), router(g), routes(&router) {}

  const Network& network;
  Router router;
  RouteCache routes;  // exact: same answers as `router`, sooner
  // Per run:
  const Config* config = nullptr;
  const Scenario* scenario = nullptr;
  EventSink* sink = nullptr;
  std::priority_queue<Scheduled, std::vector<Scheduled>, Later> queue;
  uint64_t seq = 0;
  std::vector<Vehicle> vehicles;
  std::vector<int> active_count;     // per node: open obstacle windows
  std::vector<int> open_window;      // per node: the obstacle index whose window is open
  std::vector<char> broadcast_done;  // per obstacle: O_broadcast
  int finished = 0;
  int messages = 0;
  double last_event_t = 0.0;
  std::vector<int> path;      // router output
  std::vector<int> excluded;  // exclusion set of the current recalculation

  void schedule(double t, Kind kind, int index, uint32_t spell = 0) {
    queue.push({t, seq++, kind, index, spell});
  }

  void emit(Event& e) {
    last_event_t = e.t;
    if (sink) sink->on_event(e);
  }
  Event event(EventType type, double t, int vehicle, int node) {
    Event e;
    e.type = type;
    e.t = t;
    e.vehicle = vehicle;
    e.node = node;
    return e;
  }

  RunMetrics run(const Scenario& s, const Config& c, EventSink* out,
                 std::span<const double> sample_times, const StateSampler* sampler);
  void reset(const Scenario& s, const Config& c, EventSink* out);
  void schedule_start();
  void step(const Scheduled& item);
  void obstacle_on(int k, double t);
  void obstacle_off(int k, double t);
  RunMetrics results();
  void sample(double t, const StateSampler& sampler);
  std::vector<VehicleSnapshot> snapshots;
  void depart(int i, double t);
  void arrive(int i, double t);
  void encounter(int i, int node, double t);
  void deliver(int sender, int node, double t);
  void self_trigger(int i, double t);
  void end_spell(int i, double t, UnblockReason reason);
  void continue_route(int i, double t);
  bool recalculate(int i, int start, int cause, RerouteReason reason, double t);
  void finish_at_horizon(double horizon);
};

void Engine::Impl::reset(const Scenario& s, const Config& c, EventSink* out) {
  config = &c;
  scenario = &s;
  sink = out;
  queue = {};
  seq = 0;
  finished = 0;
  messages = 0;
  last_event_t = 0.0;
  const int n = network.node_count();
  active_count.assign(n, 0);
  open_window.assign(n, -1);
  broadcast_done.assign(c.obstacles ? s.obstacles.size() : 0, 0);
  vehicles.resize(s.vehicles.size());
  for (size_t i = 0; i < s.vehicles.size(); ++i) {
    Vehicle& v = vehicles[i];
    v = Vehicle{};
    v.source = s.vehicles[i].source;
    v.destination = s.vehicles[i].destination;
    v.depart_s = s.vehicles[i].depart_s;
  }
}

void Engine::Impl::schedule_start() {
  // Start order (docs/model.md): each obstacle's opening then closing, then the departures.
  for (size_t k = 0; k < broadcast_done.size(); ++k) {
    const ObstacleSpec& o = scenario->obstacles[k];
    schedule(o.appear_s, Kind::kObstacleOn, static_cast<int>(k));
    if (o.clear_s < std::numeric_limits<double>::infinity()) {
      schedule(o.clear_s, Kind::kObstacleOff, static_cast<int>(k));
    }
  }
  for (size_t i = 0; i < vehicles.size(); ++i) {
    schedule(vehicles[i].depart_s, Kind::kDepart, static_cast<int>(i));
  }
}

void Engine::Impl::obstacle_on(int k, double t) {
  const int node = scenario->obstacles[k].node;
  ++active_count[node];
  open_window[node] = k;
  Event e = event(EventType::kObstacleOn, t, -1, node);
  emit(e);
}

void Engine::Impl::obstacle_off(int k, double t) {
  const int node = scenario->obstacles[k].node;
  --active_count[node];
  Event e = event(EventType::kObstacleOff, t, -1, node);
  emit(e);
  if (active_count[node] > 0) return;
  for (int i = 0; i < static_cast<int>(vehicles.size()); ++i) {  // freed in vehicle index order
    if (vehicles[i].status == VehiclePhase::kBlocked && vehicles[i].blocked_node == node) {
      end_spell(i, t, UnblockReason::kCleared);
      continue_route(i, t);
    }
  }
}

void Engine::Impl::step(const Scheduled& item) {
  // A self trigger or clearance of a spell that has ended is stale: nothing happens.
  const auto in_spell = [&] {
    const Vehicle& v = vehicles[item.index];
    return v.status == VehiclePhase::kBlocked && v.spell == item.spell;
  };
  switch (item.kind) {
    case Kind::kObstacleOn:
      obstacle_on(item.index, item.t);
      break;
    case Kind::kObstacleOff:
      obstacle_off(item.index, item.t);
      break;
    case Kind::kDepart:
      depart(item.index, item.t);
      break;
    case Kind::kArrive:
      arrive(item.index, item.t);
      break;
    case Kind::kSelfTrigger:
      if (in_spell()) self_trigger(item.index, item.t);
      break;
    case Kind::kClearance:
      if (in_spell()) {
        end_spell(item.index, item.t, UnblockReason::kWaited);
        continue_route(item.index, item.t);
      }
      break;
  }
}

RunMetrics Engine::Impl::results() {
  RunMetrics result;
  const bool all_finished = finished == static_cast<int>(vehicles.size());
  if (!all_finished) finish_at_horizon(config->horizon_s);
  result.end_s = all_finished ? last_event_t : config->horizon_s;
  result.vehicles.reserve(vehicles.size());
  for (const Vehicle& v : vehicles) result.vehicles.push_back(v.metrics);
  result.messages = messages;
  compute_run_means(&result);
  return result;
}

RunMetrics Engine::Impl::run(const Scenario& s, const Config& c, EventSink* out,
                             std::span<const double> sample_times, const StateSampler* sampler) {
  reset(s, c, out);
  schedule_start();
  const int vehicle_count = static_cast<int>(vehicles.size());
  size_t next_sample = 0;
  while (!queue.empty() && finished < vehicle_count) {
    const Scheduled item = queue.top();
    if (item.t > c.horizon_s) break;
    while (sampler && next_sample < sample_times.size() && sample_times[next_sample] < item.t) {
      sample(sample_times[next_sample++], *sampler);
    }
    queue.pop();
    step(item);
  }
  while (sampler && next_sample < sample_times.size()) {
    sample(sample_times[next_sample++], *sampler);
  }
  return results();
}

void Engine::Impl::sample(double t, const StateSampler& sampler) {
  snapshots.resize(vehicles.size());
  for (size_t i = 0; i < vehicles.size(); ++i) {
    const Vehicle& v = vehicles[i];
    VehicleSnapshot& out = snapshots[i];
    out = VehicleSnapshot{};
    out.status = v.status;
    out.memory = v.memory;
    if (is_moving(v.status)) {
      out.from = v.arc_from;
      out.to = v.arc_to;
      out.t0 = v.arc_start_s;
      out.t1 = v.arc_end_s;
      const double span = out.t1 - out.t0;
      const double f = span > 0 ? std::clamp((t - out.t0) / span, 0.0, 1.0) : 1.0;
      const Node& a = network.node(out.from);
      const Node& b = network.node(out.to);
      out.x = a.x + (b.x - a.x) * f;
      out.y = a.y + (b.y - a.y) * f;
    } else {
      out.node = v.status == VehiclePhase::kNotDeparted ? v.source
                 : v.status == VehiclePhase::kBlocked   ? v.blocked_node
                                                        : v.destination;
      out.x = network.node(out.node).x;
      out.y = network.node(out.node).y;
    }
    if (v.status != VehiclePhase::kFinished && !v.route.empty()) {
      out.route.assign(v.route.begin() + static_cast<std::ptrdiff_t>(v.next), v.route.end());
    }
  }
  sampler(t, snapshots);
}

void Engine::Impl::depart(int i, double t) {
  Vehicle& v = vehicles[i];
  v.status = VehiclePhase::kAtNode;
  // The first plan avoids what the vehicle already knows; if nothing avoids it, it
  // plans with no exclusions. Neither is counted as a recalculation.
  excluded.clear();
  if (config->memory) {
    for (int o : v.memory) {
      if (o != v.source && o != v.destination) excluded.push_back(o);
    }
  }
  bool found = routes.shortest_path(v.source, v.destination, excluded, &path);
  if (!found && !excluded.empty()) found = routes.shortest_path(v.source, v.destination, {}, &path);
  assert(found && "a vehicle's destination must be reachable from its source");
  v.route = path;
  v.next = 0;
  Event e = event(EventType::kDepart, t, i, v.source);
  e.route = v.route;
  emit(e);
  continue_route(i, t);
}

void Engine::Impl::continue_route(int i, double t) {
  Vehicle& v = vehicles[i];
  assert(v.next + 1 < v.route.size() && "a route always runs on to the destination");
  const int u = v.route[v.next];
  const int w = v.route[v.next + 1];
  const double travel = network.arc_travel_s(u, w);
  assert(travel > 0 && "routes follow arcs");
  v.status = VehiclePhase::kMoving;
  v.prev_node = u;
  v.last_move_s = travel;
  v.arc_from = u;
  v.arc_to = w;
  v.arc_start_s = t;
  v.arc_end_s = t + travel;
  ++v.next;
  Event e = event(EventType::kMove, t, i, -1);
  e.from = u;
  e.to = w;
  e.arrive_s = v.arc_end_s;
  emit(e);
  schedule(v.arc_end_s, Kind::kArrive, i);
}

void Engine::Impl::arrive(int i, double t) {
  Vehicle& v = vehicles[i];
  const int node = v.arc_to;
  v.metrics.distance_m += network.distance_m(v.arc_from, v.arc_to);
  Event e = event(EventType::kArrive, t, i, node);
  emit(e);
  if (node == v.destination) {  // finishes, obstacle there or not
    v.status = VehiclePhase::kFinished;
    v.metrics.finished = true;
    v.metrics.travel_s = t - v.depart_s;
    ++finished;
    Event f = event(EventType::kFinish, t, i, node);
    emit(f);
    return;
  }
  if (active_count[node] > 0) {
    encounter(i, node, t);
    return;
  }
  continue_route(i, t);
}

void Engine::Impl::encounter(int i, int node, double t) {
  Vehicle& v = vehicles[i];
  ++v.metrics.encounters;
  if (!insert(v.blocked_at, node)) ++v.metrics.repeat_encounters;
  v.status = VehiclePhase::kBlocked;
  v.blocked_node = node;
  v.blocked_since = t;
  const uint32_t spell = ++v.spell;
  Event e = event(EventType::kBlocked, t, i, node);
  emit(e);
  if (config->memory) insert(v.memory, node);
  const int window = open_window[node];
  if (config->comm && !broadcast_done[window]) {
    broadcast_done[window] = 1;
    ++messages;
    Event b = event(EventType::kBroadcast, t, i, node);
    emit(b);
    deliver(i, node, t);
  }
  if (config->self_reroute) schedule(t + config->reroute_after_s, Kind::kSelfTrigger, i, spell);
  schedule(t + config->clearance_s, Kind::kClearance, i, spell);
}

void Engine::Impl::deliver(int sender, int node, double t) {
  for (int j = 0; j < static_cast<int>(vehicles.size()); ++j) {
    Vehicle& v = vehicles[j];
    if (j == sender || v.status == VehiclePhase::kFinished) continue;
    Event r = event(EventType::kReceive, t, j, node);
    r.sender = sender;
    emit(r);
    if (config->memory) insert(v.memory, node);
    if (v.status == VehiclePhase::kNotDeparted) continue;  // only stores it
    const auto beyond = v.route.begin() + static_cast<std::ptrdiff_t>(v.next) + 1;
    if (std::find(beyond, v.route.end(), node) == v.route.end()) continue;
    const int decision = v.route[v.next];
    if (recalculate(j, decision, node, RerouteReason::kMessage, t)) {
      v.route = path;
      v.next = 0;
    }
  }
}

void Engine::Impl::self_trigger(int i, double t) {
  Vehicle& v = vehicles[i];
  if (v.prev_node < 0) return;  // has not moved: stays blocked
  const int back_to = v.prev_node;
  const int node = v.blocked_node;
  if (!recalculate(i, back_to, node, RerouteReason::kSelf, t)) return;
  v.route = path;
  v.next = 0;  // heading back to route[0] == p_prev
  end_spell(i, t, UnblockReason::kRerouted);
  const double travel = v.last_move_s;  // the movement that brought it here, even one-way
  v.status = VehiclePhase::kBacktracking;
  v.prev_node = node;
  v.arc_from = node;
  v.arc_to = back_to;
  v.arc_start_s = t;
  v.arc_end_s = t + travel;
  ++v.metrics.backtracks;
  Event e = event(EventType::kBacktrack, t, i, -1);
  e.from = node;
  e.to = back_to;
  e.arrive_s = v.arc_end_s;
  emit(e);
  schedule(v.arc_end_s, Kind::kArrive, i);
}

void Engine::Impl::end_spell(int i, double t, UnblockReason reason) {
  Vehicle& v = vehicles[i];
  v.metrics.wait_s += t - v.blocked_since;
  v.status = VehiclePhase::kAtNode;
  Event e = event(EventType::kUnblocked, t, i, v.blocked_node);
  e.unblock_reason = reason;
  emit(e);
}

bool Engine::Impl::recalculate(int i, int start, int cause, RerouteReason reason, double t) {
  Vehicle& v = vehicles[i];
  // With memory: O_i. Without: only the node that caused this recalculation, so a
  // memory-less vehicle forgets every earlier obstacle. O' = O \ {start, destination}.
  excluded.clear();
  if (config->memory) {
    for (int o : v.memory) {
      if (o != start && o != v.destination) excluded.push_back(o);
    }
  } else if (cause != start && cause != v.destination) {
    excluded.push_back(cause);
  }
  const bool found = routes.shortest_path(start, v.destination, excluded, &path);
  ++v.metrics.recalculations;
  Event e = event(EventType::kReroute, t, i, start);
  e.reroute_reason = reason;
  e.excluded = excluded;
  e.route_found = found;
  e.route = path;
  emit(e);
  return found;
}

void Engine::Impl::finish_at_horizon(double horizon) {
  for (Vehicle& v : vehicles) {
    if (v.status == VehiclePhase::kFinished) continue;
    v.metrics.travel_s = std::max(0.0, horizon - v.depart_s);
    if (v.status == VehiclePhase::kBlocked) {
      v.metrics.wait_s += horizon - v.blocked_since;
    } else if (is_moving(v.status) && v.arc_end_s > v.arc_start_s) {
      const double part = (horizon - v.arc_start_s) / (v.arc_end_s - v.arc_start_s);
      v.metrics.distance_m += network.distance_m(v.arc_from, v.arc_to) * std::clamp(part, 0.0, 1.0);
    }
  }
}

Engine::Engine(const Network& network) : impl_(std::make_unique<Impl>(network)) {}
Engine::~Engine() = default;

RunMetrics Engine::run(const Scenario& scenario, const Config& config, EventSink* sink) {
  return impl_->run(scenario, config, sink, {}, nullptr);
}

RunMetrics Engine::run(const Scenario& scenario, const Config& config, EventSink* sink,
                       std::span<const double> sample_times, const StateSampler& sampler) {
  return impl_->run(scenario, config, sink, sample_times, &sampler);
}

RunMetrics simulate(const Network& network, const Scenario& scenario, const Config& config,
                    EventSink* sink) {
  Engine engine(network);
  return engine.run(scenario, config, sink);
}

}  // namespace loopscope
