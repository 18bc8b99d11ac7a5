// One boxplot PNG, ours against matplotlib drawing the same data in the same run.
//
//   charts_bench [N] [--no-matplotlib]
//
// Draws a six-box boxplot (6 x 165 per-vehicle travel times: 55 vehicles x 3 trials) at
// 8 x 5 in and 200 dpi (1600 x 1000 pixels) N times (default 20) -- statistics, draw list,
// Cairo rasterization and the PNG file -- then has /usr/bin/python3 draw the same data N
// times with matplotlib (Agg, savefig to PNG) timed inside Python, so neither side counts
// process start or imports. Prints the median milliseconds of each and the ratio.

#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/bench_clock.h"
#include "render/cairo/cairo_canvas.h"
#include "render/charts/boxplot_chart.h"
#include "render/charts/sweep_chart_data.h"
#include "render/draw/palette.h"
#include "sim/base/file_io.h"
#include "sim/base/json_text.h"
#include "sim/base/status.h"

namespace {

using Clock = loopscope::BenchClock;
using loopscope::BoxplotSpec;
using loopscope::ms_since;
using loopscope::process_cpu_ms;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

// Skewed, deterministic per-vehicle travel times shaped like the paper's Figure 6.
BoxplotSpec bench_spec() {
  BoxplotSpec spec;
  spec.title = "Travel time per vehicle: 55 vehicles, 20 obstacles, left-right (3 trials)";
  spec.y_label = "Travel time (s)";
  const double base[6] = {18, 35, 33, 40, 30, 29};
  const double spread[6] = {10, 30, 28, 250, 22, 20};
  const int n = 165;
  for (int c = 0; c < 6; ++c) {
    loopscope::BoxSeries box;
    box.label = loopscope::config_tick_label(c + 1);
    box.color = loopscope::config_color(c + 1);
    for (int k = 0; k < n; ++k) {
      const double u = static_cast<double>((k * 37) % n) / (n - 1);
      box.values.push_back(base[c] + spread[c] * u * u);
    }
    if (c != 0 && c != 3) {
      for (int k = 0; k < 4; ++k) box.values.push_back(base[c] + spread[c] * (2.6 + 0.3 * k));
    }
    spec.boxes.push_back(std::move(box));
  }
  return spec;
}

// The same boxplot in matplotlib: showmeans, 1.5 IQR whiskers, labels, title, y grid.
const char* kMatplotlibScript = R"PY(
import json, sys, time, statistics
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
spec = json.load(open(sys.argv[1]))
n = int(sys.argv[2])
out = sys.argv[3]
times = []
cpu = []
for i in range(n + 1):
    t0 = time.perf_counter()
    c0 = time.process_time()
    fig, ax = plt.subplots(figsize=(8, 5), dpi=200)
    ax.boxplot(spec["values"], labels=spec["labels"], showmeans=True, whis=1.5)
    ax.set_title(spec["title"])
    ax.set_ylabel(spec["y_label"])
    ax.set_xlabel("Configuration")
    ax.grid(axis="y")
    fig.savefig(out, dpi=200)
    plt.close(fig)
    if i > 0:  # the first figure warms matplotlib's caches, as our first one does ours
        times.append((time.perf_counter() - t0) * 1000.0)
        cpu.append((time.process_time() - c0) * 1000.0)
print("%.3f %.3f %.3f" % (statistics.median(times), min(times), statistics.median(cpu)))
)PY";

// The spec's title, labels and values as the JSON the script reads.
loopscope::Status write_matplotlib_input(const BoxplotSpec& spec, const std::string& path) {
  nlohmann::json input;
  input["title"] = spec.title;
  input["y_label"] = spec.y_label;
  input["labels"] = nlohmann::json::array();
  input["values"] = nlohmann::json::array();
  for (const loopscope::BoxSeries& box : spec.boxes) {
    input["labels"].push_back(box.label);
    input["values"].push_back(box.values);
  }
  return loopscope::write_file(path, loopscope::json_text(input) + "\n");
}

struct Options {
  int n = 20;
  bool matplotlib = true;
};

Options parse_options(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--no-matplotlib") == 0) {
      o.matplotlib = false;
    } else {
      o.n = std::max(1, std::atoi(argv[i]));
    }
  }
  return o;
}

// Our side: medians in ms of each step over n figures, after one that warms the caches.
struct OursResult {
  double total = 0, min_total = 0, build = 0, raster = 0, png = 0, cpu = 0;
  int width = 0, height = 0;
};

