#pragma once
// Which scenario a command simulates: the network, the draw's size and pattern, the master
// seed and the trial, and (`loopscope run`) a scenario file with every other parameter of the
// model (docs/scenario.md). `loopscope run` and `loopscope render loop` share these options
// and this code, so the same flags give the same draw in both.

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/network_load_flags.h"
#include "sim/config.h"
#include "sim/io/trace_format.h"
#include "sim/network.h"
#include "sim/scenario.h"
#include "sim/scenario_file.h"

namespace loopscope {

struct ScenarioOptions {
  std::string network;  // empty: the shipped default network
  int vehicles = 55;
  int obstacles = 20;
  std::string pattern = "left-right";
  uint64_t seed = 1;
  int trial = 0;
  NetworkLoadFlags load;  // how to read a TNTP network
  // add_scenario_file_options:
  std::string scenario_file;      // --scenario
  std::vector<std::string> sets;  // --set KEY=VALUE, in order
  double horizon_s = 0.0;         // --horizon
  std::set<std::string> given;    // the flags of the command line ("vehicles", "horizon", ...)
};

// Registers --network, --vehicles, --obstacles, --pattern, --seed, --trial and the TNTP unit
// flags on `cmd`.
void add_scenario_options(CLI::App* cmd, ScenarioOptions* options);
// Registers --scenario FILE, --set KEY=VALUE (repeatable) and --horizon S.
void add_scenario_file_options(CLI::App* cmd, ScenarioOptions* options);

// The scenario the options stand for: the paper's defaults, then the scenario file, then the
// flags given, then each --set in order. Errors: the file's (cannot be read: IoError; a bad
// key, value or contradiction: InvalidArgument naming the file, line and key), a bad --set.
Status resolve_scenario(const ScenarioOptions& options, ScenarioSettings* out);

struct DrawnScenario {
  std::string network_path;  // the file read (the default network's when none was given)
  Network network;
  ScenarioSettings settings;  // the resolved scenario
  ScenarioSpec spec;
  int trial = 0;
  uint64_t cell_seed = 0;
  Scenario scenario;

  // How it was drawn: a trace header's "scenario".
  TraceScenarioDraw draw() const { return {spec, trial, cell_seed}; }
  // The trace header's seed and scenario description for this draw.
  TraceHeaderInfo header_info(uint64_t master_seed) const;
  // Configuration `id` with the scenario's model parameters and mechanisms.
  Config config(int id) const { return settings.config(id); }
};

// Loads the network and draws the scenario. Errors: resolve_scenario's, the network's (a file
// that cannot be read or parsed), InvalidArgument for a draw the network cannot hold.
Status draw_scenario(const ScenarioOptions& options, DrawnScenario* out);

}  // namespace loopscope
