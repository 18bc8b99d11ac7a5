#pragma once
// `loopscope sweep`: the paper's factorial experiment (or any grid), in parallel, into a
// directory of CSV files, tables and the comparison with the paper (docs/sweep.md).

#include <cstdint>
#include <string>

#include <CLI/CLI.hpp>

namespace loopscope {

struct SweepCommandOptions {
  std::string network;  // empty: the shipped default network
  std::string grid;     // a grid JSON file; empty: the paper's grid
  // Comma-separated lists; empty: from the grid file, else the paper's.
  std::string vehicles;
  std::string obstacles;
  std::string patterns;
  std::string configs;
  std::string trials;  // empty: from the grid file, else 3
  uint64_t seed = 1;
  int threads = 0;    // 0: all cores
  std::string shard;  // "K/N"; empty: the whole grid
  std::string out = "outputs/sweep";
  bool quiet = false;
  bool resume = false;     // continue <out>/checkpoint (docs/sweep.md "Interruptions")
  bool overwrite = false;  // replace an earlier sweep's files in <out>
};

CLI::App* add_sweep_command(CLI::App& app, SweepCommandOptions* options);
// 0 on success, 1 on a runtime error (unreadable file, unwritable output), 2 on a usage error
// (bad flag, impossible grid, a checkpoint of another sweep or one left without --resume);
// 130 / 143 when interrupted by SIGINT / SIGTERM (the finished runs are in the checkpoint).
int sweep_command(const SweepCommandOptions& options);

}  // namespace loopscope
