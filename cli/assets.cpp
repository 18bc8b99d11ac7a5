#include "cli/assets.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "cli/executable_path.h"

namespace loopscope {

std::string asset_dir() {
  if (const char* env = std::getenv("LOOPSCOPE_ASSETS"); env && *env) return env;
  std::string why;  // without /proc/self/exe the path below fails to read, and names itself
  const std::string shipped = parent_dir(executable_dir(&why)) + "/share/loopscope";
  std::error_code ec;
  const std::filesystem::path real = std::filesystem::canonical(shipped, ec);
  return ec ? shipped : real.string();
}

std::string default_network_path() { return asset_dir() + "/networks/paper86.graphml"; }

}  // namespace loopscope
