#include "sim/base/input_limits.h"

#include <sys/stat.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>

namespace loopscope::limits {

std::string byte_text(int64_t bytes) {
  if (bytes >= (int64_t{1} << 20) && bytes % (int64_t{1} << 20) == 0) {
    return std::to_string(bytes >> 20) + " MiB";
  }
  if (bytes >= 1024 && bytes % 1024 == 0) return std::to_string(bytes >> 10) + " KiB";
  return std::to_string(bytes) + " bytes";
}

int json_too_deep_line(std::string_view text, int max_depth) {
  int depth = 0;
  int line = 1;
  bool in_string = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
    } else if (in_string) {
      if (c == '\\') {
        ++i;  // the escaped character cannot end the string
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > max_depth) return line;
    } else if (c == ']' || c == '}') {
      if (depth > 0) --depth;
    }
  }
  return 0;
}

Status read_file_limited(const std::string& path, int64_t max_bytes, const char* what,
                         std::string* out) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) {
    const int err = errno;  // before building the message, which may allocate
    return Status::Error("cannot open '" + path + "': " + std::strerror(err));
  }
  // A regular file's size is known up front; a pipe or device is counted as it is read.
  struct stat st {};
  if (::fstat(::fileno(f), &st) == 0 && S_ISREG(st.st_mode) && st.st_size > max_bytes) {
    std::fclose(f);
    return Status::Error(path + ": " + what + " is " + std::to_string(st.st_size) +
                         " bytes, larger than the limit (limit " + byte_text(max_bytes) + ")");
  }
  std::string text;
  std::array<char, 1 << 16> buf;
  size_t got = 0;
  while ((got = std::fread(buf.data(), 1, buf.size(), f)) > 0) {
    if (static_cast<int64_t>(text.size() + got) > max_bytes) {
      std::fclose(f);
      return Status::Error(path + ": " + what + " is larger than the limit (limit " +
                           byte_text(max_bytes) + ")");
    }
    text.append(buf.data(), got);
  }
  const bool failed = std::ferror(f) != 0;
  const int err = errno;
  std::fclose(f);
  if (failed) return Status::Error("cannot read '" + path + "': " + std::strerror(err));
  *out = std::move(text);
  return Status::Ok();
}

}  // namespace loopscope::limits
