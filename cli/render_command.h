#pragma once
// `loopscope render frames TRACE -o DIR`: any stretch of a trace as numbered PNG frames,
// drawn with OpenGL (OSMesa, no display) or Cairo. `loopscope render figure TRACE`: the
// paper's Figure 2 (network, obstacles, trajectories) and Figure 4 (the routing loop in
// six panels) as PNG, PDF or SVG. docs/rendering.md has the details. These commands run in
// the drawing module (cli/render_module.h), as do plot and render loop.

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "sim/base/status.h"

namespace loopscope {

struct RenderFramesOptions {
  std::string trace;
  std::string out;
  bool overwrite = false;  // frames: replace an earlier run's frame files in `out`
  double fps = 30.0;
  double speed = 10.0;  // sim seconds a video second
  double from_s = 0.0;
  std::string to;  // empty: the run's end
  std::string size = "1920x1080";
  std::string backend = "gl";
  int follow = -1;
  double zoom = 0.0;  // 0: 1, or 2.5 when following
  std::vector<int> focus;
  double trail_s = 10.0;
  bool labels = false;
  bool no_hud = false;
  int threads = 0;  // 0: one per core
  bool quiet = false;
  bool colour_all = false;  // render video --follow: the others in their palette colours
};

struct RenderFigureOptions {
  std::string trace;
  int figure = 0;                // 2 or 4
  std::vector<std::string> out;  // one or more of .png, .pdf, .svg
  std::vector<double> times;     // Figure 4: six times
  std::vector<int> vehicles;     // Figure 2: trajectories; Figure 4: one or two highlighted
  double dpi = 200.0;
  bool labels = false;
};

// `render video`: the frames options plus the encoder's.
struct RenderVideoOptions {
  RenderFramesOptions frames;  // frames.out is the .mp4 path
  int crf = 20;
  std::string preset = "veryfast";
  std::string codec = "auto";
  bool plain = false;  // --follow without the story: no highlight, captions, cards, subtitles
};

struct RenderCommand {
  CLI::App* frames = nullptr;
  CLI::App* video = nullptr;
  CLI::App* figure = nullptr;
};

RenderCommand add_render_command(CLI::App& app, RenderFramesOptions* frames,
                                 RenderFigureOptions* figure, RenderVideoOptions* video = nullptr);
// 0 on success, 1 on a runtime error (bad trace, no GL, unwritable output), 2 on a usage
// error (a bad option value).
int render_frames_command(const RenderFramesOptions& options);
int render_figure_command(const RenderFigureOptions& options);
int render_video_command(const RenderVideoOptions& options);

struct FrameJob;
// The frames `render frames` (command "render frames") or `render video` ("render video")
// draw for `options`, and what made them (cli/frame_job.h); `story`: a followed vehicle's
// story video (render/frames/story_video.h). Paths in the manifest are relative to
// `manifest_dir`. Errors as the commands'.
Status render_frames_job(const RenderFramesOptions& options, const std::string& command, bool story,
                         const std::string& manifest_dir, FrameJob* out);
// The options of a manifest those commands wrote, for the trace at `trace`.
Status render_frames_options_from_json(const std::string& json, const std::string& trace,
                                       RenderFramesOptions* out, bool* story);

// "1920x1080" -> 1920, 1080. False on anything else.
bool parse_frame_size(const std::string& text, int* width, int* height);
// A time option (--from, --to) given as text: true and *out untouched when it is empty;
// false if it is not a finite number.
bool parse_time_option(const std::string& text, double* out);

}  // namespace loopscope
