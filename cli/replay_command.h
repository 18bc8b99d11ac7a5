#pragma once
// `loopscope replay ...`: read a trace back. info, state --at T, events, loops, verify,
// clip, diff A B; text by default, --json for machines.

#include <limits>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace loopscope {

struct ReplayCommandOptions {
  std::string trace;
  bool json = false;
  double at = 0.0;                                      // state
  int vehicle = -1;                                     // events (-1: all)
  double from = 0.0;                                    // events, clip
  double to = std::numeric_limits<double>::infinity();  // events, clip
  bool no_rerun = false;                                // verify
  int threads = 0;                                      // verify's re-run (0: one per core)
  std::string output;                                   // clip
  std::vector<int> vehicles;                            // clip
  std::string other;                                    // diff: the second trace
  // The subcommands, to tell which one was given.
  CLI::App* info = nullptr;
  CLI::App* state = nullptr;
  CLI::App* events = nullptr;
  CLI::App* loops = nullptr;
  CLI::App* verify = nullptr;
  CLI::App* clip = nullptr;
  CLI::App* diff = nullptr;
};

// Registers `replay` and its subcommands; `options` must outlive the parse.
CLI::App* add_replay_command(CLI::App& app, ReplayCommandOptions* options);
// 0 on success; 1 on a runtime error (unreadable or invalid trace) or a failed verify;
// 2 on a usage error.
int replay_command(const ReplayCommandOptions& options);

}  // namespace loopscope
