// Config 4 beside Config 6: each half is that run's frame alone, both at the same t, under
// their captions.
#include "render/frames/side_by_side.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "render/draw/font.h"
#include "replay/run_timeline.h"
#include "tests/render/render_fixtures.h"

namespace loopscope {
namespace {

// The render_loop draw (two vehicles looping A, B, A, ... under Config 4) run under
// Config 4 and Config 6, in memory.
class SideBySideTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const testing::RenderFixture f = testing::render_fixture("render_loop");
    Config c6 = config_by_id(6);
    c6.horizon_s = f.config.horizon_s;
    ASSERT_TRUE(run_timeline(f.network, f.scenario, f.config, {}, "c4", &c4).ok());
    ASSERT_TRUE(run_timeline(f.network, f.scenario, c6, {}, "c6", &c6_).ok());
    ASSERT_TRUE(load_font_set(std::string(LOOPSCOPE_ASSET_DIR) + "/fonts", &fonts).ok());
    half.backend = FrameBackend::kCairo;
    half.frame.follow = 0;
    half.frame.zoom = 1.5;
    options.width = 320;
    options.height = 180;
    options.left_caption = "Config 4: loops";
    options.right_caption = "Config 6: no loop";
  }
  std::unique_ptr<SideBySideRenderer> make(const SideBySideOptions& o) const {
    std::unique_ptr<SideBySideRenderer> r;
    const Status s = SideBySideRenderer::create(c4, c6_, fonts, half, o, &r);
    EXPECT_TRUE(s.ok()) << s.message();
    return r;
  }
  Timeline c4, c6_;
  FontSet fonts;
  FrameSequenceOptions half;
  SideBySideOptions options;
};

RgbaImage crop(const RgbaImage& image, int x, int y, int width, int height) {
  RgbaImage out(width, height);
  for (int r = 0; r < height; ++r) {
    std::copy(image.at(x, y + r), image.at(x, y + r) + 4 * width, out.at(0, r));
  }
  return out;
}

TEST(SideBySideLayout, SplitsTheWidthAndLeavesABandForTheCaptions) {
  const SideBySideLayout l = side_by_side_layout(320, 180);
  EXPECT_EQ(l.left_width, 160);
  EXPECT_EQ(l.right_width, 160);
  EXPECT_EQ(l.caption_height, 14);  // 8% of the height
  EXPECT_EQ(l.half_height, 166);
  const SideBySideLayout odd = side_by_side_layout(321, 1000);
  EXPECT_EQ(odd.left_width + odd.right_width, 321);
  EXPECT_EQ(odd.caption_height + odd.half_height, 1000);
  EXPECT_EQ(side_by_side_layout(100, 60).caption_height, 12);  // never too small to read
}

TEST_F(SideBySideTest, EachHalfIsItsRunsFrameDrawnAlone) {
  for (const FrameBackend backend : {FrameBackend::kCairo, FrameBackend::kGl}) {
    half.backend = backend;
    std::unique_ptr<SideBySideRenderer> r;
    const Status made = SideBySideRenderer::create(c4, c6_, fonts, half, options, &r);
    if (backend == FrameBackend::kGl && !made.ok()) continue;  // a machine without GL
    ASSERT_TRUE(made.ok()) << made.message();
    const SideBySideLayout l = r->layout();
    const FrameSequenceOptions left_options = r->left_options();
    const FrameSequenceOptions right_options = r->right_options();
    const std::vector<double> times = {3.0, 20.5, 47.0};
    std::vector<RgbaImage> frames(times.size());
    for (size_t k = 0; k < times.size(); ++k) {
      ASSERT_TRUE(r->render_at(times[k], &frames[k]).ok());
      ASSERT_EQ(frames[k].width, 320);
      ASSERT_EQ(frames[k].height, 180);
    }
    // A GL context is current on its thread until another is made: draw the halves alone
    // only once the composed frames are done.
    r.reset();
    std::unique_ptr<SequenceFrameRenderer> left, right;
    ASSERT_TRUE(SequenceFrameRenderer::create(c4, fonts, left_options, &left).ok());
    RgbaImage alone;
    for (size_t k = 0; k < times.size(); ++k) {
      ASSERT_TRUE(left->render_at(times[k], &alone).ok());
      EXPECT_EQ(crop(frames[k], 0, l.caption_height, l.left_width, l.half_height), alone)
          << frame_backend_name(backend) << " t " << times[k];
    }
    left.reset();
    ASSERT_TRUE(SequenceFrameRenderer::create(c6_, fonts, right_options, &right).ok());
    for (size_t k = 0; k < times.size(); ++k) {
      ASSERT_TRUE(right->render_at(times[k], &alone).ok());
      EXPECT_EQ(crop(frames[k], l.left_width, l.caption_height, l.right_width, l.half_height),
                alone)
          << frame_backend_name(backend) << " t " << times[k];
    }
  }
}

