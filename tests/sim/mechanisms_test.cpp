// The mechanisms beyond the paper (docs/model.md, "Beyond the paper"): each on a small
// hand-made network with exact times and events, and the identities that tie them to the
// paper's configurations, event line for event line.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "sim/engine.h"
#include "sim/io/network_generator.h"
#include "sim/io/trace_writer.h"
#include "sim/scenario_file.h"
#include "tests/sim/test_support.h"

namespace loopscope {
namespace {

using testing::kLoopA;
using testing::kLoopB;
using testing::kLoopC;
using testing::kLoopD;
using testing::kLoopP;
using testing::kLoopS;
using testing::RecordingSink;

// Every event of a run as its trace line.
class LineSink : public EventSink {
 public:
  void on_event(const Event& e) override {
    std::string line;
    append_event_line(&line, e);
    lines.push_back(std::move(line));
  }
  std::vector<std::string> lines;
};

std::vector<std::string> lines_of(const Network& g, const Scenario& s, const Config& c) {
  LineSink sink;
  simulate(g, s, c, &sink);
  return sink.lines;
}

Config with(int id, const Mechanisms& m) {
  Config c = config_by_id(id);
  c.mechanisms = m;
  return c;
}

Scenario loop_scenario() {
  Scenario s;
  s.vehicles = {{kLoopS, kLoopD, 0.0}};
  s.obstacles = {{kLoopA}, {kLoopB}};
  return s;
}

// Draws on the default network, the paper's scenario with `set` applied.
class MechanismsOnDefaultNetwork : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { network_ = new Network(generate_network()); }
  static void TearDownTestSuite() { delete network_; }
  static Scenario draw(const ScenarioSettings& settings, int trial) {
    Scenario s;
    EXPECT_TRUE(generate_scenario(*network_, settings.spec,
                                  cell_seed(settings.seed, settings.spec, trial), &s)
                    .ok());
    return s;
  }
  static ScenarioSettings settings(const std::vector<std::string>& assignments) {
    ScenarioSettings s;
    for (const std::string& a : assignments) {
      EXPECT_TRUE(apply_scenario_assignment(&s, a).ok()) << a;
    }
    return s;
  }
  static Network* network_;
};
Network* MechanismsOnDefaultNetwork::network_ = nullptr;

TEST(Memory, CapacityOneIsConfig4OnTheLoopNetwork) {
  const Network g = testing::loop_network();
  Mechanisms k1;
  k1.memory.capacity = 1;
  EXPECT_EQ(lines_of(g, loop_scenario(), with(6, k1)), lines_of(g, loop_scenario(), with(4, {})));
}

TEST(Memory, CapacityTwoEscapesTheLoopLikeConfig6) {
  const Network g = testing::loop_network();
  Mechanisms k2;
  k2.memory.capacity = 2;
  const RunMetrics m = simulate(g, loop_scenario(), with(6, k2));
  EXPECT_DOUBLE_EQ(m.vehicles[0].travel_s, 40.0);  // as Config 6 (engine_test)
  EXPECT_EQ(m.vehicles[0].repeat_encounters, 0);
}

TEST(Memory, ExpiryForgetsAnEntryDeltaAfterItWasLearned) {
  // Blocked at A at 4 s (Config 6): A lapses at 4 + 5 = 9 s, while the vehicle still waits there.
  const Network g = testing::loop_network();
  Mechanisms m;
  m.memory.policy = MemoryPolicy::kExpiry;
  m.memory.delta_s = 5.0;
  RecordingSink sink;
  simulate(g, loop_scenario(), with(6, m), &sink);
  const auto forgets = sink.of(EventType::kForget, 0);
  ASSERT_FALSE(forgets.empty());
  EXPECT_EQ(forgets[0]->event.node, kLoopA);
  EXPECT_DOUBLE_EQ(forgets[0]->event.t, 9.0);
  EXPECT_EQ(forgets[0]->event.forget_reason, ForgetReason::kExpired);
}

TEST(Memory, ExpiryWithAHugeDeltaIsPersistent) {
  const Network g = testing::loop_network();
  Mechanisms m;
  m.memory.policy = MemoryPolicy::kExpiry;
  m.memory.delta_s = 1e9;
  EXPECT_EQ(lines_of(g, loop_scenario(), with(6, m)), lines_of(g, loop_scenario(), with(6, {})));
}

TEST(HoldDown, OwnObstacleStaysExcludedForAMemorylessVehicle) {
  // Config 4 with hold-down 100 s: blocked at A, then at B; A is still held, so the second
  // reroute excludes both and goes through C, as Config 6 does.
  const Network g = testing::loop_network();
  Mechanisms m;
  m.hold_down_s = 100.0;
  RecordingSink sink;
  const RunMetrics r = simulate(g, loop_scenario(), with(4, m), &sink);
  EXPECT_DOUBLE_EQ(r.vehicles[0].travel_s, 40.0);
  EXPECT_EQ(r.vehicles[0].repeat_encounters, 0);
  const auto reroutes = sink.of(EventType::kReroute, 0);
  ASSERT_EQ(reroutes.size(), 2u);
  EXPECT_EQ(reroutes[1]->excluded, (std::vector<int>{kLoopA, kLoopB}));
  EXPECT_EQ(reroutes[1]->route, (std::vector<int>{kLoopP, kLoopC, kLoopD}));
}

TEST(PartialBlockage, APartialObstacleDelaysSeverityTimesClearance) {
  // Config 2 (no rerouting): blocked at A at 4 s, severity 0.5 holds it 5 s, then A->D.
  const Network g = testing::loop_network();
  Scenario s;
  s.vehicles = {{kLoopS, kLoopD, 0.0}};
  ObstacleSpec o;
  o.node = kLoopA;
  o.severity = 0.5;
  s.obstacles = {o};
  RecordingSink sink;
  const RunMetrics r = simulate(g, s, config_by_id(2), &sink);
  EXPECT_DOUBLE_EQ(r.vehicles[0].wait_s, 5.0);
  EXPECT_DOUBLE_EQ(r.vehicles[0].travel_s, 11.0);
  const auto unblocked = sink.of(EventType::kUnblocked, 0);
  ASSERT_EQ(unblocked.size(), 1u);
  EXPECT_EQ(unblocked[0]->event.unblock_reason, UnblockReason::kPassed);
}

TEST(Communication, AnOutOfRangeReceiverLosesTheMessage) {
  // Two vehicles on the loop network; the second departs at 20 s from S (30 m from A),
  // the first is blocked at A at 4 s: with range 5 m the second never hears of it.
  const Network g = testing::loop_network();
  Scenario s;
  s.vehicles = {{kLoopS, kLoopD, 0.0}, {kLoopS, kLoopD, 20.0}};
  s.obstacles = {{kLoopA}};
  Mechanisms m;
  m.comm.range_m = 5.0;
  RecordingSink sink;
  const RunMetrics r = simulate(g, s, with(6, m), &sink);
  const auto lost = sink.of(EventType::kLost, 1);
  ASSERT_EQ(lost.size(), 1u);
  EXPECT_EQ(lost[0]->event.lost_reason, LostReason::kRange);
  EXPECT_TRUE(sink.of(EventType::kReceive, 1).empty());
  EXPECT_EQ(r.vehicles[1].encounters, 1);  // it meets A itself
}

TEST(Communication, LatencyDelaysTheReceive) {
  const Network g = testing::loop_network();
  Scenario s;
  s.vehicles = {{kLoopS, kLoopD, 0.0}, {kLoopS, kLoopD, 1.0}};
  s.obstacles = {{kLoopA}};
  Mechanisms m;
  m.comm.latency_s = 1.5;
  RecordingSink sink;
  simulate(g, s, with(6, m), &sink);
  const auto receives = sink.of(EventType::kReceive, 1);
  ASSERT_EQ(receives.size(), 1u);
  EXPECT_DOUBLE_EQ(receives[0]->event.t, 4.0 + 1.5);
}

TEST(Trust, AFalseReportIsBelievedByAcceptAllAndHeldByConsensus) {
  // Vehicle 1 (an attacker, waiting at S until 50 s) reports A at 0 s although nothing is
  // there: vehicle 0 avoids A under accept-all, and not under consensus 2.
  const Network g = testing::loop_network();
  Scenario s;
  s.vehicles = {{kLoopS, kLoopD, 0.0}, {kLoopS, kLoopD, 50.0}};
  s.vehicles[1].attacker = true;
  s.false_reports = {{1, kLoopA, 0.0}};
  const RunMetrics believed = simulate(g, s, with(6, {}));
  EXPECT_EQ(believed.vehicles[0].false_avoidances, 1);
  EXPECT_DOUBLE_EQ(believed.vehicles[0].travel_s, 2.0 + 6.0);  // S->P->B->D
  Mechanisms consensus;
  consensus.trust.defence = TrustDefence::kConsensus;
  consensus.trust.consensus = 2;
  RecordingSink sink;
  const RunMetrics held = simulate(g, s, with(6, consensus), &sink);
  EXPECT_EQ(held.vehicles[0].false_avoidances, 0);
  EXPECT_DOUBLE_EQ(held.vehicles[0].travel_s, 6.0);  // S->P->A->D
  const auto rejects = sink.of(EventType::kReject, 0);
  ASSERT_EQ(rejects.size(), 1u);
  EXPECT_EQ(rejects[0]->event.reject_reason, RejectReason::kConsensus);
}

TEST(Trust, PlausibilityRefutesAnOpenNodeAndReputationThenDistrustsTheLiar) {
  // A line 0-1-2-3-4 (2 s an arc): vehicle 0 cannot avoid node 2, which the attacker (vehicle
  // 1, departing late) falsely reports at 0 s. It arrives there at 4 s, finds it open, forgets
  // it and says so; the attacker's second report (node 3 at 5 s) is then believed under
  // plausibility (and refuted in turn at 6 s) and rejected under reputation.
  const Network g = testing::two_way_network({{0, 0}, {10, 0}, {20, 0}, {30, 0}, {40, 0}},
                                             {{0, 1, 2.0}, {1, 2, 2.0}, {2, 3, 2.0}, {3, 4, 2.0}});
  Scenario s;
  s.vehicles = {{0, 4, 0.0}, {0, 4, 50.0}};
  s.vehicles[1].attacker = true;
  s.false_reports = {{1, 2, 0.0}, {1, 3, 5.0}};
  for (TrustDefence defence : {TrustDefence::kPlausibility, TrustDefence::kReputation}) {
    SCOPED_TRACE(trust_defence_name(defence));
    Mechanisms m;
    m.trust.defence = defence;
    RecordingSink sink;
    const RunMetrics r = simulate(g, s, with(6, m), &sink);
    EXPECT_DOUBLE_EQ(r.vehicles[0].travel_s, 8.0);
    const bool reputation = defence == TrustDefence::kReputation;
    const auto forgets = sink.of(EventType::kForget, 0);
    ASSERT_EQ(forgets.size(), reputation ? 1u : 2u);
    EXPECT_EQ(forgets[0]->event.node, 2);
    EXPECT_DOUBLE_EQ(forgets[0]->event.t, 4.0);
    EXPECT_EQ(forgets[0]->event.forget_reason, ForgetReason::kRefuted);
    const auto refutes = sink.of(EventType::kRefute, 0);
    ASSERT_EQ(refutes.size(), forgets.size());
    EXPECT_EQ(refutes[0]->event.node, 2);
    const auto rejects = sink.of(EventType::kReject, 0);
    if (reputation) {
      ASSERT_EQ(rejects.size(), 1u);
      EXPECT_EQ(rejects[0]->event.node, 3);
      EXPECT_EQ(rejects[0]->event.reject_reason, RejectReason::kReputation);
      EXPECT_EQ(r.vehicles[0].false_avoidances, 1);
    } else {
      EXPECT_TRUE(rejects.empty());
      EXPECT_EQ(forgets[1]->event.node, 3);
      EXPECT_DOUBLE_EQ(forgets[1]->event.t, 6.0);
      EXPECT_EQ(r.vehicles[0].false_avoidances, 2);
    }
  }
}

// The identities, event line for event line, on paper-sized draws.
TEST_F(MechanismsOnDefaultNetwork, NeutralSettingsPlayThePaperEventForEvent) {
  const ScenarioSettings paper;
  const std::vector<std::vector<std::string>> neutral = {
      {"memory.policy=expiry", "memory.delta_s=1e9"},  // expiry infinite == persistent
      {"comm.range_m=1e9"},                            // range (as good as) infinite
      {"comm.latency_s=0", "comm.loss=0"},
      {"trust.defence=consensus", "trust.consensus=1"},  // consensus 1 == accept-all
      {"trust.attackers=0"},
      {"adoption.p=1", "adoption.fallback=3"},
  };
  for (int trial = 0; trial < 3; ++trial) {
    const Scenario base = draw(paper, trial);
    for (const auto& set : neutral) {
      const ScenarioSettings s = settings(set);
      const Scenario drawn = draw(s, trial);
      for (int id : {4, 6}) {
        SCOPED_TRACE(set[0] + " trial " + std::to_string(trial) + " config " + std::to_string(id));
        EXPECT_EQ(lines_of(*network_, drawn, s.config(id)),
                  lines_of(*network_, base, paper.config(id)));
      }
    }
  }
}

TEST_F(MechanismsOnDefaultNetwork, CapacityOneIsConfig4AndUnboundedIsConfig6) {
  const ScenarioSettings paper;
  const ScenarioSettings k1 = settings({"memory.capacity=1"});
  const ScenarioSettings big = settings({"memory.capacity=1000000"});
  for (int trial = 0; trial < 3; ++trial) {
    const Scenario s = draw(paper, trial);
    EXPECT_EQ(lines_of(*network_, s, k1.config(6)), lines_of(*network_, s, paper.config(4)));
    EXPECT_EQ(lines_of(*network_, s, big.config(6)), lines_of(*network_, s, paper.config(6)));
  }
}

TEST_F(MechanismsOnDefaultNetwork, AdoptionZeroIsTheFallbackAndOneIsTheChosenConfig) {
  const ScenarioSettings paper;
  for (int fallback : {2, 4}) {
    const ScenarioSettings p0 =
        settings({"adoption.p=0", "adoption.fallback=" + std::to_string(fallback)});
    for (int trial = 0; trial < 3; ++trial) {
      EXPECT_EQ(lines_of(*network_, draw(p0, trial), p0.config(6)),
                lines_of(*network_, draw(paper, trial), paper.config(fallback)));
    }
  }
}

TEST_F(MechanismsOnDefaultNetwork, AdoptionDrawsAreCoupled) {
  // u_i < p: the adopters at p = 0.3 are among those at p = 0.6.
  const Scenario low = draw(settings({"adoption.p=0.3"}), 0);
  const Scenario high = draw(settings({"adoption.p=0.6"}), 0);
  int adopters_low = 0, adopters_high = 0;
  for (size_t i = 0; i < low.vehicles.size(); ++i) {
    if (low.vehicles[i].config == 0) {
      ++adopters_low;
      EXPECT_EQ(high.vehicles[i].config, 0) << i;
    }
    if (high.vehicles[i].config == 0) ++adopters_high;
  }
  EXPECT_GT(adopters_high, adopters_low);
}

TEST_F(MechanismsOnDefaultNetwork, EveryMechanismChangesTheRunAndRepeatsItself) {
  // (configuration, settings): hold-down matters without memory (Config 6 already excludes
  // its own obstacles).
  const std::vector<std::pair<int, std::vector<std::string>>> on = {
      {6,
       {"memory.policy=confirmation", "memory.delta_s=20", "obstacle_windows.duration=fixed",
        "obstacle_windows.duration_s=30"}},
      {6, {"memory.policy=soft", "memory.delta_s=40"}},
      {4, {"hold_down.duration_s=30"}},
      {6, {"blockage.partial_fraction=0.5"}},
      {6, {"comm.range_m=300", "comm.latency_s=0.5", "comm.loss=0.2", "comm.relay=true"}},
      {6, {"trust.attackers=0.2", "trust.defence=reputation"}},
      {6, {"trust.attackers=0.2", "trust.defence=plausibility"}},
  };
  const ScenarioSettings paper;
  for (const auto& [id, set] : on) {
    SCOPED_TRACE(set[0]);
    const ScenarioSettings s = settings(set);
    const Scenario drawn = draw(s, 1);
    const std::vector<std::string> first = lines_of(*network_, drawn, s.config(id));
    EXPECT_EQ(first, lines_of(*network_, drawn, s.config(id)));
    EXPECT_NE(first, lines_of(*network_, draw(paper, 1), paper.config(id)));
  }
}

}  // namespace
}  // namespace loopscope
