#include "render/frame_video.h"

#include <cmath>

namespace loopscope {

Status write_frame_video(const Timeline& timeline, const FontSet& fonts,
                         const FrameSequenceOptions& options, const FramePlan& plan, int workers,
                         VideoOptions video, const std::string& path,
                         const std::function<void(int, int)>& progress,
                         FrameVideoResult* result) {
  video.width = options.frame.width;
  video.height = options.frame.height;
  if (options.fps != std::round(options.fps)) {
    return Status::Error(path + ": a video needs a whole number of frames a second (--fps " +
                         std::to_string(options.fps) + ")");
  }
  video.fps = static_cast<int>(options.fps);
  std::unique_ptr<VideoEncoder> encoder;
  if (Status s = VideoEncoder::open(path, video, &encoder); !s.ok()) return s;
  Status s = render_frame_sequence(timeline, fonts, options, plan, workers,
                                   [&](int index, const RgbaImage& image) {
                                     if (Status e = encoder->add_frame(image); !e.ok()) return e;
                                     if (progress) progress(index + 1, plan.count);
                                     return Status::Ok();
                                   });
  if (s.ok()) s = encoder->finish();  // on error the encoder's temporary is removed
  if (s.ok() && result) {
    result->frames = encoder->frames_written();
    result->codec = encoder->codec_name();
  }
  return s;
}

}  // namespace loopscope
