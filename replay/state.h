#pragma once
// "Where is everything at time t?": every vehicle's position, heading, status, planned
// route and memory, the active obstacles and the run's counters, from one call. The
// state at t is the one after every event with time <= t, as the engine's own
// (Engine::run's sampler) sees it.

#include <vector>

#include "replay/timeline.h"

namespace loopscope {

enum class VehicleStatus : uint8_t {
  kNotDeparted,
  kAtNode,  // between two steps: only where a trace was cut short
  kMoving,
  kBacktracking,
  kBlocked,
  kFinished,
  kNotInTrace,  // a clip that leaves this vehicle out (header.clip.vehicles)
};
const char* vehicle_status_name(VehicleStatus status);

struct VehicleState {
  VehicleStatus status = VehicleStatus::kNotDeparted;
  int node = -1;              // standing at a node (source, obstacle, destination...): which
  int from = -1, to = -1;     // moving or backtracking: the movement ...
  double t0 = 0.0, t1 = 0.0;  // ... and when it started and ends
  double x = 0.0, y = 0.0;    // metres, linear along the movement
  // Radians, counter-clockwise from east (+x), along the current or last movement
  // (before the first: along the first one; 0 when it never moves).
  double heading = 0.0;
  std::vector<int> route;   // planned route from the decision node on
  std::vector<int> memory;  // O_i, ascending (empty without memory)
  int recalculations = 0;   // so far
  int encounters = 0;       // so far
};

struct TraceState {
  double t = 0.0;
  std::vector<VehicleState> vehicles;  // by header index
  std::vector<int> active_obstacles;   // ascending nodes
  TimelineCounters counters;
};

// Fills *out with the state at t. Reuses out's buffers, so repeated queries into the
// same TraceState do not allocate once it has grown.
void state_at(const Timeline& timeline, double t, TraceState* out);

}  // namespace loopscope
