#include "render/frames/frame_source_video.h"

#include <algorithm>
#include <mutex>
#include <string>
#include <vector>

#include "render/frames/ordered_pipeline.h"

namespace loopscope {

Status write_source_video(int count, int workers, const FrameSourceFactory& make_source,
                          const VideoOptions& video, const std::string& path,
                          const std::function<void(int, int)>& progress, FrameVideoResult* result) {
  if (count < 1) return Status::InvalidArgument(path + ": a video needs at least one frame");
  std::unique_ptr<VideoEncoder> encoder;
  if (Status s = VideoEncoder::open(path, video, &encoder); !s.ok()) return s;
  workers = std::clamp(workers, 1, count);
  std::vector<std::unique_ptr<FrameSource>> sources(static_cast<size_t>(workers));
  // Frames in flight reuse a few images (a fresh one a frame costs page faults).
  std::mutex pool_mutex;
  std::vector<std::unique_ptr<RgbaImage>> pool;
  using Frame = std::unique_ptr<RgbaImage>;
  const auto produce = [&](int worker, int index, Frame* frame) -> Status {
    std::unique_ptr<FrameSource>& source = sources[static_cast<size_t>(worker)];
    if (!source) {
      if (Status s = make_source(&source); !s.ok()) return s;
    }
    {
      std::lock_guard lock(pool_mutex);
      if (!pool.empty()) {
        *frame = std::move(pool.back());
        pool.pop_back();
      }
    }
    if (!*frame) *frame = std::make_unique<RgbaImage>();
    return source->render(index, frame->get());
  };
  const auto consume = [&](int index, Frame& frame) -> Status {
    Status s =
        frame->width == video.width && frame->height == video.height
            ? encoder->add_frame(*frame)
            : Status::InvalidArgument(path + ": frame " + std::to_string(index) + " is " +
                                      std::to_string(frame->width) + "x" +
                                      std::to_string(frame->height) + ", not the video's size");
    {
      std::lock_guard lock(pool_mutex);
      pool.push_back(std::move(frame));
    }
    if (s.ok() && progress) progress(index + 1, count);
    return s;
  };
  Status s = run_ordered_pipeline<Frame>(count, workers, 2 * workers, produce, consume);
  // Sources may hold GL contexts: free them before the encoder finishes (on error the
  // encoder's temporary is removed when it goes).
  sources.clear();
  if (s.ok()) s = encoder->finish();
  if (s.ok() && result) {
    result->frames = encoder->frames_written();
    result->codec = encoder->codec_name();
  }
  return s;
}

}  // namespace loopscope
