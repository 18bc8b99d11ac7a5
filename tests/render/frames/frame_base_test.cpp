// A frame's base (render/frames/frame.h): the roads, cleared obstacles and nodes made once for
// a camera and obstacle states, and drawn once by GL, whose later frames start from its
// pixels. Checked: the base is shared while nothing it depends on changes and made anew when
// the camera or an obstacle does; the base and the rest joined are exactly the map and HUD
// drawn as one list; and GL frames drawn over the kept base are the same bytes as the same
// frames drawn whole, without a base, through a camera change and obstacle changes.

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "render/frames/frame.h"
#include "render/frames/frame_renderer.h"
#include "render/scene/scene_draw_list.h"
#include "tests/render/render_fixtures.h"

namespace loopscope {
namespace {

class FrameBaseTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(load_font_set(std::string(LOOPSCOPE_ASSET_DIR) + "/fonts", &fonts_).ok());
    const Status s = Timeline::load(testing::render_trace_path("render_grid"), &timeline_);
    ASSERT_TRUE(s.ok()) << s.message();
  }
  FontSet fonts_;
  Timeline timeline_;
};

// The grid fixture's one obstacle window is open from 5 s to 20 s: not drawn, active, then a
// cleared ring. Frames before, during and after it, whole, zoomed and following vehicle 3.
struct Shot {
  double t;
  double zoom;
  int follow;
};
const std::vector<Shot> kShots = {{1.0, 1.0, -1},  {2.0, 1.0, -1},  {6.0, 1.0, -1},
                                  {8.0, 1.0, -1},  {9.0, 2.0, -1},  {10.0, 1.0, -1},
                                  {11.0, 1.5, 3},  {12.0, 1.5, 3},  {21.0, 1.0, -1},
                                  {24.0, 1.0, -1}, {27.0, 1.0, -1}, {28.0, 1.0, -1}};

FrameOptions options_for(const Shot& shot) {
  FrameOptions o;
  o.width = 480;
  o.height = 270;
  o.zoom = shot.zoom;
  o.follow = shot.follow;
  o.scene.focus = {2};
  o.scene.node_labels = true;
  return o;
}

TEST_F(FrameBaseTest, IsSharedUntilTheCameraOrAnObstacleChanges) {
  FrameBuilder builder(timeline_, fonts_);
  FrameLayers a, b;
  builder.build(1.0, options_for(kShots[0]), &a);
  builder.build(2.0, options_for(kShots[1]), &b);
  ASSERT_TRUE(a.base);
  EXPECT_EQ(a.base, b.base);  // same camera, no obstacle yet: the same base
  builder.build(6.0, options_for(kShots[2]), &b);
  EXPECT_NE(a.base, b.base);  // the obstacle is active: its node disc is left out
  const std::shared_ptr<const DrawList> active = b.base;
  builder.build(9.0, options_for(kShots[4]), &b);
  EXPECT_NE(active, b.base);  // zoomed
  builder.build(10.0, options_for(kShots[5]), &b);
  EXPECT_NE(active, b.base);  // back: a new base equal to the one before
  EXPECT_EQ(*active, *b.base);
  builder.build(24.0, options_for(kShots[9]), &b);
  EXPECT_NE(*active, *b.base);  // cleared: a ring under the nodes
}

TEST_F(FrameBaseTest, JoinedWithTheRestIsTheMapAndHudAsOneList) {
  FrameBuilder builder(timeline_, fonts_);
  for (const Shot& shot : kShots) {
    FrameLayers layers;
    builder.build(shot.t, options_for(shot), &layers);
    DrawList joined;
    frame_shapes(layers, &joined);
    // The old way: the whole map, then what follows the map's PopClip in layers.shapes.
    DrawList expected;
    expected.width = layers.shapes.width;
    expected.height = layers.shapes.height;
    expected.background = layers.shapes.background;
    append_scene_map(builder.scene(), builder.camera(), builder.style(), &expected);
    const std::vector<DrawCommand>& over = layers.shapes.commands;
    size_t pop = 0;
    while (pop < over.size() && !std::holds_alternative<PopClip>(over[pop])) ++pop;
    ASSERT_LT(pop, over.size());
    expected.commands.insert(expected.commands.end(), over.begin() + pop + 1, over.end());
    EXPECT_EQ(joined, expected) << "t = " << shot.t;
  }
}

TEST_F(FrameBaseTest, GlFramesOverTheKeptBaseAreTheBytesOfWholeFrames) {
  std::unique_ptr<FrameRenderer> gl;
  Status s = FrameRenderer::create(FrameBackend::kGl, fonts_, GlContextKind::kOsMesa, &gl);
  ASSERT_TRUE(s.ok()) << s.message();
  FrameBuilder builder(timeline_, fonts_);
  for (const Shot& shot : kShots) {
    FrameLayers layers;
    builder.build(shot.t, options_for(shot), &layers);
    RgbaImage over_base, drawn_whole;
    s = gl->render(layers, &over_base);
    ASSERT_TRUE(s.ok()) << s.message();
    // The same frame without a base, drawn whole by the same renderer between frames that
    // share a kept base (which it must leave as it was).
    FrameLayers flat;
    frame_shapes(layers, &flat.shapes);
    flat.text = layers.text;
    s = gl->render(flat, &drawn_whole);
    ASSERT_TRUE(s.ok()) << s.message();
    EXPECT_EQ(over_base.width, drawn_whole.width);
    EXPECT_TRUE(over_base.pixels == drawn_whole.pixels) << "t = " << shot.t;
  }
}

}  // namespace
}  // namespace loopscope
