#pragma once
// The paper's figures from a sweep's output (sim/sweep_csv.h, docs/sweep.md):
//   boxplots (Figures 5, 6) from vehicles.csv: one box per configuration, the per-vehicle
//     values of one metric in one scenario (vehicles x obstacles x pattern), trials pooled;
//   line charts (Figures 7, 8) from runs.csv: per vehicle count, the mean over trials of
//     the runs' mean of the metric for each configuration, with its 95% CI
//     (sim/sweep_stats.h).
// Columns are found by name. Errors name the file, line and field; an empty selection
// says what the sweep does hold.

#include <string>
#include <string_view>
#include <vector>

#include "render/charts/boxplot_chart.h"
#include "render/charts/line_chart.h"
#include "sim/base/status.h"
#include "sim/scenario.h"

namespace loopscope {

enum class ChartMetric {
  kTravel,
  kWait,
  kRecalculations,
  kEncounters,
  kRepeatEncounters,
  kBacktracks,
  kDistance
};

struct ChartMetricInfo {
  ChartMetric metric;
  const char* name;            // on the command line: "travel", "wait", ...
  const char* vehicle_column;  // in vehicles.csv: "travel_s"
  const char* run_column;      // in runs.csv: "mean_travel_s"
  const char* label;           // "Travel time"
  const char* unit;            // "s", "m" or "" (counts)
};

const ChartMetricInfo& chart_metric_info(ChartMetric metric);
// "travel", "wait", "recalculations", "encounters", "repeat-encounters", "backtracks",
// "distance".
bool parse_chart_metric(std::string_view text, ChartMetric* out);
std::string chart_metric_names();  // "travel, wait, ..." for messages

// One row of either file, reduced to what the charts need.
struct SweepSample {
  int vehicles = 0;
  int obstacles = 0;
  Pattern pattern = Pattern::kLeftRight;
  int trial = 0;
  int config = 0;
  double value = 0.0;  // the metric: per vehicle (vehicles.csv) or the run's mean (runs.csv)
  // vehicles.csv: whether the trip ended before the horizon (an unfinished trip's values are
  // cut off there). Always true for runs.csv rows.
  bool finished = true;
};

// Reads `metric` from a sweep's vehicles.csv / runs.csv, rows in file order.
Status read_vehicle_samples(const std::string& path, ChartMetric metric,
                            std::vector<SweepSample>* out);
Status read_run_samples(const std::string& path, ChartMetric metric, std::vector<SweepSample>* out);

enum class ConfigOrder {
  kNumeric,  // 1, 2, 3, 4, 5, 6
  kPaper,    // 1, 2, 3, 5, 4, 6: the paper's Table I and Figures 7-8
};

struct BoxplotSelection {
  int vehicles = 55;
  int obstacles = 20;
  Pattern pattern = Pattern::kLeftRight;
  int trial = -1;            // -1: every trial, pooled
  std::vector<int> configs;  // empty: every configuration in the data
  ConfigOrder order = ConfigOrder::kNumeric;
};

struct LineSelection {
  int obstacles = 20;
  Pattern pattern = Pattern::kLeftRight;
  std::vector<int> vehicles;  // one line each; empty: every vehicle count in the data
  std::vector<int> configs;   // empty: every configuration in the data
  ConfigOrder order = ConfigOrder::kNumeric;
  // The 95% CI over trials (where there are two or more): bands, bars, none, or kAuto:
  // dodged error bars when the series' intervals overlap (bands would merge), else bands.
  enum class Ci { kAuto, kBands, kBars, kNone } ci = Ci::kAuto;
};

// The tick label of a configuration: "3 Comm" (the paper's Table I names,
// sim/sweep_tables.h).
std::string config_tick_label(int config);

// `source` names the file in messages.
Status make_sweep_boxplot(const std::vector<SweepSample>& vehicle_samples, ChartMetric metric,
                          const BoxplotSelection& selection, const std::string& source,
                          BoxplotSpec* out);
Status make_sweep_line_chart(const std::vector<SweepSample>& run_samples, ChartMetric metric,
                             const LineSelection& selection, const std::string& source,
                             LineChartSpec* out);

}  // namespace loopscope
