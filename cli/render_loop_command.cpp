#include "cli/render_loop_command.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <memory>
#include <thread>
#include <vector>

#include "cli/assets.h"
#include "cli/command_line.h"
#include "cli/exit_code.h"
#include "cli/progress_line.h"
#include "cli/render_command.h"
#include "render/draw/font.h"
#include "render/frames/frame_limits.h"
#include "render/frames/frame_sequence.h"
#include "render/frames/frame_source_video.h"
#include "render/frames/frame_video.h"
#include "render/frames/side_by_side.h"
#include "render/video/video_encoder.h"
#include "replay/loop_window.h"
#include "replay/run_timeline.h"
#include "sim/base/number_text.h"
#include "sim/scenario.h"

namespace loopscope {

CLI::App* add_render_loop_command(CLI::App* render, RenderLoopOptions* o) {
  CLI::App* cmd = render->add_subcommand(
      "loop", "Run Config 4, find its clearest routing loop and film it as an MP4");
  cmd->add_option("-o,--out", o->out, "Output file: .mp4 (or .m4v), .mov or .mkv")->required();
  add_scenario_options(cmd, &o->scenario);
  cmd->add_option("--vehicle", o->vehicle, "Film this vehicle's clearest loop")
      ->check(number_range(0, 100000000));
  cmd->add_option("--cycles", o->cycles, "Loop cycles to show (default 2)")
      ->check(number_range(1, 1000000));
  cmd->add_option("--lead", o->lead_s, "Sim seconds before the first encounter (default 5)")
      ->check(number_range(0.0, 1e9));
  cmd->add_option("--tail", o->tail_s, "Sim seconds after the last encounter shown (default 3)")
      ->check(number_range(0.0, 1e9));
  cmd->add_option("--from", o->from, "First frame's sim time (default: the episode's window)");
  cmd->add_option("--to", o->to, "Last sim time (default: the episode's window)");
  cmd->add_flag("--side-by-side", o->side_by_side,
                "Config 4 (left) beside Config 6 (right) on the same draw, in sync");
  cmd->add_option("--size", o->size,
                  "Frame size WIDTHxHEIGHT, even (default 1280x720; 1920x600 side by side)");
  cmd->add_option("--fps", o->fps, "Frames a video second, whole (default 30)");
  cmd->add_option("--speed", o->speed, "Sim seconds a video second (default 5)");
  cmd->add_option("--zoom", o->zoom, "Zoom about the followed vehicle (default 2.5)");
  cmd->add_option("--trail", o->trail_s, "Trail length, sim seconds (default 10; 0: none)")
      ->check(number_range(0.0, 1e9));
  cmd->add_option("--backend", o->backend, "gl (OpenGL via OSMesa) or cairo")
      ->check(CLI::IsMember({"gl", "cairo"}));
  cmd->add_option("--crf", o->crf, "H.264 quality, 0 (lossless) to 51 (default 20)")
      ->check(number_range(0, 51));
  cmd->add_option("--preset", o->preset, "x264 preset (default veryfast)")
      ->check(CLI::IsMember({"ultrafast", "superfast", "veryfast", "faster", "fast", "medium",
                             "slow", "slower", "veryslow"}));
  cmd->add_option("--codec", o->codec, "auto (libx264, else mpeg4), libx264 or mpeg4")
      ->check(CLI::IsMember({"auto", "libx264", "mpeg4"}));
  cmd->add_option("--threads", o->threads, "Frame worker threads; 0: one per core")
      ->check(number_range(0, 256));
  cmd->add_flag("--quiet", o->quiet, "No progress line");
  return cmd;
}

namespace {

int usage_error(const std::string& message) {
  return report_failure("render loop", Status::InvalidArgument(message));
}

int fail(const Status& s) { return report_failure("render loop", s); }

// The shortest text that reads back as the same double: printed times can be fed back
// (`render frames --from`) to draw exactly the same moment.
std::string exact(double v) { return shortest_number(v); }

std::string node_list(const std::vector<int>& nodes) {
  std::string s;
  for (size_t k = 0; k < nodes.size(); ++k) s += (k ? ", " : "") + std::to_string(nodes[k]);
  return s;
}

// Whether `vehicle` loops in `timeline` at some time in [from, to].
bool loops_within(const Timeline& timeline, int vehicle, double from, double to) {
  for (const LoopEpisode& e : find_loops(timeline)) {
    if (e.vehicle == vehicle && e.start_s <= to && e.end_s >= from) return true;
  }
  return false;
}

// Both halves of the side-by-side video, as the encoder's frame source.
class SideBySideSource final : public FrameSource {
 public:
  SideBySideSource(std::unique_ptr<SideBySideRenderer> r, const FramePlan& plan)
      : renderer_(std::move(r)), plan_(plan) {}
  Status render(int index, RgbaImage* out) override {
    return renderer_->render_at(plan_.time(index), out);
  }

