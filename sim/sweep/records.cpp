#include "sim/sweep/records.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <map>

#include <nlohmann/json.hpp>

#include "sim/base/csv.h"
#include "sim/base/json_text.h"
#include "sim/config.h"
#include "sim/scenario_file.h"

namespace loopscope {

namespace {
constexpr const char* kRunsColumns[] = {"run",
                                        "cell",
                                        "vehicles",
                                        "obstacles",
                                        "pattern",
                                        "trial",
                                        "config",
                                        "config_name",
                                        "seed",
                                        "end_s",
                                        "mean_travel_s",
                                        "mean_wait_s",
                                        "mean_recalculations",
                                        "mean_encounters",
                                        "mean_repeat_encounters",
                                        "mean_backtracks",
                                        "mean_distance_m",
                                        "success_rate",
                                        "messages",
                                        "message_bytes",
                                        "master_seed",
                                        "command"};
constexpr const char* kVehicleColumns[] = {
    "run",        "vehicles",   "obstacles", "pattern",        "trial",       "config",
    "vehicle",    "travel_s",   "wait_s",    "recalculations", "encounters",  "repeat_encounters",
    "backtracks", "distance_m", "finished",  "source",         "destination", "depart_s"};

// The scenario's keys as dotted names ("memory.policy") and their JSON values.
void flatten(const nlohmann::json& j, const std::string& prefix,
             std::map<std::string, std::string>* out) {
  for (const auto& [key, value] : j.items()) {
    const std::string name = prefix.empty() ? key : prefix + "." + key;
    if (value.is_object()) {
      flatten(value, name, out);
    } else {
      (*out)[name] = json_text(value);
    }
  }
}

std::map<std::string, std::string> scenario_keys(const ScenarioSettings& settings) {
  std::map<std::string, std::string> keys;
  flatten(nlohmann::json::parse(scenario_json(settings, -1)), "", &keys);
  return keys;
}

// A --set VALUE as a shell word: a JSON string bare when it reads back as that string.
std::string shell_word(const std::string& json_value) {
  std::string word = json_value;
  if (word.size() >= 2 && word.front() == '"')
    word = nlohmann::json::parse(word).get<std::string>();
  for (char c : word) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && !std::strchr("._-/+:,=", c)) {
      std::string quoted = "'";
      for (char d : word) quoted += d == '\'' ? std::string("'\\''") : std::string(1, d);
      return quoted + "'";
    }
  }
  return word;
}

template <size_t N>
std::string header_of(const char* const (&columns)[N]) {
  CsvLine line;
  for (const char* c : columns) line.add(c);
  return line.str();
}
}  // namespace

std::vector<RunRecord> cell_records(const SweepGrid& grid, const CellResult& result,
                                    uint64_t master_seed) {
  std::vector<RunRecord> records;
  const auto configs = static_cast<int64_t>(grid.configs.size());
  for (size_t k = 0; k < result.runs.size(); ++k) {
    RunRecord r;
    r.run = result.cell.index * configs + static_cast<int64_t>(k);
    r.cell = result.cell.index;
    r.vehicles = result.cell.spec.vehicles;
    r.obstacles = result.cell.spec.obstacles;
    r.pattern = result.cell.spec.pattern;
    r.variant = result.cell.variant;
    r.trial = result.cell.trial;
    r.config = grid.configs[k];
    r.seed = result.seed;
    r.master_seed = master_seed;
    r.metrics = result.runs[k];
    // Release the per-vehicle values (clear() would keep their storage): a 100,000-run sweep
    // keeps its records for the tables, and only vehicles.csv needs the vehicles.
    std::vector<VehicleMetrics>().swap(r.metrics.vehicles);
    records.push_back(std::move(r));
  }
  return records;
}

std::string runs_csv_header() { return header_of(kRunsColumns); }
std::string vehicles_csv_header() { return header_of(kVehicleColumns); }

namespace {
// Where a grid's varied-key columns go: after `trial`.
constexpr size_t kVariedColumnsAt = 6;
}  // namespace

std::string runs_csv_header(const SweepGrid& grid) {
  CsvLine line;
  for (size_t c = 0; c < std::size(kRunsColumns); ++c) {
    if (c == kVariedColumnsAt) {
      for (const VariedKey& v : grid.vary) line.add(v.key);
    }
    line.add(kRunsColumns[c]);
  }
  return line.str();
}

std::string csv_value_of(const std::string& json_value) {
  if (json_value.size() >= 2 && json_value.front() == '"' && json_value.back() == '"') {
    return json_value.substr(1, json_value.size() - 2);
  }
  return json_value;
}

void append_runs_csv_row(const RunRecord& r, std::string* out) {
  const SweepGrid paper;
  RunCommandLines commands(paper);
  append_runs_csv_row(commands, r, out);
}

