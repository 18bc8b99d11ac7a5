#include "replay/run_timeline.h"

#include "replay/trace_header.h"
#include "replay/trace_summary.h"
#include "sim/engine.h"

namespace loopscope {

Status run_timeline(const Network& network, const Scenario& scenario, const Config& config,
                    const TraceHeaderInfo& info, const std::string& name, Timeline* out,
                    RunMetrics* metrics, EventSink* also) {
  // The header and summary go through their text form and the reader's parsers, so the
  // Timeline holds exactly what it would read back from the file.
  TraceHeader header;
  const std::string header_line = trace_header(network, scenario, config, info);
  if (Status s = parse_trace_header(header_line, name + ":1", &header); !s.ok()) return s;
  const TraceHeader summary_header = header;  // the summary is checked against it
  Engine engine(network);
  RunMetrics run;
  // Both sinks see each event, the timeline's first.
  struct Tee final : EventSink {
    EventSink* first = nullptr;
    EventSink* second = nullptr;
    void on_event(const Event& e) override {
      first->on_event(e);
      second->on_event(e);
    }
  };
  const auto play = [&](EventSink* sink, TraceSummary* summary) -> Status {
    Tee tee;
    tee.first = sink;
    tee.second = also;
    run = engine.run(scenario, config, also ? static_cast<EventSink*>(&tee) : sink);
    return parse_trace_summary(trace_summary(run, {}, has_harm_metrics(scenario)),
                               name + ": summary", summary_header, summary);
  };
  if (Status s = Timeline::from_events(name, std::move(header), play, out); !s.ok()) return s;
  if (metrics) *metrics = run;
  return Status::Ok();
}

}  // namespace loopscope
