#include "replay/timeline.h"

#include <algorithm>
#include <memory>

#include "replay/trace_reader.h"
#include "sim/io/trace_format.h"
#include "sim/vehicle_memory.h"

namespace loopscope {

namespace {
// Number of entries of sorted `times` that are <= t.
size_t count_upto(const std::vector<double>& times, double t) {
  return static_cast<size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin());
}
}  // namespace

namespace {

// Append-only storage in fixed chunks: it never moves what it holds, so a trace of
// millions of events is staged without the copies and page touches of a doubling vector.
template <class T>
class Staging {
 public:
  void push(const T& x, int owner) {
    if (size_ % kChunk == 0) {
      items_.push_back(std::make_unique<T[]>(kChunk));
      owners_.push_back(std::make_unique<int[]>(kChunk));
    }
    items_.back()[size_ % kChunk] = x;
    owners_.back()[size_ % kChunk] = owner;
    ++size_;
  }
  // Moves vehicle i's items to out[begin[i], begin[i + 1]), keeping their order (a
  // counting sort by owner), and frees the chunks.
  void group_into(size_t vehicles, std::vector<T>* out, std::vector<size_t>* begin) {
    begin->assign(vehicles + 1, 0);
    for_each([&](const T&, int owner) { ++(*begin)[static_cast<size_t>(owner) + 1]; });
    for (size_t i = 0; i < vehicles; ++i) (*begin)[i + 1] += (*begin)[i];
    std::vector<size_t> fill(begin->begin(), begin->end() - 1);
    out->resize(size_);
    for_each([&](const T& x, int owner) { (*out)[fill[static_cast<size_t>(owner)]++] = x; });
    items_.clear();
    owners_.clear();
    size_ = 0;
  }

 private:
  static constexpr size_t kChunk = size_t{1} << 14;
  template <class F>
  void for_each(F f) const {
    for (size_t k = 0; k < size_; ++k)
      f(items_[k / kChunk][k % kChunk], owners_[k / kChunk][k % kChunk]);
  }
  std::vector<std::unique_ptr<T[]>> items_;
  std::vector<std::unique_ptr<int[]>> owners_;
  size_t size_ = 0;
};

}  // namespace

// Turns the checked event stream into the index. Each vehicle's current segment is kept
// in a small dense array; closed segments, route plans, memory insertions and reroute
// times are staged in event order and grouped by vehicle at the end. Per vehicle it
// keeps only what the next event needs: its current segment, the nodes it was blocked
// at, O_i.
class TimelineBuilder {
 public:
  explicit TimelineBuilder(Timeline* out) : t_(*out) {}

  void begin() {
    const TraceHeader& h = t_.header_;
    const size_t n = h.scenario.vehicles.size();
    blocked_at_.assign(n, {});
    // Only a capacity's evictions need each vehicle's O_i replayed as the engine keeps it;
    // without one a learn or a forget is the change itself.
    const int capacity = h.config.mechanisms.memory.capacity;
    if (capacity > 0) {
      known_.assign(n, {});
      for (VehicleMemory& m : known_) m.reset(capacity);
    }
    shared_broadcasts_ = !h.receive_events && capacity <= 0;
    if (shared_broadcasts_) t_.broadcasts_received_.assign(n, 0);
    remembers_.assign(n, 0);
    hears_.assign(n, 0);
    for (size_t i = 0; i < n; ++i) {
      const Config c = h.vehicle_config(static_cast<int>(i));
      remembers_[i] = c.memory ? 1 : 0;
      hears_[i] = c.comm ? 1 : 0;
    }
    finished_.assign(n, 0);
    open_.resize(n);
    for (size_t i = 0; i < n; ++i) open_[i].to = h.scenario.vehicles[i].source;
  }

