#pragma once
// A simulation run indexed as a Timeline with no trace file in between: what
// `loopscope render loop` films. The Timeline is the one Timeline::load gives for the trace
// `loopscope run --trace` writes of the same run (same header, events and summary).

#include <string>

#include "replay/timeline.h"
#include "sim/config.h"
#include "sim/event.h"
#include "sim/io/trace_format.h"
#include "sim/metrics.h"
#include "sim/network.h"
#include "sim/scenario.h"

namespace loopscope {

// Runs `scenario` under `config` on `network` and indexes its events. `name` stands for
// the trace's path in messages ("the Config 4 run"). `metrics` (may be null) gets the run's.
// `also` (may be null) sees every event too, in trace order, as the engine reports it (a
// replay/vehicle_story.h recorder, a checksum of the trace the run would write).
Status run_timeline(const Network& network, const Scenario& scenario, const Config& config,
                    const TraceHeaderInfo& info, const std::string& name, Timeline* out,
                    RunMetrics* metrics = nullptr, EventSink* also = nullptr);

}  // namespace loopscope
