#include "replay/line_reader.h"

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <string>

#include <zlib.h>

#include "sim/base/input_limits.h"

namespace loopscope {

LineReader::LineReader(size_t buffer_bytes)
    : buffer_bytes_(buffer_bytes < 64 ? 64 : buffer_bytes) {}

LineReader::~LineReader() {
  if (file_) std::fclose(file_);
  if (gz_) gzclose(gz_);
}

namespace {

// Whether the file starts with gzip's magic bytes; leaves it at its start.
bool is_gzip(std::FILE* file) {
  unsigned char magic[2] = {0, 0};
  const size_t n = std::fread(magic, 1, 2, file);
  std::rewind(file);
  return n == 2 && magic[0] == 0x1f && magic[1] == 0x8b;
}

}  // namespace

Status LineReader::open(const std::string& path) {
  path_ = path;
  file_ = std::fopen(path.c_str(), "rb");
  if (!file_) {
    status_ = Status::IoError(path + ": cannot open: " + std::strerror(errno));
    return status_;
  }
  // The buffer is ours; stdio's own would only add a copy. Allocated here, not before:
  // reading from memory needs none (the fuzzer makes a reader per input).
  std::setvbuf(file_, nullptr, _IONBF, 0);  // before any read, as stdio requires
  if (is_gzip(file_)) {
    std::fclose(file_);
    file_ = nullptr;
    gz_ = gzopen(path.c_str(), "rb");
    if (!gz_) {
      status_ = Status::IoError(path + ": cannot open: " + std::strerror(errno));
      return status_;
    }
    gzbuffer(gz_, 1 << 17);
  }
  buffer_.resize(buffer_bytes_);
  return Status::Ok();
}

void LineReader::open_buffer(std::string_view text, const std::string& name) {
  path_ = name;
  memory_ = text.data();
  begin_ = 0;
  end_ = text.size();
  eof_ = true;  // nothing to refill: the whole text is there
}

bool LineReader::too_long() {
  status_ = Status::LimitExceeded(path_ + ":" + std::to_string(line_number_ + 1) +
                                  ": line: longer than the limit (limit " +
                                  limits::byte_text(max_line_) + ")");
  return false;
}

bool LineReader::refill() {
  if (eof_ || (!file_ && !gz_)) return false;
  if (begin_ > 0) {  // keep the partial line at the front
    std::memmove(buffer_.data(), buffer_.data() + begin_, end_ - begin_);
    end_ -= begin_;
    begin_ = 0;
  }
  if (end_ == buffer_.size()) buffer_.resize(buffer_.size() * 2);  // a line longer than the buffer
  if (gz_) return refill_gzip();
  const size_t n = std::fread(buffer_.data() + end_, 1, buffer_.size() - end_, file_);
  end_ += n;
  if (n == 0) {
    eof_ = true;
    if (std::ferror(file_))
      status_ = Status::IoError(path_ + ": read error: " + std::strerror(errno));
    return false;
  }
  return true;
}

bool LineReader::refill_gzip() {
  const size_t room = std::min<size_t>(buffer_.size() - end_, size_t{1} << 30);
  const int n = gzread(gz_, buffer_.data() + end_, static_cast<unsigned>(room));
  if (n > 0) {
    end_ += static_cast<size_t>(n);
    return true;
  }
  eof_ = true;
  int code = Z_OK;
  const char* why = gzerror(gz_, &code);
  if (n < 0 || (code != Z_OK && code != Z_STREAM_END)) {
    std::string what = why && *why ? why : "read error";
    // zlib names the file first ("<path>: unexpected end of file"): once is enough.
    if (what.rfind(path_ + ": ", 0) == 0) what.erase(0, path_.size() + 2);
    status_ = Status::Corrupt(path_ + ": not a complete gzip file (" + what + ")");
  }
  return false;
}

bool LineReader::next(std::string_view* line) {
  if (!status_.ok()) return false;
  // A line of the limit's length and its "\r\n": past that many bytes without a '\n' the
  // line is refused, so the buffer never holds much more than the limit.
  const size_t cap = static_cast<uint64_t>(max_line_) >= SIZE_MAX - 2
                         ? SIZE_MAX
                         : static_cast<size_t>(max_line_) + 2;
  size_t scanned = 0;  // bytes of the current line already searched for '\n'
  for (;;) {
    const char* start = data() + begin_;
    const size_t available = end_ - begin_;
    const size_t window = std::min(available, cap);
    const void* nl = std::memchr(start + scanned, '\n', window - scanned);
    if (nl) {
      const size_t with_cr = static_cast<size_t>(static_cast<const char*>(nl) - start);
      const size_t len = with_cr > 0 && start[with_cr - 1] == '\r' ? with_cr - 1 : with_cr;
      if (static_cast<uint64_t>(len) > static_cast<uint64_t>(max_line_)) return too_long();
      begin_ += with_cr + 1;
      *line = std::string_view(start, len);
      terminated_ = true;
      ++line_number_;
      return true;
    }
    if (window == cap) return too_long();
    scanned = window;
    if (!refill()) break;
  }
  if (!status_.ok() || begin_ == end_) return false;
  if (static_cast<uint64_t>(end_ - begin_) > static_cast<uint64_t>(max_line_)) return too_long();
  // The last line has no '\n': the file ends mid-line (or its writer left the '\n' out).
  *line = std::string_view(data() + begin_, end_ - begin_);
  begin_ = end_;
  terminated_ = false;
  ++line_number_;
  return true;
}

}  // namespace loopscope
