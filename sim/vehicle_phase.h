#pragma once
// Where a vehicle is in its trip, in one vocabulary for the engine (sim/engine.h), the trace's
// rules (replay/event_rules.cpp), and replay's timeline and state (replay/timeline.h,
// replay/state.h). docs/model.md ("Vehicles and time", "Obstacles") says how a vehicle goes
// from one phase to the next; docs/trace.md lists the events that mark each step.

#include <cstdint>

namespace loopscope {

enum class VehiclePhase : uint8_t {
  kNotDeparted,   // at its source, before its departure
  kAtNode,        // at a node between two events of one step (lasts only where a trace was cut)
  kMoving,        // along the arc from->to of its route
  kBacktracking,  // back from an obstacle to p_prev (from->to, arc or not)
  kBlocked,       // at an active obstacle node
  kFinished,      // at its destination
  kNotInTrace,    // replay only: a clip that leaves this vehicle out (header.clip.vehicles)
};

// "not_departed", "at_node", "moving", "backtracking", "blocked", "finished", "not_in_trace".
const char* vehicle_phase_name(VehiclePhase phase);

// Moving or backtracking: its position follows a movement from one node to another.
inline bool is_moving(VehiclePhase phase) {
  return phase == VehiclePhase::kMoving || phase == VehiclePhase::kBacktracking;
}

}  // namespace loopscope
