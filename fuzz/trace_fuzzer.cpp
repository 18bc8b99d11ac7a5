// The trace reader on arbitrary bytes: it must stop with a Status (naming the file) or
// read to the end, never crash, hang or grow without bound. The input is read in place
// (TraceReader::open_buffer): no file per input, so it runs as fast as the other targets.
#include <cstdint>
#include <string>
#include <string_view>

#include "replay/trace_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string kName = "fuzz.jsonl";
  loopscope::TraceReader reader;
  if (reader.open_buffer(std::string_view(reinterpret_cast<const char*>(data), size), kName).ok()) {
    loopscope::TraceEventLine e;
    int64_t lines = 0;
    while (reader.next(&e)) ++lines;
    if (lines != reader.event_count()) __builtin_trap();
  }
  if (!reader.status().ok() && reader.status().message().find(kName) == std::string::npos) {
    __builtin_trap();  // every error names its file
  }
  return 0;
}
