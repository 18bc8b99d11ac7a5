#include "replay/clip.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "replay/metrics_recorder.h"
#include "replay/trace_reader.h"
#include "replay/trace_summary.h"
#include "sim/base/file_io.h"
#include "sim/base/json_text.h"
#include "sim/base/number_text.h"
#include "sim/io/trace_format.h"

namespace loopscope {

namespace {

namespace key = trace_key;

std::string num(double x) { return json_number(x); }

// Default vehicles: on the road at some time in [from, to]. One pass up to `from` finds
// who finished before it.
Status default_vehicles(const std::string& in, double from, double to, std::vector<int>* out) {
  TraceReader reader;
  if (Status s = reader.open(in); !s.ok()) return s;
  const TraceHeader& h = reader.header();
  std::vector<char> done_before(static_cast<size_t>(h.vehicle_count()), 0);
  TraceEventLine e;
  while (reader.next(&e) && e.event.t < from) {
    if (e.event.type == EventType::kFinish) done_before[static_cast<size_t>(e.event.vehicle)] = 1;
  }
  if (!reader.status().ok()) return reader.status();
  out->clear();
  for (int i = 0; i < h.vehicle_count(); ++i) {
    if (h.traces_vehicle(i) && !done_before[static_cast<size_t>(i)] &&
        h.scenario.vehicles[static_cast<size_t>(i)].depart_s <= to) {
      out->push_back(i);
    }
  }
  return Status::Ok();
}

// The vehicles the clip holds: those asked for (ascending, distinct, held by the trace), or
// by default every vehicle on the road in [from, to].
Status clip_vehicles(const std::string& in, const TraceHeader& h, const ClipOptions& options,
                     double to, std::vector<int>* out) {
  if (options.vehicles.empty()) return default_vehicles(in, options.from_s, to, out);
  std::vector<int> vehicles = options.vehicles;
  std::sort(vehicles.begin(), vehicles.end());
  vehicles.erase(std::unique(vehicles.begin(), vehicles.end()), vehicles.end());
  for (int v : vehicles) {
    if (v < 0 || v >= h.vehicle_count()) {
      return Status::InvalidArgument("clip: vehicle " + std::to_string(v) + " out of range (" +
                                     std::to_string(h.vehicle_count()) + " vehicles)");
    }
    if (!h.traces_vehicle(v)) {
      return Status::InvalidArgument("clip: vehicle " + std::to_string(v) + " is not in " + in +
                                     " (a clip of other vehicles)");
    }
  }
  *out = std::move(vehicles);
  return Status::Ok();
}

// What the clip's own lines are checked and counted against.
TraceHeader clipped_header(const TraceHeader& h, double to, const std::vector<int>& vehicles) {
  TraceHeader clipped;
  clipped.scenario = h.scenario;
  clipped.network = h.network;
  clipped.config = h.config;
  clipped.config.horizon_s = to;
  clipped.receive_events = h.receive_events;
  clipped.clip.present = true;
  clipped.clip.vehicles = vehicles;
  clipped.index_clip();
  return clipped;
}

// The source's header line with the clip's horizon and its "clip" member; the rest, and the
// order of the keys, as written.
std::string clip_header_line(const TraceHeader& h, const std::string& in,
                             const ClipOptions& options, double to,
                             const std::vector<int>& vehicles) {
  nlohmann::ordered_json header = nlohmann::ordered_json::parse(h.text);
  header[key::kConfig][key::kHorizonS] = to;
  if (header.contains(key::kResolvedScenario)) header[key::kResolvedScenario][key::kHorizonS] = to;
  const std::string source =
      options.source.empty() ? std::filesystem::path(in).filename().string() : options.source;
  header[key::kClip] = {{key::kSource, source},
                        {key::kFrom, options.from_s},
                        {key::kTo, to},
                        {key::kVehicles, vehicles}};
  return json_text(header);
}

// The event lines with t <= to of what the clip holds, copied as written; *past_window says
// whether the source goes on after `to`.
Status copy_events(TraceReader* reader, const TraceHeader& clipped, double to, AtomicFile* file,
                   MetricsRecorder* recorder, int64_t* written, bool* past_window) {
  TraceEventLine e;
  *past_window = false;
  while (reader->next(&e)) {
    if (e.event.t > to) {
      *past_window = true;
      break;
    }
    const bool keep = e.event.vehicle < 0 || is_message_event(e.event.type) ||
                      clipped.traces_vehicle(e.event.vehicle);
    if (!keep) continue;
    recorder->on_event(e.event);
    file->write(e.text);
    file->write("\n");
    ++*written;
  }
  return reader->status();
}

// Where the run stopped at `to` ends: the source's end when that comes first (every vehicle
// had finished), else `to`. A trace cut short only knows its events up to its last complete
// t, and not whether more lines of that t were lost.
Status clip_end(const TraceReader& reader, const std::string& in, double to, bool past_window,
                double* end) {
  *end = to;
  if (past_window) return Status::Ok();
  if (reader.complete()) {
    *end = std::min(reader.summary().t, to);
  } else if (!(to < reader.last_t())) {
    return Status::InvalidArgument(in + ": the trace was cut short at t = " + num(reader.last_t()) +
                                   ": a clip of it must end before that (--to)");
  }
  return Status::Ok();
}

}  // namespace

Status clip_trace(const std::string& in, const std::string& out, const ClipOptions& options,
                  ClipResult* result) {
  if (!(options.from_s >= 0) || std::isnan(options.to_s) || options.to_s < options.from_s) {
    return Status::InvalidArgument("clip: the window [" + num(options.from_s) + ", " +
                                   num(options.to_s) + "] is empty or negative");
  }
  TraceReader reader;
  if (Status s = reader.open(in); !s.ok()) return s;
  const TraceHeader& h = reader.header();
  const double to = std::min(options.to_s, h.config.horizon_s);
  std::vector<int> vehicles;
  if (Status s = clip_vehicles(in, h, options, to, &vehicles); !s.ok()) return s;
  const TraceHeader clipped = clipped_header(h, to, vehicles);

  AtomicFile file(out, compression_for_path(out));  // a .gz clip is gzip too
  if (Status s = file.open(); !s.ok()) return s;
  file.write(clip_header_line(h, in, options, to, vehicles));
  file.write("\n");
  MetricsRecorder recorder(clipped);
  int64_t written = 0;
  bool past_window = false;
  double end = to;
  if (Status s = copy_events(&reader, clipped, to, &file, &recorder, &written, &past_window);
      !s.ok()) {
    return s;
  }
  if (Status s = clip_end(reader, in, to, past_window, &end); !s.ok()) return s;
  RunMetrics metrics = recorder.finish(to);
  metrics.end_s = end;
  file.write(trace_summary(metrics, vehicles, has_harm_metrics(h.scenario)));
  file.write("\n");
  if (Status s = file.commit(); !s.ok()) return s;
  if (result) {
    result->vehicles = vehicles;
    result->to_s = to;
    result->events = written;
  }
  return Status::Ok();
}

}  // namespace loopscope