TEST_F(SideBySideTest, BothHalvesShowTheSameSimTimeEveryFrame) {
  const auto r = make(options);
  ASSERT_TRUE(r);
  RgbaImage frame;
  for (const double t : {0.0, 4.0, 12.25, 33.0, 89.0}) {
    ASSERT_TRUE(r->render_at(t, &frame).ok());
    EXPECT_EQ(r->left().scene().hud.t_s, t);
    EXPECT_EQ(r->right().scene().hud.t_s, t);
    EXPECT_EQ(r->left().scene().hud.config_id, 4);
    EXPECT_EQ(r->right().scene().hud.config_id, 6);
    // The same vehicle is followed on both sides.
    EXPECT_EQ(r->left_options().frame.follow, 0);
    EXPECT_EQ(r->right_options().frame.follow, 0);
  }
  // The runs differ: in Config 6 vehicle 0 remembers A and B and is never blocked twice.
  EXPECT_GT(r->left().state().counters.repeat_encounters, 0);
  EXPECT_EQ(r->right().state().counters.repeat_encounters, 0);
}

TEST_F(SideBySideTest, EachCaptionIsDrawnInItsOwnHalfOfTheBand) {
  SideBySideOptions none = options;
  none.left_caption.clear();
  none.right_caption.clear();
  SideBySideOptions left_only = none;
  left_only.left_caption = options.left_caption;
  RgbaImage with, without, left;
  ASSERT_TRUE(make(options)->render_at(10.0, &with).ok());
  ASSERT_TRUE(make(none)->render_at(10.0, &without).ok());
  ASSERT_TRUE(make(left_only)->render_at(10.0, &left).ok());
  const SideBySideLayout l = side_by_side_layout(320, 180);
  const auto band = [&](const RgbaImage& img, int x, int w) {
    return crop(img, x, 0, w, l.caption_height);
  };
  // Captions change pixels of the band in each half ...
  EXPECT_NE(band(with, 0, l.left_width), band(without, 0, l.left_width));
  EXPECT_NE(band(with, l.left_width, l.right_width), band(without, l.left_width, l.right_width));
  // ... only there: the map halves are the same, and the left caption stays on the left.
  EXPECT_EQ(crop(with, 0, l.caption_height, 320, l.half_height),
            crop(without, 0, l.caption_height, 320, l.half_height));
  EXPECT_EQ(band(left, l.left_width, l.right_width), band(without, l.left_width, l.right_width));
  // Without captions the band is one colour, but for the divider between the halves.
  const RgbaImage empty = band(without, 0, l.left_width - 2);
  for (int y = 0; y < empty.height; ++y) {
    for (int x = 0; x < empty.width; ++x) {
      ASSERT_EQ(std::vector<uint8_t>(empty.at(x, y), empty.at(x, y) + 4),
                std::vector<uint8_t>(empty.at(0, 0), empty.at(0, 0) + 4));
    }
  }
}

}  // namespace
}  // namespace loopscope
