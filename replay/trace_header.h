#pragma once
// Line 1 of a trace (docs/trace.md, "header"), read back into the simulator's own types so
// that a trace alone can redraw every frame and run the simulation again.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <optional>
#include "sim/base/status.h"
#include "sim/config.h"

#include "sim/network.h"
#include "sim/scenario.h"
#include "sim/scenario_file.h"

namespace loopscope {

// A clip (replay/clip.h) says so in its header: which window of which trace it keeps and
// whose events it holds.
struct TraceClipInfo {
  bool present = false;
  std::string source;  // the trace it was cut from
  double from_s = 0.0, to_s = 0.0;
  std::vector<int> vehicles;  // ascending header indices whose events the clip holds
};

struct TraceHeader {
  std::string generator;
  uint64_t seed = 0;
  Config config;  // `obstacles` is true: the header's obstacle list already says which;
                  // its mechanisms are resolved_scenario's (the paper's without one)
  Network network;
  Scenario scenario;  // vehicles, obstacle windows and false reports, in header order
  std::optional<ScenarioSettings> settings;  // "resolved_scenario", when the trace has one
  bool receive_events = true;
  TraceClipInfo clip;
  std::string text;  // the line as read (a clip rewrites it; `replay info` shows parts of it)

  int vehicle_count() const { return static_cast<int>(scenario.vehicles.size()); }
  // The configuration vehicle i plays: the header's, or its own under mixed adoption.
  Config vehicle_config(int i) const;
  // Whether the trace holds vehicle i's events: every vehicle, unless it is a clip of some.
  bool traces_vehicle(int i) const { return traced_[i] != 0; }
  // Fills the per-vehicle lookup behind traces_vehicle (parse_trace_header calls it).
  void index_clip();

 private:
  std::vector<char> traced_;
};

// Parses and checks a header line. `where` ("trace.jsonl:1") starts every message, which
// then names the field: "trace.jsonl:1: header.vehicles[2].source: node 99 out of range
// (86 nodes)". The "network" member is read by the network JSON reader (sim/io/network_json.h),
// as a network file is: "trace.jsonl:1: header.network.nodes[3].x: must be a number (got
// \"20\")". On error *out is unspecified.
Status parse_trace_header(std::string_view line, const std::string& where, TraceHeader* out);

}  // namespace loopscope
