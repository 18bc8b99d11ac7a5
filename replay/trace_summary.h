#pragma once
// The last line of a trace (TRACE.md "summary"): the run's metrics as the simulator
// counted them, read back so verify can recompute and compare them.

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "replay/trace_header.h"
#include "sim/metrics.h"
#include "sim/base/status.h"

namespace loopscope {

struct TraceSummary {
  double t = 0.0;               // when the run ended
  std::vector<int> ids;         // header index of each entry of metrics.vehicles
  RunMetrics metrics;           // the fields TRACE.md lists; other means stay 0
  nlohmann::ordered_json json;  // the line as read (verify compares every number in it)
};

// Parses and checks a summary line against its header: every vehicle the trace holds is
// listed once, in index order. `where` ("trace.jsonl:412") starts every message.
Status parse_trace_summary(std::string_view line, const std::string& where,
                           const TraceHeader& header, TraceSummary* out);

// The summary line for `metrics`, whose vehicles are the header vehicles `ids` (a clip
// holds some of them): trace_summary() with each entry's "id" set to its header index.
nlohmann::ordered_json trace_summary_for(const RunMetrics& metrics, std::span<const int> ids);

// The header indices of the vehicles a trace holds, ascending.
std::vector<int> traced_vehicles(const TraceHeader& header);

}  // namespace loopscope
