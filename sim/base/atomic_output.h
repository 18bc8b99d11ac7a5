#pragma once
// Writing a file so that it appears whole or not at all: write a temporary file beside it,
// then rename it over the final name (rename is atomic within a directory). A reader never
// sees a half-written figure, and a failed write leaves any earlier file untouched.

#include <string>

#include "sim/base/status.h"

namespace loopscope {

// "<path>.tmp.<pid>": beside `path`, so the rename stays within one file system, and
// distinct per process, so two processes writing one name do not mix their bytes.
std::string temporary_path_for(const std::string& path);

// Renames `temporary` over `path`; on failure removes `temporary`. Errors name `path`.
Status commit_temporary(const std::string& temporary, const std::string& path);

// Removes `temporary` (after a failed write); no error if it is not there.
void discard_temporary(const std::string& temporary);

}  // namespace loopscope
