#pragma once
// Reads an encoded video back into RGBA frames through libavformat/libavcodec: how tests
// (and `loopscope render`'s own checks) see what a viewer will see.

#include <functional>
#include <string>

#include "render/draw/image.h"
#include "sim/base/status.h"

namespace loopscope {

struct VideoInfo {
  std::string codec;         // e.g. "h264", "mpeg4"
  std::string pixel_format;  // e.g. "yuv420p"
  int width = 0, height = 0;
  double duration_s = 0.0;  // of the stream
  double fps = 0.0;
  int frames = 0;  // decoded
};

// Decodes every frame in order, calling on_frame(index, rgba) (may be empty to only
// count). Errors name the file.
Status decode_video(const std::string& path, VideoInfo* info,
                    const std::function<void(int index, const RgbaImage& frame)>& on_frame = {});

// Peak signal-to-noise ratio of the RGB channels, in dB (infinity when identical).
double psnr_rgb(const RgbaImage& a, const RgbaImage& b);

}  // namespace loopscope