loopscope::Status measure_ours(const BoxplotSpec& spec, int n, const std::string& png_path,
                               OursResult* out) {
  const auto cold_start = Clock::now();
  loopscope::FontSet fonts;
  if (auto s = loopscope::load_font_set(std::string(LOOPSCOPE_ASSET_DIR) + "/fonts", &fonts);
      !s.ok()) {
    return s;
  }
  loopscope::CairoCanvas canvas(fonts);
  const double dpi = 200.0;
  std::vector<double> total, build, raster, png, cpu;
  for (int i = 0; i <= n; ++i) {  // run 0 warms the glyph cache and is not counted
    const auto t0 = Clock::now();
    const double c0 = process_cpu_ms();
    const loopscope::DrawList list = loopscope::build_boxplot(spec, fonts);
    const auto t1 = Clock::now();
    canvas.rasterize(list, loopscope::scale_for_dpi(dpi));
    const auto t2 = Clock::now();
    if (auto s = canvas.write_png(png_path); !s.ok()) return s;
    const auto t3 = Clock::now();
    const double c3 = process_cpu_ms();
    if (i == 0) {
      std::printf("ours: first figure (fonts loaded, canvas made, glyphs cached) %.2f ms\n",
                  ms_since(cold_start));
      continue;
    }
    build.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    raster.push_back(std::chrono::duration<double, std::milli>(t2 - t1).count());
    png.push_back(std::chrono::duration<double, std::milli>(t3 - t2).count());
    total.push_back(std::chrono::duration<double, std::milli>(t3 - t0).count());
    cpu.push_back(c3 - c0);
  }
  out->total = median(total);
  out->min_total = *std::min_element(total.begin(), total.end());
  out->build = median(build);
  out->raster = median(raster);
  out->png = median(png);
  out->cpu = median(cpu);
  out->width = canvas.pixels().width;
  out->height = canvas.pixels().height;
  return loopscope::Status::Ok();
}

// matplotlib's side, timed inside Python: median ms, fastest ms, median CPU ms. False when
// /usr/bin/python3 cannot draw it.
bool measure_matplotlib(const BoxplotSpec& spec, int n, const std::filesystem::path& dir,
                        double* median_ms, double* min_ms, double* cpu_ms) {
  const std::string script = (dir / "mpl_boxplot.py").string();
  const std::string input = (dir / "data.json").string();
  if (auto s = loopscope::write_file(script, kMatplotlibScript); !s.ok()) {
    std::fprintf(stderr, "charts_bench: %s\n", s.message().c_str());
    return false;
  }
  if (auto s = write_matplotlib_input(spec, input); !s.ok()) {
    std::fprintf(stderr, "charts_bench: %s\n", s.message().c_str());
    return false;
  }
  const std::string cmd = "/usr/bin/python3 '" + script + "' '" + input + "' " + std::to_string(n) +
                          " '" + (dir / "matplotlib.png").string() + "'";
  std::FILE* pipe = ::popen(cmd.c_str(), "r");
  char line[256] = "";
  const bool got = pipe && std::fgets(line, sizeof line, pipe);
  const int status = pipe ? ::pclose(pipe) : -1;
  return got && status == 0 && std::sscanf(line, "%lf %lf %lf", median_ms, min_ms, cpu_ms) == 3;
}

}  // namespace

int main(int argc, char** argv) {
  const Options options = parse_options(argc, argv);
  const int n = options.n;
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("loopscope_charts_bench_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string ours_png = (dir / "ours.png").string();

  const BoxplotSpec spec = bench_spec();
  OursResult ours;
  if (auto s = measure_ours(spec, n, ours_png, &ours); !s.ok()) {
    std::fprintf(stderr, "charts_bench: %s\n", s.message().c_str());
    std::filesystem::remove_all(dir);
    return 1;
  }
  std::printf(
      "ours: %d boxplot PNGs of %dx%d, median %.2f ms each (min %.2f): stats + draw list "
      "%.2f, Cairo %.2f, PNG write %.2f; file %ju bytes\n",
      n, ours.width, ours.height, ours.total, ours.min_total, ours.build, ours.raster, ours.png,
      static_cast<uintmax_t>(std::filesystem::file_size(ours_png)));
  std::printf("ours: CPU time (all threads) median %.2f ms a figure\n", ours.cpu);

  if (!options.matplotlib) {
    std::filesystem::remove_all(dir);
    return 0;
  }
  double mpl = 0.0, mpl_min = 0.0, mpl_cpu = 0.0;
  if (!measure_matplotlib(spec, n, dir, &mpl, &mpl_min, &mpl_cpu)) {
    std::printf(
        "matplotlib: not measured (/usr/bin/python3 with python3-matplotlib is needed: "
        "apt-get install python3-matplotlib)\n");
    std::filesystem::remove_all(dir);
    return 0;
  }
  std::printf("matplotlib %s: %d boxplot PNGs of 1600x1000, median %.2f ms each (min %.2f)\n",
              "(Agg, in-process)", n, mpl, mpl_min);
  std::printf("matplotlib: CPU time median %.2f ms a figure\n", mpl_cpu);
  std::printf("ratio: ours is %.1fx faster in wall time, %.1fx in CPU time (goal: at least 20x)\n",
              mpl / ours.total, mpl_cpu / ours.cpu);
  std::filesystem::remove_all(dir);
  return 0;
}
