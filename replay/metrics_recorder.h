#pragma once
// Recomputes docs/model.md's metrics from a trace's events alone, counting as the engine
// counts (same sums in the same order), so verify can hold the summary line to them and
// a clip can write its own summary.

#include <set>
#include <utility>
#include <vector>

#include "replay/trace_header.h"
#include "sim/event.h"
#include "sim/metrics.h"

namespace loopscope {

class MetricsRecorder {
 public:
  // "header" must outlive the recorder. Only the vehicles the trace holds are counted.
  explicit MetricsRecorder(const TraceHeader& header);

  // REQUIRES: events in trace order, as the trace reader checked them.
  void on_event(const Event& event);

  // The metrics of the vehicles the trace holds (in index order) if the run ends at
  // `horizon_s` (vehicles still travelling then count up to it). end_s is the last
  // event's t when every vehicle held has finished, else the horizon.
  RunMetrics finish(double horizon_s) const;
  double last_event_t() const { return last_t_; }
  bool all_finished() const { return finished_ == traced_; }

 private:
  struct Vehicle {
    VehicleMetrics m;
    bool departed = false, blocked = false, moving = false;
    double blocked_since = 0.0;
    int arc_from = -1, arc_to = -1;
    double arc_t0 = 0.0, arc_t1 = 0.0;
    std::vector<int> blocked_at;  // ascending: nodes blocked at on this trip
  };
  const TraceHeader& header_;
  std::vector<Vehicle> v_;
  std::set<std::pair<int, int>> false_sends_;  // (sender, node) of false reports and their relays
  int messages_ = 0;
  int finished_ = 0;
  int traced_ = 0;
  double last_t_ = 0.0;
};

}  // namespace loopscope
