#include "cli/executable_path.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace loopscope {

std::string executable_path(std::string* why) {
  std::string path(4096, '\0');
  const ssize_t n = ::readlink("/proc/self/exe", path.data(), path.size());
  if (n <= 0 || static_cast<size_t>(n) >= path.size()) {
    *why =
        std::string("cannot read /proc/self/exe: ") + std::strerror(n <= 0 ? errno : ENAMETOOLONG);
    return "";
  }
  path.resize(static_cast<size_t>(n));
  return path;
}

std::string executable_dir(std::string* why) {
  const std::string path = executable_path(why);
  return path.empty() ? path : path.substr(0, path.rfind('/'));
}

std::string parent_dir(const std::string& dir) {
  const size_t slash = dir.rfind('/');
  return slash == std::string::npos ? "." : dir.substr(0, slash);
}

}  // namespace loopscope
