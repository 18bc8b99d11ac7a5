#include "cli/render_command.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iostream>

#include <nlohmann/json.hpp>

#include "cli/assets.h"
#include "cli/command_line.h"
#include "cli/exit_code.h"
#include "cli/frame_job.h"
#include "cli/progress_line.h"
#include "cli/render_module.h"
#include "render/cairo/cairo_canvas.h"
#include "render/cairo/figure_file.h"
#include "render/draw/font.h"
#include "render/frames/frame_limits.h"
#include "render/frames/frame_pngs.h"
#include "render/frames/frame_sequence.h"
#include "render/frames/frame_source_video.h"
#include "render/frames/frame_video.h"
#include "render/frames/story_video.h"
#include "render/scene/paper_figures.h"
#include "render/scene/story_overlay.h"
#include "render/video/video_encoder.h"
#include "replay/timeline.h"
#include "replay/vehicle_story.h"
#include "sim/base/file_io.h"
#include "sim/base/json_text.h"
#include "sim/base/sha256.h"
#include "sim/base/thread_count.h"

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
  out.frames->add_flag("--overwrite", f->overwrite,
                       "Write into a folder that is not empty: its frame_*.png files are removed "
                       "first, anything else stays");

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
    out.video->add_flag("--plain", v->plain,
                        "With --follow: no story (highlight, captions, cards, subtitles)");
    out.video->add_flag("--colour-all", v->frames.colour_all,
                        "With --follow: the other vehicles in their palette colours");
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