 private:
  std::unique_ptr<SideBySideRenderer> renderer_;
  FramePlan plan_;
};

// The frame options the request gives (size, rate, speed, zoom, the window's ends when
// both are given), checked as every render command checks them (frame_limits.h) before
// anything runs. *from and *to are the --from and --to given (untouched when not). 0, or
// the exit code after the message.
int loop_frame_options(const RenderLoopOptions& o, FrameSequenceOptions* options, double* from,
                       double* to) {
  const std::string size = o.size.empty() ? (o.side_by_side ? "1920x600" : "1280x720") : o.size;
  if (!parse_frame_size(size, &options->frame.width, &options->frame.height)) {
    return usage_error("--size '" + size + "': expected WIDTHxHEIGHT, e.g. 1280x720");
  }
  if (!parse_time_option(o.from, from))
    return usage_error("--from '" + o.from + "' is not a number");
  if (!parse_time_option(o.to, to)) return usage_error("--to '" + o.to + "' is not a number");
  options->fps = o.fps;
  options->speed = o.speed;
  options->frame.zoom = o.zoom;
  options->frame.scene.trail_s = o.trail_s;
  // Only a window given whole can be checked now; else once the episode gives its ends.
  options->from_s = o.from.empty() ? 0.0 : *from;
  options->to_s = !o.from.empty() && !o.to.empty() ? *to : std::nan("");
  if (Status s = check_frame_options(*options, FrameOutput::kVideo); !s.ok()) {
    return fail(s);
  }
  parse_frame_backend(o.backend, &options->backend);
  if (Status s = gl_context_kind_from_environment(&options->gl); !s.ok()) {
    return fail(s);
  }
  return 0;
}

// The clip: the clearest loop episode's window (or the one --from/--to override), the
// camera following its vehicle (centred, and in focus: its route and memory drawn), and
// the frames of it. 0, or the exit code after the message.
int plan_loop_clip(const RenderLoopOptions& o, const Timeline& c4, double from, double to,
                   FrameSequenceOptions* options, LoopWindow* window, FramePlan* plan) {
  LoopWindowOptions wo;
  wo.vehicle = o.vehicle;
  wo.cycles = o.cycles;
  wo.lead_s = o.lead_s;
  wo.tail_s = o.tail_s;
  if (Status s = choose_loop_window(c4, wo, window); !s.ok()) {
    return fail(s.suffixed("; nothing written to " + o.out));
  }
  options->from_s = o.from.empty() ? window->from_s : from;
  options->to_s = o.to.empty() ? window->to_s : to;
  options->frame.follow = window->episode.vehicle;
  if (Status s = plan_frame_sequence(c4, *options, plan, FrameOutput::kVideo); !s.ok()) {
    return fail(s);
  }
  return 0;
}

void print_loop_clip(const LoopWindow& window, const FramePlan& plan) {
  const LoopEpisode& ep = window.episode;
  std::cout << "loop: vehicle " << ep.vehicle << " between obstacles " << node_list(ep.obstacles)
            << " (" << ep.cycles << " cycles, " << ep.encounters << " encounters, " << ep.start_s
            << " to " << ep.end_s << " s)\n"
            << "clip: t " << exact(plan.from_s) << " to " << exact(plan.time(plan.count - 1))
            << " s, " << plan.count << " frames, " << window.cycles << " cycles shown\n";
}

VideoOptions loop_video_options(const RenderLoopOptions& o, const FrameSequenceOptions& options) {
  VideoOptions video;
  video.width = options.frame.width;
  video.height = options.frame.height;
  video.fps = static_cast<int>(o.fps);
  video.crf = o.crf;
  video.preset = o.preset;
  video.codec = o.codec;
  // video.threads stays at its default: x264's bytes change with its thread count, and the
  // same request must give the same file whatever --threads (the frame workers) is.
  return video;
}

// Config 4 beside Config 6 on the same draw, captioned, in one video.
Status write_side_by_side(const DrawnScenario& draw, const TraceHeaderInfo& info,
                          const Timeline& c4, const FontSet& fonts,
                          const FrameSequenceOptions& options, const FramePlan& plan, int workers,
                          const VideoOptions& video, const std::string& out,
                          const std::function<void(int, int)>& on_progress,
                          FrameVideoResult* result) {
  Timeline c6;
  if (Status s =
          run_timeline(draw.network, draw.scenario, config_by_id(6), info, "the Config 6 run", &c6);
      !s.ok()) {
    return s;
  }
  const int vehicle = options.frame.follow;
  SideBySideOptions sbs;
  sbs.width = options.frame.width;
  sbs.height = options.frame.height;
  const std::string v = std::to_string(vehicle);
  sbs.left_caption = "Config 4: rerouting without memory \u2014 vehicle " + v + " loops";
  sbs.right_caption =
      "Config 6: shared obstacle memory (OMM) \u2014 " +
      (loops_within(c6, vehicle, plan.from_s, plan.to_s) ? "vehicle " + v + " loops too"
                                                         : std::string("no loop"));
  const auto make = [&](std::unique_ptr<FrameSource>* source) -> Status {
    std::unique_ptr<SideBySideRenderer> r;
    if (Status e = SideBySideRenderer::create(c4, c6, fonts, options, sbs, &r); !e.ok()) return e;
    *source = std::make_unique<SideBySideSource>(std::move(r), plan);
    return Status::Ok();
  };
  return write_source_video(plan.count, workers, make, video, out, on_progress, result);
}

}  // namespace

int render_loop_command(const RenderLoopOptions& o) {
  // Options first: nothing runs on a bad request.
  FrameSequenceOptions options;
  double from = 0.0, to = 0.0;
  if (const int code = loop_frame_options(o, &options, &from, &to); code != 0) return code;
  if (Status s = check_video_container(o.out); !s.ok()) return fail(s);
  if (o.codec != "auto" && !has_video_encoder(o.codec)) {
    return fail(
        Status::NotFound(o.out + ": this FFmpeg has no '" + o.codec + "' encoder" +
                         (o.codec == "libx264" ? " (install libx264, or use --codec mpeg4)" : "")));
  }

  // The draw, as `loopscope run` makes it: the same flags give the same scenario.
  DrawnScenario draw;
  if (Status s = draw_scenario(o.scenario, &draw); !s.ok()) return fail(s);
  const TraceHeaderInfo info = draw.header_info(o.scenario.seed);
  Timeline c4;
  if (Status s =
          run_timeline(draw.network, draw.scenario, config_by_id(4), info, "the Config 4 run", &c4);
      !s.ok()) {
    return fail(s);
  }
  LoopWindow window;
  FramePlan plan;
  if (const int code = plan_loop_clip(o, c4, from, to, &options, &window, &plan); code != 0) {
    return code;
  }
  print_loop_clip(window, plan);

  FontSet fonts;
  if (Status s = load_font_set(asset_dir() + "/fonts", &fonts); !s.ok()) {
    return fail(s);
  }
  const int workers = o.threads > 0
                          ? o.threads
                          : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const VideoOptions video = loop_video_options(o, options);
  ProgressLine progress(!o.quiet);
  const auto on_progress = [&](int done, int total) { progress.update(done, total); };
  FrameVideoResult result;
  const Status s = o.side_by_side ? write_side_by_side(draw, info, c4, fonts, options, plan,
                                                       workers, video, o.out, on_progress, &result)
                                  : write_frame_video(c4, fonts, options, plan, workers, video,
                                                      o.out, on_progress, &result);
  if (!s.ok()) return fail(s);
  std::cout << "wrote " << o.out << ": " << result.frames << " frames, " << video.width << "x"
            << video.height << " at " << video.fps << " fps, " << result.codec << " ("
            << frame_backend_name(options.backend)
            << (o.side_by_side ? ", Config 4 | Config 6" : "") << ")\n";
  return 0;
}

}  // namespace loopscope
