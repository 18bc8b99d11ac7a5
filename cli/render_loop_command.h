#pragma once
// `loopscope render loop [TRACE] -o OUT.mp4`: runs the scenario under Config 4 in memory (no
// trace file), or reads TRACE, asks replay's loop finder for the clearest loop episode and
// films it, the camera following the looping vehicle, its route and memory drawn. The video
// tells its story (render/scene/story_overlay.h): the vehicle highlighted, captions of its
// events, a timeline strip, title and end cards, and OUT.mp4.vtt with the same captions;
// --plain films the frames without them. With --side-by-side, one video of Config 4 beside
// Config 6 on the same draw, captioned, at the same sim time in every frame. Every video gets
// its frame manifest, OUT.mp4.frames.json. docs/rendering.md has the details.

#include <cstdint>
#include <string>

#include <CLI/CLI.hpp>

#include "cli/scenario_options.h"
#include "sim/base/status.h"

namespace loopscope {

struct RenderLoopOptions {
  std::string trace;  // empty: a fresh run of `scenario`
  std::string out;
  ScenarioOptions scenario;  // the run, drawn as `loopscope run` draws it
  // The episode and its window.
  int vehicle = -1;  // -1: the clearest loop of any vehicle
  int cycles = 2;
  double lead_s = 5.0;
  double tail_s = 3.0;
  std::string from, to;  // override the window's ends (sim seconds); empty: the episode's
  bool side_by_side = false;
  // The video.
  std::string size;  // empty: 1280x720, or 1920x600 side by side
  double fps = 30.0;
  double speed = 5.0;  // sim seconds a video second
  double zoom = 2.5;
  double trail_s = 10.0;
  std::string backend = "gl";
  int crf = 20;
  std::string preset = "veryfast";
  std::string codec = "auto";
  int threads = 0;  // frame workers; 0: one per core
  bool quiet = false;
  bool plain = false;       // no story layer, cards or subtitles: the frames as before
  bool colour_all = false;  // the other vehicles keep their palette colours
};

// Registers `loop` under the `render` subcommand; `options` must outlive the parse.
CLI::App* add_render_loop_command(CLI::App* render, RenderLoopOptions* options);
// 0 on success; 1 on a runtime error (unreadable network, no loop, no GL, a missing codec,
// an unwritable output); 2 on a usage error (a bad option value, an empty window).
int render_loop_command(const RenderLoopOptions& options);

struct FrameJob;
// The frames `render loop` draws for `options`, and what made them (cli/frame_job.h), with
// paths in the manifest relative to `manifest_dir`; `print` says what it chose on stdout.
// Errors as the command's.
Status render_loop_job(const RenderLoopOptions& options, const std::string& manifest_dir,
                       bool print, FrameJob* out);
// The options of a manifest written by `render loop`, its paths resolved from `manifest_dir`.
Status render_loop_options_from_json(const std::string& json, const std::string& manifest_dir,
                                     RenderLoopOptions* out);

}  // namespace loopscope
