#pragma once
// Where two traces of one draw part (`loopscope replay diff A B`, docs/trace.md "Comparing two
// traces"): the same network, vehicles and obstacles, run under the same or another
// configuration. It finds the first event line that differs (with both lines and their sim
// times), then per vehicle the deltas of the summary's metrics, the routing loops
// (replay/loop_finder.h) one has and the other not, and the totals. Traces of different
// draws are refused, saying what differs in their headers.

#include <cstdint>
#include <string>
#include <vector>

#include "replay/loop_finder.h"
#include "replay/trace_header.h"
#include "sim/base/status.h"
#include "sim/metrics.h"

namespace loopscope {

// What differs between two headers' draws ("the vehicles: vehicle 3 departs at 2.1 s in A,
// 2.4 s in B"), or "" when they are one draw. The configuration may differ; a Config 1 trace
// lists no obstacles and matches any obstacles.
std::string trace_draw_difference(const TraceHeader& a, const TraceHeader& b);

struct TraceDiffLine {
  int64_t line = 0;    // 1-based, the same in both traces (the headers are line 1)
  double t = 0.0;      // its sim time; the trace's end when `ended`
  std::string text;    // the line as written; empty when `ended`
  bool ended = false;  // the trace's events end before this line
};

struct VehicleDelta {
  int vehicle = 0;
  VehicleMetrics a, b;
};

// A loop episode found in one trace with no episode of the same vehicle over the same
// obstacles in the other.
struct LoopOnlyIn {
  bool in_a = true;
  LoopEpisode episode;
};

struct TraceDiff {
  std::string a_path, b_path;
  Config a_config, b_config;
  bool identical = false;              // every line, header and summary included, the same
  bool events_differ = false;          // false: the event lines are the same
  TraceDiffLine a_first, b_first;      // when events_differ: the first line that differs
  bool summaries = false;              // both have one: the metrics below are set
  std::vector<VehicleDelta> vehicles;  // those whose metrics differ, ascending
  RunMetrics a_total, b_total;         // the summaries' means, success rate and messages
  std::vector<LoopOnlyIn> loops;       // A's first, then B's, each by vehicle and start
  int a_loops = 0, b_loops = 0;        // episodes in each
};

// Errors: a trace that does not load, traces of different draws (InvalidArgument, naming
// both files and what differs).
Status diff_traces(const std::string& a, const std::string& b, TraceDiff* out);

}  // namespace loopscope
