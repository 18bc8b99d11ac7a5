// Frames at city scale (issue 14): a generated 174 x 174 grid (30,276 nodes, 60,204 roads;
// `loopscope network generate --grid 174x174`)
// with 10,000 vehicles (random trips, 100 obstacles, Config 4, seed 1), drawn at 1920x1080
// on the GL path as `render frames` draws them (trails of 10 s, HUD, 30 fps x 10), from
// t = 20 s (every vehicle on the road). Reports frames a second for a frame ready as RGBA
// (docs/rendering.md: the frame pipeline's product; PNG and video encoding are separate
// stages, measured apart), on one thread and through the pipeline on two workers, and
// where the time of a frame goes, stage by stage, on one thread.
// A plain program, never a test: no timing is asserted anywhere.
//
//   build/bench/city_frames_bench [--frames N] [--trace PATH] [--trail S] [--backend gl|cairo]
//                                 [--png PATH]
//
// --trace keeps the simulated trace at PATH (made once, ~30 s, then reused: the same
// options give the same file). --png writes frame 0 (GL, from the stage rows) to look at.
// LP_NUM_THREADS is llvmpipe's thread count.

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <memory>
#include <string>

#include "bench/bench_clock.h"
#include "bench/bench_network.h"
#include "render/cairo/cairo_canvas.h"
#include "render/frames/composite.h"
#include "render/frames/frame.h"
#include "render/frames/frame_sequence.h"
#include "render/gl/gl_batch.h"
#include "render/gl/gl_rasterizer.h"
#include "render/png/png_io.h"
#include "render/scene/scene.h"
#include "sim/config.h"
#include "sim/engine.h"
#include "sim/io/trace_writer.h"
#include "sim/scenario.h"

