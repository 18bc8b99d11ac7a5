#include "render/video/video_encoder.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "render/frames/ordered_pipeline.h"
#include "render/video/video_decoder.h"

namespace loopscope {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("loopscope_video_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

// A smooth picture with a moving disc: something a video codec has to track.
RgbaImage test_frame(int width, int height, int index) {
  RgbaImage img(width, height);
  const double cx = 40 + 6.0 * index, cy = height / 2.0;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      uint8_t* p = img.at(x, y);
      const bool disc = std::hypot(x - cx, y - cy) < 20;
      p[0] = disc ? 230 : static_cast<uint8_t>(40 + x * 150 / width);
      p[1] = disc ? 60 : static_cast<uint8_t>(60 + y * 120 / height);
      p[2] = disc ? 40 : 160;
      p[3] = 255;
    }
  }
  return img;
}

Status encode(const fs::path& path, const VideoOptions& o, int frames) {
  std::unique_ptr<VideoEncoder> enc;
  if (Status s = VideoEncoder::open(path.string(), o, &enc); !s.ok()) return s;
  for (int i = 0; i < frames; ++i) {
    if (Status s = enc->add_frame(test_frame(o.width, o.height, i)); !s.ok()) return s;
  }
  return enc->finish();
}

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(VideoEncoder, DecodesBackWithTheFramesSizeDurationAndPictureAsked) {
  const fs::path out = scratch("roundtrip.mp4");
  VideoOptions o;
  o.width = 320;
  o.height = 240;
  o.fps = 10;
  ASSERT_TRUE(encode(out, o, 25).ok());
  VideoInfo info;
  std::vector<double> psnr;
  const Status s = decode_video(out.string(), &info, [&](int i, const RgbaImage& frame) {
    psnr.push_back(psnr_rgb(frame, test_frame(o.width, o.height, i)));
  });
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(info.codec, "h264");
  EXPECT_EQ(info.pixel_format, "yuv420p");
  EXPECT_EQ(info.width, 320);
  EXPECT_EQ(info.height, 240);
  EXPECT_EQ(info.frames, 25);
  EXPECT_NEAR(info.duration_s, 2.5, 1e-6);  // 25 frames at 10 fps, the last one included
  EXPECT_NEAR(info.fps, 10.0, 1e-9);
  ASSERT_EQ(psnr.size(), 25u);
  for (size_t i = 0; i < psnr.size(); ++i) EXPECT_GE(psnr[i], 35.0) << "frame " << i;
  // A decoded frame is not just any picture: it is far from a neighbour's.
  RgbaImage frame0;
  decode_video(out.string(), &info, [&](int i, const RgbaImage& f) {
    if (i == 0) frame0 = f;
  });
  EXPECT_LT(psnr_rgb(frame0, test_frame(320, 240, 20)), 30.0);
}

TEST(VideoEncoder, IndexIsAtTheFrontAndOutputIsDeterministic) {
  const fs::path a = scratch("det_a.mp4"), b = scratch("det_b.mp4");
  VideoOptions o;
  o.width = 160;
  o.height = 120;
  ASSERT_TRUE(encode(a, o, 12).ok());
  ASSERT_TRUE(encode(b, o, 12).ok());
  const std::string bytes = read_bytes(a);
  const size_t moov = bytes.find("moov"), mdat = bytes.find("mdat");
  ASSERT_NE(moov, std::string::npos);
  ASSERT_NE(mdat, std::string::npos);
  EXPECT_LT(moov, mdat) << "faststart: the index must come before the media data";
  EXPECT_EQ(bytes, read_bytes(b));
}

TEST(VideoEncoder, BytesDependOnTheThreadCountAskedNeverOnTheMachine) {
  VideoOptions o;
  o.width = 320;
  o.height = 240;
  // 0 is a fixed count, not one per core: the same bytes as asking for it by number.
  const fs::path zero = scratch("threads_0.mp4"), fixed = scratch("threads_fixed.mp4");
  ASSERT_TRUE(encode(zero, o, 20).ok());
  VideoOptions f = o;
  f.threads = kDefaultVideoThreads;
  ASSERT_TRUE(encode(fixed, f, 20).ok());
  EXPECT_EQ(read_bytes(zero), read_bytes(fixed));
  // Any count asked for is repeatable.
  for (int threads : {1, 3}) {
    VideoOptions t = o;
    t.threads = threads;
    const fs::path a = scratch("threads_a.mp4"), b = scratch("threads_b.mp4");
    ASSERT_TRUE(encode(a, t, 20).ok());
    ASSERT_TRUE(encode(b, t, 20).ok());
    EXPECT_EQ(read_bytes(a), read_bytes(b)) << threads << " threads";
  }
}

