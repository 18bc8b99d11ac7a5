// The engine follows docs/model.md section by section; the paper's Algorithm 2 maps onto
// it as: encounter() = step 1 (detect, remember, broadcast), deliver()/receive() = steps 2-3
// (receive, remember, proactive recalculation), self_trigger() = step 4 (8 s reactive
// reroute with backtrack), clearance() = step 5 (natural clearance after 10 s); plan() is
// Algorithm 1 (Dijkstra avoiding O').
//
// O_i is a BroadcastMemory per vehicle over the run's one BroadcastLog under the paper's
// channel and memory rules (sim/broadcast_memory.h), else a VehicleMemory per vehicle.
// Beyond the paper (docs/model.md, "Beyond the paper"), each mechanism is one named piece:
// a VehicleMemory per vehicle (capacity, decay: forget()), a HoldDown per vehicle, the
// DeliveryModel for the channel (range, latency, loss; relay()), a ReportFilter per vehicle
// (consensus, reputation; refute()), the false reports of the scenario, and per-vehicle
// switches for mixed adoption. With the defaults every one of them is the paper's rule.

#include "sim/engine.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <queue>
#include <vector>

#include "sim/broadcast_memory.h"
#include "sim/cost_router.h"
#include "sim/delivery.h"
#include "sim/hold_down.h"
#include "sim/landmarks.h"
#include "sim/report_filter.h"
#include "sim/route_cache.h"
#include "sim/route_crossings.h"
#include "sim/route_query.h"
#include "sim/router.h"
#include "sim/vehicle_memory.h"
#include "sim/vehicle_phase.h"

namespace loopscope {

namespace {

enum class Kind : uint8_t {
  kObstacleOn,
  kObstacleOff,
  kDepart,
  kArrive,
  kSelfTrigger,
  kClearance,
  kForget,       // an entry of O_i lapses (decaying memory)
  kDeliver,      // a message with latency reaches its receivers
  kFalseReport,  // an attacker's report is due
};

struct Scheduled {
  double t;
  uint64_t seq;  // order of scheduling breaks ties in t (a stable queue)
  Kind kind;
  int index;       // vehicle, obstacle, message or false report
  uint32_t spell;  // blocked spell for kSelfTrigger/kClearance: stale ones are dropped
  int node;        // kForget: the entry
};

struct Later {
  bool operator()(const Scheduled& a, const Scheduled& b) const {
    return a.t > b.t || (a.t == b.t && a.seq > b.seq);
  }
};

// Sorted small set of node indices (nodes blocked at): sets stay as small as the obstacle
// count, so a vector beats a bitmap the size of the network.
bool insert(std::vector<int>& set, int v) {
  auto it = std::lower_bound(set.begin(), set.end(), v);
  if (it != set.end() && *it == v) return false;
  set.insert(it, v);
  return true;
}

enum class MessageKind : uint8_t { kReport, kFalseReport, kRefutation };

// One message on the channel: a report (first hop or relayed), a false report or a
// refutation.
struct Message {
  MessageKind kind = MessageKind::kReport;
  int origin = -1;  // who first sent what it says
  int sender = -1;  // who sent this copy
  int node = -1;
  double severity = 1.0;
  double t = 0.0;  // when it was sent
  int first = -1;  // a relay: the message it passes on; else its own index
  uint64_t key = 0;
  std::vector<int> receivers;  // with latency: who will hear it
};

struct Vehicle {
  // kNotDeparted, kMoving, kBacktracking, kBlocked or kFinished between steps; kAtNode only
  // inside one (after departing or unblocking, until the movement that follows).
  VehiclePhase status = VehiclePhase::kNotDeparted;
  // Its configuration's switches (the run's, or the fallback's under mixed adoption).
  bool comm = false, remembers = false, self_reroute = false;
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
  double blocked_severity = 1.0;
  uint32_t spell = 0;
  VehicleMemory memory;  // O_i (only filled with memory on), unless it is `shared`
  // O_i when Impl::shares(): the log's reports and its own entries (made only then, so that
  // a vehicle under other rules is no larger for it).
  std::unique_ptr<BroadcastMemory> shared;
  // Deferred learning (Impl::catch_up): the messages before `heard_upto` are in O_i;
  // those from `heard_upto` up to `heard_until` (all so far while it travels) it has heard.
  size_t heard_upto = 0;
  size_t heard_until = SIZE_MAX;
  // Its free-flow trip time when its first plan excluded nothing (that plan is the free-flow
  // path); -1: asked for at the end.
  double free_flow_s = -1.0;
  std::vector<int> blocked_at;  // nodes blocked at on this trip (repeat encounters)
  HoldDown held;
  ReportFilter trust;
  std::vector<int> heard;  // with relays: the first messages of the reports it has heard
  int sent = 0;            // messages it has sent
  VehicleMetrics metrics;
};

// Landmarks (sim/landmarks.h) cost 2 x 16 searches over the whole network and save only where
// a query settles thousands of nodes: city networks, not the paper's 86 nodes. The paths are
// the same either way (sim/router.h).
constexpr int kLandmarkMinNodes = 2000;

std::unique_ptr<const Landmarks> landmarks_for(const Network& g) {
  if (g.node_count() < kLandmarkMinNodes) return nullptr;
  return std::make_unique<const Landmarks>(g);
}

}  // namespace

struct Engine::Impl {
  Impl(const Network& g, int threads)
      : route_threads(threads),
        network(g),
        landmarks(landmarks_for(g)),
        router(g, landmarks.get()),
        routes(&router),
        cost_router(g) {}

