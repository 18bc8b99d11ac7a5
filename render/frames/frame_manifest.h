#pragma once
// <output>.frames.json: what every `render frames`, `render video` and `render loop` drew, so
// a video has a golden test as exact as a PNG's (docs/rendering.md, "Frame manifests"). For
// each frame its index, its sim time, which part of the video it is (title card, clip, end
// card) and the SHA-256 of its RGBA pixels before any encoding; and what made them: the
// command, its options, the trace (path and SHA-256) or the run, the loopscope version.
// `loopscope render check MANIFEST` draws the frames again from that and compares.
//
//   {
//     "format": "loopscope-frames", "version": 1, "loopscope": "0.1.0",
//     "command": "render loop", "output": "loop.mp4",
//     "source": {"trace": "traces/config4.jsonl", "trace_sha256": "..."},
//     "options": {...}, "width": 1280, "height": 720, "fps": 30, "count": 506,
//     "frames": [
//       {"index": 0, "t": 3.1391129813931844, "part": "title", "sha256": "..."},
//       ...
//     ]
//   }

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "render/draw/image.h"
#include "sim/base/sha256.h"
#include "sim/base/status.h"

namespace loopscope {

inline constexpr const char* kFrameManifestFormat = "loopscope-frames";
inline constexpr int kFrameManifestVersion = 1;
// A manifest is read whole: 10 million frames (frame_limits.h) take about 1.1 GB.
inline constexpr int64_t kMaxFrameManifestBytes = int64_t{2} << 30;

struct FrameRecord {
  int index = 0;
  double t = 0.0;    // sim seconds
  std::string part;  // "frame" (a sequence), "title", "clip" or "end" (a story video)
  Sha256Digest sha256{};
  bool operator==(const FrameRecord&) const = default;
};

struct FrameManifest {
  std::string loopscope_version = LOOPSCOPE_VERSION;
  std::string command;       // "render frames", "render video", "render loop"
  std::string output;        // the folder or file written, relative to the manifest's folder
  std::string source_json;   // a JSON object: {"trace", "trace_sha256"} or {"run": ...}
  std::string options_json;  // a JSON object: the options that decide the pixels
  int width = 0, height = 0;
  double fps = 0.0;
  std::vector<FrameRecord> frames;
};

// The manifest of `output` (a file, or a folder with or without its trailing '/'):
// "<output>.frames.json".
std::string frame_manifest_path(const std::string& output);

// The text (one frame a line) and its reading back. Errors name the file and field:
// "loop.mp4.frames.json: frames[3].sha256: not 64 hex digits". A manifest of another format
// version is refused here; of another loopscope version, by the checker (render check).
std::string frame_manifest_json(const FrameManifest& manifest);
Status parse_frame_manifest(std::string_view text, const std::string& name, FrameManifest* out);
Status read_frame_manifest(const std::string& path, FrameManifest* out);
Status write_frame_manifest(const std::string& path, const FrameManifest& manifest);

// The SHA-256 of an image's RGBA bytes, rows top to bottom (what a manifest records).
Sha256Digest rgba_digest(const RgbaImage& image);

// Frame digests gathered from worker threads: each index is set by the one worker that drew
// it, so no lock is needed.
class FrameDigests {
 public:
  explicit FrameDigests(int count) : digests_(static_cast<size_t>(count > 0 ? count : 0)) {}
  void set(int index, const Sha256Digest& digest) { digests_[static_cast<size_t>(index)] = digest; }
  const std::vector<Sha256Digest>& digests() const { return digests_; }

 private:
  std::vector<Sha256Digest> digests_;
};

}  // namespace loopscope
