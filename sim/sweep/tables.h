#pragma once
// The paper's tables from a sweep's runs (docs/sweep.md):
//   Table I  one row per (vehicles, obstacles, pattern[, variant]) condition, per configuration the
//   mean
//            over trials of each run metric with its 95% CI (sim/sweep_stats.h);
//   Table II per configuration the mean over all conditions, with its 95% CI over trials
//            (for each trial the mean over conditions, then mean and CI of those), and the
//            paper's comparative rows Config 4 vs 2, 6 vs 2 and 6 vs 4 in percent.
// Every sum runs in grid order, so the tables depend only on the runs, not on scheduling.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "sim/metrics.h"
#include "sim/base/status.h"
#include "sim/sweep/records.h"
#include "sim/sweep/grid.h"
#include "sim/sweep/stats.h"

namespace loopscope {

// The run metrics the tables aggregate, in column order.
struct SweepMetric {
  const char* column;  // e.g. "travel_s"
  double (*get)(const RunMetrics&);
};
std::span<const SweepMetric> sweep_metrics();
// Index of a metric in sweep_metrics().
enum SweepMetricIndex : int {
  kTravel = 0,
  kWait,
  kRecalculations,
  kEncounters,
  kRepeatEncounters,
  kBacktracks,
  kDistance,
  kSuccessRate,
  kMessages,
};

struct ConditionStats {
  int vehicles = 0;
  int obstacles = 0;
  Pattern pattern = Pattern::kLeftRight;
  int config = 0;
  int64_t variant = 0;          // of a grid that varies scenario keys
  std::vector<MeanCi> metrics;  // indexed by SweepMetricIndex
};

struct ConfigSummary {
  int config = 0;
  int conditions = 0;
  int trials = 0;
  std::vector<MeanCi> metrics;
};

// "Config A vs Config B": (mean_A - mean_B) / mean_B in percent; NaN when mean_B is 0.
struct ConfigComparison {
  int config = 0;
  int baseline = 0;
  std::vector<double> percent;  // indexed by SweepMetricIndex
};

struct SweepTables {
  SweepGrid grid;
  // Condition-major in grid order, configurations in grid order within a condition.
  std::vector<ConditionStats> conditions;
  std::vector<ConfigSummary> summary;         // configurations in grid order
  std::vector<ConfigComparison> comparisons;  // 4 vs 2, 6 vs 2, 6 vs 4, where both are run

  const ConditionStats* find(int vehicles, int obstacles, Pattern pattern, int config,
                             int64_t variant = 0) const;
  const ConfigSummary* find_summary(int config) const;
};

double percent_change(double value, double baseline);

// `records` must be the whole grid's runs in run index order.
Status build_sweep_tables(const SweepGrid& grid, std::span<const RunRecord> records,
                          SweepTables* out);

// The configurations in the paper's column order (1, 2, 3, 5, 4, 6), those in the grid.
std::vector<int> paper_column_order(const std::vector<int>& configs);
// The paper's Table I column names: No Obs, Obs, Comm, Self, OMM, Self+OMM for 1..6.
const char* paper_config_label(int config);

std::string summary_csv(const SweepTables& tables);
std::string summary_md(const SweepTables& tables);
std::string table1_csv(const SweepTables& tables);
std::string table1_md(const SweepTables& tables);
std::string table1_tex(const SweepTables& tables);

}  // namespace loopscope
