#include "cli/render_loop_command.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/assets.h"
#include "cli/command_line.h"
#include "cli/exit_code.h"
#include "cli/frame_job.h"
#include "cli/progress_line.h"
#include "cli/render_command.h"
#include "render/draw/font.h"
#include "render/frames/frame_limits.h"
#include "render/frames/frame_sequence.h"
#include "render/frames/frame_source_video.h"
#include "render/frames/side_by_side.h"
#include "render/frames/story_video.h"
#include "render/png/png_io.h"
#include "render/video/video_encoder.h"
#include "replay/loop_window.h"
#include "replay/run_timeline.h"
#include "replay/vehicle_story.h"
#include "sim/base/file_io.h"
#include "sim/base/json_text.h"
#include "sim/base/number_text.h"
#include "sim/base/thread_count.h"
#include "sim/scenario.h"

namespace loopscope {

CLI::App* add_render_loop_command(CLI::App* render, RenderLoopOptions* o) {
  CLI::App* cmd = render->add_subcommand(
      "loop", "Run Config 4 (or read TRACE), find its clearest routing loop and film it as an MP4");
  cmd->add_option("trace", o->trace, "Film this trace instead of a fresh run (.jsonl)");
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
  cmd->add_flag("--plain", o->plain,
                "No story: no highlight, captions, timeline strip, cards nor subtitles");
  cmd->add_flag("--colour-all", o->colour_all,
                "Draw the other vehicles in their palette colours, not muted grey");
  return cmd;
}

namespace {

using ojson = nlohmann::ordered_json;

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

// One configuration's run of the clip's draw: its timeline, the followed vehicle's story and
// the SHA-256 of its trace.
struct LoopRun {
  Timeline timeline;
  std::unique_ptr<StoryRecorder> stories;  // a fresh run: every vehicle's
  VehicleStory story;
  Sha256Digest trace_sha{};
};

// Everything the frames draw from; the FrameJob keeps it alive for its sources.
struct LoopData {
  DrawnScenario draw;  // a fresh run only
  LoopRun c4, c6;
  FontSet fonts;
  FrameSequenceOptions options;
  LoopWindow window;
  FramePlan plan;
  StoryVideoPlan video;
  SideBySideOptions sbs;
  std::vector<StoryCue> cues;
};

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

// Runs `config` on a draw with a story recorder and a trace digest beside the timeline.
Status run_config(const Network& network, const Scenario& scenario, const Config& config,
                  const TraceHeaderInfo& info, const std::string& name, LoopRun* out) {
  TraceDigest digest(trace_header(network, scenario, config, info));
  out->stories = std::make_unique<StoryRecorder>(static_cast<int>(scenario.vehicles.size()));
  struct Both final : EventSink {
    EventSink* a;
    EventSink* b;
    void on_event(const Event& e) override {
      a->on_event(e);
      b->on_event(e);
    }
  } both;
  both.a = out->stories.get();
  both.b = &digest;
  RunMetrics metrics;
  if (Status s =
          run_timeline(network, scenario, config, info, name, &out->timeline, &metrics, &both);
      !s.ok()) {
    return s;
  }
  out->trace_sha = digest.finish(metrics);
  return Status::Ok();
}

// The frame options the request gives (size, rate, speed, zoom, the window's ends when both
// are given), checked as every render command checks them (frame_limits.h) before anything
// runs. *from and *to are the --from and --to given (untouched when not).
Status loop_frame_options(const RenderLoopOptions& o, FrameSequenceOptions* options, double* from,
                          double* to) {
  const std::string size = o.size.empty() ? (o.side_by_side ? "1920x600" : "1280x720") : o.size;
  if (!parse_frame_size(size, &options->frame.width, &options->frame.height)) {
    return Status::InvalidArgument("--size '" + size + "': expected WIDTHxHEIGHT, e.g. 1280x720");
  }
  if (!parse_time_option(o.from, from)) {
    return Status::InvalidArgument("--from '" + o.from + "' is not a number");
  }
  if (!parse_time_option(o.to, to)) {
    return Status::InvalidArgument("--to '" + o.to + "' is not a number");
  }
  options->fps = o.fps;
  options->speed = o.speed;
  options->frame.zoom = o.zoom;
  options->frame.scene.trail_s = o.trail_s;
  // Only a window given whole can be checked now; else once the episode gives its ends.
  options->from_s = o.from.empty() ? 0.0 : *from;
  options->to_s = !o.from.empty() && !o.to.empty() ? *to : std::nan("");
  if (Status s = check_frame_options(*options, FrameOutput::kVideo); !s.ok()) return s;
  parse_frame_backend(o.backend, &options->backend);
  if (o.codec != "auto" && !has_video_encoder(o.codec)) {
    return Status::NotFound(
        o.out + ": this FFmpeg has no '" + o.codec + "' encoder" +
        (o.codec == "libx264" ? " (install libx264, or use --codec mpeg4)" : ""));
  }
  return gl_context_kind_from_environment(&options->gl);
}

// The Config 4 run (or the trace given): its timeline, every vehicle's story (a fresh run)
// and its trace's SHA-256.
Status load_first_run(const RenderLoopOptions& o, LoopData* d) {
  if (!o.trace.empty()) {
    if (Status s = Timeline::load(o.trace, &d->c4.timeline); !s.ok()) return s;
    for (const std::string& w : d->c4.timeline.warnings()) std::cerr << "warning: " << w << "\n";
    return sha256_file(o.trace, &d->c4.trace_sha);
  }
  // The draw, as `loopscope run` makes it: the same flags give the same scenario.
  if (Status s = draw_scenario(o.scenario, &d->draw); !s.ok()) return s;
  return run_config(d->draw.network, d->draw.scenario, config_by_id(4),
                    d->draw.header_info(d->draw.settings.seed), "the Config 4 run", &d->c4);
}

// The same draw under Config 6: of the flags' draw, or of the trace's header (with its
// clearance, trigger and horizon).
Status run_second(const RenderLoopOptions& o, LoopData* d) {
  if (o.trace.empty()) {
    return run_config(d->draw.network, d->draw.scenario, config_by_id(6),
                      d->draw.header_info(d->draw.settings.seed), "the Config 6 run", &d->c6);
  }
  const TraceHeader& h = d->c4.timeline.header();
  Config c6 = config_by_id(6);
  c6.clearance_s = h.config.clearance_s;
  c6.reroute_after_s = h.config.reroute_after_s;
  c6.horizon_s = h.config.horizon_s;
  TraceHeaderInfo info;
  info.seed = h.seed;
  return run_config(h.network, h.scenario, c6, info, "the Config 6 run of " + o.trace, &d->c6);
}

Status story_of(const RenderLoopOptions& o, LoopRun* run, int vehicle, bool from_trace) {
  if (from_trace) return read_vehicle_story(o.trace, vehicle, &run->story);
  run->story = run->stories->story(vehicle);
  return Status::Ok();
}

// The clip: the clearest loop episode's window (or the one --from/--to override), the camera
// following its vehicle (centred, and in focus: its route and memory drawn), and its frames.
Status plan_loop_clip(const RenderLoopOptions& o, double from, double to, LoopData* d) {
  LoopWindowOptions wo;
  wo.vehicle = o.vehicle;
  wo.cycles = o.cycles;
  wo.lead_s = o.lead_s;
  wo.tail_s = o.tail_s;
  if (Status s = choose_loop_window(d->c4.timeline, wo, &d->window); !s.ok()) {
    return s.suffixed("; nothing written to " + o.out);
  }
  d->options.from_s = o.from.empty() ? d->window.from_s : from;
  d->options.to_s = o.to.empty() ? d->window.to_s : to;
  d->options.frame.follow = d->window.episode.vehicle;
  return plan_frame_sequence(d->c4.timeline, d->options, &d->plan, FrameOutput::kVideo);
}

void print_loop_clip(const LoopWindow& window, const FramePlan& plan) {
  const LoopEpisode& ep = window.episode;
  std::cout << "loop: vehicle " << ep.vehicle << " between obstacles " << node_list(ep.obstacles)
            << " (" << ep.cycles << " cycles, " << ep.encounters << " encounters, " << ep.start_s
            << " to " << ep.end_s << " s)\n"
            << "clip: t " << exact(plan.from_s) << " to " << exact(plan.time(plan.count - 1))
            << " s, " << plan.count << " frames, " << window.cycles << " cycles shown\n";
}

// The side-by-side captions (the band along the top).
void side_by_side_captions(const LoopData& d, SideBySideOptions* sbs) {
  const int vehicle = d.options.frame.follow;
  const std::string v = std::to_string(vehicle);
  const Config& left = d.c4.timeline.header().config;
  sbs->width = d.options.frame.width;
  sbs->height = d.options.frame.height;
  sbs->left_caption = (left.id == 4 ? std::string("Config 4: rerouting without memory")
                                    : "Config " + std::to_string(left.id) + ": " + left.name) +
                      " \u2014 vehicle " + v + " loops";
  sbs->right_caption = "Config 6: shared obstacle memory (OMM) \u2014 " +
                       (loops_within(d.c6.timeline, vehicle, d.plan.from_s, d.plan.to_s)
                            ? "vehicle " + v + " loops too"
                            : std::string("no loop"));
}

std::shared_ptr<const FrameStory> frame_story(const RenderLoopOptions& o, const LoopRun& run,
                                              const LoopData& d, const LoopEpisode* episode) {
  FrameStoryOptions so;
  so.vehicle = d.options.frame.follow;
  so.colour_all = o.colour_all;
  so.window_from_s = d.plan.from_s;
  so.window_to_s = d.plan.time(d.plan.count - 1);
  so.flash_s = 0.6 * o.speed;  // 0.6 s of video
  so.episode = episode;
  return std::make_shared<const FrameStory>(make_frame_story(run.timeline, run.story, so));
}

// The story layers, cards and subtitles of both runs (the second only side by side).
void make_stories(const RenderLoopOptions& o, LoopData* d) {
  d->video = plan_story_video(d->plan, o.fps);
  std::shared_ptr<const FrameStory> left = frame_story(o, d->c4, *d, &d->window.episode);
  if (!o.side_by_side) {
    d->options.frame.story = left;
    d->cues = story_cues(d->video, left->captions);
    return;
  }
  LoopEpisode e6;
  const bool loops6 = loop_episode_during(d->c6.timeline, d->options.frame.follow, d->plan.from_s,
                                          d->plan.to_s, &e6);
  std::shared_ptr<const FrameStory> right = frame_story(o, d->c6, *d, loops6 ? &e6 : nullptr);
  const std::string left_name = "Config " + std::to_string(d->c4.timeline.header().config.id);
  auto l = std::make_shared<FrameStory>(*left);
  auto r = std::make_shared<FrameStory>(*right);
  l->arrival_note = story_saving_text(l->outcome, r->outcome, "Config 6");
  r->arrival_note = story_saving_text(r->outcome, l->outcome, left_name);
  d->sbs.left_story = l;
  d->sbs.right_story = r;
  d->cues = story_cues(d->video, l->captions, left_name + ": ", "position:25% size:48%");
  std::vector<StoryCue> right_cues =
      story_cues(d->video, r->captions, "Config 6: ", "position:75% size:48%");
  d->cues.insert(d->cues.end(), right_cues.begin(), right_cues.end());
}

std::string relative_or_empty(const std::string& path, const std::string& dir) {
  return path.empty() ? "" : path_relative_to(path, dir);
}

std::string loop_options_json(const RenderLoopOptions& o, const std::string& dir) {
  ojson j;
  j["trace"] = relative_or_empty(o.trace, dir);
  j["scenario"] = {{"network", relative_or_empty(o.scenario.network, dir)},
                   {"vehicles", o.scenario.vehicles},
                   {"obstacles", o.scenario.obstacles},
                   {"pattern", o.scenario.pattern},
                   {"seed", o.scenario.seed},
                   {"trial", o.scenario.trial}};
  j["vehicle"] = o.vehicle;
  j["cycles"] = o.cycles;
  j["lead_s"] = o.lead_s;
  j["tail_s"] = o.tail_s;
  j["from"] = o.from;
  j["to"] = o.to;
  j["side_by_side"] = o.side_by_side;
  j["size"] = o.size;
  j["fps"] = o.fps;
  j["speed"] = o.speed;
  j["zoom"] = o.zoom;
  j["trail_s"] = o.trail_s;
  j["backend"] = o.backend;
  j["plain"] = o.plain;
  j["colour_all"] = o.colour_all;
  return json_text(j);
}

std::string loop_source_json(const RenderLoopOptions& o, const LoopData& d,
                             const std::string& dir) {
  ojson j;
  if (!o.trace.empty()) {
    j["trace"] = path_relative_to(o.trace, dir);
  } else {
    j["run"] = "Config 4 of the options' scenario, in memory";
  }
  j["trace_sha256"] = sha256_hex(d.c4.trace_sha);
  if (o.side_by_side) j["config6_trace_sha256"] = sha256_hex(d.c6.trace_sha);
  return json_text(j);
}

// The frame sources: the plain clip, or the story video, of one run or side by side.
FrameSourceFactory loop_sources(const RenderLoopOptions& o, LoopData* d) {
  const LoopData& data = *d;
  if (o.side_by_side) {
    return [&data, story = !o.plain](std::unique_ptr<FrameSource>* out) -> Status {
      std::unique_ptr<SideBySideRenderer> r;
      if (Status s = SideBySideRenderer::create(data.c4.timeline, data.c6.timeline, data.fonts,
                                                data.options, data.sbs, &r);
          !s.ok()) {
        return s;
      }
      if (story) {
        *out = std::make_unique<StoryVideoSource<SideBySideRenderer>>(std::move(r), data.video);
      } else {
        *out = std::make_unique<SideBySideSource>(std::move(r), data.plan);
      }
      return Status::Ok();
    };
  }
  if (o.plain)
    return sequence_source_factory(data.c4.timeline, data.fonts, data.options, data.plan);
  return [&data](std::unique_ptr<FrameSource>* out) -> Status {
    std::unique_ptr<SequenceFrameRenderer> r;
    if (Status s = SequenceFrameRenderer::create(data.c4.timeline, data.fonts, data.options, &r);
        !s.ok()) {
      return s;
    }
    *out = std::make_unique<StoryVideoSource<SequenceFrameRenderer>>(std::move(r), data.video);
    return Status::Ok();
  };
}

void fill_job_frames(const RenderLoopOptions& o, const LoopData& d, FrameJob* job) {
  job->width = d.options.frame.width;
  job->height = d.options.frame.height;
  job->fps = o.fps;
  const int count = o.plain ? d.plan.count : d.video.count();
  for (int i = 0; i < count; ++i) {
    job->times.push_back(o.plain ? d.plan.time(i) : d.video.time(i));
    job->parts.push_back(o.plain ? "frame" : story_part_name(d.video.part(i)));
  }
}

VideoOptions loop_video_options(const RenderLoopOptions& o, const FrameJob& job) {
  VideoOptions video;
  video.width = job.width;
  video.height = job.height;
  video.fps = static_cast<int>(o.fps);
  video.crf = o.crf;
  video.preset = o.preset;
  video.codec = o.codec;
  // video.threads stays at its default: x264's bytes change with its thread count, and the
  // same request must give the same file whatever --threads (the frame workers) is.
  return video;
}

// A telling frame for the report's poster: just after the vehicle first comes back to the
// obstacle its loop started at (the flash and the "2nd time" caption on screen), else the
// clip's middle.
int poster_frame(const RenderLoopOptions& o, const LoopData& d) {
  if (o.plain) return d.plan.count / 2;
  const FrameStory* story =
      d.options.frame.story ? d.options.frame.story.get() : d.sbs.left_story.get();
  if (!story || story->returns_s.empty()) return d.video.card_frames + d.plan.count / 2;
  const int k = d.video.first_frame_at(story->returns_s.front() + 0.25 * story->flash_s);
  return std::min(k, d.video.card_frames + d.plan.count - 1);
}

// <out>.poster.png: one frame of the video, drawn again on this thread.
Status write_poster(const RenderLoopOptions& o, const FrameJob& job) {
  const auto& d = *static_cast<const LoopData*>(job.state.get());
  std::unique_ptr<FrameSource> source;
  if (Status s = job.make_source(&source); !s.ok()) return s;
  RgbaImage image;
  if (Status s = source->render(poster_frame(o, d), &image); !s.ok()) return s;
  return write_png(image, o.out + ".poster.png");
}

}  // namespace

Status render_loop_job(const RenderLoopOptions& o, const std::string& manifest_dir, bool print,
                       FrameJob* job) {
  auto d = std::make_shared<LoopData>();
  double from = 0.0, to = 0.0;
  if (Status s = loop_frame_options(o, &d->options, &from, &to); !s.ok()) return s;
  if (Status s = load_first_run(o, d.get()); !s.ok()) return s;
  if (Status s = plan_loop_clip(o, from, to, d.get()); !s.ok()) return s;
  if (print) print_loop_clip(d->window, d->plan);
  const int vehicle = d->options.frame.follow;
  if (Status s = story_of(o, &d->c4, vehicle, !o.trace.empty()); !s.ok()) return s;
  if (o.side_by_side) {
    if (Status s = run_second(o, d.get()); !s.ok()) return s;
    d->c6.story = d->c6.stories->story(vehicle);
    side_by_side_captions(*d, &d->sbs);
  }
  if (!o.plain) make_stories(o, d.get());
  if (Status s = load_font_set(asset_dir() + "/fonts", &d->fonts); !s.ok()) return s;
  job->command = "render loop";
  fill_job_frames(o, *d, job);
  job->make_source = loop_sources(o, d.get());
  job->options_json = loop_options_json(o, manifest_dir);
  job->source_json = loop_source_json(o, *d, manifest_dir);
  job->state = d;
  return Status::Ok();
}

int render_loop_command(const RenderLoopOptions& o) {
  const auto fail = [](const Status& s) { return report_failure("render loop", s); };
  if (Status s = check_video_container(o.out); !s.ok()) return fail(s);
  if (!o.trace.empty() &&
      (o.scenario.network != "" || o.scenario.vehicles != 55 || o.scenario.obstacles != 20 ||
       o.scenario.pattern != "left-right" || o.scenario.seed != 1 || o.scenario.trial != 0)) {
    return fail(Status::InvalidArgument(
        "a trace has its own draw: --network, --vehicles, --obstacles, --pattern, --seed and "
        "--trial are for a fresh run"));
  }
  FrameJob job;
  if (Status s = render_loop_job(o, folder_of(o.out), true, &job); !s.ok()) return fail(s);
  const int workers = threads_or_cores(o.threads);
  const VideoOptions video = loop_video_options(o, job);
  ProgressLine progress(!o.quiet);
  const auto on_progress = [&](int done, int total) { progress.update(done, total); };
  FrameVideoResult result;
  FrameDigests digests(job.count());
  if (Status s = write_source_video(job.count(), workers, job.make_source, video, o.out,
                                    on_progress, &result, &digests);
      !s.ok()) {
    return fail(s);
  }
  const auto& d = *static_cast<const LoopData*>(job.state.get());
  std::cout << "wrote " << o.out << ": " << result.frames << " frames, " << video.width << "x"
            << video.height << " at " << video.fps << " fps, " << result.codec << " ("
            << frame_backend_name(d.options.backend)
            << (o.side_by_side ? ", Config 4 | Config 6" : "") << ")\n";
  if (!o.plain) {  // the story's captions as subtitles
    if (Status s = write_file(webvtt_path(o.out), webvtt_text(d.video, d.cues)); !s.ok()) {
      return fail(s);
    }
    std::cout << "wrote " << webvtt_path(o.out) << ": " << d.cues.size() << " captions\n";
  }
  if (Status s = write_job_manifest(job, digests.digests(), o.out); !s.ok()) return fail(s);
  std::cout << "wrote " << frame_manifest_path(o.out) << "\n";
  if (Status s = write_poster(o, job); !s.ok()) return fail(s);
  std::cout << "wrote " << o.out << ".poster.png\n";
  return 0;
}

Status render_loop_options_from_json(const std::string& json, const std::string& dir,
                                     RenderLoopOptions* out) {
  const ojson j = ojson::parse(json, nullptr, false);
  RenderLoopOptions o;
  try {
    o.trace = path_resolved_from(j.at("trace").get<std::string>(), dir);
    const ojson& s = j.at("scenario");
    o.scenario.network = path_resolved_from(s.at("network").get<std::string>(), dir);
    o.scenario.vehicles = s.at("vehicles").get<int>();
    o.scenario.obstacles = s.at("obstacles").get<int>();
    o.scenario.pattern = s.at("pattern").get<std::string>();
    o.scenario.seed = s.at("seed").get<uint64_t>();
    o.scenario.trial = s.at("trial").get<int>();
    o.vehicle = j.at("vehicle").get<int>();
    o.cycles = j.at("cycles").get<int>();
    o.lead_s = j.at("lead_s").get<double>();
    o.tail_s = j.at("tail_s").get<double>();
    o.from = j.at("from").get<std::string>();
    o.to = j.at("to").get<std::string>();
    o.side_by_side = j.at("side_by_side").get<bool>();
    o.size = j.at("size").get<std::string>();
    o.fps = j.at("fps").get<double>();
    o.speed = j.at("speed").get<double>();
    o.zoom = j.at("zoom").get<double>();
    o.trail_s = j.at("trail_s").get<double>();
    o.backend = j.at("backend").get<std::string>();
    o.plain = j.at("plain").get<bool>();
    o.colour_all = j.at("colour_all").get<bool>();
  } catch (const nlohmann::json::exception& e) {
    return Status::Corrupt(std::string("options: not those of render loop (") + e.what() + ")");
  }
  o.out = (std::filesystem::path(dir) / "check.mp4").string();
  *out = std::move(o);
  return Status::Ok();
}

}  // namespace loopscope
