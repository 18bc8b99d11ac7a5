#pragma once
// Parses one event line of a trace into the simulator's Event, checking every field
// docs/trace.md lists for its type: present, of the right JSON type, indices in range. The fixed
// shapes the trace writer produces go through a hand-written scanner; anything unusual
// (escapes, nested values, odd spacing it cannot follow) falls back to nlohmann-json, so
// both give the same answer and the same messages. Internal to replay/.

#include <string>
#include <string_view>
#include <vector>

#include "sim/base/status.h"
#include "sim/event.h"

namespace loopscope {

enum class LineType { kEvent, kSummary, kHeader, kUnknownEvent };

// What indices are checked against.
struct EventLineLimits {
  int node_count = 0;
  int vehicle_count = 0;
};

// Storage the parsed Event's route and excluded spans point into; reused line to line.
struct EventLineBuffers {
  std::vector<int> route;
  std::vector<int> excluded;
  std::vector<int> penalized;
  std::string type;  // the "type" value, for lines that are not events
};

// kEvent: *out is filled (spans into *buffers, valid until the next parse). kSummary,
// kHeader, kUnknownEvent: only the type was read (buffers->type). Errors name the field:
// "move.to: node 99 out of range (86 nodes)"; the caller adds the file and line.
Status parse_event_line(std::string_view text, const EventLineLimits& limits,
                        EventLineBuffers* buffers, Event* out, LineType* type);

}  // namespace loopscope
