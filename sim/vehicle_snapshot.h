#pragma once
// A vehicle at one moment, as the engine holds it (Engine::run's sampler) and as replay
// rebuilds it from a trace (replay/state.h extends it): the same struct on both sides, so
// "replay's state at t is the engine's" is a field-by-field comparison.

#include <vector>

#include "sim/vehicle_phase.h"

namespace loopscope {

struct VehicleSnapshot {
  VehiclePhase status = VehiclePhase::kNotDeparted;
  int node = -1;              // standing at a node (source, obstacle, destination...): which
  int from = -1, to = -1;     // moving or backtracking: the movement ...
  double t0 = 0.0, t1 = 0.0;  // ... and when it started and ends
  double x = 0.0, y = 0.0;    // metres, linear along the movement
  std::vector<int> route;     // planned route from the decision node on
  std::vector<int> memory;    // O_i, ascending (empty without memory)
};

}  // namespace loopscope
