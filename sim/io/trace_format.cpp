#include "sim/io/trace_format.h"

#include <cmath>

namespace loopscope {

using ojson = nlohmann::ordered_json;

ojson trace_header(const Network& network, const Scenario& scenario, const Config& config,
                   const TraceHeaderInfo& info) {
  ojson h;
  h["type"] = "header";
  h["format"] = kTraceFormat;
  h["version"] = kTraceVersion;
  h["generator"] = std::string("loopscope ") + LOOPSCOPE_VERSION;
  h["seed"] = info.seed;
  h["config"] = {{"id", config.id},
                 {"name", config.name},
                 {"comm", config.comm},
                 {"memory", config.memory},
                 {"self_reroute", config.self_reroute},
                 {"clearance_s", config.clearance_s},
                 {"reroute_after_s", config.reroute_after_s},
                 {"horizon_s", config.horizon_s}};
  ojson nodes = ojson::array();
  for (const Node& v : network.nodes()) nodes.push_back({{"id", v.id}, {"x", v.x}, {"y", v.y}});
  ojson arcs = ojson::array();
  for (const Arc& a : network.arcs()) {
    arcs.push_back({{"from", a.from}, {"to", a.to}, {"travel_s", a.travel_s}});
  }
  h["network"] = {{"name", network.name()}, {"nodes", std::move(nodes)}, {"arcs", std::move(arcs)}};
  ojson vehicles = ojson::array();
  for (size_t i = 0; i < scenario.vehicles.size(); ++i) {
    const VehicleSpec& v = scenario.vehicles[i];
    vehicles.push_back({{"id", i},
                        {"source", v.source},
                        {"destination", v.destination},
                        {"depart_s", v.depart_s}});
  }
  h["vehicles"] = std::move(vehicles);
  ojson obstacles = ojson::array();
  if (config.obstacles) {
    for (const ObstacleSpec& o : scenario.obstacles) {
      ojson clear = std::isfinite(o.clear_s) ? ojson(o.clear_s) : ojson(nullptr);
      obstacles.push_back({{"node", o.node}, {"appear_s", o.appear_s}, {"clear_s", clear}});
    }
  }
  h["obstacles"] = std::move(obstacles);
  h["receive_events"] = info.receive_events;
  if (!info.scenario_spec.is_null()) h["scenario"] = info.scenario_spec;
  return h;
}

ojson trace_summary(const RunMetrics& m) {
  ojson vehicles = ojson::array();
  for (size_t i = 0; i < m.vehicles.size(); ++i) {
    const VehicleMetrics& v = m.vehicles[i];
    vehicles.push_back({{"id", i},
                        {"travel_s", v.travel_s},
                        {"wait_s", v.wait_s},
                        {"recalculations", v.recalculations},
                        {"encounters", v.encounters},
                        {"repeat_encounters", v.repeat_encounters},
                        {"backtracks", v.backtracks},
                        {"distance_m", v.distance_m},
                        {"finished", v.finished}});
  }
  ojson s;
  s["type"] = "summary";
  s["t"] = m.end_s;
  s["vehicles"] = std::move(vehicles);
  s["mean"] = {{"travel_s", m.mean_travel_s},
               {"wait_s", m.mean_wait_s},
               {"recalculations", m.mean_recalculations},
               {"encounters", m.mean_encounters},
               {"repeat_encounters", m.mean_repeat_encounters},
               {"backtracks", m.mean_backtracks},
               {"distance_m", m.mean_distance_m}};
  s["success_rate"] = m.success_rate;
  s["messages"] = m.messages;
  s["message_bytes"] = m.message_bytes;
  return s;
}

}  // namespace loopscope
