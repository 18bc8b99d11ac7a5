#include "cli/exit_code.h"

#include <cassert>
#include <iostream>

namespace loopscope {

int exit_code(const Status& status) {
  switch (status.kind()) {
    case StatusKind::kOk:
      return 0;
    case StatusKind::kInvalidArgument:
      return kExitUsage;
    case StatusKind::kNotFound:
    case StatusKind::kIo:
    case StatusKind::kCorrupt:
    case StatusKind::kLimit:
      return kExitRuntime;
  }
  return kExitRuntime;
}

int report_failure(const std::string& command, const Status& status) {
  assert(!status.ok() && "report_failure is for failures");
  std::cerr << "loopscope " << command << ": " << status.message() << "\n";
  return exit_code(status);
}

}  // namespace loopscope
