#include "cli/render_command.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iostream>
#include <thread>

#include "cli/assets.h"
#include "cli/command_line.h"
#include "cli/exit_code.h"
#include "cli/progress_line.h"
#include "cli/render_module.h"
#include "render/cairo/cairo_canvas.h"
#include "render/cairo/figure_file.h"
#include "render/draw/font.h"
#include "render/frames/frame_limits.h"
#include "render/frames/frame_pngs.h"
#include "render/frames/frame_sequence.h"
#include "render/frames/frame_video.h"
#include "render/scene/paper_figures.h"
#include "render/video/video_encoder.h"
#include "replay/timeline.h"

namespace loopscope {

namespace {
// The options `render frames` and `render video` share: what stretch of the trace, how drawn.
void add_frame_sequence_options(CLI::App* sub, RenderFramesOptions* f) {
  sub->add_option("trace", f->trace, "Trace file (.jsonl)")->required();
  sub->add_option("--fps", f->fps, "Frames a video second (default 30)");
  sub->add_option("--speed", f->speed, "Sim seconds a video second (default 10)");
  sub->add_option("--from", f->from_s, "First frame's sim time, seconds (default 0)");
  sub->add_option("--to", f->to, "Last sim time, seconds (default: the run's end)");
  sub->add_option("--size", f->size, "Frame size WIDTHxHEIGHT (default 1920x1080)");
  sub->add_option("--backend", f->backend, "gl (OpenGL via OSMesa) or cairo")
      ->check(CLI::IsMember({"gl", "cairo"}));
  sub->add_option("--follow", f->follow, "Keep vehicle V centred (and in focus)")
      ->check(number_range(0, 100000000));
  sub->add_option("--zoom", f->zoom, "Zoom (default 1; 2.5 when following)");
  sub->add_option("--focus", f->focus, "Vehicles whose route and memory are drawn: 3,8")
      ->delimiter(',');
  sub->add_option("--trail", f->trail_s, "Trail length, sim seconds (default 10; 0: none)")
      ->check(number_range(0.0, 1e9));
  sub->add_flag("--labels", f->labels, "Node and vehicle ids");
  sub->add_flag("--no-hud", f->no_hud, "No clock, counters and legend");
  sub->add_option("--threads", f->threads, "Worker threads; 0: one per core")
      ->check(number_range(0, 256));
  sub->add_flag("--quiet", f->quiet, "No progress line");
}
}  // namespace

RenderCommand add_render_command(CLI::App& app, RenderFramesOptions* f, RenderFigureOptions* g,
                                 RenderVideoOptions* v) {
  CLI::App* cmd = app.add_subcommand(kRenderCommand.name, kRenderCommand.description);
  cmd->require_subcommand(1);
  RenderCommand out;

  out.frames = cmd->add_subcommand("frames", "Write frame_00000.png ... of a stretch of a trace");
  add_frame_sequence_options(out.frames, f);
  out.frames->add_option("-o,--out", f->out, "Output directory")->required();

  if (v) {
    out.video = cmd->add_subcommand("video", "Encode a stretch of a trace as an MP4 (H.264)");
    add_frame_sequence_options(out.video, &v->frames);
    out.video->add_option("-o,--out", v->frames.out, "Output file: .mp4 (or .m4v), .mov or .mkv")
        ->required();
    out.video->add_option("--crf", v->crf, "H.264 quality, 0 (lossless) to 51 (default 20)")
        ->check(number_range(0, 51));
    out.video->add_option("--preset", v->preset, "x264 preset (default veryfast)")
        ->check(CLI::IsMember({"ultrafast", "superfast", "veryfast", "faster", "fast", "medium",
                               "slow", "slower", "veryslow"}));
    out.video->add_option("--codec", v->codec, "auto (libx264, else mpeg4), libx264 or mpeg4")
        ->check(CLI::IsMember({"auto", "libx264", "mpeg4"}));
  }

  out.figure = cmd->add_subcommand("figure", "Write the paper's Figure 2 or Figure 4");
  out.figure->add_option("trace", g->trace, "Trace file (.jsonl)")->required();
  out.figure->add_option("--figure", g->figure, "2 (network) or 4 (routing loop)")
      ->required()
      ->check(CLI::IsMember({2, 4}));
  out.figure->add_option("-o,--out", g->out, "Output file(s): .png, .pdf or .svg; repeatable")
      ->required();
  out.figure->add_option("--times", g->times, "Figure 4: the six panels' sim times, t1,...,t6")
      ->delimiter(',');
  out.figure
      ->add_option("--vehicles", g->vehicles,
                   "Figure 2: trajectories to draw; Figure 4: the one or two highlighted")
      ->delimiter(',');
  out.figure->add_option("--dpi", g->dpi, "PNG resolution (default 200)")
      ->check(number_range(10.0, 2400.0));
  out.figure->add_flag("--labels", g->labels, "Figure 2: node ids");
  return out;
}

bool parse_frame_size(const std::string& text, int* width, int* height) {
  const size_t x = text.find('x');
  if (x == std::string::npos) return false;
  const auto number = [](const char* b, const char* e, int* v) {
    const auto [end, ec] = std::from_chars(b, e, *v);
    return ec == std::errc() && end == e && b != e;
  };
  return number(text.data(), text.data() + x, width) &&
         number(text.data() + x + 1, text.data() + text.size(), height);
}

bool parse_time_option(const std::string& text, double* out) {
  if (text.empty()) return true;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), *out);
  return ec == std::errc() && end == text.data() + text.size() && std::isfinite(*out);
}

