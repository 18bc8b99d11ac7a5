#pragma once
// MP4 video through FFmpeg's libraries (never the ffmpeg program): H.264 (libx264,
// yuv420p, CRF and preset) with MPEG-4 Part 2 as the fallback when libx264 is missing.
// The index goes at the front (faststart) so browsers play the file while it loads.
// The file appears at its path only when finish() succeeds; until then it is a
// temporary beside it, removed if the encoder is destroyed unfinished.

#include <memory>
#include <string>

#include "render/image.h"
#include "sim/status.h"

namespace loopscope {

struct VideoOptions {
  int width = 1920;   // must be even (yuv420p halves the chroma planes)
  int height = 1080;  // must be even
  int fps = 30;
  int crf = 20;                    // libx264 quality: 0 (lossless) .. 51; lower is better
  std::string preset = "veryfast"; // libx264 speed/size trade-off
  std::string codec = "auto";      // auto (libx264, else mpeg4), libx264, mpeg4
  int threads = 0;                 // encoder and colour-conversion threads; 0: all cores
};

class VideoEncoder {
 public:
  // Opens the output and the codec. Errors: odd or non-positive size, bad fps/crf,
  // a codec this FFmpeg lacks, an unwritable path.
  static Status open(const std::string& path, const VideoOptions& options,
                     std::unique_ptr<VideoEncoder>* out);
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // Encodes the next frame (frames are 1/fps apart). REQUIRES: frame size as opened.
  Status add_frame(const RgbaImage& frame);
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
