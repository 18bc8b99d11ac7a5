#include "replay/loop_finder.h"

#include <gtest/gtest.h>

#include "tests/replay/replay_test_support.h"

namespace loopscope {
namespace {

using testing::kLoopA;
using testing::kLoopB;

std::vector<LoopEpisode> loops_of(const Network& g, const Scenario& s, int config,
                                  const std::string& name, RunMetrics* metrics = nullptr) {
  const std::string path = testing::scratch_path(name);
  const RunMetrics m = testing::write_trace(g, s, config_by_id(config), path);
  if (metrics) *metrics = m;
  Timeline t;
  const Status st = Timeline::load(path, &t);
  EXPECT_TRUE(st.ok()) << st.message();
  return find_loops(t);
}

TEST(LoopFinder, FindsTheConfig4OscillationOnTheLoopNetworkAndNothingInConfig6) {
  const Network g = testing::loop_network();
  RunMetrics m4;
  const auto c4 = loops_of(g, testing::loop_scenario(), 4, "lf_c4.jsonl", &m4);
  ASSERT_EQ(c4.size(), 1u);  // one episode: A, B, A, B, ... to the horizon
  const LoopEpisode& ep = c4[0];
  EXPECT_EQ(ep.vehicle, 0);
  EXPECT_TRUE(ep.oscillation());
  EXPECT_EQ(ep.obstacles, (std::vector<int>{kLoopA, kLoopB}));
  EXPECT_EQ(ep.start_s, 4.0);  // S->P->A: blocked at A at 4
  EXPECT_EQ(ep.encounters, m4.vehicles[0].encounters);
  EXPECT_EQ(ep.repeat_encounters, m4.vehicles[0].repeat_encounters);
  EXPECT_EQ(ep.cycles, (m4.vehicles[0].encounters - 1) / 2);  // returns to A
  EXPECT_GE(ep.cycles, 2);
  EXPECT_LE(ep.end_s, 300.0);
  EXPECT_GT(ep.end_s, 250.0);

  EXPECT_TRUE(loops_of(g, testing::loop_scenario(), 6, "lf_c6.jsonl").empty());
  EXPECT_TRUE(loops_of(g, testing::loop_scenario(), 2, "lf_c2.jsonl").empty());
}

TEST(LoopFinder, BlockedAgainAtTheSameObstacleAloneIsARepeat) {
  // S=0 P=1 A=2 D=3 B=4 Z=5 Y=6. Vehicle 0 (Config 4) is blocked at A, backs off to P and
  // routes round A via B and Z. Vehicle 1, from Y, is then blocked at Z and broadcasts it:
  // vehicle 0, memory-less, reroutes from B avoiding Z alone, which is through A: blocked
  // at A again. Z's window has closed when it next tries Z, and it finishes.
  const Network g = testing::two_way_network(
      {{0, 0}, {10, 0}, {20, 5}, {30, 0}, {20, -5}, {25, -5}, {30, -10}}, {{0, 1, 2.0},
                                                                           {1, 2, 2.0},
                                                                           {2, 3, 2.0},
                                                                           {1, 4, 2.0},
                                                                           {4, 5, 2.0},
                                                                           {5, 3, 2.0},
                                                                           {4, 2, 1.5},
                                                                           {6, 5, 1.0}});
  Scenario s;
  s.vehicles = {{0, 3, 0.0}, {6, 3, 14.0}};
  s.obstacles = {{2}, {5, 0.0, 20.0}};
  RunMetrics m;
  const auto loops = loops_of(g, s, 4, "lf_repeat.jsonl", &m);
  ASSERT_EQ(loops.size(), 1u);
  const LoopEpisode& ep = loops[0];
  EXPECT_EQ(ep.vehicle, 0);
  EXPECT_FALSE(ep.oscillation());
  EXPECT_EQ(ep.obstacles, (std::vector<int>{2}));
  EXPECT_EQ(ep.start_s, 4.0);
  EXPECT_EQ(ep.end_s, 17.5 + 8.0);  // its self trigger at A the second time
  EXPECT_EQ(ep.cycles, 1);
  EXPECT_EQ(ep.encounters, 2);
  EXPECT_EQ(ep.repeat_encounters, 1);
  EXPECT_TRUE(m.vehicles[0].finished);
  EXPECT_EQ(m.vehicles[1].encounters, 1);
}

TEST(LoopFinder, EpisodesAccountForEveryRepeatEncounterOnPaperDraws) {
  int episodes = 0, oscillations = 0;
  for (int trial = 0; trial < 3; ++trial) {
    const Scenario s = testing::paper_draw(55, 20, Pattern::kLeftRight, trial);
    for (int id : {3, 4, 6}) {
      RunMetrics m;
      const auto loops = loops_of(testing::default_network(), s, id,
                                  "lf_paper" + std::to_string(trial) + ".jsonl", &m);
      std::vector<int> repeats(m.vehicles.size(), 0);
      double last_start = -1;
      int last_vehicle = -1;
      for (const LoopEpisode& ep : loops) {
        repeats[static_cast<size_t>(ep.vehicle)] += ep.repeat_encounters;
        EXPECT_GE(ep.cycles, 1);
        EXPECT_GE(ep.encounters, ep.repeat_encounters + 1);
        EXPECT_LE(ep.start_s, ep.end_s);
        if (ep.vehicle == last_vehicle) {
          EXPECT_GT(ep.start_s, last_start);  // disjoint, ordered
        }
        last_vehicle = ep.vehicle;
        last_start = ep.start_s;
        oscillations += ep.oscillation();
      }
      for (size_t i = 0; i < m.vehicles.size(); ++i) {
        EXPECT_EQ(repeats[i], m.vehicles[i].repeat_encounters) << "vehicle " << i;
      }
      episodes += static_cast<int>(loops.size());
    }
  }
  EXPECT_GT(episodes, 5);  // the draws must loop, or this checks nothing
  EXPECT_GT(oscillations, 0);
}

}  // namespace
}  // namespace loopscope