namespace {

Status load_fonts(FontSet* fonts) { return load_font_set(asset_dir() + "/fonts", fonts); }

Status load_trace(const std::string& path, Timeline* timeline) {
  Status s = Timeline::load(path, timeline);
  if (!s.ok()) return s;
  for (const std::string& w : timeline->warnings()) std::cerr << "warning: " << w << "\n";
  return Status::Ok();
}

int usage_error(const std::string& message) {
  return report_failure("render", Status::InvalidArgument(message));
}

int fail(const Status& s) { return report_failure("render", s); }

}  // namespace

// Turns the shared options into a frame sequence for `output`, checked against its limits
// (render/frames/frame_limits.h); 0, or the exit code after the message.
static int frame_sequence_options(const RenderFramesOptions& o, FrameOutput output,
                                  FrameSequenceOptions* out) {
  FrameSequenceOptions options;
  if (!parse_frame_size(o.size, &options.frame.width, &options.frame.height)) {
    return usage_error("--size '" + o.size + "': expected WIDTHxHEIGHT, e.g. 1920x1080");
  }
  if (!parse_time_option(o.to, &options.to_s)) {
    return usage_error("--to '" + o.to + "' is not a number");
  }
  options.fps = o.fps;
  options.speed = o.speed;
  options.from_s = o.from_s;
  parse_frame_backend(o.backend, &options.backend);
  options.frame.follow = o.follow;
  options.frame.zoom = o.zoom != 0 ? o.zoom : (o.follow >= 0 ? 2.5 : 1.0);
  options.frame.hud = !o.no_hud;
  options.frame.scene.trail_s = o.trail_s;
  options.frame.scene.focus = o.focus;
  options.frame.scene.node_labels = o.labels;
  options.frame.scene.vehicle_labels = o.labels;
  if (Status s = check_frame_options(options, output); !s.ok()) return fail(s);
  if (Status s = gl_context_kind_from_environment(&options.gl); !s.ok()) return fail(s);
  *out = options;
  return 0;
}

// What both commands draw from: the trace, its frame plan, the fonts and the worker count.
struct SequenceInputs {
  Timeline timeline;
  FramePlan plan;
  FontSet fonts;
  int workers = 1;
};

// 0, or the exit code after the message.
static int load_sequence_inputs(const RenderFramesOptions& o, const FrameSequenceOptions& options,
                                FrameOutput output, SequenceInputs* in) {
  if (Status s = load_trace(o.trace, &in->timeline); !s.ok()) return fail(s);
  if (Status s = plan_frame_sequence(in->timeline, options, &in->plan, output); !s.ok()) {
    return fail(s);
  }
  if (Status s = load_fonts(&in->fonts); !s.ok()) return fail(s);
  in->workers = o.threads > 0 ? o.threads
                              : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return 0;
}

