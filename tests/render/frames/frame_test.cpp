// A frame's map marks sized to its roads (render/frames/frame.h, FrameBuilder): a map whose
// roads are long on the page keeps the page's style; zoomed far out, so that roads are
// shorter than an arrow, the arrows drawn are half a road (down to a fifth of their size)
// while obstacles and the HUD keep their size.

#include "render/frames/frame.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <variant>

#include "render/scene/scene_style.h"
#include "tests/render/render_fixtures.h"
#include "tests/render/test_fonts.h"

namespace loopscope {
namespace {

class FrameMarksTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const Status s = Timeline::load(testing::render_trace_path("render_grid"), &timeline_);
    ASSERT_TRUE(s.ok()) << s.message();
  }
  const FontSet& fonts_ = testing::test_fonts();
  Timeline timeline_;
};

FrameOptions frame_at_zoom(double zoom) {
  FrameOptions o;
  o.width = 480;
  o.height = 270;
  o.zoom = zoom;
  return o;
}

struct Marks {
  int arrows = 0;
  double longest_arrow = 0;  // tip to the middle of its back, points
  int obstacles = 0;
  double obstacle_radius = 0;
};

// The vehicles' arrows (closed filled triangles) and the active obstacles' discs drawn on
// the map: inside its clip, which the HUD's legend (arrows at the page's size) is not.
Marks marks_in(const DrawList& list, const SceneStyle& style) {
  Marks m;
  int depth = 0;
  for (const DrawCommand& c : list.commands) {
    if (std::holds_alternative<PushClip>(c)) ++depth;
    if (std::holds_alternative<PopClip>(c)) --depth;
    if (depth == 0) continue;
    if (const auto* p = std::get_if<PathShape>(&c); p && p->closed && p->points.size() == 3) {
      const Point& tip = p->points[0];
      const Point back{0.5 * (p->points[1].x + p->points[2].x),
                       0.5 * (p->points[1].y + p->points[2].y)};
      m.longest_arrow = std::max(m.longest_arrow, std::hypot(tip.x - back.x, tip.y - back.y));
      ++m.arrows;
    } else if (const auto* d = std::get_if<CircleShape>(&c); d && d->fill == style.obstacle) {
      m.obstacle_radius = d->radius;
      ++m.obstacles;
    }
  }
  return m;
}

TEST_F(FrameMarksTest, LongRoadsKeepThePagesStyle) {
  FrameBuilder builder(timeline_, fonts_);
  FrameLayers layers;
  builder.build(10.0, frame_at_zoom(1.0), &layers);
  EXPECT_EQ(builder.style(), scene_style_for_page(480, 270));
}

TEST_F(FrameMarksTest, ZoomedFarOutArrowsAreHalfARoadDownToAFifthAndObstaclesKeepTheirSize) {
  const SceneStyle page = scene_style_for_page(480, 270);
  FrameBuilder builder(timeline_, fonts_);
  FrameLayers near, far;
  builder.build(10.0, frame_at_zoom(1.0), &near);
  const Marks at_one = marks_in(near.shapes, page);
  for (double zoom : {0.1, 0.03, 0.01}) {
    builder.build(10.0, frame_at_zoom(zoom), &far);
    const double road_pt =
        median_road_length(builder.scene()) * builder.camera().points_per_metre();
    const Marks m = marks_in(far.shapes, page);
    ASSERT_EQ(m.arrows, at_one.arrows) << "zoom " << zoom;  // every vehicle, still drawn
    // Half a road, down to a fifth of the page's arrow (at zoom 0.01 roads are under 1 pt).
    const double expected = std::max(0.5 * road_pt, 0.2 * at_one.longest_arrow);
    EXPECT_NEAR(m.longest_arrow, expected, 1e-9) << "zoom " << zoom << ", roads " << road_pt;
    EXPECT_LT(m.longest_arrow, at_one.longest_arrow) << "zoom " << zoom;
    ASSERT_GT(m.obstacles, 0);
    EXPECT_EQ(m.obstacle_radius, at_one.obstacle_radius) << "zoom " << zoom;
  }
  // The HUD is the page's: the same size of text either way.
  ASSERT_FALSE(near.text.commands.empty());
  EXPECT_EQ(std::get<TextShape>(near.text.commands.front()).size,
            std::get<TextShape>(far.text.commands.front()).size);
}

}  // namespace
}  // namespace loopscope
