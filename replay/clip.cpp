#include "replay/clip.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "replay/metrics_recorder.h"
#include "replay/trace_reader.h"
#include "replay/trace_summary.h"
#include "sim/io/trace_format.h"

namespace loopscope {

namespace {

std::string num(double x) {
  std::string s;
  append_json_number(&s, x);
  return s;
}

// The output file under "<out>.tmp" until commit(); removed if never committed.
class TempFile {
 public:
  explicit TempFile(std::string path) : path_(std::move(path)), tmp_(path_ + ".tmp") {}
  ~TempFile() {
    if (file_) std::fclose(file_);
    if (!committed_) std::remove(tmp_.c_str());
  }
  Status open() {
    file_ = std::fopen(tmp_.c_str(), "wb");
    if (!file_) return Status::Error("cannot write " + path_ + ": " + std::strerror(errno));
    return Status::Ok();
  }
  void write(std::string_view text) {
    if (error_ == 0 && std::fwrite(text.data(), 1, text.size(), file_) != text.size()) {
      error_ = errno != 0 ? errno : EIO;
    }
  }
  Status commit() {
    // The first error's errno: fclose may set another (or none) after a failed write.
    if (error_ == 0 && std::fflush(file_) != 0) error_ = errno != 0 ? errno : EIO;
    if (std::fclose(file_) != 0 && error_ == 0) error_ = errno != 0 ? errno : EIO;
    file_ = nullptr;
    if (error_ != 0) return Status::Error("cannot write " + path_ + ": " + std::strerror(error_));
    if (std::rename(tmp_.c_str(), path_.c_str()) != 0) {
      return Status::Error(path_ + ": cannot move into place: " + std::strerror(errno));
    }
    committed_ = true;
    return Status::Ok();
  }

 private:
  std::string path_, tmp_;
  std::FILE* file_ = nullptr;
  int error_ = 0;  // errno of the first failed write
  bool committed_ = false;
};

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

}  // namespace

Status clip_trace(const std::string& in, const std::string& out, const ClipOptions& options,
                  ClipResult* result) {
  if (!(options.from_s >= 0) || std::isnan(options.to_s) || options.to_s < options.from_s) {
    return Status::Error("clip: the window [" + num(options.from_s) + ", " + num(options.to_s) +
                         "] is empty or negative");
  }
  TraceReader reader;
  if (Status s = reader.open(in); !s.ok()) return s;
  const TraceHeader& h = reader.header();
  const double to = std::min(options.to_s, h.config.horizon_s);

  std::vector<int> vehicles = options.vehicles;
  std::sort(vehicles.begin(), vehicles.end());
  vehicles.erase(std::unique(vehicles.begin(), vehicles.end()), vehicles.end());
  for (int v : vehicles) {
    if (v < 0 || v >= h.vehicle_count()) {
      return Status::Error("clip: vehicle " + std::to_string(v) + " out of range (" +
                           std::to_string(h.vehicle_count()) + " vehicles)");
    }
    if (!h.traces_vehicle(v)) {
      return Status::Error("clip: vehicle " + std::to_string(v) + " is not in " + in +
                           " (a clip of other vehicles)");
    }
  }
  if (options.vehicles.empty()) {
    if (Status s = default_vehicles(in, options.from_s, to, &vehicles); !s.ok()) return s;
  }

  TraceHeader clipped;  // what the clip's own lines are checked and counted against
  clipped.scenario = h.scenario;
  clipped.network = h.network;
  clipped.config = h.config;
  clipped.config.horizon_s = to;
  clipped.clip.present = true;
  clipped.clip.vehicles = vehicles;
  clipped.index_clip();

  nlohmann::ordered_json header = h.json;
  header["config"]["horizon_s"] = to;
  header["clip"] = {{"source", std::filesystem::path(in).filename().string()},
                    {"from", options.from_s},
                    {"to", to},
                    {"vehicles", vehicles}};

  TempFile file(out);
  if (Status s = file.open(); !s.ok()) return s;
  file.write(header.dump());
  file.write("\n");
  MetricsRecorder recorder(clipped);
  int64_t written = 0;
  TraceEventLine e;
  bool past_window = false;
  while (reader.next(&e)) {
    if (e.event.t > to) {
      past_window = true;
      break;
    }
    const bool keep = e.event.vehicle < 0 || e.event.type == EventType::kBroadcast ||
                      clipped.traces_vehicle(e.event.vehicle);
    if (!keep) continue;
    recorder.on_event(e.event);
    file.write(e.text);
    file.write("\n");
    ++written;
  }
  if (!reader.status().ok()) return reader.status();
  // Where the run stopped at `to` ends: the source's end when that comes first (every
  // vehicle had finished), else `to`. A trace cut short only knows its events up to its
  // last complete t, and not whether more lines of that t were lost.
  double end = to;
  if (!past_window) {
    if (reader.complete()) {
      end = std::min(reader.summary().t, to);
    } else if (!(to < reader.last_t())) {
      return Status::Error(in + ": the trace was cut short at t = " + num(reader.last_t()) +
                           ": a clip of it must end before that (--to)");
    }
  }
  RunMetrics metrics = recorder.finish(to);
  metrics.end_s = end;
  file.write(trace_summary_for(metrics, vehicles).dump());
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