int render_frames_command(const RenderFramesOptions& o) {
  FrameSequenceOptions options;
  if (const int rc = frame_sequence_options(o, FrameOutput::kImages, &options); rc != 0) return rc;
  SequenceInputs in;
  if (const int rc = load_sequence_inputs(o, options, FrameOutput::kImages, &in); rc != 0) {
    return rc;
  }
  const Timeline& timeline = in.timeline;
  const FramePlan& plan = in.plan;
  const FontSet& fonts = in.fonts;
  const int workers = in.workers;
  ProgressLine progress(!o.quiet);
  const Status s = write_frame_pngs(timeline, fonts, options, plan, workers, o.out,
                                    [&](int done, int total) { progress.update(done, total); });
  if (!s.ok()) return fail(s);
  std::cout << "wrote " << plan.count << " frames (" << options.frame.width << "x"
            << options.frame.height << ", " << frame_backend_name(options.backend) << ", t "
            << plan.from_s << " to " << plan.time(plan.count - 1) << " s) to " << o.out << "\n";
  return 0;
}

int render_video_command(const RenderVideoOptions& v) {
  const RenderFramesOptions& o = v.frames;
  FrameSequenceOptions options;
  if (const int rc = frame_sequence_options(o, FrameOutput::kVideo, &options); rc != 0) return rc;
  if (Status s = check_video_container(o.out); !s.ok()) return fail(s);
  SequenceInputs in;
  if (const int rc = load_sequence_inputs(o, options, FrameOutput::kVideo, &in); rc != 0) {
    return rc;
  }
  const Timeline& timeline = in.timeline;
  const FramePlan& plan = in.plan;
  const FontSet& fonts = in.fonts;
  const int workers = in.workers;
  VideoOptions video;
  video.crf = v.crf;
  video.preset = v.preset;
  video.codec = v.codec;
  ProgressLine progress(!o.quiet);
  FrameVideoResult result;
  const Status s = write_frame_video(
      timeline, fonts, options, plan, workers, video, o.out,
      [&](int done, int total) { progress.update(done, total); }, &result);
  if (!s.ok()) return fail(s);
  std::cout << "wrote " << o.out << ": " << result.frames << " frames, " << options.frame.width
            << "x" << options.frame.height << " at " << options.fps << " fps, " << result.codec
            << " (" << frame_backend_name(options.backend) << ", t " << plan.from_s << " to "
            << plan.time(plan.count - 1) << " s)\n";
  return 0;
}

int render_figure_command(const RenderFigureOptions& o) {
  for (const std::string& path : o.out) {
    FigureFormat format;
    if (Status s = figure_format_for_path(path, &format); !s.ok()) return fail(s);
  }
  if (o.figure == 2 && !o.times.empty()) return usage_error("--times is for Figure 4 only");
  Timeline timeline;
  if (Status s = load_trace(o.trace, &timeline); !s.ok()) return fail(s);
  FontSet fonts;
  if (Status s = load_fonts(&fonts); !s.ok()) return fail(s);
  DrawList list;
  if (o.figure == 2) {
    Figure2Options options;
    options.vehicles = o.vehicles;
    options.node_labels = o.labels;
    if (Status s = figure2(timeline, fonts, options, &list); !s.ok()) return fail(s);
  } else {
    Figure4Options options;
    options.times = o.times;
    options.vehicles = o.vehicles;
    Figure4Plan plan;
    if (Status s = plan_figure4(timeline, options, &plan); !s.ok()) return fail(s);
    if (Status s = figure4(timeline, fonts, plan, options, &list); !s.ok()) return fail(s);
    std::cout << "Figure 4: vehicle";
    for (int v : plan.vehicles) std::cout << " " << v;
    std::cout << " at t =";
    for (double t : plan.times) std::cout << " " << t;
    std::cout << " s\n";
  }
  CairoCanvas canvas(fonts);
  FigureFileOptions file_options;
  file_options.dpi = o.dpi;
  for (const std::string& path : o.out) {
    if (Status s = write_figure_file(canvas, list, path, file_options); !s.ok()) return fail(s);
    std::cout << "wrote " << path << "\n";
  }
  return 0;
}

}  // namespace loopscope
