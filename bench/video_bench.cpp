// Speed of video encoding (issue 6): a 1920x1080, 30 fps MP4 of the default network (55
// vehicles, Config 4, seed 1, simulated in the set-up) encoded in-process, against the
// pipeline it replaces, PNG frames encoded by the ffmpeg program (libx264, veryfast,
// CRF 20), measured in the same run. Two more rows show where the time goes: drawing only,
// and encoding frames drawn beforehand. A program of its own, never a test: no timing is
// asserted anywhere. Built as video_bench (render/CMakeLists.txt).
//
//   build/render/video_bench [--frames N] [--workers W] [benchmark flags]
//
// Rows report frames/s (`fps`, wall time: the child process and worker threads work too)
// and `cpu_ms_per_frame` (CPU of every thread of this process and of the child, so a
// figure that holds when the machine is shared). After the rows: in-process fps over
// PNG + ffmpeg fps. The ffmpeg program is only the baseline here; loopscope never runs it.

#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "bench/bench_network.h"
#include "render/draw/font.h"
#include "render/frames/frame_pngs.h"
#include "render/frames/frame_sequence.h"
#include "render/frames/frame_video.h"
#include "render/video/video_encoder.h"
#include "replay/timeline.h"
#include "sim/base/thread_count.h"
#include "sim/engine.h"
#include "sim/io/trace_writer.h"
#include "sim/scenario.h"

extern char** environ;

namespace loopscope {
namespace {

namespace fs = std::filesystem;

int g_frames = 120;  // --frames
int g_workers = 0;   // --workers; 0: one per core, as `loopscope render video`

int workers() { return threads_or_cores(g_workers); }

// What `loopscope render video` encodes with by default: libx264, veryfast, CRF 20.
VideoOptions default_video() { return VideoOptions{}; }

// CPU seconds of every thread of this process and of every child waited for.
double cpu_seconds() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  rusage children;
  getrusage(RUSAGE_CHILDREN, &children);
  const auto tv = [](const timeval& v) {
    return static_cast<double>(v.tv_sec) + static_cast<double>(v.tv_usec) / 1e6;
  };
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) / 1e9 +
         tv(children.ru_utime) + tv(children.ru_stime);
}

// The default network's Config 4 run, its frames and a scratch folder, made once.
struct Inputs {
  fs::path dir;
  Timeline timeline;
  FontSet fonts;
  FrameSequenceOptions options;  // 1920x1080, GL, 30 fps x 10 from t = 0
  FramePlan plan;                // g_frames frames
  std::string error;             // set-up failure, reported by every row

