#pragma once
// Which scenario draw a command simulates: the network, the draw's size and pattern, the
// master seed and the trial. `loopscope run` and `loopscope render loop` share these
// options and this code, so the same flags give the same draw in both.

#include <cstdint>
#include <string>

#include <CLI/CLI.hpp>

#include "cli/network_load_flags.h"
#include "sim/io/trace_format.h"
#include "sim/network.h"
#include "sim/scenario.h"

namespace loopscope {

struct ScenarioOptions {
  std::string network;  // empty: the shipped default network
  int vehicles = 55;
  int obstacles = 20;
  std::string pattern = "left-right";
  uint64_t seed = 1;
  int trial = 0;
  NetworkLoadFlags load;  // how to read a TNTP network
};

// Registers --network, --vehicles, --obstacles, --pattern, --seed, --trial and the TNTP unit
// flags on `cmd`.
void add_scenario_options(CLI::App* cmd, ScenarioOptions* options);

struct DrawnScenario {
  std::string network_path;  // the file read (the default network's when none was given)
  Network network;
  ScenarioSpec spec;
  int trial = 0;
  uint64_t cell_seed = 0;
  Scenario scenario;

  // How it was drawn: a trace header's "scenario".
  TraceScenarioDraw draw() const { return {spec, trial, cell_seed}; }
  // The trace header's seed and scenario description for this draw.
  TraceHeaderInfo header_info(uint64_t master_seed) const;
};

// Loads the network and draws the scenario. Errors: the network's (a file that cannot be
// read or parsed), InvalidArgument for a bad pattern or a draw the network cannot hold.
Status draw_scenario(const ScenarioOptions& options, DrawnScenario* out);

}  // namespace loopscope
