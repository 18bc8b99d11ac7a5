#include "cli/seed_option.h"

#include <charconv>
#include <cstdint>
#include <string>

namespace loopscope {

CLI::Validator seed_validator() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        uint64_t v = 0;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
        if (text.empty() || ec != std::errc() || end != text.data() + text.size()) {
          return text + " is not a seed (an integer from 0 to 18446744073709551615)";
        }
        return std::string();
      },
      "SEED");
}

}  // namespace loopscope
