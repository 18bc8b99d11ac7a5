#include "sim/sweep/study.h"

#include <algorithm>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "sim/base/csv.h"
#include "sim/base/file_io.h"
#include "sim/base/input_limits.h"
#include "sim/base/json_key_lines.h"
#include "sim/base/json_text.h"
#include "sim/base/number_text.h"
#include "sim/config.h"
#include "sim/sweep/records.h"
#include "sim/sweep/runner.h"

namespace loopscope {

namespace {

using json = nlohmann::ordered_json;

constexpr StudyMetric kMetrics[] = {
    {"travel_s", "Mean travel time (s)", [](const RunMetrics& m) { return m.mean_travel_s; }},
    {"wait_s", "Mean wait time (s)", [](const RunMetrics& m) { return m.mean_wait_s; }},
    {"recalculations", "Recalculations per vehicle",
     [](const RunMetrics& m) { return m.mean_recalculations; }},
    {"repeat_encounters", "Repeat encounters per vehicle (routing loops)",
     [](const RunMetrics& m) { return m.mean_repeat_encounters; }},
    {"success_rate", "Vehicles arrived (fraction)",
     [](const RunMetrics& m) { return m.success_rate; }},
    {"messages", "Messages sent per run",
     [](const RunMetrics& m) { return static_cast<double>(m.messages); }},
    {"encounters", "Encounters per vehicle", [](const RunMetrics& m) { return m.mean_encounters; }},
    {"detour_s", "Mean detour against free flow (s)",
     [](const RunMetrics& m) { return m.mean_detour_s; }},
    {"false_avoidances", "False reports believed per vehicle",
     [](const RunMetrics& m) { return m.mean_false_avoidances; }},
};

// The keys a study may not sweep: what it plays one of, or what is not a number of the model.
bool sweepable(std::string_view key) {
  return is_scenario_key(key) && key != "network" && key != "seed" && key != "trial" &&
         key != "pattern" && key != "departure_window_s";
}

bool grid_list_key(std::string_view key) { return key == "vehicles" || key == "obstacles"; }

// Messages of a study file: "<name>:<line>: <field>: <what>".
class StudyErrors {
 public:
  StudyErrors(const std::string& name, std::string_view text)
      : name_(name), lines_(json_key_lines(text)) {}
  Status at(const std::string& field, const std::string& what) const {
    std::string where = name_;
    const std::string key = field.substr(0, field.find('['));
    if (auto it = lines_.find(key); it != lines_.end()) where += ":" + std::to_string(it->second);
    return Status::InvalidArgument(where + ": " + field + ": " + what);
  }

