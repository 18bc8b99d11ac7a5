// Which loop `render loop` films, and the window it films it in.
#include "replay/loop_window.h"

#include <gtest/gtest.h>

#include "tests/replay/replay_test_support.h"

namespace loopscope {
namespace {

LoopEpisode episode(int vehicle, int obstacles, int cycles, int encounters, double start) {
  LoopEpisode e;
  e.vehicle = vehicle;
  for (int k = 0; k < obstacles; ++k) e.obstacles.push_back(10 + k);
  e.cycles = cycles;
  e.encounters = encounters;
  e.start_s = start;
  e.end_s = start + 100.0;
  return e;
}

TEST(ClearestLoopEpisode, RanksOscillationsThenCyclesEncountersStartAndVehicle) {
  EXPECT_EQ(clearest_loop_episode({}), -1);
  // A repeat at one obstacle with many cycles loses to any oscillation.
  std::vector<LoopEpisode> e = {episode(0, 1, 9, 10, 1.0), episode(1, 2, 2, 5, 50.0)};
  EXPECT_EQ(clearest_loop_episode(e), 1);
  // More cycles, then more encounters.
  e = {episode(0, 2, 2, 5, 1.0), episode(1, 2, 3, 7, 50.0), episode(2, 2, 3, 8, 60.0)};
  EXPECT_EQ(clearest_loop_episode(e), 2);
  // Then the earliest start, then the lowest vehicle.
  e = {episode(4, 2, 3, 7, 30.0), episode(2, 2, 3, 7, 20.0), episode(1, 2, 3, 7, 20.0)};
  EXPECT_EQ(clearest_loop_episode(e), 2);
  // Only the vehicle asked for.
  EXPECT_EQ(clearest_loop_episode(e, 4), 0);
  EXPECT_EQ(clearest_loop_episode(e, 7), -1);
}

// loop_c4.jsonl: vehicle 0 blocked at A (2) at 4 s, B (4) at 17, A at 30, B at 43, A at 56,
// ... each time for 8 s (it reroutes after 8 s), to the horizon (11 cycles, left at 298 s).
class LoopWindowOnTheLoopTrace : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(Timeline::load(testing::fixture("loop_c4.jsonl"), &timeline).ok());
    episodes = find_loops(timeline);
    ASSERT_EQ(episodes.size(), 1u);
  }
  Timeline timeline;
  std::vector<LoopEpisode> episodes;
};

TEST_F(LoopWindowOnTheLoopTrace, RunsFromTheLeadThroughTheCyclesAskedToTheTail) {
  LoopWindowOptions o;  // 2 cycles, 5 s before, 3 s after
  const LoopWindow w = loop_window(timeline, episodes[0], o);
  EXPECT_EQ(w.episode.vehicle, 0);
  EXPECT_EQ(w.from_s, 0.0);  // 4 - 5, not before the start of the run
  EXPECT_EQ(w.cycles, 2);
  EXPECT_EQ(w.encounters_s, (std::vector<double>{4, 17, 30, 43, 56}));
  EXPECT_EQ(w.to_s, 64.0 + 3.0);  // leaves A the third time at 64

  o.cycles = 1;
  o.lead_s = 2.0;
  o.tail_s = 0.0;
  const LoopWindow one = loop_window(timeline, episodes[0], o);
  EXPECT_EQ(one.from_s, 2.0);
  EXPECT_EQ(one.cycles, 1);
  EXPECT_EQ(one.encounters_s, (std::vector<double>{4, 17, 30}));
  EXPECT_EQ(one.to_s, 38.0);
}

TEST_F(LoopWindowOnTheLoopTrace, AnEpisodeShorterThanAskedIsShownWholeAndNotPastTheEnd) {
  LoopWindowOptions o;
  o.cycles = 100;
  const LoopWindow w = loop_window(timeline, episodes[0], o);
  EXPECT_EQ(w.cycles, episodes[0].cycles);
  EXPECT_EQ(static_cast<int>(w.encounters_s.size()), episodes[0].encounters);
  EXPECT_EQ(w.to_s, timeline.end_s());  // 298 + 3 is past the 300 s horizon
}

TEST_F(LoopWindowOnTheLoopTrace, ChooseNamesTheRunWhenThereIsNoLoop) {
  LoopWindow w;
  ASSERT_TRUE(choose_loop_window(timeline, {}, &w).ok());
  EXPECT_EQ(w.episode.vehicle, 0);
  EXPECT_EQ(w.to_s, 67.0);

  LoopWindowOptions other;
  other.vehicle = 3;
  Status s = choose_loop_window(timeline, other, &w);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("no vehicle 3 (1 vehicles)"), std::string::npos) << s.message();

  Timeline c6;
  ASSERT_TRUE(Timeline::load(testing::fixture("loop_c6.jsonl"), &c6).ok());
  s = choose_loop_window(c6, {}, &w);
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("loop_c6.jsonl"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("no routing loop"), std::string::npos) << s.message();
  other.vehicle = 0;
  s = choose_loop_window(c6, other, &w);
  EXPECT_NE(s.message().find("vehicle 0 never loops"), std::string::npos) << s.message();
}

}  // namespace
}  // namespace loopscope
