#include "render/frames/frame_source_video.h"

#include <algorithm>
#include <mutex>
#include <string>
#include <vector>

#include "render/frames/ordered_pipeline.h"
#include "render/video/yuv420.h"

namespace loopscope {

namespace {

// What a worker keeps between frames: its source, the image it draws into, and the last
// repeated frame it made (its key, converted planes and digest).
struct Worker {
  std::unique_ptr<FrameSource> source;
  RgbaImage rgba;
  int64_t repeat_key = -1;
  Yuv420Image repeat_yuv;
  Sha256Digest repeat_digest{};
};

Status check_size(const RgbaImage& frame, const VideoOptions& video, int index,
                  const std::string& path) {
  if (frame.width == video.width && frame.height == video.height) return Status::Ok();
  return Status::InvalidArgument(path + ": frame " + std::to_string(index) + " is " +
                                 std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                                 ", not the video's size");
}

class SequenceSource final : public FrameSource {
 public:
  SequenceSource(std::unique_ptr<SequenceFrameRenderer> r, const FramePlan& plan)
      : renderer_(std::move(r)), plan_(plan) {}
  Status render(int index, RgbaImage* out) override { return renderer_->render(plan_, index, out); }

 private:
  std::unique_ptr<SequenceFrameRenderer> renderer_;
  FramePlan plan_;
};

}  // namespace

FrameSourceFactory sequence_source_factory(const Timeline& timeline, const FontSet& fonts,
                                           const FrameSequenceOptions& options,
                                           const FramePlan& plan) {
  return [&timeline, &fonts, options, plan](std::unique_ptr<FrameSource>* out) -> Status {
    std::unique_ptr<SequenceFrameRenderer> r;
    if (Status s = SequenceFrameRenderer::create(timeline, fonts, options, &r); !s.ok()) return s;
    *out = std::make_unique<SequenceSource>(std::move(r), plan);
    return Status::Ok();
  };
}

Status write_source_video(int count, int workers, const FrameSourceFactory& make_source,
                          const VideoOptions& video, const std::string& path,
                          const std::function<void(int, int)>& progress, FrameVideoResult* result,
                          FrameDigests* digests) {
  if (count < 1) return Status::InvalidArgument(path + ": a video needs at least one frame");
  std::unique_ptr<VideoEncoder> encoder;
  if (Status s = VideoEncoder::open(path, video, &encoder); !s.ok()) return s;
  workers = std::clamp(workers, 1, count);
  std::vector<Worker> state(static_cast<size_t>(workers));
  // Workers draw a frame and convert it to yuv420p while the calling thread hands the
  // previous ones to x264. Frames in flight reuse a few buffers (a fresh one a frame costs
  // page faults).
  std::mutex pool_mutex;
  std::vector<std::unique_ptr<Yuv420Image>> pool;
  using Frame = std::unique_ptr<Yuv420Image>;
  const auto produce = [&](int worker, int index, Frame* frame) -> Status {
    Worker& w = state[static_cast<size_t>(worker)];
    if (!w.source) {
      if (Status s = make_source(&w.source); !s.ok()) return s;
    }
    {
      std::lock_guard lock(pool_mutex);
      if (!pool.empty()) {
        *frame = std::move(pool.back());
        pool.pop_back();
      }
    }
    if (!*frame) *frame = std::make_unique<Yuv420Image>();
    const int64_t key = w.source->repeat_key(index);
    if (key >= 0 && key == w.repeat_key) {
      **frame = w.repeat_yuv;
      if (digests) digests->set(index, w.repeat_digest);
      return Status::Ok();
    }
    if (Status s = w.source->render(index, &w.rgba); !s.ok()) return s;
    if (Status s = check_size(w.rgba, video, index, path); !s.ok()) return s;
    rgba_to_yuv420(w.rgba, frame->get());
    const Sha256Digest digest = digests || key >= 0 ? rgba_digest(w.rgba) : Sha256Digest{};
    if (digests) digests->set(index, digest);
    if (key >= 0) {
      w.repeat_key = key;
      w.repeat_yuv = **frame;
      w.repeat_digest = digest;
    }
    return Status::Ok();
  };
  const auto consume = [&](int index, Frame& frame) -> Status {
    const Status s = encoder->add_frame(*frame);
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
  state.clear();
  if (s.ok()) s = encoder->finish();
  if (s.ok() && result) {
    result->frames = encoder->frames_written();
    result->codec = encoder->codec_name();
  }
  return s;
}

Status render_source_frames(
    int count, int workers, const FrameSourceFactory& make_source,
    const std::function<Status(int, const RgbaImage&, const Sha256Digest&)>& consume) {
  if (count < 1) return Status::Ok();
  workers = std::clamp(workers, 1, count);
  std::vector<std::unique_ptr<FrameSource>> sources(static_cast<size_t>(workers));
  struct Drawn {
    std::unique_ptr<RgbaImage> image;
    Sha256Digest digest{};
  };
  std::mutex pool_mutex;
  std::vector<std::unique_ptr<RgbaImage>> pool;
  const auto produce = [&](int worker, int index, Drawn* frame) -> Status {
    std::unique_ptr<FrameSource>& source = sources[static_cast<size_t>(worker)];
    if (!source) {
      if (Status s = make_source(&source); !s.ok()) return s;
    }
    {
      std::lock_guard lock(pool_mutex);
      if (!pool.empty()) {
        frame->image = std::move(pool.back());
        pool.pop_back();
      }
    }
    if (!frame->image) frame->image = std::make_unique<RgbaImage>();
    if (Status s = source->render(index, frame->image.get()); !s.ok()) return s;
    frame->digest = rgba_digest(*frame->image);
    return Status::Ok();
  };
  const auto take = [&](int index, Drawn& frame) -> Status {
    const Status s = consume(index, *frame.image, frame.digest);
    std::lock_guard lock(pool_mutex);
    pool.push_back(std::move(frame.image));
    return s;
  };
  Status s = run_ordered_pipeline<Drawn>(count, workers, 2 * workers, produce, take);
  sources.clear();
  return s;
}

}  // namespace loopscope
