#pragma once
// `loopscope network generate|info`: make the default network, or describe a network file.

#include <cstdint>
#include <string>

#include <CLI/CLI.hpp>

namespace loopscope {

struct NetworkCommandOptions {
  uint64_t seed = 86161;  // the shipped network's seed
  std::string output;     // generate: .graphml or .json
  std::string input;      // info: empty means the shipped network
  bool json = false;
};

struct NetworkCommand {
  CLI::App* generate = nullptr;
  CLI::App* info = nullptr;
};

NetworkCommand add_network_command(CLI::App& app, NetworkCommandOptions* options);
int network_generate_command(const NetworkCommandOptions& options);
int network_info_command(const NetworkCommandOptions& options);

}  // namespace loopscope
