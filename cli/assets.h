#pragma once
// Finding the shipped assets (the default network, fonts, presets).

#include <string>

namespace loopscope {

// The assets folder: $LOOPSCOPE_ASSETS if set, else the source tree's assets/ this
// binary was built from.
std::string asset_dir();
// The shipped default network (assets/networks/paper86.graphml).
std::string default_network_path();

}  // namespace loopscope
