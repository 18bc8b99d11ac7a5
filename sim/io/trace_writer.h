#pragma once
// Writes a run as JSON Lines (docs/trace.md) while it runs. The file appears at its path only
// when commit() succeeds: until then it is a temporary file beside it (sim/base/file_io.h's
// AtomicFile), and a writer destroyed without commit() removes it, so a failed or killed run
// leaves no half-written trace under the final name. Every write is checked: a full disk
// reads "cannot write <path>: No space left on device". A path ending in ".gz" is written
// gzip-compressed (`zcat trace.jsonl.gz | jq` reads it; every trace reader does too).

#include <string>

#include "sim/base/file_io.h"
#include "sim/base/status.h"
#include "sim/config.h"
#include "sim/event.h"
#include "sim/io/trace_format.h"
#include "sim/metrics.h"
#include "sim/network.h"
#include "sim/scenario.h"

namespace loopscope {

struct TraceWriterOptions {
  bool receive_events = true;  // false: leave receive events out (the header says so)
};

class TraceWriter : public EventSink {
 public:
  explicit TraceWriter(std::string path, TraceWriterOptions options = {});
  TraceWriter(const TraceWriter&) = delete;
  TraceWriter& operator=(const TraceWriter&) = delete;

  // Creates the temporary file and writes the header. Call once, before the run.
  Status begin(const Network& network, const Scenario& scenario, const Config& config,
               TraceHeaderInfo info);
  void on_event(const Event& event) override;
  // Writes the summary line and puts the file in place.
  Status commit(const RunMetrics& metrics);

  const std::string& path() const { return file_.path(); }

 private:
  TraceWriterOptions options_;
  AtomicFile file_;
  std::string line_;   // the event line being written, reused
  bool harm_ = false;  // the summary has the harm metrics (has_harm_metrics)
};

// Formats one event as its trace line (no newline). Exposed for tests and other sinks.
void append_event_line(std::string* out, const Event& event);

}  // namespace loopscope
