#pragma once
// A stretch of a trace as an MP4: the frames of render/frames/frame_sequence.h, drawn and
// converted to yuv420p (render/video/yuv420.h) on worker threads, fed in order through the
// bounded pipeline (render/frames/ordered_pipeline.h) to render/video/video_encoder.h, whose x264
// runs threads of its own. The video's frame size and rate are the sequence's; the file appears
// only when complete. The bytes depend on the frames and `video` (its `threads` included), not on
// `workers`.

#include <functional>
#include <string>

#include "render/frames/frame_manifest.h"
#include "render/frames/frame_sequence.h"
#include "render/video/video_encoder.h"

namespace loopscope {

struct FrameVideoResult {
  int frames = 0;
  std::string codec;  // the encoder used: libx264, or mpeg4 as the fallback
};

// `video` gives the codec, CRF, preset and threads; its size and fps are taken from
// `options`. Errors: odd frame size, a missing codec, an unwritable path, a frame that
// fails to draw; then nothing is left at `path`. `digests` (may be null) gets each frame's
// RGBA SHA-256 (render/frames/frame_manifest.h), computed on the workers.
Status write_frame_video(const Timeline& timeline, const FontSet& fonts,
                         const FrameSequenceOptions& options, const FramePlan& plan, int workers,
                         VideoOptions video, const std::string& path,
                         const std::function<void(int encoded, int total)>& progress = {},
                         FrameVideoResult* result = nullptr, FrameDigests* digests = nullptr);

}  // namespace loopscope
