#include "render/charts/study_chart_data.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "render/draw/palette.h"
#include "sim/base/csv.h"
#include "sim/base/file_io.h"
#include "sim/config.h"
#include "sim/sweep/study.h"

namespace loopscope {

namespace {

// A study.csv larger than this is refused before it is read (a 10,000-point study is 3 MB).
constexpr int64_t kMaxStudyCsvBytes = int64_t{256} << 20;

Status column(const CsvTable& table, const std::string& path, const std::string& name,
              size_t* out) {
  const auto it = std::find(table.header.begin(), table.header.end(), name);
  if (it == table.header.end()) {
    return Status::Corrupt(path + ":1: no column '" + name + "': not a study.csv");
  }
  *out = static_cast<size_t>(it - table.header.begin());
  return Status::Ok();
}

}  // namespace

Status read_study_csv(const std::string& path, std::vector<StudyChartRow>* out) {
  std::string text;
  if (Status s = read_file(path, kMaxStudyCsvBytes, "the study's CSV", &text); !s.ok()) return s;
  CsvTable table;
  if (Status s = parse_csv(text, path, &table); !s.ok()) return s;
  size_t parameter = 0, label = 0, series = 0, config = 0;
  Status s = column(table, path, "parameter", &parameter);
  if (s.ok()) s = column(table, path, "label", &label);
  if (s.ok()) s = column(table, path, "series_label", &series);
  if (s.ok()) s = column(table, path, "config", &config);
  std::vector<size_t> metric_columns;
  for (const StudyMetric& m : study_metrics()) {
    for (const char* suffix : {"_mean", "_ci95_lo", "_ci95_hi"}) {
      size_t c = 0;
      if (s.ok()) s = column(table, path, std::string(m.column) + suffix, &c);
      metric_columns.push_back(c);
    }
  }
  if (!s.ok()) return s;
  out->clear();
  for (size_t r = 0; r < table.rows.size(); ++r) {
    const auto& f = table.rows[r];
    const int line = table.row_lines[r];
    StudyChartRow row{f[parameter], f[label], f[series], 0, {}, {}, {}};
    int64_t id = 0;
    if (s = csv_int(f[config], path, line, "config", &id); !s.ok()) return s;
    if (id < 1 || id > kConfigCount) {
      return Status::Corrupt(path + ":" + std::to_string(line) + ": field 'config': not 1..6");
    }
    row.config = static_cast<int>(id);
    for (size_t k = 0; k < metric_columns.size(); ++k) {
      double v = 0.0;
      if (s = csv_double(f[metric_columns[k]], path, line, table.header[metric_columns[k]], &v);
          !s.ok()) {
        return s;
      }
      (k % 3 == 0 ? row.mean : k % 3 == 1 ? row.lo : row.hi).push_back(v);
    }
    out->push_back(std::move(row));
  }
  if (out->empty()) return Status::Corrupt(path + ": a study.csv without rows");
  return Status::Ok();
}

LineChartSpec make_study_chart(const std::vector<StudyChartRow>& rows, size_t metric,
                               const std::string& title) {
  LineChartSpec spec;
  const StudyMetric& m = study_metrics()[metric];
  spec.title = title.empty() ? m.title : title + ": " + m.title;
  spec.x_label = rows.front().parameter;
  spec.y_label = m.title;
  // Ticks and lines in the order the file first names them.
  std::vector<std::string> ticks;
  std::vector<std::pair<std::string, int>> lines;
  for (const StudyChartRow& r : rows) {
    if (std::find(ticks.begin(), ticks.end(), r.label) == ticks.end()) ticks.push_back(r.label);
    const std::pair<std::string, int> line{r.series_label, r.config};
    if (std::find(lines.begin(), lines.end(), line) == lines.end()) lines.push_back(line);
  }
  for (const std::string& t : ticks) spec.categories.push_back({t});
  const bool series =
      std::any_of(lines.begin(), lines.end(), [](const auto& l) { return !l.first.empty(); });
  const double nan = std::nan("");
  for (size_t k = 0; k < lines.size(); ++k) {
    LineSeries s;
    const int config = lines[k].second;
    s.label = (series ? lines[k].first + ", " : "") + "Config " + std::to_string(config) + " (" +
              config_by_id(config).name + ")";
    s.color = series ? series_color(static_cast<int>(k)) : config_color(config);
    s.marker = series_marker(static_cast<int>(k));
    s.y.assign(ticks.size(), nan);
    s.lo.assign(ticks.size(), nan);
    s.hi.assign(ticks.size(), nan);
    for (const StudyChartRow& r : rows) {
      if (r.series_label != lines[k].first || r.config != config) continue;
      const size_t x =
          static_cast<size_t>(std::find(ticks.begin(), ticks.end(), r.label) - ticks.begin());
      s.y[x] = r.mean[metric];
      s.lo[x] = r.lo[metric];
      s.hi[x] = r.hi[metric];
    }
    spec.series.push_back(std::move(s));
  }
  return spec;
}

bool study_metric_varies(const std::vector<StudyChartRow>& rows, size_t metric) {
  return std::any_of(rows.begin(), rows.end(),
                     [&](const StudyChartRow& r) { return r.mean[metric] != 0.0; });
}

}  // namespace loopscope
