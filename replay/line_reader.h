#pragma once
// Streams a text file line by line through one large buffer, so a trace of several GB
// is read without holding its text; or reads text already in memory (the fuzzer, tests).
// Used by the trace reader and by verify's re-run. A gzip file (a .jsonl.gz trace, known by
// its magic bytes, not its name) is decompressed as it is read; a truncated or corrupt one
// is an error ("trace.jsonl.gz: not a complete gzip file (unexpected end of file)").
//
// A line longer than max_line_bytes() is an error ("trace.jsonl:7: line: longer than the
// limit (limit 64 MiB)"), found before more than the limit of it is held in memory.

#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include "sim/base/status.h"

struct gzFile_s;

namespace loopscope {

class LineReader {
 public:
  explicit LineReader(size_t buffer_bytes = size_t{1} << 20);
  ~LineReader();
  LineReader(const LineReader&) = delete;
  LineReader& operator=(const LineReader&) = delete;

  Status open(const std::string& path);
  // Reads `text`, which must outlive the reader; `name` stands for the path in messages.
  void open_buffer(std::string_view text, const std::string& name);
  // The longest line next() returns; may change between lines (default: no limit).
  void set_max_line_bytes(int64_t bytes) { max_line_ = bytes; }
  int64_t max_line_bytes() const { return max_line_; }
  // The next line without its '\n' (and without a '\r' before it); false at the end of the
  // file or on a read error (see status()). The view is valid until the next call.
  bool next(std::string_view* line);
  // 1-based number of the line next() returned last.
  int64_t line_number() const { return line_number_; }
  // Whether the line next() returned last ended with '\n' (false: the file ends mid-line).
  bool line_terminated() const { return terminated_; }
  const Status& status() const { return status_; }
  const std::string& path() const { return path_; }

 private:
  bool refill();
  bool refill_gzip();
  bool too_long();
  const char* data() const { return memory_ ? memory_ : buffer_.data(); }

  std::string path_;
  std::FILE* file_ = nullptr;
  gzFile_s* gz_ = nullptr;  // instead of file_ for a gzip file
  size_t buffer_bytes_;
  std::vector<char> buffer_;
  const char* memory_ = nullptr;  // open_buffer's text, read in place
  size_t begin_ = 0, end_ = 0;    // unread bytes are data()[begin_, end_)
  int64_t max_line_ = INT64_MAX;
  bool eof_ = false;
  bool terminated_ = true;
  int64_t line_number_ = 0;
  Status status_;
};

}  // namespace loopscope
