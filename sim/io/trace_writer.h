#pragma once
// Writes a run as JSON Lines (docs/trace.md) while it runs. The file appears at its
// path only when commit() succeeds: until then it is "<path>.tmp", and a writer
// destroyed without commit() removes it, so a failed or killed run leaves no
// half-written trace under the final name. Every write, flush and close is checked: a full
// disk reads "cannot write <path>: No space left on device".

#include <cstdio>
#include <string>

#include "sim/event.h"
#include "sim/base/status.h"
#include "sim/io/trace_format.h"

namespace loopscope {

struct TraceWriterOptions {
  bool receive_events = true;  // false: leave receive events out (the header says so)
};

class TraceWriter : public EventSink {
 public:
  explicit TraceWriter(std::string path, TraceWriterOptions options = {});
  ~TraceWriter() override;
  TraceWriter(const TraceWriter&) = delete;
  TraceWriter& operator=(const TraceWriter&) = delete;

  // Opens "<path>.tmp" and writes the header. Call once, before the run.
  Status begin(const Network& network, const Scenario& scenario, const Config& config,
               TraceHeaderInfo info);
  void on_event(const Event& event) override;
  // Writes the summary line, flushes, closes and renames to the final path.
  Status commit(const RunMetrics& metrics);

  const std::string& path() const { return path_; }

 private:
  void flush_if_full();
  void write_buffer();

  std::string path_;
  std::string tmp_path_;
  TraceWriterOptions options_;
  std::FILE* file_ = nullptr;
  std::string buffer_;
  int error_ = 0;  // errno of the first failed write, 0 if none
};

// Formats one event as its trace line (no newline). Exposed for tests and other sinks.
void append_event_line(std::string* out, const Event& event);

}  // namespace loopscope
