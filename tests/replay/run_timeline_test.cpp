// A run indexed in memory is the Timeline its trace file loads as.
#include "replay/run_timeline.h"

#include <gtest/gtest.h>

#include <vector>

#include "tests/replay/replay_test_support.h"

namespace loopscope {
namespace {

void expect_same_timeline(const Timeline& file, const Timeline& memory) {
  ASSERT_EQ(file.vehicle_count(), memory.vehicle_count());
  EXPECT_EQ(file.header().text, memory.header().text);
  ASSERT_TRUE(memory.complete());
  EXPECT_EQ(file.summary()->text, memory.summary()->text);
  EXPECT_EQ(file.event_count(), memory.event_count());
  EXPECT_EQ(file.end_s(), memory.end_s());
  EXPECT_EQ(file.last_event_t(), memory.last_event_t());
  std::vector<double> times;
  for (double t = 0.0; t <= file.end_s() + 1.0; t += 0.7) times.push_back(t);
  std::vector<int> a, b;
  for (int i = 0; i < file.vehicle_count(); ++i) {
    const auto fs = file.segments(i), ms = memory.segments(i);
    ASSERT_EQ(fs.size(), ms.size()) << "vehicle " << i;
    for (size_t k = 0; k < fs.size(); ++k) {
      EXPECT_EQ(fs[k].t0, ms[k].t0);
      EXPECT_EQ(fs[k].t1, ms[k].t1);
      EXPECT_EQ(fs[k].from, ms[k].from);
      EXPECT_EQ(fs[k].to, ms[k].to);
      EXPECT_EQ(fs[k].kind, ms[k].kind);
      EXPECT_EQ(fs[k].moves, ms[k].moves);
      EXPECT_EQ(fs[k].encounters, ms[k].encounters);
    }
    for (double t : times) {
      const auto fr = file.route_at(i, t), mr = memory.route_at(i, t);
      EXPECT_EQ(std::vector<int>(fr.begin(), fr.end()), std::vector<int>(mr.begin(), mr.end()));
      file.memory_at(i, t, &a);
      memory.memory_at(i, t, &b);
      EXPECT_EQ(a, b) << "vehicle " << i << " t " << t;
      EXPECT_EQ(file.recalculations_at(i, t), memory.recalculations_at(i, t));
    }
  }
  for (double t : times) {
    const TimelineCounters fc = file.counters_at(t), mc = memory.counters_at(t);
    EXPECT_EQ(fc.departed, mc.departed);
    EXPECT_EQ(fc.finished, mc.finished);
    EXPECT_EQ(fc.blocked, mc.blocked);
    EXPECT_EQ(fc.recalculations, mc.recalculations);
    EXPECT_EQ(fc.repeat_encounters, mc.repeat_encounters);
    EXPECT_EQ(fc.messages, mc.messages);
    file.active_obstacles_at(t, &a);
    memory.active_obstacles_at(t, &b);
    EXPECT_EQ(a, b);
  }
}

void check(const Network& g, const Scenario& s, int config, bool receive_events,
           const std::string& name) {
  SCOPED_TRACE(name);
  const std::string path = testing::scratch_path(name);
  const RunMetrics written = testing::write_trace(g, s, config_by_id(config), path, receive_events);
  Timeline file;
  ASSERT_TRUE(Timeline::load(path, &file).ok());
  TraceHeaderInfo info;
  info.seed = 1;  // as write_trace's
  info.receive_events = receive_events;
  Timeline memory;
  RunMetrics metrics;
  const Status st = run_timeline(g, s, config_by_id(config), info, "the run", &memory, &metrics);
  ASSERT_TRUE(st.ok()) << st.message();
  EXPECT_EQ(memory.path(), "the run");
  EXPECT_EQ(metrics.mean_travel_s, written.mean_travel_s);
  expect_same_timeline(file, memory);
}

TEST(RunTimeline, IsWhatItsTraceLoadsAsOnTheLoopNetwork) {
  check(testing::loop_network(), testing::loop_scenario(), 4, true, "rt_loop_c4.jsonl");
}

TEST(RunTimeline, IsWhatItsTraceLoadsAsOnPaperDrawsWithAndWithoutMemory) {
  const Scenario s = testing::paper_draw(15, 6, Pattern::kLeftRight, 0);
  check(testing::default_network(), s, 4, true, "rt_paper_c4.jsonl");
  check(testing::default_network(), s, 6, true, "rt_paper_c6.jsonl");
  check(testing::default_network(), s, 6, false, "rt_paper_c6_norecv.jsonl");
}

}  // namespace
}  // namespace loopscope
