// The limits of a frame request (render/frames/frame_limits.h): each one's edge accepted,
// one past it refused with its message, for images and for videos.
#include "render/frames/frame_limits.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "render/frames/frame_sequence.h"
#include "tests/render/render_fixtures.h"

namespace loopscope {
namespace {

using frame_limits::kMaxFrames;
using frame_limits::kMaxPixels;
using frame_limits::kMaxSide;
using frame_limits::kMaxVideoFps;
using frame_limits::kMaxVideoSide;

const double kInf = std::numeric_limits<double>::infinity();

std::string message(const Status& s) { return s.ok() ? "ok" : s.message(); }

// A request that passes for both outputs, then changed by the test.
FrameSequenceOptions good() {
  FrameSequenceOptions o;
  o.frame.width = 320;
  o.frame.height = 180;
  o.fps = 30;
  o.speed = 10;
  o.from_s = 1;
  o.to_s = 2;
  return o;
}

std::string check(const FrameSequenceOptions& o, FrameOutput output) {
  return message(check_frame_options(o, output));
}

FrameSequenceOptions sized(int w, int h) {
  FrameSequenceOptions o = good();
  o.frame.width = w;
  o.frame.height = h;
  return o;
}

TEST(FrameLimits, TheNumbersDocsRenderingMdStates) {
  EXPECT_EQ(kMaxSide, 16384);
  EXPECT_EQ(kMaxPixels, 67108864L);  // 8192 x 8192: "67 million pixels"
  EXPECT_EQ(kMaxVideoSide, 8192);
  EXPECT_EQ(kMaxVideoFps, 240);
  EXPECT_EQ(kMaxFrames, 10000000);
}

TEST(FrameLimits, ImageSizeFromOnePixelToTheSideAndPixelLimits) {
  const std::string range = ": out of range (1 to 16384 pixels a side, at most 67 million pixels)";
  EXPECT_EQ(check(sized(1, 1), FrameOutput::kImages), "ok");
  EXPECT_EQ(check(sized(kMaxSide, kMaxPixels / kMaxSide), FrameOutput::kImages), "ok");
  EXPECT_EQ(check(sized(8192, 8192), FrameOutput::kImages), "ok");
  EXPECT_EQ(check(sized(0, 10), FrameOutput::kImages), "--size 0x10" + range);
  EXPECT_EQ(check(sized(10, -1), FrameOutput::kImages), "--size 10x-1" + range);
  EXPECT_EQ(check(sized(kMaxSide + 1, 1), FrameOutput::kImages), "--size 16385x1" + range);
  EXPECT_EQ(check(sized(1, kMaxSide + 1), FrameOutput::kImages), "--size 1x16385" + range);
  // Within each side, one row more than the pixel limit.
  EXPECT_EQ(check(sized(8192, 8193), FrameOutput::kImages), "--size 8192x8193" + range);
  EXPECT_EQ(check(sized(kMaxSide, kMaxPixels / kMaxSide + 1), FrameOutput::kImages),
            "--size 16384x4097" + range);
}

TEST(FrameLimits, VideoSizeEvenAndAtMostTheEncodersSide) {
  EXPECT_EQ(check(sized(2, 2), FrameOutput::kVideo), "ok");
  EXPECT_EQ(check(sized(kMaxVideoSide, kMaxVideoSide), FrameOutput::kVideo), "ok");
  EXPECT_EQ(check(sized(kMaxVideoSide + 2, 2), FrameOutput::kVideo),
            "--size 8194x2: out of range (2 to 8192 pixels a side for a video)");
  EXPECT_EQ(check(sized(2, 0), FrameOutput::kVideo),
            "--size 2x0: out of range (2 to 8192 pixels a side for a video)");
  EXPECT_EQ(check(sized(321, 180), FrameOutput::kVideo),
            "--size 321x180: H.264 in yuv420p needs an even width and height");
  EXPECT_EQ(check(sized(320, 181), FrameOutput::kVideo),
            "--size 320x181: H.264 in yuv420p needs an even width and height");
  // Odd sizes and sizes past the video side are fine as images.
  EXPECT_EQ(check(sized(321, 181), FrameOutput::kImages), "ok");
  EXPECT_EQ(check(sized(10000, 2), FrameOutput::kImages), "ok");
}

TEST(FrameLimits, FpsPositiveForImagesWholeFromOneToTheLimitForVideos) {
  FrameSequenceOptions o = good();
  for (double fps : {0.5, 1000.0}) {
    o.fps = fps;
    EXPECT_EQ(check(o, FrameOutput::kImages), "ok") << fps;
  }
  for (double fps : {0.0, -1.0, std::nan(""), kInf}) {
    o.fps = fps;
    EXPECT_EQ(check(o, FrameOutput::kImages), "--fps must be a positive number") << fps;
  }
  for (double fps : {1.0, 240.0}) {
    o.fps = fps;
    EXPECT_EQ(check(o, FrameOutput::kVideo), "ok") << fps;
  }
  for (double fps : {0.0, 12.5, 241.0, std::nan("")}) {
    o.fps = fps;
    EXPECT_EQ(check(o, FrameOutput::kVideo),
              "--fps must be a whole number from 1 to 240 for a video")
        << fps;
  }
}

TEST(FrameLimits, SpeedAndZoomPositiveAndFinite) {
  for (FrameOutput output : {FrameOutput::kImages, FrameOutput::kVideo}) {
    for (double bad : {0.0, -2.0, std::nan(""), kInf}) {
      FrameSequenceOptions o = good();
      o.speed = bad;
      EXPECT_EQ(check(o, output), "--speed must be a positive number (sim seconds a video second)");
      o = good();
      o.frame.zoom = bad;
      EXPECT_EQ(check(o, output), "--zoom must be a positive number");
    }
  }
}

TEST(FrameLimits, AWindowOfAnInstantIsOneImageButNoVideo) {
  FrameSequenceOptions o = good();
  o.from_s = o.to_s = 5;
  EXPECT_EQ(check(o, FrameOutput::kImages), "ok");
  EXPECT_EQ(check(o, FrameOutput::kVideo),
            "the time window is empty (zero length): --to 5 s is not after --from 5 s");
  o.to_s = 2.5;
  EXPECT_EQ(check(o, FrameOutput::kImages),
            "the time window is empty: --to 2.5 s is before "
            "--from 5 s");
  EXPECT_EQ(check(o, FrameOutput::kVideo),
            "the time window is empty (zero length): --to 2.5 s is not after --from 5 s");
  o.to_s = std::nan("");  // the run's end: not known here
  EXPECT_EQ(check(o, FrameOutput::kVideo), "ok");
  o.to_s = kInf;
  EXPECT_EQ(check(o, FrameOutput::kImages), "--from and --to must be finite times in seconds");
  o.to_s = 6;
  o.from_s = std::nan("");
  EXPECT_EQ(check(o, FrameOutput::kImages), "--from and --to must be finite times in seconds");
}

TEST(FrameLimits, FrameCountAtMostTheLimit) {
  EXPECT_TRUE(check_frame_count(kMaxFrames).ok());
  EXPECT_EQ(message(check_frame_count(kMaxFrames + 1.0)),
            "the window and --fps/--speed make 10000001 frames: too many (at most 10000000; "
            "raise --speed or shorten the window)");
  // As plan_frame_sequence meets it: a long window at a high rate.
  Timeline grid;
  ASSERT_TRUE(Timeline::load(testing::render_trace_path("render_grid"), &grid).ok());
  FrameSequenceOptions o = good();
  o.from_s = 0;
  o.to_s = grid.end_s();
  o.speed = 1e-6;
  FramePlan plan;
  EXPECT_NE(message(plan_frame_sequence(grid, o, &plan)).find("frames: too many (at most 10000000"),
            std::string::npos);
}

TEST(FrameLimits, PlanningChecksTheWindowWithTheRunsEndForAVideo) {
  Timeline grid;
  ASSERT_TRUE(Timeline::load(testing::render_trace_path("render_grid"), &grid).ok());
  FrameSequenceOptions o = good();
  o.from_s = grid.end_s();
  o.to_s = std::nan("");  // to the run's end: an instant
  FramePlan plan;
  EXPECT_TRUE(plan_frame_sequence(grid, o, &plan, FrameOutput::kImages).ok());
  EXPECT_EQ(plan.count, 1);
  EXPECT_NE(message(plan_frame_sequence(grid, o, &plan, FrameOutput::kVideo)).find("zero length"),
            std::string::npos);
  o.frame.width = 321;  // odd: an image, not a video
  EXPECT_TRUE(plan_frame_sequence(grid, o, &plan, FrameOutput::kImages).ok());
  EXPECT_NE(message(plan_frame_sequence(grid, o, &plan, FrameOutput::kVideo)).find("even"),
            std::string::npos);
}

}  // namespace
}  // namespace loopscope