  Inputs() {
    dir = fs::temp_directory_path() / ("loopscope_video_bench_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const std::string trace = (dir / "default_c4.jsonl").string();
    Status s = write_bench_trace(trace);
    if (s.ok()) s = Timeline::load(trace, &timeline);
    if (s.ok()) s = load_font_set(std::string(LOOPSCOPE_ASSET_DIR) + "/fonts", &fonts);
    options.frame.width = 1920;
    options.frame.height = 1080;
    if (s.ok()) s = plan_frame_sequence(timeline, options, &plan);
    if (s.ok() && plan.count < g_frames) {
      s = Status::InvalidArgument("the run is only " + std::to_string(plan.count) + " frames long");
    }
    plan.count = std::min(plan.count, g_frames);
    if (!s.ok()) error = s.message();
  }
  ~Inputs() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

Inputs& inputs() {
  static Inputs in;
  return in;
}

// Frames per second (wall time) and CPU ms a frame, from the frames of every iteration.
void report(benchmark::State& state, double cpu_s, int frames_per_iteration) {
  const double frames = static_cast<double>(state.iterations()) * frames_per_iteration;
  state.counters["fps"] = benchmark::Counter(frames, benchmark::Counter::kIsRate);
  state.counters["cpu_ms_per_frame"] = benchmark::Counter(1000.0 * cpu_s / frames);
  state.SetItemsProcessed(static_cast<int64_t>(frames));
}

// (a) What `loopscope render video` does: draw on the worker threads, encode in order.
// The argument is x264's thread count (0: the default).
void BM_VideoInProcess(benchmark::State& state) {
  Inputs& in = inputs();
  if (!in.error.empty()) return state.SkipWithError(in.error.c_str());
  const std::string out = (in.dir / "in_process.mp4").string();
  VideoOptions video = default_video();
  if (state.range(0) > 0) video.threads = static_cast<int>(state.range(0));
  double cpu = 0;
  for (auto _ : state) {
    const double c0 = cpu_seconds();
    const Status s =
        write_frame_video(in.timeline, in.fonts, in.options, in.plan, workers(), video, out);
    cpu += cpu_seconds() - c0;
    if (!s.ok()) return state.SkipWithError(s.message().c_str());
  }
  state.counters["mp4_kB"] = benchmark::Counter(static_cast<double>(fs::file_size(out)) / 1e3);
  report(state, cpu, in.plan.count);
}

// The ffmpeg program on PATH, or "" when there is none.
std::string find_ffmpeg() {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  size_t start = 0;
  while (start <= dirs.size()) {
    const size_t end = std::min(dirs.find(':', start), dirs.size());
    const fs::path candidate = fs::path(dirs.substr(start, end - start)) / "ffmpeg";
    if (::access(candidate.c_str(), X_OK) == 0) return candidate.string();
    start = end + 1;
  }
  return "";
}

// Runs argv as a child process (its output to /dev/null) and waits; its exit status.
int run_child(const std::vector<std::string>& argv) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return -1;
  int status = 0;
  if (::waitpid(pid, &status, 0) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// (b) The baseline: PNG frames written (as `loopscope render frames` does), then the
// ffmpeg program encodes them; the time is both.
void BM_PngsThenFfmpeg(benchmark::State& state) {
  Inputs& in = inputs();
  if (!in.error.empty()) return state.SkipWithError(in.error.c_str());
  const std::string ffmpeg = find_ffmpeg();
  if (ffmpeg.empty()) {
    return state.SkipWithError("no ffmpeg program on PATH: the PNG + ffmpeg baseline is skipped");
  }
  const fs::path pngs = in.dir / "pngs";
  const std::string out = (in.dir / "ffmpeg.mp4").string();
  const VideoOptions v = default_video();
  const std::vector<std::string> argv = {ffmpeg,
                                         "-nostdin",
                                         "-loglevel",
                                         "error",
                                         "-y",
                                         "-framerate",
                                         std::to_string(static_cast<int>(in.options.fps)),
                                         "-i",
                                         (pngs / "frame_%05d.png").string(),
                                         "-c:v",
                                         "libx264",
                                         "-preset",
                                         v.preset,
                                         "-crf",
                                         std::to_string(v.crf),
                                         "-pix_fmt",
                                         "yuv420p",
                                         out};
  double cpu = 0;
  for (auto _ : state) {
    state.PauseTiming();
    std::error_code ec;
    fs::remove_all(pngs, ec);  // every iteration writes its frames afresh
    state.ResumeTiming();
    const double c0 = cpu_seconds();
    const Status s =
        write_frame_pngs(in.timeline, in.fonts, in.options, in.plan, workers(), pngs.string());
    if (!s.ok()) return state.SkipWithError(s.message().c_str());
    const int rc = run_child(argv);
    cpu += cpu_seconds() - c0;
    if (rc != 0) {
      const std::string message = ffmpeg + " failed (exit " + std::to_string(rc) + ")";
      return state.SkipWithError(message.c_str());
    }
  }
  state.counters["mp4_kB"] = benchmark::Counter(static_cast<double>(fs::file_size(out)) / 1e3);
  report(state, cpu, in.plan.count);
}

// Where the time goes (1): drawing only, on the same workers, nothing consumes the frames.
void BM_DrawOnly(benchmark::State& state) {
  Inputs& in = inputs();
  if (!in.error.empty()) return state.SkipWithError(in.error.c_str());
  double cpu = 0;
  for (auto _ : state) {
    const double c0 = cpu_seconds();
    const Status s = render_frame_sequence(in.timeline, in.fonts, in.options, in.plan, workers(),
                                           [](int, const RgbaImage&) { return Status::Ok(); });
    cpu += cpu_seconds() - c0;
    if (!s.ok()) return state.SkipWithError(s.message().c_str());
  }
  report(state, cpu, in.plan.count);
}

// Where the time goes (2): encoder throughput, frames drawn beforehand (not timed) fed
// to VideoEncoder (colour conversion, x264, MP4).
void BM_EncodeOnly(benchmark::State& state) {
  Inputs& in = inputs();
  if (!in.error.empty()) return state.SkipWithError(in.error.c_str());
  static std::vector<RgbaImage> frames;
  if (frames.empty()) {
    const Status s = render_frame_sequence(in.timeline, in.fonts, in.options, in.plan, workers(),
                                           [&](int, const RgbaImage& image) {
                                             frames.push_back(image);
                                             return Status::Ok();
                                           });
    if (!s.ok()) return state.SkipWithError(s.message().c_str());
  }
  VideoOptions v = default_video();
  v.width = in.options.frame.width;
  v.height = in.options.frame.height;
  v.fps = static_cast<int>(in.options.fps);
  const std::string out = (in.dir / "encode_only.mp4").string();
  double cpu = 0;
  for (auto _ : state) {
    const double c0 = cpu_seconds();
    std::unique_ptr<VideoEncoder> encoder;
    Status s = VideoEncoder::open(out, v, &encoder);
    for (size_t i = 0; s.ok() && i < frames.size(); ++i) s = encoder->add_frame(frames[i]);
    if (s.ok()) s = encoder->finish();
    cpu += cpu_seconds() - c0;
    if (!s.ok()) return state.SkipWithError(s.message().c_str());
  }
  report(state, cpu, static_cast<int>(frames.size()));
}

BENCHMARK(BM_VideoInProcess)->Arg(0)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PngsThenFfmpeg)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DrawOnly)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EncodeOnly)->UseRealTime()->Unit(benchmark::kMillisecond);
// The balance of drawing workers and x264 threads: (a) with 1, 2, 3 and 6 x264 threads.
BENCHMARK(BM_VideoInProcess)
    ->ArgName("x264_threads")
    ->Arg(1)
    ->Arg(2)
    ->Arg(3)
    ->Arg(6)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// The console rows, and each row's fps kept for the ratio printed at the end (the median
