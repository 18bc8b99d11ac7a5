#include "replay/trace_diff.h"

#include <algorithm>
#include <cstdio>

#include "replay/timeline.h"
#include "replay/trace_reader.h"
#include "sim/base/number_text.h"

namespace loopscope {

namespace {

std::string num(double v) { return shortest_number(v); }

std::string network_difference(const Network& a, const Network& b) {
  if (a.node_count() != b.node_count() || a.arc_count() != b.arc_count()) {
    return "the network: " + std::to_string(a.node_count()) + " nodes and " +
           std::to_string(a.arc_count()) + " arcs in A, " + std::to_string(b.node_count()) +
           " and " + std::to_string(b.arc_count()) + " in B";
  }
  for (int v = 0; v < a.node_count(); ++v) {
    const Node& p = a.node(v);
    const Node& q = b.node(v);
    if (p.id != q.id || p.x != q.x || p.y != q.y) {
      return "the network: node " + std::to_string(v) + " is " + p.id + " at (" + num(p.x) + ", " +
             num(p.y) + ") in A, " + q.id + " at (" + num(q.x) + ", " + num(q.y) + ") in B";
    }
  }
  for (int k = 0; k < a.arc_count(); ++k) {
    const Arc& p = a.arcs()[static_cast<size_t>(k)];
    const Arc& q = b.arcs()[static_cast<size_t>(k)];
    if (p.from != q.from || p.to != q.to || p.travel_s != q.travel_s) {
      return "the network: arc " + std::to_string(k) + " is " + std::to_string(p.from) + "->" +
             std::to_string(p.to) + " (" + num(p.travel_s) + " s) in A, " + std::to_string(q.from) +
             "->" + std::to_string(q.to) + " (" + num(q.travel_s) + " s) in B";
    }
  }
  return "";
}

std::string vehicles_difference(const Scenario& a, const Scenario& b) {
  if (a.vehicles.size() != b.vehicles.size()) {
    return "the vehicles: " + std::to_string(a.vehicles.size()) + " in A, " +
           std::to_string(b.vehicles.size()) + " in B";
  }
  for (size_t i = 0; i < a.vehicles.size(); ++i) {
    const VehicleSpec& p = a.vehicles[i];
    const VehicleSpec& q = b.vehicles[i];
    if (p.source != q.source || p.destination != q.destination || p.depart_s != q.depart_s) {
      return "the vehicles: vehicle " + std::to_string(i) + " goes " + std::to_string(p.source) +
             " -> " + std::to_string(p.destination) + " at " + num(p.depart_s) + " s in A, " +
             std::to_string(q.source) + " -> " + std::to_string(q.destination) + " at " +
             num(q.depart_s) + " s in B";
    }
  }
  return "";
}

std::string obstacles_difference(const TraceHeader& a, const TraceHeader& b) {
  const auto& p = a.scenario.obstacles;
  const auto& q = b.scenario.obstacles;
  // Config 1 runs without the draw's obstacles, and its header lists none.
  if ((a.config.id == 1 && p.empty()) || (b.config.id == 1 && q.empty())) return "";
  if (p.size() != q.size()) {
    return "the obstacles: " + std::to_string(p.size()) + " in A, " + std::to_string(q.size()) +
           " in B";
  }
  for (size_t k = 0; k < p.size(); ++k) {
    if (p[k].node != q[k].node || p[k].appear_s != q[k].appear_s || p[k].clear_s != q[k].clear_s) {
      return "the obstacles: obstacle " + std::to_string(k) + " is at node " +
             std::to_string(p[k].node) + " in A, " + std::to_string(q[k].node) + " in B";
    }
  }
  return "";
}

// Streams both traces side by side to their first differing event line.
Status first_difference(const std::string& a, const std::string& b, TraceDiff* out) {
  TraceReader ra, rb;
  if (Status s = ra.open(a); !s.ok()) return s;
  if (Status s = rb.open(b); !s.ok()) return s;
  TraceEventLine ea, eb;
  for (;;) {
    const bool more_a = ra.next(&ea);
    const bool more_b = rb.next(&eb);
    if (!ra.status().ok()) return ra.status();
    if (!rb.status().ok()) return rb.status();
    if (!more_a && !more_b) break;
    if (more_a && more_b && ea.text == eb.text) continue;
    out->events_differ = true;
    const int64_t line = more_a ? ea.line : eb.line;
    out->a_first = {line, more_a ? ea.event.t : ra.last_t(), more_a ? std::string(ea.text) : "",
                    !more_a};
    out->b_first = {line, more_b ? eb.event.t : rb.last_t(), more_b ? std::string(eb.text) : "",
                    !more_b};
    break;
  }
  return Status::Ok();
}

bool same_vehicle_metrics(const VehicleMetrics& p, const VehicleMetrics& q) {
  return p.travel_s == q.travel_s && p.wait_s == q.wait_s && p.recalculations == q.recalculations &&
         p.encounters == q.encounters && p.repeat_encounters == q.repeat_encounters &&
         p.backtracks == q.backtracks && p.distance_m == q.distance_m && p.finished == q.finished;
}

void metric_deltas(const Timeline& a, const Timeline& b, TraceDiff* out) {
  out->summaries = a.summary().has_value() && b.summary().has_value();
  if (!out->summaries) return;
  const TraceSummary& sa = *a.summary();
  const TraceSummary& sb = *b.summary();
  out->a_total = sa.metrics;
  out->b_total = sb.metrics;
  out->a_total.vehicles.clear();
  out->b_total.vehicles.clear();
  // Both summaries list the vehicles their traces hold, ascending: walk them together.
  size_t j = 0;
  for (size_t i = 0; i < sa.ids.size(); ++i) {
    while (j < sb.ids.size() && sb.ids[j] < sa.ids[i]) ++j;
    if (j == sb.ids.size() || sb.ids[j] != sa.ids[i]) continue;
    const VehicleMetrics& p = sa.metrics.vehicles[i];
    const VehicleMetrics& q = sb.metrics.vehicles[j];
    if (!same_vehicle_metrics(p, q)) out->vehicles.push_back({sa.ids[i], p, q});
  }
}

bool same_loop(const LoopEpisode& p, const LoopEpisode& q) {
  std::vector<int> a = p.obstacles, b = q.obstacles;
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  return p.vehicle == q.vehicle && a == b;
}

void loop_differences(const Timeline& a, const Timeline& b, TraceDiff* out) {
  const std::vector<LoopEpisode> la = find_loops(a), lb = find_loops(b);
  out->a_loops = static_cast<int>(la.size());
  out->b_loops = static_cast<int>(lb.size());
  for (const LoopEpisode& e : la) {
    if (std::none_of(lb.begin(), lb.end(), [&](const LoopEpisode& f) { return same_loop(e, f); })) {
      out->loops.push_back({true, e});
    }
  }
  for (const LoopEpisode& e : lb) {
    if (std::none_of(la.begin(), la.end(), [&](const LoopEpisode& f) { return same_loop(e, f); })) {
      out->loops.push_back({false, e});
    }
  }
}

}  // namespace

std::string trace_draw_difference(const TraceHeader& a, const TraceHeader& b) {
  if (std::string d = network_difference(a.network, b.network); !d.empty()) return d;
  if (std::string d = vehicles_difference(a.scenario, b.scenario); !d.empty()) return d;
  return obstacles_difference(a, b);
}

Status diff_traces(const std::string& a, const std::string& b, TraceDiff* out) {
  TraceDiff d;
  d.a_path = a;
  d.b_path = b;
  Timeline ta, tb;
  if (Status s = Timeline::load(a, &ta); !s.ok()) return s;
  if (Status s = Timeline::load(b, &tb); !s.ok()) return s;
  if (const std::string why = trace_draw_difference(ta.header(), tb.header()); !why.empty()) {
    return Status::InvalidArgument(a + " and " + b + " are not traces of one draw: " + why +
                                   " (A is " + a + ", B is " + b + ")");
  }
  d.a_config = ta.header().config;
  d.b_config = tb.header().config;
  if (Status s = first_difference(a, b, &d); !s.ok()) return s;
  metric_deltas(ta, tb, &d);
  loop_differences(ta, tb, &d);
  const bool same_summary = ta.summary().has_value() == tb.summary().has_value() &&
                            (!ta.summary() || ta.summary()->text == tb.summary()->text);
  d.identical = ta.header().text == tb.header().text && !d.events_differ && same_summary;
  *out = std::move(d);
  return Status::Ok();
}

}  // namespace loopscope
