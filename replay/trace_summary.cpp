#include "replay/trace_summary.h"

#include "replay/json_fields.h"
#include "sim/base/input_limits.h"
#include "sim/io/trace_format.h"

namespace loopscope {

namespace {
using json_fields::ojson;
using namespace json_fields;

Status parse_summary_json(const ojson& j, const TraceHeader& header, TraceSummary* out) {
  const std::string path = "summary";
  if (Status s = require_object(j, path); !s.ok()) return s;
  Status s = read_number(j, path, "t", &out->t);
  const ojson* list = nullptr;
  if (s.ok()) s = read_array(j, path, "vehicles", &list);
  if (!s.ok()) return s;
  const std::vector<int> expected = traced_vehicles(header);
  if (list->size() != expected.size()) {
    return Status::Error("summary.vehicles: lists " + std::to_string(list->size()) +
                         " vehicles, the trace holds " + std::to_string(expected.size()));
  }
  out->ids.clear();
  out->metrics = RunMetrics{};
  out->metrics.end_s = out->t;
  for (size_t k = 0; k < list->size(); ++k) {
    const std::string p = "summary.vehicles[" + std::to_string(k) + "]";
    const ojson& v = (*list)[k];
    VehicleMetrics m;
    int id = -1;
    s = require_object(v, p);
    if (s.ok()) s = read_int(v, p, "id", &id);
    if (s.ok() && id != expected[k]) {
      s = field_error(p, "id",
                      "is " + std::to_string(id) + ", expected " + std::to_string(expected[k]) +
                          " (vehicles in index order)");
    }
    if (s.ok()) s = read_number(v, p, "travel_s", &m.travel_s);
    if (s.ok()) s = read_number(v, p, "wait_s", &m.wait_s);
    if (s.ok()) s = read_int(v, p, "recalculations", &m.recalculations);
    if (s.ok()) s = read_int(v, p, "encounters", &m.encounters);
    if (s.ok()) s = read_int(v, p, "repeat_encounters", &m.repeat_encounters);
    if (s.ok()) s = read_int(v, p, "backtracks", &m.backtracks);
    if (s.ok()) s = read_number(v, p, "distance_m", &m.distance_m);
    if (s.ok()) s = read_bool(v, p, "finished", &m.finished);
    if (!s.ok()) return s;
    out->ids.push_back(id);
    out->metrics.vehicles.push_back(m);
  }
  auto mean = j.find("mean");
  if (mean == j.end()) return Status::Error("summary.mean: missing");
  if (s = require_object(*mean, "summary.mean"); !s.ok()) return s;
  RunMetrics& m = out->metrics;
  s = read_number(*mean, "summary.mean", "travel_s", &m.mean_travel_s);
  if (s.ok()) s = read_number(*mean, "summary.mean", "wait_s", &m.mean_wait_s);
  if (s.ok()) s = read_number(*mean, "summary.mean", "recalculations", &m.mean_recalculations);
  if (s.ok()) s = read_number(j, path, "success_rate", &m.success_rate);
  if (s.ok()) s = read_int(j, path, "messages", &m.messages);
  if (s.ok()) s = read_int(j, path, "message_bytes", &m.message_bytes);
  return s;
}
}  // namespace

std::vector<int> traced_vehicles(const TraceHeader& header) {
  std::vector<int> ids;
  for (int i = 0; i < header.vehicle_count(); ++i) {
    if (header.traces_vehicle(i)) ids.push_back(i);
  }
  return ids;
}

Status parse_trace_summary(std::string_view line, const std::string& where,
                           const TraceHeader& header, TraceSummary* out) {
  if (limits::json_too_deep_line(line) > 0) {
    return Status::Error(where + ": summary: JSON nesting deeper than " +
                         std::to_string(limits::kMaxJsonDepth) + " (limit " +
                         std::to_string(limits::kMaxJsonDepth) + ")");
  }
  ojson j;
  try {
    j = ojson::parse(line.begin(), line.end());
  } catch (const ojson::exception& e) {
    return Status::Error(where + ": summary: not valid JSON (" + e.what() + ")");
  }
  if (Status s = parse_summary_json(j, header, out); !s.ok()) {
    return Status::Error(where + ": " + s.message());
  }
  out->json = std::move(j);
  return Status::Ok();
}

nlohmann::ordered_json trace_summary_for(const RunMetrics& metrics, std::span<const int> ids) {
  nlohmann::ordered_json s = trace_summary(metrics);
  for (size_t k = 0; k < ids.size() && k < s["vehicles"].size(); ++k)
    s["vehicles"][k]["id"] = ids[k];
  return s;
}

}  // namespace loopscope
