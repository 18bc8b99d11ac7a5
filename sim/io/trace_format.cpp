#include "sim/io/trace_format.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "sim/base/json_text.h"
#include "sim/io/network_json.h"

namespace loopscope {

namespace {

using ojson = nlohmann::ordered_json;
namespace key = trace_key;

static_assert(kRerouteReasonNames.size() == static_cast<size_t>(RerouteReason::kSelf) + 1);
static_assert(kUnblockReasonNames.size() == static_cast<size_t>(UnblockReason::kRerouted) + 1);

template <typename Enum, size_t N>
std::optional<Enum> named(const std::array<const char*, N>& names, std::string_view name) {
  for (size_t k = 0; k < N; ++k) {
    if (name == names[k]) return static_cast<Enum>(k);
  }
  return std::nullopt;
}

ojson config_json(const Config& config) {
  return {{key::kId, config.id},
          {key::kName, config.name},
          {key::kComm, config.comm},
          {key::kMemory, config.memory},
          {key::kSelfReroute, config.self_reroute},
          {key::kClearanceS, config.clearance_s},
          {key::kRerouteAfterS, config.reroute_after_s},
          {key::kHorizonS, config.horizon_s}};
}

ojson vehicles_json(const Scenario& scenario) {
  ojson vehicles = ojson::array();
  for (size_t i = 0; i < scenario.vehicles.size(); ++i) {
    const VehicleSpec& v = scenario.vehicles[i];
    vehicles.push_back({{key::kId, i},
                        {key::kSource, v.source},
                        {key::kDestination, v.destination},
                        {key::kDepartS, v.depart_s}});
  }
  return vehicles;
}

ojson obstacles_json(const Scenario& scenario, const Config& config) {
  ojson obstacles = ojson::array();
  if (!config.obstacles) return obstacles;
  for (const ObstacleSpec& o : scenario.obstacles) {
    ojson clear = std::isfinite(o.clear_s) ? ojson(o.clear_s) : ojson(nullptr);
    obstacles.push_back({{key::kNode, o.node}, {key::kAppearS, o.appear_s}, {key::kClearS, clear}});
  }
  return obstacles;
}

ojson scenario_json(const TraceScenarioDraw& draw) {
  return {{key::kVehicles, draw.spec.vehicles},
          {key::kObstacles, draw.spec.obstacles},
          {key::kPattern, pattern_name(draw.spec.pattern)},
          {key::kTrial, draw.trial},
          {key::kCellSeed, draw.cell_seed}};
}

ojson vehicle_metrics_json(const VehicleMetrics& v, int id) {
  return {{key::kId, id},
          {key::kTravelS, v.travel_s},
          {key::kWaitS, v.wait_s},
          {key::kRecalculations, v.recalculations},
          {key::kEncounters, v.encounters},
          {key::kRepeatEncounters, v.repeat_encounters},
          {key::kBacktracks, v.backtracks},
          {key::kDistanceM, v.distance_m},
          {key::kFinished, v.finished}};
}

ojson means_json(const RunMetrics& m) {
  return {{key::kTravelS, m.mean_travel_s},
          {key::kWaitS, m.mean_wait_s},
          {key::kRecalculations, m.mean_recalculations},
          {key::kEncounters, m.mean_encounters},
          {key::kRepeatEncounters, m.mean_repeat_encounters},
          {key::kBacktracks, m.mean_backtracks},
          {key::kDistanceM, m.mean_distance_m}};
}

}  // namespace

const char* event_type_name(EventType type) {
  const size_t k = static_cast<size_t>(type);
  return k < kEventTypeNames.size() ? kEventTypeNames[k] : "?";
}

const char* reroute_reason_name(RerouteReason reason) {
  return kRerouteReasonNames[static_cast<size_t>(reason)];
}

const char* unblock_reason_name(UnblockReason reason) {
  return kUnblockReasonNames[static_cast<size_t>(reason)];
}

std::optional<EventType> event_type_named(std::string_view name) {
  return named<EventType>(kEventTypeNames, name);
}

std::optional<RerouteReason> reroute_reason_named(std::string_view name) {
  return named<RerouteReason>(kRerouteReasonNames, name);
}

std::optional<UnblockReason> unblock_reason_named(std::string_view name) {
  return named<UnblockReason>(kUnblockReasonNames, name);
}

std::string trace_header(const Network& network, const Scenario& scenario, const Config& config,
                         const TraceHeaderInfo& info) {
  ojson h;
  h[key::kType] = kHeaderLineType;
  h[key::kFormat] = kTraceFormat;
  h[key::kVersion] = kTraceVersion;
  h[key::kGenerator] = std::string("loopscope ") + LOOPSCOPE_VERSION;
  h[key::kSeed] = info.seed;
  h[key::kConfig] = config_json(config);
  h[key::kNetwork] = network_to_json(network);
  h[key::kVehicles] = vehicles_json(scenario);
  h[key::kObstacles] = obstacles_json(scenario, config);
  h[key::kReceiveEvents] = info.receive_events;
  if (info.scenario) h[key::kScenario] = scenario_json(*info.scenario);
  return json_text(h);
}

std::string trace_scenario(const TraceScenarioDraw& draw) { return json_text(scenario_json(draw)); }

std::string trace_summary(const RunMetrics& m, std::span<const int> ids) {
  ojson vehicles = ojson::array();
  for (size_t i = 0; i < m.vehicles.size(); ++i) {
    const int id = i < ids.size() ? ids[i] : static_cast<int>(i);
    vehicles.push_back(vehicle_metrics_json(m.vehicles[i], id));
  }
  ojson s;
  s[key::kType] = kSummaryLineType;
  s[key::kT] = m.end_s;
  s[key::kVehicles] = std::move(vehicles);
  s[key::kMean] = means_json(m);
  s[key::kSuccessRate] = m.success_rate;
  s[key::kMessages] = m.messages;
  s[key::kMessageBytes] = m.message_bytes;
  return json_text(s);
}

}  // namespace loopscope
