// Frames from any source, drawn on worker threads, arrive in the video in order.
#include "render/frames/frame_source_video.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "render/video/video_decoder.h"

namespace loopscope {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("loopscope_source_video_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

// Frame i: a flat grey of level 40 + 8 i, so a decoded frame tells which one it was.
class GreySource final : public FrameSource {
 public:
  GreySource(int width, int height) : width_(width), height_(height) {}
  Status render(int index, RgbaImage* out) override {
    *out = RgbaImage(width_, height_);
    const auto level = static_cast<uint8_t>(40 + 8 * index);
    for (size_t k = 0; k < out->pixels.size(); k += 4) {
      out->pixels[k] = out->pixels[k + 1] = out->pixels[k + 2] = level;
      out->pixels[k + 3] = 255;
    }
    return Status::Ok();
  }

 private:
  int width_, height_;
};

FrameSourceFactory grey(int width, int height) {
  return [=](std::unique_ptr<FrameSource>* out) {
    *out = std::make_unique<GreySource>(width, height);
    return Status::Ok();
  };
}

VideoOptions small_video() {
  VideoOptions v;
  v.width = 64;
  v.height = 48;
  v.fps = 10;
  v.crf = 10;
  return v;
}

TEST(FrameSourceVideo, FramesFromTwoWorkersArriveInOrder) {
  const fs::path out = scratch("grey.mp4");
  FrameVideoResult result;
  int last_progress = 0;
  const Status s = write_source_video(
      20, 2, grey(64, 48), small_video(), out.string(),
      [&](int done, int total) {
        EXPECT_EQ(done, last_progress + 1);
        EXPECT_EQ(total, 20);
        last_progress = done;
      },
      &result);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(result.frames, 20);
  EXPECT_EQ(last_progress, 20);
  VideoInfo info;
  std::vector<int> levels;
  ASSERT_TRUE(decode_video(out.string(), &info, [&](int, const RgbaImage& frame) {
                levels.push_back(frame.at(32, 24)[1]);
              }).ok());
  EXPECT_EQ(info.frames, 20);
  EXPECT_NEAR(info.duration_s, 2.0, 1e-6);
  ASSERT_EQ(levels.size(), 20u);
  for (int i = 0; i < 20; ++i) EXPECT_NEAR(levels[static_cast<size_t>(i)], 40 + 8 * i, 3) << i;
}

TEST(FrameSourceVideo, NoFramesOrAFrameOfTheWrongSizeLeaveNothing) {
  const fs::path out = scratch("bad.mp4");
  Status s = write_source_video(0, 1, grey(64, 48), small_video(), out.string());
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("at least one frame"), std::string::npos) << s.message();
  EXPECT_FALSE(fs::exists(out));

  s = write_source_video(5, 2, grey(64, 50), small_video(), out.string());
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("64x50"), std::string::npos) << s.message();
  EXPECT_FALSE(fs::exists(out));
  for (const auto& e : fs::directory_iterator(out.parent_path())) {
    EXPECT_EQ(e.path().filename().string().find("bad.mp4"), std::string::npos) << e.path();
  }

  const FrameSourceFactory failing = [](std::unique_ptr<FrameSource>*) {
    return Status::IoError("no renderer here");
  };
  s = write_source_video(5, 2, failing, small_video(), out.string());
  EXPECT_EQ(s.message(), "no renderer here");
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace loopscope
