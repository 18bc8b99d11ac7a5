#pragma once
// `loopscope render check MANIFEST`: draws the frames a frame manifest lists
// (render/frames/frame_manifest.h) again, from the trace or the run it names with the options
// it records, and compares each frame's RGBA SHA-256. Exit 0 when every frame matches;
// exit 1 naming the first frame that differs, with that frame's expected | actual | difference
// PNG written beside the manifest (the expected pixels are the output's: the PNG file, or the
// MP4's frame decoded), or when the manifest cannot be used (another loopscope version, a bad
// field, a trace or run that is not the one it was made from). docs/rendering.md, "Frame
// manifests".

#include <string>

#include <CLI/CLI.hpp>

namespace loopscope {

struct RenderCheckOptions {
  std::string manifest;
  std::string diff;  // where the difference PNG goes; empty: beside the manifest
  int threads = 0;   // 0: one per core
};

CLI::App* add_render_check_command(CLI::App* render, RenderCheckOptions* options);
int render_check_command(const RenderCheckOptions& options);

}  // namespace loopscope
