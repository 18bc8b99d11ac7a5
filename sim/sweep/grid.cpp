#include "sim/sweep/grid.h"

#include <algorithm>
#include <cassert>
#include <charconv>
#include <cmath>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/base/file_io.h"
#include "sim/base/input_limits.h"
#include "sim/base/json_text.h"
#include "sim/config.h"

namespace loopscope {

bool is_grid_dimension_key(std::string_view key) {
  static constexpr std::string_view kOwn[] = {
      "network", "seed", "trial", "vehicles", "obstacles", "pattern", "departure_window_s"};
  return std::find(std::begin(kOwn), std::end(kOwn), key) != std::end(kOwn);
}

int64_t SweepGrid::variant_count() const {
  int64_t n = 1;
  for (const VariedKey& v : vary) {
    n *= static_cast<int64_t>(v.values.size());
    if (n > limits::kMaxSweepRuns) return limits::kMaxSweepRuns + 1;  // check_grid refuses it
  }
  return n;
}

int64_t SweepGrid::condition_count() const {
  return static_cast<int64_t>(vehicles.size()) * static_cast<int64_t>(obstacles.size()) *
         static_cast<int64_t>(patterns.size()) * variant_count();
}

int64_t SweepGrid::cell_count() const { return condition_count() * trials; }

std::vector<std::string> SweepGrid::variant_values(int64_t v) const {
  std::vector<std::string> out(vary.size());
  for (size_t k = vary.size(); k-- > 0;) {  // the last key fastest
    const auto n = static_cast<int64_t>(vary[k].values.size());
    out[k] = vary[k].values[static_cast<size_t>(v % n)];
    v /= n;
  }
  return out;
}

SweepCell sweep_cell(const SweepGrid& grid, int64_t cell_index) {
  SweepCell c;
  c.index = cell_index;
  c.trial = static_cast<int>(cell_index % grid.trials);
  int64_t rest = cell_index / grid.trials;
  c.condition = rest;
  const int64_t nv = grid.variant_count();
  c.variant = rest % nv;
  rest /= nv;
  const auto np = static_cast<int64_t>(grid.patterns.size());
  const auto no = static_cast<int64_t>(grid.obstacles.size());
  c.settings = grid.scenario;
  const std::vector<std::string> values = grid.variant_values(c.variant);
  for (size_t k = 0; k < values.size(); ++k) {
    [[maybe_unused]] const Status s = set_scenario_key(&c.settings, grid.vary[k].key, values[k]);
    assert(s.ok() && "check_grid has tried every value");
  }
  ScenarioSpec& spec = c.settings.spec;
  spec.pattern = grid.patterns[static_cast<size_t>(rest % np)];
  rest /= np;
  spec.obstacles = grid.obstacles[static_cast<size_t>(rest % no)];
  rest /= no;
  spec.vehicles = grid.vehicles[static_cast<size_t>(rest)];
  spec.max_depart_s = grid.max_depart_s;
  c.spec = spec;
  return c;
}

namespace {

template <typename T>
Status check_list(const std::vector<T>& list, const char* field, T min, T max) {
  if (list.empty())
    return Status::InvalidArgument(std::string(field) + ": must list at least one value");
  std::set<T> seen;  // not a pairwise test: a 1 MiB grid can list 200,000 values
  for (size_t i = 0; i < list.size(); ++i) {
    if (list[i] < min || list[i] > max) {
      return Status::InvalidArgument(std::string(field) + ": " + std::to_string(list[i]) +
                                     " is out of range [" + std::to_string(min) + ", " +
                                     std::to_string(max) + "]");
    }
    if (!seen.insert(list[i]).second) {
      return Status::InvalidArgument(std::string(field) + ": " + std::to_string(list[i]) +
                                     " is listed twice");
    }
  }
  return Status::Ok();
}

// What a grid JSON integer may be before check_grid's per-field limits look at it.
constexpr int kMaxCount = 1000000;

// "vary": known keys that are not the grid's own, each once, with distinct values that each
// make a possible scenario.
Status check_varied_keys(const SweepGrid& g) {
  if (Status s = check_scenario(g.scenario); !s.ok()) return s.prefixed("scenario: ");
  std::set<std::string> keys;
  for (const VariedKey& v : g.vary) {
    const std::string field = "vary." + v.key;
    if (!is_scenario_key(v.key)) {
      const std::string close = closest_scenario_key(v.key);
      return Status::InvalidArgument(field + ": unknown key" +
                                     (close.empty() ? "" : " (did you mean " + close + "?)"));
    }
    if (is_grid_dimension_key(v.key)) {
      return Status::InvalidArgument(field + ": is the grid's own field: list its values there");
    }
    if (!keys.insert(v.key).second) return Status::InvalidArgument(field + ": is listed twice");
    if (v.values.empty()) return Status::InvalidArgument(field + ": must list at least one value");
    std::set<std::string> seen;
    for (size_t i = 0; i < v.values.size(); ++i) {
      const std::string at = field + "[" + std::to_string(i) + "]";
      if (!seen.insert(v.values[i]).second) {
        return Status::InvalidArgument(at + ": " + v.values[i] + " is listed twice");
      }
      ScenarioSettings trial = g.scenario;
      Status s = set_scenario_key(&trial, v.key, v.values[i]);
      if (s.ok()) s = check_scenario(trial);
      if (!s.ok()) return s.prefixed(at + ": ");
    }
  }
  return Status::Ok();
}

}  // namespace

Status check_grid(const SweepGrid& g) {
  if (Status s = check_list(g.vehicles, "vehicles", 1, limits::kMaxVehicles); !s.ok()) return s;
  if (Status s = check_list(g.obstacles, "obstacles", 0, limits::kMaxObstacles); !s.ok()) return s;
  if (Status s = check_list(g.configs, "configs", 1, kConfigCount); !s.ok()) return s;
  if (g.patterns.empty()) return Status::InvalidArgument("patterns: must list at least one value");
  for (size_t i = 0; i < g.patterns.size(); ++i) {
    for (size_t j = 0; j < i; ++j) {
      if (g.patterns[i] == g.patterns[j]) {
        return Status::InvalidArgument(std::string("patterns: ") + pattern_name(g.patterns[i]) +
                                       " is listed twice");
      }
    }
  }
  if (g.trials < 1) {
    return Status::InvalidArgument("trials: must be at least 1 (got " + std::to_string(g.trials) +
                                   ")");
  }
  if (g.trials > limits::kMaxTrials) {
    return Status::InvalidArgument("trials: " + std::to_string(g.trials) + " is too many (limit " +
                                   std::to_string(limits::kMaxTrials) + ")");
  }
  if (!std::isfinite(g.max_depart_s) || g.max_depart_s < 0) {
    return Status::InvalidArgument("max_depart_s: must be a finite number >= 0");
  }
  if (g.max_depart_s > limits::kMaxSeconds) {
    return Status::InvalidArgument("max_depart_s: too large (limit " +
                                   std::to_string(static_cast<int64_t>(limits::kMaxSeconds)) + ")");
  }
  if (Status s = check_varied_keys(g); !s.ok()) return s;
  // Every run is kept in memory until the tables are written: refuse absurd grids up front.
  // The lists are at most 100,000 long each, and the variants are capped, so the product
  // cannot overflow before the test.
  if (g.variant_count() > limits::kMaxSweepRuns) {
    return Status::InvalidArgument("vary: more than " + std::to_string(limits::kMaxSweepRuns) +
                                   " combinations (limit " + std::to_string(limits::kMaxSweepRuns) +
                                   ")");
  }
  const int64_t per_trial = g.condition_count() * static_cast<int64_t>(g.configs.size());
  if (per_trial > limits::kMaxSweepRuns / g.trials) {
    return Status::InvalidArgument("the grid has more than " +
                                   std::to_string(limits::kMaxSweepRuns) + " runs (limit " +
                                   std::to_string(limits::kMaxSweepRuns) + ")");
  }
  return Status::Ok();
}

namespace {

Status field_error(const std::string& name, const std::string& field, const std::string& why) {
  return Status::InvalidArgument(name + ": field '" + field + "': " + why);
}

Status read_int(const nlohmann::json& j, const std::string& name, const std::string& field,
                int* out) {
  if (!j.is_number_integer()) return field_error(name, field, "must be an integer");
  const auto v = j.get<int64_t>();
  if (v < -kMaxCount || v > kMaxCount) return field_error(name, field, "is out of range");
  *out = static_cast<int>(v);
  return Status::Ok();
}

Status read_int_list(const nlohmann::json& j, const std::string& name, const std::string& field,
                     std::vector<int>* out) {
  if (!j.is_array()) return field_error(name, field, "must be an array of integers");
  std::vector<int> list;
  for (size_t i = 0; i < j.size(); ++i) {
    int v = 0;
    if (Status s = read_int(j[i], name, field + "[" + std::to_string(i) + "]", &v); !s.ok()) {
      return s;
    }
    list.push_back(v);
  }
  *out = std::move(list);
  return Status::Ok();
}

// "scenario": scenario-file keys (docs/scenario.md), lines and all, but the grid's own.
Status read_grid_scenario(std::string_view text, const std::string& name, const nlohmann::json& j,
                          ScenarioSettings* out) {
  if (!j.is_object()) return field_error(name, "scenario", "must be an object of scenario keys");
  for (const auto& [key, value] : j.items()) {
    if (is_grid_dimension_key(key)) {
      return field_error(name, "scenario." + key, "is the grid's own field: set it there");
    }
  }
  ScenarioSource source;
  source.name = name;
  source.require_format = false;
  source.member = "scenario";
  return parse_scenario(text, source, out);
}

// "vary": {"key": [values...], ...}, in the order written (the first key slowest), so read
// from the text again with its order kept.
Status read_vary(std::string_view text, const std::string& name, std::vector<VariedKey>* out) {
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(text)["vary"];
  if (!j.is_object()) {
    return field_error(name, "vary", "must be an object of scenario keys and value lists");
  }
  out->clear();
  for (const auto& [key, values] : j.items()) {
    if (!values.is_array()) return field_error(name, "vary." + key, "must be an array of values");
    VariedKey v;
    v.key = key;
    for (const auto& value : values) v.values.push_back(json_text(value));
    out->push_back(std::move(v));
  }
  return Status::Ok();
}

}  // namespace

Status parse_grid_json(std::string_view text, const std::string& name, SweepGrid* out) {
  if (static_cast<int64_t>(text.size()) > limits::kMaxGridFileBytes) {
    return Status::LimitExceeded(name + ": the grid is larger than the limit (limit " +
                                 limits::byte_text(limits::kMaxGridFileBytes) + ")");
  }
  if (const int line = limits::json_too_deep_line(text); line > 0) {
    return Status::LimitExceeded(name + ":" + std::to_string(line) + ": JSON nesting deeper than " +
                                 std::to_string(limits::kMaxJsonDepth) + " (limit " +
                                 std::to_string(limits::kMaxJsonDepth) + ")");
  }
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // nlohmann's message carries the line and column.
    return Status::InvalidArgument(name + ": not valid JSON: " + e.what());
  } catch (const nlohmann::json::exception& e) {  // out_of_range: a number such as 1e999
    return Status::InvalidArgument(name + ": not valid JSON: a number overflows a double (" +
                                   e.what() + ")");
  }
  if (!j.is_object()) return Status::InvalidArgument(name + ": must be a JSON object");
  SweepGrid g;
  for (const auto& [key, value] : j.items()) {
    Status s;
    if (key == "vehicles") {
      s = read_int_list(value, name, key, &g.vehicles);
    } else if (key == "obstacles") {
      s = read_int_list(value, name, key, &g.obstacles);
    } else if (key == "configs") {
      s = read_int_list(value, name, key, &g.configs);
    } else if (key == "trials") {
      s = read_int(value, name, key, &g.trials);
    } else if (key == "max_depart_s") {
      if (!value.is_number()) return field_error(name, key, "must be a number");
      g.max_depart_s = value.get<double>();
    } else if (key == "patterns") {
      if (!value.is_array()) return field_error(name, key, "must be an array of pattern names");
      g.patterns.clear();
      for (size_t i = 0; i < value.size(); ++i) {
        Pattern p;
        if (!value[i].is_string() || !parse_pattern(value[i].get<std::string>(), &p)) {
          return field_error(name, key + "[" + std::to_string(i) + "]",
                             "must be \"left-right\" or \"random\"");
        }
        g.patterns.push_back(p);
      }
    } else if (key == "scenario") {
      s = read_grid_scenario(text, name, value, &g.scenario);
    } else if (key == "vary") {
      s = read_vary(text, name, &g.vary);
    } else {
      return field_error(name, key,
                         "is not a grid field (vehicles, obstacles, patterns, configs, trials, "
                         "max_depart_s, scenario, vary)");
    }
    if (!s.ok()) return s;
  }
  if (Status s = check_grid(g); !s.ok()) return s.prefixed(name + ": ");
  *out = std::move(g);
  return Status::Ok();
}

