#include "sim/io/trace_format.h"

#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sim/io/trace_writer.h"

namespace loopscope {
namespace {

using json = nlohmann::json;
namespace key = trace_key;

TEST(TraceFormat, EveryEventTypeReasonAndCauseHasOneNameThatReadsBack) {
  std::set<std::string> names;
  for (int k = 0; k < kEventTypeCount; ++k) {
    const EventType type = static_cast<EventType>(k);
    const std::string name = event_type_name(type);
    EXPECT_TRUE(names.insert(name).second) << name << " twice";
    ASSERT_TRUE(event_type_named(name).has_value()) << name;
    EXPECT_EQ(*event_type_named(name), type) << name;
  }
  EXPECT_EQ(std::string(event_type_name(EventType::kObstacleOff)), "obstacle_off");
  EXPECT_FALSE(event_type_named(kHeaderLineType).has_value());  // not an event
  EXPECT_FALSE(event_type_named(kSummaryLineType).has_value());
  EXPECT_FALSE(event_type_named("Move").has_value());

  for (RerouteReason r : {RerouteReason::kMessage, RerouteReason::kSelf}) {
    EXPECT_EQ(reroute_reason_named(reroute_reason_name(r)), r);
  }
  for (UnblockReason r :
       {UnblockReason::kWaited, UnblockReason::kCleared, UnblockReason::kRerouted}) {
    EXPECT_EQ(unblock_reason_named(unblock_reason_name(r)), r);
  }
  EXPECT_EQ(std::string(reroute_reason_name(RerouteReason::kSelf)), "self");
  EXPECT_EQ(std::string(unblock_reason_name(UnblockReason::kRerouted)), "rerouted");
  EXPECT_FALSE(reroute_reason_named("waited").has_value());
  EXPECT_FALSE(unblock_reason_named("self").has_value());
}

// The keys docs/trace.md gives each event type, spelled by the format's constants.
std::set<std::string> keys_of(EventType type) {
  std::set<std::string> keys = {key::kType, key::kT};
  if (type != EventType::kObstacleOn && type != EventType::kObstacleOff) keys.insert(key::kVehicle);
  switch (type) {
    case EventType::kMove:
    case EventType::kBacktrack:
      keys.insert({key::kFrom, key::kTo, key::kArriveS});
      break;
    case EventType::kDepart:
      keys.insert({key::kNode, key::kRoute});
      break;
    case EventType::kReceive:
      keys.insert({key::kNode, key::kSender});
      break;
    case EventType::kReroute:
      keys.insert({key::kAt, key::kReason, key::kExcluded, key::kRoute});
      break;
    case EventType::kUnblocked:
    case EventType::kForget:
      keys.insert({key::kNode, key::kReason});
      break;
    case EventType::kLost:
    case EventType::kReject:
      keys.insert({key::kNode, key::kSender, key::kReason});
      break;
    case EventType::kRelay:
      keys.insert({key::kNode, key::kSender});
      break;
    default:
      keys.insert(key::kNode);
      break;
  }
  return keys;
}

TEST(TraceFormat, EventLinesAreWrittenInTheFormatsWords) {
  const std::vector<int> route = {3, 4, 5};
  for (int k = 0; k < kEventTypeCount; ++k) {
    Event e;
    e.type = static_cast<EventType>(k);
    e.t = 1.5;
    const bool obstacle = e.type == EventType::kObstacleOn || e.type == EventType::kObstacleOff;
    e.vehicle = obstacle ? -1 : 2;
    e.node = e.from = 3;
    e.to = 4;
    e.arrive_s = 2.5;
    e.sender = 1;
    e.route = route;
    e.reroute_reason = RerouteReason::kSelf;
    e.unblock_reason = UnblockReason::kCleared;
    std::string line;
    append_event_line(&line, e);
    SCOPED_TRACE(line);
    const json j = json::parse(line);
    std::set<std::string> keys;
    for (auto it = j.begin(); it != j.end(); ++it) keys.insert(it.key());
    EXPECT_EQ(keys, keys_of(e.type));
    EXPECT_EQ(j[key::kType], event_type_name(e.type));
    if (e.type == EventType::kReroute) {
      EXPECT_EQ(j[key::kReason], "self");
    }
    if (e.type == EventType::kUnblocked) {
      EXPECT_EQ(j[key::kReason], "cleared");
    }
  }
}

TEST(TraceFormat, TheSummaryNamesEachVehicleByItsHeaderIndex) {
  RunMetrics m;
  m.vehicles.resize(2);
  m.vehicles[1].travel_s = 0.1 + 0.2;
  m.end_s = 41.124461579442404;
  const json all = json::parse(trace_summary(m));
  EXPECT_EQ(all[key::kType], kSummaryLineType);
  EXPECT_EQ(all[key::kVehicles][1][key::kId], 1);
  EXPECT_EQ(all[key::kVehicles][1][key::kTravelS].get<double>(), 0.1 + 0.2);
  const std::vector<int> ids = {4, 9};  // a clip's
  const json some = json::parse(trace_summary(m, ids));
  EXPECT_EQ(some[key::kVehicles][0][key::kId], 4);
  EXPECT_EQ(some[key::kVehicles][1][key::kId], 9);
  // Numbers in the project's shortest form (sim/base/json_text.h).
  EXPECT_NE(trace_summary(m).find("\"t\":41.1244615794424,"), std::string::npos);
}

TEST(TraceFormat, TheHeaderDescribesTheDrawOnlyWhenGiven) {
  const Network g("two", {{"a", 0, 0}, {"b", 1, 0}}, {{0, 1, 1.0}, {1, 0, 1.0}});
  Scenario s;
  s.vehicles.push_back({0, 1, 0.5});
  s.obstacles.push_back({1, 0.0, std::numeric_limits<double>::infinity()});
  TraceHeaderInfo info;
  info.seed = 7;
  const json plain = json::parse(trace_header(g, s, config_by_id(6), info));
  EXPECT_FALSE(plain.contains(key::kScenario));
  EXPECT_EQ(plain[key::kFormat], kTraceFormat);
  EXPECT_EQ(plain[key::kObstacles][0][key::kClearS], nullptr);
  EXPECT_EQ(plain[key::kNetwork]["arcs"].size(), 2u);
  EXPECT_TRUE(json::parse(trace_header(g, s, config_by_id(1), info))[key::kObstacles].empty());

  TraceScenarioDraw draw;
  draw.spec.vehicles = 1;
  draw.spec.obstacles = 1;
  draw.trial = 3;
  draw.cell_seed = 12561167589804072461u;
  info.scenario = draw;
  const json drawn = json::parse(trace_header(g, s, config_by_id(6), info));
  EXPECT_EQ(drawn[key::kScenario], json::parse(trace_scenario(draw)));
  // Past 2^53 a seed is a string, so jq and JavaScript do not round it.
  EXPECT_EQ(drawn[key::kScenario][key::kCellSeed], "12561167589804072461");
  EXPECT_EQ(drawn[key::kScenario][key::kPattern], "left-right");
}

}  // namespace
}  // namespace loopscope
