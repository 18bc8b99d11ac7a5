#include "sim/io/trace_writer.h"

#include <cerrno>
#include <cstring>

namespace loopscope {

namespace {
constexpr size_t kFlushBytes = 1 << 16;

void append_int(std::string* out, long long v) { out->append(std::to_string(v)); }

void append_key(std::string* out, const char* key) {
  out->push_back(',');
  out->push_back('"');
  out->append(key);
  out->append("\":");
}

void append_nodes(std::string* out, std::span<const int> nodes) {
  out->push_back('[');
  for (size_t k = 0; k < nodes.size(); ++k) {
    if (k) out->push_back(',');
    append_int(out, nodes[k]);
  }
  out->push_back(']');
}
}  // namespace

void append_event_line(std::string* out, const Event& e) {
  out->append("{\"type\":\"");
  out->append(event_type_name(e.type));
  out->append("\",\"t\":");
  append_json_number(out, e.t);
  if (e.vehicle >= 0) {
    append_key(out, "vehicle");
    append_int(out, e.vehicle);
  }
  switch (e.type) {
    case EventType::kMove:
    case EventType::kBacktrack:
      append_key(out, "from");
      append_int(out, e.from);
      append_key(out, "to");
      append_int(out, e.to);
      append_key(out, "arrive_s");
      append_json_number(out, e.arrive_s);
      break;
    case EventType::kDepart:
      append_key(out, "node");
      append_int(out, e.node);
      append_key(out, "route");
      append_nodes(out, e.route);
      break;
    case EventType::kReceive:
      append_key(out, "node");
      append_int(out, e.node);
      append_key(out, "sender");
      append_int(out, e.sender);
      break;
    case EventType::kReroute:
      append_key(out, "at");
      append_int(out, e.node);
      append_key(out, "reason");
      out->push_back('"');
      out->append(reroute_reason_name(e.reroute_reason));
      out->push_back('"');
      append_key(out, "excluded");
      append_nodes(out, e.excluded);
      append_key(out, "route");
      if (e.route_found) {
        append_nodes(out, e.route);
      } else {
        out->append("null");
      }
      break;
    case EventType::kUnblocked:
      append_key(out, "node");
      append_int(out, e.node);
      append_key(out, "reason");
      out->push_back('"');
      out->append(unblock_reason_name(e.unblock_reason));
      out->push_back('"');
      break;
    case EventType::kArrive:
    case EventType::kBlocked:
    case EventType::kBroadcast:
    case EventType::kFinish:
    case EventType::kObstacleOn:
    case EventType::kObstacleOff:
      append_key(out, "node");
      append_int(out, e.node);
      break;
  }
  out->push_back('}');
}

TraceWriter::TraceWriter(std::string path, TraceWriterOptions options)
    : path_(std::move(path)), tmp_path_(path_ + ".tmp"), options_(options) {}

TraceWriter::~TraceWriter() {
  if (file_) {
    std::fclose(file_);
    std::remove(tmp_path_.c_str());
  }
}

Status TraceWriter::begin(const Network& network, const Scenario& scenario, const Config& config,
                          TraceHeaderInfo info) {
  file_ = std::fopen(tmp_path_.c_str(), "wb");
  if (!file_) {
    return Status::Error("cannot write " + path_ + ": " + std::strerror(errno));
  }
  info.receive_events = options_.receive_events;
  buffer_ = trace_header(network, scenario, config, info).dump();
  buffer_.push_back('\n');
  flush_if_full();
  return Status::Ok();
}

void TraceWriter::on_event(const Event& event) {
  if (!options_.receive_events && event.type == EventType::kReceive) return;
  append_event_line(&buffer_, event);
  buffer_.push_back('\n');
  flush_if_full();
}

void TraceWriter::flush_if_full() {
  if (buffer_.size() >= kFlushBytes) write_buffer();
}

void TraceWriter::write_buffer() {
  if (!file_ || buffer_.empty()) return;
  if (error_ == 0 && std::fwrite(buffer_.data(), 1, buffer_.size(), file_) != buffer_.size()) {
    error_ = errno != 0 ? errno : EIO;
  }
  buffer_.clear();
}

Status TraceWriter::commit(const RunMetrics& metrics) {
  if (!file_) return Status::Error(path_ + ": trace was not begun");
  buffer_ += trace_summary(metrics).dump();
  buffer_.push_back('\n');
  write_buffer();
  if (error_ == 0 && std::fflush(file_) != 0) error_ = errno != 0 ? errno : EIO;
  if (std::fclose(file_) != 0 && error_ == 0) error_ = errno != 0 ? errno : EIO;
  file_ = nullptr;
  if (error_ != 0) {
    std::remove(tmp_path_.c_str());
    return Status::Error("cannot write " + path_ + ": " + std::strerror(error_));
  }
  if (std::rename(tmp_path_.c_str(), path_.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp_path_.c_str());
    return Status::Error(path_ + ": cannot move the finished trace into place: " + why);
  }
  return Status::Ok();
}

}  // namespace loopscope
