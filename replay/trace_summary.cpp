#include "replay/trace_summary.h"

#include <nlohmann/json.hpp>

#include "replay/json_fields.h"
#include "sim/io/trace_format.h"

namespace loopscope {

namespace {
using json_fields::json;
using namespace json_fields;
namespace key = trace_key;

const std::string kSummary = kSummaryLineType;

Status read_vehicle(const json& v, const std::string& p, int expected_id, VehicleMetrics* m) {
  int id = -1;
  Status s = require_object(v, p);
  if (s.ok()) s = read_int(v, p, key::kId, &id);
  if (s.ok() && id != expected_id) {
    s = field_error(p, key::kId,
                    "is " + std::to_string(id) + ", expected " + std::to_string(expected_id) +
                        " (vehicles in index order)");
  }
  if (s.ok()) s = read_number(v, p, key::kTravelS, &m->travel_s);
  if (s.ok()) s = read_number(v, p, key::kWaitS, &m->wait_s);
  if (s.ok()) s = read_int(v, p, key::kRecalculations, &m->recalculations);
  if (s.ok()) s = read_int(v, p, key::kEncounters, &m->encounters);
  if (s.ok()) s = read_int(v, p, key::kRepeatEncounters, &m->repeat_encounters);
  if (s.ok()) s = read_int(v, p, key::kBacktracks, &m->backtracks);
  if (s.ok()) s = read_number(v, p, key::kDistanceM, &m->distance_m);
  if (s.ok()) s = read_bool(v, p, key::kFinished, &m->finished);
  // With false reports in the header (docs/trace.md): the harm they did.
  if (s.ok() && v.contains(key::kDetourS)) s = read_number(v, p, key::kDetourS, &m->detour_s);
  if (s.ok() && v.contains(key::kFalseAvoidances)) {
    s = read_int(v, p, key::kFalseAvoidances, &m->false_avoidances);
  }
  return s;
}

Status read_vehicles(const json& j, const TraceHeader& header, TraceSummary* out) {
  const json* list = nullptr;
  if (Status s = read_array(j, kSummary, key::kVehicles, &list); !s.ok()) return s;
  const std::vector<int> expected = traced_vehicles(header);
  if (list->size() != expected.size()) {
    return Status::Corrupt(kSummary + "." + key::kVehicles + ": lists " +
                           std::to_string(list->size()) + " vehicles, the trace holds " +
                           std::to_string(expected.size()));
  }
  out->ids.clear();
  for (size_t k = 0; k < list->size(); ++k) {
    const std::string p = kSummary + "." + key::kVehicles + "[" + std::to_string(k) + "]";
    VehicleMetrics m;
    if (Status s = read_vehicle((*list)[k], p, expected[k], &m); !s.ok()) return s;
    out->ids.push_back(expected[k]);
    out->metrics.vehicles.push_back(m);
  }
  return Status::Ok();
}

Status read_means(const json& j, RunMetrics* m) {
  const std::string path = kSummary + "." + key::kMean;
  const json* mean = nullptr;
  Status s = read_member(j, kSummary, key::kMean, &mean);
  if (s.ok()) s = require_object(*mean, path);
  if (s.ok()) s = read_number(*mean, path, key::kTravelS, &m->mean_travel_s);
  if (s.ok()) s = read_number(*mean, path, key::kWaitS, &m->mean_wait_s);
  if (s.ok()) s = read_number(*mean, path, key::kRecalculations, &m->mean_recalculations);
  return s;
}

Status parse_summary_json(const json& j, const TraceHeader& header, TraceSummary* out) {
  if (Status s = require_object(j, kSummary); !s.ok()) return s;
  if (Status s = read_number(j, kSummary, key::kT, &out->t); !s.ok()) return s;
  out->metrics = RunMetrics{};
  out->metrics.end_s = out->t;
  RunMetrics& m = out->metrics;
  Status s = read_vehicles(j, header, out);
  if (s.ok()) s = read_means(j, &m);
  if (s.ok()) s = read_number(j, kSummary, key::kSuccessRate, &m.success_rate);
  if (s.ok()) s = read_int(j, kSummary, key::kMessages, &m.messages);
  if (s.ok()) s = read_int(j, kSummary, key::kMessageBytes, &m.message_bytes);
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
  json j;
  Status s = parse_line(line, kSummaryLineType, &j);
  if (s.ok()) s = parse_summary_json(j, header, out);
  if (!s.ok()) return s.prefixed(where + ": ");
  out->text = std::string(line);
  return Status::Ok();
}

}  // namespace loopscope
