#pragma once
// The last line of a trace (docs/trace.md, "summary"): the run's metrics as the simulator
// counted them, read back so verify can recompute and compare them. The line itself is
// written by sim/io/trace_format.h's trace_summary().

#include <string>
#include <string_view>
#include <vector>

#include "replay/trace_header.h"
#include "sim/base/status.h"
#include "sim/metrics.h"

namespace loopscope {

struct TraceSummary {
  double t = 0.0;        // when the run ended
  std::vector<int> ids;  // header index of each entry of metrics.vehicles
  RunMetrics metrics;    // the fields docs/trace.md lists; other means stay 0
  std::string text;      // the line as read (verify compares every number in it)
};

// Parses and checks a summary line against its header: every vehicle the trace holds is
// listed once, in index order. `where` ("trace.jsonl:412") starts every message.
Status parse_trace_summary(std::string_view line, const std::string& where,
                           const TraceHeader& header, TraceSummary* out);

// The header indices of the vehicles a trace holds, ascending.
std::vector<int> traced_vehicles(const TraceHeader& header);

}  // namespace loopscope
