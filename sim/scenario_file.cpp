#include "sim/scenario_file.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include <nlohmann/json.hpp>

#include "sim/base/file_io.h"
#include "sim/base/input_limits.h"
#include "sim/base/json_key_lines.h"
#include "sim/base/json_text.h"
#include "sim/base/number_text.h"

namespace loopscope {

Config ScenarioSettings::config(int id) const {
  Config c = config_by_id(id);
  c.clearance_s = model.clearance_s;
  c.reroute_after_s = model.self_trigger_s;
  c.horizon_s = model.horizon_s;
  c.mechanisms = model.mechanisms;
  return c;
}

namespace {

using json = nlohmann::ordered_json;
using S = ScenarioSettings;

enum class Type : uint8_t { kInt, kUint64, kNumber, kBool, kChoice, kPath };

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kSec = limits::kMaxSeconds;

// One key of the scenario: its type and range, and how to read and write it. A declarative
// table (docs/scenario.md lists the same keys with their meaning).
struct Key {
  const char* name;
  Type type;
  double min = 0, max = 0;
  bool min_open = false;               // (min, max] instead of [min, max]
  const char* null_means = nullptr;    // null is allowed and means this
  std::vector<const char*> choices{};  // kChoice
  json (*get)(const S&) = nullptr;
  void (*set)(S&, const json&) = nullptr;  // the value is checked
};

const std::vector<Key>& keys() {
  static const std::vector<Key> table = {
      {"network",
       Type::kPath,
       0,
       0,
       false,
       "the shipped default network",
       {},
       [](const S& s) { return s.network.empty() ? json(nullptr) : json(s.network); },
       [](S& s, const json& v) { s.network = v.is_null() ? "" : v.get<std::string>(); }},
      {"seed",
       Type::kUint64,
       0,
       0,
       false,
       nullptr,
       {},
       [](const S& s) { return json(s.seed); },
       [](S& s, const json& v) { json_uint64(v, &s.seed); }},
      {"trial",
       Type::kInt,
       0,
       1e9,
       false,
       nullptr,
       {},
       [](const S& s) { return json(s.trial); },
       [](S& s, const json& v) { s.trial = v.get<int>(); }},
      {"vehicles",
       Type::kInt,
       1,
       limits::kMaxVehicles,
       false,
       nullptr,
       {},
       [](const S& s) { return json(s.spec.vehicles); },
       [](S& s, const json& v) { s.spec.vehicles = v.get<int>(); }},
      {"obstacles",
       Type::kInt,
       0,
       limits::kMaxObstacles,
       false,
       nullptr,
       {},
       [](const S& s) { return json(s.spec.obstacles); },
       [](S& s, const json& v) { s.spec.obstacles = v.get<int>(); }},
      {"pattern",
       Type::kChoice,
       0,
       0,
       false,
       nullptr,
       {"left-right", "random", "od"},
       [](const S& s) { return json(pattern_name(s.spec.pattern)); },
       [](S& s, const json& v) { parse_pattern(v.get<std::string>(), &s.spec.pattern); }},
      {"horizon_s",
       Type::kNumber,
       0,
       kSec,
       true,
       nullptr,
       {},
       [](const S& s) { return json(s.model.horizon_s); },
       [](S& s, const json& v) { s.model.horizon_s = v.get<double>(); }},
      {"departure_window_s",
       Type::kNumber,
       0,
       kSec,
       false,
       nullptr,
       {},
       [](const S& s) { return json(s.spec.max_depart_s); },
       [](S& s, const json& v) { s.spec.max_depart_s = v.get<double>(); }},
      {"clearance_s",
       Type::kNumber,
       0,
       kSec,
       true,
       nullptr,
       {},
       [](const S& s) { return json(s.model.clearance_s); },
       [](S& s, const json& v) { s.model.clearance_s = v.get<double>(); }},
      {"self_trigger_s",
       Type::kNumber,
       0,
       kSec,
       true,
       nullptr,
       {},
       [](const S& s) { return json(s.model.self_trigger_s); },
       [](S& s, const json& v) { s.model.self_trigger_s = v.get<double>(); }},
      {"boundary_fraction",
       Type::kNumber,
       0,
       0.5,
       true,
       nullptr,
       {},
       [](const S& s) { return json(s.spec.boundary_fraction); },
       [](S& s, const json& v) { s.spec.boundary_fraction = v.get<double>(); }},
      // Obstacle windows.
      {"obstacle_windows.appear_min_s",
       Type::kNumber,
       0,
       kSec,
       false,
       nullptr,
       {},
       [](const S& s) { return json(s.spec.windows.appear_min_s); },
       [](S& s, const json& v) { s.spec.windows.appear_min_s = v.get<double>(); }},
      {"obstacle_windows.appear_max_s",
       Type::kNumber,
       0,
       kSec,
       false,
       nullptr,
       {},
       [](const S& s) { return json(s.spec.windows.appear_max_s); },
       [](S& s, const json& v) { s.spec.windows.appear_max_s = v.get<double>(); }},
      {"obstacle_windows.duration",
       Type::kChoice,
       0,
       0,
       false,
       nullptr,
       {"whole-run", "fixed", "uniform", "exponential"},
       [](const S& s) { return json(window_duration_name(s.spec.windows.duration)); },
       [](S& s, const json& v) {
         parse_window_duration(v.get<std::string>(), &s.spec.windows.duration);
       }},
      {"obstacle_windows.duration_s",
       Type::kNumber,
       0,
       kSec,
       true,
       nullptr,
       {},
       [](const S& s) { return json(s.spec.windows.duration_s); },
       [](S& s, const json& v) { s.spec.windows.duration_s = v.get<double>(); }},
      {"obstacle_windows.duration_min_s",
       Type::kNumber,
       0,
       kSec,
       false,
       nullptr,
       {},
       [](const S& s) { return json(s.spec.windows.duration_min_s); },
       [](S& s, const json& v) { s.spec.windows.duration_min_s = v.get<double>(); }},
      {"obstacle_windows.duration_max_s",
       Type::kNumber,
       0,
       kSec,
       false,
       nullptr,
       {},
       [](const S& s) { return json(s.spec.windows.duration_max_s); },
       [](S& s, const json& v) { s.spec.windows.duration_max_s = v.get<double>(); }},
      // Memory.
      {"memory.policy",
       Type::kChoice,
       0,
       0,
       false,
       nullptr,
       {"persistent", "expiry", "confirmation", "soft"},
       [](const S& s) { return json(memory_policy_name(s.model.mechanisms.memory.policy)); },
       [](S& s, const json& v) {
         s.model.mechanisms.memory.policy = *memory_policy_named(v.get<std::string>());
       }},
      {"memory.delta_s",
       Type::kNumber,
       0,
       kSec,
       true,
       nullptr,
       {},
       [](const S& s) { return json(s.model.mechanisms.memory.delta_s); },
       [](S& s, const json& v) { s.model.mechanisms.memory.delta_s = v.get<double>(); }},
      {"memory.soft_penalty_s",
       Type::kNumber,
       0,
       kSec,
       false,
       nullptr,
       {},
       [](const S& s) { return json(s.model.mechanisms.memory.soft_penalty_s); },
       [](S& s, const json& v) { s.model.mechanisms.memory.soft_penalty_s = v.get<double>(); }},
      {"memory.capacity",
       Type::kInt,
       1,
       limits::kMaxNodes,
       false,
       "unbounded",
       {},
       [](const S& s) {
         const int k = s.model.mechanisms.memory.capacity;
         return k > 0 ? json(k) : json(nullptr);
       },
       [](S& s, const json& v) {
         s.model.mechanisms.memory.capacity = v.is_null() ? 0 : v.get<int>();
       }},
      // Hold-down.
      {"hold_down.duration_s",
       Type::kNumber,
       0,
       kSec,
       false,
       nullptr,
       {},
       [](const S& s) { return json(s.model.mechanisms.hold_down_s); },
       [](S& s, const json& v) { s.model.mechanisms.hold_down_s = v.get<double>(); }},
      // Partial blockage.
      {"blockage.partial_fraction",
       Type::kNumber,
       0,
       1,
       false,
       nullptr,
       {},
       [](const S& s) { return json(s.spec.partial_fraction); },
       [](S& s, const json& v) { s.spec.partial_fraction = v.get<double>(); }},
      {"blockage.severity",
       Type::kNumber,
       0,
       1,
       true,
       nullptr,
       {},
       [](const S& s) { return json(s.spec.severity); },
       [](S& s, const json& v) { s.spec.severity = v.get<double>(); }},
      // Mixed adoption.
      {"adoption.p",
       Type::kNumber,
       0,
       1,
       false,
       nullptr,
       {},
       [](const S& s) { return json(s.spec.adoption); },
       [](S& s, const json& v) { s.spec.adoption = v.get<double>(); }},
      {"adoption.fallback",
       Type::kInt,
       2,
       kConfigCount,
       false,
       nullptr,
       {},
       [](const S& s) { return json(s.spec.fallback_config); },
       [](S& s, const json& v) { s.spec.fallback_config = v.get<int>(); }},
      // Communication.
      {"comm.range_m",
       Type::kNumber,
       0,
       limits::kMaxCoordinate,
       true,
       "unlimited",
       {},
       [](const S& s) {
         const double r = s.model.mechanisms.comm.range_m;
         return std::isinf(r) ? json(nullptr) : json(r);
       },
       [](S& s, const json& v) {
         s.model.mechanisms.comm.range_m = v.is_null() ? kInf : v.get<double>();
       }},
      {"comm.latency_s",
       Type::kNumber,
       0,
       kSec,
       false,
       nullptr,
       {},
       [](const S& s) { return json(s.model.mechanisms.comm.latency_s); },
       [](S& s, const json& v) { s.model.mechanisms.comm.latency_s = v.get<double>(); }},
      {"comm.loss",
       Type::kNumber,
       0,
       1,
       false,
       nullptr,
       {},
       [](const S& s) { return json(s.model.mechanisms.comm.loss); },
       [](S& s, const json& v) { s.model.mechanisms.comm.loss = v.get<double>(); }},
      {"comm.relay",
       Type::kBool,
       0,
       0,
       false,
       nullptr,
       {},
       [](const S& s) { return json(s.model.mechanisms.comm.relay); },
       [](S& s, const json& v) { s.model.mechanisms.comm.relay = v.get<bool>(); }},
      // False reports and trust.
      {"trust.attackers",
       Type::kNumber,
       0,
       1,
       false,
       nullptr,
       {},
       [](const S& s) { return json(s.spec.attackers); },
       [](S& s, const json& v) { s.spec.attackers = v.get<double>(); }},
      {"trust.reports",
       Type::kInt,
       1,
       1000,
       false,
       nullptr,
       {},
       [](const S& s) { return json(s.spec.false_reports); },
       [](S& s, const json& v) { s.spec.false_reports = v.get<int>(); }},
      {"trust.report_window_s",
       Type::kNumber,
       0,
       kSec,
       false,
       nullptr,
       {},
       [](const S& s) { return json(s.spec.report_window_s); },
       [](S& s, const json& v) { s.spec.report_window_s = v.get<double>(); }},
      {"trust.defence",
       Type::kChoice,
       0,
       0,
       false,
       nullptr,
       {"accept-all", "consensus", "plausibility", "reputation"},
       [](const S& s) { return json(trust_defence_name(s.model.mechanisms.trust.defence)); },
       [](S& s, const json& v) {
         s.model.mechanisms.trust.defence = *trust_defence_named(v.get<std::string>());
       }},
      {"trust.consensus",
       Type::kInt,
       1,
       limits::kMaxVehicles,
       false,
       nullptr,
       {},
       [](const S& s) { return json(s.model.mechanisms.trust.consensus); },
       [](S& s, const json& v) { s.model.mechanisms.trust.consensus = v.get<int>(); }},
  };
  return table;
}

const Key* find_key(std::string_view name) {
  for (const Key& k : keys()) {
    if (name == k.name) return &k;
  }
  return nullptr;
}

// The sections: the part of a key before its dot.
bool is_section(std::string_view name) {
  for (const Key& k : keys()) {
    const std::string_view full = k.name;
    const size_t dot = full.find('.');
    if (dot != std::string_view::npos && full.substr(0, dot) == name) return true;
  }
  return false;
}

size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

std::string shown(const json& v) {
  std::string text = json_text(v);
  return text.size() > 40 ? text.substr(0, 37) + "..." : text;
}

std::string number_text(double x) { return shortest_number(x); }

// What a key accepts, for its type error.
std::string expected(const Key& k) {
  std::string what;
  switch (k.type) {
    case Type::kInt:
      what = "an integer in [" + number_text(k.min) + ", " + number_text(k.max) + "]";
      break;
    case Type::kUint64:
      what = "an integer from 0 to 18446744073709551615";
      break;
    case Type::kNumber:
      what = std::string("a number in ") + (k.min_open ? "(" : "[") + number_text(k.min) + ", " +
             number_text(k.max) + "]";
      break;
    case Type::kBool:
      what = "true or false";
      break;
    case Type::kChoice:
      what = "one of";
      for (size_t i = 0; i < k.choices.size(); ++i) {
        what += std::string(i ? ", " : " ") + "\"" + k.choices[i] + "\"";
      }
      break;
    case Type::kPath:
      what = "a file name";
      break;
  }
  if (k.null_means) what += std::string(" or null (") + k.null_means + ")";
  return what;
}

// Checks `v` against the key and writes it.
Status assign(const Key& k, const json& v, S* s) {
  const auto wrong = [&](const std::string& why) {
    return Status::InvalidArgument(std::string(k.name) + ": " + why);
  };
  if (v.is_null()) {
    if (!k.null_means) return wrong("must be " + expected(k) + " (got null)");
    k.set(*s, v);
    return Status::Ok();
  }
  switch (k.type) {
    case Type::kInt:
    case Type::kNumber: {
      if (!v.is_number() || (k.type == Type::kInt && !v.is_number_integer())) {
        return wrong("must be " + expected(k) + " (got " + shown(v) + ")");
      }
      const double x = v.get<double>();
      const bool low = k.min_open ? !(x > k.min) : !(x >= k.min);
      if (low || !(x <= k.max)) {
        return wrong(shown(v) + " is out of range " + (k.min_open ? "(" : "[") +
                     number_text(k.min) + ", " + number_text(k.max) + "]");
      }
      break;
    }
    case Type::kUint64: {
      // Past 2^53 a seed is written as a string of digits (docs/trace.md); both are read.
      uint64_t unused = 0;
      if (!json_uint64(v, &unused)) {
        return wrong("must be " + expected(k) + " (got " + shown(v) + ")");
      }
      break;
    }
    case Type::kBool:
      if (!v.is_boolean()) return wrong("must be " + expected(k) + " (got " + shown(v) + ")");
      break;
    case Type::kChoice: {
      const bool known =
          v.is_string() && std::any_of(k.choices.begin(), k.choices.end(),
                                       [&](const char* c) { return v.get<std::string>() == c; });
      if (!known) return wrong("must be " + expected(k) + " (got " + shown(v) + ")");
      break;
    }
    case Type::kPath:
      if (!v.is_string() || v.get<std::string>().empty()) {
        return wrong("must be " + expected(k) + " (got " + shown(v) + ")");
      }
      break;
  }
  k.set(*s, v);
  return Status::Ok();
}

Status unknown_key(std::string_view name) {
  std::string message = std::string(name) + ": unknown key";
  const std::string close = closest_scenario_key(name);
  if (!close.empty()) message += " (did you mean " + close + "?)";
  return Status::InvalidArgument(message + "; docs/scenario.md lists every key");
}

// Parses `text` as JSON, refusing what is too large or too deep first.
Status parse_json_text(std::string_view text, const std::string& name, json* out) {
  if (static_cast<int64_t>(text.size()) > limits::kMaxGridFileBytes) {
    return Status::LimitExceeded(name + ": the scenario is larger than the limit (limit " +
                                 limits::byte_text(limits::kMaxGridFileBytes) + ")");
  }
  if (const int line = limits::json_too_deep_line(text); line > 0) {
    return Status::LimitExceeded(name + ":" + std::to_string(line) + ": JSON nesting deeper than " +
                                 std::to_string(limits::kMaxJsonDepth) + " (limit " +
                                 std::to_string(limits::kMaxJsonDepth) + ")");
  }
  try {
    *out = json::parse(text);
  } catch (const json::parse_error& e) {
    return Status::InvalidArgument(name + ": not valid JSON: " + e.what());
  } catch (const json::exception& e) {  // out_of_range: a number such as 1e999
    return Status::InvalidArgument(name + ": not valid JSON: a number overflows a double (" +
                                   e.what() + ")");
  }
  return Status::Ok();
}

// Messages of one source: "<name>:<line>: <member.><key>: what".
class Where {
 public:
  Where(const ScenarioSource& source, std::string_view text) : source_(source) {
    if (source.lines) lines_ = json_key_lines(text);
    prefix_ = source.member.empty() ? "" : source.member + ".";
  }
  Status at(const std::string& key, const Status& s) const {
    std::string where = source_.name;
    if (auto it = lines_.find(prefix_ + key); source_.lines && it != lines_.end()) {
      where += ":" + std::to_string(it->second);
    }
    return s.prefixed(where + ": " + prefix_);
  }