Status load_grid_json(const std::string& path, SweepGrid* out) {
  std::string text;
  if (Status s = read_file(path, limits::kMaxGridFileBytes, "the grid file", &text); !s.ok())
    return s;
  return parse_grid_json(text, path, out);
}

nlohmann::ordered_json grid_to_json(const SweepGrid& g) {
  nlohmann::ordered_json j;
  j["vehicles"] = g.vehicles;
  j["obstacles"] = g.obstacles;
  j["patterns"] = nlohmann::ordered_json::array();
  for (Pattern p : g.patterns) j["patterns"].push_back(pattern_name(p));
  j["configs"] = g.configs;
  j["trials"] = g.trials;
  j["max_depart_s"] = g.max_depart_s;
  // Beyond the paper's grid, only when there is something to say (the paper's grid keeps its
  // bytes).
  if (!(g.scenario == ScenarioSettings{})) {
    j["scenario"] = nlohmann::ordered_json::parse(scenario_changes_json(g.scenario));
    for (const std::string key :
         {"network", "seed", "trial", "vehicles", "obstacles", "pattern", "departure_window_s"}) {
      j["scenario"].erase(key);
    }
  }
  if (!g.vary.empty()) {
    j["vary"] = nlohmann::ordered_json::object();
    for (const VariedKey& v : g.vary) {
      nlohmann::ordered_json values = nlohmann::ordered_json::array();
      for (const std::string& text : v.values)
        values.push_back(nlohmann::ordered_json::parse(text));
      j["vary"][v.key] = std::move(values);
    }
  }
  return j;
}

