// Milliseconds a 1920x1080 frame of the default network with 55 vehicles (Config 4, seed 1:
// the busiest configuration), for each backend, without and with PNG encoding, on one
// thread and through the frame pipeline on two. A program of its own, never a test: no
// timing is asserted anywhere.
//
//   build/render/frames_bench [frames]      (LP_NUM_THREADS is llvmpipe's thread count)
//

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <memory>
#include <string>

#include "bench/bench_clock.h"
#include "bench/bench_network.h"
#include "render/frames/frame_pngs.h"
#include "render/frames/frame_sequence.h"
#include "render/png/png_io.h"

namespace loopscope {
namespace {

using Clock = BenchClock;

double cpu_ms() { return process_cpu_ms(); }

// One table row a measurement: ms a frame, frames a second, CPU ms a frame since start().
class Rows {
 public:
  Rows() {
    std::printf("%-8s %-30s %10s %10s %12s\n", "backend", "what", "ms/frame", "frames/s",
                "cpu ms/frame");
  }
  void start() {
    cpu_start_ = cpu_ms();
    start_ = Clock::now();
  }
  void row(const char* backend, const std::string& what, int n) const {
    const double ms = ms_since(start_);
    std::printf("%-8s %-30s %10.2f %10.1f %12.2f\n", backend, what.c_str(), ms / n, 1000.0 * n / ms,
                (cpu_ms() - cpu_start_) / n);
  }

 private:
  double cpu_start_ = 0.0;
  Clock::time_point start_;
};

// Drawing alone and with a PNG each, on the calling thread with one renderer.
Status one_thread_rows(const Timeline& timeline, const FontSet& fonts,
                       const FrameSequenceOptions& o, const FramePlan& plan, const std::string& dir,
                       Rows* rows) {
  const char* name = frame_backend_name(o.backend);
  std::unique_ptr<SequenceFrameRenderer> r;
  if (Status c = SequenceFrameRenderer::create(timeline, fonts, o, &r); !c.ok()) return c;
  RgbaImage image;
  (void)r->render(plan, 0, &image);  // warm: glyph caches, shader compilation
  rows->start();
  for (int i = 0; i < plan.count; ++i) (void)r->render(plan, i, &image);
  rows->row(name, "draw, 1 thread", plan.count);
  rows->start();
  for (int i = 0; i < plan.count; ++i) {
    (void)r->render(plan, i, &image);
    (void)write_png(image, dir + "/one.png", 1);
  }
  rows->row(name, "draw + PNG, 1 thread", plan.count);
  return Status::Ok();
}

// Drawing alone and with PNG files, through the pipeline on one and two workers.
Status pipeline_rows(const Timeline& timeline, const FontSet& fonts, const FrameSequenceOptions& o,
                     const FramePlan& plan, const std::string& dir, Rows* rows) {
  const char* name = frame_backend_name(o.backend);
  for (int workers : {1, 2}) {
    rows->start();
    (void)render_frame_sequence(timeline, fonts, o, plan, workers,
                                [](int, const RgbaImage&) { return Status::Ok(); });
    rows->row(name, "draw, pipeline " + std::to_string(workers) + " worker(s)", plan.count);
    rows->start();
    if (Status w = write_frame_pngs(timeline, fonts, o, plan, workers, dir + "/" + name); !w.ok()) {
      return w;
    }
    rows->row(name, "draw + PNG, pipeline " + std::to_string(workers), plan.count);
  }
  return Status::Ok();
}

Status run_backend(const Timeline& timeline, const FontSet& fonts, FrameBackend backend, int frames,
                   const std::string& dir, Rows* rows) {
  FrameSequenceOptions o;
  o.backend = backend;
  o.to_s = 300.0;
  FramePlan plan;
  if (Status p = plan_frame_sequence(timeline, o, &plan); !p.ok()) return p;
  plan.count = std::min(plan.count, frames);
  if (Status s = one_thread_rows(timeline, fonts, o, plan, dir, rows); !s.ok()) return s;
  return pipeline_rows(timeline, fonts, o, plan, dir, rows);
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
  Rows rows;
  for (FrameBackend backend : {FrameBackend::kGl, FrameBackend::kCairo}) {
    if (Status b = run_backend(timeline, fonts, backend, frames, dir, &rows); !b.ok()) {
      std::fprintf(stderr, "frames_bench: %s\n", b.message().c_str());
      return 1;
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
