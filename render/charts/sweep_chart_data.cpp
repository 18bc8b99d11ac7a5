#include "render/charts/sweep_chart_data.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <set>

#include "render/draw/palette.h"
#include "sim/base/csv.h"
#include "sim/base/file_io.h"
#include "sim/sweep/records.h"
#include "sim/sweep/stats.h"
#include "sim/sweep/tables.h"

namespace loopscope {

namespace {

constexpr std::array<ChartMetricInfo, 7> kMetrics = {{
    {ChartMetric::kTravel, "travel", "travel_s", "mean_travel_s", "Travel time", "s"},
    {ChartMetric::kWait, "wait", "wait_s", "mean_wait_s", "Wait time", "s"},
    {ChartMetric::kRecalculations, "recalculations", "recalculations", "mean_recalculations",
     "Recalculations", ""},
    {ChartMetric::kEncounters, "encounters", "encounters", "mean_encounters", "Encounters", ""},
    {ChartMetric::kRepeatEncounters, "repeat-encounters", "repeat_encounters",
     "mean_repeat_encounters", "Repeat encounters", ""},
    {ChartMetric::kBacktracks, "backtracks", "backtracks", "mean_backtracks", "Backtracks", ""},
    {ChartMetric::kDistance, "distance", "distance_m", "mean_distance_m", "Distance", "m"},
}};

std::string lower_first(std::string s) {
  if (!s.empty() && s[0] >= 'A' && s[0] <= 'Z') s[0] = static_cast<char>(s[0] - 'A' + 'a');
  return s;
}

std::string axis_label(const ChartMetricInfo& m, const char* prefix) {
  std::string label = *prefix ? std::string(prefix) + " " + lower_first(m.label) : m.label;
  if (*m.unit) label += std::string(" (") + m.unit + ")";
  return label;
}

// A sweep's CSV file larger than this is refused before it is read: held whole in memory
// with its parsed rows (the paper's vehicles.csv is 0.6 MB).
constexpr int64_t kMaxSweepCsvBytes = int64_t{2} << 30;

std::string shortened(std::string text, size_t max) {
  if (text.size() > max) text = text.substr(0, max - 3) + "...";
  return text;
}

std::string joined(const std::vector<std::string>& fields) {
  std::string s;
  for (const std::string& f : fields) s += (s.empty() ? "" : ",") + f;
  return s;
}

// Finds `needed` columns by name in the header of the sweep file `kind` ("vehicles.csv").
// A header that shares less than half of the sweep's columns is another file altogether.
Status find_columns(const CsvTable& table, const std::string& path, const std::string& kind,
                    std::string sweep_header, const std::vector<std::string>& needed,
                    std::vector<size_t>* index) {
  if (!sweep_header.empty() && sweep_header.back() == '\n') sweep_header.pop_back();
  std::vector<std::string> sweep_columns;
  for (std::string_view c : split_csv_line(sweep_header)) sweep_columns.emplace_back(c);
  if (table.header.empty() || (table.header.size() == 1 && table.header[0].empty())) {
    return Status::Corrupt(path + ": empty, not a sweep's " + kind + " (its header is '" +
                           sweep_header + "')");
  }
  size_t shared = 0;
  for (const std::string& c : sweep_columns) {
    shared += std::count(table.header.begin(), table.header.end(), c) > 0 ? 1 : 0;
  }
  if (2 * shared < sweep_columns.size()) {
    return Status::Corrupt(path + ":1: not a sweep's " + kind + ": its header is '" +
                           shortened(joined(table.header), 100) + "', a sweep's is '" +
                           sweep_header + "' (docs/sweep.md)");
  }
  index->clear();
  for (const std::string& column : needed) {
    const auto it = std::find(table.header.begin(), table.header.end(), column);
    if (it == table.header.end()) {
      return Status::Corrupt(path + ":1: missing column '" + column + "' (a sweep's " + kind +
                             " has " + sweep_header + ")");
    }
    index->push_back(static_cast<size_t>(it - table.header.begin()));
  }
  return Status::Ok();
}

std::string at_line(const std::string& path, int line) {
  return path + ":" + std::to_string(line) + ": ";
}

Status int_in_range(const std::string& field, const std::string& path, int line,
                    const std::string& column, int64_t lo, int64_t hi, int* out) {
  int64_t v = 0;
  if (Status s = csv_int(field, path, line, column, &v); !s.ok()) return s;
  if (v < lo || v > hi) {
    return Status::Corrupt(at_line(path, line) + "field '" + column + "': " + std::to_string(v) +
                           " is out of range (" + std::to_string(lo) + ".." + std::to_string(hi) +
                           ")");
  }
  *out = static_cast<int>(v);
  return Status::Ok();
}

Status read_samples(const std::string& path, const std::string& kind, std::string sweep_header,
                    const std::string& value_column, std::vector<SweepSample>* out) {
  std::string text;
  if (Status s = read_file(path, kMaxSweepCsvBytes, "the sweep's CSV file", &text); !s.ok()) {
    return s;
  }
  CsvTable table;
  if (Status s = parse_csv(text, path, &table); !s.ok()) return s;
  const std::vector<std::string> needed{"vehicles", "obstacles", "pattern",
                                        "trial",    "config",    value_column};
  std::vector<size_t> col;
  if (Status s = find_columns(table, path, kind, std::move(sweep_header), needed, &col); !s.ok()) {
    return s;
  }
  // vehicles.csv says which trips were still travelling at the horizon.
  const auto finished_col = std::find(table.header.begin(), table.header.end(), "finished");
  const bool has_finished = kind == "vehicles.csv" && finished_col != table.header.end();
  const size_t finished_index = static_cast<size_t>(finished_col - table.header.begin());
  std::vector<SweepSample> samples;
  samples.reserve(table.rows.size());
  for (size_t i = 0; i < table.rows.size(); ++i) {
    const auto& f = table.rows[i];
    const int line = table.row_lines[i];
    SweepSample s;
    Status st;
    if (st = int_in_range(f[col[0]], path, line, needed[0], 1, 100000000, &s.vehicles); !st.ok()) {
      return st;
    }
    if (st = int_in_range(f[col[1]], path, line, needed[1], 0, 100000000, &s.obstacles); !st.ok()) {
      return st;
    }
    if (!parse_pattern(f[col[2]], &s.pattern)) {
      return Status::Corrupt(at_line(path, line) + "field 'pattern': '" + f[col[2]] +
                             "' is not left-right, random or od");
    }
    if (st = int_in_range(f[col[3]], path, line, needed[3], 0, 1000000000, &s.trial); !st.ok()) {
      return st;
    }
    if (st = int_in_range(f[col[4]], path, line, needed[4], 1, 6, &s.config); !st.ok()) return st;
    if (st = csv_double(f[col[5]], path, line, value_column, &s.value); !st.ok()) return st;
    if (!std::isfinite(s.value)) {
      return Status::Corrupt(at_line(path, line) + "field '" + value_column + "': '" + f[col[5]] +
                             "' is not a finite number");
    }
    if (has_finished) {
      if (f[finished_index] != "0" && f[finished_index] != "1") {
        return Status::Corrupt(at_line(path, line) + "field 'finished': '" +
                               std::string(f[finished_index]) + "' is not 0 or 1");
      }
      s.finished = f[finished_index] == "1";
    }
    samples.push_back(s);
  }
  *out = std::move(samples);
  return Status::Ok();
}

std::string list_of(const std::set<int>& values) {
  std::string s;
  for (int v : values) s += (s.empty() ? "" : ", ") + std::to_string(v);
  return s.empty() ? "none" : s;
}

// What the data holds, for the message of an empty selection.
std::string holdings(const std::vector<SweepSample>& samples) {
  std::set<int> vehicles, obstacles, trials, configs;
  std::set<std::string> patterns;
  for (const SweepSample& s : samples) {
    vehicles.insert(s.vehicles);
    obstacles.insert(s.obstacles);
    trials.insert(s.trial);
    configs.insert(s.config);
    patterns.insert(pattern_name(s.pattern));
  }
  std::string p;
  for (const std::string& name : patterns) p += (p.empty() ? "" : ", ") + name;
  return "vehicles " + list_of(vehicles) + "; obstacles " + list_of(obstacles) + "; patterns " +
         (p.empty() ? "none" : p) + "; trials " + list_of(trials) + "; configs " + list_of(configs);
}

// The configurations to draw: those asked for, else those present; in the order asked.
std::vector<int> ordered_configs(const std::vector<int>& asked, const std::set<int>& present,
                                 ConfigOrder order) {
  std::vector<int> configs = asked;
  if (configs.empty()) configs.assign(present.begin(), present.end());
  if (order == ConfigOrder::kPaper) configs = paper_column_order(configs);
  return configs;
}

std::string scenario_words(int vehicles, int obstacles, Pattern pattern) {
  return std::to_string(vehicles) + " vehicles, " + std::to_string(obstacles) + " obstacles, " +
         pattern_name(pattern);
}

std::string trials_words(size_t n) { return std::to_string(n) + (n == 1 ? " trial" : " trials"); }

}  // namespace

const ChartMetricInfo& chart_metric_info(ChartMetric metric) {
  return kMetrics[static_cast<size_t>(metric)];
}

bool parse_chart_metric(std::string_view text, ChartMetric* out) {
  for (const ChartMetricInfo& m : kMetrics) {
    if (text == m.name) {
      *out = m.metric;
      return true;
    }
  }
  return false;
}

std::string chart_metric_names() {
  std::string s;
  for (const ChartMetricInfo& m : kMetrics) s += (s.empty() ? "" : ", ") + std::string(m.name);
  return s;
}

Status read_vehicle_samples(const std::string& path, ChartMetric metric,
                            std::vector<SweepSample>* out) {
  return read_samples(path, "vehicles.csv", vehicles_csv_header(),
                      chart_metric_info(metric).vehicle_column, out);
}

Status read_run_samples(const std::string& path, ChartMetric metric,
                        std::vector<SweepSample>* out) {
  return read_samples(path, "runs.csv", runs_csv_header(), chart_metric_info(metric).run_column,
                      out);
}

std::string config_tick_label(int config) {
  return std::to_string(config) + " " + paper_config_label(config);
}

Status make_sweep_boxplot(const std::vector<SweepSample>& samples, ChartMetric metric,
                          const BoxplotSelection& sel, const std::string& source,
                          BoxplotSpec* out) {
  std::set<int> present, trials;
  for (const SweepSample& s : samples) {
    if (s.vehicles == sel.vehicles && s.obstacles == sel.obstacles && s.pattern == sel.pattern &&
        (sel.trial < 0 || s.trial == sel.trial)) {
      present.insert(s.config);
      trials.insert(s.trial);
    }
  }
  const std::string scenario = scenario_words(sel.vehicles, sel.obstacles, sel.pattern) +
                               (sel.trial >= 0 ? ", trial " + std::to_string(sel.trial) : "");
  if (present.empty()) {
    return Status::NotFound(source + ": no vehicles for " + scenario + " (the file has " +
                            holdings(samples) + ")");
  }
  const ChartMetricInfo& info = chart_metric_info(metric);
  BoxplotSpec spec;
  spec.title = std::string(info.label) + " per vehicle: " + scenario +
               (sel.trial < 0 ? " (" + trials_words(trials.size()) + ")" : "");
  spec.y_label = axis_label(info, "");
  for (int config : ordered_configs(sel.configs, present, sel.order)) {
    if (!present.count(config)) {
      return Status::NotFound(source + ": no vehicles of configuration " + std::to_string(config) +
                              " for " + scenario);
    }
    BoxSeries box;
    box.label = config_tick_label(config);
    box.color = config_color(config);
    for (const SweepSample& s : samples) {
      if (s.config == config && s.vehicles == sel.vehicles && s.obstacles == sel.obstacles &&
          s.pattern == sel.pattern && (sel.trial < 0 || s.trial == sel.trial)) {
        box.values.push_back(s.value);
        if (!s.finished) ++box.at_horizon;
      }
    }
    spec.boxes.push_back(std::move(box));
  }
  *out = std::move(spec);
  return Status::Ok();
}

Status make_sweep_line_chart(const std::vector<SweepSample>& samples, ChartMetric metric,
                             const LineSelection& sel, const std::string& source,
                             LineChartSpec* out) {
  std::set<int> present_vehicles, present_configs, trials;
  for (const SweepSample& s : samples) {
    if (s.obstacles == sel.obstacles && s.pattern == sel.pattern) {
      present_vehicles.insert(s.vehicles);
      present_configs.insert(s.config);
      trials.insert(s.trial);
    }
  }
  const std::string scenario =
      std::to_string(sel.obstacles) + " obstacles, " + pattern_name(sel.pattern);
  if (present_vehicles.empty()) {
    return Status::NotFound(source + ": no runs for " + scenario + " (the file has " +
                            holdings(samples) + ")");
  }
  std::vector<int> vehicle_counts = sel.vehicles;
  if (vehicle_counts.empty())
    vehicle_counts.assign(present_vehicles.begin(), present_vehicles.end());
  for (int v : vehicle_counts) {
    if (!present_vehicles.count(v)) {
      return Status::NotFound(source + ": no runs for " +
                              scenario_words(v, sel.obstacles, sel.pattern) + " (the file has " +
                              holdings(samples) + ")");
    }
  }
  const std::vector<int> configs = ordered_configs(sel.configs, present_configs, sel.order);
  for (int c : configs) {
    if (!present_configs.count(c)) {
      return Status::NotFound(source + ": no runs of configuration " + std::to_string(c) + " for " +
                              scenario);
    }
  }

  const ChartMetricInfo& info = chart_metric_info(metric);
  LineChartSpec spec;
  spec.y_label = axis_label(info, "Mean");
  for (int c : configs) spec.categories.push_back({config_tick_label(c)});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (size_t k = 0; k < vehicle_counts.size(); ++k) {
    LineSeries series;
    series.label = std::to_string(vehicle_counts[k]) + " vehicles";
    series.color = series_color(static_cast<int>(k));
    series.marker = series_marker(static_cast<int>(k));
    for (int c : configs) {
      std::vector<double> values;  // one per run (trial), in file order
      for (const SweepSample& s : samples) {
        if (s.vehicles == vehicle_counts[k] && s.obstacles == sel.obstacles &&
            s.pattern == sel.pattern && s.config == c) {
          values.push_back(s.value);
        }
      }
      const MeanCi m = mean_ci95(values);
      series.y.push_back(m.n > 0 ? m.mean : nan);
      series.lo.push_back(m.lo);
      series.hi.push_back(m.hi);
    }
    spec.series.push_back(std::move(series));
  }
  using Ci = LineSelection::Ci;
  const bool overlap = intervals_overlap(spec);
  const Ci ci = sel.ci == Ci::kAuto ? (overlap ? Ci::kBars : Ci::kBands) : sel.ci;
  spec.ci = ci == Ci::kBands ? CiStyle::kBands : ci == Ci::kBars ? CiStyle::kBars : CiStyle::kNone;
  spec.dodge = ci == Ci::kBars;
  const char* ci_words = ci == Ci::kBands  ? ", bands: 95% CI"
                         : ci == Ci::kBars ? ", bars: 95% CI"
                                           : "";
  spec.title = "Mean " + lower_first(info.label) + ": " + scenario + " (" +
               trials_words(trials.size()) + ci_words + ")";
  *out = std::move(spec);
  return Status::Ok();
}

}  // namespace loopscope
