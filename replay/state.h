#pragma once
// "Where is everything at time t?": every vehicle's position, heading, phase, planned
// route and memory, the active obstacles and the run's counters, from one call. The
// state at t is the one after every event with time <= t, as the engine's own
// (Engine::run's sampler) sees it: a VehicleState is the engine's VehicleSnapshot and what
// replay adds to it.

#include <vector>

#include "replay/timeline.h"
#include "sim/vehicle_phase.h"
#include "sim/vehicle_snapshot.h"

namespace loopscope {

struct VehicleState : VehicleSnapshot {
  // Radians, counter-clockwise from east (+x), along the current or last movement
  // (before the first: along the first one; 0 when it never moves).
  double heading = 0.0;
  int recalculations = 0;  // so far
  int encounters = 0;      // so far
  // When each entry of `memory` was last learned (observed or received), in its order: what
  // memory that fades is drawn from (docs/rendering.md).
  std::vector<double> memory_learned_s;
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
