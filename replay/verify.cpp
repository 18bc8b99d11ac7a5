#include "replay/verify.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <nlohmann/json.hpp>

#include "replay/metrics_recorder.h"
#include "replay/trace_reader.h"
#include "sim/base/json_text.h"
#include "sim/engine.h"
#include "sim/io/trace_format.h"
#include "sim/io/trace_writer.h"

namespace loopscope {

namespace {

using ojson = nlohmann::ordered_json;

bool near(double a, double b) {
  return std::fabs(a - b) <= 1e-9 * std::max({1.0, std::fabs(a), std::fabs(b)});
}

struct Mismatches {
  size_t max;
  int* count;
  std::vector<std::string>* list;
  void add(const std::string& text) {
    if (list->size() < max) list->push_back(text);
    ++*count;
  }
};

// Every number, boolean and string of `expected` against `actual`. Keys the trace left
// out are the optional ones (the reader required docs/trace.md's), so they are not compared.
void compare_json(const ojson& expected, const ojson& actual, const std::string& path,
                  const char* source, Mismatches* out) {
  if (expected.is_object()) {
    for (auto it = expected.begin(); it != expected.end(); ++it) {
      if (!actual.is_object() || !actual.contains(it.key())) continue;
      compare_json(it.value(), actual[it.key()], path + "." + it.key(), source, out);
    }
    return;
  }
  if (expected.is_array()) {
    if (!actual.is_array() || actual.size() != expected.size()) {
      out->add(path + ": the trace lists " + std::to_string(actual.size()) + " entries, " + source +
               " " + std::to_string(expected.size()));
      return;
    }
    for (size_t k = 0; k < expected.size(); ++k) {
      compare_json(expected[k], actual[k], path + "[" + std::to_string(k) + "]", source, out);
    }
    return;
  }
  bool same = false;
  if (expected.is_number() && actual.is_number()) {
    same = near(expected.get<double>(), actual.get<double>());
  } else {
    same = expected == actual;
  }
  if (!same) {
    out->add(path + ": the trace says " + json_text(actual) + ", " + source + " " +
             json_text(expected));
  }
}

bool same_event(const Event& a, const Event& b) {
  if (a.type != b.type || a.t != b.t || a.vehicle != b.vehicle) return false;
  switch (a.type) {
    case EventType::kMove:
    case EventType::kBacktrack:
      return a.from == b.from && a.to == b.to && a.arrive_s == b.arrive_s;
    case EventType::kDepart:
      return a.node == b.node && std::ranges::equal(a.route, b.route);
    case EventType::kReceive:
      return a.node == b.node && a.sender == b.sender;
    case EventType::kReroute:
      return a.node == b.node && a.reroute_reason == b.reroute_reason &&
             a.route_found == b.route_found && std::ranges::equal(a.excluded, b.excluded) &&
             std::ranges::equal(a.penalized, b.penalized) &&
             (!a.route_found || std::ranges::equal(a.route, b.route));
    case EventType::kUnblocked:
      return a.node == b.node && a.unblock_reason == b.unblock_reason;
    case EventType::kForget:
      return a.node == b.node && a.forget_reason == b.forget_reason;
    case EventType::kLost:
      return a.node == b.node && a.sender == b.sender && a.lost_reason == b.lost_reason;
    case EventType::kReject:
      return a.node == b.node && a.sender == b.sender && a.reject_reason == b.reject_reason;
    case EventType::kRelay:
      return a.node == b.node && a.sender == b.sender;
    default:
      return a.node == b.node;
  }
}

// The engine's preconditions (Engine::run's REQUIRES), which a header may not meet.
bool can_rerun(const TraceHeader& h, std::string* why) {
  const Network& g = h.network;
  std::map<int, std::vector<char>> reach;  // per source
  for (size_t i = 0; i < h.scenario.vehicles.size(); ++i) {
    const VehicleSpec& v = h.scenario.vehicles[i];
    auto [it, fresh] = reach.try_emplace(v.source);
    if (fresh) {
      std::vector<char>& seen = it->second;
      seen.assign(static_cast<size_t>(g.node_count()), 0);
      std::vector<int> stack{v.source};
      seen[static_cast<size_t>(v.source)] = 1;
      while (!stack.empty()) {
        const int u = stack.back();
        stack.pop_back();
        for (int a = g.first_out(u); a < g.first_out(u + 1); ++a) {
          if (!seen[static_cast<size_t>(g.head(a))]) {
            seen[static_cast<size_t>(g.head(a))] = 1;
            stack.push_back(g.head(a));
          }
        }
      }
    }
    if (!it->second[static_cast<size_t>(v.destination)]) {
      *why = "header.vehicles[" + std::to_string(i) + "]: destination " +
             std::to_string(v.destination) + " cannot be reached from source " +
             std::to_string(v.source) + ", so the run cannot be played again";
      return false;
    }
  }
  return true;
}

// Takes the re-run's events and the trace's side by side: the engine pushes, the trace
// is pulled one line at a time, so neither stream is ever held.
class ComparingSink : public EventSink {
 public:
  ComparingSink(TraceReader* reader, MetricsRecorder* recorder, VerifyReport* report)
      : reader_(*reader), recorder_(*recorder), report_(*report), h_(reader->header()) {}

