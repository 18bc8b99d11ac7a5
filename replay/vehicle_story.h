#pragma once
// A vehicle's story: the events of its trip a viewer is told about, from a trace (or a run's
// events as they happen), with what the trace says at each: where it was blocked and for the
// how-many-th time, what a recalculation excluded, where it backed off to, which broadcast
// made it recalculate. The loop videos caption these (render/scene/story_captions.h,
// docs/rendering.md "The story of a loop").
//
// Events that the model makes together become one story event: the self trigger's
// `reroute`, `unblocked` (rerouted) and `backtrack` at one t are one kReroute with its
// backtrack target; a `receive` and the `reroute` it causes are one kReroute that names what
// was heard. Moves, arrivals at ordinary nodes and broadcasts are not told.

#include <string>
#include <vector>

#include "sim/base/status.h"
#include "sim/event.h"

namespace loopscope {

enum class StoryKind { kDepart, kBlocked, kReroute, kUnblocked, kFinish };

struct StoryEvent {
  StoryKind kind = StoryKind::kDepart;
  double t = 0.0;
  // kDepart: the source; kBlocked, kUnblocked, kFinish: the node; kReroute: `at`, the node
  // the recalculation starts from.
  int node = -1;
  int destination = -1;  // kDepart
  int nth = 0;           // kBlocked: 1 the first time at this node on the trip, 2 the second...
  // kReroute
  RerouteReason reason = RerouteReason::kMessage;
  bool route_found = true;
  std::vector<int> excluded;  // as the trace says: ascending, start and destination removed
  std::vector<int> route;     // from `at`; empty when none was found
  int heard = -1;             // reason message: the obstacle node of the broadcast
  int backtrack_to = -1;      // reason self, route found: where it backs off to (p_prev)
  UnblockReason unblock = UnblockReason::kWaited;  // kUnblocked (never kRerouted: that is
                                                   // part of its kReroute)
  bool operator==(const StoryEvent&) const = default;
};

struct VehicleStory {
  int vehicle = -1;
  std::vector<StoryEvent> events;  // in trace order
  // The times of its encounters (kBlocked) and of its recalculations (kReroute), in order.
  std::vector<double> encounter_times() const;
  std::vector<double> reroute_times() const;
  // Its arrival at its destination, or a negative value if it never arrives.
  double finish_s() const;
};

// Collects stories from the events a trace holds, in trace order: an EventSink for a run's
// events as they happen (replay/run_timeline.h takes one beside its own), or fed by a
// TraceReader.
class StoryRecorder final : public EventSink {
 public:
  // Records the vehicles 0 .. vehicle_count - 1, or only `vehicles` when it is not empty.
  explicit StoryRecorder(int vehicle_count, std::vector<int> vehicles = {});
  void on_event(const Event& e) override;
  // REQUIRES: `vehicle` recorded.
  const VehicleStory& story(int vehicle) const;

 private:
  struct Tracked {
    VehicleStory story;
    std::vector<std::pair<int, int>> blocked;  // node -> encounters so far, sorted by node
    int heard = -1;                            // the last receive's node, until the next event
  };
  Tracked* tracked(int vehicle);
  std::vector<int> slot_;  // vehicle -> index into tracked_, -1: not recorded
  std::vector<Tracked> tracked_;
};

// Streams the trace at `path` (checked as replay/trace_reader.h checks it) for one vehicle's
// story. Errors: the reader's, or a vehicle the trace does not have.
Status read_vehicle_story(const std::string& path, int vehicle, VehicleStory* out);

}  // namespace loopscope
