#include "replay/line_reader.h"

#include <gtest/gtest.h>

#include "tests/replay/replay_test_support.h"

namespace loopscope {
namespace {

std::vector<std::string> all_lines(const std::string& path, size_t buffer, bool* last_terminated) {
  LineReader reader(buffer);
  EXPECT_TRUE(reader.open(path).ok());
  std::vector<std::string> out;
  std::string_view line;
  while (reader.next(&line)) {
    out.emplace_back(line);
    EXPECT_EQ(reader.line_number(), static_cast<int64_t>(out.size()));
    *last_terminated = reader.line_terminated();
  }
  EXPECT_TRUE(reader.status().ok());
  return out;
}

TEST(LineReader, LinesAcrossBufferEdgesLongerThanTheBufferAndWithoutAFinalNewline) {
  const std::string long_line(1000, 'x');
  const std::string text = "a\r\n\nbb\n" + long_line + "\nlast";
  const std::string path = testing::scratch_path("lines.txt");
  testing::write_text(path, text);
  for (size_t buffer : {64u, 100u, 1u << 20}) {
    bool terminated = true;
    const auto lines = all_lines(path, buffer, &terminated);
    EXPECT_EQ(lines, (std::vector<std::string>{"a", "", "bb", long_line, "last"})) << buffer;
    EXPECT_FALSE(terminated);
  }
  testing::write_text(path, "one\ntwo\n");
  bool terminated = false;
  EXPECT_EQ(all_lines(path, 64, &terminated), (std::vector<std::string>{"one", "two"}));
  EXPECT_TRUE(terminated);
}

TEST(LineReader, AMissingFileNamesIt) {
  LineReader reader;
  const Status s = reader.open("/no/such/file.jsonl");
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("/no/such/file.jsonl"), std::string::npos);
}

}  // namespace
}  // namespace loopscope
