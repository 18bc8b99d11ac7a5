#pragma once
// A study's charts (docs/studies.md) from its study.csv (sim/sweep/study.h): per metric, one
// line per (series value, configuration) over the swept parameter's values, the mean over
// trials with its 95% confidence band. Columns are found by name; errors name the file, line
// and field.

#include <string>
#include <vector>

#include "render/charts/line_chart.h"
#include "sim/base/status.h"

namespace loopscope {

// One row of study.csv, reduced to what the charts need.
struct StudyChartRow {
  std::string parameter;
  std::string label;         // the value's tick
  std::string series_label;  // "" without a series
  int config = 0;
  std::vector<double> mean, lo, hi;  // per study metric (sim/sweep/study.h)
};

Status read_study_csv(const std::string& path, std::vector<StudyChartRow>* out);

// The chart of study metric `metric` (its index in study_metrics()). `title` leads the
// chart's title (the study's).
LineChartSpec make_study_chart(const std::vector<StudyChartRow>& rows, size_t metric,
                               const std::string& title);

// Whether metric `metric` is worth a chart: some point is not zero (a study without attackers
// has no false avoidances).
bool study_metric_varies(const std::vector<StudyChartRow>& rows, size_t metric);

}  // namespace loopscope
