#include "cli/replay_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>

#include <nlohmann/json.hpp>

#include "cli/command_line.h"
#include "cli/exit_code.h"
#include "replay/clip.h"
#include "replay/loop_finder.h"
#include "replay/state.h"
#include "replay/timeline.h"
#include "replay/trace_diff.h"
#include "replay/trace_reader.h"
#include "replay/verify.h"
#include "sim/base/json_text.h"
#include "sim/base/number_text.h"
#include "sim/base/thread_count.h"
#include "sim/io/trace_format.h"
#include "sim/node_names.h"
#include "sim/vehicle_phase.h"

namespace loopscope {

namespace {

using ojson = nlohmann::ordered_json;

constexpr const char* kClipHelp =
    "The clip is the run stopped at --to: every event with t <= to, and the header's\n"
    "horizon_s set to --to. It holds the --vehicles given or, by default, every vehicle on\n"
    "the road at some time in [--from, --to]; their earlier events stay, as they make the\n"
    "state at --from. The header keeps all vehicles (indices stay valid) and says which ones\n"
    "the clip holds (\"clip\"); every obstacle and broadcast line stays. The summary is\n"
    "recomputed for the vehicles held, and `loopscope replay verify` passes on the clip.\n";

CLI::App* subcommand(CLI::App* replay, const char* name, const char* help,
                     ReplayCommandOptions* o) {
  CLI::App* sub = replay->add_subcommand(name, help);
  sub->add_option("trace", o->trace, "Trace file (JSON Lines)")->required();
  sub->add_flag("--json", o->json, "Machine-readable output");
  return sub;
}

void print_warnings(const std::vector<std::string>& warnings) {
  for (const std::string& w : warnings) std::cerr << "loopscope replay: warning: " << w << "\n";
}

int fail(const Status& s) { return report_failure("replay", s); }

// Vehicle indices as a list ("0 3 7", or "-").
std::string ids_text(const std::vector<int>& ids) {
  if (ids.empty()) return "-";
  std::string s;
  for (int n : ids) s += (s.empty() ? "" : " ") + std::to_string(n);
  return s;
}

// The names of `nodes`, as JSON strings beside their indices.
std::vector<std::string> node_name_list(const NodeNames& names, const std::vector<int>& nodes) {
  std::vector<std::string> out;
  for (int v : nodes) out.push_back(names(v));
  return out;
}

// One event as a line of text, nodes named as the network file names them (sim/node_names.h).
std::string describe(const Event& e, const NodeNames& name) {
  const std::string v = "v" + std::to_string(e.vehicle);
  char buf[64];
  switch (e.type) {
    case EventType::kDepart:
      return v + " departs from " + name(e.node) + ", route " +
             name.list({e.route.begin(), e.route.end()});
    case EventType::kMove:
    case EventType::kBacktrack:
      std::snprintf(buf, sizeof buf, ", arrives %.3f", e.arrive_s);
      return v + (e.type == EventType::kMove ? " moves " : " backtracks ") + name(e.from) + " -> " +
             name(e.to) + buf;
    case EventType::kArrive:
      return v + " arrives at " + name(e.node);
    case EventType::kBlocked:
      return v + " is blocked at " + name(e.node);
    case EventType::kBroadcast:
      return v + " broadcasts obstacle " + name(e.node);
    case EventType::kReceive:
      return v + " receives obstacle " + name(e.node) + " from v" + std::to_string(e.sender);
    case EventType::kReroute:
      return v + " reroutes (" + reroute_reason_name(e.reroute_reason) + ") from " + name(e.node) +
             " avoiding " + name.list({e.excluded.begin(), e.excluded.end()}) + ": " +
             (e.route_found ? name.list({e.route.begin(), e.route.end()}) : "no route");
    case EventType::kUnblocked:
      return v + " is unblocked at " + name(e.node) + " (" + unblock_reason_name(e.unblock_reason) +
             ")";
    case EventType::kFinish:
      return v + " finishes at " + name(e.node);
    case EventType::kObstacleOn:
      return "obstacle at " + name(e.node) + " appears";
    case EventType::kObstacleOff:
      return "obstacle at " + name(e.node) + " clears";
    case EventType::kForget:
      return v + " forgets " + name(e.node) + " (" + forget_reason_name(e.forget_reason) + ")";
    case EventType::kLost:
      return v + " misses obstacle " + name(e.node) + " from v" + std::to_string(e.sender) + " (" +
             lost_reason_name(e.lost_reason) + ")";
    case EventType::kReject:
      return v + " does not believe obstacle " + name(e.node) + " from v" +
             std::to_string(e.sender) + " (" + reject_reason_name(e.reject_reason) + ")";
    case EventType::kRelay:
      return v + " relays obstacle " + name(e.node) + " of v" + std::to_string(e.sender);
    case EventType::kFalseReport:
      return v + " falsely reports obstacle " + name(e.node);
    case EventType::kRefute:
      return v + " finds " + name(e.node) + " open and refutes it";
  }
  return "?";
}

int info(const ReplayCommandOptions& o) {
  TraceReader reader;
  if (Status s = reader.open(o.trace); !s.ok()) return fail(s);
  std::map<std::string, int64_t> types;
  TraceEventLine e;
  while (reader.next(&e)) ++types[event_type_name(e.event.type)];
  if (!reader.status().ok()) return fail(reader.status());
  print_warnings(reader.warnings());
  const TraceHeader& h = reader.header();
  const double end = reader.complete() ? reader.summary().t : reader.last_t();
  if (o.json) {
    const ojson header = ojson::parse(h.text);  // the reader has checked it
    ojson j;
    j["trace"] = o.trace;
    j["complete"] = reader.complete();
    j["warnings"] = reader.warnings();
    j["generator"] = h.generator;
    j["seed"] = h.seed;
    j["config"] = header["config"];
    j["network"] = {{"name", h.network.name()},
                    {"nodes", h.network.node_count()},
                    {"arcs", h.network.arc_count()}};
    j["vehicles"] = h.vehicle_count();
    // Each vehicle's trip, its nodes named as the network file names them.
    const NodeNames names(h.network);
    ojson trips = ojson::array();
    for (size_t i = 0; i < h.scenario.vehicles.size(); ++i) {
      const VehicleSpec& v = h.scenario.vehicles[i];
      trips.push_back({{"vehicle", i},
                       {"source", names(v.source)},
                       {"destination", names(v.destination)},
                       {"depart_s", v.depart_s}});
    }
    j["trips"] = std::move(trips);
    j["obstacles"] = h.scenario.obstacles.size();
    j["receive_events"] = h.receive_events;
    j["clip"] = header.contains("clip") ? header["clip"] : ojson(nullptr);
    j["events"] = reader.event_count();
    j["event_types"] = types;
    j["end_s"] = end;
    j["summary"] = reader.complete() ? ojson::parse(reader.summary().text) : ojson(nullptr);
    std::cout << json_text(j, 2) << "\n";
    return 0;
  }
  const Config& c = h.config;
  std::printf("trace     %s (%s)\n", o.trace.c_str(), reader.complete() ? "complete" : "cut short");
  std::printf("generator %s, seed %llu\n", h.generator.c_str(),
              static_cast<unsigned long long>(h.seed));
  std::printf("config    %d %s: comm %s, memory %s, self_reroute %s; horizon %g s\n", c.id,
              c.name.c_str(), c.comm ? "on" : "off", c.memory ? "on" : "off",
              c.self_reroute ? "on" : "off", c.horizon_s);
  std::printf("network   %s: %d nodes, %d arcs\n", h.network.name().c_str(), h.network.node_count(),
              h.network.arc_count());
  std::printf("vehicles  %d, obstacles %zu, receive events %s\n", h.vehicle_count(),
              h.scenario.obstacles.size(), h.receive_events ? "yes" : "no");
  if (h.clip.present) {
    std::printf("clip      of %s, [%g, %g] s, vehicles %s\n", h.clip.source.c_str(), h.clip.from_s,
                h.clip.to_s, ids_text(h.clip.vehicles).c_str());
  }
  std::printf("events    %lld, ending at t = %g s\n", static_cast<long long>(reader.event_count()),
              end);
  for (const auto& [type, count] : types) {
    std::printf("  %-12s %lld\n", type.c_str(), static_cast<long long>(count));
  }
  if (reader.complete()) {
    const RunMetrics& m = reader.summary().metrics;
    std::printf(
        "summary   mean travel %.2f s, wait %.2f s, recalculations %.2f; success %.1f%%; "
        "%d messages\n",
        m.mean_travel_s, m.mean_wait_s, m.mean_recalculations, 100.0 * m.success_rate, m.messages);
  }
  return 0;
}

int state(const ReplayCommandOptions& o) {
  Timeline timeline;
  if (Status s = Timeline::load(o.trace, &timeline); !s.ok()) return fail(s);
  print_warnings(timeline.warnings());
  // A time outside the run would print a state the trace never had (all parked before 0,
  // frozen after the end) as if it were one.
  if (o.at < 0.0 || o.at > timeline.end_s()) {
    return fail(Status::InvalidArgument(
        "--at " + shortest_number(o.at) + " s is outside the trace's time span (0 to " +
        shortest_number(timeline.end_s()) + " s in " + timeline.path() + ")"));
  }
  TraceState st;
  state_at(timeline, o.at, &st);
  if (o.json) {
    ojson j;
    j["t"] = st.t;
    j["active_obstacles"] = st.active_obstacles;
    const TimelineCounters& c = st.counters;
    j["counters"] = {{"departed", c.departed},     {"finished", c.finished},
                     {"blocked", c.blocked},       {"recalculations", c.recalculations},
                     {"encounters", c.encounters}, {"repeat_encounters", c.repeat_encounters},
                     {"backtracks", c.backtracks}, {"messages", c.messages}};
    ojson vehicles = ojson::array();
    for (size_t i = 0; i < st.vehicles.size(); ++i) {
      const VehicleState& v = st.vehicles[i];
      ojson jv = {{"id", i}, {"status", vehicle_phase_name(v.status)}};
      jv["x"] = v.x;
      jv["y"] = v.y;
      jv["heading"] = v.heading;
      if (v.node >= 0) jv["node"] = v.node;
      if (v.from >= 0) {
        jv["from"] = v.from;
        jv["to"] = v.to;
        jv["t0"] = v.t0;
        jv["t1"] = v.t1;
      }
      jv["route"] = v.route;
      jv["memory"] = v.memory;
      jv["recalculations"] = v.recalculations;
      jv["encounters"] = v.encounters;
      vehicles.push_back(std::move(jv));
    }
    j["vehicles"] = std::move(vehicles);
    std::cout << json_text(j, 2) << "\n";
    return 0;
  }
  const TimelineCounters& c = st.counters;
  std::printf(
      "t = %g s: %d departed, %d finished, %d blocked; %d recalculations, %d encounters "
      "(%d repeats), %d messages so far\n",
      st.t, c.departed, c.finished, c.blocked, c.recalculations, c.encounters, c.repeat_encounters,
      c.messages);
  const NodeNames names(timeline.header().network);
  std::printf("active obstacles: %s\n\n", names.list(st.active_obstacles).c_str());
  std::printf("%-7s %-13s %10s %10s %8s %-22s %s | memory\n", "vehicle", "status", "x", "y",
              "heading", "where", "route");
  for (size_t i = 0; i < st.vehicles.size(); ++i) {
    const VehicleState& v = st.vehicles[i];
    if (v.status == VehiclePhase::kNotInTrace) continue;
    char span[48];
    std::snprintf(span, sizeof span, " [%.2f, %.2f]", v.t0, v.t1);
    const std::string where =
        v.from >= 0 ? names(v.from) + "->" + names(v.to) + span : "node " + names(v.node);
    std::printf("%-7zu %-13s %10.2f %10.2f %8.3f %-22s %s | %s\n", i, vehicle_phase_name(v.status),
                v.x, v.y, v.heading, where.c_str(), names.list(v.route).c_str(),
                names.list(v.memory).c_str());
  }
  return 0;
}

int events(const ReplayCommandOptions& o) {
  TraceReader reader;
  if (Status s = reader.open(o.trace); !s.ok()) return fail(s);
  if (o.vehicle >= reader.header().vehicle_count()) {
    std::cerr << "loopscope replay events: --vehicle " << o.vehicle << " out of range ("
              << reader.header().vehicle_count() << " vehicles)\n";
    return 2;
  }
  const NodeNames names(reader.header().network);
  TraceEventLine e;
  while (reader.next(&e)) {
    if (e.event.t > o.to) break;  // t never decreases: nothing later can match
    if (e.event.t < o.from || (o.vehicle >= 0 && e.event.vehicle != o.vehicle)) continue;
    if (o.json) {
      std::fwrite(e.text.data(), 1, e.text.size(), stdout);
      std::fputc('\n', stdout);
    } else {
      std::printf("%10.3f  line %-7lld %s\n", e.event.t, static_cast<long long>(e.line),
                  describe(e.event, names).c_str());
    }
  }
  if (!reader.status().ok()) return fail(reader.status());
  print_warnings(reader.warnings());
  return 0;
}

int loops(const ReplayCommandOptions& o) {
  Timeline timeline;
  if (Status s = Timeline::load(o.trace, &timeline); !s.ok()) return fail(s);
  print_warnings(timeline.warnings());
  const std::vector<LoopEpisode> found = find_loops(timeline);
  const NodeNames names(timeline.header().network);
  if (o.json) {
    ojson list = ojson::array();
    for (const LoopEpisode& l : found) {
      list.push_back({{"vehicle", l.vehicle},
                      {"kind", l.oscillation() ? "oscillation" : "repeat"},
                      {"obstacles", l.obstacles},
                      {"obstacle_names", node_name_list(names, l.obstacles)},
                      {"start_s", l.start_s},
                      {"end_s", l.end_s},
                      {"cycles", l.cycles},
                      {"encounters", l.encounters},
                      {"repeat_encounters", l.repeat_encounters}});
    }
    std::cout << json_text(ojson{{"trace", o.trace}, {"loops", std::move(list)}}, 2) << "\n";
    return 0;
  }
  if (found.empty()) std::printf("no routing loops in %s\n", o.trace.c_str());
  for (const LoopEpisode& l : found) {
    std::printf(
        "vehicle %d: %s %s from %.2f s to %.2f s, %d cycle(s), %d encounters (%d repeats)\n",
        l.vehicle, l.oscillation() ? "oscillates between obstacles" : "blocked again at",
        names.list(l.obstacles).c_str(), l.start_s, l.end_s, l.cycles, l.encounters,
        l.repeat_encounters);
  }
  return 0;
}

int verify(const ReplayCommandOptions& o) {
  VerifyOptions options;
  options.rerun = !o.no_rerun;
  options.threads = threads_or_cores(o.threads);
  VerifyReport r;
  if (Status s = verify_trace(o.trace, options, &r); !s.ok()) return fail(s);
  print_warnings(r.warnings);
  if (o.json) {
    ojson divergence = nullptr;
    if (r.divergence_line > 0) {
      divergence = {{"line", r.divergence_line}, {"trace", r.trace_text}, {"rerun", r.rerun_text}};
    }
    ojson j = {{"trace", o.trace},
               {"ok", r.ok()},
               {"complete", r.complete},
               {"events", r.events},
               {"metrics",
                {{"checked", r.metrics_checked},
                 {"ok", r.metrics_ok()},
                 {"mismatch_count", r.metric_mismatch_count},
                 {"mismatches", r.metric_mismatches}}},
               {"rerun",
                {{"requested", r.rerun_requested},
                 {"done", r.rerun_done},
                 {"ok", r.rerun_ok()},
                 {"note", r.rerun_note},
                 {"divergence", divergence},
                 {"summary_mismatch_count", r.rerun_summary_mismatch_count},
                 {"summary_mismatches", r.rerun_summary_mismatches}}},
               {"warnings", r.warnings}};
    std::cout << json_text(j, 2) << "\n";
    return r.ok() ? 0 : 1;
  }
  std::printf("trace %s: %lld events, %s\n", o.trace.c_str(), static_cast<long long>(r.events),
              r.complete ? "complete" : "cut short (no summary line)");
  if (r.metrics_checked) {
    std::printf("metrics: %s\n",
                r.metrics_ok() ? "ok, every summary number matches the events" : "MISMATCH");
    for (const std::string& m : r.metric_mismatches) std::printf("  %s\n", m.c_str());
    if (r.metric_mismatch_count > static_cast<int>(r.metric_mismatches.size())) {
      std::printf("  ... %d in all\n", r.metric_mismatch_count);
    }
  } else {
    std::printf("metrics: not checked (no summary line)\n");
  }
  if (r.rerun_requested) {
    if (r.divergence_line > 0) {
      std::printf("re-run: diverges at line %lld\n  trace:  %s\n  re-run: %s\n",
                  static_cast<long long>(r.divergence_line),
                  r.trace_text.empty() ? "(its events end here)" : r.trace_text.c_str(),
                  r.rerun_text.empty() ? "(its events end here)" : r.rerun_text.c_str());
    }
    if (!r.rerun_done) {
      std::printf("re-run: not done: %s\n", r.rerun_note.c_str());
    } else if (r.rerun_ok()) {
      std::printf("re-run: ok, the header plays back to exactly these events and summary\n");
    } else {
      for (const std::string& m : r.rerun_summary_mismatches) std::printf("  %s\n", m.c_str());
    }
  }
  std::printf("verify: %s\n", r.ok() ? "OK" : "FAILED");
  return r.ok() ? 0 : 1;
}

int clip(const ReplayCommandOptions& o) {
  ClipOptions options;
  options.from_s = o.from;
  options.to_s = o.to;
  options.vehicles = o.vehicles;
  ClipResult result;
  if (Status s = clip_trace(o.trace, o.output, options, &result); !s.ok()) {
    return fail(s);
  }
  if (o.json) {
    std::cout << json_text(ojson{{"output", o.output},
                                 {"events", result.events},
                                 {"vehicles", result.vehicles},
                                 {"from", o.from},
                                 {"to", result.to_s}},
                           2)
              << "\n";
  } else {
    std::printf("wrote %s: %lld events, vehicles %s, up to t = %s s\n", o.output.c_str(),
                static_cast<long long>(result.events), ids_text(result.vehicles).c_str(),
                shortest_number(result.to_s).c_str());
  }
  return 0;
}

std::string config_label(const Config& c) {
  return "Config " + std::to_string(c.id) + " \u00B7 " + c.name;
}

// "300 -> 64.21 (-235.79)"
std::string change(double a, double b) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.2f -> %.2f (%+.2f)", a, b, b - a);
  return buf;
}

ojson metrics_json(const VehicleMetrics& m) {
  return {{"travel_s", m.travel_s},
          {"wait_s", m.wait_s},
          {"recalculations", m.recalculations},
          {"encounters", m.encounters},
          {"repeat_encounters", m.repeat_encounters},
          {"finished", m.finished}};
}

ojson delta_json(const VehicleMetrics& a, const VehicleMetrics& b) {
  return {{"travel_s", b.travel_s - a.travel_s},
          {"wait_s", b.wait_s - a.wait_s},
          {"recalculations", b.recalculations - a.recalculations},
          {"encounters", b.encounters - a.encounters},
          {"repeat_encounters", b.repeat_encounters - a.repeat_encounters}};
}

ojson totals_json(const RunMetrics& m) {
  return {{"travel_s", m.mean_travel_s},
          {"wait_s", m.mean_wait_s},
          {"recalculations", m.mean_recalculations},
          {"encounters", m.mean_encounters},
          {"repeat_encounters", m.mean_repeat_encounters},
          {"success_rate", m.success_rate},
          {"messages", m.messages}};
}

ojson line_json(const TraceDiffLine& l) {
  return {{"t", l.t}, {"ended", l.ended}, {"text", l.text}};
}

ojson loop_json(const LoopEpisode& l) {
  return {{"vehicle", l.vehicle}, {"obstacles", l.obstacles}, {"start_s", l.start_s},
          {"end_s", l.end_s},     {"cycles", l.cycles},       {"encounters", l.encounters}};
}

void print_diff_json(const TraceDiff& d) {
  ojson j;
  j["a"] = d.a_path;
  j["b"] = d.b_path;
  j["configs"] = {d.a_config.id, d.b_config.id};
  j["identical"] = d.identical;
  j["first_difference"] = d.events_differ ? ojson{{"line", d.a_first.line},
                                                  {"a", line_json(d.a_first)},
                                                  {"b", line_json(d.b_first)}}
                                          : ojson(nullptr);
  ojson vehicles = ojson::array();
  for (const VehicleDelta& v : d.vehicles) {
    vehicles.push_back({{"vehicle", v.vehicle},
                        {"a", metrics_json(v.a)},
                        {"b", metrics_json(v.b)},
                        {"delta", delta_json(v.a, v.b)}});
  }
  j["vehicles"] = d.summaries ? vehicles : ojson(nullptr);
  ojson only_a = ojson::array(), only_b = ojson::array();
  for (const LoopOnlyIn& l : d.loops) (l.in_a ? only_a : only_b).push_back(loop_json(l.episode));
  j["loops"] = {{"a", d.a_loops}, {"b", d.b_loops}, {"only_in_a", only_a}, {"only_in_b", only_b}};
  j["totals"] = d.summaries ? ojson{{"a", totals_json(d.a_total)}, {"b", totals_json(d.b_total)}}
                            : ojson(nullptr);
  std::cout << json_text(j, 2) << "\n";
}

void print_vehicle_deltas(const TraceDiff& d) {
  if (!d.summaries) {
    std::printf("vehicles: not compared (a trace has no summary line: it was cut short)\n");
    return;
  }
  std::printf("vehicles that differ: %zu\n", d.vehicles.size());
  if (d.vehicles.empty()) return;
  std::printf("  %7s  %-30s %-30s %-14s %-14s %s\n", "vehicle", "travel_s A -> B", "wait_s",
              "recalculations", "encounters", "repeats");
  for (const VehicleDelta& v : d.vehicles) {
    std::printf("  %7d  %-30s %-30s %3d -> %-3d    %3d -> %-3d    %d -> %d\n", v.vehicle,
                change(v.a.travel_s, v.b.travel_s).c_str(), change(v.a.wait_s, v.b.wait_s).c_str(),
                v.a.recalculations, v.b.recalculations, v.a.encounters, v.b.encounters,
                v.a.repeat_encounters, v.b.repeat_encounters);
  }
}

void print_diff_text(const TraceDiff& d, const NodeNames& names) {
  std::printf("A  %s  (%s)\nB  %s  (%s)\n", d.a_path.c_str(), config_label(d.a_config).c_str(),
              d.b_path.c_str(), config_label(d.b_config).c_str());
  if (d.identical) {
    std::printf("identical: the same header, events and summary\n");
    return;
  }
  if (!d.events_differ) {
    std::printf("events: the same; the headers or summaries differ\n");
  } else {
    std::printf("first difference at line %lld (t = %s s in A, %s s in B):\n",
                static_cast<long long>(d.a_first.line), shortest_number(d.a_first.t).c_str(),
                shortest_number(d.b_first.t).c_str());
    std::printf("  A: %s\n  B: %s\n",
                d.a_first.ended ? "(its events end here)" : d.a_first.text.c_str(),
                d.b_first.ended ? "(its events end here)" : d.b_first.text.c_str());
  }
  print_vehicle_deltas(d);
  std::printf("loops: %d episodes in A, %d in B\n", d.a_loops, d.b_loops);
  for (const LoopOnlyIn& l : d.loops) {
    const LoopEpisode& e = l.episode;
    std::printf("  only in %s: vehicle %d %s %s (%d cycles, %d encounters, %.2f to %.2f s)\n",
                l.in_a ? "A" : "B", e.vehicle,
                e.oscillation() ? "between obstacles" : "again at obstacle",
                names.list(e.obstacles).c_str(), e.cycles, e.encounters, e.start_s, e.end_s);
  }
  if (d.summaries) {
    const RunMetrics& a = d.a_total;
    const RunMetrics& b = d.b_total;
    std::printf(
        "totals (means a vehicle): travel %s, wait %s, recalculations %s, encounters %s, "
        "repeats %s; success %.1f%% -> %.1f%%; messages %d -> %d\n",
        change(a.mean_travel_s, b.mean_travel_s).c_str(),
        change(a.mean_wait_s, b.mean_wait_s).c_str(),
        change(a.mean_recalculations, b.mean_recalculations).c_str(),
        change(a.mean_encounters, b.mean_encounters).c_str(),
        change(a.mean_repeat_encounters, b.mean_repeat_encounters).c_str(), 100.0 * a.success_rate,
        100.0 * b.success_rate, a.messages, b.messages);
  }
}

int diff(const ReplayCommandOptions& o) {
  TraceDiff d;
  if (Status s = diff_traces(o.trace, o.other, &d); !s.ok()) {
    // Two files that cannot be compared are a runtime error, as merge's shards are.
    std::cerr << "loopscope replay diff: " << s.message() << "\n";
    return kExitRuntime;
  }
  if (o.json) {
    print_diff_json(d);
  } else {
    // One draw, one network: A's header names the nodes of both.
    TraceReader reader;
    NodeNames names;
    if (reader.open(o.trace).ok()) names = NodeNames(reader.header().network);
    print_diff_text(d, names);
  }
  return 0;
}

}  // namespace

