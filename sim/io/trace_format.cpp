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
static_assert(kUnblockReasonNames.size() == static_cast<size_t>(UnblockReason::kPassed) + 1);
static_assert(kForgetReasonNames.size() == static_cast<size_t>(ForgetReason::kRefuted) + 1);
static_assert(kLostReasonNames.size() == static_cast<size_t>(LostReason::kLoss) + 1);
static_assert(kRejectReasonNames.size() == static_cast<size_t>(RejectReason::kReputation) + 1);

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
    ojson entry = {{key::kId, i},
                   {key::kSource, v.source},
                   {key::kDestination, v.destination},
                   {key::kDepartS, v.depart_s}};
    if (v.config != 0) entry[key::kConfig] = v.config;  // mixed adoption: not the run's
    if (v.attacker) entry[key::kAttacker] = true;
    vehicles.push_back(std::move(entry));
  }
  return vehicles;
}

ojson obstacles_json(const Scenario& scenario, const Config& config) {
  ojson obstacles = ojson::array();
  if (!config.obstacles) return obstacles;
  for (const ObstacleSpec& o : scenario.obstacles) {
    ojson clear = std::isfinite(o.clear_s) ? ojson(o.clear_s) : ojson(nullptr);
    ojson entry = {{key::kNode, o.node}, {key::kAppearS, o.appear_s}, {key::kClearS, clear}};
    if (o.severity < 1.0) entry[key::kSeverity] = o.severity;  // a partial obstacle
    obstacles.push_back(std::move(entry));
  }
  return obstacles;
}

ojson false_reports_json(const Scenario& scenario) {
  ojson out = ojson::array();
  for (const FalseReport& r : scenario.false_reports) {
    out.push_back({{key::kVehicle, r.vehicle}, {key::kNode, r.node}, {key::kT, r.t}});
  }
  return out;
}

// The scenario file the run stands for, its model keys those the configuration played.
ojson resolved_scenario_json(const TraceHeaderInfo& info, const Config& config) {
  ScenarioSettings settings = info.settings.value_or(ScenarioSettings{});
  settings.model.horizon_s = config.horizon_s;
  settings.model.clearance_s = config.clearance_s;
  settings.model.self_trigger_s = config.reroute_after_s;
  settings.model.mechanisms = config.mechanisms;
  return ojson::parse(scenario_json(settings, -1));
}

ojson draw_json(const TraceScenarioDraw& draw) {
  return {{key::kVehicles, draw.spec.vehicles},
          {key::kObstacles, draw.spec.obstacles},
          {key::kPattern, pattern_name(draw.spec.pattern)},
          {key::kTrial, draw.trial},
          {key::kCellSeed, draw.cell_seed}};
}

ojson vehicle_metrics_json(const VehicleMetrics& v, int id, bool harm) {
  ojson j = {{key::kId, id},
             {key::kTravelS, v.travel_s},
             {key::kWaitS, v.wait_s},
             {key::kRecalculations, v.recalculations},
             {key::kEncounters, v.encounters},
             {key::kRepeatEncounters, v.repeat_encounters},
             {key::kBacktracks, v.backtracks},
             {key::kDistanceM, v.distance_m},
             {key::kFinished, v.finished}};
  if (harm) {
    j[key::kDetourS] = v.detour_s;
    j[key::kFalseAvoidances] = v.false_avoidances;
  }
  return j;
}

ojson means_json(const RunMetrics& m, bool harm) {
  ojson j = {{key::kTravelS, m.mean_travel_s},
             {key::kWaitS, m.mean_wait_s},
             {key::kRecalculations, m.mean_recalculations},
             {key::kEncounters, m.mean_encounters},
             {key::kRepeatEncounters, m.mean_repeat_encounters},
             {key::kBacktracks, m.mean_backtracks},
             {key::kDistanceM, m.mean_distance_m}};
  if (harm) {
    j[key::kDetourS] = m.mean_detour_s;
    j[key::kFalseAvoidances] = m.mean_false_avoidances;
  }
  return j;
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

const char* forget_reason_name(ForgetReason reason) {
  return kForgetReasonNames[static_cast<size_t>(reason)];
}

const char* lost_reason_name(LostReason reason) {
  return kLostReasonNames[static_cast<size_t>(reason)];
}

const char* reject_reason_name(RejectReason reason) {
  return kRejectReasonNames[static_cast<size_t>(reason)];
}

bool is_message_event(EventType type) {
  return type == EventType::kBroadcast || type == EventType::kRelay ||
         type == EventType::kFalseReport || type == EventType::kRefute;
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
  if (info.scenario) h[key::kScenario] = draw_json(*info.scenario);
  if (!scenario.false_reports.empty()) h[key::kFalseReports] = false_reports_json(scenario);
  if (config.mechanisms.comm.loss > 0) h[key::kChannelSeed] = scenario.channel_seed;
  // A run drawn from a scenario (every run of the command line) records it; a hand-made
  // scenario of the paper's rules (tests, fixtures) has nothing to record.
  if (info.settings || !config.mechanisms.paper()) {
    h[key::kResolvedScenario] = resolved_scenario_json(info, config);
  }
  return json_text(h);
}

std::string trace_scenario(const TraceScenarioDraw& draw) { return json_text(draw_json(draw)); }

std::string trace_summary(const RunMetrics& m, std::span<const int> ids, bool harm) {
  ojson vehicles = ojson::array();
  for (size_t i = 0; i < m.vehicles.size(); ++i) {
    const int id = i < ids.size() ? ids[i] : static_cast<int>(i);
    vehicles.push_back(vehicle_metrics_json(m.vehicles[i], id, harm));
  }
  ojson s;
  s[key::kType] = kSummaryLineType;
  s[key::kT] = m.end_s;
  s[key::kVehicles] = std::move(vehicles);
  s[key::kMean] = means_json(m, harm);
  s[key::kSuccessRate] = m.success_rate;
  s[key::kMessages] = m.messages;
  s[key::kMessageBytes] = m.message_bytes;
  return json_text(s);
}

}  // namespace loopscope
