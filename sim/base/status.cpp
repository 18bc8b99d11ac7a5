#include "sim/base/status.h"

namespace loopscope {

const char* status_kind_name(StatusKind kind) {
  switch (kind) {
    case StatusKind::kOk:
      return "ok";
    case StatusKind::kInvalidArgument:
      return "invalid argument";
    case StatusKind::kNotFound:
      return "not found";
    case StatusKind::kIo:
      return "I/O error";
    case StatusKind::kCorrupt:
      return "corrupt input";
    case StatusKind::kLimit:
      return "over a limit";
  }
  return "?";
}

}  // namespace loopscope
