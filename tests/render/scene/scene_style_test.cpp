// The style of a frame's page and of a dense map's marks (render/scene/scene_style.h).

#include "render/scene/scene_style.h"

#include <gtest/gtest.h>

namespace loopscope {
namespace {

TEST(SceneStyle, TheUnitGrowsWithThePagesShortSideAndHasAFloor) {
  EXPECT_DOUBLE_EQ(scene_style_for_page(960, 540).unit, 1.0);
  EXPECT_DOUBLE_EQ(scene_style_for_page(1920, 1080).unit, 2.0);
  EXPECT_DOUBLE_EQ(scene_style_for_page(1080, 1920).unit, 2.0);
  EXPECT_DOUBLE_EQ(scene_style_for_page(160, 90).unit, 0.5);
}

TEST(SceneStyle, RoadsTwiceAnArrowLongOrLongerKeepTheStyle) {
  const SceneStyle page = scene_style_for_page(1920, 1080);
  const double arrow = page.u(page.vehicle_length);
  EXPECT_EQ(style_for_road_length(page, 2.0 * arrow), page);
  EXPECT_EQ(style_for_road_length(page, 40.0 * arrow), page);
  EXPECT_EQ(style_for_road_length(page, 0.0), page);  // no roads: nothing to size by
}

TEST(SceneStyle, ShorterRoadsShrinkTheMapsMarksUntilAnArrowIsHalfARoad) {
  const SceneStyle page = scene_style_for_page(1920, 1080);
  const double arrow = page.u(page.vehicle_length);
  const double road = 1.5 * arrow;  // the marks shrink to three quarters
  const SceneStyle s = style_for_road_length(page, road);
  const double f = 0.75;
  EXPECT_DOUBLE_EQ(s.u(s.vehicle_length), 0.5 * road);
  EXPECT_DOUBLE_EQ(s.unit, page.unit);
  EXPECT_DOUBLE_EQ(s.vehicle_width, f * page.vehicle_width);
  EXPECT_DOUBLE_EQ(s.vehicle_edge_width, f * page.vehicle_edge_width);
  EXPECT_DOUBLE_EQ(s.road_width, f * page.road_width);
  EXPECT_DOUBLE_EQ(s.node_radius, f * page.node_radius);
  EXPECT_DOUBLE_EQ(s.trail_width, f * page.trail_width);
  EXPECT_DOUBLE_EQ(s.trajectory_width, f * page.trajectory_width);
  EXPECT_DOUBLE_EQ(s.route_width, f * page.route_width);
  ASSERT_EQ(s.route_dash.size(), page.route_dash.size());
  for (size_t k = 0; k < s.route_dash.size(); ++k) {
    EXPECT_DOUBLE_EQ(s.route_dash[k], f * page.route_dash[k]);
  }
  EXPECT_EQ(s.vehicle_edge, page.vehicle_edge);  // above half size the arrow keeps its edge
  // The marks a reader looks for, and the text, keep their size.
  EXPECT_EQ(s.obstacle_radius, page.obstacle_radius);
  EXPECT_EQ(s.cleared_width, page.cleared_width);
  EXPECT_EQ(s.memory_radius, page.memory_radius);
  EXPECT_EQ(s.memory_width, page.memory_width);
  EXPECT_EQ(s.false_obstacle_width, page.false_obstacle_width);
  EXPECT_EQ(s.false_dash, page.false_dash);
  EXPECT_EQ(s.label_size, page.label_size);
  EXPECT_EQ(s.hud_size, page.hud_size);
}

TEST(SceneStyle, OnACityMapMarksStopAtAFifthAndArrowsLoseTheirEdge) {
  const SceneStyle page = scene_style_for_page(1920, 1080);
  const double arrow = page.u(page.vehicle_length);
  const SceneStyle small = style_for_road_length(page, 0.8 * arrow);  // 0.4: under half
  EXPECT_DOUBLE_EQ(small.vehicle_length, 0.4 * page.vehicle_length);
  EXPECT_FALSE(small.vehicle_edge.visible());
  const SceneStyle city = style_for_road_length(page, 0.05 * arrow);  // would be 0.025
  EXPECT_DOUBLE_EQ(city.vehicle_length, 0.2 * page.vehicle_length);
  EXPECT_DOUBLE_EQ(city.road_width, 0.2 * page.road_width);
  EXPECT_FALSE(city.vehicle_edge.visible());
  EXPECT_EQ(city.obstacle_radius, page.obstacle_radius);
}

}  // namespace
}  // namespace loopscope
