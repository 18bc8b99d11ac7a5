#pragma once
// Any numbered frames as an MP4: frame i drawn by a FrameSource on worker threads (one
// source per worker, made on that worker's thread), handed to render/video/video_encoder.h in
// order through render/frames/ordered_pipeline.h. render/frames/frame_video.h does this for one
// trace; this is the same for frames composed otherwise (render/frames/side_by_side.h).

#include <functional>
#include <memory>
#include <string>

#include "render/draw/image.h"
#include "render/frames/frame_video.h"
#include "render/video/video_encoder.h"
#include "sim/base/status.h"

namespace loopscope {

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // Frame `index` into *out (reusing its buffer), of the video's size.
  virtual Status render(int index, RgbaImage* out) = 0;
};

// Makes a worker's source; called on that worker's thread (GL contexts are per thread).
using FrameSourceFactory = std::function<Status(std::unique_ptr<FrameSource>* out)>;

// Encodes frames 0 .. count-1 at `video`'s size and rate. The encoder is opened before any
// frame is drawn, so a missing codec or an unwritable path fails at once; on any error
// nothing is left at `path`.
Status write_source_video(int count, int workers, const FrameSourceFactory& make_source,
                          const VideoOptions& video, const std::string& path,
                          const std::function<void(int encoded, int total)>& progress = {},
                          FrameVideoResult* result = nullptr);

}  // namespace loopscope
