#pragma once
// Streams a trace (JSON Lines, docs/trace.md) and checks it as it goes: the header's format,
// version and fields, every event line's fields and indices, t never decreasing, and each
// vehicle's events in the order the model makes them (replay/event_rules.h). Errors name
// the file, line and field: "trace.jsonl:17: move.to: node 99 out of range (86 nodes)".
//
// A trace whose summary line is missing was cut short (a killed run): it reads to its
// last complete line with a warning, and a last line the file ends in the middle of is
// dropped. Memory stays that of one line and the per-vehicle checks, whatever the size; a
// line over its limit (512 MiB the header, 64 MiB any other; sim/base/input_limits.h) is an error.
//
//   TraceReader reader;
//   if (Status s = reader.open(path); !s.ok()) ...
//   TraceEventLine e;
//   while (reader.next(&e)) use(e.event);
//   if (!reader.status().ok()) ...

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "replay/trace_header.h"
#include "replay/trace_summary.h"
#include "sim/base/status.h"
#include "sim/event.h"

namespace loopscope {

struct TraceEventLine {
  Event event;            // route and excluded point into the reader: valid until next()
  int64_t line = 0;       // 1-based line number
  std::string_view text;  // the line as written, valid until next()
};

class TraceReader {
 public:
  TraceReader();
  ~TraceReader();
  TraceReader(const TraceReader&) = delete;
  TraceReader& operator=(const TraceReader&) = delete;

  // Opens `path` and reads and checks its header (line 1).
  Status open(const std::string& path);
  // The same on a trace already in memory (the fuzzer, tests): `text` must outlive the
  // reader; `name` stands for the path in messages and path().
  Status open_buffer(std::string_view text, const std::string& name);
  const TraceHeader& header() const;

  // The next event line, checked. Lines of event types docs/trace.md does not list are skipped
  // (the format may add kinds) and counted in a warning. False at the end of the events:
  // then status() says whether everything up to there was valid.
  bool next(TraceEventLine* out);
  const Status& status() const;

  // Known once next() has returned false with status ok:
  bool complete() const;                // the summary line is there
  const TraceSummary& summary() const;  // REQUIRES: complete()
  // Cut short, skipped lines: one sentence each, naming the file (and line).
  const std::vector<std::string>& warnings() const;

  int64_t event_count() const;  // event lines returned so far
  double last_t() const;        // t of the last event returned (0 before any)
  const std::string& path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace loopscope
