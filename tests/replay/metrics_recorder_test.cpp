#include "replay/metrics_recorder.h"

#include <gtest/gtest.h>

#include "replay/trace_reader.h"
#include "tests/replay/replay_test_support.h"

namespace loopscope {
namespace {

void expect_equal(const RunMetrics& a, const RunMetrics& b) {
  ASSERT_EQ(a.vehicles.size(), b.vehicles.size());
  for (size_t i = 0; i < a.vehicles.size(); ++i) {
    SCOPED_TRACE("vehicle " + std::to_string(i));
    // The same sums in the same order: equal to the bit, not just close.
    EXPECT_EQ(a.vehicles[i].travel_s, b.vehicles[i].travel_s);
    EXPECT_EQ(a.vehicles[i].wait_s, b.vehicles[i].wait_s);
    EXPECT_EQ(a.vehicles[i].distance_m, b.vehicles[i].distance_m);
    EXPECT_EQ(a.vehicles[i].recalculations, b.vehicles[i].recalculations);
    EXPECT_EQ(a.vehicles[i].encounters, b.vehicles[i].encounters);
    EXPECT_EQ(a.vehicles[i].repeat_encounters, b.vehicles[i].repeat_encounters);
    EXPECT_EQ(a.vehicles[i].backtracks, b.vehicles[i].backtracks);
    EXPECT_EQ(a.vehicles[i].finished, b.vehicles[i].finished);
  }
  EXPECT_EQ(a.end_s, b.end_s);
  EXPECT_EQ(a.mean_travel_s, b.mean_travel_s);
  EXPECT_EQ(a.mean_distance_m, b.mean_distance_m);
  EXPECT_EQ(a.success_rate, b.success_rate);
  EXPECT_EQ(a.messages, b.messages);
  EXPECT_EQ(a.message_bytes, b.message_bytes);
}

TEST(MetricsRecorder, RecomputesTheEnginesMetricsFromTheEventsAlone) {
  const Scenario s = testing::paper_draw(55, 20, Pattern::kRandom, 2);
  for (int id = 1; id <= 6; ++id) {
    for (double horizon : {300.0, 25.0}) {  // 25 s: vehicles still travelling and blocked
      SCOPED_TRACE("config " + std::to_string(id) + " horizon " + std::to_string(horizon));
      Config c = config_by_id(id);
      c.horizon_s = horizon;
      const std::string path = testing::scratch_path("recorder.jsonl");
      const RunMetrics engine = testing::write_trace(testing::default_network(), s, c, path, false);
      TraceReader reader;
      ASSERT_TRUE(reader.open(path).ok());
      MetricsRecorder recorder(reader.header());
      TraceEventLine e;
      while (reader.next(&e)) recorder.on_event(e.event);
      ASSERT_TRUE(reader.status().ok()) << reader.status().message();
      expect_equal(recorder.finish(horizon), engine);
      if (horizon < 100) {
        EXPECT_LT(engine.success_rate, 1.0);  // the cut must leave vehicles on the road
      }
    }
  }
}

}  // namespace
}  // namespace loopscope
