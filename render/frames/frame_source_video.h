#pragma once
// Any numbered frames as an MP4: frame i drawn by a FrameSource on worker threads (one
// source per worker, made on that worker's thread) and converted to yuv420p there, handed to
// render/video/video_encoder.h in order through render/frames/ordered_pipeline.h.
// render/frames/frame_video.h does this for one trace; this is the same for frames composed
// otherwise (render/frames/side_by_side.h, the story videos of render/frames/story_video.h).

#include <functional>
#include <memory>
#include <string>

#include "render/draw/image.h"
#include "render/frames/frame_manifest.h"
#include "render/frames/frame_video.h"
#include "render/video/video_encoder.h"
#include "sim/base/status.h"

namespace loopscope {

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // Frame `index` into *out (reusing its buffer), of the video's size.
  virtual Status render(int index, RgbaImage* out) = 0;
  // Frames with the same key >= 0 are the same pixels (a title card held for 2 s): a worker
  // draws, converts and hashes one of them once and copies it for the others. -1: unique.
  virtual int64_t repeat_key(int /*index*/) const { return -1; }
};

// Makes a worker's source; called on that worker's thread (GL contexts are per thread).
using FrameSourceFactory = std::function<Status(std::unique_ptr<FrameSource>* out)>;

// Frame i of one trace's plan (render/frames/frame_sequence.h) as a source: what `render
// frames` and `render video` draw, for `render check` to draw again.
FrameSourceFactory sequence_source_factory(const Timeline& timeline, const FontSet& fonts,
                                           const FrameSequenceOptions& options,
                                           const FramePlan& plan);

// Encodes frames 0 .. count-1 at `video`'s size and rate. The encoder is opened before any
// frame is drawn, so a missing codec or an unwritable path fails at once; on any error
// nothing is left at `path`. `digests` (may be null) gets each frame's RGBA SHA-256
// (render/frames/frame_manifest.h), computed on the workers.
Status write_source_video(int count, int workers, const FrameSourceFactory& make_source,
                          const VideoOptions& video, const std::string& path,
                          const std::function<void(int encoded, int total)>& progress = {},
                          FrameVideoResult* result = nullptr, FrameDigests* digests = nullptr);

// Draws frames 0 .. count-1 on `workers` threads and calls consume(index, image, digest) on
// the calling thread in order (what `render check` compares). Stops at the first error.
Status render_source_frames(int count, int workers, const FrameSourceFactory& make_source,
                            const std::function<Status(int index, const RgbaImage& image,
                                                       const Sha256Digest& digest)>& consume);

}  // namespace loopscope
