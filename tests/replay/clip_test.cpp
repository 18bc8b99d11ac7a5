#include "replay/clip.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "replay/state.h"
#include "replay/trace_reader.h"
#include "replay/verify.h"
#include "sim/base/file_io.h"
#include "tests/replay/replay_test_support.h"

namespace loopscope {
namespace {

namespace fs = std::filesystem;

VerifyReport verify(const std::string& path) {
  VerifyReport r;
  const Status s = verify_trace(path, {}, &r);
  EXPECT_TRUE(s.ok()) << s.message();
  return r;
}

std::string why(const VerifyReport& r) {
  std::string text = "line " + std::to_string(r.divergence_line) + ": " + r.trace_text + " / " +
                     r.rerun_text + " " + r.rerun_note;
  for (const auto& m : r.metric_mismatches) text += "\n" + m;
  for (const auto& m : r.rerun_summary_mismatches) text += "\n" + m;
  return text;
}

Timeline load(const std::string& path) {
  Timeline t;
  const Status s = Timeline::load(path, &t);
  EXPECT_TRUE(s.ok()) << s.message();
  return t;
}

// The clip's state equals the source's for the vehicles it holds, up to its end.
void expect_same_states(const Timeline& source, const Timeline& clip, double to) {
  TraceState a, b;
  for (double t = 0.0; t <= to; t += 0.5) {
    state_at(source, t, &a);
    state_at(clip, t, &b);
    for (size_t i = 0; i < a.vehicles.size(); ++i) {
      if (!clip.header().traces_vehicle(static_cast<int>(i))) {
        EXPECT_EQ(b.vehicles[i].status, VehiclePhase::kNotInTrace);
        continue;
      }
      SCOPED_TRACE("vehicle " + std::to_string(i) + " at " + std::to_string(t));
      EXPECT_EQ(a.vehicles[i].status, b.vehicles[i].status);
      EXPECT_EQ(a.vehicles[i].x, b.vehicles[i].x);
      EXPECT_EQ(a.vehicles[i].y, b.vehicles[i].y);
      EXPECT_EQ(a.vehicles[i].route, b.vehicles[i].route);
      EXPECT_EQ(a.vehicles[i].memory, b.vehicles[i].memory);
      EXPECT_EQ(a.vehicles[i].recalculations, b.vehicles[i].recalculations);
    }
    EXPECT_EQ(a.active_obstacles, b.active_obstacles);
  }
}

class ClipTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    source_ = new std::string(testing::scratch_path("clip_source.jsonl"));
    const Scenario s = testing::paper_draw(55, 20, Pattern::kLeftRight, 1);
    testing::write_trace(testing::default_network(), s, config_by_id(6), *source_);
  }
  static void TearDownTestSuite() { delete source_; }
  static std::string* source_;
};
std::string* ClipTest::source_ = nullptr;

TEST_F(ClipTest, ATimeWindowIsTheRunStoppedAtItsEndAndVerifies) {
  const std::string out = testing::scratch_path("clip_time.jsonl");
  ClipOptions options;
  options.to_s = 20.0;
  ClipResult result;
  const Status s = clip_trace(*source_, out, options, &result);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(result.to_s, 20.0);
  EXPECT_EQ(result.vehicles.size(), 55u);  // everyone is on the road before 20 s
  EXPECT_FALSE(fs::exists(temporary_path_for(out)));
  const VerifyReport r = verify(out);
  EXPECT_TRUE(r.ok()) << why(r);

  const Timeline source = load(*source_), clip = load(out);
  EXPECT_EQ(clip.header().config.horizon_s, 20.0);
  EXPECT_EQ(clip.end_s(), 20.0);
  EXPECT_LT(clip.event_count(), source.event_count());
  EXPECT_EQ(clip.event_count(), result.events);
  EXPECT_TRUE(clip.header().clip.present);
  EXPECT_EQ(clip.header().clip.source, "clip_source.jsonl");
  expect_same_states(source, clip, 20.0);
}