 private:
  std::string name_;
  std::map<std::string, int> lines_;
};

// The chart's tick for a value: its text, strings unquoted, null as the infinity sign (the
// keys that take null mean "unbounded" by it).
std::string default_label(const std::string& value) {
  return value == "null" ? "\u221e" : csv_value_of(value);
}

bool csv_safe(const std::string& text) {
  return text.find_first_of(",\"\n\r") == std::string::npos;
}

// A list of values for `key`, each tried on `base`; labels default to the values.
Status read_values(const json& j, const StudyErrors& errors, const std::string& field,
                   const std::string& key, const ScenarioSettings& base,
                   std::vector<std::string>* values) {
  if (!j.is_array() || j.empty()) return errors.at(field, "must be a non-empty array of values");
  std::set<std::string> seen;
  values->clear();
  for (size_t i = 0; i < j.size(); ++i) {
    const std::string at = field + "[" + std::to_string(i) + "]";
    const std::string text = json_text(j[i]);
    if (!seen.insert(text).second) return errors.at(at, text + " is listed twice");
    ScenarioSettings trial = base;
    Status s = set_scenario_key(&trial, key, text);
    if (s.ok()) s = check_scenario(trial);
    if (!s.ok()) return errors.at(at, s.message());
    values->push_back(text);
  }
  return Status::Ok();
}

Status read_labels(const json& j, const StudyErrors& errors, const std::string& field, size_t count,
                   std::vector<std::string>* labels) {
  if (!j.is_array() || j.size() != count) {
    return errors.at(field, "must be an array of " + std::to_string(count) + " strings");
  }
  labels->clear();
  for (size_t i = 0; i < j.size(); ++i) {
    if (!j[i].is_string() || !csv_safe(j[i].get<std::string>())) {
      return errors.at(field + "[" + std::to_string(i) + "]",
                       "must be a string without commas, quotes or line breaks");
    }
    labels->push_back(j[i].get<std::string>());
  }
  return Status::Ok();
}

Status read_series(const json& j, const StudyErrors& errors, StudySpec* spec) {
  if (!j.is_object() || !j.contains("key") || !j["key"].is_string() || !j.contains("values")) {
    return errors.at("series", "must be {\"key\": a scenario key, \"values\": [...]}");
  }
  for (const auto& [key, value] : j.items()) {
    if (key != "key" && key != "values" && key != "labels") {
      return errors.at("series." + key, "is not a series field (key, values, labels)");
    }
  }
  spec->series_key = j["key"].get<std::string>();
  if (!sweepable(spec->series_key) || grid_list_key(spec->series_key) ||
      spec->series_key == spec->parameter) {
    return errors.at("series.key", "'" + spec->series_key +
                                       "' is no scenario key a series may take (docs/studies.md)");
  }
  if (Status s = read_values(j["values"], errors, "series.values", spec->series_key, spec->base,
                             &spec->series_values);
      !s.ok()) {
    return s;
  }
  if (j.contains("labels")) {
    return read_labels(j["labels"], errors, "series.labels", spec->series_values.size(),
                       &spec->series_labels);
  }
  spec->series_labels.clear();
  for (const std::string& v : spec->series_values) spec->series_labels.push_back(default_label(v));
  return Status::Ok();
}

Status read_configs(const json& j, const StudyErrors& errors, std::vector<int>* out) {
  if (!j.is_array() || j.empty()) return errors.at("configs", "must be a non-empty array of 1..6");
  out->clear();
  for (size_t i = 0; i < j.size(); ++i) {
    const std::string at = "configs[" + std::to_string(i) + "]";
    if (!j[i].is_number_integer() || j[i].get<int64_t>() < 1 ||
        j[i].get<int64_t>() > kConfigCount) {
      return errors.at(at, "must be a configuration 1..6 (got " + json_text(j[i]) + ")");
    }
    const int id = j[i].get<int>();
    if (std::find(out->begin(), out->end(), id) != out->end()) {
      return errors.at(at, std::to_string(id) + " is listed twice");
    }
    out->push_back(id);
  }
  return Status::Ok();
}

Status check_identity(const json& j, const StudyErrors& errors) {
  if (!j.contains("format") || j["format"] != kStudyFormat) {
    return errors.at("format", std::string("must be \"") + kStudyFormat + "\"");
  }
  if (!j.contains("version") || j["version"] != kStudyVersion) {
    return errors.at("version", "must be " + std::to_string(kStudyVersion));
  }
  for (const auto& [key, value] : j.items()) {
    static const std::set<std::string> kKeys = {"format", "version",   "title",  "description",
                                                "base",   "parameter", "values", "labels",
                                                "series", "configs",   "trials", "seed"};
    if (!kKeys.count(key)) {
      return errors.at(key, "is not a study field (docs/studies.md lists them)");
    }
  }
  return Status::Ok();
}

Status read_parameter(const json& j, const StudyErrors& errors, StudySpec* spec) {
  if (!j.contains("parameter") || !j["parameter"].is_string()) {
    return errors.at("parameter", "must name the scenario key the study sweeps");
  }
  spec->parameter = j["parameter"].get<std::string>();
  if (!sweepable(spec->parameter)) {
    const std::string close = closest_scenario_key(spec->parameter);
    return errors.at(
        "parameter",
        "'" + spec->parameter + "' is no scenario key a study sweeps" +
            (close.empty() || close == spec->parameter ? "" : " (did you mean " + close + "?)"));
  }
  if (!j.contains("values")) return errors.at("values", "missing");
  if (Status s =
          read_values(j["values"], errors, "values", spec->parameter, spec->base, &spec->values);
      !s.ok()) {
    return s;
  }
  if (j.contains("labels")) {
    return read_labels(j["labels"], errors, "labels", spec->values.size(), &spec->labels);
  }
  spec->labels.clear();
  for (const std::string& v : spec->values) spec->labels.push_back(default_label(v));
  return Status::Ok();
}

Status read_text_fields(const json& j, const StudyErrors& errors, StudySpec* spec) {
  for (const char* field : {"title", "description"}) {
    if (!j.contains(field)) continue;
    if (!j[field].is_string()) return errors.at(field, "must be a string");
    (std::string(field) == "title" ? spec->title : spec->description) = j[field].get<std::string>();
  }
  if (spec->title.empty()) spec->title = "Study of " + spec->parameter;
  if (j.contains("seed")) {
    if (!j["seed"].is_number_unsigned()) {
      return errors.at("seed", "must be an integer from 0 to 18446744073709551615");
    }
    spec->base.seed = j["seed"].get<uint64_t>();
  }
  if (j.contains("trials")) {
    if (!j["trials"].is_number_integer() || j["trials"].get<int64_t>() < 2 ||
        j["trials"].get<int64_t>() > limits::kMaxTrials) {
      return errors.at("trials", "must be an integer in [2, " + std::to_string(limits::kMaxTrials) +
                                     "] (a confidence interval needs two)");
    }
    spec->trials = j["trials"].get<int>();
  }
  return Status::Ok();
}

}  // namespace

int64_t StudySpec::run_count() const {
  return static_cast<int64_t>(values.size()) * static_cast<int64_t>(series_count()) *
         static_cast<int64_t>(configs.size()) * trials;
}

std::span<const StudyMetric> study_metrics() { return kMetrics; }

Status parse_study(std::string_view text, const std::string& name, StudySpec* out) {
  if (static_cast<int64_t>(text.size()) > limits::kMaxGridFileBytes) {
    return Status::LimitExceeded(name + ": the study is larger than the limit (limit " +
                                 limits::byte_text(limits::kMaxGridFileBytes) + ")");
  }
  if (const int line = limits::json_too_deep_line(text); line > 0) {
    return Status::LimitExceeded(name + ":" + std::to_string(line) + ": JSON nesting deeper than " +
                                 std::to_string(limits::kMaxJsonDepth) + " (limit " +
                                 std::to_string(limits::kMaxJsonDepth) + ")");
  }
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    return Status::InvalidArgument(name + ": not valid JSON: " + e.what());
  }
  if (!j.is_object()) return Status::InvalidArgument(name + ": a study must be a JSON object");
  const StudyErrors errors(name, text);
  StudySpec spec;
  if (Status s = check_identity(j, errors); !s.ok()) return s;
  ScenarioSource base;
  base.name = name;
  base.require_format = false;
  base.member = "base";
  Status s = parse_scenario(text, base, &spec.base);
  if (s.ok()) s = read_parameter(j, errors, &spec);
  if (s.ok() && j.contains("series")) s = read_series(j["series"], errors, &spec);
  if (s.ok() && j.contains("configs")) s = read_configs(j["configs"], errors, &spec.configs);
  if (s.ok()) s = read_text_fields(j, errors, &spec);
  if (!s.ok()) return s;
  if (spec.run_count() > limits::kMaxSweepRuns) {
    return Status::InvalidArgument(name + ": the study has more than " +
                                   std::to_string(limits::kMaxSweepRuns) + " runs (limit " +
                                   std::to_string(limits::kMaxSweepRuns) + ")");
  }
  *out = std::move(spec);
  return Status::Ok();
}

