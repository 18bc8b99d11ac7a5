#include "cli/assets.h"

#include <cstdlib>

namespace loopscope {

std::string asset_dir() {
  if (const char* env = std::getenv("LOOPSCOPE_ASSETS"); env && *env) return env;
  return LOOPSCOPE_ASSET_DIR;
}

std::string default_network_path() { return asset_dir() + "/networks/paper86.graphml"; }

}  // namespace loopscope
