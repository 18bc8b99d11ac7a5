#pragma once
// The network every benchmark measures on: the shipped default (assets/networks), or the
// generator's identical output if the asset cannot be read.

#include <string>

#include "sim/network_generator.h"
#include "sim/network_io.h"

namespace loopscope {

inline const Network& bench_default_network() {
  static const Network network = [] {
    Network g;
    const std::string path = std::string(LOOPSCOPE_ASSET_DIR) + "/networks/paper86.graphml";
    if (!load_network(path, &g).ok()) g = generate_network();
    return g;
  }();
  return network;
}

}  // namespace loopscope