 private:
  const ScenarioSource& source_;
  std::map<std::string, int> lines_;
  std::string prefix_;
};

Status check_identity(const json& j, const Where& where) {
  const auto format = j.find("format");
  if (format == j.end()) {
    return where.at("format",
                    Status::InvalidArgument(std::string("format: missing (a scenario "
                                                        "file starts {\"format\": \"") +
                                            kScenarioFormat + "\", \"version\": 1, ...})"));
  }
  if (*format != kScenarioFormat) {
    return where.at("format", Status::InvalidArgument("format: " + shown(*format) +
                                                      " is not a scenario (expected \"" +
                                                      kScenarioFormat + "\")"));
  }
  const auto version = j.find("version");
  if (version == j.end() || !version->is_number_integer() || *version != kScenarioVersion) {
    return where.at("version",
                    Status::InvalidArgument(
                        "version: must be " + std::to_string(kScenarioVersion) +
                        (version == j.end() ? " (missing)" : " (got " + shown(*version) + ")")));
  }
  return Status::Ok();
}

// The members of the scenario object, sections opened, over *s.
Status apply_members(const json& j, const Where& where, S* s) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string& name = it.key();
    if (name == "format" || name == "version") continue;
    if (is_section(name)) {
      if (!it->is_object()) {
        return where.at(name, Status::InvalidArgument(name + ": must be an object of " + name +
                                                      ".* keys (got " + shown(*it) + ")"));
      }
      for (auto sub = it->begin(); sub != it->end(); ++sub) {
        const std::string full = name + "." + sub.key();
        const Key* k = find_key(full);
        Status st = k ? assign(*k, *sub, s) : unknown_key(full);
        if (!st.ok()) return where.at(full, st);
      }
      continue;
    }
    const Key* k = find_key(name);
    Status st = k ? assign(*k, *it, s) : unknown_key(name);
    if (!st.ok()) return where.at(name, st);
  }
  return Status::Ok();
}