namespace {
// " --network N --set key=value ...": every key the scenario of a variant's cells gives a
// value the paper's does not: the grid's base scenario, its departure window, and the
// variant's values of its varied keys.
std::string scenario_flags(const SweepGrid& grid, int64_t variant) {
  ScenarioSettings cell = grid.scenario;
  cell.spec.max_depart_s = grid.max_depart_s;
  const std::vector<std::string> values = grid.variant_values(variant);
  for (size_t k = 0; k < values.size(); ++k) {
    if (!set_scenario_key(&cell, grid.vary[k].key, values[k]).ok()) continue;
  }
  static const std::map<std::string, std::string> paper = scenario_keys(ScenarioSettings{});
  // The command line's own flags say these; a run's network is its --network.
  static const char* const kOwnFlags[] = {"format",   "version",   "seed",    "trial",
                                          "vehicles", "obstacles", "pattern", "network"};
  std::string flags;
  if (!cell.network.empty())
    flags += " --network " + shell_word(nlohmann::json(cell.network).dump());
  for (const auto& [key, value] : scenario_keys(cell)) {
    if (std::find(std::begin(kOwnFlags), std::end(kOwnFlags), key) != std::end(kOwnFlags)) continue;
    const auto it = paper.find(key);
    if (it != paper.end() && it->second == value) continue;
    flags += " --set " + key + "=" + shell_word(value);
  }
  return flags;
}
}  // namespace

std::string RunCommandLines::operator()(const RunRecord& r) {
  const std::string line = "loopscope run --seed " + std::to_string(r.master_seed) +
                           " --vehicles " + std::to_string(r.vehicles) + " --obstacles " +
                           std::to_string(r.obstacles) + " --pattern " + pattern_name(r.pattern) +
                           " --trial " + std::to_string(r.trial) + " --config " +
                           std::to_string(r.config);
  const std::lock_guard<std::mutex> lock(mutex_);
  auto it = scenario_flags_.find(r.variant);
  if (it == scenario_flags_.end()) {
    it = scenario_flags_.emplace(r.variant, scenario_flags(grid_, r.variant)).first;
  }
  return line + it->second;
}

void append_runs_csv_row(RunCommandLines& commands, const RunRecord& r, std::string* out) {
  const SweepGrid& grid = commands.grid();
  const RunMetrics& m = r.metrics;
  CsvLine line;
  line.add(r.run).add(r.cell).add(r.vehicles).add(r.obstacles).add(pattern_name(r.pattern));
  line.add(r.trial);
  if (!grid.vary.empty()) {
    for (const std::string& value : grid.variant_values(r.variant)) line.add(csv_value_of(value));
  }
  line.add(r.config).add(config_by_id(r.config).name).add(r.seed);
  line.add(m.end_s).add(m.mean_travel_s).add(m.mean_wait_s).add(m.mean_recalculations);
  line.add(m.mean_encounters).add(m.mean_repeat_encounters).add(m.mean_backtracks);
  line.add(m.mean_distance_m).add(m.success_rate).add(m.messages).add(m.message_bytes);
  line.add(r.master_seed).add(commands(r));
  out->append(line.str());
}

void append_vehicles_csv_rows(const RunRecord& r, std::span<const VehicleMetrics> vehicles,
                              std::string* out, const NodeNames* names) {
  for (size_t i = 0; i < vehicles.size(); ++i) {
    const VehicleMetrics& v = vehicles[i];
    CsvLine line;
    line.add(r.run).add(r.vehicles).add(r.obstacles).add(pattern_name(r.pattern)).add(r.trial);
    line.add(r.config).add(static_cast<int64_t>(i)).add(v.travel_s).add(v.wait_s);
    line.add(v.recalculations).add(v.encounters).add(v.repeat_encounters).add(v.backtracks);
    line.add(v.distance_m).add(v.finished ? 1 : 0);
    line.add(names ? (*names)(v.source) : std::to_string(v.source));
    line.add(names ? (*names)(v.destination) : std::to_string(v.destination)).add(v.depart_s);
    out->append(line.str());
  }
}

namespace {
Status parse_runs_table(const CsvTable& table, const std::string& name,
                        std::vector<RunRecord>* out);
}  // namespace

Status parse_runs_csv(std::string_view text, const std::string& name, std::vector<RunRecord>* out) {
  CsvTable table;
  if (Status s = parse_csv(text, name, &table); !s.ok()) return s;
  return parse_runs_table(table, name, out);
}