namespace {

// Turns the shared options into a frame sequence for `output`, checked against its limits
// (render/frames/frame_limits.h).
Status frame_sequence_options(const RenderFramesOptions& o, FrameOutput output,
                              FrameSequenceOptions* out) {
  FrameSequenceOptions options;
  if (!parse_frame_size(o.size, &options.frame.width, &options.frame.height)) {
    return Status::InvalidArgument("--size '" + o.size +
                                   "': expected WIDTHxHEIGHT, e.g. 1920x1080");
  }
  if (!parse_time_option(o.to, &options.to_s)) {
    return Status::InvalidArgument("--to '" + o.to + "' is not a number");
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
  if (Status s = check_frame_options(options, output); !s.ok()) return s;
  if (Status s = gl_context_kind_from_environment(&options.gl); !s.ok()) return s;
  *out = options;
  return Status::Ok();
}

// What the frames of `render frames` and `render video` draw from; the FrameJob keeps it.
struct SequenceData {
  Timeline timeline;
  FramePlan plan;
  FontSet fonts;
  FrameSequenceOptions options;
  Sha256Digest trace_sha{};
  bool story = false;  // `render video --follow V` tells V's story
  VehicleStory vehicle_story;
  StoryVideoPlan video;
  std::vector<StoryCue> cues;
};

// The story of the followed vehicle over the plan, its cards and subtitles.
Status make_sequence_story(const RenderFramesOptions& o, SequenceData* d) {
  const int v = d->options.frame.follow;
  if (Status s = read_vehicle_story(o.trace, v, &d->vehicle_story); !s.ok()) return s;
  FrameStoryOptions so;
  so.vehicle = v;
  so.colour_all = o.colour_all;
  so.window_from_s = d->plan.from_s;
  so.window_to_s = d->plan.time(d->plan.count - 1);
  so.flash_s = 0.6 * o.speed;  // 0.6 s of video
  LoopEpisode episode;
  if (loop_episode_during(d->timeline, v, so.window_from_s, so.window_to_s, &episode)) {
    so.episode = &episode;
  }
  auto story =
      std::make_shared<const FrameStory>(make_frame_story(d->timeline, d->vehicle_story, so));
  d->options.frame.story = story;
  d->video = plan_story_video(d->plan, o.fps);
  d->cues = story_cues(d->video, story->captions);
  return Status::Ok();
}

std::string sequence_options_json(const RenderFramesOptions& o, bool story) {
  nlohmann::ordered_json j;
  j["fps"] = o.fps;
  j["speed"] = o.speed;
  j["from_s"] = o.from_s;
  j["to"] = o.to;
  j["size"] = o.size;
  j["backend"] = o.backend;
  j["follow"] = o.follow;
  j["zoom"] = o.zoom;
  j["focus"] = o.focus;
  j["trail_s"] = o.trail_s;
  j["labels"] = o.labels;
  j["no_hud"] = o.no_hud;
  j["story"] = story;
  j["colour_all"] = o.colour_all;
  return json_text(j);
}

FrameSourceFactory story_sequence_sources(const SequenceData& d) {
  return [&d](std::unique_ptr<FrameSource>* out) -> Status {
    std::unique_ptr<SequenceFrameRenderer> r;
    if (Status s = SequenceFrameRenderer::create(d.timeline, d.fonts, d.options, &r); !s.ok()) {
      return s;
    }
    *out = std::make_unique<StoryVideoSource<SequenceFrameRenderer>>(std::move(r), d.video);
    return Status::Ok();
  };
}

void fill_sequence_job(const RenderFramesOptions& o, const SequenceData& d, const std::string& dir,
                       FrameJob* job) {
  job->width = d.options.frame.width;
  job->height = d.options.frame.height;
  job->fps = o.fps;
  const int count = d.story ? d.video.count() : d.plan.count;
  for (int i = 0; i < count; ++i) {
    job->times.push_back(d.story ? d.video.time(i) : d.plan.time(i));
    job->parts.push_back(d.story ? story_part_name(d.video.part(i)) : "frame");
  }
  job->make_source = d.story ? story_sequence_sources(d)
                             : sequence_source_factory(d.timeline, d.fonts, d.options, d.plan);
  nlohmann::ordered_json source;
  source["trace"] = path_relative_to(o.trace, dir);
  source["trace_sha256"] = sha256_hex(d.trace_sha);
  job->source_json = json_text(source);
  job->options_json = sequence_options_json(o, d.story);
}

}  // namespace

Status render_frames_job(const RenderFramesOptions& o, const std::string& command, bool story,
                         const std::string& manifest_dir, FrameJob* job) {
  const FrameOutput output =
      command == "render frames" ? FrameOutput::kImages : FrameOutput::kVideo;
  auto d = std::make_shared<SequenceData>();
  if (Status s = frame_sequence_options(o, output, &d->options); !s.ok()) return s;
  if (Status s = load_trace(o.trace, &d->timeline); !s.ok()) return s;
  if (Status s = plan_frame_sequence(d->timeline, d->options, &d->plan, output); !s.ok()) return s;
  if (Status s = load_fonts(&d->fonts); !s.ok()) return s;
  if (Status s = sha256_file(o.trace, &d->trace_sha); !s.ok()) return s;
  d->story = story && o.follow >= 0;
  if (d->story) {
    if (Status s = make_sequence_story(o, d.get()); !s.ok()) return s;
  }
  job->command = command;
  fill_sequence_job(o, *d, manifest_dir, job);
  job->state = d;
  return Status::Ok();
}

int render_frames_command(const RenderFramesOptions& o) {
  if (Status s = prepare_frame_folder(o.out, o.overwrite); !s.ok()) {
    return fail(
        s.suffixed(" (--overwrite removes the frame_*.png files there and keeps the rest)"));
  }
  FrameJob job;
  if (Status s = render_frames_job(o, "render frames", false, folder_of(o.out), &job); !s.ok()) {
    return fail(s);
  }
  const SequenceData& d = *static_cast<const SequenceData*>(job.state.get());
  ProgressLine progress(!o.quiet);
  FrameDigests digests(job.count());
  const Status s = write_frame_pngs(
      d.timeline, d.fonts, d.options, d.plan, threads_or_cores(o.threads), o.out,
      [&](int done, int total) { progress.update(done, total); }, &digests);
  if (!s.ok()) return fail(s);
  if (Status m = write_job_manifest(job, digests.digests(), o.out); !m.ok()) return fail(m);
  std::cout << "wrote " << d.plan.count << " frames (" << d.options.frame.width << "x"
            << d.options.frame.height << ", " << frame_backend_name(d.options.backend) << ", t "
            << d.plan.from_s << " to " << d.plan.time(d.plan.count - 1) << " s) to " << o.out
            << "\n";
  return 0;
}

int render_video_command(const RenderVideoOptions& v) {
  const RenderFramesOptions& o = v.frames;
  if (Status s = check_video_container(o.out); !s.ok()) return fail(s);
  FrameJob job;
  if (Status s = render_frames_job(o, "render video", !v.plain, folder_of(o.out), &job); !s.ok()) {
    return fail(s);
  }
  const SequenceData& d = *static_cast<const SequenceData*>(job.state.get());
  VideoOptions video;
  video.width = job.width;
  video.height = job.height;
  video.fps = static_cast<int>(o.fps);
  video.crf = v.crf;
  video.preset = v.preset;
  video.codec = v.codec;
  ProgressLine progress(!o.quiet);
  FrameVideoResult result;
  FrameDigests digests(job.count());
  const Status s = write_source_video(
      job.count(), threads_or_cores(o.threads), job.make_source, video, o.out,
      [&](int done, int total) { progress.update(done, total); }, &result, &digests);
  if (!s.ok()) return fail(s);
  std::cout << "wrote " << o.out << ": " << result.frames << " frames, " << d.options.frame.width
            << "x" << d.options.frame.height << " at " << d.options.fps << " fps, " << result.codec
            << " (" << frame_backend_name(d.options.backend) << ", t " << d.plan.from_s << " to "
            << d.plan.time(d.plan.count - 1) << " s)\n";
  if (d.story) {
    if (Status w = write_file(webvtt_path(o.out), webvtt_text(d.video, d.cues)); !w.ok()) {
      return fail(w);
    }
    std::cout << "wrote " << webvtt_path(o.out) << ": " << d.cues.size() << " captions\n";
  }
  if (Status m = write_job_manifest(job, digests.digests(), o.out); !m.ok()) return fail(m);
  std::cout << "wrote " << frame_manifest_path(o.out) << "\n";
  return 0;
}

Status render_frames_options_from_json(const std::string& json, const std::string& trace,
                                       RenderFramesOptions* out, bool* story) {
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(json, nullptr, false);
  RenderFramesOptions o;
  try {
    o.trace = trace;
    o.fps = j.at("fps").get<double>();
    o.speed = j.at("speed").get<double>();
    o.from_s = j.at("from_s").get<double>();
    o.to = j.at("to").get<std::string>();
    o.size = j.at("size").get<std::string>();
    o.backend = j.at("backend").get<std::string>();
    o.follow = j.at("follow").get<int>();
    o.zoom = j.at("zoom").get<double>();
    o.focus = j.at("focus").get<std::vector<int>>();
    o.trail_s = j.at("trail_s").get<double>();
    o.labels = j.at("labels").get<bool>();
    o.no_hud = j.at("no_hud").get<bool>();
    o.colour_all = j.at("colour_all").get<bool>();
    *story = j.at("story").get<bool>();
  } catch (const nlohmann::json::exception& e) {
    return Status::Corrupt(std::string("options: not those of render frames or video (") +
                           e.what() + ")");
  }
  *out = std::move(o);
  return Status::Ok();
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
