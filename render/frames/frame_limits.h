#pragma once
// The limits of a frame request and the one check of it, for every command that draws a
// stretch of a trace: `render frames` (images), `render video` and `render loop` (videos).
// docs/rendering.md ("Limits") lists the same numbers. Requests past them are refused
// before a trace is read or a frame drawn.

#include "render/video/video_encoder.h"
#include "sim/base/status.h"

namespace loopscope {

struct FrameSequenceOptions;

namespace frame_limits {

// A frame: 1 to kMaxSide pixels a side and at most kMaxPixels pixels (an 8192 x 8192
// frame's 67,108,864: about 256 MB as RGBA, drawn by every worker at once).
inline constexpr int kMaxSide = 16384;
inline constexpr long kMaxPixels = 8192L * 8192L;
// A video's frame: also even each way (yuv420p halves the chroma planes) and at most
// kMaxVideoSide a side, and a whole number of frames a second, 1 to kMaxVideoFps: what
// the encoder takes (render/video/video_encoder.h).
inline constexpr int kMaxVideoSide = loopscope::kMaxVideoSide;
inline constexpr int kMaxVideoFps = loopscope::kMaxVideoFps;
// Frames in one sequence (the window's length x fps / speed, plus one).
inline constexpr int kMaxFrames = 10'000'000;

}  // namespace frame_limits

// What the frames become: images (any size within the limits, one frame for an instant)
// or a video (even sizes, whole frame rates, a window of some length).
enum class FrameOutput { kImages, kVideo };

// Checks the request's frame size, fps, speed, zoom and time window against the limits of
// `output`. The window is checked only when both ends are known: a NaN to_s (the run's
// end) is checked by plan_frame_sequence once the trace is read. Errors are
// InvalidArgument and name the render commands' option: "--size 0x0: out of range (1 to
// 16384 pixels a side, at most 67 million pixels)", "--fps must be a whole number from 1
// to 240 for a video", "the time window is empty: --to 5 s is before --from 10 s".
Status check_frame_options(const FrameSequenceOptions& options, FrameOutput output);

// The window [from, to] alone (both known): images need to >= from (one frame for an
// instant), videos to > from.
Status check_frame_window(double from_s, double to_s, FrameOutput output);

// The frame count limit: "the window and --fps/--speed make 10000001 frames: too many (at
// most 10000000; raise --speed or shorten the window)".
Status check_frame_count(double frames);

}  // namespace loopscope
