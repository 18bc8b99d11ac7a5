#pragma once
// Streams a text file line by line through one large buffer, so a trace of several GB
// is read without holding its text. Used by the trace reader and by verify's re-run.

#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include "sim/status.h"

namespace loopscope {

class LineReader {
 public:
  explicit LineReader(size_t buffer_bytes = size_t{1} << 20);
  ~LineReader();
  LineReader(const LineReader&) = delete;
  LineReader& operator=(const LineReader&) = delete;

  Status open(const std::string& path);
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

  std::string path_;
  std::FILE* file_ = nullptr;
  std::vector<char> buffer_;
  size_t begin_ = 0, end_ = 0;  // unread bytes are buffer_[begin_, end_)
  bool eof_ = false;
  bool terminated_ = true;
  int64_t line_number_ = 0;
  Status status_;
};

}  // namespace loopscope
