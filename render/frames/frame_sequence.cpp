#include "render/frames/frame_sequence.h"

#include <cmath>
#include <mutex>
#include <string>
#include <vector>

#include "render/frames/ordered_pipeline.h"
#include "sim/base/number_text.h"

namespace loopscope {

namespace {

std::string seconds(double s) { return shortest_number(s) + " s"; }

// --follow and --focus name vehicles of the trace.
Status check_vehicles(const Timeline& timeline, const FrameOptions& frame) {
  const std::string& path = timeline.path();
  const int n = timeline.vehicle_count();
  if (frame.follow >= n) {
    return Status::NotFound("--follow " + std::to_string(frame.follow) + ": no such vehicle (" +
                            path + " has " + std::to_string(n) + " vehicles, 0 to " +
                            std::to_string(n - 1) + ")");
  }
  for (int v : frame.scene.focus) {
    if (v < 0 || v >= n) {
      return Status::NotFound("--focus " + std::to_string(v) + ": no such vehicle (" + path +
                              " has " + std::to_string(n) + ")");
    }
  }
  return Status::Ok();
}

}  // namespace

Status plan_frame_sequence(const Timeline& timeline, const FrameSequenceOptions& o, FramePlan* out,
                           FrameOutput output) {
  const std::string& path = timeline.path();
  if (timeline.vehicle_count() == 0) {
    return Status::NotFound(path + ": the trace has no vehicles: there is nothing to draw");
  }
  if (Status s = check_frame_options(o, output); !s.ok()) return s;
  if (Status s = check_vehicles(timeline, o.frame); !s.ok()) return s;
  const double end = timeline.end_s();
  const double from = o.from_s;
  const double to = std::isnan(o.to_s) ? end : o.to_s;
  if (from > end) {
    return Status::NotFound("the time window is empty: --from " + seconds(from) +
                            " is after the run's end (" + seconds(end) + " in " + path + ")");
  }
  if (Status s = check_frame_window(from, to, output); !s.ok()) return s;
  out->from_s = from;
  out->to_s = to;
  out->step_s = o.speed / o.fps;
  // Every frame at or before `to` (with a little slack for the rounding of the division).
  const double frames = std::floor((to - from) / out->step_s + 1e-9);
  if (Status s = check_frame_count(frames + 1); !s.ok()) return s;
  out->count = static_cast<int>(frames) + 1;
  return Status::Ok();
}

SequenceFrameRenderer::SequenceFrameRenderer(const Timeline& timeline, const FontSet& fonts,
                                             const FrameSequenceOptions& options)
    : options_(options), builder_(timeline, fonts) {}

SequenceFrameRenderer::~SequenceFrameRenderer() = default;

Status SequenceFrameRenderer::create(const Timeline& timeline, const FontSet& fonts,
                                     const FrameSequenceOptions& options,
                                     std::unique_ptr<SequenceFrameRenderer>* out) {
  std::unique_ptr<SequenceFrameRenderer> r(new SequenceFrameRenderer(timeline, fonts, options));
  if (Status s = FrameRenderer::create(options.backend, fonts, options.gl, &r->renderer_);
      !s.ok()) {
    return s;
  }
  *out = std::move(r);
  return Status::Ok();
}

Status SequenceFrameRenderer::render_at(double t, RgbaImage* out) {
  builder_.build(t, options_.frame, &layers_);
  return renderer_->render(layers_, out);
}

Status SequenceFrameRenderer::render_card(StoryCard card, RgbaImage* out) {
  builder_.build_card(card, options_.frame, &layers_);
  return renderer_->render(layers_, out);
}

Status SequenceFrameRenderer::render(const FramePlan& plan, int index, RgbaImage* out) {
  return render_at(plan.time(index), out);
}

Status render_frame_sequence(const Timeline& timeline, const FontSet& fonts,
                             const FrameSequenceOptions& options, const FramePlan& plan,
                             int workers,
                             const std::function<Status(int, const RgbaImage&)>& consume) {
  if (workers < 1) workers = 1;
  if (workers > plan.count) workers = std::max(1, plan.count);
  // Each worker makes its renderer on its own thread, at its first frame.
  std::vector<std::unique_ptr<SequenceFrameRenderer>> renderers(static_cast<size_t>(workers));
  // Frames in flight reuse a few images: a fresh 8 MB image a frame costs as much in page
  // faults as drawing it.
  std::mutex pool_mutex;
  std::vector<std::unique_ptr<RgbaImage>> pool;
  using Frame = std::unique_ptr<RgbaImage>;
  const auto produce = [&](int worker, int index, Frame* frame) -> Status {
    std::unique_ptr<SequenceFrameRenderer>& r = renderers[static_cast<size_t>(worker)];
    if (!r) {
      if (Status s = SequenceFrameRenderer::create(timeline, fonts, options, &r); !s.ok()) return s;
    }
    {
      std::lock_guard lock(pool_mutex);
      if (!pool.empty()) {
        *frame = std::move(pool.back());
        pool.pop_back();
      }
    }
    if (!*frame) *frame = std::make_unique<RgbaImage>();
    return r->render(plan, index, frame->get());
  };
  const auto take = [&](int index, Frame& frame) -> Status {
    const Status s = consume(index, *frame);
    std::lock_guard lock(pool_mutex);
    pool.push_back(std::move(frame));
    return s;
  };
  return run_ordered_pipeline<Frame>(plan.count, workers, 2 * workers, produce, take);
}

}  // namespace loopscope