  int route_threads = 1;
  const Network& network;
  std::unique_ptr<const Landmarks> landmarks;  // null: plain Dijkstra
  Router router;
  RouteCache routes;  // exact: same answers as `router`, sooner
  CostRouter cost_router;
  // Per run:
  const Config* config = nullptr;
  const Mechanisms* rules = nullptr;
  const Scenario* scenario = nullptr;
  EventSink* sink = nullptr;
  std::priority_queue<Scheduled, std::vector<Scheduled>, Later> queue;
  uint64_t seq = 0;
  std::vector<Vehicle> vehicles;
  std::vector<int> active_count;            // per node: open obstacle windows
  std::vector<int> open_window;             // per node: the obstacle index whose window is open
  std::vector<std::vector<int>> reporters;  // per obstacle window: who broadcast it
  DeliveryModel channel;
  std::vector<Message> sent;                  // this run's messages, in sending order
  std::vector<std::pair<int, int>> relaying;  // (vehicle, message) to relay once delivered
  int finished = 0;
  int messages = 0;
  double last_event_t = 0.0;
  std::vector<int> path;  // router output
  RouteQuery query;       // what the current plan avoids
  std::vector<const VehicleMemory::Entry*> plan_entries;
  std::vector<int> held_nodes;
  std::vector<int> costed_nodes;  // the costed nodes of a recalculation, for its trace line
  // Whose route passes a reported node: flagged (crossing_stamp == delivery_stamp) for the
  // delivery under way, so that a receiver whose route does not pass it costs no route scan.
  RouteCrossings crossings;
  std::vector<int> crossing;
  std::vector<uint32_t> crossing_stamp;
  uint32_t delivery_stamp = 0;
  // With the paper's channel and memory rules, every vehicle that talks and remembers learns
  // every report sent while it travels, so it learns them in one batch when it next needs
  // its memory (catch_up) rather than 100,000 sorted inserts per report: the same entries.
  bool deferred_learning = false;
  // With deferred learning, the reports are also kept once in `log`, and each such vehicle's
  // O_i is a BroadcastMemory over it instead of a VehicleMemory: the same entries, in a few
  // entries per vehicle instead of one per report (off: a test compares the two).
  bool share_memory = true;
  bool shared_memory = false;
  BroadcastLog log;
  std::vector<VehicleMemory::Entry> shared_entries;  // a shared O_i's entries, for a plan
  std::vector<VehicleMemory::Learned> batch;
  std::vector<RouteCache::Query> prefetched;
  std::vector<RouteCache::Query> avoiding_ahead;  // plan_departures_ahead's second round
  std::vector<int> peeked;
  // Departures in (time, index) order, and how many have left and been planned ahead: the
  // first plans of the next kDeparturesAhead are found on the route threads in one go
  // (plan_departures_ahead).
  static constexpr size_t kDeparturesAhead = 256;
  std::vector<int> departure_order;
  size_t departed = 0, planned_ahead = 0;

  void prefetch_recalculations(int message, double t);
  void plan_departures_ahead(double t);
  void plan_free_flow_ahead(size_t first);

  bool defers(const Vehicle& v) const { return deferred_learning && v.comm && v.remembers; }
  bool shares(const Vehicle& v) const { return shared_memory && defers(v); }
  void catch_up(int i) {
    Vehicle& v = vehicles[i];
    if (!defers(v)) return;
    const size_t until = std::min(v.heard_until, sent.size());
    if (v.heard_upto >= until) return;
    if (shares(v)) {
      v.heard_upto = until;
      v.shared->catch_up(until);
      return;
    }
    batch.clear();
    for (size_t k = v.heard_upto; k < until; ++k) {
      const Message& m = sent[k];
      if (m.sender != i) batch.push_back({m.node, m.t, m.severity, m.origin});
    }
    v.heard_upto = until;
    v.memory.learn_all(batch);
  }

  // Whether v's planned route passes `node` after its decision node: what makes a report
  // about `node` cause a recalculation (docs/model.md, "Communication").
  static bool passes_beyond_decision(const Vehicle& v, int node) {
    const auto beyond = v.route.begin() + static_cast<std::ptrdiff_t>(v.next) + 1;
    return std::find(beyond, v.route.end(), node) != v.route.end();
  }

