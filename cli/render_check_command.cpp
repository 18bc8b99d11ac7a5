#include "cli/render_check_command.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include <nlohmann/json.hpp>

#include "cli/command_line.h"
#include "cli/exit_code.h"
#include "cli/frame_job.h"
#include "cli/render_command.h"
#include "cli/render_loop_command.h"
#include "render/frames/frame_pngs.h"
#include "render/png/png_io.h"
#include "render/video/video_decoder.h"
#include "sim/base/number_text.h"
#include "sim/base/thread_count.h"

namespace loopscope {

CLI::App* add_render_check_command(CLI::App* render, RenderCheckOptions* o) {
  CLI::App* cmd = render->add_subcommand(
      "check", "Draw the frames of a frame manifest (.frames.json) again and compare them");
  cmd->add_option("manifest", o->manifest, "The manifest beside a render's output")->required();
  cmd->add_option("--diff", o->diff,
                  "Where the first differing frame's PNG goes (default: beside the manifest)");
  cmd->add_option("--threads", o->threads, "Worker threads; 0: one per core")
      ->check(CLI::Range(0, 256));
  return cmd;
}

namespace {

using ojson = nlohmann::ordered_json;

std::string source_field(const std::string& json, const char* key) {
  const ojson j = ojson::parse(json, nullptr, false);
  return j.is_object() && j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : "";
}

// The job the manifest's command and options make, paths resolved from its folder.
Status job_of(const FrameManifest& m, const std::string& dir, FrameJob* job) {
  if (m.command == "render loop") {
    RenderLoopOptions o;
    if (Status s = render_loop_options_from_json(m.options_json, dir, &o); !s.ok()) return s;
    return render_loop_job(o, dir, false, job);
  }
  if (m.command == "render frames" || m.command == "render video") {
    const std::string trace = path_resolved_from(source_field(m.source_json, "trace"), dir);
    if (trace.empty()) return Status::Corrupt("source.trace: must name the trace");
    RenderFramesOptions o;
    bool story = false;
    if (Status s = render_frames_options_from_json(m.options_json, trace, &o, &story); !s.ok()) {
      return s;
    }
    return render_frames_job(o, m.command, story, dir, job);
  }
  return Status::Corrupt("command: \"" + m.command +
                         "\" is not one that writes frames (render frames, video or loop)");
}

// The trace (or run) must be the one the manifest was made from: else every frame differs
// for a reason that is not the renderer's.
Status check_source(const FrameManifest& m, const FrameJob& job, const std::string& path) {
  for (const char* key : {"trace_sha256", "config6_trace_sha256"}) {
    const std::string want = source_field(m.source_json, key);
    const std::string have = source_field(job.source_json, key);
    if (want == have) continue;
    const std::string trace = source_field(m.source_json, "trace");
    return Status::Corrupt(path + ": source." + key + ": " +
                           (trace.empty() ? std::string("the simulation now makes another run")
                                          : "the trace " + trace + " is not the one drawn") +
                           " (SHA-256 " + have + ", the manifest's " + want +
                           "): the frames cannot be compared");
  }
  return Status::Ok();
}

Status check_frame_list(const FrameManifest& m, const FrameJob& job, const std::string& path) {
  if (static_cast<size_t>(job.count()) != m.frames.size() || job.width != m.width ||
      job.height != m.height) {
    return Status::Corrupt(path + ": the options now make " + std::to_string(job.count()) +
                           " frames of " + std::to_string(job.width) + "x" +
                           std::to_string(job.height) + ", the manifest lists " +
                           std::to_string(m.frames.size()) + " of " + std::to_string(m.width) +
                           "x" + std::to_string(m.height));
  }
  for (size_t k = 0; k < m.frames.size(); ++k) {
    if (m.frames[k].t != job.times[k] || m.frames[k].part != job.parts[k]) {
      return Status::Corrupt(path + ": frames[" + std::to_string(k) +
                             "]: the options now draw t = " + shortest_number(job.times[k]) + " (" +
                             job.parts[k] + "), the manifest lists t = " +
                             shortest_number(m.frames[k].t) + " (" + m.frames[k].part + ")");
    }
  }
  return Status::Ok();
}

// The expected pixels of frame `index`: the output's (its PNG, or its MP4's frame decoded).
bool expected_frame(const FrameManifest& m, const std::string& dir, int index, RgbaImage* out) {
  const std::string output = path_resolved_from(m.output, dir);
  if (m.command == "render frames") {
    const std::string png =
        (std::filesystem::path(output) / frame_file_name(index, static_cast<int>(m.frames.size())))
            .string();
    return read_png(png, out).ok();
  }
  bool found = false;
  VideoInfo info;
  const Status s = decode_video(output, &info, [&](int i, const RgbaImage& frame) {
    if (i == index) {
      *out = frame;
      found = true;
    }
  });
  return s.ok() && found;
}

// Expected | actual | difference, side by side: the difference is the expected faded to
// grey with pixels that differ (more than `threshold` in a channel) in red.
RgbaImage difference_panel(const RgbaImage& expected, const RgbaImage& actual, int threshold) {
  const int w = actual.width, h = actual.height;
  RgbaImage out(3 * w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const uint8_t* a = actual.at(x, y);
      const bool have = expected.width == w && expected.height == h;
      const uint8_t* e = have ? expected.at(x, y) : a;
      std::copy(e, e + 4, out.at(x, y));
      std::copy(a, a + 4, out.at(w + x, y));
      int diff = 0;
      for (int c = 0; c < 4; ++c) diff = std::max(diff, std::abs(int{a[c]} - int{e[c]}));
      uint8_t* d = out.at(2 * w + x, y);
      const auto grey = static_cast<uint8_t>(191 + (e[0] + e[1] + e[2]) / 12);
      const bool differs = !have || diff > threshold;
      d[0] = differs ? 255 : grey;
      d[1] = differs ? 0 : grey;
      d[2] = differs ? 0 : grey;
      d[3] = 255;
    }
  }
  return out;
}

std::string diff_path(const RenderCheckOptions& o, int index) {
  if (!o.diff.empty()) return o.diff;
  std::string base = o.manifest;
  if (base.size() > 5 && base.compare(base.size() - 5, 5, ".json") == 0)
    base.resize(base.size() - 5);
  char buf[32];
  std::snprintf(buf, sizeof buf, ".frame_%05d.diff.png", index);
  return base + buf;
}

}  // namespace