  void on_event(const Event& e) {
    const TraceHeader& h = t_.header_;
    if (is_message_event(e.type)) {
      t_.messages_.push_back(e.t);
      // Without receive lines (only the paper's channel allows that), every unfinished vehicle
      // with comm but the sender receives a report (docs/model.md, "Rules": Delivery); with
      // them, their receive lines say who.
      if (shared_broadcasts_ && e.type != EventType::kRefute) {
        t_.broadcasts_.push_back({e.t, e.node, e.vehicle});
      } else if (!h.receive_events && e.type != EventType::kRefute) {
        for (int j = 0; j < static_cast<int>(remembers_.size()); ++j) {
          if (j != e.vehicle && !finished_[static_cast<size_t>(j)] && receives_broadcasts(j)) {
            remember(j, e.node, e.t);
          }
        }
      }
      return;
    }
    if (e.vehicle < 0) return;  // obstacle windows come from the header
    const int i = e.vehicle;
    const Segment& last = open_[static_cast<size_t>(i)];
    switch (e.type) {
      case EventType::kDepart:
        t_.departs_.push_back(e.t);
        push(i, e.t, kInf, -1, e.node, VehiclePhase::kAtNode);
        plan(i, e.t, 0, e.route);
        break;
      case EventType::kMove:
        push(i, e.t, e.arrive_s, e.from, e.to, VehiclePhase::kMoving, 1);
        break;
      case EventType::kBacktrack:
        t_.backtracks_.push_back(e.t);
        push(i, e.t, e.arrive_s, e.from, e.to, VehiclePhase::kBacktracking);
        break;
      case EventType::kArrive:
        push(i, e.t, kInf, last.from, e.node, VehiclePhase::kAtNode);
        break;
      case EventType::kBlocked: {
        t_.encounters_.push_back(e.t);
        std::vector<int>& seen = blocked_at_[static_cast<size_t>(i)];
        auto it = std::lower_bound(seen.begin(), seen.end(), e.node);
        if (it != seen.end() && *it == e.node) {
          t_.repeats_.push_back(e.t);
        } else {
          seen.insert(it, e.node);
        }
        blocked_change(e.t, +1);
        push(i, e.t, kInf, last.from, e.node, VehiclePhase::kBlocked, 0, 1);
        remember(i, e.node, e.t);
        break;
      }
      case EventType::kUnblocked:
        blocked_change(e.t, -1);
        push(i, e.t, kInf, last.from, e.node, VehiclePhase::kAtNode);
        break;
      case EventType::kFinish:
        t_.finishes_.push_back(e.t);
        finished_[static_cast<size_t>(i)] = 1;
        if (shared_broadcasts_ && receives_broadcasts(i)) {
          t_.broadcasts_received_[static_cast<size_t>(i)] = broadcast_count();
        }
        push(i, e.t, kInf, last.from, e.node, VehiclePhase::kFinished);
        break;
      case EventType::kReroute:
        t_.reroutes_.push_back(e.t);
        reroutes_.push(e.t, i);
        if (e.route_found) plan(i, e.t, last.moves, e.route);
        break;
      case EventType::kReceive:
        remember(i, e.node, e.t);
        break;
      case EventType::kForget:
        // Without a capacity's copy of O_i the drop is recorded as it stands (memory_at drops
        // only what is there, as forget() would).
        if (known_.empty() ? remembers_[static_cast<size_t>(i)] != 0
                           : known_[static_cast<size_t>(i)].forget(e.node)) {
          memory_.push(Timeline::MemoryChange(e.t, e.node, false, broadcast_count()), i);
        }
        break;
      default:  // the messages (above), obstacle windows, lost and rejected reports
        break;
    }
  }

  void finish() {
    const size_t n = open_.size();
    if (shared_broadcasts_) {  // those still on the road heard every report
      for (size_t i = 0; i < n; ++i) {
        if (!finished_[i] && receives_broadcasts(static_cast<int>(i))) {
          t_.broadcasts_received_[i] = broadcast_count();
        }
      }
    }
    for (size_t i = 0; i < n; ++i) segments_.push(open_[i], static_cast<int>(i));
    segments_.group_into(n, &t_.segments_, &t_.segment_begin_);
    plans_.group_into(n, &t_.plans_, &t_.plan_begin_);
    memory_.group_into(n, &t_.memory_, &t_.memory_begin_);
    reroutes_.group_into(n, &t_.vehicle_reroutes_, &t_.vehicle_reroute_begin_);
  }

 private:
  static constexpr double kInf = std::numeric_limits<double>::infinity();

