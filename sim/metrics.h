#pragma once
// Per-vehicle and per-run results (docs/model.md, "Metrics").

#include <vector>

namespace loopscope {

struct VehicleMetrics {
  double travel_s = 0.0;      // finish - depart; horizon - depart when not finished
  double wait_s = 0.0;        // total time blocked
  int recalculations = 0;     // Dijkstra runs after the first plan, found or not
  int encounters = 0;         // arrivals blocked at an active obstacle
  int repeat_encounters = 0;  // ... at an obstacle node it was already blocked at
  int backtracks = 0;
  double distance_m = 0.0;
  bool finished = false;
  // The harm of false reports (docs/model.md, "False reports and trust"):
  double detour_s = 0.0;     // travel_s - the free-flow time of its trip
  int false_avoidances = 0;  // false reports it believed (so avoided an open node)
  // Its trip, as drawn (sim/scenario.h's VehicleSpec), so a row of results says whose it is.
  int source = 0;
  int destination = 0;
  double depart_s = 0.0;
};

struct RunMetrics {
  std::vector<VehicleMetrics> vehicles;
  double end_s = 0.0;  // the last event's time, or the horizon if a vehicle was unfinished
  double mean_travel_s = 0.0;
  double mean_wait_s = 0.0;
  double mean_recalculations = 0.0;
  double mean_encounters = 0.0;
  double mean_repeat_encounters = 0.0;
  double mean_backtracks = 0.0;
  double mean_distance_m = 0.0;
  double mean_detour_s = 0.0;
  double mean_false_avoidances = 0.0;
  double success_rate = 0.0;  // fraction of vehicles finished, in [0, 1]
  int messages = 0;       // messages sent (one per broadcast, relay, false report or refutation)
  int message_bytes = 0;  // kMessageBytes per message
};

constexpr int kMessageBytes = 16;

// Fills the means and the success rate from `vehicles` (summed in index order, so the
// result does not depend on how the runs were scheduled).
void compute_run_means(RunMetrics* run);

}  // namespace loopscope
