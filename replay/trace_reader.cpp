#include "replay/trace_reader.h"

#include "replay/event_line.h"
#include "replay/event_rules.h"
#include "replay/line_reader.h"
#include "sim/base/input_limits.h"
#include "sim/base/number_text.h"
#include "sim/io/trace_format.h"

namespace loopscope {

struct TraceReader::Impl {
  LineReader lines;
  std::string path;
  TraceHeader header;
  std::unique_ptr<EventRules> rules;
  EventLineLimits line_limits;
  EventLineBuffers buffers;
  Status status;
  bool done = false;
  bool complete = false;
  TraceSummary summary;
  std::vector<std::string> warnings;
  int64_t events = 0;
  double last_t = 0.0;
  int64_t last_event_line = 0;
  int64_t unknown_lines = 0;
  int64_t first_unknown_line = 0;
  std::string first_unknown_type;

  std::string where(int64_t line) const { return path + ":" + std::to_string(line); }

  bool fail(int64_t line, const std::string& message) {
    status = Status::Corrupt(where(line) + ": " + message);
    done = true;
    return false;
  }

  // A read error or a line over the limit: the line reader's message names file and line.
  bool fail_reading() {
    status = lines.status();
    done = true;
    return false;
  }

  Status open(const std::string& name) {
    path = name;
    lines.set_max_line_bytes(limits::kMaxTraceHeaderLineBytes);
    std::string_view first;
    if (!lines.next(&first)) {
      status = lines.status().ok() ? Status::Corrupt(path + ": empty file: no trace header")
                                   : lines.status();
      done = true;
      return status;
    }
    if (Status s = parse_trace_header(first, where(1), &header); !s.ok()) {
      status = s;
      done = true;
      return s;
    }
    lines.set_max_line_bytes(limits::kMaxTraceLineBytes);
    line_limits.node_count = header.network.node_count();
    line_limits.vehicle_count = header.vehicle_count();
    rules = std::make_unique<EventRules>(header);
    if (!lines.line_terminated()) cut_short(" after its header");
    return Status::Ok();
  }

  void finish_warnings() {
    if (unknown_lines > 0) {
      warnings.push_back(where(first_unknown_line) + ": " + std::to_string(unknown_lines) +
                         " line(s) of event types this reader does not know (first: \"" +
                         first_unknown_type + "\") were skipped");
    }
  }

  // After the summary only the end of the file may come.
  bool read_after_summary(int64_t summary_line) {
    std::string_view rest;
    while (lines.next(&rest)) {
      if (rest.find_first_not_of(" \t\r") == std::string_view::npos && !lines.line_terminated()) {
        continue;
      }
      return fail(lines.line_number(),
                  "a line after the summary (line " + std::to_string(summary_line) + ")");
    }
    if (!lines.status().ok()) return fail_reading();
    if (Status s = rules->check_end(); !s.ok()) return fail(summary_line, s.message());
    complete = true;
    done = true;
    finish_warnings();
    return false;
  }

  void cut_short(const std::string& why) {
    warnings.push_back(path + ": no summary line: the trace was cut short" + why +
                       (last_event_line == 0
                            ? std::string(", before its first event")
                            : "; its events up to line " + std::to_string(last_event_line) +
                                  " (t = " + num(last_t) + ") are usable"));
    done = true;
    finish_warnings();
  }

  bool next(TraceEventLine* out) {
    if (done) return false;
    std::string_view text;
    for (;;) {
      if (!lines.next(&text)) {
        if (!lines.status().ok()) return fail_reading();
        cut_short("");
        return false;
      }
      const int64_t line = lines.line_number();
      if (text.empty()) {
        if (!lines.line_terminated()) continue;
        return fail(line, "an empty line");
      }
      LineType type = LineType::kEvent;
      Status s = parse_event_line(text, line_limits, &buffers, &out->event, &type);
      if (!s.ok()) {
        if (!lines.line_terminated()) {  // the file ends inside this line: a killed run
          warnings.push_back(where(line) +
                             ": the file ends in the middle of this line; it is ignored");
          cut_short(" in the middle of a line");
          return false;
        }
        return fail(line, s.message());
      }
      switch (type) {
        case LineType::kEvent:
          break;
        case LineType::kSummary:
          if (Status ss = parse_trace_summary(text, where(line), header, &summary); !ss.ok()) {
            if (!lines.line_terminated()) {  // the summary itself was cut
              warnings.push_back(where(line) +
                                 ": the file ends in the middle of this line; it is ignored");
              cut_short(" in the middle of its summary line");
              return false;
            }
            status = ss;
            done = true;
            return false;
          }
          return read_after_summary(line);
        case LineType::kHeader:
          return fail(line, "type: a second header");
        case LineType::kUnknownEvent:
          if (unknown_lines++ == 0) {
            first_unknown_line = line;
            first_unknown_type = buffers.type;
          }
          continue;
      }
      const Event& e = out->event;
      if (e.t < last_t) {
        return fail(line, std::string(event_type_name(e.type)) + ".t: " + num(e.t) +
                              " is before the previous event's t " + num(last_t) + " (line " +
                              std::to_string(last_event_line) + ")");
      }
      if (e.t > header.config.horizon_s) {  // only events with t <= horizon_s are played
        return fail(line, std::string(event_type_name(e.type)) + ".t: " + num(e.t) +
                              " is after the horizon_s " + num(header.config.horizon_s));
      }
      if (Status r = rules->apply(e, line); !r.ok()) return fail(line, r.message());
      last_t = e.t;
      last_event_line = line;
      ++events;
      out->line = line;
      out->text = text;
      return true;
    }
  }

  static std::string num(double x) { return json_number(x); }
};

TraceReader::TraceReader() : impl_(std::make_unique<Impl>()) {}
TraceReader::~TraceReader() = default;

Status TraceReader::open(const std::string& path) {
  Impl& m = *impl_;
  if (Status s = m.lines.open(path); !s.ok()) {
    m.path = path;
    m.status = s;
    m.done = true;
    return s;
  }
  return m.open(path);
}

Status TraceReader::open_buffer(std::string_view text, const std::string& name) {
  impl_->lines.open_buffer(text, name);
  return impl_->open(name);
}

const TraceHeader& TraceReader::header() const { return impl_->header; }
bool TraceReader::next(TraceEventLine* out) { return impl_->next(out); }
const Status& TraceReader::status() const { return impl_->status; }
bool TraceReader::complete() const { return impl_->complete; }
const TraceSummary& TraceReader::summary() const { return impl_->summary; }
const std::vector<std::string>& TraceReader::warnings() const { return impl_->warnings; }
int64_t TraceReader::event_count() const { return impl_->events; }
double TraceReader::last_t() const { return impl_->last_t; }
const std::string& TraceReader::path() const { return impl_->path; }

}  // namespace loopscope
