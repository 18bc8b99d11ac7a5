#include "render/scene/vehicle_labels.h"

#include <gtest/gtest.h>

namespace loopscope {
namespace {

TEST(VehicleLabels, ApartVehiclesKeepTheirOwnIds) {
  const auto labels = group_vehicle_labels({{3, {0, 0}}, {8, {100, 0}}, {12, {0, 100}}}, 20, 10);
  ASSERT_EQ(labels.size(), 3u);
  EXPECT_EQ(labels[0].text, "3");
  EXPECT_EQ(labels[1].text, "8");
  EXPECT_EQ(labels[2].text, "12");
  EXPECT_EQ(labels[2].at.y, 100);
}

TEST(VehicleLabels, CrowdedVehiclesShareOneLabel) {
  // Three queued at one obstacle, a fourth far away.
  auto labels =
      group_vehicle_labels({{3, {50, 50}}, {8, {52, 51}}, {20, {400, 0}}, {12, {49, 58}}}, 20, 10);
  ASSERT_EQ(labels.size(), 2u);
  EXPECT_EQ(labels[0].text, "3, 8, 12");
  EXPECT_EQ(labels[0].ids, (std::vector<int>{3, 8, 12}));
  EXPECT_EQ(labels[0].at.x, 50);
  EXPECT_EQ(labels[1].text, "20");
  // A fourth in the crowd: too many ids to read, so a count.
  labels =
      group_vehicle_labels({{3, {50, 50}}, {8, {52, 51}}, {12, {49, 58}}, {30, {60, 45}}}, 20, 10);
  ASSERT_EQ(labels.size(), 1u);
  EXPECT_EQ(labels[0].text, "4 vehicles");
}

TEST(VehicleLabels, RoomIsChecked) {
  // Just outside the room either way: separate labels.
  EXPECT_EQ(group_vehicle_labels({{1, {0, 0}}, {2, {20, 0}}}, 20, 10).size(), 2u);
  EXPECT_EQ(group_vehicle_labels({{1, {0, 0}}, {2, {0, -10}}}, 20, 10).size(), 2u);
  EXPECT_EQ(group_vehicle_labels({{1, {0, 0}}, {2, {19.9, -9.9}}}, 20, 10).size(), 1u);
  EXPECT_TRUE(group_vehicle_labels({}, 20, 10).empty());
}

}  // namespace
}  // namespace loopscope