  void on_event(const Event& e) override {
    if (!h_.receive_events && e.type == EventType::kReceive) return;
    if (e.vehicle >= 0 && !h_.traces_vehicle(e.vehicle) && !is_message_event(e.type)) return;
    if (stopped_) return;
    TraceEventLine line;
    if (!pull(&line)) {
      if (reader_.status().ok()) diverge(last_line_ + 1, "", &e);
      stopped_ = true;
      return;
    }
    text_.clear();
    append_event_line(&text_, e);
    if (text_ == line.text || same_event(line.event, e)) return;
    diverge(line.line, std::string(line.text), &e);
    stopped_ = true;
  }

  // After the run: a trace with events left diverges where they start.
  void finish() {
    if (stopped_) return;
    TraceEventLine line;
    if (pull(&line)) diverge(line.line, std::string(line.text), nullptr);
  }

  bool pull(TraceEventLine* line) {
    if (!reader_.next(line)) return false;
    recorder_.on_event(line->event);
    last_line_ = line->line;
    return true;
  }

 private:
  void diverge(int64_t line, std::string trace_text, const Event* rerun) {
    report_.divergence_line = line;
    report_.trace_text = std::move(trace_text);
    report_.rerun_text.clear();
    if (rerun) append_event_line(&report_.rerun_text, *rerun);
  }

  TraceReader& reader_;
  MetricsRecorder& recorder_;
  VerifyReport& report_;
  const TraceHeader& h_;
  bool stopped_ = false;
  int64_t last_line_ = 1;
  std::string text_;
};

// The vehicles of `run` the trace holds, as their own run (a clip's summary).
RunMetrics restrict_to(const RunMetrics& run, const std::vector<int>& ids) {
  RunMetrics out;
  for (int i : ids) out.vehicles.push_back(run.vehicles[static_cast<size_t>(i)]);
  out.end_s = run.end_s;
  out.messages = run.messages;
  compute_run_means(&out);
  return out;
}

}  // namespace

Status verify_trace(const std::string& path, const VerifyOptions& options, VerifyReport* report) {
  *report = VerifyReport{};
  report->rerun_requested = options.rerun;
  TraceReader reader;
  if (Status s = reader.open(path); !s.ok()) return s;
  const TraceHeader& h = reader.header();
  MetricsRecorder recorder(h);
  ComparingSink sink(&reader, &recorder, report);
  RunMetrics rerun;
  if (options.rerun) {
    if (can_rerun(h, &report->rerun_note)) {
      Engine engine(h.network, std::max(1, options.threads));
      rerun = engine.run(h.scenario, h.config, &sink);
      sink.finish();
      report->rerun_done = reader.status().ok();
    }
  }
  TraceEventLine line;
  while (sink.pull(&line)) {
  }
  if (!reader.status().ok()) return reader.status();
  report->warnings = reader.warnings();
  report->events = reader.event_count();
  report->complete = reader.complete();
  if (!report->complete) {
    report->rerun_done = false;
    if (report->rerun_note.empty()) report->rerun_note = "the trace was cut short";
    return Status::Ok();
  }

  const TraceSummary& summary = reader.summary();
  const ojson actual = ojson::parse(summary.text);  // the reader has checked it
  const std::vector<int> ids = traced_vehicles(h);
  const bool harm = has_harm_metrics(h.scenario);
  ojson expected = ojson::parse(trace_summary(recorder.finish(h.config.horizon_s), ids, harm));
  // A clip of some vehicles cannot see whether the others had finished: its run ended
  // somewhere between its last event and its horizon (the re-run checks exactly where).
  if (static_cast<int>(ids.size()) < h.vehicle_count() && recorder.last_event_t() <= summary.t &&
      summary.t <= h.config.horizon_s) {
    expected[trace_key::kT] = summary.t;
  }
  Mismatches metrics{options.max_mismatches, &report->metric_mismatch_count,
                     &report->metric_mismatches};
  compare_json(expected, actual, kSummaryLineType, "the events give", &metrics);
  report->metrics_checked = true;

  if (report->rerun_done) {
    Mismatches again{options.max_mismatches, &report->rerun_summary_mismatch_count,
                     &report->rerun_summary_mismatches};
    compare_json(ojson::parse(trace_summary(restrict_to(rerun, ids), ids, harm)), actual,
                 kSummaryLineType, "the re-run gives", &again);
  }
  return Status::Ok();
}

}  // namespace loopscope