  void push(int i, double t0, double t1, int from, int to, VehiclePhase kind,
            uint32_t more_moves = 0, uint32_t more_encounters = 0) {
    Segment& open = open_[static_cast<size_t>(i)];
    if (!is_moving(open.kind)) open.t1 = t0;
    segments_.push(open, i);
    open.t0 = t0;
    open.t1 = t1;
    open.from = from;
    open.to = to;
    open.kind = kind;
    open.moves += more_moves;
    open.encounters += more_encounters;
  }
  void plan(int i, double t, uint32_t moves, std::span<const int> route) {
    plans_.push({t, moves, static_cast<uint32_t>(t_.route_nodes_.size()),
                 static_cast<uint32_t>(route.size())},
                i);
    t_.route_nodes_.insert(t_.route_nodes_.end(), route.begin(), route.end());
  }
  // O_i by the engine's own rules (sim/vehicle_memory.h): a capacity's evictions are no
  // lines of the trace.
  void remember(int i, int node, double t) {
    if (!remembers_[static_cast<size_t>(i)]) return;
    const int evicted =
        known_.empty() ? -1 : known_[static_cast<size_t>(i)].learn(node, t, 1.0, -1);
    memory_.push(Timeline::MemoryChange(t, node, true, broadcast_count()), i);
    if (evicted >= 0) memory_.push(Timeline::MemoryChange(t, evicted, false, broadcast_count()), i);
  }
  // Who gets a report without a receive line (docs/model.md, "Rules": Delivery): every
  // unfinished vehicle with comm and memory whose lines are traced, but the sender.
  bool receives_broadcasts(int i) const {
    return remembers_[static_cast<size_t>(i)] && hears_[static_cast<size_t>(i)] &&
           t_.header_.traces_vehicle(i);
  }
  uint32_t broadcast_count() const { return static_cast<uint32_t>(t_.broadcasts_.size()); }
  void blocked_change(double t, int delta) {
    const int now = (t_.blocked_n_.empty() ? 0 : t_.blocked_n_.back()) + delta;
    t_.blocked_t_.push_back(t);
    t_.blocked_n_.push_back(now);
  }

  Timeline& t_;
  std::vector<Segment> open_;  // per vehicle: its current segment
  Staging<Segment> segments_;  // closed segments
  Staging<Timeline::RoutePlan> plans_;
  Staging<Timeline::MemoryChange> memory_;
  Staging<double> reroutes_;
  std::vector<std::vector<int>> blocked_at_;
  std::vector<VehicleMemory> known_;     // O_i so far, with a capacity only
  bool shared_broadcasts_ = false;       // Timeline::Broadcast
  std::vector<char> remembers_, hears_;  // per vehicle: its configuration's memory and comm
  std::vector<char> finished_;
};

Status Timeline::load(const std::string& path, Timeline* out) {
  TraceReader reader;
  if (Status s = reader.open(path); !s.ok()) return s;
  Timeline t;
  t.path_ = path;
  t.header_ = reader.header();
  TimelineBuilder builder(&t);
  builder.begin();
  TraceEventLine line;
  while (reader.next(&line)) builder.on_event(line.event);
  if (!reader.status().ok()) return reader.status();
  builder.finish();
  if (reader.complete()) t.summary_ = reader.summary();
  t.warnings_ = reader.warnings();
  t.event_count_ = reader.event_count();
  t.last_event_t_ = reader.last_t();
  *out = std::move(t);
  return Status::Ok();
}

Status Timeline::from_events(
    std::string name, TraceHeader header,
    const std::function<Status(EventSink* sink, TraceSummary* summary)>& play, Timeline* out) {
  // The events a trace file would hold, counted as the reader counts its lines.
  class Sink final : public EventSink {
   public:
    explicit Sink(TimelineBuilder* builder, bool receive_events)
        : builder_(*builder), receive_events_(receive_events) {}
    void on_event(const Event& e) override {
      if (!receive_events_ && e.type == EventType::kReceive) return;
      builder_.on_event(e);
      ++count;
      last_t = e.t;
    }
    int64_t count = 0;
    double last_t = 0.0;

   private:
    TimelineBuilder& builder_;
    bool receive_events_;
  };
  Timeline t;
  t.path_ = std::move(name);
  t.header_ = std::move(header);
  TimelineBuilder builder(&t);
  builder.begin();
  Sink sink(&builder, t.header_.receive_events);
  TraceSummary summary;
  if (Status s = play(&sink, &summary); !s.ok()) return s;
  builder.finish();
  t.summary_ = std::move(summary);
  t.event_count_ = sink.count;
  t.last_event_t_ = sink.last_t;
  *out = std::move(t);
  return Status::Ok();
}

double Timeline::end_s() const { return summary_ ? summary_->t : last_event_t_; }

size_t Timeline::segment_index_at(int vehicle, double t) const {
  const std::span<const Segment> s = segments(vehicle);
  auto it = std::upper_bound(s.begin() + 1, s.end(), t,
                             [](double x, const Segment& seg) { return x < seg.t0; });
  return static_cast<size_t>(it - s.begin()) - 1;
}