namespace {
std::vector<std::string_view> split_commas(std::string_view text) {
  std::vector<std::string_view> parts;
  size_t start = 0;
  while (true) {
    const size_t comma = text.find(',', start);
    std::string_view part =
        text.substr(start, comma == std::string_view::npos ? text.npos : comma - start);
    while (!part.empty() && part.front() == ' ') part.remove_prefix(1);
    while (!part.empty() && part.back() == ' ') part.remove_suffix(1);
    parts.push_back(part);
    if (comma == std::string_view::npos) return parts;
    start = comma + 1;
  }
}
}  // namespace

Status parse_int_list(std::string_view text, std::string_view field, std::vector<int>* out) {
  std::vector<int> list;
  for (std::string_view part : split_commas(text)) {
    int v = 0;
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), v);
    if (part.empty() || ec != std::errc() || end != part.data() + part.size()) {
      return Status::InvalidArgument(
          std::string(field) + ": '" + std::string(part) +
          "' is not an integer (expected a comma-separated list such as 15,35,55)");
    }
    list.push_back(v);
  }
  *out = std::move(list);
  return Status::Ok();
}

Status parse_pattern_list(std::string_view text, std::vector<Pattern>* out) {
  std::vector<Pattern> list;
  for (std::string_view part : split_commas(text)) {
    Pattern p;
    if (!parse_pattern(std::string(part), &p)) {
      return Status::InvalidArgument("patterns: '" + std::string(part) +
                                     "' is not a pattern (left-right, random, od)");
    }
    list.push_back(p);
  }
  *out = std::move(list);
  return Status::Ok();
}

Status parse_config_list(std::string_view text, std::vector<int>* out) {
  if (text == "all") {
    out->clear();
    for (int id = 1; id <= kConfigCount; ++id) out->push_back(id);
    return Status::Ok();
  }
  return parse_int_list(text, "configs", out);
}

}  // namespace loopscope
