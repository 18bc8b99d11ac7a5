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

TEST(LineReader, ALineOverTheLimitIsAnErrorWithItsNumberFromAFileOrMemory) {
  // Line 3 has 11 bytes; a limit of 10 refuses it, whatever the buffer, and a line of
  // exactly the limit passes, "\r\n" or not.
  const std::string text = "0123456789\r\n0123456789\n0123456789A\nnever\n";
  const std::string path = testing::scratch_path("long.txt");
  testing::write_text(path, text);
  for (size_t buffer : {64u, 1u << 20}) {
    for (bool memory : {false, true}) {
      SCOPED_TRACE(std::to_string(buffer) + (memory ? " memory" : " file"));
      LineReader reader(buffer);
      if (memory) {
        reader.open_buffer(text, "long.txt");
      } else {
        ASSERT_TRUE(reader.open(path).ok());
      }
      reader.set_max_line_bytes(10);
      std::string_view line;
      ASSERT_TRUE(reader.next(&line));
      EXPECT_EQ(line, "0123456789");
      ASSERT_TRUE(reader.next(&line));
      EXPECT_FALSE(reader.next(&line));
      EXPECT_EQ(reader.status().message(), (memory ? std::string("long.txt") : path) +
                                               ":3: line: longer than the limit (limit 10 bytes)");
      EXPECT_FALSE(reader.next(&line));  // it stays stopped
    }
  }
}

TEST(LineReader, AFileLongerThanTheLimitIsRefusedWithoutReadingItAll) {
  // 4 MiB of one line with a limit of 100 bytes: refused once 102 bytes hold no newline.
  const std::string path = testing::scratch_path("one_line.txt");
  testing::write_text(path, std::string(size_t{4} << 20, 'y'));
  LineReader reader(64);
  ASSERT_TRUE(reader.open(path).ok());
  reader.set_max_line_bytes(100);
  std::string_view line;
  EXPECT_FALSE(reader.next(&line));
  EXPECT_EQ(reader.status().message(), path + ":1: line: longer than the limit (limit 100 bytes)");
}

TEST(LineReader, ReadsTextInMemoryLikeAFile) {
  LineReader reader;
  reader.open_buffer("a\r\n\nbb\nlast", "mem");
  std::vector<std::string> lines;
  std::string_view line;
  while (reader.next(&line)) lines.emplace_back(line);
  EXPECT_TRUE(reader.status().ok());
  EXPECT_EQ(lines, (std::vector<std::string>{"a", "", "bb", "last"}));
  EXPECT_FALSE(reader.line_terminated());
  EXPECT_EQ(reader.path(), "mem");
}

TEST(LineReader, AMissingFileNamesIt) {
  LineReader reader;
  const Status s = reader.open("/no/such/file.jsonl");
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("/no/such/file.jsonl"), std::string::npos);
}

}  // namespace
}  // namespace loopscope
