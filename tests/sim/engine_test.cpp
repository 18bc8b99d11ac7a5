#include "sim/engine.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <map>
#include <set>
#include <span>
#include <string>
#include <vector>

#include "sim/io/grid_generator.h"
#include "sim/io/network_generator.h"
#include "sim/router.h"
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

Network square_grid(int side) {
  GridGeneratorOptions grid;
  grid.columns = grid.rows = side;
  return generate_grid_network(grid);
}

// Random trips leaving over 600 s, so that many leave after the first reports.
Status random_trips(const Network& g, int vehicles, int obstacles, uint64_t seed, Scenario* out) {
  ScenarioSpec spec;
  spec.vehicles = vehicles;
  spec.obstacles = obstacles;
  spec.pattern = Pattern::kRandom;
  spec.max_depart_s = 600;
  return generate_scenario(g, spec, seed, out);
}

Scenario loop_scenario() {
  Scenario s;
  s.vehicles = {{kLoopS, kLoopD, 0.0}};
  s.obstacles = {{kLoopA}, {kLoopB}};
  return s;
}

std::vector<int> blocked_nodes(const RecordingSink& sink, int vehicle) {
  std::vector<int> out;
  for (const auto* r : sink.of(EventType::kBlocked, vehicle)) out.push_back(r->event.node);
  return out;
}

TEST(Engine, Config4VehicleLoopsBetweenTwoObstaclesAndConfig6DoesNot) {
  const Network g = testing::loop_network();
  const Scenario s = loop_scenario();

  RecordingSink loop_events;
  const RunMetrics c4 = simulate(g, s, config_by_id(4), &loop_events);
  const RunMetrics c2 = simulate(g, s, config_by_id(2));
  RecordingSink omm_events;
  const RunMetrics c6 = simulate(g, s, config_by_id(6), &omm_events);

  // Config 4: A, B, A, B, ... every reroute excludes only the node it is blocked at.
  const VehicleMetrics& v4 = c4.vehicles[0];
  EXPECT_GE(v4.repeat_encounters, 2);
  EXPECT_GE(v4.backtracks, 4);
  EXPECT_GT(v4.travel_s, 3 * c2.vehicles[0].travel_s);
  const std::vector<int> seq = blocked_nodes(loop_events, 0);
  ASSERT_GE(seq.size(), 4u);
  for (size_t k = 0; k < seq.size(); ++k) EXPECT_EQ(seq[k], k % 2 == 0 ? kLoopA : kLoopB) << k;
  for (const auto* r : loop_events.of(EventType::kReroute, 0)) {
    EXPECT_EQ(r->event.reroute_reason, RerouteReason::kSelf);
    EXPECT_EQ(r->event.node, kLoopP);
    ASSERT_EQ(r->excluded.size(), 1u);  // forgets every earlier obstacle
  }

  // Config 6: blocked at A, then at B, then memory {A, B} sends it through C.
  const VehicleMetrics& v6 = c6.vehicles[0];
  EXPECT_TRUE(v6.finished);
  EXPECT_EQ(v6.repeat_encounters, 0);
  EXPECT_EQ(blocked_nodes(omm_events, 0), (std::vector<int>{kLoopA, kLoopB}));
  const auto reroutes = omm_events.of(EventType::kReroute, 0);
  ASSERT_EQ(reroutes.size(), 2u);
  EXPECT_EQ(reroutes[1]->excluded, (std::vector<int>{kLoopA, kLoopB}));
  EXPECT_EQ(reroutes[1]->route, (std::vector<int>{kLoopP, kLoopC, kLoopD}));
  EXPECT_LT(v6.travel_s, v4.travel_s / 5);
  EXPECT_GE(c4.mean_repeat_encounters, 2.0);
  EXPECT_EQ(c6.mean_repeat_encounters, 0.0);
}

