#pragma once
// A scenario file (docs/scenario.md is the schema): every parameter of the model in one JSON
// object, {"format": "loopscope-scenario", "version": 1, ...}. Every key is optional and
// defaults to the paper's value, so `{}` plus a format is the paper's default scenario and
// plays exactly what `loopscope run` plays without a file.
//
// Keys are dotted paths ("horizon_s", "memory.policy", "comm.range_m"): in a file the part
// before the dot is an object ({"memory": {"policy": "expiry"}}); `--set memory.policy=expiry`,
// a sweep grid's "vary" and a study's "parameter" name them whole. One table in the .cpp holds
// every key's type, range, default and setter, so the parser, the printer, --set, grids and
// studies agree. Errors name the source, line and key: "s.json:4: adoption.p: 1.5 is out of
// range [0, 1]", "s.json:3: memory.polcy: unknown key (did you mean memory.policy?)".

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "sim/base/status.h"
#include "sim/config.h"
#include "sim/scenario.h"

namespace loopscope {

inline constexpr char kScenarioFormat[] = "loopscope-scenario";
inline constexpr int kScenarioVersion = 1;

// The parameters the engine plays rather than draws.
struct ModelSettings {
  double horizon_s = 300.0;
  double clearance_s = 10.0;
  double self_trigger_s = 8.0;  // Config::reroute_after_s
  Mechanisms mechanisms;
  bool operator==(const ModelSettings&) const = default;
};

struct ScenarioSettings {
  std::string network;  // a network file; "" (null in the file): the shipped default
  uint64_t seed = 1;    // the master seed
  int trial = 0;
  ScenarioSpec spec;  // what is drawn
  ModelSettings model;

  // Configuration `id` (1..6) with this scenario's model parameters and mechanisms.
  Config config(int id) const;
  bool operator==(const ScenarioSettings&) const = default;
};

// Where a scenario's text comes from, for messages.
struct ScenarioSource {
  std::string name;            // the file name, or what stands for it
  bool lines = true;           // messages say the line of the key ("s.json:4: ...")
  bool require_format = true;  // "format" and "version" must be there (a file of its own)
  // The scenario is this member of the text's object (a study's "base", a grid's
  // "scenario"); keys are then named with it in front ("base.memory.policy").
  std::string member;
};

// Applies the keys of a scenario JSON text over *settings (start from ScenarioSettings{} for
// the paper's defaults). Checks every key (known, type, range) and then the whole
// (contradictions such as a window ending before it starts). On error *settings is unchanged.
// Texts over 1 MiB or nested deeper than 64 are refused before they are parsed.
Status parse_scenario(std::string_view text, const ScenarioSource& source,
                      ScenarioSettings* settings);
// Reads the file at `path` (a file of its own: format and version required).
Status load_scenario_file(const std::string& path, ScenarioSettings* settings);

// Sets one key from JSON text ("0.5", "null", "\"expiry\"", "true"): what --set, a grid's
// "vary" and a study's values do. The message names the key: "memory.capacity: must be an
// integer >= 1 or null (got 0)". The whole is not checked (check_scenario does).
Status set_scenario_key(ScenarioSettings* settings, std::string_view key,
                        std::string_view json_value);
// "KEY=VALUE" of the command line: VALUE is JSON, or else a string (memory.policy=expiry).
Status apply_scenario_assignment(ScenarioSettings* settings, std::string_view assignment);
// The contradictions and cross-key rules; the message names the later key.
Status check_scenario(const ScenarioSettings& settings);

// Whether `key` names a scenario key; the closest known key when it does not ("" if none is
// close).
bool is_scenario_key(std::string_view key);
std::string closest_scenario_key(std::string_view key);
// Every key, in the order they are printed.
std::vector<std::string> scenario_keys();

// The value of one key as JSON text ("0.5", "null", "\"expiry\"").
std::string scenario_key_json(const ScenarioSettings& settings, std::string_view key);
// The resolved scenario as its JSON object: every key, sections as objects; `indent` as
// json_text's (-1: one line, as a trace header holds it).
std::string scenario_json(const ScenarioSettings& settings, int indent = 2);
// Only the keys whose values differ from the paper's, as a scenario object without "format"
// and "version" ("{}" for the paper's scenario).
std::string scenario_changes_json(const ScenarioSettings& settings, int indent = -1);

}  // namespace loopscope
