#include "replay/line_reader.h"

#include <cerrno>
#include <cstring>

namespace loopscope {

LineReader::LineReader(size_t buffer_bytes) : buffer_(buffer_bytes < 64 ? 64 : buffer_bytes) {}

LineReader::~LineReader() {
  if (file_) std::fclose(file_);
}

Status LineReader::open(const std::string& path) {
  path_ = path;
  file_ = std::fopen(path.c_str(), "rb");
  if (!file_) {
    status_ = Status::Error(path + ": cannot open: " + std::strerror(errno));
    return status_;
  }
  // The buffer is ours; stdio's own would only add a copy.
  std::setvbuf(file_, nullptr, _IONBF, 0);
  return Status::Ok();
}

bool LineReader::refill() {
  if (eof_ || !file_) return false;
  if (begin_ > 0) {  // keep the partial line at the front
    std::memmove(buffer_.data(), buffer_.data() + begin_, end_ - begin_);
    end_ -= begin_;
    begin_ = 0;
  }
  if (end_ == buffer_.size()) buffer_.resize(buffer_.size() * 2);  // a line longer than the buffer
  const size_t n = std::fread(buffer_.data() + end_, 1, buffer_.size() - end_, file_);
  end_ += n;
  if (n == 0) {
    eof_ = true;
    if (std::ferror(file_))
      status_ = Status::Error(path_ + ": read error: " + std::strerror(errno));
    return false;
  }
  return true;
}

bool LineReader::next(std::string_view* line) {
  size_t scanned = 0;  // bytes of the current line already searched for '\n'
  for (;;) {
    const char* start = buffer_.data() + begin_;
    const size_t available = end_ - begin_;
    const void* nl = std::memchr(start + scanned, '\n', available - scanned);
    if (nl) {
      size_t len = static_cast<size_t>(static_cast<const char*>(nl) - start);
      begin_ += len + 1;
      if (len > 0 && start[len - 1] == '\r') --len;
      *line = std::string_view(start, len);
      terminated_ = true;
      ++line_number_;
      return true;
    }
    scanned = available;
    if (!refill()) break;
  }
  if (!status_.ok() || begin_ == end_) return false;
  // The last line has no '\n': the file ends mid-line (or its writer left the '\n' out).
  *line = std::string_view(buffer_.data() + begin_, end_ - begin_);
  begin_ = end_;
  terminated_ = false;
  ++line_number_;
  return true;
}

}  // namespace loopscope