TEST(Engine, Config6TravelTimeIsExactlyTheSumOfItsLegs) {
  // S->P (2) ->A (2), blocked 8 s, back to P (2), P->B (3), blocked 8 s, back (3),
  // P->C->D (12): 2+2+8+2+3+8+3+12 = 40.
  const RunMetrics m = simulate(testing::loop_network(), loop_scenario(), config_by_id(6));
  EXPECT_DOUBLE_EQ(m.vehicles[0].travel_s, 40.0);
  EXPECT_DOUBLE_EQ(m.vehicles[0].wait_s, 16.0);
  EXPECT_EQ(m.vehicles[0].recalculations, 2);
  EXPECT_EQ(m.vehicles[0].backtracks, 2);
  EXPECT_EQ(m.vehicles[0].encounters, 2);
}

TEST(Engine, Config2WaitsExactlyTenSecondsPerEncounter) {
  RecordingSink sink;
  const RunMetrics m = simulate(testing::loop_network(), loop_scenario(), config_by_id(2), &sink);
  const VehicleMetrics& v = m.vehicles[0];
  EXPECT_EQ(v.encounters, 1);
  EXPECT_DOUBLE_EQ(v.wait_s, 10.0);
  EXPECT_DOUBLE_EQ(v.travel_s, 2 + 2 + 10 + 2);
  const auto blocked = sink.of(EventType::kBlocked);
  const auto unblocked = sink.of(EventType::kUnblocked);
  ASSERT_EQ(unblocked.size(), 1u);
  EXPECT_EQ(unblocked[0]->event.unblock_reason, UnblockReason::kWaited);
  EXPECT_DOUBLE_EQ(unblocked[0]->event.t - blocked[0]->event.t, 10.0);
  EXPECT_TRUE(sink.of(EventType::kReroute).empty());
  EXPECT_TRUE(sink.of(EventType::kBroadcast).empty());
}

TEST(Engine, SelfTriggerFiresEightSecondsAfterTheBlockingArrival) {
  RecordingSink sink;
  simulate(testing::loop_network(), loop_scenario(), config_by_id(4), &sink);
  const auto blocked = sink.of(EventType::kBlocked, 0);
  const auto reroutes = sink.of(EventType::kReroute, 0);
  const auto backtracks = sink.of(EventType::kBacktrack, 0);
  ASSERT_GE(reroutes.size(), 3u);
  ASSERT_EQ(backtracks.size(), reroutes.size());
  for (size_t k = 0; k < reroutes.size(); ++k) {
    EXPECT_DOUBLE_EQ(reroutes[k]->event.t - blocked[k]->event.t, 8.0);
    EXPECT_DOUBLE_EQ(backtracks[k]->event.t, reroutes[k]->event.t);
    EXPECT_EQ(backtracks[k]->event.to, kLoopP);
  }
  // The lines at the trigger's t are reroute, unblocked (rerouted), backtrack.
  for (size_t k = 0; k + 2 < sink.events.size(); ++k) {
    if (sink.events[k].event.type != EventType::kReroute) continue;
    EXPECT_EQ(sink.events[k + 1].event.type, EventType::kUnblocked);
    EXPECT_EQ(sink.events[k + 1].event.unblock_reason, UnblockReason::kRerouted);
    EXPECT_EQ(sink.events[k + 2].event.type, EventType::kBacktrack);
  }
}

TEST(Engine, BacktrackTakesTheTimeOfTheMovementThatBroughtItHereEvenOneWay) {
  // 0 -> 1 is one-way (5 s); 1 is an obstacle. Going back 1 -> 0 has no arc, yet the
  // backtrack takes 5 s, then 0 -> 2 -> 3 goes round.
  Network g("oneway", {{"a", 0, 0}, {"b", 1, 0}, {"c", 1, 1}, {"d", 2, 0}},
            {{0, 1, 5.0}, {1, 3, 1.0}, {0, 2, 4.0}, {2, 3, 4.0}});
  Scenario s;
  s.vehicles = {{0, 3, 0.0}};
  s.obstacles = {{1}};
  RecordingSink sink;
  const RunMetrics m = simulate(g, s, config_by_id(6), &sink);
  const auto back = sink.of(EventType::kBacktrack, 0);
  ASSERT_EQ(back.size(), 1u);
  EXPECT_DOUBLE_EQ(back[0]->event.arrive_s - back[0]->event.t, 5.0);
  EXPECT_DOUBLE_EQ(m.vehicles[0].travel_s, 5 + 8 + 5 + 8);
}

