#pragma once
// A frame sequence as numbered PNG files: DIR/frame_00000.png, frame_00001.png, ...
// Frames are drawn on worker threads and written in order on the calling thread; each
// file appears whole or not at all (sim/base/file_io.h), and the bytes are the same
// on any thread count.

#include <functional>
#include <string>
#include <string_view>

#include "render/frames/frame_manifest.h"
#include "render/frames/frame_sequence.h"

namespace loopscope {

// "frame_00042.png": five digits, more when the sequence needs them.
std::string frame_file_name(int index, int count);
// Whether `name` is one of ours: "frame_" then digits then ".png".
bool is_frame_file_name(std::string_view name);

// Makes `dir` ready for a sequence: fine when it is missing or empty. A folder that holds
// anything is refused (an earlier run's frames would mix with these: `frame_%05d.png` would
// encode both), unless `overwrite`, which removes the frame files there and nothing else.
Status prepare_frame_folder(const std::string& dir, bool overwrite);

// Creates `dir` if needed and writes every frame of `plan` there. `progress` (optional)
// is called after each file with the number written so far. Errors name the file.
// `digests` (may be null) gets each frame's RGBA SHA-256 (render/frames/frame_manifest.h).
Status write_frame_pngs(const Timeline& timeline, const FontSet& fonts,
                        const FrameSequenceOptions& options, const FramePlan& plan, int workers,
                        const std::string& dir,
                        const std::function<void(int written, int total)>& progress = {},
                        FrameDigests* digests = nullptr);

}  // namespace loopscope
