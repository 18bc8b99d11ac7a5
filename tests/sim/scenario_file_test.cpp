// Scenario files (docs/scenario.md): defaults, round trips, --set, and the catalogue of bad
// scenarios with their exact messages.
#include "sim/scenario_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace loopscope {
namespace {

Status parse(const std::string& text, ScenarioSettings* out) {
  ScenarioSource source;
  source.name = "s.json";
  return parse_scenario(text, source, out);
}

TEST(ScenarioFile, FormatAloneIsThePaperAndEveryConfigIsThePapers) {
  ScenarioSettings s;
  ASSERT_TRUE(parse(R"({"format": "loopscope-scenario", "version": 1})", &s).ok());
  EXPECT_EQ(s, ScenarioSettings{});
  EXPECT_TRUE(s.model.mechanisms.paper());
  for (int id = 1; id <= kConfigCount; ++id) {
    const Config a = s.config(id), b = config_by_id(id);
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.clearance_s, b.clearance_s);
    EXPECT_EQ(a.reroute_after_s, b.reroute_after_s);
    EXPECT_EQ(a.horizon_s, b.horizon_s);
    EXPECT_TRUE(a.mechanisms.paper());
  }
  EXPECT_EQ(scenario_changes_json(s), "{}");
}

TEST(ScenarioFile, PrintedScenarioReadsBackToTheSame) {
  ScenarioSettings s;
  for (const char* a : {"memory.policy=soft", "memory.capacity=3", "comm.range_m=250.5",
                        "comm.relay=true", "trust.defence=consensus", "horizon_s=600",
                        "seed=18446744073709551615", "obstacle_windows.duration=exponential"}) {
    ASSERT_TRUE(apply_scenario_assignment(&s, a).ok()) << a;
  }
  ScenarioSettings back;
  ASSERT_TRUE(parse(scenario_json(s), &back).ok());
  EXPECT_EQ(back, s);
  EXPECT_EQ(back.model.mechanisms.memory.capacity, 3);
  EXPECT_EQ(back.seed, 18446744073709551615ull);
  // Unlimited range and unbounded capacity print as null.
  EXPECT_EQ(scenario_key_json(ScenarioSettings{}, "comm.range_m"), "null");
  EXPECT_EQ(scenario_key_json(ScenarioSettings{}, "memory.capacity"), "null");
  ASSERT_TRUE(apply_scenario_assignment(&back, "comm.range_m=null").ok());
  EXPECT_TRUE(std::isinf(back.model.mechanisms.comm.range_m));
}

TEST(ScenarioFile, SectionsAndDottedKeysSetTheSameThing) {
  ScenarioSettings a, b;
  ASSERT_TRUE(parse(R"({"format":"loopscope-scenario","version":1,
                        "memory":{"policy":"expiry","delta_s":30}})",
                    &a)
                  .ok());
  ASSERT_TRUE(set_scenario_key(&b, "memory.policy", "\"expiry\"").ok());
  ASSERT_TRUE(set_scenario_key(&b, "memory.delta_s", "30").ok());
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.model.mechanisms.memory.policy, MemoryPolicy::kExpiry);
}

TEST(ScenarioFile, BadScenariosAreRefusedWithFileLineAndKey) {
  const std::vector<std::pair<std::string, std::string>> catalogue = {
      {"{\"format\":\"loopscope-scenario\",\"version\":1,\n\"memory\":{\"polcy\":\"expiry\"}}",
       "s.json:2: memory.polcy: unknown key (did you mean memory.policy?); docs/scenario.md "
       "lists every key"},
      {"{\"format\":\"loopscope-scenario\",\"version\":1,\n\"vehicles\":\"55\"}",
       "s.json:2: vehicles: must be an integer in [1, 1e+05] (got \"55\")"},
      {"{\"format\":\"loopscope-scenario\",\"version\":1,\n\"adoption\":{\"p\":1.5}}",
       "s.json:2: adoption.p: 1.5 is out of range [0, 1]"},
      {"{\"format\":\"loopscope-scenario\",\"version\":1,\n\"memory\":{\"capacity\":0}}",
       "s.json:2: memory.capacity: 0 is out of range [1, 1e+06]"},
      {"{\"format\":\"loopscope-scenario\",\"version\":1,\n\"memory\":{\"policy\":\"forever\"}}",
       "s.json:2: memory.policy: must be one of \"persistent\", \"expiry\", \"confirmation\", "
       "\"soft\" (got \"forever\")"},
      {"{\"format\":\"loopscope-scenario\",\"version\":1,\n\"comm\":{\"relay\":1}}",
       "s.json:2: comm.relay: must be true or false (got 1)"},
      {"{\"format\":\"loopscope-scenario\",\"version\":1,\n\"comm\":5}",
       "s.json:2: comm: must be an object of comm.* keys (got 5)"},
      {"{\"format\":\"loopscope-scenario\",\"version\":1,\n\"obstacle_windows\":{\"appear_min_s\":"
       "5,\n\"appear_max_s\":2}}",
       "s.json:3: obstacle_windows.appear_max_s: 2 is before obstacle_windows.appear_min_s (5)"},
      {"{\"version\":1}",
       "s.json: format: missing (a scenario file starts {\"format\": \"loopscope-scenario\", "
       "\"version\": 1, ...})"},
      {"{\"format\":\"loopscope-scenario\",\"version\":2}", "s.json:1: version: must be 1 (got 2)"},
  };
  for (const auto& [text, message] : catalogue) {
    ScenarioSettings s;
    s.seed = 99;
    const Status st = parse(text, &s);
    EXPECT_EQ(st.kind(), StatusKind::kInvalidArgument) << text;
    EXPECT_EQ(st.message(), message) << text;
    EXPECT_EQ(s.seed, 99u) << "unchanged on error";
  }
}

TEST(ScenarioFile, AssignmentsTakeJsonOrABareWord) {
  ScenarioSettings s;
  EXPECT_TRUE(apply_scenario_assignment(&s, "pattern=random").ok());
  EXPECT_EQ(s.spec.pattern, Pattern::kRandom);
  EXPECT_EQ(apply_scenario_assignment(&s, "memory.capacity").message(),
            "'memory.capacity' is not KEY=VALUE (e.g. memory.policy=expiry)");
  EXPECT_EQ(apply_scenario_assignment(&s, "capacity=3").message(),
            "capacity: unknown key (did you mean memory.capacity?); docs/scenario.md lists every "
            "key");
  EXPECT_EQ(closest_scenario_key("zzzzzzzzzzzzzzzzzzzzzz"), "");
  EXPECT_TRUE(is_scenario_key("trust.consensus"));
}

}  // namespace
}  // namespace loopscope
