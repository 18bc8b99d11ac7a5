#include "sim/vehicle_phase.h"

namespace loopscope {

const char* vehicle_phase_name(VehiclePhase phase) {
  switch (phase) {
    case VehiclePhase::kNotDeparted:
      return "not_departed";
    case VehiclePhase::kAtNode:
      return "at_node";
    case VehiclePhase::kMoving:
      return "moving";
    case VehiclePhase::kBacktracking:
      return "backtracking";
    case VehiclePhase::kBlocked:
      return "blocked";
    case VehiclePhase::kFinished:
      return "finished";
    case VehiclePhase::kNotInTrace:
      return "not_in_trace";
  }
  return "?";
}

}  // namespace loopscope