namespace loopscope {
namespace {

using Clock = BenchClock;

double cpu_ms() { return process_cpu_ms(); }

struct Args {
  int frames = 60;
  std::string trace;  // empty: a temporary file
  FrameBackend backend = FrameBackend::kGl;
  double trail_s = 10.0;  // render frames' default
  std::string png;        // non-empty: frame 0 is written there too, to look at
};

constexpr int kGridSide = 174;
constexpr int kVehicles = 10000;
constexpr double kFromS = 20.0;

Status write_city_trace(const std::string& path) {
  ScenarioSpec spec;
  spec.vehicles = kVehicles;
  spec.obstacles = 100;
  spec.pattern = Pattern::kRandom;
  return write_bench_trace(path, bench_grid_network(kGridSide, kGridSide), spec, 4);
}

void row(const char* what, double wall_ms, double cpu, int n) {
  std::printf("%-34s %9.2f ms/frame %7.2f frames/s %9.2f cpu ms/frame\n", what, wall_ms / n,
              1000.0 * n / wall_ms, cpu / n);
}

// Whole frames as RGBA, on this thread with one renderer, and through the pipeline.
Status whole_frame_rows(const Timeline& timeline, const FontSet& fonts,
                        const FrameSequenceOptions& o, const FramePlan& plan) {
  std::unique_ptr<SequenceFrameRenderer> r;
  if (Status c = SequenceFrameRenderer::create(timeline, fonts, o, &r); !c.ok()) return c;
  RgbaImage image;
  if (Status w = r->render(plan, 0, &image); !w.ok()) return w;  // warm: shaders, glyphs
  double cpu = cpu_ms();
  auto start = Clock::now();
  for (int i = 0; i < plan.count; ++i) (void)r->render(plan, i, &image);
  row("RGBA frame, 1 thread", ms_since(start), cpu_ms() - cpu, plan.count);
  for (int workers : {1, 2}) {
    cpu = cpu_ms();
    start = Clock::now();
    Status s = render_frame_sequence(timeline, fonts, o, plan, workers,
                                     [](int, const RgbaImage&) { return Status::Ok(); });
    if (!s.ok()) return s;
    row(workers == 1 ? "RGBA frame, pipeline 1 worker" : "RGBA frame, pipeline 2 workers",
        ms_since(start), cpu_ms() - cpu, plan.count);
  }
  return Status::Ok();
}

// Stage by stage on this thread, as FrameRenderer's GL path runs them: the base (roads,
// cleared obstacles, nodes) is drawn when it changes (and kept from its second frame on),
// every frame starts from its pixels.
struct Stages {
  double scene = 0, layers = 0, batch = 0, gl = 0, text = 0, png = 0;
  int bases = 0;
};

// Draws frame `layers` as FrameRenderer does, timing each stage into *f.
Status stage_frame(const FrameLayers& layers, GlRasterizer& gl, CairoCanvas& canvas,
                   std::shared_ptr<const DrawList> kept[2], GlBatch* batch, RgbaImage* image,
                   Stages* f) {
  auto start = Clock::now();
  build_gl_batch(layers.shapes, 1.0, batch);  // again inside rasterize_over_base: timed apart
  f->batch = ms_since(start);
  start = Clock::now();
  if (layers.base != kept[0]) {  // kept[0]: the base kept, kept[1]: the last frame's
    const bool keep = layers.base == kept[1];
    if (Status s = gl.draw_base(*layers.base, 1.0, keep); !s.ok()) return s;
    if (keep) kept[0] = layers.base;
    ++f->bases;
  }
  kept[1] = layers.base;
  if (Status s = gl.rasterize_over_base(layers.shapes, 1.0, image); !s.ok()) return s;
  f->gl = ms_since(start) - f->batch;
  start = Clock::now();
  canvas.rasterize(layers.text, 1.0);
  composite_over(canvas.pixels(), image);
  f->text = ms_since(start);
  return Status::Ok();
}

Status stage_rows(const Timeline& timeline, const FontSet& fonts, const FrameSequenceOptions& o,
                  const FramePlan& plan, const std::string& dir, const std::string& png) {
  std::unique_ptr<GlContext> context;
  std::unique_ptr<GlRasterizer> gl;
  if (Status s = create_gl_context(o.gl, &context); !s.ok()) return s;
  if (Status s = GlRasterizer::create(*context, &gl); !s.ok()) return s;
  CairoCanvas canvas(fonts);
  SceneBuilder scenes(timeline);
  Scene scene;
  FrameBuilder builder(timeline, fonts);
  FrameLayers layers;
  std::shared_ptr<const DrawList> kept[2];
  GlBatch batch;
  RgbaImage image;
  Stages ms;
  for (int i = -1; i < plan.count; ++i) {  // frame -1 warms up and is not counted
    const double t = plan.time(std::max(i, 0));
    Stages f;
    auto start = Clock::now();
    scenes.build(t, o.frame.scene, &scene);
    f.scene = ms_since(start);
    start = Clock::now();
    builder.build(t, o.frame, &layers);  // the scene again, then the draw lists
    f.layers = ms_since(start) - f.scene;
    if (Status s = stage_frame(layers, *gl, canvas, kept, &batch, &image, &f); !s.ok()) return s;
    start = Clock::now();
    if (Status s = write_png(image, dir + "/frame.png", 1); !s.ok()) return s;
    f.png = ms_since(start);
    if (i < 0) continue;
    ms.scene += f.scene, ms.layers += f.layers, ms.batch += f.batch, ms.gl += f.gl;
    ms.text += f.text, ms.png += f.png, ms.bases += f.bases;
    if (i == 0 && !png.empty()) {
      if (Status w = write_png(image, png, 1); !w.ok()) return w;
    }
    if (i == 0) {
      std::printf(
          "frame 0: base %zu shapes; over it %zu shapes, %zu GL vertices (%.1f MB) in %zu draw "
          "calls, %zu text shapes\n",
          layers.base->commands.size(), layers.shapes.commands.size(), batch.vertices.size(),
          static_cast<double>(batch.vertices.size() * sizeof(GlVertex)) / 1e6, batch.ranges.size(),
          layers.text.commands.size());
      // Which shapes the vertices draw (gl_batch.h's kinds).
      size_t by_kind[5] = {0, 0, 0, 0, 0};
      for (const GlVertex& v : batch.vertices) ++by_kind[static_cast<size_t>(v.kind) % 5];
      std::printf(
          "frame 0 vertices by kind: fills %zu, butt segments %zu, round segments %zu, "
          "circles %zu, strips %zu\n",
          by_kind[0], by_kind[1], by_kind[2], by_kind[3], by_kind[4]);
    }
  }
  const double n = plan.count;
  std::printf(
      "stages, ms a frame (1 thread): scene %.2f, draw lists %.2f, GL batch %.2f, "
      "GL base + upload + draw + readback %.2f, text + composite %.2f | PNG (level 1) "
      "%.2f; the base drawn %d times in %d frames\n",
      ms.scene / n, ms.layers / n, ms.batch / n, ms.gl / n, ms.text / n, ms.png / n, ms.bases,
      plan.count);
  return Status::Ok();
}

bool parse_args(int argc, char** argv, Args* a) {
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i], value = argv[i + 1];
    if (flag == "--frames") {
      a->frames = std::atoi(value.c_str());
    } else if (flag == "--trace") {
      a->trace = value;
    } else if (flag == "--trail") {
      a->trail_s = std::atof(value.c_str());
    } else if (flag == "--png") {
      a->png = value;
    } else if (flag == "--backend") {
      if (!parse_frame_backend(value, &a->backend)) return false;
    } else {
      return false;
    }
  }
  return a->frames > 0 && argc % 2 == 1;
}