Status load_study_file(const std::string& path, StudySpec* out) {
  std::string text;
  if (Status s = read_file(path, limits::kMaxGridFileBytes, "the study file", &text); !s.ok()) {
    return s;
  }
  return parse_study(text, path, out);
}

SweepGrid study_grid(const StudySpec& spec) {
  SweepGrid g;
  const ScenarioSpec& base = spec.base.spec;
  g.vehicles = {base.vehicles};
  g.obstacles = {base.obstacles};
  g.patterns = {base.pattern};
  g.configs = spec.configs;
  g.trials = spec.trials;
  g.max_depart_s = base.max_depart_s;
  g.scenario = spec.base;
  if (!spec.series_key.empty()) g.vary.push_back({spec.series_key, spec.series_values});
  if (grid_list_key(spec.parameter)) {
    std::vector<int>& list = spec.parameter == "vehicles" ? g.vehicles : g.obstacles;
    list.clear();
    for (const std::string& v : spec.values) list.push_back(std::stoi(v));
  } else {
    g.vary.push_back({spec.parameter, spec.values});
  }
  return g;
}

namespace {

// Which value and series value a cell plays.
struct PointOf {
  const StudySpec& spec;
  const SweepGrid& grid;
  size_t value(const SweepCell& c) const {
    std::string text;
    if (spec.parameter == "vehicles") {
      text = std::to_string(c.spec.vehicles);
    } else if (spec.parameter == "obstacles") {
      text = std::to_string(c.spec.obstacles);
    } else {
      text = grid.variant_values(c.variant).back();
    }
    return static_cast<size_t>(std::find(spec.values.begin(), spec.values.end(), text) -
                               spec.values.begin());
  }
  size_t series(const SweepCell& c) const {
    if (spec.series_key.empty()) return 0;
    const std::string text = grid.variant_values(c.variant).front();
    return static_cast<size_t>(
        std::find(spec.series_values.begin(), spec.series_values.end(), text) -
        spec.series_values.begin());
  }
};

}  // namespace

