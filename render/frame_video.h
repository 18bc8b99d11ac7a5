#pragma once
// A stretch of a trace as an MP4: the frames of render/frame_sequence.h (drawn on worker
// threads) fed in order through the bounded pipeline to render/video_encoder.h. The
// video's frame size and rate are the sequence's; the file appears only when complete.

#include <functional>
#include <string>

#include "render/frame_sequence.h"
#include "render/video_encoder.h"

namespace loopscope {

struct FrameVideoResult {
  int frames = 0;
  std::string codec;  // the encoder used: libx264, or mpeg4 as the fallback
};

// `video` gives the codec, CRF, preset and threads; its size and fps are taken from
// `options`. Errors: odd frame size, a missing codec, an unwritable path, a frame that
// fails to draw; then nothing is left at `path`.
Status write_frame_video(const Timeline& timeline, const FontSet& fonts,
                         const FrameSequenceOptions& options, const FramePlan& plan, int workers,
                         VideoOptions video, const std::string& path,
                         const std::function<void(int encoded, int total)>& progress = {},
                         FrameVideoResult* result = nullptr);

}  // namespace loopscope
