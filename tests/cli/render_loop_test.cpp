// `loopscope render loop`: the Config 4 loop clip and the Config 4 | Config 6 video, decoded
// back and compared with `render frames` of the same runs at the same times (--plain: the
// frames without their story layer and cards, which tests/cli/render_story_test.cpp checks).
#include <gtest/gtest.h>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "render/png/png_io.h"
#include "render/video/video_decoder.h"
#include "render/video/video_encoder.h"
#include "tests/cli/cli_support.h"

namespace loopscope {
namespace {

namespace fs = std::filesystem;
using testing::run_loopscope;

const testing::ScratchDir scratch("loopscope_cli_loop_");

// Small and quick: the default scenario (55 vehicles, 20 obstacles, seed 1), 320x180,
// 2 sim seconds a frame. The default network's thin roads at this size and frames 2 s
// apart are hard on a codec: the comparisons ask for a high quality (--crf 10).
const std::string kQuick = " --speed 20 --threads 2 --quiet";
const std::string kVideo = " --size 320x180 --fps 10" + kQuick;
const std::string kSharp = kVideo + " --crf 10";

struct Clip {
  int vehicle = -1;
  std::string from, last;  // as printed: exact, so `render frames` draws the same moments
  int frames = 0;
};

// Reads "loop: vehicle V ..." and "clip: t F to L s, N frames, ..." from the output.
Clip parse_clip(const std::string& out) {
  Clip c;
  const size_t v = out.find("loop: vehicle ");
  if (v != std::string::npos) c.vehicle = std::stoi(out.substr(v + 14));
  const size_t t = out.find("clip: t ");
  if (t == std::string::npos) return c;
  char from[64] = {}, last[64] = {};
  if (std::sscanf(out.c_str() + t, "clip: t %63s to %63s s, %d frames", from, last, &c.frames) ==
      3) {
    c.from = from;
    c.last = last;
  }
  return c;
}

// The PNG frames `render frames` draws of a trace written by `run` with the same draw.
std::vector<std::string> png_frames(int config, const Clip& clip, const std::string& size,
                                    const std::string& name) {
  const fs::path trace = scratch.fresh(name + ".jsonl");
  const fs::path dir = scratch.fresh(name);
  auto r = run_loopscope("run --config " + std::to_string(config) + " --seed 1 --trace " +
                         trace.string());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  r = run_loopscope("render frames " + trace.string() + " -o " + dir.string() + " --size " + size +
                    " --fps 10 --speed 20 --from " + clip.from + " --to " + clip.last +
                    " --follow " + std::to_string(clip.vehicle) + " --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::vector<std::string> names;
  if (fs::exists(dir)) {
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

RgbaImage crop(const RgbaImage& image, int x, int y, int width, int height) {
  RgbaImage out(width, height);
  for (int r = 0; r < height; ++r) {
    std::copy(image.at(x, y + r), image.at(x, y + r) + 4 * width, out.at(0, r));
  }
  return out;
}

TEST(RenderLoopCommand, TheClipDecodesToTheFramesOfTheLoopingVehicle) {
  const fs::path out = scratch.fresh("loop.mp4");
  const auto r = run_loopscope("render loop --plain -o " + out.string() + kSharp);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Clip clip = parse_clip(r.out);
  ASSERT_GE(clip.vehicle, 0) << r.out;
  ASSERT_GT(clip.frames, 10) << r.out;  // two loop cycles of ~25 s at 2 s a frame
  EXPECT_NE(r.out.find("between obstacles"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("wrote " + out.string()), std::string::npos) << r.out;

  const std::vector<std::string> pngs = png_frames(4, clip, "320x180", "c4_frames");
  ASSERT_EQ(static_cast<int>(pngs.size()), clip.frames);
  VideoInfo info;
  std::vector<double> psnr;
  const Status s = decode_video(out.string(), &info, [&](int i, const RgbaImage& frame) {
    RgbaImage png;
    if (i < static_cast<int>(pngs.size()) && read_png(pngs[static_cast<size_t>(i)], &png).ok()) {
      psnr.push_back(psnr_rgb(frame, png));
    }
  });
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(info.codec, has_video_encoder("libx264") ? "h264" : "mpeg4");
  EXPECT_EQ(info.frames, clip.frames);
  EXPECT_EQ(info.width, 320);
  EXPECT_EQ(info.height, 180);
  EXPECT_NEAR(info.duration_s, clip.frames / 10.0, 1e-6);
  ASSERT_EQ(static_cast<int>(psnr.size()), clip.frames);
  for (size_t i = 0; i < psnr.size(); ++i) EXPECT_GE(psnr[i], 35.0) << "frame " << i;
}

TEST(RenderLoopCommand, SideBySideIsConfig4BesideConfig6InStepAndFfprobeReadsIt) {
  const fs::path out = scratch.fresh("c4_vs_c6.mp4");
  // 640x400: halves of 320x368 under a 32-pixel caption band (even, so no chroma sample
  // of the video mixes band and map); smaller halves of these thin roads cost PSNR.
  const auto r = run_loopscope("render loop --plain --side-by-side -o " + out.string() +
                               " --size 640x400 --fps 10 --crf 10" + kQuick);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("Config 4 | Config 6"), std::string::npos) << r.out;
  const Clip clip = parse_clip(r.out);
  ASSERT_GT(clip.frames, 10) << r.out;

  // Each half is its run's frame at the same time, drawn alone by `render frames`.
  const std::vector<std::string> left = png_frames(4, clip, "320x368", "sbs_c4");
  const std::vector<std::string> right = png_frames(6, clip, "320x368", "sbs_c6");
  ASSERT_EQ(static_cast<int>(left.size()), clip.frames);
  ASSERT_EQ(static_cast<int>(right.size()), clip.frames);
  VideoInfo info;
  int compared = 0;
  const Status s = decode_video(out.string(), &info, [&](int i, const RgbaImage& frame) {
    if (i >= clip.frames) return;
    RgbaImage l, rt;
    ASSERT_TRUE(read_png(left[static_cast<size_t>(i)], &l).ok());
    ASSERT_TRUE(read_png(right[static_cast<size_t>(i)], &rt).ok());
    const RgbaImage left_half = crop(frame, 0, 32, 320, 368);
    EXPECT_GE(psnr_rgb(left_half, l), 35.0) << "left, frame " << i;
    EXPECT_GE(psnr_rgb(crop(frame, 320, 32, 320, 368), rt), 35.0) << "right, frame " << i;
    // The halves are different runs: each matches its own run better than the other's.
    EXPECT_GT(psnr_rgb(left_half, l), psnr_rgb(left_half, rt)) << "frame " << i;
    ++compared;
  });
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(compared, clip.frames);

  if (std::system("ffprobe -version > /dev/null 2>&1") != 0) GTEST_SKIP() << "no ffprobe";
  const auto probe = testing::run_command(
      "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
      "stream=codec_name,pix_fmt,nb_read_frames,width,height -of default=nw=1 " +
      out.string());
  EXPECT_EQ(probe.exit_code, 0);
  EXPECT_NE(probe.out.find("codec_name=h264"), std::string::npos) << probe.out;
  EXPECT_NE(probe.out.find("pix_fmt=yuv420p"), std::string::npos) << probe.out;
  EXPECT_NE(probe.out.find("width=640"), std::string::npos) << probe.out;
  EXPECT_NE(probe.out.find("height=400"), std::string::npos) << probe.out;
  EXPECT_NE(probe.out.find("nb_read_frames=" + std::to_string(clip.frames)), std::string::npos)
      << probe.out;
}

TEST(RenderLoopCommand, TheSameRequestGivesTheSameBytesOnOneOrTwoWorkers) {
  std::string bytes[2];
  for (int workers = 1; workers <= 2; ++workers) {
    const fs::path out = scratch.fresh("threads" + std::to_string(workers) + ".mp4");
    const auto r = run_loopscope("render loop --side-by-side -o " + out.string() +
                                 " --size 320x180 --fps 10 --speed 40 --quiet --threads " +
                                 std::to_string(workers));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    bytes[workers - 1] = testing::slurp(out.string());
  }
  EXPECT_FALSE(bytes[0].empty());
  EXPECT_TRUE(bytes[0] == bytes[1]);
}

TEST(RenderLoopCommand, AnExplicitWindowAndTheMpeg4Codec) {
  const fs::path out = scratch.fresh("window.mp4");
  const auto r =
      run_loopscope("render loop -o " + out.string() + kVideo + " --from 10 --to 16 --codec mpeg4");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("clip: t 10 to 16 s, 4 frames"), std::string::npos) << r.out;
  VideoInfo info;
  ASSERT_TRUE(decode_video(out.string(), &info).ok());
  EXPECT_EQ(info.codec, "mpeg4");
  EXPECT_EQ(info.frames, 4 + 2 * 20);  // and the cards, 2 s each at 10 fps
  const auto plain = run_loopscope("render loop --plain -o " + out.string() + kVideo +
                                   " --from 10 --to 16 --codec mpeg4");
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  ASSERT_TRUE(decode_video(out.string(), &info).ok());
  EXPECT_EQ(info.frames, 4);
}

TEST(RenderLoopCommand, BadRequestsFailClearlyAndLeaveNoFile) {
  struct Case {
    std::string args;
    int exit_code;
    std::string expect;
  };
  const fs::path out = scratch.fresh("bad.mp4");
  const std::string small = "--size 320x180 --fps 10 ";
  std::vector<Case> cases = {
      {small + "--from 20 --to 20", 2, "zero length"},
      {small + "--from 30 --to 20", 2, "zero length"},
      {small + "--obstacles 0", 1, "no routing loop"},
      {small + "--vehicle 100000", 1, "no vehicle 100000"},
      {"--size 321x180 --fps 10", 2, "even"},
      {"--size 320x180 --fps 12.5", 2, "whole number"},
      {small + "--codec vp42", 2, "codec"},
  };
  if (!has_video_encoder("libx264")) {
    cases.push_back({small + "--codec libx264", 1, "no 'libx264'"});
  }
  for (const Case& c : cases) {
    const auto r = run_loopscope("render loop -o " + out.string() + kQuick + " " + c.args);
    EXPECT_EQ(r.exit_code, c.exit_code) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_FALSE(fs::exists(out)) << c.args;
  }
  // A trace has its own draw: the scenario flags are for a fresh run.
  const auto both = run_loopscope("render loop " + std::string(LOOPSCOPE_TEST_DATA) +
                                  "/traces/render_loop.jsonl --seed 3 -o " + out.string() + kVideo);
  EXPECT_EQ(both.exit_code, 2) << both.err;
  EXPECT_NE(both.err.find("a trace has its own draw"), std::string::npos) << both.err;
  EXPECT_FALSE(fs::exists(out));
  // An unwritable output: the message names it; nothing there, nor a temporary beside it.
  const fs::path dir = scratch.fresh("no_such_dir");
  for (const std::string extra : {"", " --side-by-side"}) {
    const std::string path = (dir / "v.mp4").string();
    const auto r = run_loopscope("render loop -o " + path + kVideo + extra);
    EXPECT_EQ(r.exit_code, 1) << r.err;
    EXPECT_NE(r.err.find(path), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir)) << extra;
  }
  // A failure once the encoder is open (no GL for the frames) leaves no temporary behind.
  const fs::path folder = scratch.fresh("folder");
  fs::create_directories(folder);
  for (const std::string extra : {"", " --side-by-side"}) {
    const auto r =
        testing::run_command("LOOPSCOPE_GL=none " + std::string(LOOPSCOPE_BIN) +
                             " render loop -o " + (folder / "v.mp4").string() + kVideo + extra);
    EXPECT_EQ(r.exit_code, 1) << extra;
    EXPECT_NE(r.err.find("OpenGL is not available"), std::string::npos) << r.err;
    EXPECT_TRUE(fs::is_empty(folder)) << extra << ": nor subtitles, manifest or poster";
  }
}

}  // namespace
}  // namespace loopscope