int render_check_command(const RenderCheckOptions& o) {
  const auto fail = [](const Status& s) { return report_failure("render check", s); };
  FrameManifest m;
  if (Status s = read_frame_manifest(o.manifest, &m); !s.ok()) return fail(s);
  if (m.loopscope_version != LOOPSCOPE_VERSION) {
    return fail(Status::Corrupt(o.manifest + ": loopscope: made by loopscope " +
                                m.loopscope_version + ", this is loopscope " + LOOPSCOPE_VERSION +
                                ": frames of another version are not compared (render again)"));
  }
  const std::string dir = folder_of(o.manifest);
  FrameJob job;
  if (Status s = job_of(m, dir, &job); !s.ok()) return fail(s.prefixed(o.manifest + ": "));
  if (Status s = check_source(m, job, o.manifest); !s.ok()) return fail(s);
  if (Status s = check_frame_list(m, job, o.manifest); !s.ok()) return fail(s);
  const int workers = threads_or_cores(o.threads);
  int bad = -1;
  RgbaImage actual;
  Sha256Digest got{};
  const Status drawn = render_source_frames(
      job.count(), workers, job.make_source,
      [&](int index, const RgbaImage& image, const Sha256Digest& digest) -> Status {
        if (digest == m.frames[static_cast<size_t>(index)].sha256) return Status::Ok();
        bad = index;
        actual = image;
        got = digest;
        return Status::Corrupt("differs");  // stops the drawing
      });
  if (bad < 0 && !drawn.ok()) return fail(drawn);
  if (bad < 0) {
    std::cout << o.manifest << ": all " << job.count() << " frames match (" << m.command << ", "
              << m.width << "x" << m.height << ")\n";
    return 0;
  }
  const FrameRecord& f = m.frames[static_cast<size_t>(bad)];
  RgbaImage expected;
  const bool have = expected_frame(m, dir, bad, &expected);
  const std::string png = diff_path(o, bad);
  const Status w =
      write_png(difference_panel(expected, actual, m.command == "render frames" ? 0 : 24), png);
  std::cerr << "loopscope render check: " << o.manifest << ": frame " << bad
            << " (t = " << shortest_number(f.t) << " s, " << f.part << ") differs: SHA-256 "
            << sha256_hex(got) << ", the manifest's " << sha256_hex(f.sha256) << "\n";
  if (w.ok()) {
    std::cerr << "  wrote " << png << " (expected | actual | difference"
              << (have ? "" : "; the output's frame could not be read, so expected shows actual")
              << ")\n";
  } else {
    std::cerr << "  " << w.message() << "\n";
  }
  return kExitRuntime;
}

}  // namespace loopscope
