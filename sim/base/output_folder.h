#pragma once
// What a command that writes a folder does with what is already there: an earlier run's
// files would mix with its own (frame_%05d.png of two renders, two studies' charts), so a
// folder that holds anything is refused unless the user says to overwrite, and overwriting
// removes only the command's own files (`ours`), never the user's.

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "sim/base/status.h"

namespace loopscope {

// "a, b, c" of the first `shown` names, and ", ..." after them when there are more: what a
// refusal shows of a folder.
std::string entry_list(const std::vector<std::string>& names, size_t shown);

// Nothing to do for an empty or missing `dir`. Otherwise, with `overwrite`, removes the
// entries for which `ours` holds and keeps the rest; without, refuses (kInvalidArgument):
//   "<dir> is not empty (a, b, c, ... (7 in all)): <why>"
Status prepare_output_folder(const std::string& dir, bool overwrite,
                             const std::function<bool(std::string_view)>& ours,
                             std::string_view why);

}  // namespace loopscope
