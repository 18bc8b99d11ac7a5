#pragma once
// Cuts a smaller trace out of a trace: a time window and/or some vehicles. The clip is a
// valid trace in its own right and passes verify, metrics and re-run alike:
//
//  - It is the run stopped at `to`: every event with t <= to is kept and the header's
//    horizon_s becomes `to` (when that is earlier), so its summary holds the metrics at
//    that horizon and playing the header again gives exactly its events.
//  - Events before `from` stay: they are what the state at `from` is made of (a trace
//    has no snapshot record). `from` picks the default vehicles and is written to the
//    header as where playback starts.
//  - Vehicles: those asked for, by default every vehicle on the road at some time in
//    [from, to] (departs by `to`, has not finished before `from`). The header keeps all
//    vehicles, so every index (senders included) stays valid, and says which ones the
//    clip holds in "clip":{"source","from","to","vehicles"}. The clip holds those
//    vehicles' events, every obstacle_on/off and every broadcast (what the held vehicles
//    receive: their memory is rebuilt from broadcasts); its summary lists the held
//    vehicles, means and success rate over them.
//  - Lines are copied as written. The file appears only when complete (written under a
//    temporary name beside it, then renamed: sim/base/file_io.h's AtomicFile).

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "sim/base/status.h"

namespace loopscope {

struct ClipOptions {
  double from_s = 0.0;
  double to_s = std::numeric_limits<double>::infinity();
  std::vector<int> vehicles;  // empty: every vehicle on the road in [from, to]
  // What the header's clip.source names; empty: the file name of `in`.
  std::string source;
};

struct ClipResult {
  std::vector<int> vehicles;  // held, ascending
  double to_s = 0.0;          // the clip's horizon
  int64_t events = 0;         // event lines written
};

// Writes the clip of the trace at `in` to `out`. Errors name the file and line (a bad
// trace) or the option (an empty window, a vehicle out of range).
Status clip_trace(const std::string& in, const std::string& out, const ClipOptions& options,
                  ClipResult* result);

}  // namespace loopscope
