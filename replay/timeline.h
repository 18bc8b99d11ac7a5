#pragma once
// A trace indexed over time: each vehicle's trip as time segments, its planned routes and
// known-obstacle set as they change, and the run's counters, so that any moment is a
// handful of binary searches away (replay/state.h puts them together).
//
// Built in one streaming pass over the trace; memory grows with the vehicles, segments,
// route changes and memory insertions, never with the text. Reports that reach every
// hearing vehicle (a trace without receive lines) are kept once for all of them.

#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "replay/trace_header.h"
#include "replay/trace_summary.h"
#include "sim/base/status.h"
#include "sim/event.h"
#include "sim/vehicle_phase.h"

namespace loopscope {

// One stretch of a trip over which the position follows one rule. A segment holds from its
// t0 until the next segment's t0 (several may start at the same t: the last one counts).
struct Segment {
  double t0 = -std::numeric_limits<double>::infinity();
  double t1 = std::numeric_limits<double>::infinity();  // moving: arrival; else its end
  int from = -1;  // moving: the arc's tail; at a node: where it came from (-1: nowhere yet)
  int to = -1;    // moving: the arc's head; at a node: the node
  VehiclePhase kind = VehiclePhase::kNotDeparted;
  uint32_t moves = 0;       // forward moves started so far, this one included
  uint32_t encounters = 0;  // blocked events so far, this one included
};

// Monotone run counters at one moment.
struct TimelineCounters {
  int departed = 0;
  int finished = 0;
  int blocked = 0;  // blocked right now
  int recalculations = 0;
  int encounters = 0;
  int repeat_encounters = 0;
  int backtracks = 0;
  int messages = 0;
};

class Timeline {
 public:
  // Reads and indexes the trace at `path`. A trace cut short loads with a warning.
  static Status load(const std::string& path, Timeline* out);
  // Indexes events that never went through a file (replay/run_timeline.h feeds it a run):
  // `header` is what the trace's header line reads back as; `play` reports every event to
  // the sink, in trace order, then sets the summary the trace would end with. `name`
  // stands for the path in messages. Trusts the events (nothing is re-checked).
  static Status from_events(
      std::string name, TraceHeader header,
      const std::function<Status(EventSink* sink, TraceSummary* summary)>& play, Timeline* out);

  const TraceHeader& header() const { return header_; }
  const std::string& path() const { return path_; }
  bool complete() const { return summary_.has_value(); }
  const std::optional<TraceSummary>& summary() const { return summary_; }
  const std::vector<std::string>& warnings() const { return warnings_; }
  int64_t event_count() const { return event_count_; }
  // When the run ended: the summary's t, or the last event's t for a trace cut short.
  double end_s() const;
  double last_event_t() const { return last_event_t_; }
  int vehicle_count() const { return header_.vehicle_count(); }

  std::span<const Segment> segments(int vehicle) const {
    return std::span<const Segment>(segments_).subspan(
        segment_begin_[vehicle], segment_begin_[vehicle + 1] - segment_begin_[vehicle]);
  }
  // The segment vehicle i is in at t, after every event with time <= t (binary search).
  size_t segment_index_at(int vehicle, double t) const;
  const Segment& segment_at(int vehicle, double t) const {
    return segments_[segment_begin_[vehicle] + segment_index_at(vehicle, t)];
  }
  // Its planned route at t from the decision node on (empty before departure and after
  // finishing).
  std::span<const int> route_at(int vehicle, double t) const;
  // O_i at t, ascending (empty without memory).
  void memory_at(int vehicle, double t, std::vector<int>* out) const;
  // The same with when each entry was last learned (observed or received), for memory that
  // fades (docs/rendering.md).
  struct MemoryEntry {
    int node;
    double learned_s;
  };
  void memory_entries_at(int vehicle, double t, std::vector<MemoryEntry>* out) const;
  int recalculations_at(int vehicle, double t) const;
  // Nodes with an open obstacle window at t ([appear_s, clear_s) from the header, which
  // the trace's obstacle_on/off lines were checked against), ascending and distinct.
  void active_obstacles_at(double t, std::vector<int>* out) const;
  TimelineCounters counters_at(double t) const;

 private:
  friend class TimelineBuilder;
  struct RoutePlan {
    double t;
    uint32_t moves_at;     // the vehicle's moves when it was planned: route_at's offset
    uint32_t begin, size;  // into route_nodes_
  };
  // A change of O_i: learned (new or again) or dropped (forget, or a capacity's eviction).
  struct MemoryChange {
    MemoryChange(double t_, int node_, bool learned_, uint32_t broadcasts_before_)
        : t(t_),
          node(node_),
          learned(learned_ ? 1 : 0),
          broadcasts_before(broadcasts_before_ & 0x7fffffffu) {}
    MemoryChange() = default;
    double t = 0.0;
    int node = -1;
    uint32_t learned : 1 = 0;
    // With shared broadcasts (below): how many came before it in the trace, which orders
    // the vehicle's own changes among them exactly (ties in t included). 16 bytes in all;
    // 2^31 reports would take 32 GiB as Broadcasts first.
    uint32_t broadcasts_before : 31 = 0;
  };
  // A report every hearing vehicle but its sender received (a trace without receive lines,
  // so only the paper's channel, and no memory capacity): kept once, not once per vehicle,
  // so a city trace of 100,000 vehicles and hundreds of reports does not need gigabytes.
  struct Broadcast {
    double t;
    int node;
    int sender;
  };
  void apply_memory_change(double t, int node, bool learned, std::vector<MemoryEntry>* out) const;
  std::string path_;
  TraceHeader header_;
  std::optional<TraceSummary> summary_;
  std::vector<std::string> warnings_;
  int64_t event_count_ = 0;
  double last_event_t_ = 0.0;
  // Per vehicle, flat (RoutingKit style): vehicle i's entries of each array are
  // [begin[i], begin[i + 1]), in time order.
  std::vector<Segment> segments_;
  std::vector<size_t> segment_begin_;
  std::vector<RoutePlan> plans_;
  std::vector<size_t> plan_begin_;
  std::vector<MemoryChange> memory_;
  std::vector<size_t> memory_begin_;
  std::vector<Broadcast> broadcasts_;  // in trace order
  // Per vehicle: how many of broadcasts_ it received (those before it finished; 0 when it
  // does not hear or remember, or its lines are not traced). Empty: no shared broadcasts.
  std::vector<uint32_t> broadcasts_received_;
  std::vector<double> vehicle_reroutes_;  // t of each recalculation
  std::vector<size_t> vehicle_reroute_begin_;
  std::vector<int> route_nodes_;
  // Times of each counter's steps (events are in time order, so these are sorted).
  std::vector<double> departs_, finishes_, reroutes_, encounters_, repeats_, backtracks_, messages_;
  std::vector<double> blocked_t_;  // t of each change of the blocked count ...
  std::vector<int> blocked_n_;     // ... and the count after it
};

}  // namespace loopscope
