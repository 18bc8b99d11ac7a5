#include "sim/base/input_limits.h"

#include <gtest/gtest.h>

#include <string>

namespace loopscope {
namespace {

TEST(InputLimits, JsonDepthIsTheLineOfTheFirstBracketPastTheLimit) {
  EXPECT_EQ(limits::json_too_deep_line("{\"a\":[1,{\"b\":[]}]}", 4), 0);
  EXPECT_EQ(limits::json_too_deep_line("{\"a\":[1,{\"b\":[]}]}", 3), 1);
  EXPECT_EQ(limits::json_too_deep_line("[\n[\n[\n[]]]]", 3), 4);
  // Brackets inside strings, escaped quotes included, do not count.
  EXPECT_EQ(limits::json_too_deep_line("[\"[[[[\\\"[[[[\"]", 1), 0);
  // Closing more than was opened never makes the depth negative.
  EXPECT_EQ(limits::json_too_deep_line("]]]]][[", 1), 1);
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  EXPECT_EQ(limits::json_too_deep_line(deep), 1);
  const std::string ok = std::string(64, '[') + std::string(64, ']');
  EXPECT_EQ(limits::json_too_deep_line(ok), 0);
}

TEST(InputLimits, ByteTextUsesTheExactUnit) {
  EXPECT_EQ(limits::byte_text(int64_t{256} << 20), "256 MiB");
  EXPECT_EQ(limits::byte_text(2048), "2 KiB");
  EXPECT_EQ(limits::byte_text(int64_t{4} << 30), "4 GiB");
  EXPECT_EQ(limits::byte_text(1000), "1000 bytes");
}

}  // namespace
}  // namespace loopscope
