#include "replay/trace_header.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>

#include "replay/json_fields.h"
#include "sim/base/input_limits.h"
#include "sim/base/json_text.h"
#include "sim/io/network_json.h"
#include "sim/io/trace_format.h"

namespace loopscope {

namespace {

using json_fields::json;
using namespace json_fields;
namespace key = trace_key;

const std::string kHeader = "header";

std::string at(const std::string& path, size_t k) { return path + "[" + std::to_string(k) + "]"; }
std::string member(const char* name) { return kHeader + "." + name; }

std::string limit_text(int64_t limit) { return std::to_string(limit); }

// Times past the limit would overflow nothing here, but make every later sum meaningless.
Status check_seconds(double value, const std::string& path, const char* key) {
  if (std::fabs(value) <= limits::kMaxSeconds) return Status::Ok();
  return Status::LimitExceeded(path + "." + key + ": is too large (limit " +
                               limit_text(static_cast<int64_t>(limits::kMaxSeconds)) + " s)");
}

// A list longer than `limit`: "header.vehicles: 200000 entries (limit 100000)".
Status check_count(const json& list, const std::string& path, int64_t limit) {
  if (static_cast<int64_t>(list.size()) <= limit) return Status::Ok();
  return Status::LimitExceeded(path + ": " + std::to_string(list.size()) + " entries (limit " +
                               limit_text(limit) + ")");
}

Status node_index(const json& obj, const std::string& path, const char* key, int node_count,
                  int* out) {
  if (Status s = read_int(obj, path, key, out); !s.ok()) return s;
  if (*out < 0 || *out >= node_count) {
    return field_error(path, key,
                       "node " + std::to_string(*out) + " out of range (" +
                           std::to_string(node_count) + " nodes)");
  }
  return Status::Ok();
}

Status read_config(const json& h, Config* c) {
  const std::string path = member(key::kConfig);
  const json* j = nullptr;
  if (Status s = read_member(h, kHeader, key::kConfig, &j); !s.ok()) return s;
  if (Status s = require_object(*j, path); !s.ok()) return s;
  Status s;
  if (s = read_int(*j, path, key::kId, &c->id); !s.ok()) return s;
  if (s = read_string(*j, path, key::kName, &c->name); !s.ok()) return s;
  if (s = read_bool(*j, path, key::kComm, &c->comm); !s.ok()) return s;
  if (s = read_bool(*j, path, key::kMemory, &c->memory); !s.ok()) return s;
  if (s = read_bool(*j, path, key::kSelfReroute, &c->self_reroute); !s.ok()) return s;
  struct Positive {
    const char* key;
    double* value;
  };
  for (const Positive& p : {Positive{key::kClearanceS, &c->clearance_s},
                            Positive{key::kRerouteAfterS, &c->reroute_after_s},
                            Positive{key::kHorizonS, &c->horizon_s}}) {
    if (s = read_number(*j, path, p.key, p.value); !s.ok()) return s;
    if (!(*p.value > 0)) return field_error(path, p.key, "must be > 0");
    if (Status t = check_seconds(*p.value, path, p.key); !t.ok()) return t;
  }
  c->obstacles = true;
  return Status::Ok();
}

// The same reader as a network JSON file's (docs/trace.md: the header's "network" is that
// object), so the same checks and messages.
Status read_network(const json& h, Network* out) {
  const json* j = nullptr;
  if (Status s = read_member(h, kHeader, key::kNetwork, &j); !s.ok()) return s;
  return read_network_json(*j, member(key::kNetwork), "", out);
}

Status read_vehicle(const json& v, const std::string& p, size_t k, int node_count,
                    VehicleSpec* spec) {
  int id = -1;
  Status s = require_object(v, p);
  if (s.ok()) s = read_int(v, p, key::kId, &id);
  if (s.ok() && id != static_cast<int>(k)) {
    s = field_error(p, key::kId,
                    "is " + std::to_string(id) + ", expected its index " + std::to_string(k));
  }
  if (s.ok()) s = node_index(v, p, key::kSource, node_count, &spec->source);
  if (s.ok()) s = node_index(v, p, key::kDestination, node_count, &spec->destination);
  if (s.ok() && spec->destination == spec->source) {
    s = field_error(p, key::kDestination, "equals the source " + std::to_string(spec->source));
  }
  if (s.ok()) s = read_number(v, p, key::kDepartS, &spec->depart_s);
  if (s.ok() && spec->depart_s < 0) s = field_error(p, key::kDepartS, "is negative");
  if (s.ok()) s = check_seconds(spec->depart_s, p, key::kDepartS);
  // Beyond the paper: the configuration it plays (mixed adoption), and whether it attacks.
  if (s.ok() && v.contains(key::kConfig)) {
    s = read_int(v, p, key::kConfig, &spec->config);
    if (s.ok() && (spec->config < 2 || spec->config > kConfigCount)) {
      s = field_error(p, key::kConfig,
                      "must be a configuration 2..6 (got " + std::to_string(spec->config) + ")");
    }
  }
  if (s.ok() && v.contains(key::kAttacker)) s = read_bool(v, p, key::kAttacker, &spec->attacker);
  return s;
}

Status read_vehicles(const json& h, int node_count, std::vector<VehicleSpec>* out) {
  const std::string path = member(key::kVehicles);
  const json* list = nullptr;
  if (Status s = read_array(h, kHeader, key::kVehicles, &list); !s.ok()) return s;
  if (Status s = check_count(*list, path, limits::kMaxVehicles); !s.ok()) return s;
  out->resize(list->size());
  for (size_t k = 0; k < list->size(); ++k) {
    if (Status s = read_vehicle((*list)[k], at(path, k), k, node_count, &(*out)[k]); !s.ok()) {
      return s;
    }
  }
  return Status::Ok();
}

Status read_obstacle(const json& o, const std::string& p, int node_count, ObstacleSpec* spec) {
  Status s = require_object(o, p);
  if (s.ok()) s = node_index(o, p, key::kNode, node_count, &spec->node);
  if (s.ok()) s = read_number(o, p, key::kAppearS, &spec->appear_s);
  if (s.ok()) s = check_seconds(spec->appear_s, p, key::kAppearS);
  if (!s.ok()) return s;
  auto clear = o.find(key::kClearS);
  if (clear == o.end()) return field_error(p, key::kClearS, "missing (null: the whole run)");
  if (clear->is_null()) {
    spec->clear_s = std::numeric_limits<double>::infinity();
  } else if (s = read_number(o, p, key::kClearS, &spec->clear_s); !s.ok()) {
    return field_error(p, key::kClearS, "expected a number or null, got " + describe(*clear));
  } else if (spec->clear_s < spec->appear_s) {
    return field_error(p, key::kClearS, "is before appear_s");
  } else if (s = check_seconds(spec->clear_s, p, key::kClearS); !s.ok()) {
    return s;
  }
  if (o.contains(key::kSeverity)) {  // a partial obstacle
    if (s = read_number(o, p, key::kSeverity, &spec->severity); !s.ok()) return s;
    if (!(spec->severity > 0 && spec->severity <= 1)) {
      return field_error(p, key::kSeverity, "must be in (0, 1]");
    }
  }
  return Status::Ok();
}

// The attackers' reports (docs/trace.md: "false_reports"), optional.
Status read_false_reports(const json& h, const TraceHeader& header, std::vector<FalseReport>* out) {
  out->clear();
  if (!h.contains(key::kFalseReports)) return Status::Ok();
  const std::string path = member(key::kFalseReports);
  const json* list = nullptr;
  if (Status s = read_array(h, kHeader, key::kFalseReports, &list); !s.ok()) return s;
  for (size_t k = 0; k < list->size(); ++k) {
    const json& r = (*list)[k];
    const std::string p = at(path, k);
    FalseReport report;
    Status s = require_object(r, p);
    if (s.ok()) s = read_int(r, p, key::kVehicle, &report.vehicle);
    if (s.ok() && (report.vehicle < 0 || report.vehicle >= header.vehicle_count() ||
                   !header.scenario.vehicles[static_cast<size_t>(report.vehicle)].attacker)) {
      s = field_error(p, key::kVehicle, "is no attacker of header.vehicles");
    }
    if (s.ok()) s = node_index(r, p, key::kNode, header.network.node_count(), &report.node);
    if (s.ok()) s = read_number(r, p, key::kT, &report.t);
    if (s.ok() && report.t < 0) s = field_error(p, key::kT, "is negative");
    if (s.ok()) s = check_seconds(report.t, p, key::kT);
    if (!s.ok()) return s;
    out->push_back(report);
  }
  return Status::Ok();
}

// The scenario file the run stands for: its mechanisms are the configuration's (docs/trace.md).
Status read_resolved_scenario(const json& h, TraceHeader* out) {
  out->settings.reset();
  auto it = h.find(key::kResolvedScenario);
  if (it == h.end()) return Status::Ok();  // an older trace: the paper's rules
  ScenarioSource source;
  source.name = member(key::kResolvedScenario);
  source.lines = false;
  ScenarioSettings settings;
  if (Status s = parse_scenario(json_text(*it), source, &settings); !s.ok()) {
    return Status::Corrupt(s.message());
  }
  out->config.mechanisms = settings.model.mechanisms;
  out->settings = std::move(settings);
  if (h.contains(key::kChannelSeed)) {
    return read_uint64(h, kHeader, key::kChannelSeed, &out->scenario.channel_seed);
  }
  return Status::Ok();
}

Status read_obstacles(const json& h, int node_count, std::vector<ObstacleSpec>* out) {
  const std::string path = member(key::kObstacles);
  const json* list = nullptr;
  if (Status s = read_array(h, kHeader, key::kObstacles, &list); !s.ok()) return s;
  // Each obstacle blocks its own node: more obstacles than nodes cannot be.
  if (Status s = check_count(*list, path, std::min<int64_t>(node_count, limits::kMaxObstacles));
      !s.ok())
    return s;
  out->resize(list->size());
  for (size_t k = 0; k < list->size(); ++k) {
    if (Status s = read_obstacle((*list)[k], at(path, k), node_count, &(*out)[k]); !s.ok()) {
      return s;
    }
  }
  return Status::Ok();
}

Status read_clip(const json& h, int vehicle_count, TraceClipInfo* out) {
  auto it = h.find(key::kClip);
  if (it == h.end()) return Status::Ok();
  const std::string path = member(key::kClip);
  const json& c = *it;
  if (Status s = require_object(c, path); !s.ok()) return s;
  out->present = true;
  Status s = read_string(c, path, key::kSource, &out->source);
  if (s.ok()) s = read_number(c, path, key::kFrom, &out->from_s);
  if (s.ok()) s = read_number(c, path, key::kTo, &out->to_s);
  const json* list = nullptr;
  if (s.ok()) s = read_array(c, path, key::kVehicles, &list);
  if (!s.ok()) return s;
  for (size_t k = 0; k < list->size(); ++k) {
    const json& v = (*list)[k];
    const std::string p = at(path + "." + key::kVehicles, k);
    if (!v.is_number_integer() || v.get<int64_t>() < 0 || v.get<int64_t>() >= vehicle_count) {
      return Status::Corrupt(p + ": " + describe(v) + " is no vehicle index (" +
                             std::to_string(vehicle_count) + " vehicles)");
    }
    const int id = v.get<int>();
    if (!out->vehicles.empty() && id <= out->vehicles.back()) {
      return Status::Corrupt(p + ": vehicle indices must be ascending and distinct");
    }
    out->vehicles.push_back(id);
  }
  return Status::Ok();
}

// "type", "format" and "version": whether this is a loopscope trace this reader reads.
Status read_identity(const json& h) {
  std::string type, format;
  if (Status s = read_string(h, kHeader, key::kType, &type); !s.ok()) return s;
  if (type != kHeaderLineType) {
    return Status::Corrupt(member(key::kType) + ": \"" + type +
                           "\": line 1 of a trace must be its header (\"type\":\"header\")");
  }
  if (Status s = read_string(h, kHeader, key::kFormat, &format); !s.ok()) return s;
  if (format != kTraceFormat) {
    return Status::Corrupt(member(key::kFormat) + ": \"" + format +
                           "\" is not a loopscope trace (expected \"" + kTraceFormat + "\")");
  }
  int version = 0;
  if (Status s = read_int(h, kHeader, key::kVersion, &version); !s.ok()) return s;
  if (version != kTraceVersion) {
    return Status::Corrupt(member(key::kVersion) + ": version " + std::to_string(version) +
                           " is not supported (this reader reads version " +
                           std::to_string(kTraceVersion) + ")");
  }
  return Status::Ok();
}

Status parse_header_json(const json& h, TraceHeader* out) {
  if (Status s = require_object(h, kHeader); !s.ok()) return s;
  if (Status s = read_identity(h); !s.ok()) return s;
  Status s = read_string(h, kHeader, key::kGenerator, &out->generator);
  if (s.ok()) s = read_uint64(h, kHeader, key::kSeed, &out->seed);
  if (s.ok()) s = read_config(h, &out->config);
  if (s.ok()) s = read_network(h, &out->network);
  if (s.ok()) s = read_vehicles(h, out->network.node_count(), &out->scenario.vehicles);
  if (s.ok()) s = read_obstacles(h, out->network.node_count(), &out->scenario.obstacles);
  if (!s.ok()) return s;
  out->receive_events = true;  // a header without the field has them
  if (h.contains(key::kReceiveEvents)) {
    if (s = read_bool(h, kHeader, key::kReceiveEvents, &out->receive_events); !s.ok()) return s;
  }
  if (s = read_false_reports(h, *out, &out->scenario.false_reports); !s.ok()) return s;
  if (s = read_resolved_scenario(h, out); !s.ok()) return s;
  out->clip = {};
  return read_clip(h, out->vehicle_count(), &out->clip);
}

}  // namespace

Config TraceHeader::vehicle_config(int i) const {
  const int own = scenario.vehicles[static_cast<size_t>(i)].config;
  return own == 0 ? config : config_like(own, config);
}

void TraceHeader::index_clip() {
  traced_.assign(scenario.vehicles.size(), clip.present ? 0 : 1);
  for (int v : clip.vehicles) traced_[v] = 1;
}

Status parse_trace_header(std::string_view line, const std::string& where, TraceHeader* out) {
  json h;
  Status s = parse_line(line, kHeaderLineType, &h);
  if (s.ok()) s = parse_header_json(h, out);
  if (!s.ok()) return s.prefixed(where + ": ");
  out->text = std::string(line);
  out->index_clip();
  return Status::Ok();
}

}  // namespace loopscope