TEST(Engine, NoWayAroundKeepsRouteAndWaitsForClearance) {
  // A line S - A - D: Config 6's self trigger finds no route avoiding A.
  const Network g = testing::two_way_network({{0, 0}, {1, 0}, {2, 0}}, {{0, 1, 3.0}, {1, 2, 3.0}});
  Scenario s;
  s.vehicles = {{0, 2, 1.0}};
  s.obstacles = {{1}};
  RecordingSink sink;
  const RunMetrics m = simulate(g, s, config_by_id(6), &sink);
  const VehicleMetrics& v = m.vehicles[0];
  EXPECT_TRUE(v.finished);
  EXPECT_EQ(v.recalculations, 1);
  EXPECT_EQ(v.backtracks, 0);
  EXPECT_DOUBLE_EQ(v.wait_s, 10.0);
  EXPECT_DOUBLE_EQ(v.travel_s, 3 + 10 + 3);
  const auto reroutes = sink.of(EventType::kReroute, 0);
  ASSERT_EQ(reroutes.size(), 1u);
  EXPECT_FALSE(reroutes[0]->event.route_found);
  const auto unblocked = sink.of(EventType::kUnblocked, 0);
  ASSERT_EQ(unblocked.size(), 1u);
  EXPECT_EQ(unblocked[0]->event.unblock_reason, UnblockReason::kWaited);
  // It went on along its original route: the move after the wait is A -> D.
  const auto moves = sink.of(EventType::kMove, 0);
  EXPECT_EQ(moves.back()->event.from, 1);
  EXPECT_EQ(moves.back()->event.to, 2);
}

TEST(Engine, ObstacleWindowEndFreesBlockedVehiclesInIndexOrder) {
  const Network g = testing::two_way_network({{0, 0}, {1, 0}, {2, 0}}, {{0, 1, 1.0}, {1, 2, 1.0}});
  Scenario s;
  s.vehicles = {{0, 2, 0.5}, {0, 2, 0.0}};
  s.obstacles = {{1, 0.0, 4.0}};
  RecordingSink sink;
  const RunMetrics m = simulate(g, s, config_by_id(2), &sink);
  const auto unblocked = sink.of(EventType::kUnblocked);
  ASSERT_EQ(unblocked.size(), 2u);
  EXPECT_EQ(unblocked[0]->event.vehicle, 0);
  EXPECT_EQ(unblocked[1]->event.vehicle, 1);
  for (const auto* u : unblocked) {
    EXPECT_EQ(u->event.unblock_reason, UnblockReason::kCleared);
    EXPECT_DOUBLE_EQ(u->event.t, 4.0);
  }
  EXPECT_DOUBLE_EQ(m.vehicles[1].wait_s, 3.0);
  EXPECT_DOUBLE_EQ(m.vehicles[0].wait_s, 2.5);
  // A vehicle arriving after the window is not blocked.
  EXPECT_EQ(sink.of(EventType::kObstacleOff).size(), 1u);
}

TEST(Engine, DestinationOnAnObstacleFinishesAndSourceIsNotBlocked) {
  const Network g = testing::two_way_network({{0, 0}, {1, 0}}, {{0, 1, 2.0}});
  Scenario s;
  s.vehicles = {{0, 1, 0.0}};
  s.obstacles = {{1}, {0}};
  const RunMetrics m = simulate(g, s, config_by_id(6));
  EXPECT_TRUE(m.vehicles[0].finished);
  EXPECT_EQ(m.vehicles[0].encounters, 0);
  EXPECT_DOUBLE_EQ(m.vehicles[0].travel_s, 2.0);
}

