#pragma once
// What a drawing command draws, before anything is written (`render frames`, `render video`,
// `render loop`): the frames (their sim times and parts, and a factory of sources that draw
// them on worker threads) and what made them, for the frame manifest beside the output
// (render/frames/frame_manifest.h). The command writes the frames; `render check` makes the
// same job from a manifest's options and compares (cli/render_check_command.h).

#include <memory>
#include <string>
#include <vector>

#include "render/frames/frame_manifest.h"
#include "render/frames/frame_source_video.h"
#include "sim/base/sha256.h"
#include "sim/base/status.h"
#include "sim/event.h"
#include "sim/metrics.h"

namespace loopscope {

struct FrameJob {
  std::string command;  // "render frames", "render video", "render loop"
  int width = 0, height = 0;
  double fps = 0.0;
  std::vector<double> times;       // per frame
  std::vector<std::string> parts;  // per frame: "frame", "title", "clip", "end"
  FrameSourceFactory make_source;  // refers to `state`
  std::string source_json;         // the trace (path and SHA-256) or the run
  std::string options_json;        // what decides the pixels
  std::shared_ptr<void> state;     // the timelines, fonts and stories the sources draw from
  int count() const { return static_cast<int>(times.size()); }
};

// `path` relative to the folder `dir` (both as given or absolute), for a manifest that
// names files beside it; and back.
std::string path_relative_to(const std::string& path, const std::string& dir);
std::string path_resolved_from(const std::string& path, const std::string& dir);
// The folder a manifest at `manifest_path` is in ("." for a bare name).
std::string folder_of(const std::string& manifest_path);

// Writes <output>.frames.json for `job` drawn with `digests`.
Status write_job_manifest(const FrameJob& job, const std::vector<Sha256Digest>& digests,
                          const std::string& output);

// The SHA-256 of the trace `loopscope run --trace` writes of a run, from its events as they
// happen: the header line first, then on_event for each, then finish with the run's metrics.
class TraceDigest final : public EventSink {
 public:
  explicit TraceDigest(const std::string& header_line);
  void on_event(const Event& e) override;
  Sha256Digest finish(const RunMetrics& metrics);

 private:
  Sha256 hash_;
  std::string line_;
};

}  // namespace loopscope
