#include "render/frames/frame_limits.h"

#include <cmath>
#include <string>

#include "render/frames/frame_sequence.h"
#include "sim/base/number_text.h"

namespace loopscope {

namespace {

std::string seconds(double s) { return shortest_number(s) + " s"; }

Status check_size(int w, int h, FrameOutput output) {
  const std::string size = "--size " + std::to_string(w) + "x" + std::to_string(h);
  if (output == FrameOutput::kImages) {
    if (w < 1 || h < 1 || w > frame_limits::kMaxSide || h > frame_limits::kMaxSide ||
        static_cast<long>(w) * h > frame_limits::kMaxPixels) {
      return Status::InvalidArgument(
          size + ": out of range (1 to " + std::to_string(frame_limits::kMaxSide) +
          " pixels a side, at most " + std::to_string(frame_limits::kMaxPixels / 1000000) +
          " million pixels)");
    }
    return Status::Ok();
  }
  if (w < 2 || h < 2 || w > frame_limits::kMaxVideoSide || h > frame_limits::kMaxVideoSide) {
    return Status::InvalidArgument(size + ": out of range (2 to " +
                                   std::to_string(frame_limits::kMaxVideoSide) +
                                   " pixels a side for a video)");
  }
  if (w % 2 || h % 2) {
    return Status::InvalidArgument(size + ": H.264 in yuv420p needs an even width and height");
  }
  return Status::Ok();
}

Status check_rates(double fps, double speed, FrameOutput output) {
  if (output == FrameOutput::kImages) {
    if (!(fps > 0) || !std::isfinite(fps)) {
      return Status::InvalidArgument("--fps must be a positive number");
    }
  } else if (!(fps >= 1 && fps <= frame_limits::kMaxVideoFps) || fps != std::round(fps)) {
    return Status::InvalidArgument("--fps must be a whole number from 1 to " +
                                   std::to_string(frame_limits::kMaxVideoFps) + " for a video");
  }
  if (!(speed > 0) || !std::isfinite(speed)) {
    return Status::InvalidArgument(
        "--speed must be a positive number (sim seconds a video second)");
  }
  return Status::Ok();
}

}  // namespace

Status check_frame_window(double from, double to, FrameOutput output) {
  if (!std::isfinite(from) || std::isinf(to)) {
    return Status::InvalidArgument("--from and --to must be finite times in seconds");
  }
  if (std::isnan(to)) return Status::Ok();  // the run's end: known once the trace is read
  if (output == FrameOutput::kImages && to < from) {
    return Status::InvalidArgument("the time window is empty: --to " + seconds(to) +
                                   " is before --from " + seconds(from));
  }
  if (output == FrameOutput::kVideo && !(to > from)) {
    return Status::InvalidArgument("the time window is empty (zero length): --to " + seconds(to) +
                                   " is not after --from " + seconds(from));
  }
  return Status::Ok();
}

Status check_frame_options(const FrameSequenceOptions& o, FrameOutput output) {
  if (Status s = check_size(o.frame.width, o.frame.height, output); !s.ok()) return s;
  if (Status s = check_rates(o.fps, o.speed, output); !s.ok()) return s;
  if (!(o.frame.zoom > 0) || !std::isfinite(o.frame.zoom)) {
    return Status::InvalidArgument("--zoom must be a positive number");
  }
  return check_frame_window(o.from_s, o.to_s, output);
}

Status check_frame_count(double frames) {
  if (frames > frame_limits::kMaxFrames) {
    return Status::InvalidArgument("the window and --fps/--speed make " + shortest_number(frames) +
                                   " frames: too many (at most " +
                                   std::to_string(frame_limits::kMaxFrames) +
                                   "; raise --speed or shorten the window)");
  }
  return Status::Ok();
}

}  // namespace loopscope