CLI::App* add_replay_command(CLI::App& app, ReplayCommandOptions* o) {
  CLI::App* replay =
      app.add_subcommand("replay", "Read a trace back: state at t, loops, verify, clip, diff");
  replay->require_subcommand(1);
  o->info = subcommand(replay, "info", "What the trace holds: header, event counts, summary", o);
  o->state = subcommand(replay, "state",
                        "Every vehicle's position, status, route and memory at --at T", o);
  o->state->add_option("--at", o->at, "Time in seconds (the state after every event <= T)")
      ->required();
  o->events = subcommand(replay, "events",
                         "The events in [--from, --to], of one --vehicle or all (--json: the "
                         "trace lines as written)",
                         o);
  o->events->add_option("--vehicle", o->vehicle, "Vehicle index")->check(CLI::NonNegativeNumber);
  o->events->add_option("--from", o->from, "From t (seconds)");
  o->events->add_option("--to", o->to, "To t (seconds)");
  o->loops = subcommand(replay, "loops",
                        "Routing loops: blocked again at the same obstacle, or oscillating "
                        "between obstacles",
                        o);
  o->verify = subcommand(replay, "verify",
                         "Recompute the summary from the events and run the simulation again "
                         "from the header; exit 1 unless both match",
                         o);
  o->verify->add_flag("--no-rerun", o->no_rerun, "Only recompute the summary's metrics");
  o->verify
      ->add_option("--threads", o->threads,
                   "Threads that plan the re-run's recalculations (its events are the same on "
                   "any number); 0: one per core")
      ->check(number_range(0, 256));
  o->clip = subcommand(replay, "clip",
                       "Write a smaller valid trace for a time window and/or some vehicles", o);
  o->clip->footer(kClipHelp);
  o->clip->add_option("-o,--output", o->output, "The clip's path")->required();
  o->clip->add_option("--from", o->from, "Window start (seconds)");
  o->clip->add_option("--to", o->to, "Window end (seconds): the clip's horizon");
  o->clip->add_option("--vehicles", o->vehicles, "Vehicle indices to keep, e.g. 0,3,7")
      ->delimiter(',');
  o->diff = subcommand(replay, "diff",
                       "Where two traces of one draw part: the first differing event line, "
                       "per-vehicle deltas, loops in one only, totals",
                       o);
  o->diff->add_option("other", o->other, "The second trace (B)")->required();
  return replay;
}

int replay_command(const ReplayCommandOptions& o) {
  const bool window_ok =
      std::isfinite(o.from) && o.from >= 0 && !std::isnan(o.to) && o.to >= o.from;
  if (o.state && o.state->parsed() && !std::isfinite(o.at)) {
    std::cerr << "loopscope replay state: --at must be a finite time\n";
    return 2;
  }
  if (((o.events && o.events->parsed()) || (o.clip && o.clip->parsed())) && !window_ok) {
    std::cerr << "loopscope replay: --from and --to must give a window 0 <= from <= to\n";
    return 2;
  }
  if (o.info->parsed()) return info(o);
  if (o.state->parsed()) return state(o);
  if (o.events->parsed()) return events(o);
  if (o.loops->parsed()) return loops(o);
  if (o.verify->parsed()) return verify(o);
  if (o.clip->parsed()) return clip(o);
  if (o.diff->parsed()) return diff(o);
  return 2;
}

}  // namespace loopscope
