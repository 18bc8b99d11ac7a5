#include <gtest/gtest.h>

#include <filesystem>

#include "tests/cli/cli_support.h"

namespace loopscope {
namespace {

namespace fs = std::filesystem;
using testing::run_loopscope;

const testing::ScratchDir scratch_dir("loopscope_cli_video_");

fs::path scratch(const std::string& name) { return scratch_dir.fresh(name); }

const std::string kTrace = std::string(LOOPSCOPE_TEST_DATA) + "/traces/render_loop.jsonl";

TEST(RenderVideoCommand, WritesAnH264Mp4ThatFfprobeReads) {
  const fs::path out = scratch("loop.mp4");
  const auto r = run_loopscope("render video " + kTrace + " -o " + out.string() +
                               " --size 320x180 --fps 10 --speed 5 --to 10 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_TRUE(fs::exists(out));
  if (std::system("ffprobe -version > /dev/null 2>&1") != 0) GTEST_SKIP() << "no ffprobe";
  const auto probe = testing::run_command(
      "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
      "stream=codec_name,pix_fmt,nb_read_frames,width,height -of default=nw=1 " +
      out.string());
  EXPECT_EQ(probe.exit_code, 0);
  EXPECT_NE(probe.out.find("codec_name=h264"), std::string::npos) << probe.out;
  EXPECT_NE(probe.out.find("pix_fmt=yuv420p"), std::string::npos) << probe.out;
  EXPECT_NE(probe.out.find("width=320"), std::string::npos) << probe.out;
  // t = 0, 0.5, ..., 10: 21 frames.
  EXPECT_NE(probe.out.find("nb_read_frames=21"), std::string::npos) << probe.out;
}

TEST(RenderVideoCommand, BadRequestsFailClearlyAndLeaveNoFile) {
  struct Case {
    std::string args;
    int exit_code;
    std::string expect;
  };
  const fs::path out = scratch("bad.mp4");
  for (const Case& c :
       {Case{"--size 321x180", 2, "even"}, Case{"--size 320x180 --fps 12.5", 2, "whole number"},
        Case{"--size 320x180 --from 50 --to 20", 2, "empty"},
        Case{"--size 320x180 --crf 60", 2, "crf"}}) {
    const auto r = run_loopscope("render video " + kTrace + " -o " + out.string() + " " + c.args);
    EXPECT_EQ(r.exit_code, c.exit_code) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_FALSE(fs::exists(out)) << c.args;
  }
  const auto r =
      run_loopscope("render video " + kTrace + " -o /no/such/dir/v.mp4 --size 320x180 --to 2");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("/no/such/dir/v.mp4"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace loopscope