Status parse_runs_csv(std::string_view text, const std::string& name, const SweepGrid& grid,
                      std::vector<RunRecord>* out) {
  CsvTable table;
  if (Status s = parse_csv(text, name, &table); !s.ok()) return s;
  const size_t n = grid.vary.size();
  if (n > 0) {
    for (size_t k = 0; k < n; ++k) {
      const size_t c = kVariedColumnsAt + k;
      if (c >= table.header.size() || table.header[c] != grid.vary[k].key) {
        return Status::Corrupt(name + ":1: column " + std::to_string(c + 1) +
                               " must be the varied key '" + grid.vary[k].key + "'");
      }
    }
    const auto drop = [&](std::vector<std::string>& fields) {
      const auto at = fields.begin() + static_cast<std::ptrdiff_t>(kVariedColumnsAt);
      fields.erase(at, at + static_cast<std::ptrdiff_t>(n));
    };
    drop(table.header);
    for (auto& row : table.rows) drop(row);
  }
  if (Status s = parse_runs_table(table, name, out); !s.ok()) return s;
  const int64_t variants = grid.variant_count();
  for (RunRecord& r : *out) r.variant = (r.cell / grid.trials) % variants;
  return Status::Ok();
}

namespace {
Status parse_runs_table(const CsvTable& table, const std::string& name,
                        std::vector<RunRecord>* out) {
  const std::string header = runs_csv_header();
  const std::vector<std::string_view> expected =
      split_csv_line(std::string_view(header).substr(0, header.size() - 1));
  if (table.header.size() != expected.size()) {
    return Status::Corrupt(name + ":1: not a runs.csv header (" +
                           std::to_string(table.header.size()) + " columns, expected " +
                           std::to_string(expected.size()) + ")");
  }
  for (size_t c = 0; c < expected.size(); ++c) {
    if (table.header[c] != expected[c]) {
      return Status::Corrupt(name + ":1: column " + std::to_string(c + 1) + " is '" +
                             table.header[c] + "', expected '" + std::string(expected[c]) + "'");
    }
  }
  std::vector<RunRecord> records;
  records.reserve(table.rows.size());
  for (size_t i = 0; i < table.rows.size(); ++i) {
    const auto& f = table.rows[i];
    const int line = table.row_lines[i];
    RunRecord r;
    RunMetrics& m = r.metrics;
    int64_t v = 0;
    auto int_field = [&](size_t col, auto* target) {
      Status s = csv_int(f[col], name, line, expected[col], &v);
      if (s.ok()) {
        if (v < INT32_MIN || v > INT32_MAX) {
          return Status::Corrupt(name + ":" + std::to_string(line) + ": field '" +
                                 std::string(expected[col]) + "': out of range");
        }
        *target = static_cast<std::remove_pointer_t<decltype(target)>>(v);
      }
      return s;
    };
    auto num = [&](size_t col, double* target) {
      return csv_double(f[col], name, line, expected[col], target);
    };
    Status s;
    if (s = csv_int(f[0], name, line, expected[0], &r.run); !s.ok()) return s;
    if (s = csv_int(f[1], name, line, expected[1], &r.cell); !s.ok()) return s;
    if (s = int_field(2, &r.vehicles); !s.ok()) return s;
    if (s = int_field(3, &r.obstacles); !s.ok()) return s;
    if (!parse_pattern(f[4], &r.pattern)) {
      return Status::Corrupt(name + ":" + std::to_string(line) + ": field 'pattern': '" + f[4] +
                             "' is not left-right, random or od");
    }
    if (s = int_field(5, &r.trial); !s.ok()) return s;
    if (s = int_field(6, &r.config); !s.ok()) return s;
    if (r.config < 1 || r.config > kConfigCount || f[7] != config_by_id(r.config).name) {
      return Status::Corrupt(name + ":" + std::to_string(line) + ": field 'config_name': '" + f[7] +
                             "' does not name configuration '" + f[6] + "'");
    }
    if (s = csv_uint(f[8], name, line, expected[8], &r.seed); !s.ok()) return s;
    double* doubles[] = {
        &m.end_s,           &m.mean_travel_s,          &m.mean_wait_s,     &m.mean_recalculations,
        &m.mean_encounters, &m.mean_repeat_encounters, &m.mean_backtracks, &m.mean_distance_m,
        &m.success_rate};
    for (size_t k = 0; k < std::size(doubles); ++k) {
      if (s = num(9 + k, doubles[k]); !s.ok()) return s;
    }
    if (s = int_field(18, &m.messages); !s.ok()) return s;
    if (s = int_field(19, &m.message_bytes); !s.ok()) return s;
    if (s = csv_uint(f[20], name, line, expected[20], &r.master_seed); !s.ok()) return s;
    records.push_back(std::move(r));
  }
  *out = std::move(records);
  return Status::Ok();
}
}  // namespace

}  // namespace loopscope
