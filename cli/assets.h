#pragma once
// Finding the shipped assets (the default network, fonts, the paper's numbers).

#include <string>

namespace loopscope {

// The assets folder: $LOOPSCOPE_ASSETS if set and not empty; else share/loopscope/ in the
// folder above the running binary's (cli/executable_path.h): P/share/loopscope/ of an
// installed prefix, or the build tree's link to the source's assets/. Symlinks in the
// latter are resolved, so paths reported (comparison.json's network) name the real files.
// Never a path compiled into the binary.
std::string asset_dir();
// The shipped default network (networks/paper86.graphml in asset_dir()).
std::string default_network_path();

}  // namespace loopscope
