#include "replay/state.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/replay/replay_test_support.h"

namespace loopscope {
namespace {

// What the engine saw at one sample time.
struct EngineSample {
  double t;
  std::vector<VehicleSnapshot> vehicles;
};

std::vector<double> sample_times(double end) {
  std::vector<double> times;
  for (double t = -1.0; t < end + 5.0; t += 0.37) times.push_back(t);
  // Integral times hit event times exactly in the hand-built networks: ties must see
  // the state after every event of that t.
  for (int t = 0; t <= static_cast<int>(end) + 2; ++t) times.push_back(t);
  std::sort(times.begin(), times.end());
  return times;
}

// Runs the scenario writing a trace while the engine reports its own state at many
// times, then asks the replay the same times and compares everything.
int compare_with_engine(const Network& g, const Scenario& s, const Config& c, bool receive_events,
                        const std::string& name) {
  const std::vector<double> times = sample_times(c.horizon_s);
  std::vector<EngineSample> expected;
  const std::string path = testing::scratch_path(name);
  testing::write_trace(g, s, c, path, receive_events, times,
                       [&](double t, std::span<const VehicleSnapshot> v) {
                         expected.push_back({t, {v.begin(), v.end()}});
                       });
  EXPECT_EQ(expected.size(), times.size());
  Timeline timeline;
  const Status st = Timeline::load(path, &timeline);
  EXPECT_TRUE(st.ok()) << st.message();
  if (!st.ok()) return 0;
  TraceState state;
  int checked = 0;
  for (const EngineSample& sample : expected) {
    state_at(timeline, sample.t, &state);
    EXPECT_EQ(state.t, sample.t);
    EXPECT_EQ(state.vehicles.size(), sample.vehicles.size());
    int blocked = 0, finished = 0;
    for (size_t i = 0; i < sample.vehicles.size(); ++i) {
      const VehicleSnapshot& e = sample.vehicles[i];
      const VehicleState& v = state.vehicles[i];
      SCOPED_TRACE(name + ": vehicle " + std::to_string(i) + " at t " + std::to_string(sample.t));
      // One phase enum on both sides: the engine's and replay's are compared as they are.
      EXPECT_EQ(v.status, e.status)
          << vehicle_phase_name(v.status) << " vs " << vehicle_phase_name(e.status);
      if (is_moving(e.status)) {
        EXPECT_EQ(v.from, e.from);
        EXPECT_EQ(v.to, e.to);
        EXPECT_EQ(v.t0, e.t0);
        EXPECT_EQ(v.t1, e.t1);
      } else {
        EXPECT_EQ(v.node, e.node);
      }
      EXPECT_EQ(v.x, e.x);  // the same interpolation on the same doubles: bit for bit
      EXPECT_EQ(v.y, e.y);
      EXPECT_EQ(v.route, e.route);
      EXPECT_EQ(v.memory, e.memory);
      EXPECT_TRUE(std::isfinite(v.heading));
      blocked += e.status == VehiclePhase::kBlocked;
      finished += e.status == VehiclePhase::kFinished;
      ++checked;
    }
    EXPECT_EQ(state.counters.blocked, blocked) << sample.t;
    EXPECT_EQ(state.counters.finished, finished) << sample.t;
    std::vector<int> active;
    for (const ObstacleSpec& o : s.obstacles) {
      if (c.obstacles && o.appear_s <= sample.t && sample.t < o.clear_s) active.push_back(o.node);
    }
    std::sort(active.begin(), active.end());
    active.erase(std::unique(active.begin(), active.end()), active.end());
    EXPECT_EQ(state.active_obstacles, active) << sample.t;
  }
  return checked;
}

TEST(State, MatchesTheEnginesOwnStateOnTheLoopNetwork) {
  const Network g = testing::loop_network();
  Scenario two = testing::loop_scenario();
  two.vehicles.push_back({testing::kLoopS, testing::kLoopD, 1.0});
  two.vehicles.push_back({testing::kLoopD, testing::kLoopS, 0.5});
  two.obstacles.push_back({testing::kLoopC, 3.0, 20.0});  // a window that closes
  for (int id = 1; id <= 6; ++id) {
    for (bool receive : {true, false}) {
      const std::string name = "loop_c" + std::to_string(id) + (receive ? "" : "_norx") + ".jsonl";
      EXPECT_GT(compare_with_engine(g, two, config_by_id(id), receive, name), 1000);
    }
  }
}

TEST(State, MatchesTheEnginesOwnStateOnPaperDrawsWithAndWithoutReceiveLines) {
  // Memory comes from broadcasts when receive lines are left out: same state either way.
  for (int trial = 0; trial < 2; ++trial) {
    const Scenario s =
        testing::paper_draw(55, 20, trial ? Pattern::kRandom : Pattern::kLeftRight, trial);
    for (int id : {2, 3, 4, 5, 6}) {
      for (bool receive : {true, false}) {
        const std::string name = "paper_t" + std::to_string(trial) + "_c" + std::to_string(id) +
                                 (receive ? "" : "_norx") + ".jsonl";
        EXPECT_GT(
            compare_with_engine(testing::default_network(), s, config_by_id(id), receive, name),
            10000);
      }
    }
  }
}

TEST(State, ObstacleWindowsAndCountersFollowTime) {
  const Network g = testing::loop_network();
  Scenario s = testing::loop_scenario();
  s.obstacles = {{testing::kLoopA, 0.0, 6.0}, {testing::kLoopB, 2.0}};
  const std::string path = testing::scratch_path("windows.jsonl");
  testing::write_trace(g, s, config_by_id(2), path);
  Timeline timeline;
  ASSERT_TRUE(Timeline::load(path, &timeline).ok());
  TraceState st;
  state_at(timeline, 1.0, &st);
  EXPECT_EQ(st.active_obstacles, (std::vector<int>{testing::kLoopA}));
  state_at(timeline, 5.0, &st);
  EXPECT_EQ(st.active_obstacles, (std::vector<int>{testing::kLoopA, testing::kLoopB}));
  // Blocked at A from t 4 until its window closes at 6 (cleared), then on to D at 8.
  EXPECT_EQ(st.vehicles[0].status, VehiclePhase::kBlocked);
  EXPECT_EQ(st.counters.blocked, 1);
  EXPECT_EQ(st.counters.encounters, 1);
  EXPECT_EQ(st.vehicles[0].encounters, 1);
  state_at(timeline, 6.0, &st);
  EXPECT_EQ(st.active_obstacles, (std::vector<int>{testing::kLoopB}));
  EXPECT_EQ(st.vehicles[0].status, VehiclePhase::kMoving);
  EXPECT_EQ(st.counters.blocked, 0);
  state_at(timeline, 7.0, &st);
  EXPECT_DOUBLE_EQ(st.vehicles[0].x, 25.0);  // halfway along A(20,5) -> D(30,0)
  EXPECT_DOUBLE_EQ(st.vehicles[0].y, 2.5);
  EXPECT_DOUBLE_EQ(st.vehicles[0].heading, std::atan2(-5.0, 10.0));
  state_at(timeline, 100.0, &st);
  EXPECT_EQ(st.vehicles[0].status, VehiclePhase::kFinished);
  EXPECT_EQ(st.counters.finished, 1);
  EXPECT_TRUE(st.vehicles[0].route.empty());
  EXPECT_DOUBLE_EQ(st.vehicles[0].heading, std::atan2(-5.0, 10.0));  // as it arrived
}

TEST(State, ATraceCutShortGivesTheStateUpToItsLastCompleteLine) {
  Timeline full, cut;
  ASSERT_TRUE(Timeline::load(testing::fixture("two_c6.jsonl"), &full).ok());
  ASSERT_TRUE(Timeline::load(testing::fixture("cut_mid_line_31.jsonl"), &cut).ok());
  EXPECT_FALSE(cut.complete());
  EXPECT_EQ(cut.end_s(), 17.0);  // line 30: vehicle 0 broadcasts B
  TraceState a, b;
  for (double t = 0; t < 17.0; t += 0.25) {
    state_at(full, t, &a);
    state_at(cut, t, &b);
    for (size_t i = 0; i < a.vehicles.size(); ++i) {
      EXPECT_EQ(a.vehicles[i].status, b.vehicles[i].status) << t;
      EXPECT_EQ(a.vehicles[i].x, b.vehicles[i].x) << t;
      EXPECT_EQ(a.vehicles[i].route, b.vehicles[i].route) << t;
      EXPECT_EQ(a.vehicles[i].memory, b.vehicles[i].memory) << t;
    }
  }
}

}  // namespace
}  // namespace loopscope