// Which key a whole-scenario message is about: its first word.
std::string key_of_message(const std::string& message) {
  return message.substr(0, message.find(':'));
}

}  // namespace

Status check_scenario(const ScenarioSettings& s) {
  const ObstacleWindowSpec& w = s.spec.windows;
  if (w.appear_max_s < w.appear_min_s) {
    return Status::InvalidArgument("obstacle_windows.appear_max_s: " + number_text(w.appear_max_s) +
                                   " is before obstacle_windows.appear_min_s (" +
                                   number_text(w.appear_min_s) + ")");
  }
  if (w.duration_max_s < w.duration_min_s) {
    return Status::InvalidArgument(
        "obstacle_windows.duration_max_s: " + number_text(w.duration_max_s) +
        " is shorter than obstacle_windows.duration_min_s (" + number_text(w.duration_min_s) + ")");
  }
  return Status::Ok();
}

Status parse_scenario(std::string_view text, const ScenarioSource& source,
                      ScenarioSettings* settings) {
  json whole;
  if (Status s = parse_json_text(text, source.name, &whole); !s.ok()) return s;
  const Where where(source, text);
  const json* j = &whole;
  if (!source.member.empty()) {
    if (!whole.is_object() || !whole.contains(source.member)) return Status::Ok();
    j = &whole[source.member];
  }
  if (!j->is_object()) {
    return Status::InvalidArgument(source.name + ": " +
                                   (source.member.empty() ? "" : source.member + ": ") +
                                   "a scenario must be a JSON object");
  }
  if (source.require_format) {
    if (Status s = check_identity(*j, where); !s.ok()) return s;
  }
  ScenarioSettings out = *settings;
  if (Status s = apply_members(*j, where, &out); !s.ok()) return s;
  if (Status s = check_scenario(out); !s.ok()) return where.at(key_of_message(s.message()), s);
  *settings = std::move(out);
  return Status::Ok();
}

