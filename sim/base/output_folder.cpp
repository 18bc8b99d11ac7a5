#include "sim/base/output_folder.h"

#include "sim/base/file_io.h"

namespace loopscope {

std::string entry_list(const std::vector<std::string>& names, size_t shown) {
  std::string list;
  for (size_t k = 0; k < names.size() && k < shown; ++k) list += (k ? ", " : "") + names[k];
  if (names.size() > shown) list += ", ...";
  return list;
}

Status prepare_output_folder(const std::string& dir, bool overwrite,
                             const std::function<bool(std::string_view)>& ours,
                             std::string_view why) {
  const std::vector<std::string> held =
      entries_matching(dir, [](std::string_view) { return true; });
  if (held.empty()) return Status::Ok();
  if (overwrite) return remove_entries(dir, entries_matching(dir, ours));
  constexpr size_t kShown = 3;
  std::string list = entry_list(held, kShown);
  if (held.size() > kShown) list += " (" + std::to_string(held.size()) + " in all)";
  return Status::InvalidArgument(dir + " is not empty (" + list + "): " + std::string(why));
}

}  // namespace loopscope