TEST(Engine, MessagesAreDeliveredAndRerouteVehiclesWhoseRouteCrossesTheObstacle) {
  // Vehicle 0 leaves first and is blocked at A; vehicle 1, still on its way from S to P,
  // hears it and (Config 5, memory) reroutes from its decision node P around A.
  const Network g = testing::loop_network();
  Scenario s;
  s.vehicles = {{kLoopS, kLoopD, 0.0}, {kLoopS, kLoopD, 3.0}, {kLoopS, kLoopD, 20.0}};
  s.obstacles = {{kLoopA}};
  RecordingSink sink;
  const RunMetrics m = simulate(g, s, config_by_id(5), &sink);
  EXPECT_EQ(m.messages, 1);
  EXPECT_EQ(m.message_bytes, 16);
  const auto receives = sink.of(EventType::kReceive);
  ASSERT_EQ(receives.size(), 2u);  // every other unfinished vehicle, not yet departed included
  EXPECT_EQ(receives[0]->event.vehicle, 1);
  EXPECT_EQ(receives[1]->event.vehicle, 2);
  const auto reroutes = sink.of(EventType::kReroute, 1);
  ASSERT_EQ(reroutes.size(), 1u);
  EXPECT_EQ(reroutes[0]->event.reroute_reason, RerouteReason::kMessage);
  EXPECT_EQ(reroutes[0]->event.node, kLoopP);
  EXPECT_EQ(reroutes[0]->route, (std::vector<int>{kLoopP, kLoopB, kLoopD}));
  EXPECT_EQ(m.vehicles[1].encounters, 0);
  // Vehicle 2 had not departed: it only stored A, and its first plan avoids it.
  EXPECT_EQ(m.vehicles[2].recalculations, 0);
  EXPECT_EQ(sink.of(EventType::kDepart, 2)[0]->route,
            (std::vector<int>{kLoopS, kLoopP, kLoopB, kLoopD}));
  EXPECT_EQ(m.vehicles[2].encounters, 0);
}

TEST(Engine, Config3ReceivesButForgetsSoNotDepartedVehiclesStillMeetTheObstacle) {
  const Network g = testing::loop_network();
  Scenario s;
  s.vehicles = {{kLoopS, kLoopD, 0.0}, {kLoopS, kLoopD, 20.0}};
  s.obstacles = {{kLoopA}};
  RecordingSink sink;
  const RunMetrics m = simulate(g, s, config_by_id(3), &sink);
  EXPECT_EQ(m.vehicles[1].encounters, 1);  // no memory: the first plan goes through A
  EXPECT_EQ(m.vehicles[1].recalculations, 0);
}

// Properties over many generated scenarios on the default network.
class EngineOnDefaultNetwork : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { network_ = new Network(generate_network()); }
  static void TearDownTestSuite() { delete network_; }
  static Scenario draw(int vehicles, int obstacles, Pattern pattern, uint64_t seed) {
    ScenarioSpec spec;
    spec.vehicles = vehicles;
    spec.obstacles = obstacles;
    spec.pattern = pattern;
    Scenario s;
    EXPECT_TRUE(generate_scenario(*network_, spec, seed, &s).ok());
    return s;
  }
  static Network* network_;
};
Network* EngineOnDefaultNetwork::network_ = nullptr;