TEST(VideoEncoder, Yuv420FramesEncodeAsTheRgbaFramesTheyWereConvertedFrom) {
  VideoOptions o;
  o.width = 160;
  o.height = 120;
  const fs::path rgba = scratch("from_rgba.mp4"), yuv = scratch("from_yuv.mp4");
  ASSERT_TRUE(encode(rgba, o, 10).ok());
  std::unique_ptr<VideoEncoder> enc;
  ASSERT_TRUE(VideoEncoder::open(yuv.string(), o, &enc).ok());
  Yuv420Image frame;
  for (int i = 0; i < 10; ++i) {
    rgba_to_yuv420(test_frame(o.width, o.height, i), &frame);
    ASSERT_TRUE(enc->add_frame(frame).ok());
  }
  ASSERT_TRUE(enc->finish().ok());
  EXPECT_EQ(read_bytes(rgba), read_bytes(yuv));
}

TEST(VideoEncoder, AYuv420FrameOfTheWrongSizeIsRefused) {
  VideoOptions o;
  o.width = 64;
  o.height = 64;
  const fs::path out = scratch("wrong_yuv.mp4");
  std::unique_ptr<VideoEncoder> enc;
  ASSERT_TRUE(VideoEncoder::open(out.string(), o, &enc).ok());
  Yuv420Image small;
  rgba_to_yuv420(test_frame(32, 32, 0), &small);
  Status s = enc->add_frame(small);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("32x32"), std::string::npos) << s.message();
  Yuv420Image torn;
  rgba_to_yuv420(test_frame(64, 64, 0), &torn);
  torn.u.pop_back();
  s = enc->add_frame(torn);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("planes"), std::string::npos) << s.message();
}

TEST(VideoEncoder, Mpeg4FallbackEncodesToo) {
  const fs::path out = scratch("fallback.mp4");
  VideoOptions o;
  o.width = 160;
  o.height = 120;
  o.codec = "mpeg4";
  ASSERT_TRUE(encode(out, o, 8).ok());
  VideoInfo info;
  ASSERT_TRUE(decode_video(out.string(), &info).ok());
  EXPECT_EQ(info.codec, "mpeg4");
  EXPECT_EQ(info.frames, 8);
}

TEST(VideoEncoder, BadRequestsFailClearlyAndLeaveNoFile) {
  struct Case {
    VideoOptions options;
    std::string expect;
  };
  VideoOptions odd;
  odd.width = 321;
  odd.height = 240;
  VideoOptions huge;
  huge.width = 10000;
  VideoOptions codec;
  codec.codec = "vp42";
  VideoOptions crf;
  crf.crf = 60;
  for (const Case& c :
       {Case{odd, "even"}, Case{huge, "larger"}, Case{codec, "unknown codec"}, Case{crf, "crf"}}) {
    const fs::path out = scratch("bad.mp4");
    std::unique_ptr<VideoEncoder> enc;
    const Status s = VideoEncoder::open(out.string(), c.options, &enc);
    EXPECT_FALSE(s.ok());
    EXPECT_NE(s.message().find(c.expect), std::string::npos) << s.message();
    EXPECT_NE(s.message().find(out.string()), std::string::npos) << s.message();
    EXPECT_FALSE(fs::exists(out));
  }
  // An unwritable folder.
  std::unique_ptr<VideoEncoder> enc;
  VideoOptions small;
  small.width = 64;
  small.height = 64;
  EXPECT_FALSE(VideoEncoder::open("/no/such/dir/v.mp4", small, &enc).ok());
}

TEST(VideoEncoder, TheContainerFollowsTheExtensionAndAnUnknownOneIsRefused) {
  VideoOptions o;
  o.width = 64;
  o.height = 64;
  // Matroska starts with the EBML magic; QuickTime's ftyp brand is "qt  ", MP4's is not.
  ASSERT_TRUE(encode(scratch("c.mkv"), o, 3).ok());
  EXPECT_EQ(read_bytes(scratch("c.mkv")).substr(0, 4), std::string("\x1a\x45\xdf\xa3"));
  ASSERT_TRUE(encode(scratch("c.mov"), o, 3).ok());
  EXPECT_EQ(read_bytes(scratch("c.mov")).substr(4, 8), "ftypqt  ");
  ASSERT_TRUE(encode(scratch("c.MP4"), o, 3).ok());
  EXPECT_EQ(read_bytes(scratch("c.MP4")).substr(4, 4), "ftyp");
  EXPECT_NE(read_bytes(scratch("c.MP4")).substr(8, 4), "qt  ");
  VideoInfo info;
  ASSERT_TRUE(decode_video(scratch("c.mkv").string(), &info, [](int, const RgbaImage&) {}).ok());
  EXPECT_EQ(info.frames, 3);

  for (const char* name : {"c.avi", "c.webm", "c"}) {
    const fs::path out = scratch(name);
    std::unique_ptr<VideoEncoder> enc;
    const Status s = VideoEncoder::open(out.string(), o, &enc);
    ASSERT_FALSE(s.ok()) << name;
    EXPECT_EQ(s.kind(), StatusKind::kInvalidArgument);
    EXPECT_NE(s.message().find(out.string() + ": cannot write a video as"), std::string::npos)
        << s.message();
    EXPECT_NE(s.message().find(".mp4 (or .m4v), .mov or .mkv"), std::string::npos);
    EXPECT_FALSE(fs::exists(out));
  }
}

