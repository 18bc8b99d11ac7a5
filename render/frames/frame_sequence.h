#pragma once
// A frame sequence: the frames of a stretch of a trace at a frame rate and a playback
// speed, each drawn by render_sequence_frame into an RgbaImage. Frames are drawn on worker
// threads and handed out in order (render/frames/ordered_pipeline.h), so whatever consumes them
// (PNG files here, the video encoder next) sees frame 0, 1, 2, ... and the same pixels on
// any thread count.

#include <functional>
#include <limits>
#include <memory>

#include "render/draw/image.h"
#include "render/frames/frame.h"
#include "render/frames/frame_limits.h"
#include "render/frames/frame_renderer.h"
#include "replay/timeline.h"
#include "sim/base/status.h"

namespace loopscope {

struct FrameSequenceOptions {
  double fps = 30.0;    // frames a video second
  double speed = 10.0;  // sim seconds a video second
  double from_s = 0.0;
  double to_s = std::numeric_limits<double>::quiet_NaN();  // NaN: when the run ended
  FrameOptions frame;                                      // size, trails, focus, follow, zoom, HUD
  FrameBackend backend = FrameBackend::kGl;
  GlContextKind gl = GlContextKind::kOsMesa;
};

// Which moments the frames show: frame i is at from_s + i * step_s (computed, never
// accumulated, so it is the same on every thread).
struct FramePlan {
  int count = 0;
  double from_s = 0.0, to_s = 0.0;
  double step_s = 0.0;  // speed / fps
  double time(int index) const { return from_s + step_s * index; }
};

// Checks `options` against the limits of `output` (render/frames/frame_limits.h) and the
// trace, and plans the frames. Errors name the option or the trace: a trace with no
// vehicles, a request past the limits, --follow or --focus naming no vehicle, an empty
// window (to before from, or from after the run's end), too many frames.
Status plan_frame_sequence(const Timeline& timeline, const FrameSequenceOptions& options,
                           FramePlan* out, FrameOutput output = FrameOutput::kImages);

// Draws frames of one sequence: a frame builder and a renderer (GL context or Cairo
// canvas). Make one per thread, on that thread.
class SequenceFrameRenderer {
 public:
  static Status create(const Timeline& timeline, const FontSet& fonts,
                       const FrameSequenceOptions& options,
                       std::unique_ptr<SequenceFrameRenderer>* out);
  ~SequenceFrameRenderer();

  // Frame `index` of `plan` into *out.
  Status render(const FramePlan& plan, int index, RgbaImage* out);
  // The frame at sim time t into *out.
  Status render_at(double t, RgbaImage* out);
  // A title or end card of the story into *out. REQUIRES: options.frame.story.
  Status render_card(StoryCard card, RgbaImage* out);
  const FrameBuilder& builder() const { return builder_; }

 private:
  SequenceFrameRenderer(const Timeline& timeline, const FontSet& fonts,
                        const FrameSequenceOptions& options);
  FrameSequenceOptions options_;
  FrameBuilder builder_;
  FrameLayers layers_;
  std::unique_ptr<FrameRenderer> renderer_;
};

// Draws every frame of `plan` on `workers` threads (one renderer each) and calls
// consume(index, image) on the calling thread for index 0, 1, 2, ... in order. Stops at
// the first error, of drawing or of `consume`, and returns it.
Status render_frame_sequence(
    const Timeline& timeline, const FontSet& fonts, const FrameSequenceOptions& options,
    const FramePlan& plan, int workers,
    const std::function<Status(int index, const RgbaImage& image)>& consume);

}  // namespace loopscope
