#include "replay/timeline.h"

#include <gtest/gtest.h>

#include "sim/config.h"
#include "tests/replay/replay_test_support.h"

namespace loopscope {
namespace {

using testing::kLoopA;
using testing::kLoopB;
using testing::kLoopC;
using testing::kLoopD;
using testing::kLoopP;
using testing::kLoopS;

class TimelineOnLoopC6 : public ::testing::Test {
 protected:
  void SetUp() override {
    const Status s = Timeline::load(testing::fixture("loop_c6.jsonl"), &timeline_);
    ASSERT_TRUE(s.ok()) << s.message();
  }
  Timeline timeline_;
};

TEST_F(TimelineOnLoopC6, SegmentsFollowTheTripInOrder) {
  // Config 6 (tests/sim/engine_test.cpp): S->P->A, blocked 8 s, back to P, P->B, blocked,
  // back to P, P->C->D; 40 s in all.
  std::vector<VehiclePhase> kinds;
  std::vector<int> where;
  for (const Segment& s : timeline_.segments(0)) {
    if (s.kind == VehiclePhase::kAtNode) continue;  // instants between steps
    kinds.push_back(s.kind);
    where.push_back(s.to);
  }
  using K = VehiclePhase;
  EXPECT_EQ(kinds, (std::vector<K>{K::kNotDeparted, K::kMoving, K::kMoving, K::kBlocked,
                                   K::kBacktracking, K::kMoving, K::kBlocked, K::kBacktracking,
                                   K::kMoving, K::kMoving, K::kFinished}));
  EXPECT_EQ(where, (std::vector<int>{kLoopS, kLoopP, kLoopA, kLoopA, kLoopP, kLoopB, kLoopB, kLoopP,
                                     kLoopC, kLoopD, kLoopD}));
  const Segment& blocked = timeline_.segment_at(0, 5.0);
  EXPECT_EQ(blocked.kind, VehiclePhase::kBlocked);
  EXPECT_EQ(blocked.t0, 4.0);
  EXPECT_EQ(blocked.t1, 12.0);  // the self trigger, 8 s later
  EXPECT_EQ(blocked.encounters, 1u);
  EXPECT_EQ(timeline_.segment_at(0, 12.0).kind, VehiclePhase::kBacktracking);
  EXPECT_EQ(timeline_.segment_at(0, 40.0).kind, VehiclePhase::kFinished);
  EXPECT_EQ(timeline_.segment_at(0, -3.0).kind, VehiclePhase::kNotDeparted);
}

TEST_F(TimelineOnLoopC6, RoutesMemoryAndCountersChangeWhenTheEventsSay) {
  auto route = [&](double t) {
    const auto r = timeline_.route_at(0, t);
    return std::vector<int>(r.begin(), r.end());
  };
  EXPECT_TRUE(route(-1).empty());
  EXPECT_EQ(route(1.0), (std::vector<int>{kLoopP, kLoopA, kLoopD}));   // from the arc's head
  EXPECT_EQ(route(5.0), (std::vector<int>{kLoopA, kLoopD}));           // blocked at A
  EXPECT_EQ(route(13.0), (std::vector<int>{kLoopP, kLoopB, kLoopD}));  // backtracking to P
  EXPECT_EQ(route(15.0), (std::vector<int>{kLoopB, kLoopD}));
  EXPECT_EQ(route(30.0), (std::vector<int>{kLoopC, kLoopD}));
  EXPECT_TRUE(route(41.0).empty());

  std::vector<int> memory;
  timeline_.memory_at(0, 3.9, &memory);
  EXPECT_TRUE(memory.empty());
  timeline_.memory_at(0, 4.0, &memory);
  EXPECT_EQ(memory, (std::vector<int>{kLoopA}));
  timeline_.memory_at(0, 17.0, &memory);
  EXPECT_EQ(memory, (std::vector<int>{kLoopA, kLoopB}));

  EXPECT_EQ(timeline_.recalculations_at(0, 11.9), 0);
  EXPECT_EQ(timeline_.recalculations_at(0, 12.0), 1);
  EXPECT_EQ(timeline_.recalculations_at(0, 99.0), 2);
  const TimelineCounters c = timeline_.counters_at(20.0);
  EXPECT_EQ(c.departed, 1);
  EXPECT_EQ(c.finished, 0);
  EXPECT_EQ(c.blocked, 1);
  EXPECT_EQ(c.encounters, 2);
  EXPECT_EQ(c.repeat_encounters, 0);
  EXPECT_EQ(c.backtracks, 1);
  EXPECT_EQ(c.messages, 2);
  EXPECT_EQ(timeline_.counters_at(40.0).finished, 1);
  EXPECT_TRUE(timeline_.complete());
  EXPECT_EQ(timeline_.end_s(), 40.0);
}

TEST(Timeline, AVehicleWithoutMemoryKnowsNothingAndLoadErrorsPassThrough) {
  Timeline t;
  ASSERT_TRUE(Timeline::load(testing::fixture("loop_c4.jsonl"), &t).ok());
  std::vector<int> memory{1};
  t.memory_at(0, 299.0, &memory);
  EXPECT_TRUE(memory.empty());
  EXPECT_GE(t.counters_at(300.0).repeat_encounters, 2);
  const Status bad = Timeline::load(testing::fixture("bad/move_no_arc.jsonl"), &t);
  EXPECT_FALSE(bad.ok());
  EXPECT_NE(bad.message().find("move_no_arc.jsonl:9: move: no arc 1->3"), std::string::npos)
      << bad.message();
}

// Without receive lines a report is kept once for all who heard it, and each vehicle's own
// learns and forgets are ordered among the reports; with them, each receive is the vehicle's
// own change. Both must give every vehicle the same memory at every moment (expiry makes
// forget lines, the confirmation policy reports again what is known).
TEST(Timeline, ReportsKeptOnceGiveEveryVehicleTheMemoryItsReceiveLinesGive) {
  Scenario s = testing::paper_draw(60, 12, Pattern::kLeftRight, 0);
  // Departures spread out, so that later reports find earlier vehicles finished (they hear
  // no more) and others not yet on the road (they do).
  for (size_t k = 0; k < s.vehicles.size(); ++k)
    s.vehicles[k].depart_s = 4.0 * static_cast<double>(k);
  for (MemoryPolicy policy : {MemoryPolicy::kPersistent, MemoryPolicy::kConfirmation}) {
    SCOPED_TRACE(static_cast<int>(policy));
    Config c = config_by_id(6);
    c.mechanisms.memory.policy = policy;
    c.mechanisms.memory.delta_s = 20.0;
    const std::string with = testing::scratch_path("shared_with.jsonl");
    const std::string without = testing::scratch_path("shared_without.jsonl");
    testing::write_trace(testing::default_network(), s, c, with, /*receive_events=*/true);
    testing::write_trace(testing::default_network(), s, c, without, /*receive_events=*/false);
    Timeline a, b;
    ASSERT_TRUE(Timeline::load(with, &a).ok());
    ASSERT_TRUE(Timeline::load(without, &b).ok());
    ASSERT_GT(a.counters_at(a.end_s()).messages, 5);
    std::vector<Timeline::MemoryEntry> ma, mb;
    int compared = 0, known = 0;
    for (double t = 0.0; t <= a.end_s() + 1.0; t += 0.25) {
      for (int i = 0; i < a.vehicle_count(); ++i) {
        a.memory_entries_at(i, t, &ma);
        b.memory_entries_at(i, t, &mb);
        ASSERT_EQ(ma.size(), mb.size()) << "vehicle " << i << " t " << t;
        for (size_t k = 0; k < ma.size(); ++k) {
          EXPECT_EQ(ma[k].node, mb[k].node);
          EXPECT_EQ(ma[k].learned_s, mb[k].learned_s);
        }
        ++compared;
        known += ma.empty() ? 0 : 1;
      }
    }
    EXPECT_GT(known, compared / 10);  // most of the comparisons are of memories that hold
  }
}

}  // namespace
}  // namespace loopscope
