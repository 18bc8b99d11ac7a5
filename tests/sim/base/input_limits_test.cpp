#include "sim/base/input_limits.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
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
  EXPECT_EQ(limits::byte_text(1000), "1000 bytes");
}

class ReadFileLimited : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ =
        (std::filesystem::temp_directory_path() /
         ("loopscope_limits_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
          "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name()))
            .string();
  }
  void TearDown() override { std::remove(path_.c_str()); }
  void Write(size_t bytes) {
    std::FILE* f = std::fopen(path_.c_str(), "wb");
    ASSERT_NE(f, nullptr);
    const std::string text(bytes, 'x');
    ASSERT_EQ(std::fwrite(text.data(), 1, text.size(), f), text.size());
    std::fclose(f);
  }
  std::string path_;
};

TEST_F(ReadFileLimited, ReadsAFileUpToTheLimit) {
  Write(1024);
  std::string text = "old";
  ASSERT_TRUE(limits::read_file_limited(path_, 1024, "the file", &text).ok());
  EXPECT_EQ(text, std::string(1024, 'x'));
}

TEST_F(ReadFileLimited, RefusesALargerFileNamingItAndTheLimit) {
  Write(1025);
  std::string text = "old";
  const Status s = limits::read_file_limited(path_, 1024, "the grid file", &text);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message(),
            path_ + ": the grid file is 1025 bytes, larger than the limit (limit 1 KiB)");
  EXPECT_EQ(text, "old");
}

TEST_F(ReadFileLimited, CountsAStreamThatHasNoSize) {
  // /dev/zero is endless: without the running count this would never return.
  std::string text;
  const Status s = limits::read_file_limited("/dev/zero", 1 << 20, "the network file", &text);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message(), "/dev/zero: the network file is larger than the limit (limit 1 MiB)");
}

TEST(InputLimits, AMissingFileNamesIt) {
  std::string text;
  const Status s = limits::read_file_limited("/no/such/file.json", 10, "the grid file", &text);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("cannot open '/no/such/file.json'"), std::string::npos);
}

}  // namespace
}  // namespace loopscope
