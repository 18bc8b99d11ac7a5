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
  for (double SceneStyle::*size :
       {&SceneStyle::vehicle_width, &SceneStyle::vehicle_edge_width, &SceneStyle::road_width,
        &SceneStyle::node_radius, &SceneStyle::trail_width, &SceneStyle::trajectory_width,
        &SceneStyle::route_width}) {
    EXPECT_DOUBLE_EQ(s.*size, f * (page.*size));
  }
  ASSERT_EQ(s.route_dash.size(), page.route_dash.size());
  for (size_t k = 0; k < s.route_dash.size(); ++k) {
    EXPECT_DOUBLE_EQ(s.route_dash[k], f * page.route_dash[k]);
  }
  EXPECT_EQ(s.vehicle_edge, page.vehicle_edge);  // above half size the arrow keeps its edge
  // The marks a reader looks for, and the text, keep their size.
  for (double SceneStyle::*size :
       {&SceneStyle::obstacle_radius, &SceneStyle::cleared_width, &SceneStyle::memory_radius,
        &SceneStyle::memory_width, &SceneStyle::false_obstacle_width, &SceneStyle::label_size,
        &SceneStyle::hud_size, &SceneStyle::hud_small_size}) {
    EXPECT_EQ(s.*size, page.*size);
  }
  EXPECT_EQ(s.false_dash, page.false_dash);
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
