#include "replay/event_line.h"

#include <gtest/gtest.h>

#include <set>

#include <nlohmann/json.hpp>

#include "tests/replay/replay_test_support.h"

namespace loopscope {
namespace {

struct Parsed {
  Status status;
  LineType type = LineType::kEvent;
  Event event;
  std::vector<int> route, excluded;
};

Parsed parse(const std::string& text, EventLineLimits limits = {6, 2}) {
  Parsed p;
  EventLineBuffers buffers;
  p.status = parse_event_line(text, limits, &buffers, &p.event, &p.type);
  p.route.assign(p.event.route.begin(), p.event.route.end());
  p.excluded.assign(p.event.excluded.begin(), p.event.excluded.end());
  return p;
}

void expect_same(const Parsed& a, const Parsed& b, const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_TRUE(a.status.ok()) << a.status.message();
  ASSERT_TRUE(b.status.ok()) << b.status.message();
  EXPECT_EQ(a.type, b.type);
  EXPECT_EQ(a.event.type, b.event.type);
  EXPECT_EQ(a.event.t, b.event.t);
  EXPECT_EQ(a.event.vehicle, b.event.vehicle);
  EXPECT_EQ(a.event.node, b.event.node);
  EXPECT_EQ(a.event.from, b.event.from);
  EXPECT_EQ(a.event.to, b.event.to);
  EXPECT_EQ(a.event.arrive_s, b.event.arrive_s);
  EXPECT_EQ(a.event.sender, b.event.sender);
  EXPECT_EQ(a.event.reroute_reason, b.event.reroute_reason);
  EXPECT_EQ(a.event.unblock_reason, b.event.unblock_reason);
  EXPECT_EQ(a.event.route_found, b.event.route_found);
  EXPECT_EQ(a.route, b.route);
  EXPECT_EQ(a.excluded, b.excluded);
}

TEST(EventLine, EngineLinesReadTheSameInAnyKeyOrderSpacingOrThroughTheFallback) {
  // The fast scanner reads the writer's shapes; re-serialised lines (keys sorted, spaced,
  // an escaped string added, which only the nlohmann fallback reads) must give the same.
  const std::string path = testing::scratch_path("event_line.jsonl");
  const Scenario s = testing::paper_draw(35, 20, Pattern::kRandom, 1);
  testing::write_trace(testing::default_network(), s, config_by_id(6), path);
  const std::vector<std::string> lines = testing::read_lines(path);
  ASSERT_GT(lines.size(), 200u);
  const EventLineLimits limits{testing::default_network().node_count(), 35};
  std::set<EventType> seen;
  for (size_t k = 1; k + 1 < lines.size(); ++k) {
    const Parsed fast = parse(lines[k], limits);
    ASSERT_TRUE(fast.status.ok()) << lines[k] << ": " << fast.status.message();
    seen.insert(fast.event.type);
    nlohmann::json j = nlohmann::json::parse(lines[k]);
    std::string sorted = j.dump();  // nlohmann::json orders keys alphabetically
    std::string spaced = "  " + j.dump(-1, ' ', false) + "  ";
    for (size_t pos = 0; (pos = spaced.find(':', pos)) != std::string::npos; pos += 2) {
      spaced.insert(pos + 1, " ");
    }
    j["note"] = "a \"quoted\" word";
    expect_same(fast, parse(sorted, limits), sorted);
    expect_same(fast, parse(spaced, limits), spaced);
    expect_same(fast, parse(j.dump(), limits), j.dump());
  }
  EXPECT_GE(seen.size(), 11u);  // every type but maybe obstacle_off
}

TEST(EventLine, SummaryHeaderAndUnknownTypesAreToldApart) {
  EXPECT_EQ(parse(R"({"type":"summary","t":3.0,"vehicles":[{"id":0}]})").type, LineType::kSummary);
  EXPECT_EQ(parse(R"({"type":"header","format":"x"})").type, LineType::kHeader);
  EXPECT_EQ(parse(R"({"type":"weather","t":1})").type, LineType::kUnknownEvent);
  const Parsed p = parse(R"({"type":"arrive","t":3,"vehicle":1,"node":5})");
  ASSERT_TRUE(p.status.ok()) << p.status.message();
  EXPECT_EQ(p.event.t, 3.0);  // an integer is a number too
}

TEST(EventLine, FieldErrorsNameTheTypeAndField) {
  struct Case {
    const char* line;
    const char* message;
  };
  const Case cases[] = {
      {R"({"type":"arrive","t":1,"vehicle":1.0,"node":2})",
       "arrive.vehicle: expected an integer, got 1.0"},
      {R"({"type":"arrive","t":1,"vehicle":-1,"node":2})",
       "arrive.vehicle: vehicle -1 out of range (2 vehicles)"},
      {R"({"type":"arrive","t":1,"vehicle":0,"node":99999999999})",
       "arrive.node: 99999999999 is out of range"},
      {R"({"type":"arrive","t":1,"vehicle":0,"node":123456789012345678901234})",
       "arrive.node: 123456789012345678901234 is out of range"},
      {R"({"type":"depart","t":1,"vehicle":0,"node":0,"route":[0,2.5,3]})",
       "depart.route[1]: expected a node index (an integer), got 2.5"},
      {R"({"type":"depart","t":1,"vehicle":0,"node":0,"route":[0,7]})",
       "depart.route[1]: node 7 out of range (6 nodes)"},
      {R"({"type":"depart","t":1,"vehicle":0,"node":0,"route":[]})", "depart.route: is empty"},
      {R"({"type":"reroute","t":1,"vehicle":0,"at":1,"reason":"self","excluded":null,"route":null})",
       "reroute.excluded: expected an array of node indices, got null"},
      {R"({"type":"unblocked","t":1,"vehicle":0,"node":1,"reason":7})",
       "unblocked.reason: 7 is not one of waited, cleared, rerouted"},
      {R"({"type":"move","t":5,"vehicle":0,"from":1,"to":2,"arrive_s":4})",
       "move.arrive_s: is before t"},
      {R"({"type":"receive","t":1,"vehicle":0,"node":1})", "receive.sender: missing"},
      {R"({"type":"obstacle_on","node":1})", "obstacle_on.t: missing"},
      {R"({"type":"move","t":1e999,"vehicle":0,"from":1,"to":2,"arrive_s":4})", "not valid JSON ("},
      {R"({"type":"move","t":01,"vehicle":0,"from":1,"to":2,"arrive_s":4})", "not valid JSON"},
      {R"({"type":"move","t":1,"vehicle":0,"from":1,"to":2,"arrive_s":4} x)", "not valid JSON"},
      {R"({"type":5,"t":1})", "type: expected a string, got 5"},
  };
  for (const Case& c : cases) {
    const Parsed p = parse(c.line);
    ASSERT_FALSE(p.status.ok()) << c.line;
    EXPECT_EQ(p.status.message().substr(0, std::string(c.message).size()), c.message)
        << c.line << " -> " << p.status.message();
  }
}

TEST(EventLine, ARerouteWithoutRouteHasRouteFoundFalse) {
  const Parsed p = parse(
      R"({"type":"reroute","t":1,"vehicle":0,"at":1,"reason":"message","excluded":[2],"route":null})");
  ASSERT_TRUE(p.status.ok()) << p.status.message();
  EXPECT_FALSE(p.event.route_found);
  EXPECT_TRUE(p.route.empty());
  EXPECT_EQ(p.excluded, (std::vector<int>{2}));
  EXPECT_EQ(p.event.reroute_reason, RerouteReason::kMessage);
}

}  // namespace
}  // namespace loopscope