Status run_study(const Network& network, const StudySpec& spec, const StudyRunOptions& options,
                 std::vector<StudyPoint>* points) {
  const SweepGrid grid = study_grid(spec);
  if (Status s = check_grid(grid); !s.ok()) return s;
  if (Status s = check_sweep_cells(network, grid, spec.base.seed); !s.ok()) return s;
  const size_t nv = spec.values.size(), ns = spec.series_count(), nc = spec.configs.size();
  // The runs of each point, in trial order (cells come in grid order).
  std::vector<std::vector<RunMetrics>> runs(nv * ns * nc);
  const PointOf of{spec, grid};
  SweepRunOptions run;
  run.seed = spec.base.seed;
  run.threads = options.threads;
  run.runs_done = options.runs_done;
  run.prepare = [](CellResult& cell) {
    for (RunMetrics& m : cell.runs) std::vector<VehicleMetrics>().swap(m.vehicles);
  };
  const Status s = run_sweep(network, grid, run, [&](CellResult&& cell) {
    const size_t point = (of.value(cell.cell) * ns + of.series(cell.cell)) * nc;
    for (size_t k = 0; k < nc; ++k) runs[point + k].push_back(std::move(cell.runs[k]));
    return Status::Ok();
  });
  if (!s.ok()) return s;
  points->clear();
  std::vector<double> values;
  for (size_t p = 0; p < runs.size(); ++p) {
    StudyPoint point;
    point.value = p / (ns * nc);
    point.series = (p / nc) % ns;
    point.config = spec.configs[p % nc];
    point.trials = static_cast<int>(runs[p].size());
    for (const StudyMetric& m : kMetrics) {
      values.clear();
      for (const RunMetrics& r : runs[p]) values.push_back(m.get(r));
      point.metrics.push_back(mean_ci95(values));
    }
    points->push_back(std::move(point));
  }
  return Status::Ok();
}

