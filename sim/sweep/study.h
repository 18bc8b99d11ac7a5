#pragma once
// A study (docs/studies.md): one scenario parameter swept over its values, under some
// configurations (and optionally one more key whose values make separate lines), each point
// over many trials. It runs as a sweep grid that varies the parameter (sim/sweep/grid.h), so
// every value of a trial plays the same draw (common random numbers: curves are paired), on
// all cores, byte-identical on any thread count. Its results are study.csv (means and 95%
// confidence intervals per value, line and metric) and summary.md; the charts are drawn from
// study.csv by `loopscope plot study` (render/charts/study_chart_data.h).
//
// The file:
//   {"format": "loopscope-study", "version": 1, "title": "...", "description": "...",
//    "base": {scenario keys}, "parameter": "memory.delta_s", "values": [5, 10, 20],
//    "labels": ["5 s", "10 s", "20 s"], "series": {"key": "trust.defence",
//    "values": ["accept-all", "consensus"]}, "configs": [5, 6], "trials": 50, "seed": 1}

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "sim/base/status.h"
#include "sim/metrics.h"
#include "sim/network.h"
#include "sim/scenario_file.h"
#include "sim/sweep/grid.h"
#include "sim/sweep/stats.h"

namespace loopscope {

inline constexpr char kStudyFormat[] = "loopscope-study";
inline constexpr int kStudyVersion = 1;

struct StudySpec {
  std::string title;
  std::string description;
  ScenarioSettings base;            // the scenario every run starts from
  std::string parameter;            // the swept scenario key
  std::vector<std::string> values;  // its values, as JSON texts
  std::vector<std::string> labels;  // one per value (the chart's ticks)
  std::string series_key;           // "" when the lines are the configurations alone
  std::vector<std::string> series_values;
  std::vector<std::string> series_labels;
  std::vector<int> configs{6};
  int trials = 30;

  size_t series_count() const { return series_key.empty() ? 1 : series_values.size(); }
  int64_t run_count() const;
};

// Errors name the file, line and field: "decay.json:7: values[2]: memory.delta_s: 0 is out
// of range (0, 1e+09]". Texts over 1 MiB or nested deeper than 64 are refused first.
Status parse_study(std::string_view text, const std::string& name, StudySpec* out);
Status load_study_file(const std::string& path, StudySpec* out);

// The sweep grid that plays the study.
SweepGrid study_grid(const StudySpec& spec);

// The metrics a study reports, in study.csv's column order.
struct StudyMetric {
  const char* column;  // "travel_s"
  const char* title;   // "Mean travel time (s)"
  double (*get)(const RunMetrics&);
};
std::span<const StudyMetric> study_metrics();

// One point of one line: the runs of every trial of (value, series value, configuration).
struct StudyPoint {
  size_t value = 0;   // index into spec.values
  size_t series = 0;  // index into spec.series_values (0 without series)
  int config = 0;
  int trials = 0;
  std::vector<MeanCi> metrics;  // per study_metrics()
};

struct StudyRunOptions {
  int threads = 0;  // 0: one per core
  std::atomic<int64_t>* runs_done = nullptr;
};

// Runs every run of the study and puts the points in value, then series, then configuration
// order.
Status run_study(const Network& network, const StudySpec& spec, const StudyRunOptions& options,
                 std::vector<StudyPoint>* points);

std::string study_csv(const StudySpec& spec, std::span<const StudyPoint> points);
std::string study_summary_md(const StudySpec& spec, std::span<const StudyPoint> points);

}  // namespace loopscope