std::span<const int> Timeline::route_at(int vehicle, double t) const {
  const Segment& seg = segment_at(vehicle, t);
  if (seg.kind == VehiclePhase::kNotDeparted || seg.kind == VehiclePhase::kFinished) return {};
  const auto first = plans_.begin() + static_cast<std::ptrdiff_t>(plan_begin_[vehicle]);
  const auto last = plans_.begin() + static_cast<std::ptrdiff_t>(plan_begin_[vehicle + 1]);
  auto it = std::upper_bound(first, last, t, [](double x, const RoutePlan& p) { return x < p.t; });
  if (it == first) return {};
  const RoutePlan& p = *(it - 1);
  const uint32_t offset = std::min(seg.moves - p.moves_at, p.size);
  return std::span<const int>(route_nodes_).subspan(p.begin + offset, p.size - offset);
}

void Timeline::apply_memory_change(double t, int node, bool learned,
                                   std::vector<MemoryEntry>* out) const {
  auto at = std::lower_bound(out->begin(), out->end(), node,
                             [](const MemoryEntry& e, int n) { return e.node < n; });
  const bool there = at != out->end() && at->node == node;
  if (learned && there) {
    at->learned_s = t;
  } else if (learned) {
    out->insert(at, {node, t});
  } else if (there) {
    out->erase(at);
  }
}

void Timeline::memory_entries_at(int vehicle, double t, std::vector<MemoryEntry>* out) const {
  const auto first = memory_.begin() + static_cast<std::ptrdiff_t>(memory_begin_[vehicle]);
  const auto last = memory_.begin() + static_cast<std::ptrdiff_t>(memory_begin_[vehicle + 1]);
  auto end =
      std::upper_bound(first, last, t, [](double x, const MemoryChange& a) { return x < a.t; });
  // The shared reports it received up to t, merged with its own changes in trace order.
  size_t heard = 0;
  if (!broadcasts_received_.empty()) {
    const auto b_end = broadcasts_.begin() + broadcasts_received_[static_cast<size_t>(vehicle)];
    heard =
        static_cast<size_t>(std::upper_bound(broadcasts_.begin(), b_end, t,
                                             [](double x, const Broadcast& b) { return x < b.t; }) -
                            broadcasts_.begin());
  }
  out->clear();
  size_t k = 0;
  const auto hear_upto = [&](size_t stop) {
    for (; k < stop; ++k) {
      const Broadcast& b = broadcasts_[k];
      if (b.sender != vehicle) apply_memory_change(b.t, b.node, true, out);
    }
  };
  for (auto it = first; it != end; ++it) {
    hear_upto(std::min<size_t>(heard, it->broadcasts_before));
    apply_memory_change(it->t, it->node, it->learned != 0, out);
  }
  hear_upto(heard);
}

void Timeline::memory_at(int vehicle, double t, std::vector<int>* out) const {
  thread_local std::vector<MemoryEntry> entries;
  memory_entries_at(vehicle, t, &entries);
  out->clear();
  for (const MemoryEntry& e : entries) out->push_back(e.node);
}

int Timeline::recalculations_at(int vehicle, double t) const {
  const auto first =
      vehicle_reroutes_.begin() + static_cast<std::ptrdiff_t>(vehicle_reroute_begin_[vehicle]);
  const auto last =
      vehicle_reroutes_.begin() + static_cast<std::ptrdiff_t>(vehicle_reroute_begin_[vehicle + 1]);
  return static_cast<int>(std::upper_bound(first, last, t) - first);
}

void Timeline::active_obstacles_at(double t, std::vector<int>* out) const {
  out->clear();
  for (const ObstacleSpec& o : header_.scenario.obstacles) {
    if (o.appear_s <= t && t < o.clear_s) out->push_back(o.node);
  }
  std::sort(out->begin(), out->end());
  out->erase(std::unique(out->begin(), out->end()), out->end());
}

TimelineCounters Timeline::counters_at(double t) const {
  TimelineCounters c;
  c.departed = static_cast<int>(count_upto(departs_, t));
  c.finished = static_cast<int>(count_upto(finishes_, t));
  c.recalculations = static_cast<int>(count_upto(reroutes_, t));
  c.encounters = static_cast<int>(count_upto(encounters_, t));
  c.repeat_encounters = static_cast<int>(count_upto(repeats_, t));
  c.backtracks = static_cast<int>(count_upto(backtracks_, t));
  c.messages = static_cast<int>(count_upto(messages_, t));
  const size_t k = count_upto(blocked_t_, t);
  c.blocked = k == 0 ? 0 : blocked_n_[k - 1];
  return c;
}

}  // namespace loopscope