std::string study_csv(const StudySpec& spec, std::span<const StudyPoint> points) {
  CsvLine header;
  header.add("parameter").add("value").add("label").add("series").add("series_label");
  header.add("config").add("config_name").add("trials");
  for (const StudyMetric& m : kMetrics) {
    header.add(std::string(m.column) + "_mean");
    header.add(std::string(m.column) + "_ci95_lo");
    header.add(std::string(m.column) + "_ci95_hi");
  }
  std::string out = header.str();
  for (const StudyPoint& p : points) {
    CsvLine line;
    line.add(spec.parameter).add(csv_value_of(spec.values[p.value])).add(spec.labels[p.value]);
    if (spec.series_key.empty()) {
      line.add("").add("");
    } else {
      line.add(csv_value_of(spec.series_values[p.series])).add(spec.series_labels[p.series]);
    }
    line.add(p.config).add(config_by_id(p.config).name).add(p.trials);
    for (const MeanCi& ci : p.metrics) line.add(ci.mean).add(ci.lo).add(ci.hi);
    out += line.str();
  }
  return out;
}

namespace {

std::string line_name(const StudySpec& spec, size_t series, int config) {
  std::string name = "Config " + std::to_string(config) + " (" + config_by_id(config).name + ")";
  if (spec.series_key.empty()) return name;
  return spec.series_labels[series] + ", " + name;
}

std::string mean_ci_text(const MeanCi& ci) {
  return fixed_number(ci.mean, 2) + " [" + fixed_number(ci.lo, 2) + ", " + fixed_number(ci.hi, 2) +
         "]";
}

// One metric as a table: a row per value, a column per line.
std::string metric_table(const StudySpec& spec, std::span<const StudyPoint> points, size_t m) {
  const size_t lines = spec.series_count() * spec.configs.size();
  std::string out = "## " + std::string(kMetrics[m].title) + "\n\n| " + spec.parameter + " |";
  std::string rule = "|---|";
  for (size_t k = 0; k < lines; ++k) {
    out += " " + line_name(spec, k / spec.configs.size(), points[k].config) + " |";
    rule += "---:|";
  }
  out += "\n" + rule + "\n";
  for (size_t v = 0; v < spec.values.size(); ++v) {
    out += "| " + spec.labels[v] + " |";
    for (size_t k = 0; k < lines; ++k)
      out += " " + mean_ci_text(points[v * lines + k].metrics[m]) + " |";
    out += "\n";
  }
  return out + "\n";
}

}  // namespace

std::string study_summary_md(const StudySpec& spec, std::span<const StudyPoint> points) {
  const ScenarioSpec& base = spec.base.spec;
  std::string out = "# " + spec.title + "\n\n";
  if (!spec.description.empty()) out += spec.description + "\n\n";
  std::string values;
  for (const std::string& label : spec.labels) values += (values.empty() ? "" : ", ") + label;
  out += "- Parameter: `" + spec.parameter + "` = " + values + "\n";
  if (!spec.series_key.empty()) {
    std::string series;
    for (const std::string& label : spec.series_labels)
      series += (series.empty() ? "" : ", ") + label;
    out += "- Series: `" + spec.series_key + "` = " + series + "\n";
  }
  std::string configs;
  for (int id : spec.configs) {
    configs +=
        (configs.empty() ? "" : ", ") + std::to_string(id) + " (" + config_by_id(id).name + ")";
  }
  out += "- Configurations: " + configs + "\n";
  out += "- Scenario: " + std::to_string(base.vehicles) + " vehicles, " +
         std::to_string(base.obstacles) + " obstacles, " + pattern_name(base.pattern) +
         "; keys that differ from the paper's: `" + scenario_changes_json(spec.base) + "`\n";
  out += "- Trials: " + std::to_string(spec.trials) + " per point (master seed " +
         std::to_string(spec.base.seed) + "; every value of a trial plays the same draw), " +
         std::to_string(spec.run_count()) + " runs\n\n";
  out +=
      "Each cell: the mean over trials of the run means, and its 95% confidence interval "
      "(Student t, docs/sweep.md). study.csv has every metric.\n\n";
  for (size_t m = 0; m < 6; ++m) out += metric_table(spec, points, m);
  return out;
}

}  // namespace loopscope
