// A trace's frames as an MP4 decode back to the PNG frames of the same times.
#include "render/frames/frame_video.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "render/draw/font.h"
#include "render/frames/frame_pngs.h"
#include "render/png/png_io.h"
#include "render/video/video_decoder.h"

namespace loopscope {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("loopscope_frame_video_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

// The loop fixture trace and the bundled fonts, loaded once for every test.
class FrameVideo : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(
        Timeline::load(std::string(LOOPSCOPE_TEST_DATA) + "/traces/render_loop.jsonl", &timeline)
            .ok());
    ASSERT_TRUE(load_font_set(std::string(LOOPSCOPE_ASSET_DIR) + "/fonts", &fonts).ok());
  }
  Timeline timeline;
  FontSet fonts;
};

TEST_F(FrameVideo, DecodedFramesMatchThePngFramesOfTheSameTimes) {
  FrameSequenceOptions options;
  options.frame.width = 480;
  options.frame.height = 270;
  options.fps = 10;
  options.speed = 5;
  options.from_s = 0;
  options.to_s = 6;
  options.backend = FrameBackend::kCairo;
  FramePlan plan;
  ASSERT_TRUE(plan_frame_sequence(timeline, options, &plan).ok());
  ASSERT_GE(plan.count, 10);

  const fs::path video = scratch("loop.mp4");
  const fs::path pngs = scratch("pngs");
  VideoOptions v;
  v.crf = 18;
  FrameVideoResult result;
  Status s = write_frame_video(timeline, fonts, options, plan, 2, v, video.string(), {}, &result);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(result.frames, plan.count);
  ASSERT_TRUE(write_frame_pngs(timeline, fonts, options, plan, 2, pngs.string()).ok());

  VideoInfo info;
  std::vector<double> psnr;
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(pngs)) names.push_back(e.path().string());
  std::sort(names.begin(), names.end());
  ASSERT_EQ(static_cast<int>(names.size()), plan.count);
  s = decode_video(video.string(), &info, [&](int i, const RgbaImage& frame) {
    RgbaImage png;
    ASSERT_TRUE(read_png(names[static_cast<size_t>(i)], &png).ok());
    psnr.push_back(psnr_rgb(frame, png));
  });
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(info.frames, plan.count);
  EXPECT_EQ(info.width, 480);
  EXPECT_EQ(info.height, 270);
  EXPECT_NEAR(info.duration_s, plan.count / 10.0, 1e-6);
  ASSERT_EQ(static_cast<int>(psnr.size()), plan.count);
  for (size_t i = 0; i < psnr.size(); ++i) EXPECT_GE(psnr[i], 35.0) << "frame " << i;
}

TEST_F(FrameVideo, BytesAreTheSameOnAnyNumberOfWorkers) {
  FrameSequenceOptions options;
  options.frame.width = 320;
  options.frame.height = 180;
  options.fps = 10;
  options.speed = 5;
  options.to_s = 4;
  options.backend = FrameBackend::kCairo;
  FramePlan plan;
  ASSERT_TRUE(plan_frame_sequence(timeline, options, &plan).ok());
  std::string first;
  for (int workers : {1, 2, 3}) {
    const fs::path video = scratch("workers.mp4");
    ASSERT_TRUE(
        write_frame_video(timeline, fonts, options, plan, workers, {}, video.string()).ok());
    std::ifstream in(video, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_GT(bytes.size(), 1000u);
    if (first.empty()) first = bytes;
    EXPECT_EQ(bytes, first) << workers << " workers";
  }
}

TEST_F(FrameVideo, OddSizeIsRefusedAndLeavesNothing) {
  FrameSequenceOptions options;
  options.frame.width = 481;
  options.frame.height = 270;
  options.to_s = 2;
  options.backend = FrameBackend::kCairo;
  FramePlan plan;
  ASSERT_TRUE(plan_frame_sequence(timeline, options, &plan).ok());
  const fs::path video = scratch("odd.mp4");
  const Status s = write_frame_video(timeline, fonts, options, plan, 1, {}, video.string());
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("even"), std::string::npos) << s.message();
  EXPECT_FALSE(fs::exists(video));
}

}  // namespace
}  // namespace loopscope
