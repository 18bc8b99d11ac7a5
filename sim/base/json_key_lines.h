#pragma once
// The line each object key of a JSON text is on, by its dotted path ("base.memory.policy"),
// so that messages about a value can say where it is: nlohmann-json keeps no positions once a
// text has parsed. Keys inside arrays are not named. Linear, no recursion.

#include <map>
#include <string>
#include <string_view>

namespace loopscope {

// REQUIRES: `text` is valid JSON (parse it first). A key given twice maps to its last line.
std::map<std::string, int> json_key_lines(std::string_view text);

}  // namespace loopscope
