#pragma once
// The factorial grid of a sweep: vehicle counts x obstacle counts x patterns x variants x
// trials (the cells) x configurations (the runs of a cell, all played on the cell's one draw).
// A variant is one combination of the values of the scenario keys the grid varies ("vary":
// {"memory.capacity": [1, 2, null]}: docs/sweep.md); without "vary" there is one, the base
// scenario (the grid's "scenario", else the paper's).
//
// Grid order, which every output follows: cells by vehicles, then obstacles, then pattern,
// then variant (the first varied key slowest), then trial, each in the order the grid lists
// them; the runs of a cell by configuration in the grid's order. run index = cell index *
// configs.size() + configuration position.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "sim/base/status.h"
#include "sim/scenario.h"
#include "sim/scenario_file.h"

namespace loopscope {

// One scenario key a grid varies, and its values as JSON texts ("1", "null", "\"expiry\"").
struct VariedKey {
  std::string key;
  std::vector<std::string> values;
  bool operator==(const VariedKey&) const = default;
};

// The scenario keys a grid sets with its own fields (and a sweep with its flags): its
// "scenario" and "vary" may not name them.
bool is_grid_dimension_key(std::string_view key);

struct SweepGrid {
  std::vector<int> vehicles{15, 35, 55};
  std::vector<int> obstacles{6, 20};
  std::vector<Pattern> patterns{Pattern::kLeftRight, Pattern::kRandom};
  std::vector<int> configs{1, 2, 3, 4, 5, 6};
  int trials = 3;
  double max_depart_s = 10.0;
  // Every other scenario key (the grid's dimensions above are its own): the paper's unless
  // the grid's "scenario" says otherwise.
  ScenarioSettings scenario;
  std::vector<VariedKey> vary;

  int64_t variant_count() const;
  int64_t cell_count() const;
  int64_t run_count() const { return cell_count() * static_cast<int64_t>(configs.size()); }
  // The table rows: (vehicles, obstacles, pattern, variant) combinations.
  int64_t condition_count() const;
  // The values of variant `v`, one JSON text per varied key.
  std::vector<std::string> variant_values(int64_t v) const;

  bool operator==(const SweepGrid&) const = default;
};

// One (vehicles, obstacles, pattern, variant, trial) cell.
struct SweepCell {
  int64_t index = 0;
  int64_t condition = 0;  // index of its (vehicles, obstacles, pattern, variant) row
  ScenarioSpec spec;
  int trial = 0;
  int64_t variant = 0;
  ScenarioSettings settings;  // the cell's whole scenario (spec is its draw)
};

SweepCell sweep_cell(const SweepGrid& grid, int64_t cell_index);

// The static checks, before any draw: non-empty lists without duplicates, vehicles in
// 1..100,000, obstacles in 0..1,000,000, configurations in 1..6, trials in 1..1,000,000, a
// departure window in [0, 1e9] s, at most 10,000,000 runs (sim/input_limits.h).
// Messages name the field, e.g. "trials: must be at least 1 (got 0)".
Status check_grid(const SweepGrid& grid);

// {"vehicles":[..],"obstacles":[..],"patterns":["left-right",..],"configs":[..],
//  "trials":n,"max_depart_s":x,"scenario":{..},"vary":{"key":[..]}}: every key optional (the
//  paper's values), no other key. "scenario" holds scenario-file keys (docs/scenario.md) but
//  the grid's own; "vary" lists values for scenario keys but the grid's own.
// Errors name the source and the field: "grid.json: field 'trials': must be an integer".
// A grid text over 1 MiB or nesting deeper than 64 is refused before it is parsed.
Status parse_grid_json(std::string_view text, const std::string& name, SweepGrid* out);
Status load_grid_json(const std::string& path, SweepGrid* out);
nlohmann::ordered_json grid_to_json(const SweepGrid& grid);

// Parses "15,35,55"-style lists of the command line into `out`; `field` names the option in
// messages.
Status parse_int_list(std::string_view text, std::string_view field, std::vector<int>* out);
Status parse_pattern_list(std::string_view text, std::vector<Pattern>* out);
// "all" or a list of 1..6.
Status parse_config_list(std::string_view text, std::vector<int>* out);

}  // namespace loopscope