TEST_F(EngineOnDefaultNetwork, RulesHoldForEveryConfigurationOnManyDraws) {
  int self_reroutes = 0, message_reroutes = 0, broadcasts = 0;
  for (uint64_t seed = 1; seed <= 12; ++seed) {
    const Pattern pattern = seed % 2 ? Pattern::kLeftRight : Pattern::kRandom;
    const Scenario s = draw(35, 20, pattern, seed);
    for (int id = 1; id <= 6; ++id) {
      const Config c = config_by_id(id);
      RecordingSink sink;
      const RunMetrics m = simulate(*network_, s, c, &sink);
      SCOPED_TRACE("seed " + std::to_string(seed) + " config " + std::to_string(id));
      const auto reroutes = sink.of(EventType::kReroute);
      if (id <= 2) {
        EXPECT_TRUE(reroutes.empty());
      }
      if (id == 1) {
        EXPECT_TRUE(sink.of(EventType::kBlocked).empty());
      }
      for (const auto* r : reroutes) {
        const int vehicle = r->event.vehicle;
        if (!c.self_reroute) {
          EXPECT_EQ(r->event.reroute_reason, RerouteReason::kMessage);
        }
        (r->event.reroute_reason == RerouteReason::kSelf ? self_reroutes : message_reroutes)++;
        // Start and destination are never excluded; excluded is ascending.
        EXPECT_FALSE(std::count(r->excluded.begin(), r->excluded.end(), r->event.node));
        EXPECT_FALSE(
            std::count(r->excluded.begin(), r->excluded.end(), s.vehicles[vehicle].destination));
        EXPECT_TRUE(std::is_sorted(r->excluded.begin(), r->excluded.end()));
        if (!c.memory) {
          EXPECT_LE(r->excluded.size(), 1u);
        }
      }
      if (!c.self_reroute) {
        EXPECT_TRUE(sink.of(EventType::kBacktrack).empty());
      }
      // One broadcast per obstacle, by the first vehicle blocked there.
      std::set<int> broadcast_nodes;
      for (const auto* b : sink.of(EventType::kBroadcast)) {
        EXPECT_TRUE(broadcast_nodes.insert(b->event.node).second);
      }
      std::set<int> blocked_nodes;
      for (const auto* b : sink.of(EventType::kBlocked)) blocked_nodes.insert(b->event.node);
      if (c.comm) {
        EXPECT_EQ(broadcast_nodes, blocked_nodes);
      } else {
        EXPECT_TRUE(broadcast_nodes.empty());
      }
      EXPECT_EQ(m.messages, static_cast<int>(broadcast_nodes.size()));
      broadcasts += m.messages;
      // Config 2's waits are exactly 10 s a spell unless the run ended first.
      if (id == 2) {
        for (size_t v = 0; v < m.vehicles.size(); ++v) {
          if (m.vehicles[v].finished) {
            EXPECT_DOUBLE_EQ(m.vehicles[v].wait_s, 10.0 * m.vehicles[v].encounters);
          }
        }
      }
      // Events are in time order and within the horizon.
      for (size_t k = 1; k < sink.events.size(); ++k) {
        EXPECT_LE(sink.events[k - 1].event.t, sink.events[k].event.t);
      }
      EXPECT_LE(m.end_s, c.horizon_s);
    }
  }
  // The draws must exercise the rules, or the loop above checks nothing.
  EXPECT_GT(self_reroutes, 50);
  EXPECT_GT(message_reroutes, 50);
  EXPECT_GT(broadcasts, 50);
}

TEST_F(EngineOnDefaultNetwork, SameInputsGiveSameMetricsAndEngineReuseIsClean) {
  const Scenario s = draw(55, 20, Pattern::kLeftRight, 7);
  Engine engine(*network_);
  const RunMetrics first = engine.run(s, config_by_id(4));
  engine.run(draw(15, 6, Pattern::kRandom, 3), config_by_id(6));  // something else between
  const RunMetrics again = engine.run(s, config_by_id(4));
  ASSERT_EQ(first.vehicles.size(), again.vehicles.size());
  for (size_t v = 0; v < first.vehicles.size(); ++v) {
    EXPECT_EQ(first.vehicles[v].travel_s, again.vehicles[v].travel_s);
    EXPECT_EQ(first.vehicles[v].recalculations, again.vehicles[v].recalculations);
  }
  EXPECT_EQ(first.end_s, again.end_s);
}

TEST_F(EngineOnDefaultNetwork, MemoryReducesLoopsOnThePaperScenario) {
  // Not a paper number: the direct count of loops must drop with OMM on average.
  double repeats4 = 0, repeats6 = 0;
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    const Scenario s = draw(55, 20, Pattern::kLeftRight, seed);
    repeats4 += simulate(*network_, s, config_by_id(4)).mean_repeat_encounters;
    repeats6 += simulate(*network_, s, config_by_id(6)).mean_repeat_encounters;
  }
  EXPECT_GT(repeats4, 0.0);
  EXPECT_LT(repeats6, repeats4);
}

