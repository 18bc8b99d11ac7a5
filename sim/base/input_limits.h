#pragma once
// The limits on untrusted input, in one place: what a network file, a trace, a sweep grid
// or a command-line flag may hold at most. Past a limit the readers refuse the input with
// a message naming the file, line and field and the limit ("net.json:1: nesting deeper
// than 64 (limit 64)"), never an abort, an out-of-memory or a hang. The user-facing list is
// docs/bad-inputs.md; docs/model.md, docs/trace.md and docs/sweep.md point there.

#include <cstdint>
#include <string>
#include <string_view>

#include "sim/base/status.h"

namespace loopscope::limits {

// Network files (sim/network_io), and the network in a trace header.
inline constexpr int64_t kMaxNetworkFileBytes = int64_t{256} << 20;  // 256 MiB
inline constexpr int kMaxNodes = 1'000'000;
inline constexpr int64_t kMaxArcs = 10'000'000;
// |x|, |y| in metres: far past any map projection (the Earth is 4e7 m around), and small
// enough that sums and squares of coordinates stay finite, even as floats on the GPU.
inline constexpr double kMaxCoordinate = 1e18;
// A travel time, departure, horizon or any sim time in seconds: about 31 years.
inline constexpr double kMaxSeconds = 1e9;

// JSON nesting (networks, trace header and summary lines, grids). nlohmann-json parses
// iteratively but copies, prints and compares recursively: a 100,000-deep [[[[ would
// overflow the stack there. No valid input nests deeper than 4.
inline constexpr int kMaxJsonDepth = 64;

// Traces (replay/trace_reader). A trace has no size limit (it streams); its lines do, so
// a line is refused before more than the limit of it is held in memory. The header holds
// the whole network, hence its larger limit; a summary lists every vehicle.
inline constexpr int64_t kMaxTraceHeaderLineBytes = int64_t{512} << 20;  // 512 MiB
inline constexpr int64_t kMaxTraceLineBytes = int64_t{64} << 20;         // 64 MiB

// Vehicles and obstacles: in a trace header, a grid and on the command line. Obstacles are
// also at most the network's node count (each blocks a distinct node).
inline constexpr int kMaxVehicles = 100'000;
inline constexpr int kMaxObstacles = kMaxNodes;

// Sweep grids (sim/sweep_grid).
inline constexpr int64_t kMaxGridFileBytes = int64_t{1} << 20;  // 1 MiB
inline constexpr int kMaxTrials = 1'000'000;
inline constexpr int64_t kMaxSweepRuns = 10'000'000;
// A shard's manifest.json or runs.csv read back whole by merge and resume (a runs.csv row
// is about 200 bytes: 10 million runs fit).
inline constexpr int64_t kMaxSweepFileBytes = int64_t{4} << 30;  // 4 GiB

// "<bytes> bytes" with a readable unit when exact: "256 MiB".
std::string byte_text(int64_t bytes);

// The 1-based line of the first '[' or '{' nested deeper than `max_depth` (strings and their
// escapes skipped), or 0 when the text nests no deeper. Linear, no allocation: safe to run
// on any input before a recursive parser sees it.
int json_too_deep_line(std::string_view text, int max_depth = kMaxJsonDepth);


}  // namespace loopscope::limits