Status load_scenario_file(const std::string& path, ScenarioSettings* settings) {
  std::string text;
  if (Status s = read_file(path, limits::kMaxGridFileBytes, "the scenario file", &text); !s.ok()) {
    return s;
  }
  ScenarioSource source;
  source.name = path;
  return parse_scenario(text, source, settings);
}

Status set_scenario_key(ScenarioSettings* settings, std::string_view key,
                        std::string_view json_value) {
  const Key* k = find_key(key);
  if (!k) return unknown_key(key);
  json v;
  try {
    v = json::parse(json_value);
  } catch (const json::exception&) {
    return Status::InvalidArgument(std::string(key) + ": '" + std::string(json_value) +
                                   "' is not a JSON value");
  }
  return assign(*k, v, settings);
}

Status apply_scenario_assignment(ScenarioSettings* settings, std::string_view assignment) {
  const size_t eq = assignment.find('=');
  if (eq == std::string_view::npos || eq == 0) {
    return Status::InvalidArgument("'" + std::string(assignment) +
                                   "' is not KEY=VALUE (e.g. memory.policy=expiry)");
  }
  const std::string_view key = assignment.substr(0, eq);
  const std::string_view value = assignment.substr(eq + 1);
  if (!find_key(key)) return unknown_key(key);
  // JSON when it is JSON (numbers, true, null, "quoted"); otherwise the bare word is a string.
  if (json::accept(value)) return set_scenario_key(settings, key, value);
  std::string quoted;
  append_json_string(&quoted, value);
  return set_scenario_key(settings, key, quoted);
}

