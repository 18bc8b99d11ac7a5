#include "sim/base/json_key_lines.h"

#include <vector>

namespace loopscope {

std::map<std::string, int> json_key_lines(std::string_view text) {
  struct Frame {
    bool object;
    std::string key;
    bool expect_key;
  };
  std::map<std::string, int> out;
  std::vector<Frame> stack;
  int line = 1;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
    } else if (c == '{' || c == '[') {
      stack.push_back({c == '{', "", c == '{'});
    } else if ((c == '}' || c == ']') && !stack.empty()) {
      stack.pop_back();
    } else if (c == ',' && !stack.empty() && stack.back().object) {
      stack.back().expect_key = true;
    } else if (c == '"') {
      const size_t start = ++i;
      while (i < text.size() && text[i] != '"') i += text[i] == '\\' ? 2 : 1;
      if (stack.empty() || !stack.back().object || !stack.back().expect_key) continue;
      stack.back().key = std::string(text.substr(start, i - start));
      stack.back().expect_key = false;
      std::string path;
      for (const Frame& f : stack) {
        if (!f.object) break;  // keys inside arrays are not named
        path += (path.empty() ? "" : ".") + f.key;
      }
      out[path] = line;
    }
  }
  return out;
}

}  // namespace loopscope
