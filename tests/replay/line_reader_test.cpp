#include "replay/line_reader.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "sim/base/file_io.h"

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

TEST(LineReader, ReadsAGzipFileWrittenByAtomicFileInGzipMode) {
  // More than AtomicFile's 1 MiB flush, so the deflate stream spans several writes.
  std::vector<std::string> lines;
  for (int i = 0; i < 40000; ++i)
    lines.push_back("{\"t\":" + std::to_string(i) + ",\"pad\":\"" +
                    std::string(static_cast<size_t>(i % 61), 'y') + "\"}");
  const std::string path = testing::scratch_path("lines.jsonl.gz");
  ASSERT_EQ(compression_for_path(path), FileCompression::kGzip);
  EXPECT_EQ(compression_for_path("lines.jsonl"), FileCompression::kNone);
  AtomicFile file(path, FileCompression::kGzip);
  ASSERT_TRUE(file.open().ok());
  size_t bytes = 0;
  for (const std::string& l : lines) {
    file.write(l + "\n");
    bytes += l.size() + 1;
  }
  ASSERT_TRUE(file.commit().ok());
  EXPECT_EQ(file.bytes_written(), static_cast<int64_t>(bytes));
  const std::string stored = testing::read_text(path);
  ASSERT_GE(stored.size(), 2u);
  EXPECT_EQ(static_cast<unsigned char>(stored[0]), 0x1f);  // gzip's magic bytes
  EXPECT_EQ(static_cast<unsigned char>(stored[1]), 0x8b);
  EXPECT_LT(stored.size(), bytes / 3);
  for (size_t buffer : {64u, 1u << 20}) {
    bool terminated = false;
    EXPECT_EQ(all_lines(path, buffer, &terminated), lines) << buffer;
    EXPECT_TRUE(terminated);
  }
}

TEST(LineReader, ATruncatedGzipFileIsAnError) {
  const std::string path = testing::scratch_path("whole.jsonl.gz");
  AtomicFile file(path, FileCompression::kGzip);
  ASSERT_TRUE(file.open().ok());
  for (int i = 0; i < 2000; ++i) file.write("line " + std::to_string(i * 7919) + "\n");
  ASSERT_TRUE(file.commit().ok());
  const std::string whole = testing::read_text(path);
  const std::string cut = testing::scratch_path("cut.jsonl.gz");
  testing::write_text(cut, whole.substr(0, whole.size() / 2));
  LineReader reader;
  ASSERT_TRUE(reader.open(cut).ok());
  std::string_view line;
  while (reader.next(&line)) {
  }
  EXPECT_EQ(reader.status().kind(), StatusKind::kCorrupt);
  EXPECT_EQ(reader.status().message(), cut + ": not a complete gzip file (unexpected end of file)");
}

}  // namespace
}  // namespace loopscope