  void set_route(int i, const std::vector<int>& route) {
    vehicles[i].route = route;
    crossings.set_route(i, route);
  }

  void schedule(double t, Kind kind, int index, uint32_t spell = 0, int node = -1) {
    queue.push({t, seq++, kind, index, spell, node});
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
  void reset_vehicle(Vehicle& v, const VehicleSpec& spec);
  void schedule_start();
  void step(const Scheduled& item);
  void obstacle_on(int k, double t);
  void obstacle_off(int k, double t);
  RunMetrics results();
  void position(const Vehicle& v, double t, double* x, double* y) const;
  void sample(double t, const StateSampler& sampler);
  std::vector<VehicleSnapshot> snapshots;
  void depart(int i, double t);
  void arrive(int i, double t);
  void encounter(int i, int node, double t);
  void report(int i, int node, double t);
  void send(Message m, double t);
  void deliver(int message, std::span<const int> receivers, double t);
  void receive(int j, int message, double t);
  void believe(int j, int message, double t);
  void relay(int j, int message, double t);
  void refute(int i, int node, double t);
  void false_report(int k, double t);
  void learn(int i, int node, double t, double severity, int source);
  void forget(int i, int node, double t);
  void self_trigger(int i, double t);
  void end_spell(int i, double t, UnblockReason reason);
  void continue_route(int i, double t);
  void gather(int i, int start, int cause, double t);
  void memory_plan_entries(const Vehicle& v, int cause);
  bool plan(int start, int destination);
  bool first_plan(int i);
  // Whether `route` passes a node of `excluded` (ascending).
  static bool passes_any(const std::vector<int>& route, std::span<const int> excluded);
  bool recalculate(int i, int start, int cause, RerouteReason reason, double t);
  void finish_at_horizon(double horizon);
  double free_flow_s(int source, int destination);
  double path_time_s(const std::vector<int>& route) const;
};

void Engine::Impl::reset(const Scenario& s, const Config& c, EventSink* out) {
  config = &c;
  rules = &c.mechanisms;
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
  reporters.assign(c.obstacles ? s.obstacles.size() : 0, {});
  channel.reset(rules->comm, s.channel_seed);
  sent.clear();
  relaying.clear();
  vehicles.resize(s.vehicles.size());
  for (size_t i = 0; i < s.vehicles.size(); ++i) reset_vehicle(vehicles[i], s.vehicles[i]);
  // Reports name obstacle nodes, or false reports' nodes.
  std::vector<char> reported(static_cast<size_t>(n), 0);
  for (const ObstacleSpec& o : s.obstacles) reported[static_cast<size_t>(o.node)] = 1;
  for (const FalseReport& f : s.false_reports) reported[static_cast<size_t>(f.node)] = 1;
  crossings.reset(static_cast<int>(s.vehicles.size()), std::move(reported));
  crossing_stamp.assign(s.vehicles.size(), 0);
  delivery_stamp = 0;
  const MemoryRules& memory = rules->memory;
  deferred_learning = memory.policy == MemoryPolicy::kPersistent && !memory.bounded() &&
                      rules->comm.instant_global() &&
                      rules->trust.defence == TrustDefence::kAcceptAll && s.false_reports.empty();
  // Then every message is a report that reaches every vehicle that talks (no refutations,
  // relays or false reports), and nobody forgets: what BroadcastMemory requires.
  shared_memory = deferred_learning && share_memory;
  log.clear();
  for (size_t i = 0; i < vehicles.size(); ++i) {
    if (!shares(vehicles[i])) continue;
    vehicles[i].shared = std::make_unique<BroadcastMemory>();
    vehicles[i].shared->reset(&log, static_cast<int>(i));
  }
}

void Engine::Impl::reset_vehicle(Vehicle& v, const VehicleSpec& spec) {
  v = Vehicle{};
  v.source = spec.source;
  v.destination = spec.destination;
  v.depart_s = spec.depart_s;
  // Mixed adoption: a vehicle of another configuration plays its switches (Config 1 has no
  // obstacles to adopt anything for).
  v.comm = config->comm;
  v.remembers = config->memory;
  v.self_reroute = config->self_reroute;
  if (spec.config != 0 && config->obstacles) {
    const Config own = config_by_id(spec.config);
    v.comm = own.comm;
    v.remembers = own.memory;
    v.self_reroute = own.self_reroute;
  }
  v.memory.reset(rules->memory.capacity);
}

void Engine::Impl::schedule_start() {
  // Start order (docs/model.md): each obstacle's opening then closing, then the departures,
  // then the false reports.
  for (size_t k = 0; k < reporters.size(); ++k) {
    const ObstacleSpec& o = scenario->obstacles[k];
    schedule(o.appear_s, Kind::kObstacleOn, static_cast<int>(k));
    if (o.clear_s < std::numeric_limits<double>::infinity()) {
      schedule(o.clear_s, Kind::kObstacleOff, static_cast<int>(k));
    }
  }
  for (size_t i = 0; i < vehicles.size(); ++i) {
    schedule(vehicles[i].depart_s, Kind::kDepart, static_cast<int>(i));
  }
  // Only planning ahead reads the departure order, and only on two or more route threads.
  departure_order.clear();
  if (route_threads >= 2) {
    departure_order.resize(vehicles.size());
    for (size_t i = 0; i < vehicles.size(); ++i) departure_order[i] = static_cast<int>(i);
    std::stable_sort(departure_order.begin(), departure_order.end(),
                     [&](int a, int b) { return vehicles[a].depart_s < vehicles[b].depart_s; });
  }
  departed = planned_ahead = 0;
  for (size_t k = 0; k < scenario->false_reports.size(); ++k) {
    schedule(scenario->false_reports[k].t, Kind::kFalseReport, static_cast<int>(k));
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
        const bool partial = vehicles[item.index].blocked_severity < 1.0;
        end_spell(item.index, item.t, partial ? UnblockReason::kPassed : UnblockReason::kWaited);
        continue_route(item.index, item.t);
      }
      break;
    case Kind::kForget:
      forget(item.index, item.node, item.t);
      break;
    case Kind::kDeliver:
      deliver(item.index, sent[static_cast<size_t>(item.index)].receivers, item.t);
      break;
    case Kind::kFalseReport:
      false_report(item.index, item.t);
      break;
  }
}

double Engine::Impl::free_flow_s(int source, int destination) {
  if (!routes.shortest_path(source, destination, {}, &path)) return 0.0;
  return path_time_s(path);
}

double Engine::Impl::path_time_s(const std::vector<int>& route) const {
  double s = 0.0;
  for (size_t k = 0; k + 1 < route.size(); ++k) s += network.arc_travel_s(route[k], route[k + 1]);
  return s;
}

RunMetrics Engine::Impl::results() {
  RunMetrics result;
  const bool all_finished = finished == static_cast<int>(vehicles.size());
  if (!all_finished) finish_at_horizon(config->horizon_s);
  result.end_s = all_finished ? last_event_t : config->horizon_s;
  result.vehicles.reserve(vehicles.size());
  for (size_t i = 0; i < vehicles.size(); ++i) {
    if (i % kDeparturesAhead == 0) plan_free_flow_ahead(i);
    Vehicle& v = vehicles[i];
    const double free_flow =
        v.free_flow_s >= 0 ? v.free_flow_s : free_flow_s(v.source, v.destination);
    v.metrics.detour_s = v.metrics.travel_s - free_flow;
    v.metrics.source = v.source;
    v.metrics.destination = v.destination;
    v.metrics.depart_s = v.depart_s;
    result.vehicles.push_back(v.metrics);
  }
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

// Where vehicle v is at t: linear along its movement, else at the node it stands on.
void Engine::Impl::position(const Vehicle& v, double t, double* x, double* y) const {
  if (is_moving(v.status)) {
    const double span = v.arc_end_s - v.arc_start_s;
    const double f = span > 0 ? std::clamp((t - v.arc_start_s) / span, 0.0, 1.0) : 1.0;
    const Node& a = network.node(v.arc_from);
    const Node& b = network.node(v.arc_to);
    *x = a.x + (b.x - a.x) * f;
    *y = a.y + (b.y - a.y) * f;
    return;
  }
  const int node = v.status == VehiclePhase::kNotDeparted ? v.source
                   : v.status == VehiclePhase::kBlocked   ? v.blocked_node
                                                          : v.destination;
  *x = network.node(node).x;
  *y = network.node(node).y;
}

void Engine::Impl::sample(double t, const StateSampler& sampler) {
  snapshots.resize(vehicles.size());
  for (size_t i = 0; i < vehicles.size(); ++i) {
    Vehicle& v = vehicles[i];
    VehicleSnapshot& out = snapshots[i];
    out = VehicleSnapshot{};
    out.status = v.status;
    catch_up(static_cast<int>(i));
    if (shares(v)) {
      v.shared->nodes(&out.memory);
    } else {
      v.memory.nodes(&out.memory);
    }
    position(v, t, &out.x, &out.y);
    if (is_moving(v.status)) {
      out.from = v.arc_from;
      out.to = v.arc_to;
      out.t0 = v.arc_start_s;
      out.t1 = v.arc_end_s;
    } else {
      out.node = v.status == VehiclePhase::kNotDeparted ? v.source
                 : v.status == VehiclePhase::kBlocked   ? v.blocked_node
                                                        : v.destination;
    }
    if (v.status != VehiclePhase::kFinished && !v.route.empty()) {
      out.route.assign(v.route.begin() + static_cast<std::ptrdiff_t>(v.next), v.route.end());
    }
  }
  sampler(t, snapshots);
}

// The first plans of the next departures, found on the route threads (RouteCache::prefetch)
// before each vehicle asks for its own (first_plan): their free-flow routes, then the plans
// of those whose free-flow route passes what they avoid. A guess: each avoids what it would
// avoid if it left now (gather at `t`; with deferred learning a vehicle that has not left
// already hears every report). A report sent before it leaves changes its plan, and then
// the guess costs a search, never a different path (the cache answers exactly). Plans with
// costs (soft memory, partial blockages) are left to the vehicle: the cache does not hold
// them.
void Engine::Impl::plan_departures_ahead(double t) {
  const size_t position = departed++;
  if (route_threads < 2 || position < planned_ahead) return;
  const size_t end = std::min(departure_order.size(), position + kDeparturesAhead);
  prefetched.clear();
  avoiding_ahead.clear();
  for (size_t k = position; k < end; ++k) {
    const int j = departure_order[k];
    const Vehicle& v = vehicles[static_cast<size_t>(j)];
    if (v.remembers && messages > 0) {
      gather(j, v.source, -1, t);
      if (query.has_costs()) continue;
      if (!query.excluded().empty()) {
        avoiding_ahead.push_back(
            {v.source, v.destination,
             std::vector<int>(query.excluded().begin(), query.excluded().end())});
      }
    }
    prefetched.push_back({v.source, v.destination, {}});
  }
  planned_ahead = end;
  routes.prefetch(prefetched, route_threads);
  prefetched.clear();
  for (RouteCache::Query& q : avoiding_ahead) {
    bool reached = false;
    if (!routes.peek(q.s, q.d, {}, &peeked, &reached) ||
        (reached && passes_any(peeked, q.excluded))) {
      prefetched.push_back(std::move(q));
    }
  }
  routes.prefetch(prefetched, route_threads);
}

// The free-flow times results() has still to find (vehicles whose first plan had costs:
// first_plan found the others'), for the next kDeparturesAhead vehicles from `first`: independent
// queries with nothing excluded, found on the route threads; the cache answers exactly, so the
// times are the same on any number of threads.
void Engine::Impl::plan_free_flow_ahead(size_t first) {
  if (route_threads < 2) return;
  prefetched.clear();
  const size_t end = std::min(vehicles.size(), first + kDeparturesAhead);
  for (size_t k = first; k < end; ++k) {
    const Vehicle& v = vehicles[k];
    if (v.free_flow_s < 0) prefetched.push_back({v.source, v.destination, {}});
  }
  routes.prefetch(prefetched, route_threads);
}

void Engine::Impl::depart(int i, double t) {
  plan_departures_ahead(t);
  Vehicle& v = vehicles[i];
  v.status = VehiclePhase::kAtNode;
  // The first plan avoids what the vehicle already knows; if nothing avoids it, it
  // plans with no exclusions. Neither is counted as a recalculation. A plan without costs
  // also gives the vehicle its free-flow time (first_plan).
  gather(i, v.source, -1, t);
  bool found = query.has_costs() ? plan(v.source, v.destination) : first_plan(i);
  if (!found && (!query.excluded().empty() || query.has_costs())) {
    query.begin(v.source, v.destination);
    found = first_plan(i);
  }
  assert(found && "a vehicle's destination must be reachable from its source");
  set_route(i, path);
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
    v.heard_until = sent.size();  // hears nothing more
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
  if (rules->trust.refutes() && v.memory.contains(node)) refute(i, node, t);
  continue_route(i, t);
}

void Engine::Impl::encounter(int i, int node, double t) {
  Vehicle& v = vehicles[i];
  ++v.metrics.encounters;
  if (!insert(v.blocked_at, node)) ++v.metrics.repeat_encounters;
  const double severity = scenario->obstacles[open_window[node]].severity;
  v.status = VehiclePhase::kBlocked;
  v.blocked_node = node;
  v.blocked_since = t;
  v.blocked_severity = severity;
  const uint32_t spell = ++v.spell;
  Event e = event(EventType::kBlocked, t, i, node);
  emit(e);
  if (v.remembers) learn(i, node, t, severity, -1);
  report(i, node, t);
  if (v.self_reroute) schedule(t + config->reroute_after_s, Kind::kSelfTrigger, i, spell);
  // A partial obstacle (severity < 1) holds the vehicle that fraction of the clearance time.
  const double hold = severity < 1.0 ? severity * config->clearance_s : config->clearance_s;
  schedule(t + hold, Kind::kClearance, i, spell);
}

// Step 1's broadcast <i, v, t>: once per obstacle window (the paper); with consensus k by
// each of the first k vehicles blocked there; with confirmation at every encounter.
void Engine::Impl::report(int i, int node, double t) {
  if (!vehicles[i].comm) return;
  const int window = open_window[node];
  std::vector<int>& who = reporters[window];
  if (rules->memory.policy != MemoryPolicy::kConfirmation) {
    if (static_cast<int>(who.size()) >= rules->trust.reporters_per_window()) return;
    if (std::find(who.begin(), who.end(), i) != who.end()) return;
  }
  who.push_back(i);
  Message m;
  m.origin = m.sender = i;
  m.node = node;
  m.severity = scenario->obstacles[window].severity;
  send(std::move(m), t);
}

// Puts a message on the channel: the sender's line, then its delivery (docs/model.md,
// "Communication"). The paper's channel delivers at once to every other vehicle that has not
// finished, in vehicle index order.
void Engine::Impl::send(Message m, double t) {
  Vehicle& from = vehicles[m.sender];
  m.key =
      DeliveryModel::message_key(static_cast<int>(m.kind), m.origin, m.node, m.sender, from.sent++);
  const int id = static_cast<int>(sent.size());
  if (m.first < 0) m.first = id;
  m.t = t;
  ++messages;
  static constexpr EventType kLine[] = {EventType::kBroadcast, EventType::kFalseReport,
                                        EventType::kRefute};
  const bool relayed = m.first != id;
  Event e =
      event(relayed ? EventType::kRelay : kLine[static_cast<int>(m.kind)], t, m.sender, m.node);
  if (relayed) e.sender = m.origin;
  emit(e);
  if (shared_memory) log.append({m.node, m.t, m.severity, m.origin}, m.sender);
  sent.push_back(std::move(m));
  const Message& msg = sent.back();
  std::vector<int> receivers;
  double sx = 0, sy = 0;
  position(from, t, &sx, &sy);
  for (int j = 0; j < static_cast<int>(vehicles.size()); ++j) {
    const Vehicle& v = vehicles[j];
    if (j == msg.sender || v.status == VehiclePhase::kFinished || !v.comm) continue;
    double x = 0, y = 0;
    if (!channel.rules().instant_global()) position(v, t, &x, &y);
    const Reach reach = channel.rules().instant_global()
                            ? Reach::kHeard
                            : channel.reach(std::hypot(x - sx, y - sy), msg.key, j);
    if (reach == Reach::kHeard) {
      receivers.push_back(j);
      continue;
    }
    Event lost = event(EventType::kLost, t, j, msg.node);
    lost.sender = msg.sender;
    lost.lost_reason = reach == Reach::kOutOfRange ? LostReason::kRange : LostReason::kLoss;
    emit(lost);
  }
  if (channel.rules().latency_s > 0) {
    sent[static_cast<size_t>(id)].receivers = std::move(receivers);
    schedule(t + channel.rules().latency_s, Kind::kDeliver, id);
    return;
  }
  deliver(id, receivers, t);
}

void Engine::Impl::deliver(int message, std::span<const int> receivers, double t) {
  const bool outer = relaying.empty();
  const int node = sent[static_cast<size_t>(message)].node;
  if (crossings.watched(node)) {
    ++delivery_stamp;
    crossings.vehicles_on(node, &crossing);
    for (int j : crossing) crossing_stamp[static_cast<size_t>(j)] = delivery_stamp;
    prefetch_recalculations(message, t);
  }
  for (int j : receivers) {
    if (vehicles[j].status == VehiclePhase::kFinished) continue;  // finished while under way
    receive(j, message, t);
  }
  // Receivers pass reports on once the delivery is done, in vehicle index order.
  if (!outer) return;
  for (size_t k = 0; k < relaying.size(); ++k) relay(relaying[k].first, relaying[k].second, t);
  relaying.clear();
}

// The plans the receivers whose route crosses the reported node will ask for, found on the
// route threads before the delivery asks for them one by one (RouteCache::prefetch). Only
// with deferred learning: then a receiver's memory is already what it will plan with.
void Engine::Impl::prefetch_recalculations(int message, double t) {
  if (route_threads < 2 || !deferred_learning || crossing.size() < 2) return;
  const Message& m = sent[static_cast<size_t>(message)];
  prefetched.clear();
  for (int j : crossing) {
    const Vehicle& v = vehicles[j];
    if (j == m.sender || !v.comm || v.status == VehiclePhase::kFinished ||
        v.status == VehiclePhase::kNotDeparted) {
      continue;
    }
    if (!passes_beyond_decision(v, m.node)) continue;
    const int decision = v.route[v.next];
    gather(j, decision, m.node, t);
    if (query.has_costs()) continue;
    prefetched.push_back({decision, v.destination,
                          std::vector<int>(query.excluded().begin(), query.excluded().end())});
  }
  routes.prefetch(prefetched, route_threads);
}

void Engine::Impl::receive(int j, int message, double t) {
  Vehicle& v = vehicles[j];
  const Message& m = sent[static_cast<size_t>(message)];
  if (m.kind == MessageKind::kRefutation) {
    const VehicleMemory::Entry* entry = v.memory.find(m.node);
    if (!entry) return;
    if (rules->trust.defence == TrustDefence::kReputation && entry->source >= 0) {
      v.trust.distrust(entry->source);
    }
    Event f = event(EventType::kForget, t, j, m.node);
    f.forget_reason = ForgetReason::kRefuted;
    v.memory.forget(m.node);
    emit(f);
    return;
  }
  if (rules->comm.relay) {  // a report heard twice (directly and relayed) counts once
    if (j == m.origin || std::find(v.heard.begin(), v.heard.end(), m.first) != v.heard.end()) {
      return;
    }
    v.heard.push_back(m.first);
  }
  // Whether it knows the node matters only where one report is not enough (consensus).
  const bool known = rules->trust.reporters_per_window() > 1 && v.memory.contains(m.node);
  const auto verdict = v.trust.judge(rules->trust, m.node, m.origin, known);
  if (verdict != ReportFilter::Verdict::kAccept) {
    Event r = event(EventType::kReject, t, j, m.node);
    r.sender = m.sender;
    r.reject_reason = verdict == ReportFilter::Verdict::kPending ? RejectReason::kConsensus
                                                                 : RejectReason::kReputation;
    emit(r);
    return;
  }
  believe(j, message, t);
}

// Steps 2-3: the report is believed. With memory, v joins O_i; a departed vehicle whose
// route crosses v beyond its decision node recalculates from there.
void Engine::Impl::believe(int j, int message, double t) {
  Vehicle& v = vehicles[j];
  const Message& m = sent[static_cast<size_t>(message)];
  Event r = event(EventType::kReceive, t, j, m.node);
  r.sender = m.sender;
  emit(r);
  if (m.kind == MessageKind::kFalseReport) ++v.metrics.false_avoidances;
  if (v.remembers && !defers(v)) learn(j, m.node, t, m.severity, m.origin);
  if (rules->comm.relay && m.first == message) relaying.emplace_back(j, message);
  if (v.status == VehiclePhase::kNotDeparted) return;  // only stores it
  if (crossings.watched(m.node) && crossing_stamp[static_cast<size_t>(j)] != delivery_stamp) {
    return;  // its route does not pass the node at all
  }
  if (!passes_beyond_decision(v, m.node)) return;
  const int decision = v.route[v.next];
  if (recalculate(j, decision, m.node, RerouteReason::kMessage, t)) {
    set_route(j, path);
    v.next = 0;
  }
}

void Engine::Impl::relay(int j, int message, double t) {
  if (vehicles[j].status == VehiclePhase::kFinished) return;
  Message copy;
  const Message& m = sent[static_cast<size_t>(message)];
  copy.kind = m.kind;
  copy.origin = m.origin;
  copy.sender = j;
  copy.node = m.node;
  copy.severity = m.severity;
  copy.first = message;
  send(std::move(copy), t);
}

// Plausibility: vehicle i stands on a node it remembers, and nothing is there. It drops the
// entry and (with comm) says so.
void Engine::Impl::refute(int i, int node, double t) {
  Vehicle& v = vehicles[i];
  const VehicleMemory::Entry* entry = v.memory.find(node);
  if (rules->trust.defence == TrustDefence::kReputation && entry->source >= 0) {
    v.trust.distrust(entry->source);
  }
  Event f = event(EventType::kForget, t, i, node);
  f.forget_reason = ForgetReason::kRefuted;
  v.memory.forget(node);
  emit(f);
  if (!v.comm) return;
  Message m;
  m.kind = MessageKind::kRefutation;
  m.origin = m.sender = i;
  m.node = node;
  send(std::move(m), t);
}

void Engine::Impl::false_report(int k, double t) {
  const FalseReport& r = scenario->false_reports[static_cast<size_t>(k)];
  const Vehicle& v = vehicles[r.vehicle];
  if (v.status == VehiclePhase::kFinished || !v.comm) return;  // gone, or no radio
  Message m;
  m.kind = MessageKind::kFalseReport;
  m.origin = m.sender = r.vehicle;
  m.node = r.node;
  send(std::move(m), t);
}

void Engine::Impl::learn(int i, int node, double t, double severity, int source) {
  catch_up(i);
  Vehicle& v = vehicles[i];
  if (shares(v)) {
    v.shared->learn(node, t, severity, source);
    return;  // nothing decays
  }
  v.memory.learn(node, t, severity, source);
  if (rules->memory.decays()) {
    schedule(t + rules->memory.delta_s, Kind::kForget, i, 0, node);
  }
}

// A decaying entry's end: it lapses unless it was learned again since.
void Engine::Impl::forget(int i, int node, double t) {
  Vehicle& v = vehicles[i];
  if (v.status == VehiclePhase::kFinished) return;
  const VehicleMemory::Entry* entry = v.memory.find(node);
  if (!entry || entry->learned_s + rules->memory.delta_s != t) return;  // refreshed or gone
  v.memory.forget(node);
  Event f = event(EventType::kForget, t, i, node);
  f.forget_reason = ForgetReason::kExpired;
  emit(f);
}

void Engine::Impl::self_trigger(int i, double t) {
  Vehicle& v = vehicles[i];
  if (v.prev_node < 0) return;  // has not moved: stays blocked
  const int back_to = v.prev_node;
  const int node = v.blocked_node;
  if (!recalculate(i, back_to, node, RerouteReason::kSelf, t)) return;
  set_route(i, path);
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
  if (rules->hold_down_s > 0) v.held.hold(v.blocked_node, t + rules->hold_down_s);
  Event e = event(EventType::kUnblocked, t, i, v.blocked_node);
  e.unblock_reason = reason;
  emit(e);
}

// Algorithm 1's O' = O \ {start, d_i}: with memory O_i (the k - 1 most recent besides the
// cause, with a capacity); without memory only the node that caused this recalculation, so a
// memory-less vehicle forgets every earlier obstacle. Beyond the paper: held-down nodes are
// excluded too, and nodes known as costs (soft memory, partial obstacles) cost instead.
void Engine::Impl::gather(int i, int start, int cause, double t) {
  catch_up(i);
  const Vehicle& v = vehicles[i];
  const MemoryRules& memory = rules->memory;
  query.begin(start, v.destination);
  if (v.remembers) {
    memory_plan_entries(v, cause);
    for (const VehicleMemory::Entry* e : plan_entries) {
      if (memory.policy == MemoryPolicy::kSoft) {
        const double fresh = std::max(0.0, 1.0 - (t - e->learned_s) / memory.delta_s);
        query.cost(e->node, memory.soft_penalty_s * fresh * e->severity);
      } else if (e->severity < 1.0) {
        query.cost(e->node, e->severity * config->clearance_s);
      } else {
        query.avoid(e->node);
      }
    }
  }
  if (cause >= 0) {  // the obstacle at hand: what it is known to be right now
    VehicleMemory::Entry shared_cause;
    const VehicleMemory::Entry* known = !shares(v) ? v.memory.find(cause)
                                        : v.shared->find(cause, &shared_cause) ? &shared_cause
                                                                               : nullptr;
    const double severity = known ? known->severity
                            : open_window[cause] >= 0
                                ? scenario->obstacles[open_window[cause]].severity
                                : 1.0;
    if (severity < 1.0) {
      query.cost(cause, severity * config->clearance_s);
    } else {
      query.avoid(cause);
    }
  }
  if (rules->hold_down_s > 0) {
    held_nodes.clear();
    v.held.held_at(t, &held_nodes);
    for (int node : held_nodes) query.avoid(node);
  }
  query.finish();
}

// VehicleMemory::plan_entries of v's O_i into `plan_entries`, whichever keeps it.
void Engine::Impl::memory_plan_entries(const Vehicle& v, int cause) {
  if (!shares(v)) {
    v.memory.plan_entries(cause, &plan_entries);
    return;
  }
  v.shared->entries(&shared_entries);  // no capacity: every entry but the cause
  plan_entries.clear();
  for (const VehicleMemory::Entry& e : shared_entries) {
    if (e.node != cause) plan_entries.push_back(&e);
  }
}

// A first plan that costs nothing extra (query.has_costs() is false): the vehicle's
// free-flow route first, which its detour needs anyway (free_flow_s), and which is also the
// plan when it passes no node the vehicle avoids: a shortest path that stays inside a part of
// the network is that part's shortest path, tie for tie (docs/model.md, "Routing"). Only a
// free-flow route through an avoided node costs a second search.
bool Engine::Impl::first_plan(int i) {
  Vehicle& v = vehicles[i];
  const bool reached = routes.shortest_path(v.source, v.destination, {}, &path);
  if (reached) v.free_flow_s = path_time_s(path);
  if (!reached || query.excluded().empty() || !passes_any(path, query.excluded())) return reached;
  return plan(v.source, v.destination);
}

bool Engine::Impl::passes_any(const std::vector<int>& route, std::span<const int> excluded) {
  return std::any_of(route.begin(), route.end(), [&](int node) {
    return std::binary_search(excluded.begin(), excluded.end(), node);
  });
}

bool Engine::Impl::plan(int start, int destination) {
  if (!query.has_costs()) return routes.shortest_path(start, destination, query.excluded(), &path);
  return cost_router.shortest_path(start, destination, query.excluded(), query.costs(), &path);
}

bool Engine::Impl::recalculate(int i, int start, int cause, RerouteReason reason, double t) {
  Vehicle& v = vehicles[i];
  gather(i, start, cause, t);
  const bool found = plan(start, v.destination);
  ++v.metrics.recalculations;
  Event e = event(EventType::kReroute, t, i, start);
  e.reroute_reason = reason;
  e.excluded = query.excluded();
  costed_nodes.clear();
  for (const NodeCost& c : query.costs()) costed_nodes.push_back(c.node);
  e.penalized = costed_nodes;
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

Engine::Engine(const Network& network, int route_threads)
    : impl_(std::make_unique<Impl>(network, route_threads)) {}
Engine::~Engine() = default;

void Engine::share_broadcast_memory(bool on) { impl_->share_memory = on; }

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