int fail(const Status& s) {
  std::fprintf(stderr, "city_frames_bench: %s\n", s.message().c_str());
  return 1;
}

int run(const Args& args) {
  const std::string dir = "/tmp/loopscope_city_frames_bench_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  const std::string trace = args.trace.empty() ? dir + "/city.jsonl.gz" : args.trace;
  Status s;
  if (!std::filesystem::exists(trace)) {
    const auto start = Clock::now();
    s = write_city_trace(trace);
    if (!s.ok()) return fail(s);
    std::printf("simulated the trace in %.1f s: %s\n", ms_since(start) / 1e3, trace.c_str());
  }
  Timeline timeline;
  FontSet fonts;
  s = Timeline::load(trace, &timeline);
  if (s.ok()) s = load_font_set(std::string(LOOPSCOPE_ASSET_DIR) + "/fonts", &fonts);
  FrameSequenceOptions o;
  o.backend = args.backend;
  o.from_s = kFromS;
  o.frame.scene.trail_s = args.trail_s;
  FramePlan plan;
  if (s.ok()) s = plan_frame_sequence(timeline, o, &plan);
  if (!s.ok()) return fail(s);
  plan.count = std::min(plan.count, args.frames);
  const char* lp = std::getenv("LP_NUM_THREADS");
  std::printf(
      "grid %dx%d (%d nodes), %d vehicles, Config 4, 1920x1080, %s, trails %g s, %d "
      "frames from t = %.0f s at 30 fps x 10 (LP_NUM_THREADS=%s)\n",
      kGridSide, kGridSide, timeline.header().network.node_count(), timeline.vehicle_count(),
      frame_backend_name(o.backend), args.trail_s, plan.count, kFromS, lp ? lp : "unset");
  s = whole_frame_rows(timeline, fonts, o, plan);
  if (s.ok() && o.backend == FrameBackend::kGl)
    s = stage_rows(timeline, fonts, o, plan, dir, args.png);
  std::filesystem::remove_all(dir);
  return s.ok() ? 0 : fail(s);
}

}  // namespace
}  // namespace loopscope

int main(int argc, char** argv) {
  loopscope::Args args;
  if (!loopscope::parse_args(argc, argv, &args)) {
    std::fprintf(stderr,
                 "usage: city_frames_bench [--frames N] [--trace PATH] [--trail S] "
                 "[--backend gl|cairo] [--png PATH]\n");
    return 2;
  }
  return loopscope::run(args);
}