TEST(Engine, ACityRunGivesTheSameEventsOnAnyNumberOfRouteThreads) {
  // 2,500 nodes: the engine plans with landmarks and trees, learns reports in batches and
  // plans a report's recalculations, the next 256 departures' first plans (those leaving
  // after reports with what they would avoid now) and the free-flow times at the end ahead
  // on the route threads.
  const Network g = square_grid(50);
  Scenario s;
  ASSERT_TRUE(random_trips(g, 400, 150, 5, &s).ok());
  Engine one(g, 1), three(g, 3);
  int reroutes = 0, late_departures = 0;
  for (int id : {4, 6}) {
    Config c = config_by_id(id);
    c.horizon_s = 3000;
    RecordingSink a, b;
    const RunMetrics ma = one.run(s, c, &a);
    const RunMetrics mb = three.run(s, c, &b);
    ASSERT_EQ(a.events.size(), b.events.size()) << "config " << id;
    for (size_t k = 0; k < a.events.size(); ++k) {
      const Event &x = a.events[k].event, &y = b.events[k].event;
      ASSERT_EQ(x.type, y.type) << k;
      ASSERT_EQ(x.t, y.t) << k;
      ASSERT_EQ(x.vehicle, y.vehicle) << k;
      ASSERT_EQ(x.node, y.node) << k;
      ASSERT_EQ(a.events[k].route, b.events[k].route) << k;
      ASSERT_EQ(a.events[k].excluded, b.events[k].excluded) << k;
    }
    EXPECT_EQ(ma.mean_travel_s, mb.mean_travel_s);
    // Detours need each vehicle's free-flow time, which the end of a run finds ahead on the
    // route threads for those whose first plan avoided something.
    ASSERT_EQ(ma.vehicles.size(), mb.vehicles.size());
    for (size_t v = 0; v < ma.vehicles.size(); ++v) {
      ASSERT_EQ(ma.vehicles[v].detour_s, mb.vehicles[v].detour_s) << "vehicle " << v;
    }
    reroutes += static_cast<int>(a.of(EventType::kReroute).size());
    if (id == 6) {  // departures that avoid what they heard: planned ahead with exclusions
      double first_report = -1;
      for (const auto& r : a.events) {
        if (first_report < 0 && r.event.type == EventType::kBroadcast) first_report = r.event.t;
        if (first_report >= 0 && r.event.type == EventType::kDepart) ++late_departures;
      }
    }
  }
  EXPECT_GT(reroutes, 100) << "too few recalculations to prove much";
  EXPECT_GT(late_departures, 100) << "too few departures after a report to prove much";
}

TEST(Engine, AFirstPlanIsTheRouterAnswerAvoidingWhatTheVehicleHeardBeforeLeaving) {
  // A vehicle that remembers plans its first route from its free-flow route when that passes
  // nothing it heard of, and asks again only when it does: either way the plan must be plain
  // Dijkstra's answer with those nodes excluded (Config 6 hears every report, even before it
  // leaves; the receive lines say which). On 1 and 2 route threads (planned ahead or not).
  const Network g = square_grid(40);
  Scenario s;
  ASSERT_TRUE(random_trips(g, 300, 120, 11, &s).ok());
  Config c = config_by_id(6);
  c.horizon_s = 3000;
  Router dijkstra(g);  // no landmarks: the reference
  for (int threads : {1, 2}) {
    Engine engine(g, threads);
    RecordingSink sink;
    engine.run(s, c, &sink);
    std::map<int, std::set<int>> heard;  // by vehicle
    int free_route_kept = 0, asked_again = 0;
    std::vector<int> expected, free_route;
    for (const testing::RecordedEvent& r : sink.events) {
      const Event& e = r.event;
      if (e.type == EventType::kReceive) heard[e.vehicle].insert(e.node);
      if (e.type != EventType::kDepart) continue;
      const int source = r.route.front(), destination = r.route.back();
      std::vector<int> excluded;
      for (int node : heard[e.vehicle]) {
        if (node != source && node != destination) excluded.push_back(node);
      }
      ASSERT_TRUE(dijkstra.shortest_path(source, destination, excluded, &expected));
      EXPECT_EQ(r.route, expected) << "vehicle " << e.vehicle << " on " << threads << " threads";
      if (excluded.empty()) continue;
      ASSERT_TRUE(dijkstra.shortest_path(source, destination, {}, &free_route));
      ++(free_route == expected ? free_route_kept : asked_again);
    }
    // Both ways of finding a first plan were taken often enough to prove something.
    EXPECT_GT(free_route_kept, 20);
    EXPECT_GT(asked_again, 20);
  }
}

