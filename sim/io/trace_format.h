#pragma once
// The event trace's format, shared by the writer (sim/trace_writer.h) and any reader.
// The contract is ../docs/trace.md (user-facing) and TRACE.md; names there are never
// renamed or dropped, only added to.

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "sim/base/number_text.h"
#include "sim/config.h"
#include "sim/metrics.h"
#include "sim/network.h"
#include "sim/scenario.h"

namespace loopscope {

inline constexpr const char* kTraceFormat = "loopscope-trace";
inline constexpr int kTraceVersion = 1;

// What the header records besides the network, scenario and configuration.
struct TraceHeaderInfo {
  uint64_t seed = 0;
  bool receive_events = true;
  // Optional description of how the scenario was drawn (written as "scenario").
  nlohmann::ordered_json scenario_spec;
};

// Line 1 of a trace. Config 1 lists no obstacles (its draw's obstacles are removed).
nlohmann::ordered_json trace_header(const Network& network, const Scenario& scenario,
                                    const Config& config, const TraceHeaderInfo& info);
// The last line.
nlohmann::ordered_json trace_summary(const RunMetrics& metrics);

}  // namespace loopscope