TEST(VideoEncoder, ZeroFramesOrAnAbandonedEncoderLeaveNothingAtThePath) {
  VideoOptions o;
  o.width = 64;
  o.height = 64;
  const fs::path empty = scratch("empty.mp4");
  {
    std::unique_ptr<VideoEncoder> enc;
    ASSERT_TRUE(VideoEncoder::open(empty.string(), o, &enc).ok());
    const Status s = enc->finish();
    EXPECT_FALSE(s.ok());
    EXPECT_NE(s.message().find("no frames"), std::string::npos);
  }
  EXPECT_FALSE(fs::exists(empty));
  const fs::path abandoned = scratch("abandoned.mp4");
  {
    std::unique_ptr<VideoEncoder> enc;
    ASSERT_TRUE(VideoEncoder::open(abandoned.string(), o, &enc).ok());
    ASSERT_TRUE(enc->add_frame(test_frame(64, 64, 0)).ok());
    EXPECT_FALSE(enc->add_frame(test_frame(32, 32, 0)).ok());  // wrong size
  }
  EXPECT_FALSE(fs::exists(abandoned));
  for (const auto& e : fs::directory_iterator(abandoned.parent_path())) {
    EXPECT_EQ(e.path().string().find("abandoned.mp4.tmp"), std::string::npos) << e.path();
  }
}

TEST(VideoEncoder, FfprobeSeesCodecPixelFormatAndFrameCount) {
  if (std::system("ffprobe -version > /dev/null 2>&1") != 0) GTEST_SKIP() << "no ffprobe";
  const fs::path out = scratch("probe.mp4");
  VideoOptions o;
  o.width = 192;
  o.height = 108;
  o.fps = 30;
  ASSERT_TRUE(encode(out, o, 30).ok());
  const std::string cmd =
      "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
      "stream=codec_name,pix_fmt,nb_read_frames,width,height,color_space,color_range "
      "-of default=nw=1 " +
      out.string();
  std::FILE* pipe = ::popen(cmd.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string text;
  char buf[256];
  while (std::fgets(buf, sizeof buf, pipe)) text += buf;
  ASSERT_EQ(::pclose(pipe), 0);
  EXPECT_NE(text.find("codec_name=h264"), std::string::npos) << text;
  EXPECT_NE(text.find("pix_fmt=yuv420p"), std::string::npos) << text;
  EXPECT_NE(text.find("nb_read_frames=30"), std::string::npos) << text;
  EXPECT_NE(text.find("width=192"), std::string::npos) << text;
  // Tagged as converted (render/yuv420.h), so players need not guess (BT.709 for HD).
  EXPECT_NE(text.find("color_space=smpte170m"), std::string::npos) << text;
  EXPECT_NE(text.find("color_range=tv"), std::string::npos) << text;
}

TEST(OrderedPipeline, ConsumesInOrderWithBoundedFramesInFlight) {
  std::vector<int> consumed;
  std::atomic<int> alive{0}, max_alive{0};
  struct Tracked {
    int value = -1;
  };
  const Status s = run_ordered_pipeline<Tracked>(
      200, 3, 4,
      [&](int, int i, Tracked* t) {
        const int now = ++alive;
        int m = max_alive.load();
        while (now > m && !max_alive.compare_exchange_weak(m, now)) {
        }
        // Later frames finish sooner, to shuffle completion order.
        std::this_thread::sleep_for(std::chrono::microseconds((200 - i) % 7 * 50));
        t->value = i * i;
        return Status::Ok();
      },
      [&](int i, Tracked& t) {
        EXPECT_EQ(t.value, i * i);
        consumed.push_back(i);
        --alive;
        return Status::Ok();
      });
  ASSERT_TRUE(s.ok());
  ASSERT_EQ(consumed.size(), 200u);
  for (int i = 0; i < 200; ++i) EXPECT_EQ(consumed[i], i);
  EXPECT_LE(max_alive.load(), 4 + 1);  // the window, plus the one being handed over
}

TEST(OrderedPipeline, StopsAtTheFirstError) {
  int consumed = 0;
  const Status s = run_ordered_pipeline<int>(
      1000, 2, 4,
      [](int, int i, int* out) {
        *out = i;
        return i == 37 ? Status::IoError("frame 37 failed") : Status::Ok();
      },
      [&](int, int&) {
        ++consumed;
        return Status::Ok();
      });
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.message(), "frame 37 failed");
  EXPECT_LE(consumed, 37);
}

}  // namespace
}  // namespace loopscope