// Every field of every event as text (doubles in hex: exact), so two runs compare whole.
class EventText : public EventSink {
 public:
  void on_event(const Event& e) override {
    if (e.type == EventType::kReroute) ++reroutes;
    char head[256];
    std::snprintf(head, sizeof head, "%d %a %d %d %d %d %a %d %d %d %d %d %d %d |",
                  static_cast<int>(e.type), e.t, e.vehicle, e.node, e.from, e.to, e.arrive_s,
                  e.sender, static_cast<int>(e.reroute_reason), static_cast<int>(e.unblock_reason),
                  static_cast<int>(e.forget_reason), static_cast<int>(e.lost_reason),
                  static_cast<int>(e.reject_reason), e.route_found ? 1 : 0);
    text += head;
    for (int n : e.route) text += " " + std::to_string(n);
    text += " |";
    for (int n : e.excluded) text += " " + std::to_string(n);
    text += " |";
    for (int n : e.penalized) text += " " + std::to_string(n);
    text += "\n";
  }
  std::string text;
  int reroutes = 0;
};

TEST(Engine, SharedBroadcastMemoryPlaysTheRunOfAMemoryPerVehicle) {
  // A city grid with obstacle windows, partial obstacles, a second window at some nodes (the
  // same node reported again, later, with another severity: refreshes) and mixed adoption
  // (vehicles that remember without talking, or talk without remembering).
  GridGeneratorOptions grid;
  grid.columns = grid.rows = 30;
  const Network g = generate_grid_network(grid);
  ScenarioSpec spec;
  spec.vehicles = 300;
  spec.obstacles = 60;
  spec.pattern = Pattern::kRandom;
  spec.max_depart_s = 200;
  spec.windows.appear_max_s = 100;
  spec.windows.duration = WindowDuration::kFixed;
  spec.windows.duration_s = 120;
  spec.partial_fraction = 0.3;
  Scenario s;
  ASSERT_TRUE(generate_scenario(g, spec, 3, &s).ok());
  const size_t first_windows = s.obstacles.size();
  for (size_t k = 0; k < first_windows; k += 2) {
    ObstacleSpec again = s.obstacles[k];
    again.appear_s = again.clear_s + 1;
    again.clear_s = std::numeric_limits<double>::infinity();
    again.severity = again.severity < 1.0 ? 1.0 : 0.25;
    s.obstacles.push_back(again);
  }
  Scenario mixed = s;
  for (size_t i = 0; i < mixed.vehicles.size(); ++i)
    mixed.vehicles[i].config = 2 + static_cast<int>(i % 5);
  const std::vector<double> samples = {50, 150, 400, 1e9};
  for (const Scenario* run : {&s, &mixed}) {
    for (int id : {5, 6}) {
      Config c = config_by_id(id);
      c.horizon_s = 3000;
      std::string memories[2];
      EventText events[2];
      RunMetrics metrics[2];
      for (int shared = 0; shared < 2; ++shared) {
        Engine engine(g);
        engine.share_broadcast_memory(shared == 1);
        metrics[shared] = engine.run(*run, c, &events[shared], samples,
                                     [&](double, std::span<const VehicleSnapshot> vehicles) {
                                       for (const VehicleSnapshot& v : vehicles) {
                                         for (int n : v.memory) {
                                           memories[shared] += std::to_string(n) + " ";
                                         }
                                         memories[shared] += "\n";
                                       }
                                     });
      }
      EXPECT_EQ(events[0].text, events[1].text) << "config " << id;
      EXPECT_EQ(memories[0], memories[1]) << "config " << id;
      EXPECT_EQ(metrics[0].mean_travel_s, metrics[1].mean_travel_s);
      EXPECT_EQ(metrics[0].messages, metrics[1].messages);
      EXPECT_GT(metrics[0].messages, 40) << "too few reports to prove much";
      EXPECT_GT(events[0].reroutes, 20) << "too few recalculations to prove much";
    }
  }
}

}  // namespace
}  // namespace loopscope
