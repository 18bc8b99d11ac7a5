#include "render/scene/camera.h"

#include <gtest/gtest.h>

namespace loopscope {
namespace {

TEST(Camera, FitsTheBoxInTheViewportLessMarginsKeepingTheAspectRatio) {
  CameraOptions o;
  o.viewport = {10, 20, 301, 101};  // odd sizes
  o.margin = 5;
  const Camera c = Camera::fit({0, 0, 100, 50}, o);
  // 291 / 100 wide, 91 / 50 high: the height limits.
  EXPECT_DOUBLE_EQ(c.points_per_metre(), 91.0 / 50.0);
  const Point centre = c.to_page(50, 25);
  EXPECT_DOUBLE_EQ(centre.x, 10 + 301 / 2.0);
  EXPECT_DOUBLE_EQ(centre.y, 20 + 101 / 2.0);
  const Point top = c.to_page(50, 50);  // y up in metres, down on the page
  EXPECT_DOUBLE_EQ(top.y, 20 + 5.0);
  const Point bottom = c.to_page(50, 0);
  EXPECT_DOUBLE_EQ(bottom.y, 20 + 101 - 5.0);
}

TEST(Camera, ZoomAndCentreMoveTheViewAndToWorldInvertsToPage) {
  CameraOptions o;
  o.viewport = {0, 0, 200, 200};
  o.zoom = 2.0;
  o.centered = true;
  o.center_x = 10;
  o.center_y = -4;
  const Camera c = Camera::fit({0, 0, 100, 100}, o);
  EXPECT_DOUBLE_EQ(c.points_per_metre(), 4.0);
  const Point p = c.to_page(10, -4);
  EXPECT_DOUBLE_EQ(p.x, 100);
  EXPECT_DOUBLE_EQ(p.y, 100);
  double x = 0, y = 0;
  c.to_world(c.to_page(33.5, 71.25), &x, &y);
  EXPECT_DOUBLE_EQ(x, 33.5);
  EXPECT_DOUBLE_EQ(y, 71.25);
}

TEST(Camera, ADegenerateBoxStillGetsAScale) {
  CameraOptions o;
  o.viewport = {0, 0, 100, 100};
  const Camera point = Camera::fit({5, 5, 5, 5}, o);
  EXPECT_GT(point.points_per_metre(), 0.0);
  EXPECT_DOUBLE_EQ(point.to_page(5, 5).x, 50.0);
  const Camera line = Camera::fit({0, 3, 40, 3}, o);
  EXPECT_DOUBLE_EQ(line.points_per_metre(), 100.0 / 40.0);
}

}  // namespace
}  // namespace loopscope
