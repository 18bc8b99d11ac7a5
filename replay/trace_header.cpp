#include "replay/trace_header.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "replay/json_fields.h"
#include "sim/base/input_limits.h"
#include "sim/io/trace_format.h"

namespace loopscope {

namespace {

using json_fields::ojson;
using namespace json_fields;

std::string at(const std::string& path, size_t k) { return path + "[" + std::to_string(k) + "]"; }

std::string limit_text(int64_t limit) { return std::to_string(limit); }

// Times past the limit would overflow nothing here, but make every later sum meaningless.
Status check_seconds(double value, const std::string& path, const char* key) {
  if (std::fabs(value) <= limits::kMaxSeconds) return Status::Ok();
  return field_error(
      path, key,
      "is too large (limit " + limit_text(static_cast<int64_t>(limits::kMaxSeconds)) + " s)");
}

// A list longer than `limit`: "header.vehicles: 200000 entries (limit 100000)".
Status check_count(const ojson& list, const std::string& path, int64_t limit) {
  if (static_cast<int64_t>(list.size()) <= limit) return Status::Ok();
  return Status::Error(path + ": " + std::to_string(list.size()) + " entries (limit " +
                       limit_text(limit) + ")");
}

Status node_index(const ojson& obj, const std::string& path, const char* key, int node_count,
                  int* out) {
  if (Status s = read_int(obj, path, key, out); !s.ok()) return s;
  if (*out < 0 || *out >= node_count) {
    return field_error(path, key,
                       "node " + std::to_string(*out) + " out of range (" +
                           std::to_string(node_count) + " nodes)");
  }
  return Status::Ok();
}

Status read_config(const ojson& h, Config* c) {
  const std::string path = "header.config";
  auto it = h.find("config");
  if (it == h.end()) return Status::Error("header.config: missing");
  const ojson& j = *it;
  if (Status s = require_object(j, path); !s.ok()) return s;
  Status s;
  if (s = read_int(j, path, "id", &c->id); !s.ok()) return s;
  if (s = read_string(j, path, "name", &c->name); !s.ok()) return s;
  if (s = read_bool(j, path, "comm", &c->comm); !s.ok()) return s;
  if (s = read_bool(j, path, "memory", &c->memory); !s.ok()) return s;
  if (s = read_bool(j, path, "self_reroute", &c->self_reroute); !s.ok()) return s;
  struct Positive {
    const char* key;
    double* value;
  };
  for (const Positive& p :
       {Positive{"clearance_s", &c->clearance_s}, Positive{"reroute_after_s", &c->reroute_after_s},
        Positive{"horizon_s", &c->horizon_s}}) {
    if (s = read_number(j, path, p.key, p.value); !s.ok()) return s;
    if (!(*p.value > 0)) return field_error(path, p.key, "must be > 0");
    if (Status t = check_seconds(*p.value, path, p.key); !t.ok()) return t;
  }
  c->obstacles = true;
  return Status::Ok();
}

Status read_network(const ojson& h, Network* out) {
  const std::string path = "header.network";
  auto it = h.find("network");
  if (it == h.end()) return Status::Error("header.network: missing");
  const ojson& j = *it;
  if (Status s = require_object(j, path); !s.ok()) return s;
  std::string name;
  if (Status s = read_string(j, path, "name", &name); !s.ok()) return s;
  const ojson* nodes_json = nullptr;
  const ojson* arcs_json = nullptr;
  if (Status s = read_array(j, path, "nodes", &nodes_json); !s.ok()) return s;
  if (Status s = read_array(j, path, "arcs", &arcs_json); !s.ok()) return s;
  if (Status s = check_count(*nodes_json, path + ".nodes", limits::kMaxNodes); !s.ok()) return s;
  if (Status s = check_count(*arcs_json, path + ".arcs", limits::kMaxArcs); !s.ok()) return s;
  std::vector<Node> nodes(nodes_json->size());
  for (size_t k = 0; k < nodes.size(); ++k) {
    const std::string p = at(path + ".nodes", k);
    const ojson& n = (*nodes_json)[k];
    Status s = require_object(n, p);
    if (s.ok()) s = read_string(n, p, "id", &nodes[k].id);
    if (s.ok()) s = read_number(n, p, "x", &nodes[k].x);
    if (s.ok()) s = read_number(n, p, "y", &nodes[k].y);
    if (!s.ok()) return s;
  }
  const int node_count = static_cast<int>(nodes.size());
  std::vector<Arc> arcs(arcs_json->size());
  for (size_t k = 0; k < arcs.size(); ++k) {
    const std::string p = at(path + ".arcs", k);
    const ojson& a = (*arcs_json)[k];
    Status s = require_object(a, p);
    if (s.ok()) s = node_index(a, p, "from", node_count, &arcs[k].from);
    if (s.ok()) s = node_index(a, p, "to", node_count, &arcs[k].to);
    if (s.ok()) s = read_number(a, p, "travel_s", &arcs[k].travel_s);
    if (!s.ok()) return s;
  }
  // What is left (empty graph, travel times <= 0, duplicate ids) check_network names.
  if (Status s = check_network(nodes, arcs); !s.ok()) {
    return Status::Error(path + ": " + s.message());
  }
  *out = Network(std::move(name), std::move(nodes), std::move(arcs));
  return Status::Ok();
}

Status read_vehicles(const ojson& h, int node_count, std::vector<VehicleSpec>* out) {
  const std::string path = "header.vehicles";
  const ojson* list = nullptr;
  if (Status s = read_array(h, "header", "vehicles", &list); !s.ok()) return s;
  if (Status s = check_count(*list, path, limits::kMaxVehicles); !s.ok()) return s;
  out->resize(list->size());
  for (size_t k = 0; k < list->size(); ++k) {
    const std::string p = at(path, k);
    const ojson& v = (*list)[k];
    VehicleSpec& spec = (*out)[k];
    int id = -1;
    Status s = require_object(v, p);
    if (s.ok()) s = read_int(v, p, "id", &id);
    if (s.ok() && id != static_cast<int>(k)) {
      s = field_error(p, "id",
                      "is " + std::to_string(id) + ", expected its index " + std::to_string(k));
    }
    if (s.ok()) s = node_index(v, p, "source", node_count, &spec.source);
    if (s.ok()) s = node_index(v, p, "destination", node_count, &spec.destination);
    if (s.ok() && spec.destination == spec.source) {
      s = field_error(p, "destination", "equals the source " + std::to_string(spec.source));
    }
    if (s.ok()) s = read_number(v, p, "depart_s", &spec.depart_s);
    if (s.ok() && spec.depart_s < 0) s = field_error(p, "depart_s", "is negative");
    if (s.ok()) s = check_seconds(spec.depart_s, p, "depart_s");
    if (!s.ok()) return s;
  }
  return Status::Ok();
}

Status read_obstacles(const ojson& h, int node_count, std::vector<ObstacleSpec>* out) {
  const std::string path = "header.obstacles";
  const ojson* list = nullptr;
  if (Status s = read_array(h, "header", "obstacles", &list); !s.ok()) return s;
  // Each obstacle blocks its own node: more obstacles than nodes cannot be.
  if (Status s = check_count(*list, path, std::min<int64_t>(node_count, limits::kMaxObstacles));
      !s.ok())
    return s;
  out->resize(list->size());
  for (size_t k = 0; k < list->size(); ++k) {
    const std::string p = at(path, k);
    const ojson& o = (*list)[k];
    ObstacleSpec& spec = (*out)[k];
    Status s = require_object(o, p);
    if (s.ok()) s = node_index(o, p, "node", node_count, &spec.node);
    if (s.ok()) s = read_number(o, p, "appear_s", &spec.appear_s);
    if (s.ok()) s = check_seconds(spec.appear_s, p, "appear_s");
    if (!s.ok()) return s;
    auto clear = o.find("clear_s");
    if (clear == o.end()) return field_error(p, "clear_s", "missing (null: the whole run)");
    if (clear->is_null()) {
      spec.clear_s = std::numeric_limits<double>::infinity();
    } else if (s = read_number(o, p, "clear_s", &spec.clear_s); !s.ok()) {
      return field_error(p, "clear_s", "expected a number or null, got " + describe(*clear));
    } else if (spec.clear_s < spec.appear_s) {
      return field_error(p, "clear_s", "is before appear_s");
    } else if (s = check_seconds(spec.clear_s, p, "clear_s"); !s.ok()) {
      return s;
    }
  }
  return Status::Ok();
}

Status read_clip(const ojson& h, int vehicle_count, TraceClipInfo* out) {
  auto it = h.find("clip");
  if (it == h.end()) return Status::Ok();
  const std::string path = "header.clip";
  const ojson& c = *it;
  if (Status s = require_object(c, path); !s.ok()) return s;
  out->present = true;
  Status s = read_string(c, path, "source", &out->source);
  if (s.ok()) s = read_number(c, path, "from", &out->from_s);
  if (s.ok()) s = read_number(c, path, "to", &out->to_s);
  const ojson* list = nullptr;
  if (s.ok()) s = read_array(c, path, "vehicles", &list);
  if (!s.ok()) return s;
  for (size_t k = 0; k < list->size(); ++k) {
    const ojson& v = (*list)[k];
    const std::string p = at(path + ".vehicles", k);
    if (!v.is_number_integer() || v.get<int64_t>() < 0 || v.get<int64_t>() >= vehicle_count) {
      return Status::Error(p + ": " + describe(v) + " is no vehicle index (" +
                           std::to_string(vehicle_count) + " vehicles)");
    }
    const int id = v.get<int>();
    if (!out->vehicles.empty() && id <= out->vehicles.back()) {
      return Status::Error(p + ": vehicle indices must be ascending and distinct");
    }
    out->vehicles.push_back(id);
  }
  return Status::Ok();
}

Status parse_header_json(const ojson& h, TraceHeader* out) {
  if (Status s = require_object(h, "header"); !s.ok()) return s;
  std::string type, format;
  if (Status s = read_string(h, "header", "type", &type); !s.ok()) return s;
  if (type != "header") {
    return Status::Error("header.type: \"" + type +
                         "\": line 1 of a trace must be its header (\"type\":\"header\")");
  }
  if (Status s = read_string(h, "header", "format", &format); !s.ok()) return s;
  if (format != kTraceFormat) {
    return Status::Error("header.format: \"" + format + "\" is not a loopscope trace (expected \"" +
                         kTraceFormat + "\")");
  }
  int version = 0;
  if (Status s = read_int(h, "header", "version", &version); !s.ok()) return s;
  if (version != kTraceVersion) {
    return Status::Error("header.version: version " + std::to_string(version) +
                         " is not supported (this reader reads version " +
                         std::to_string(kTraceVersion) + ")");
  }
  Status s = read_string(h, "header", "generator", &out->generator);
  if (s.ok()) s = read_uint64(h, "header", "seed", &out->seed);
  if (s.ok()) s = read_config(h, &out->config);
  if (s.ok()) s = read_network(h, &out->network);
  if (s.ok()) s = read_vehicles(h, out->network.node_count(), &out->scenario.vehicles);
  if (s.ok()) s = read_obstacles(h, out->network.node_count(), &out->scenario.obstacles);
  if (!s.ok()) return s;
  out->receive_events = true;  // a header without the field has them
  if (h.contains("receive_events")) {
    if (s = read_bool(h, "header", "receive_events", &out->receive_events); !s.ok()) return s;
  }
  out->clip = {};
  return read_clip(h, out->vehicle_count(), &out->clip);
}

}  // namespace

void TraceHeader::index_clip() {
  traced_.assign(scenario.vehicles.size(), clip.present ? 0 : 1);
  for (int v : clip.vehicles) traced_[v] = 1;
}

Status parse_trace_header(std::string_view line, const std::string& where, TraceHeader* out) {
  if (const int depth_line = limits::json_too_deep_line(line); depth_line > 0) {
    return Status::Error(where + ": header: JSON nesting deeper than " +
                         std::to_string(limits::kMaxJsonDepth) + " (limit " +
                         std::to_string(limits::kMaxJsonDepth) + ")");
  }
  ojson h;
  try {
    h = ojson::parse(line.begin(), line.end());
  } catch (const ojson::exception& e) {  // parse_error, or out_of_range for 1e999
    return Status::Error(where + ": header: not valid JSON (" + e.what() + ")");
  }
  if (Status s = parse_header_json(h, out); !s.ok())
    return Status::Error(where + ": " + s.message());
  out->json = std::move(h);
  out->index_clip();
  return Status::Ok();
}

}  // namespace loopscope
