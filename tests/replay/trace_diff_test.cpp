// Two traces of one draw compared: a trace with itself, Config 4 against Config 6 of the loop
// scenario (memory ends the loop), and traces of different draws refused.
#include "replay/trace_diff.h"

#include <gtest/gtest.h>

#include <string>

#include "replay/timeline.h"
#include "tests/replay/replay_test_support.h"

namespace loopscope {
namespace {

std::string loop_trace(int config, const std::string& name) {
  const std::string path = testing::scratch_path(name);
  Config c = config_by_id(config);
  c.horizon_s = 120.0;
  testing::write_trace(testing::loop_network(), testing::loop_scenario(), c, path);
  return path;
}

TEST(TraceDiff, ATraceWithItselfIsIdentical) {
  const std::string a = loop_trace(4, "diff_self.jsonl");
  TraceDiff d;
  ASSERT_TRUE(diff_traces(a, a, &d).ok());
  EXPECT_TRUE(d.identical);
  EXPECT_FALSE(d.events_differ);
  EXPECT_TRUE(d.summaries);
  EXPECT_TRUE(d.vehicles.empty());
  EXPECT_TRUE(d.loops.empty());
  EXPECT_EQ(d.a_loops, d.b_loops);
}

TEST(TraceDiff, MemoryEndsTheLoopOfOneDraw) {
  const std::string c4 = loop_trace(4, "diff_c4.jsonl"), c6 = loop_trace(6, "diff_c6.jsonl");
  TraceDiff d;
  const Status s = diff_traces(c4, c6, &d);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_FALSE(d.identical);
  EXPECT_EQ(d.a_config.id, 4);
  EXPECT_EQ(d.b_config.id, 6);
  ASSERT_TRUE(d.events_differ);
  // The lines are the same up to the first one that differs, which the diff names.
  const std::vector<std::string> la = testing::read_lines(c4), lb = testing::read_lines(c6);
  const auto k = static_cast<size_t>(d.a_first.line - 1);
  ASSERT_LT(k, la.size());
  for (size_t i = 1; i < k; ++i) EXPECT_EQ(la[i], lb[i]) << "line " << i + 1;
  EXPECT_EQ(d.a_first.text, la[k]);
  EXPECT_EQ(d.b_first.text, lb[k]);
  EXPECT_NE(la[k], lb[k]);
  EXPECT_EQ(d.a_first.line, d.b_first.line);
  // The one vehicle loops under Config 4, not under Config 6, and arrives only there.
  ASSERT_EQ(d.vehicles.size(), 1u);
  EXPECT_EQ(d.vehicles[0].vehicle, 0);
  EXPECT_GT(d.vehicles[0].a.repeat_encounters, 0);
  EXPECT_EQ(d.vehicles[0].b.repeat_encounters, 0);
  EXPECT_TRUE(d.vehicles[0].b.finished);
  EXPECT_GT(d.a_loops, 0);
  EXPECT_EQ(d.b_loops, 0);
  ASSERT_FALSE(d.loops.empty());
  EXPECT_TRUE(d.loops[0].in_a);
  EXPECT_GT(d.a_total.mean_travel_s, d.b_total.mean_travel_s);
  EXPECT_EQ(d.b_total.success_rate, 1.0);
}

TEST(TraceDiff, TracesOfDifferentDrawsAreRefusedSayingWhatDiffers) {
  const std::string a = loop_trace(4, "diff_draw_a.jsonl");
  const std::string b = testing::scratch_path("diff_draw_b.jsonl");
  Scenario later = testing::loop_scenario();
  later.vehicles[0].depart_s = 2.0;
  testing::write_trace(testing::loop_network(), later, config_by_id(4), b);
  TraceDiff d;
  Status s = diff_traces(a, b, &d);
  EXPECT_EQ(s.kind(), StatusKind::kInvalidArgument);
  EXPECT_NE(s.message().find("not traces of one draw: the vehicles: vehicle 0 goes"),
            std::string::npos)
      << s.message();
  EXPECT_NE(s.message().find(" at 0 s in A, 0 -> 3 at 2 s in B"), std::string::npos) << s.message();

  const std::string c = testing::scratch_path("diff_draw_c.jsonl");
  Scenario fewer = testing::loop_scenario();
  fewer.obstacles.pop_back();
  testing::write_trace(testing::loop_network(), fewer, config_by_id(4), c);
  s = diff_traces(a, c, &d);
  EXPECT_NE(s.message().find("the obstacles: 2 in A, 1 in B"), std::string::npos) << s.message();
  // Config 1 runs without obstacles and lists none: that is the same draw.
  const std::string none = loop_trace(1, "diff_c1.jsonl");
  EXPECT_TRUE(diff_traces(a, none, &d).ok());
  EXPECT_EQ(diff_traces(a, "/nonexistent.jsonl", &d).kind(), StatusKind::kIo);
}

}  // namespace
}  // namespace loopscope