bool is_scenario_key(std::string_view key) { return find_key(key) != nullptr; }

std::string closest_scenario_key(std::string_view key) {
  std::string best;
  size_t best_distance = std::max<size_t>(3, key.size() / 3) + 1;
  for (const Key& k : keys()) {
    const std::string_view name = k.name;
    // A key named without its section, or a section-less key with one, is close too.
    const size_t dot = name.find('.');
    const bool same_leaf = dot != std::string_view::npos && name.substr(dot + 1) == key;
    const size_t d = same_leaf ? 1 : edit_distance(key, name);
    if (d < best_distance) {
      best_distance = d;
      best = k.name;
    }
  }
  return best;
}

std::vector<std::string> scenario_keys() {
  std::vector<std::string> out;
  for (const Key& k : keys()) out.emplace_back(k.name);
  return out;
}

std::string scenario_key_json(const ScenarioSettings& settings, std::string_view key) {
  const Key* k = find_key(key);
  return k ? json_text(k->get(settings)) : "null";
}

namespace {

// Every key (or only those unlike the paper's) into `j`, sections as objects.
void put_keys(const ScenarioSettings& settings, bool changes_only, json* j) {
  static const ScenarioSettings kPaper;
  for (const Key& k : keys()) {
    json value = k.get(settings);
    if (changes_only && value == k.get(kPaper)) continue;
    const std::string name = k.name;
    const size_t dot = name.find('.');
    if (dot == std::string::npos) {
      (*j)[name] = std::move(value);
    } else {
      (*j)[name.substr(0, dot)][name.substr(dot + 1)] = std::move(value);
    }
  }
}

}  // namespace

std::string scenario_json(const ScenarioSettings& settings, int indent) {
  json j;
  j["format"] = kScenarioFormat;
  j["version"] = kScenarioVersion;
  put_keys(settings, false, &j);
  return json_text(j, indent);
}

std::string scenario_changes_json(const ScenarioSettings& settings, int indent) {
  json j = json::object();
  put_keys(settings, true, &j);
  return json_text(j, indent);
}

}  // namespace loopscope
