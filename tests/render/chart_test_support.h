#pragma once
// Shared by the chart tests: the bundled fonts, deterministic synthetic per-vehicle data
// (exact arithmetic, no library random numbers, so every platform draws the same chart),
// and a scratch directory.

#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "render/charts/boxplot_chart.h"
#include "render/charts/line_chart.h"
#include "render/charts/sweep_chart_data.h"
#include "render/draw/font.h"
#include "render/draw/palette.h"
#include "tests/render/test_fonts.h"

namespace loopscope::testing {

// `n` values spread over [base, base + spread], right-skewed like travel times, plus the
// given outliers. The k-th value is a fixed permutation of a squared ramp.
inline std::vector<double> synthetic_values(int n, double base, double spread,
                                            std::vector<double> outliers = {}) {
  std::vector<double> v;
  for (int k = 0; k < n; ++k) {
    const double u = static_cast<double>((k * 37) % n) / (n - 1);
    v.push_back(base + spread * u * u);
  }
  v.insert(v.end(), outliers.begin(), outliers.end());
  return v;
}

// Six boxes shaped like the paper's Figure 6: Config 4 wide and high.
inline BoxplotSpec synthetic_boxplot() {
  BoxplotSpec spec;
  spec.title = "Travel time per vehicle: 55 vehicles, 20 obstacles, left-right (3 trials)";
  spec.y_label = "Travel time (s)";
  spec.boxes = {
      {config_tick_label(1), synthetic_values(60, 18, 10), config_color(1)},
      {config_tick_label(2), synthetic_values(60, 35, 30, {118}), config_color(2)},
      {config_tick_label(3), synthetic_values(60, 33, 28, {105, 112}), config_color(3)},
      {config_tick_label(4), synthetic_values(60, 40, 250), config_color(4)},
      {config_tick_label(5), synthetic_values(60, 30, 22, {90}), config_color(5)},
      {config_tick_label(6), synthetic_values(60, 29, 20, {84, 88}), config_color(6)},
  };
  return spec;
}

// The paper's Figure 8 numbers (20 obstacles), with bands of +-8%, and one missing point.
inline LineChartSpec synthetic_line_chart() {
  LineChartSpec spec;
  spec.title = "Mean travel time: 20 obstacles, left-right (3 trials, bands: 95% CI)";
  spec.y_label = "Mean travel time (s)";
  for (int c = 1; c <= 6; ++c) spec.categories.push_back({config_tick_label(c)});
  const double values[3][6] = {{23.54, 53.40, 56.99, 158.21, 39.80, 40.49},
                               {22.18, 43.01, 46.31, 173.36, 40.54, 40.48},
                               {23.83, 55.40, 53.85, 185.95, 45.10, 45.17}};
  const int vehicles[3] = {15, 35, 55};
  for (int k = 0; k < 3; ++k) {
    LineSeries s;
    s.label = std::to_string(vehicles[k]) + " vehicles";
    s.color = series_color(k);
    s.marker = series_marker(k);
    for (int c = 0; c < 6; ++c) {
      s.y.push_back(values[k][c]);
      s.lo.push_back(values[k][c] * 0.92);
      s.hi.push_back(values[k][c] * 1.08);
    }
    spec.series.push_back(std::move(s));
  }
  return spec;
}

// A fresh directory for one test's files.
inline std::filesystem::path scratch_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("loopscope_render_" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace loopscope::testing
