#include "sim/io/trace_writer.h"

#include <span>
#include <utility>

#include "sim/base/number_text.h"

namespace loopscope {

namespace {

namespace key = trace_key;

void append_int(std::string* out, long long v) { out->append(std::to_string(v)); }

void append_key(std::string* out, const char* name) {
  out->push_back(',');
  out->push_back('"');
  out->append(name);
  out->append("\":");
}

void append_int_field(std::string* out, const char* name, long long v) {
  append_key(out, name);
  append_int(out, v);
}

void append_name_field(std::string* out, const char* name, const char* value) {
  append_key(out, name);
  out->push_back('"');
  out->append(value);
  out->push_back('"');
}

void append_nodes(std::string* out, std::span<const int> nodes) {
  out->push_back('[');
  for (size_t k = 0; k < nodes.size(); ++k) {
    if (k) out->push_back(',');
    append_int(out, nodes[k]);
  }
  out->push_back(']');
}

// The fields docs/trace.md gives each event type after type, t and vehicle.
void append_event_fields(std::string* out, const Event& e) {
  switch (e.type) {
    case EventType::kMove:
    case EventType::kBacktrack:
      append_int_field(out, key::kFrom, e.from);
      append_int_field(out, key::kTo, e.to);
      append_key(out, key::kArriveS);
      append_json_number(out, e.arrive_s);
      break;
    case EventType::kDepart:
      append_int_field(out, key::kNode, e.node);
      append_key(out, key::kRoute);
      append_nodes(out, e.route);
      break;
    case EventType::kReceive:
      append_int_field(out, key::kNode, e.node);
      append_int_field(out, key::kSender, e.sender);
      break;
    case EventType::kReroute:
      append_int_field(out, key::kAt, e.node);
      append_name_field(out, key::kReason, reroute_reason_name(e.reroute_reason));
      append_key(out, key::kExcluded);
      append_nodes(out, e.excluded);
      append_key(out, key::kRoute);
      if (e.route_found) {
        append_nodes(out, e.route);
      } else {
        out->append("null");
      }
      if (!e.penalized.empty()) {
        append_key(out, key::kPenalized);
        append_nodes(out, e.penalized);
      }
      break;
    case EventType::kForget:
      append_int_field(out, key::kNode, e.node);
      append_name_field(out, key::kReason, forget_reason_name(e.forget_reason));
      break;
    case EventType::kLost:
      append_int_field(out, key::kNode, e.node);
      append_int_field(out, key::kSender, e.sender);
      append_name_field(out, key::kReason, lost_reason_name(e.lost_reason));
      break;
    case EventType::kReject:
      append_int_field(out, key::kNode, e.node);
      append_int_field(out, key::kSender, e.sender);
      append_name_field(out, key::kReason, reject_reason_name(e.reject_reason));
      break;
    case EventType::kRelay:
      append_int_field(out, key::kNode, e.node);
      append_int_field(out, key::kSender, e.sender);
      break;
    case EventType::kUnblocked:
      append_int_field(out, key::kNode, e.node);
      append_name_field(out, key::kReason, unblock_reason_name(e.unblock_reason));
      break;
    case EventType::kArrive:
    case EventType::kBlocked:
    case EventType::kBroadcast:
    case EventType::kFinish:
    case EventType::kObstacleOn:
    case EventType::kObstacleOff:
    case EventType::kFalseReport:
    case EventType::kRefute:
      append_int_field(out, key::kNode, e.node);
      break;
  }
}

}  // namespace

void append_event_line(std::string* out, const Event& e) {
  out->append("{\"");
  out->append(key::kType);
  out->append("\":\"");
  out->append(event_type_name(e.type));
  out->append("\",\"");
  out->append(key::kT);
  out->append("\":");
  append_json_number(out, e.t);
  if (e.vehicle >= 0) append_int_field(out, key::kVehicle, e.vehicle);
  append_event_fields(out, e);
  out->push_back('}');
}

TraceWriter::TraceWriter(std::string path, TraceWriterOptions options)
    : options_(options), file_(path, compression_for_path(path)) {}

Status TraceWriter::begin(const Network& network, const Scenario& scenario, const Config& config,
                          TraceHeaderInfo info) {
  if (Status s = file_.open(); !s.ok()) return s;
  info.receive_events = options_.receive_events;
  harm_ = has_harm_metrics(scenario);
  file_.write(trace_header(network, scenario, config, info));
  file_.write("\n");
  return Status::Ok();
}

void TraceWriter::on_event(const Event& event) {
  if (!options_.receive_events && event.type == EventType::kReceive) return;
  line_.clear();
  append_event_line(&line_, event);
  line_.push_back('\n');
  file_.write(line_);
}

Status TraceWriter::commit(const RunMetrics& metrics) {
  if (!file_.is_open()) return Status::InvalidArgument(path() + ": the trace was not begun");
  file_.write(trace_summary(metrics, {}, harm_));
  file_.write("\n");
  return file_.commit();
}

}  // namespace loopscope
