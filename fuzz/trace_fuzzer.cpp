// The trace reader on arbitrary bytes: it must stop with a Status (naming the file) or
// read to the end, never crash, hang or grow without bound. The reader reads files, so
// the input goes into an in-memory file (memfd) opened by its /proc path.
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <string>

#include "replay/trace_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const int fd = memfd_create("fuzz-trace", 0);
  if (fd < 0) return 0;
  size_t written = 0;
  while (written < size) {
    const ssize_t n = ::write(fd, data + written, size - written);
    if (n <= 0) break;
    written += static_cast<size_t>(n);
  }
  const std::string path = "/proc/self/fd/" + std::to_string(fd);
  loopscope::TraceReader reader;
  if (reader.open(path).ok()) {
    loopscope::TraceEventLine e;
    int64_t lines = 0;
    while (reader.next(&e)) ++lines;
    if (lines != reader.event_count()) __builtin_trap();
    if (!reader.status().ok() && reader.status().message().find(path) == std::string::npos) {
      __builtin_trap();  // every error names its file
    }
  }
  ::close(fd);
  return 0;
}
