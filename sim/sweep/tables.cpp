#include "sim/sweep/tables.h"

#include <array>
#include <cmath>
#include <limits>

#include "sim/base/csv.h"
#include "sim/config.h"

namespace loopscope {

namespace {
constexpr SweepMetric kMetrics[] = {
    {"travel_s", [](const RunMetrics& m) { return m.mean_travel_s; }},
    {"wait_s", [](const RunMetrics& m) { return m.mean_wait_s; }},
    {"recalculations", [](const RunMetrics& m) { return m.mean_recalculations; }},
    {"encounters", [](const RunMetrics& m) { return m.mean_encounters; }},
    {"repeat_encounters", [](const RunMetrics& m) { return m.mean_repeat_encounters; }},
    {"backtracks", [](const RunMetrics& m) { return m.mean_backtracks; }},
    {"distance_m", [](const RunMetrics& m) { return m.mean_distance_m; }},
    {"success_rate", [](const RunMetrics& m) { return m.success_rate; }},
    {"messages", [](const RunMetrics& m) { return static_cast<double>(m.messages); }},
};
constexpr std::array<std::pair<int, int>, 3> kPaperComparisons = {{{4, 2}, {6, 2}, {6, 4}}};
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const char* short_pattern(Pattern p) { return p == Pattern::kLeftRight ? "LR" : "Rand"; }
}  // namespace

std::span<const SweepMetric> sweep_metrics() { return kMetrics; }

double percent_change(double value, double baseline) {
  if (baseline == 0 || std::isnan(value) || std::isnan(baseline)) return kNaN;
  return (value - baseline) / baseline * 100.0;
}

const ConditionStats* SweepTables::find(int vehicles, int obstacles, Pattern pattern, int config,
                                        int64_t variant) const {
  for (const ConditionStats& c : conditions) {
    if (c.vehicles == vehicles && c.obstacles == obstacles && c.pattern == pattern &&
        c.config == config && c.variant == variant) {
      return &c;
    }
  }
  return nullptr;
}

const ConfigSummary* SweepTables::find_summary(int config) const {
  for (const ConfigSummary& s : summary) {
    if (s.config == config) return &s;
  }
  return nullptr;
}

Status build_sweep_tables(const SweepGrid& grid, std::span<const RunRecord> records,
                          SweepTables* out) {
  if (static_cast<int64_t>(records.size()) != grid.run_count()) {
    return Status::InvalidArgument("the tables need all " + std::to_string(grid.run_count()) +
                                   " runs of the grid, got " + std::to_string(records.size()));
  }
  const size_t nconf = grid.configs.size();
  const auto trials = static_cast<size_t>(grid.trials);
  const auto nconditions = static_cast<size_t>(grid.condition_count());
  auto record = [&](size_t condition, size_t trial, size_t k) -> const RunRecord& {
    return records[(condition * trials + trial) * nconf + k];
  };
  SweepTables t;
  t.grid = grid;
  std::vector<double> values(trials);
  for (size_t cond = 0; cond < nconditions; ++cond) {
    for (size_t k = 0; k < nconf; ++k) {
      const RunRecord& first = record(cond, 0, k);
      ConditionStats c{first.vehicles, first.obstacles, first.pattern,
                       first.config,   first.variant,   {}};
      for (const SweepMetric& metric : kMetrics) {
        for (size_t tr = 0; tr < trials; ++tr) values[tr] = metric.get(record(cond, tr, k).metrics);
        c.metrics.push_back(mean_ci95(values));
      }
      t.conditions.push_back(std::move(c));
    }
  }
  for (size_t k = 0; k < nconf; ++k) {
    ConfigSummary s{grid.configs[k], static_cast<int>(nconditions), grid.trials, {}};
    for (const SweepMetric& metric : kMetrics) {
      for (size_t tr = 0; tr < trials; ++tr) {
        double sum = 0.0;
        for (size_t cond = 0; cond < nconditions; ++cond)
          sum += metric.get(record(cond, tr, k).metrics);
        values[tr] = sum / static_cast<double>(nconditions);
      }
      s.metrics.push_back(mean_ci95(values));
    }
    t.summary.push_back(std::move(s));
  }
  for (auto [config, baseline] : kPaperComparisons) {
    const ConfigSummary* a = t.find_summary(config);
    const ConfigSummary* b = t.find_summary(baseline);
    if (!a || !b) continue;
    ConfigComparison c{config, baseline, {}};
    for (size_t m = 0; m < std::size(kMetrics); ++m) {
      c.percent.push_back(percent_change(a->metrics[m].mean, b->metrics[m].mean));
    }
    t.comparisons.push_back(std::move(c));
  }
  *out = std::move(t);
  return Status::Ok();
}

std::vector<int> paper_column_order(const std::vector<int>& configs) {
  std::vector<int> order;
  for (int id : {1, 2, 3, 5, 4, 6}) {
    for (int c : configs) {
      if (c == id) order.push_back(id);
    }
  }
  return order;
}

const char* paper_config_label(int config) {
  static constexpr const char* kLabels[] = {"No Obs", "Obs", "Comm", "Self", "OMM", "Self+OMM"};
  return config >= 1 && config <= kConfigCount ? kLabels[config - 1] : "?";
}

namespace {

std::string signed_percent(double p) {
  if (std::isnan(p)) return "-";
  std::string text = fixed_number(p, 1);
  return (p > 0 && text != "0.0" ? "+" : "") + text + "%";
}

// The columns every mean/CI triple uses in the CSVs.
void add_ci_header(CsvLine* line, const char* column) {
  line->add(std::string(column) + "_mean");
  line->add(std::string(column) + "_ci95_lo");
  line->add(std::string(column) + "_ci95_hi");
}
void add_ci(CsvLine* line, const MeanCi& ci) { line->add(ci.mean).add(ci.lo).add(ci.hi); }

}  // namespace

std::string summary_csv(const SweepTables& t) {
  CsvLine header;
  header.add("kind").add("config").add("baseline").add("name").add("conditions").add("trials");
  for (const SweepMetric& m : kMetrics) add_ci_header(&header, m.column);
  std::string out = header.str();
  for (const ConfigSummary& s : t.summary) {
    CsvLine line;
    line.add("mean").add(s.config).add("").add(config_by_id(s.config).name).add(s.conditions);
    line.add(s.trials);
    for (const MeanCi& ci : s.metrics) add_ci(&line, ci);
    out += line.str();
  }
  // The comparative rows: the percent change sits in the *_mean columns; no CI.
  for (const ConfigComparison& c : t.comparisons) {
    CsvLine line;
    line.add("percent_change").add(c.config).add(c.baseline);
    line.add(std::to_string(c.config) + " vs " + std::to_string(c.baseline));
    line.add(static_cast<int>(t.grid.condition_count())).add(t.grid.trials);
    for (double p : c.percent) line.add(p).add("").add("");
    out += line.str();
  }
  return out;
}

namespace {
// The share of trips still travelling at the horizon: their travel time counts the horizon,
// so a mean with many of them is a floor, not an average of trips (docs/sweep.md).
std::string unfinished_percent(const std::vector<MeanCi>& m, int decimals) {
  return fixed_number(100.0 * (1.0 - m[kSuccessRate].mean), decimals) + "%";
}
}  // namespace

std::string summary_md(const SweepTables& t) {
  std::string out = "# Table II: mean over all " + std::to_string(t.grid.condition_count()) +
                    " conditions, per configuration\n\n"
                    "Means over conditions and trials (" +
                    std::to_string(t.grid.trials) +
                    " trials); the 95% confidence intervals are in summary.csv. Unfinished: the "
                    "share of trips still travelling at the horizon, whose travel time counts "
                    "the horizon (a mean with many of them is a floor).\n\n"
                    "| Configuration | Travel time (s) | Unfinished | Wait time (s) | "
                    "Recalc. per vehicle | Repeat encounters | Success |\n"
                    "|---|---:|---:|---:|---:|---:|---:|\n";
  for (int id : paper_column_order(t.grid.configs)) {
    const ConfigSummary* s = t.find_summary(id);
    const auto& m = s->metrics;
    out += "| " + std::to_string(id) + ". " + config_by_id(id).name + " | " +
           fixed_number(m[kTravel].mean, 2) + " | " + unfinished_percent(m, 1) + " | " +
           fixed_number(m[kWait].mean, 2) + " | " + fixed_number(m[kRecalculations].mean, 2) +
           " | " + fixed_number(m[kRepeatEncounters].mean, 2) + " | " +
           fixed_number(100.0 * m[kSuccessRate].mean, 1) + "% |\n";
  }
  if (!t.comparisons.empty()) {
    out += "\n| Comparison | Travel time | Wait time | Recalc. |\n|---|---:|---:|---:|\n";
    for (const ConfigComparison& c : t.comparisons) {
      out += "| Config " + std::to_string(c.config) + " vs Config " + std::to_string(c.baseline) +
             " | " + signed_percent(c.percent[kTravel]) + " | " + signed_percent(c.percent[kWait]) +
             " | " + signed_percent(c.percent[kRecalculations]) + " |\n";
    }
  }
  return out;
}

std::string table1_csv(const SweepTables& t) {
  CsvLine header;
  header.add("vehicles").add("obstacles").add("pattern");
  for (const VariedKey& v : t.grid.vary) header.add(v.key);
  header.add("config").add("name").add("trials");
  for (const SweepMetric& m : kMetrics) add_ci_header(&header, m.column);
  std::string out = header.str();
  for (const ConditionStats& c : t.conditions) {
    CsvLine line;
    line.add(c.vehicles).add(c.obstacles).add(pattern_name(c.pattern));
    if (!t.grid.vary.empty()) {
      for (const std::string& value : t.grid.variant_values(c.variant))
        line.add(csv_value_of(value));
    }
    line.add(c.config);
    line.add(config_by_id(c.config).name).add(t.grid.trials);
    for (const MeanCi& ci : c.metrics) add_ci(&line, ci);
    out += line.str();
  }
  return out;
}

namespace {
// The (vehicles, obstacles, pattern, variant) rows in grid order.
template <typename F>
void for_each_row(const SweepTables& t, F&& f) {
  for (int v : t.grid.vehicles) {
    for (int o : t.grid.obstacles) {
      for (Pattern p : t.grid.patterns) {
        for (int64_t x = 0; x < t.grid.variant_count(); ++x) f(v, o, p, x);
      }
    }
  }
}

// A row's varied-key values, each after `separator`.
std::string variant_cells(const SweepTables& t, int64_t variant, const char* separator) {
  std::string out;
  if (t.grid.vary.empty()) return out;
  for (const std::string& value : t.grid.variant_values(variant)) {
    out += separator + csv_value_of(value);
  }
  return out;
}
}  // namespace

std::string table1_md(const SweepTables& t) {
  const std::vector<int> order = paper_column_order(t.grid.configs);
  std::string out = "# Table I: mean per vehicle over " + std::to_string(t.grid.trials) +
                    " trials (T = travel time s, U = trips unfinished at the horizon, W = wait "
                    "time s, R = recalculations)\n\n"
                    "The 95% confidence intervals are in table1.csv. An unfinished trip's travel "
                    "time counts the horizon, so a T with a large U is a floor.\n\n"
                    "| Cars | Obs | Pattern |";
  std::string rule = "|---:|---:|---|";
  for (const VariedKey& v : t.grid.vary) {
    out += " " + v.key + " |";
    rule += "---|";
  }
  for (int id : order) {
    const std::string label = std::string(paper_config_label(id)) + " (" + std::to_string(id) + ")";
    out += " " + label + " T | U | W | R |";
    rule += "---:|---:|---:|---:|";
  }
  out += "\n" + rule + "\n";
  for_each_row(t, [&](int v, int o, Pattern p, int64_t x) {
    out += "| " + std::to_string(v) + " | " + std::to_string(o) + " | " + short_pattern(p) +
           variant_cells(t, x, " | ") + " |";
    for (int id : order) {
      const auto& m = t.find(v, o, p, id, x)->metrics;
      out += " " + fixed_number(m[kTravel].mean, 1) + " | " + unfinished_percent(m, 0) + " | " +
             fixed_number(m[kWait].mean, 1) + " | " + fixed_number(m[kRecalculations].mean, 1) +
             " |";
    }
    out += "\n";
  });
  return out;
}

std::string table1_tex(const SweepTables& t) {
  const std::vector<int> order = paper_column_order(t.grid.configs);
  std::string cols = "|l|l|l|";
  for (size_t k = 0; k < t.grid.vary.size(); ++k) cols += "l|";
  const size_t label_columns = 3 + t.grid.vary.size();
  std::string groups;
  for (int id : order) {
    cols += "cccc|";
    groups += " & \\multicolumn{4}{c|}{\\textbf{" + std::string(paper_config_label(id)) + " (" +
              std::to_string(id) + ")}}";
  }
  const std::string last = std::to_string(label_columns + 4 * order.size());
  std::string ampersands;  // the label columns of the second header line, "& & &"
  for (size_t k = 0; k < label_columns; ++k) ampersands += k ? " &" : "&";
  std::string varied_heads;
  for (const VariedKey& v : t.grid.vary) {
    varied_heads += " & \\multirow{2}{*}{\\textbf{\\detokenize{" + v.key + "}}}";
  }
  std::string out = "% Table I as the sweep measured it (loopscope sweep; means over " +
                    std::to_string(t.grid.trials) +
                    " trials; U: the share of trips\n"
                    "% unfinished at the horizon, whose T counts the horizon).\n"
                    "\\begin{tabular}{" +
                    cols +
                    "}\n\\hline\n"
                    "\\multirow{2}{*}{\\textbf{Cars}} & \\multirow{2}{*}{\\textbf{Obs}} & "
                    "\\multirow{2}{*}{\\textbf{Pattern}}" +
                    varied_heads + groups + " \\\\\n\\cline{" + std::to_string(label_columns + 1) +
                    "-" + last + "}\n" + ampersands;
  for (size_t k = 0; k < order.size(); ++k) out += std::string(k ? " &" : "") + " T & U & W & R";
  out += " \\\\\n\\hline\n";
  int last_vehicles = -1;
  for_each_row(t, [&](int v, int o, Pattern p, int64_t x) {
    if (last_vehicles != -1 && v != last_vehicles) out += "\\hline\n";
    last_vehicles = v;
    out += std::to_string(v) + " & " + std::to_string(o) + " & " + short_pattern(p) +
           variant_cells(t, x, " & ");
    for (int id : order) {
      const auto& m = t.find(v, o, p, id, x)->metrics;
      std::string unfinished = unfinished_percent(m, 0);
      unfinished.insert(unfinished.size() - 1, "\\");  // "93\%"
      out += " & " + fixed_number(m[kTravel].mean, 1) + " & " + unfinished + " & " +
             fixed_number(m[kWait].mean, 1) + " & " + fixed_number(m[kRecalculations].mean, 1);
    }
    out += " \\\\\n";
  });
  out += "\\hline\n\\end{tabular}\n";
  return out;
}

}  // namespace loopscope
