#include "render/frames/frame_video.h"

#include <cmath>
#include <memory>
#include <mutex>
#include <vector>

#include "render/frames/ordered_pipeline.h"
#include "render/video/yuv420.h"

namespace loopscope {

namespace {

// What a worker keeps between frames: its renderer (a GL context is ~0.1 s to make) and
// the RGBA image it draws into before converting.
struct Worker {
  std::unique_ptr<SequenceFrameRenderer> renderer;
  RgbaImage rgba;
};

}  // namespace

Status write_frame_video(const Timeline& timeline, const FontSet& fonts,
                         const FrameSequenceOptions& options, const FramePlan& plan, int workers,
                         VideoOptions video, const std::string& path,
                         const std::function<void(int, int)>& progress, FrameVideoResult* result,
                         FrameDigests* digests) {
  video.width = options.frame.width;
  video.height = options.frame.height;
  if (options.fps != std::round(options.fps)) {
    return Status::InvalidArgument(path +
                                   ": a video needs a whole number of frames a second (--fps " +
                                   std::to_string(options.fps) + ")");
  }
  video.fps = static_cast<int>(options.fps);
  std::unique_ptr<VideoEncoder> encoder;
  if (Status s = VideoEncoder::open(path, video, &encoder); !s.ok()) return s;

  // Workers draw a frame and convert it to yuv420p (render/video/yuv420.h) while the calling
  // thread hands the previous ones to x264, which encodes on threads of its own. The
  // converted frames in flight reuse a few buffers: a fresh 3 MB image a frame costs page
  // faults.
  if (workers < 1) workers = 1;
  if (workers > plan.count) workers = std::max(1, plan.count);
  std::vector<Worker> state(static_cast<size_t>(workers));
  std::mutex pool_mutex;
  std::vector<std::unique_ptr<Yuv420Image>> pool;
  using Frame = std::unique_ptr<Yuv420Image>;
  const auto produce = [&](int worker, int index, Frame* frame) -> Status {
    Worker& w = state[static_cast<size_t>(worker)];
    if (!w.renderer) {
      if (Status s = SequenceFrameRenderer::create(timeline, fonts, options, &w.renderer); !s.ok())
        return s;
    }
    if (Status s = w.renderer->render(plan, index, &w.rgba); !s.ok()) return s;
    if (digests) digests->set(index, rgba_digest(w.rgba));
    {
      std::lock_guard lock(pool_mutex);
      if (!pool.empty()) {
        *frame = std::move(pool.back());
        pool.pop_back();
      }
    }
    if (!*frame) *frame = std::make_unique<Yuv420Image>();
    rgba_to_yuv420(w.rgba, frame->get());
    return Status::Ok();
  };
  const auto consume = [&](int index, Frame& frame) -> Status {
    const Status s = encoder->add_frame(*frame);
    {
      std::lock_guard lock(pool_mutex);
      pool.push_back(std::move(frame));
    }
    if (s.ok() && progress) progress(index + 1, plan.count);
    return s;
  };
  Status s = run_ordered_pipeline<Frame>(plan.count, workers, 2 * workers, produce, consume);
  if (s.ok()) s = encoder->finish();  // on error the encoder's temporary is removed
  if (s.ok() && result) {
    result->frames = encoder->frames_written();
    result->codec = encoder->codec_name();
  }
  return s;
}

}  // namespace loopscope
