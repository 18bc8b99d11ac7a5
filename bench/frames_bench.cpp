// Milliseconds a 1920x1080 frame of the default network with 55 vehicles (Config 4, seed 1:
// the busiest configuration), for each backend, without and with PNG encoding, on one
// thread and through the frame pipeline on two. A program of its own, never a test: no
// timing is asserted anywhere.
//
//   build/render/frames_bench [frames]      (LP_NUM_THREADS is llvmpipe's thread count)
//

#include <unistd.h>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <string>

#include "bench/bench_network.h"
#include "render/frames/frame_pngs.h"
#include "render/frames/frame_sequence.h"
#include "render/png/png_io.h"

namespace loopscope {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// CPU time of the whole process (every thread, llvmpipe's included): what a frame costs
// when other programs share the machine and wall time says little.
double cpu_ms() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) / 1e6;
}

int run(int frames) {
  const std::string dir = "/tmp/loopscope_frames_bench_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  const std::string trace = dir + "/default_c4.jsonl";
  Timeline timeline;
  FontSet fonts;
  Status s = write_bench_trace(trace);
  if (s.ok()) s = Timeline::load(trace, &timeline);
  if (s.ok()) s = load_font_set(std::string(LOOPSCOPE_ASSET_DIR) + "/fonts", &fonts);
  if (!s.ok()) {
    std::fprintf(stderr, "frames_bench: %s\n", s.message().c_str());
    return 1;
  }
  const char* lp = std::getenv("LP_NUM_THREADS");
  std::printf(
      "default network, %d vehicles, Config 4, 1920x1080, %d frames from t = 0 at "
      "30 fps x 10 (LP_NUM_THREADS=%s)\n",
      timeline.vehicle_count(), frames, lp ? lp : "unset");
  std::printf("%-8s %-30s %10s %10s %12s\n", "backend", "what", "ms/frame", "frames/s",
              "cpu ms/frame");
  double cpu_start = 0.0;
  const auto row = [&](const char* backend, const char* what, double ms, int n) {
    std::printf("%-8s %-30s %10.2f %10.1f %12.2f\n", backend, what, ms / n, 1000.0 * n / ms,
                (cpu_ms() - cpu_start) / n);
  };
  for (FrameBackend backend : {FrameBackend::kGl, FrameBackend::kCairo}) {
    FrameSequenceOptions o;
    o.backend = backend;
    o.to_s = 300.0;
    FramePlan plan;
    if (Status p = plan_frame_sequence(timeline, o, &plan); !p.ok()) {
      std::fprintf(stderr, "frames_bench: %s\n", p.message().c_str());
      return 1;
    }
    plan.count = std::min(plan.count, frames);
    const char* name = frame_backend_name(backend);
    std::unique_ptr<SequenceFrameRenderer> r;
    if (Status c = SequenceFrameRenderer::create(timeline, fonts, o, &r); !c.ok()) {
      std::fprintf(stderr, "frames_bench: %s\n", c.message().c_str());
      return 1;
    }
    RgbaImage image;
    (void)r->render(plan, 0, &image);  // warm: glyph caches, shader compilation
    cpu_start = cpu_ms();
    auto start = Clock::now();
    for (int i = 0; i < plan.count; ++i) (void)r->render(plan, i, &image);
    row(name, "draw, 1 thread", ms_since(start), plan.count);
    cpu_start = cpu_ms();
    start = Clock::now();
    for (int i = 0; i < plan.count; ++i) {
      (void)r->render(plan, i, &image);
      (void)write_png(image, dir + "/one.png", 1);
    }
    row(name, "draw + PNG, 1 thread", ms_since(start), plan.count);
    r.reset();
    for (int workers : {1, 2}) {
      const std::string draw = "draw, pipeline " + std::to_string(workers) + " worker(s)";
      const std::string png = "draw + PNG, pipeline " + std::to_string(workers);
      cpu_start = cpu_ms();
      start = Clock::now();
      (void)render_frame_sequence(timeline, fonts, o, plan, workers,
                                  [](int, const RgbaImage&) { return Status::Ok(); });
      row(name, draw.c_str(), ms_since(start), plan.count);
      cpu_start = cpu_ms();
      start = Clock::now();
      if (Status w = write_frame_pngs(timeline, fonts, o, plan, workers, dir + "/" + name);
          !w.ok()) {
        std::fprintf(stderr, "frames_bench: %s\n", w.message().c_str());
        return 1;
      }
      row(name, png.c_str(), ms_since(start), plan.count);
    }
  }
  std::filesystem::remove_all(dir);
  std::printf(
      "(pipeline rows include making each worker's renderer: a GL context is ~0.1 s;\n"
      " PNG: 1-thread rows encode on one thread, pipeline rows as write_png chooses)\n");
  return 0;
}

}  // namespace
}  // namespace loopscope

int main(int argc, char** argv) { return loopscope::run(argc > 1 ? std::atoi(argv[1]) : 300); }
