#include "sim/base/atomic_output.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace loopscope {

std::string temporary_path_for(const std::string& path) {
  return path + ".tmp." + std::to_string(::getpid());
}

Status commit_temporary(const std::string& temporary, const std::string& path) {
  if (std::rename(temporary.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(temporary.c_str());
    return Status::Error(path + ": cannot rename the finished file into place: " + why);
  }
  return Status::Ok();
}

void discard_temporary(const std::string& temporary) { std::remove(temporary.c_str()); }

}  // namespace loopscope
