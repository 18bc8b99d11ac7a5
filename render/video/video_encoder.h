#pragma once
// MP4 (or QuickTime, Matroska: by the output's extension) video through FFmpeg's libraries (never
// the ffmpeg program): H.264 (libx264, yuv420p, CRF and preset) with MPEG-4 Part 2 as the fallback
// when libx264 is missing. The index goes at the front (faststart) so browsers play the file while
// it loads. The file appears at its path only when finish() succeeds; until then it is a temporary
// beside it, removed if the encoder is destroyed unfinished.
//
// Determinism: the bytes depend on the frames, the options and x264's thread count (x264
// splits its work by thread count), never on the machine: `threads` 0 means a fixed count,
// not one per core, and x264 runs CPU-independent (no approximations that differ between
// CPUs). Colour conversion is ours (render/video/yuv420.h), exact integer arithmetic.

#include <memory>
#include <string>

#include "render/draw/image.h"
#include "render/video/yuv420.h"
#include "sim/base/status.h"

namespace loopscope {

struct VideoOptions {
  int width = 1920;   // must be even (yuv420p halves the chroma planes)
  int height = 1080;  // must be even
  int fps = 30;
  int crf = 20;                     // libx264 quality: 0 (lossless) .. 51; lower is better
  std::string preset = "veryfast";  // libx264 speed/size trade-off
  std::string codec = "auto";       // auto (libx264, else mpeg4), libx264, mpeg4
  // x264's frame threads (and add_frame(RgbaImage)'s conversion bands); 0: the default,
  // kDefaultVideoThreads on every machine, so the output does not depend on the core count.
  int threads = 0;
};

// The largest video each way, and the frame rates, the encoder takes: the render
// commands check their requests against these before any frame is drawn
// (render/frames/frame_limits.h, docs/rendering.md "Limits").
constexpr int kMaxVideoSide = 8192;
constexpr int kMaxVideoFps = 240;

// x264 threads when VideoOptions::threads is 0. Enough to keep 2 cores busy while frames
// are drawn; a fixed number because x264's output bytes change with it.
constexpr int kDefaultVideoThreads = 4;

// Whether the output's extension names a container we write: .mp4 or .m4v (MP4), .mov
// (QuickTime) or .mkv (Matroska); anything else is refused, never written as MP4 under
// another name. open() checks it too; commands call it before any work.
Status check_video_container(const std::string& path);

class VideoEncoder {
 public:
  // Opens the output and the codec. Errors: odd or non-positive size, bad fps/crf,
  // a codec this FFmpeg lacks, an unwritable path.
  static Status open(const std::string& path, const VideoOptions& options,
                     std::unique_ptr<VideoEncoder>* out);
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // Encodes the next frame (frames are 1/fps apart); the frame may be reused once this
  // returns. REQUIRES: frame size as opened.
  Status add_frame(const RgbaImage& frame);
  // The same for a frame already in yuv420p (render/video/yuv420.h): what
  // render/frames/frame_video.h hands over, converted on the threads that drew it.
  Status add_frame(const Yuv420Image& frame);
  // Flushes the encoder, writes the index and moves the file into place.
  Status finish();

  const std::string& codec_name() const;
  int frames_written() const;

 private:
  struct Impl;
  explicit VideoEncoder(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

// Whether this FFmpeg build has the named encoder (e.g. "libx264").
bool has_video_encoder(const std::string& name);

}  // namespace loopscope
