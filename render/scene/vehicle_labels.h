#pragma once
// Vehicle id labels that stay readable where vehicles crowd: the labels of vehicles drawn
// within one label's room of each other (queued at one obstacle, parked at one node) are
// merged into one: "3, 8, 12" for up to three, "4 vehicles" for more.

#include <string>
#include <vector>

#include "render/draw/draw_list.h"

namespace loopscope {

struct LabelledVehicle {
  int id = 0;
  Point at;  // page position of the vehicle
};

struct VehicleLabel {
  std::string text;
  Point at;              // where the label's group starts: its first vehicle's position
  std::vector<int> ids;  // the vehicles it stands for, in the order given
};

// Groups `vehicles` greedily in the order given: a vehicle joins the first group whose
// anchor lies within `room_x` sideways and `room_y` up or down, else starts its own.
// The same input gives the same labels.
std::vector<VehicleLabel> group_vehicle_labels(const std::vector<LabelledVehicle>& vehicles,
                                               double room_x, double room_y);

}  // namespace loopscope