// over repetitions when --benchmark_repetitions is given).
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  RatioReporter() : ConsoleReporter(::isatty(1) ? OO_ColorTabular : OO_Tabular) {}

  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      if (run.error_occurred || run.run_type != Run::RT_Iteration) continue;
      const auto fps = run.counters.find("fps");
      if (fps == run.counters.end()) continue;
      const std::string& args = run.run_name.args;
      fps_[run.run_name.function_name + (args.empty() ? "" : "/" + args)].push_back(
          fps->second.value);
    }
  }

  double median_fps(const std::string& name) const {
    const auto it = fps_.find(name);
    if (it == fps_.end() || it->second.empty()) return 0.0;
    std::vector<double> v = it->second;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  }

 private:
  std::map<std::string, std::vector<double>> fps_;
};

}  // namespace
}  // namespace loopscope

int main(int argc, char** argv) {
  // Our own flags first; the rest is Google Benchmark's.
  std::vector<char*> rest = {argv[0]};
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--frames") == 0 && i + 1 < argc) {
      loopscope::g_frames = std::max(1, std::atoi(argv[++i]));
    } else if (std::strcmp(argv[i], "--workers") == 0 && i + 1 < argc) {
      loopscope::g_workers = std::max(0, std::atoi(argv[++i]));
    } else {
      rest.push_back(argv[i]);
    }
  }
  int rest_argc = static_cast<int>(rest.size());
  benchmark::Initialize(&rest_argc, rest.data());
  if (benchmark::ReportUnrecognizedArguments(rest_argc, rest.data())) return 2;
  std::printf(
      "video_bench: default network, 55 vehicles, Config 4 (seed 1), 1920x1080 at 30 fps, "
      "%d frames, %d worker(s), %u core(s), libx264 veryfast CRF 20\n",
      loopscope::g_frames, loopscope::workers(), std::thread::hardware_concurrency());
  loopscope::RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  const double ours = reporter.median_fps("BM_VideoInProcess/0");
  const double theirs = reporter.median_fps("BM_PngsThenFfmpeg");
  if (ours > 0 && theirs > 0) {
    std::printf(
        "in-process %.1f fps, PNG + ffmpeg %.1f fps: ratio %.2fx (goal: > 1, and >= 60 fps)\n",
        ours, theirs, ours / theirs);
  } else if (ours > 0) {
    std::printf("in-process %.1f fps; no PNG + ffmpeg baseline in this run, so no ratio\n", ours);
  }
  benchmark::Shutdown();
  return 0;
}