TEST_F(ClipTest, SomeVehiclesKeepTheirIndicesStatesAndMemoryAndVerify) {
  const std::string out = testing::scratch_path("clip_some.jsonl");
  ClipOptions options;
  options.vehicles = {12, 3, 40, 3};
  options.to_s = 150.0;
  ClipResult result;
  const Status s = clip_trace(*source_, out, options, &result);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(result.vehicles, (std::vector<int>{3, 12, 40}));
  const VerifyReport r = verify(out);
  EXPECT_TRUE(r.ok()) << why(r);

  const Timeline source = load(*source_), clip = load(out);
  EXPECT_EQ(clip.vehicle_count(), 55);  // indices stay valid
  ASSERT_TRUE(clip.summary().has_value());
  EXPECT_EQ(clip.summary()->ids, (std::vector<int>{3, 12, 40}));
  expect_same_states(source, clip, 150.0);
  // Their events only, besides obstacle and broadcast lines.
  TraceReader reader;
  ASSERT_TRUE(reader.open(out).ok());
  TraceEventLine e;
  while (reader.next(&e)) {
    if (e.event.vehicle < 0 || e.event.type == EventType::kBroadcast) continue;
    EXPECT_TRUE(e.event.vehicle == 3 || e.event.vehicle == 12 || e.event.vehicle == 40);
  }
  // A clip of the clip is a clip too.
  const std::string again = testing::scratch_path("clip_again.jsonl");
  options.vehicles = {12};
  options.to_s = 60.0;
  ASSERT_TRUE(clip_trace(out, again, options, nullptr).ok());
  EXPECT_TRUE(verify(again).ok()) << why(verify(again));
  options.vehicles = {5};  // not in the clip
  const Status missing = clip_trace(out, again, options, nullptr);
  EXPECT_FALSE(missing.ok());
  EXPECT_NE(missing.message().find("vehicle 5 is not in"), std::string::npos) << missing.message();
}

TEST_F(ClipTest, TheDefaultVehiclesAreThoseOnTheRoadInTheWindow) {
  const Timeline source = load(*source_);
  const double from = 40.0;
  ClipOptions options;
  options.from_s = from;
  options.to_s = 60.0;
  ClipResult result;
  const std::string out = testing::scratch_path("clip_window.jsonl");
  ASSERT_TRUE(clip_trace(*source_, out, options, &result).ok());
  std::vector<int> expected;
  for (int i = 0; i < source.vehicle_count(); ++i) {
    if (source.segment_at(i, std::nextafter(from, 0.0)).kind != VehiclePhase::kFinished) {
      expected.push_back(i);
    }
  }
  EXPECT_EQ(result.vehicles, expected);
  EXPECT_LT(expected.size(), 55u);  // some have finished by 40 s, or this checks little
  EXPECT_GT(expected.size(), 0u);
  const Timeline clip = load(out);
  EXPECT_EQ(clip.header().clip.from_s, from);
  EXPECT_TRUE(verify(out).ok()) << why(verify(out));
}

TEST(Clip, BadOptionsAndTracesCutShortAreRefusedAndLeaveNoFile) {
  const std::string out = testing::scratch_path("clip_refused.jsonl");
  fs::remove(out);
  ClipOptions backwards;
  backwards.from_s = 10;
  backwards.to_s = 5;
  EXPECT_FALSE(clip_trace(testing::fixture("two_c6.jsonl"), out, backwards, nullptr).ok());
  ClipOptions range;
  range.vehicles = {2};
  const Status s = clip_trace(testing::fixture("two_c6.jsonl"), out, range, nullptr);
  EXPECT_EQ(s.message(), "clip: vehicle 2 out of range (2 vehicles)");
  const Status bad = clip_trace(testing::fixture("bad/t_backwards.jsonl"), out, {}, nullptr);
  EXPECT_NE(bad.message().find("t_backwards.jsonl:10:"), std::string::npos) << bad.message();
  ClipOptions late;
  late.to_s = 30;
  const Status cut = clip_trace(testing::fixture("cut_after_line_30.jsonl"), out, late, nullptr);
  EXPECT_NE(cut.message().find("cut short at t = 17.0"), std::string::npos) << cut.message();
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(temporary_path_for(out)));

  // Before the cut, a trace cut short clips to a complete trace that verifies.
  ClipOptions early;
  early.to_s = 15;
  ASSERT_TRUE(clip_trace(testing::fixture("cut_after_line_30.jsonl"), out, early, nullptr).ok());
  EXPECT_TRUE(verify(out).ok()) << why(verify(out));
}

}  // namespace
}  // namespace loopscope
