#pragma once
// `loopscope network generate|info|import`: make a network (the default one, or a city-sized
// grid), describe a network file, or bring OpenStreetMap data (or any network file) into a
// network file.

#include <cstdint>
#include <string>

#include <CLI/CLI.hpp>

#include "cli/network_load_flags.h"
#include "sim/io/network_generator.h"

namespace loopscope {

struct NetworkCommandOptions {
  // The shipped network's seed, for --grid too (bench/bench_network.h seeds its grids alike).
  uint64_t seed = NetworkGeneratorOptions().seed;
  std::string output;  // generate, import: .graphml or .json
  std::string input;   // info: empty means the shipped network; import: the file
  bool json = false;
  std::string grid;  // generate: "WxH", a city-sized grid instead of the default network
  int threads = 2;   // info: searches in parallel
  // import
  std::string ways = "drive";
  bool keep_all = false;
  bool weak = false;
  NetworkLoadFlags load;
};

struct NetworkCommand {
  CLI::App* generate = nullptr;
  CLI::App* info = nullptr;
  CLI::App* import = nullptr;
};

NetworkCommand add_network_command(CLI::App& app, NetworkCommandOptions* options);
int network_generate_command(const NetworkCommandOptions& options);
int network_info_command(const NetworkCommandOptions& options);
int network_import_command(const NetworkCommandOptions& options);

}  // namespace loopscope
