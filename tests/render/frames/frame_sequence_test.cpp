#include "render/frames/frame_sequence.h"

#include <gtest/gtest.h>

#include "tests/render/render_fixtures.h"

namespace loopscope {
namespace {

class FrameSequenceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(Timeline::load(testing::render_trace_path("render_grid"), &grid_).ok());
    ASSERT_TRUE(Timeline::load(testing::render_trace_path("render_empty"), &empty_).ok());
  }
  Status plan(const FrameSequenceOptions& o, FramePlan* out) const {
    return plan_frame_sequence(grid_, o, out);
  }
  Timeline grid_, empty_;
};

std::string message(const Status& s) { return s.ok() ? "ok" : s.message(); }

TEST_F(FrameSequenceTest, FramesRunFromFromToToAtSpeedOverFps) {
  FrameSequenceOptions o;
  o.fps = 25;
  o.speed = 5;  // 0.2 s of sim time a frame
  o.from_s = 3;
  o.to_s = 4;
  FramePlan p;
  ASSERT_TRUE(plan(o, &p).ok());
  EXPECT_EQ(p.count, 6);  // 3.0, 3.2, ..., 4.0
  EXPECT_DOUBLE_EQ(p.time(5), 3 + 5 * 0.2);
  o.to_s = std::numeric_limits<double>::quiet_NaN();  // to the run's end
  ASSERT_TRUE(plan(o, &p).ok());
  EXPECT_LE(p.time(p.count - 1), grid_.end_s());
  EXPECT_GT(p.time(p.count - 1) + p.step_s, grid_.end_s() - 1e-9);
}

TEST_F(FrameSequenceTest, ClearErrorsForAnEmptyWindowABadSizeAndNoVehicles) {
  FrameSequenceOptions o;
  FramePlan p;
  o.from_s = 10;
  o.to_s = 5;
  EXPECT_NE(message(plan(o, &p)).find("time window is empty"), std::string::npos);
  o.from_s = grid_.end_s() + 1;
  o.to_s = grid_.end_s() + 5;
  EXPECT_NE(message(plan(o, &p)).find("after the run's end"), std::string::npos)
      << message(plan(o, &p));
  // The size limits are frame_limits.h's (frame_limits_test.cpp has each of them).
  o = FrameSequenceOptions();
  o.frame.width = 40000;
  EXPECT_EQ(message(plan(o, &p)),
            "--size 40000x1080: out of range (1 to 16384 pixels a side, at most 67 million "
            "pixels)");
  o.frame.width = 0;
  EXPECT_EQ(message(plan(o, &p)),
            "--size 0x1080: out of range (1 to 16384 pixels a side, at most 67 million pixels)");
  o = FrameSequenceOptions();
  o.fps = 0;
  EXPECT_NE(message(plan(o, &p)).find("--fps"), std::string::npos);
  o = FrameSequenceOptions();
  o.frame.follow = 99;
  EXPECT_NE(message(plan(o, &p)).find("--follow 99: no such vehicle"), std::string::npos);
  const Status none = plan_frame_sequence(empty_, FrameSequenceOptions(), &p);
  EXPECT_NE(message(none).find("no vehicles"), std::string::npos) << message(none);
  EXPECT_NE(message(none).find("render_empty.jsonl"), std::string::npos) << "names the trace";
}

TEST_F(FrameSequenceTest, WithoutGlTheFirstFrameFailsWithTheReason) {
  FrameSequenceOptions o;
  o.frame.width = 64;
  o.frame.height = 48;
  o.gl = GlContextKind::kNone;
  o.from_s = o.to_s = 1.0;
  FramePlan p;
  ASSERT_TRUE(plan(o, &p).ok());
  FontSet fonts;
  ASSERT_TRUE(load_font_set(std::string(LOOPSCOPE_ASSET_DIR) + "/fonts", &fonts).ok());
  int consumed = 0;
  const Status s = render_frame_sequence(grid_, fonts, o, p, 2, [&](int, const RgbaImage&) {
    ++consumed;
    return Status::Ok();
  });
  EXPECT_NE(message(s).find("OpenGL is not available"), std::string::npos) << message(s);
  EXPECT_EQ(consumed, 0);
}

}  // namespace
}  // namespace loopscope
