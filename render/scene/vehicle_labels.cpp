#include "render/scene/vehicle_labels.h"

#include <cmath>

namespace loopscope {

namespace {

// Up to three ids read at a glance; more would be a list nobody reads on a frame.
constexpr size_t kMaxListedIds = 3;

std::string label_text(const std::vector<int>& ids) {
  if (ids.size() > kMaxListedIds) return std::to_string(ids.size()) + " vehicles";
  std::string text;
  for (size_t k = 0; k < ids.size(); ++k) text += (k ? ", " : "") + std::to_string(ids[k]);
  return text;
}

}  // namespace

std::vector<VehicleLabel> group_vehicle_labels(const std::vector<LabelledVehicle>& vehicles,
                                               double room_x, double room_y) {
  std::vector<VehicleLabel> groups;
  for (const LabelledVehicle& v : vehicles) {
    VehicleLabel* home = nullptr;
    for (VehicleLabel& g : groups) {
      if (std::abs(g.at.x - v.at.x) < room_x && std::abs(g.at.y - v.at.y) < room_y) {
        home = &g;
        break;
      }
    }
    if (!home) {
      groups.push_back(VehicleLabel{"", v.at, {}});
      home = &groups.back();
    }
    home->ids.push_back(v.id);
  }
  for (VehicleLabel& g : groups) g.text = label_text(g.ids);
  return groups;
}

}  // namespace loopscope
