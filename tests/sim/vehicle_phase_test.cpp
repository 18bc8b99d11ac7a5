#include "sim/vehicle_phase.h"

#include <set>
#include <string>

#include <gtest/gtest.h>

namespace loopscope {
namespace {

TEST(VehiclePhase, EveryPhaseHasItsOwnName) {
  std::set<std::string> names;
  for (int k = 0; k <= static_cast<int>(VehiclePhase::kNotInTrace); ++k) {
    const std::string name = vehicle_phase_name(static_cast<VehiclePhase>(k));
    EXPECT_NE(name, "?");
    EXPECT_TRUE(names.insert(name).second) << name;
  }
  EXPECT_EQ(std::string(vehicle_phase_name(VehiclePhase::kBacktracking)), "backtracking");
  EXPECT_EQ(std::string(vehicle_phase_name(VehiclePhase::kNotInTrace)), "not_in_trace");
}

TEST(VehiclePhase, OnlyMovingAndBacktrackingFollowAnArc) {
  for (int k = 0; k <= static_cast<int>(VehiclePhase::kNotInTrace); ++k) {
    const VehiclePhase p = static_cast<VehiclePhase>(k);
    EXPECT_EQ(is_moving(p), p == VehiclePhase::kMoving || p == VehiclePhase::kBacktracking)
        << vehicle_phase_name(p);
  }
}

}  // namespace
}  // namespace loopscope
