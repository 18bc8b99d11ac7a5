#pragma once
// `loopscope run`: one scenario under one or all six configurations. The scenario is the
// paper's default, or a scenario file (docs/scenario.md) with flags and --set over it.

#include <cstdint>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/scenario_options.h"

namespace loopscope {

struct RunCommandOptions {
  ScenarioOptions scenario;         // the draw: network, vehicles, obstacles, pattern, seed, trial
  std::string config = "all";       // 1..6 or all
  std::string trace;                // empty: no trace; ".gz": gzip
  std::vector<int> trace_vehicles;  // empty: every vehicle's events
  bool no_receive_events = false;
  bool json = false;
  std::string csv;              // empty: none; else every vehicle's row (vehicles.csv columns)
  bool print_scenario = false;  // print the resolved scenario file and run nothing
  int threads = 0;              // route threads (sim/engine.h); 0: one per core
};

// Registers the subcommand; `options` must outlive the parse.
CLI::App* add_run_command(CLI::App& app, RunCommandOptions* options);
// Runs it: 0 on success, 1 on a runtime error (bad file, unwritable trace), 2 on a usage error.
int run_command(const RunCommandOptions& options);

}  // namespace loopscope
