#include "sim/scenario.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "sim/components.h"
#include "sim/io/network_files.h"
#include "sim/io/network_generator.h"
#include "sim/landmarks.h"
#include "sim/route_cache.h"
#include "sim/router.h"

namespace loopscope {
namespace {

// A 4 x 4 grid of through nodes, both ways, with zones 16 and 17 joined to two corners, and a
// demand of 30 from zone 16 to zone 17 and 10 back.
Network zoned_grid() {
  std::vector<Node> nodes;
  std::vector<Arc> arcs;
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 4; ++x)
      nodes.push_back({"n" + std::to_string(nodes.size()), 100.0 * x, 100.0 * y});
  }
  const auto both = [&](int a, int b) {
    arcs.push_back({a, b, 10});
    arcs.push_back({b, a, 10});
  };
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 4; ++x) {
      if (x < 3) both(4 * y + x, 4 * y + x + 1);
      if (y < 3) both(4 * y + x, 4 * (y + 1) + x);
    }
  }
  nodes.push_back({"z1", -50, 0});
  nodes.push_back({"z2", 350, 300});
  both(16, 0);
  both(17, 15);
  NetworkExtras extras;
  extras.no_through.assign(18, 0);
  extras.no_through[16] = extras.no_through[17] = 1;
  extras.demand = {{16, 17, 30.0}, {17, 16, 10.0}};
  return Network("zoned", nodes, arcs, extras);
}

ScenarioSpec od_spec(int vehicles, int obstacles) {
  ScenarioSpec spec;
  spec.vehicles = vehicles;
  spec.obstacles = obstacles;
  spec.pattern = Pattern::kOd;
  return spec;
}

TEST(Scenario, PatternNamesRoundTrip) {
  for (Pattern p : {Pattern::kLeftRight, Pattern::kRandom, Pattern::kOd}) {
    Pattern back = Pattern::kLeftRight;
    ASSERT_TRUE(parse_pattern(pattern_name(p), &back));
    EXPECT_EQ(back, p);
  }
  Pattern p;
  EXPECT_FALSE(parse_pattern("diagonal", &p));
}

TEST(Scenario, OdDrawsTripsFromTheDemandInProportion) {
  const Network g = zoned_grid();
  Scenario a, b;
  ASSERT_TRUE(generate_scenario(g, od_spec(2000, 5), 11, &a).ok());
  ASSERT_TRUE(generate_scenario(g, od_spec(2000, 5), 11, &b).ok());
  int forward = 0;
  for (size_t i = 0; i < a.vehicles.size(); ++i) {
    const VehicleSpec& v = a.vehicles[i];
    ASSERT_TRUE((v.source == 16 && v.destination == 17) || (v.source == 17 && v.destination == 16));
    forward += v.source == 16;
    EXPECT_EQ(v.depart_s, b.vehicles[i].depart_s);
    EXPECT_EQ(v.source, b.vehicles[i].source);
  }
  EXPECT_NEAR(forward / 2000.0, 0.75, 0.03);  // 30 of 40
  ASSERT_EQ(a.obstacles.size(), 5u);
  for (const ObstacleSpec& o : a.obstacles) {
    EXPECT_FALSE(g.no_through(o.node)) << "an obstacle on a zone blocks no route";
    EXPECT_EQ(o.node, b.obstacles[&o - a.obstacles.data()].node);
  }
}

TEST(Scenario, OdNeedsADemandTable) {
  Scenario s;
  const Status st = generate_scenario(generate_network(), od_spec(10, 2), 1, &s);
  EXPECT_EQ(st.kind(), StatusKind::kInvalidArgument);
  EXPECT_EQ(st.message(),
            "network 'paper86' has no demand table for the od pattern (a TNTP set's "
            "X_trips.tntp beside its X_net.tntp)");
}

TEST(Scenario, ObstaclesAreNeverOnNoThroughNodesWhateverThePattern) {
  const Network g = zoned_grid();
  ScenarioSpec spec;
  spec.pattern = Pattern::kRandom;
  spec.vehicles = 3;
  spec.obstacles = 10;
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    Scenario s;
    ASSERT_TRUE(generate_scenario(g, spec, seed, &s).ok());
    for (const ObstacleSpec& o : s.obstacles) EXPECT_FALSE(g.no_through(o.node));
  }
}

TEST(Scenario, RandomTripsOnAZonedNetworkHaveRoutesThatPassNoZone) {
  // Zone 16 joins the grid at node 0 only and zone 17 at node 15; a random trip between two
  // grid nodes never needs them, but one from zone 16 to node 3 must not pass zone 17 either:
  // every drawn trip has a route.
  const Network g = zoned_grid();
  ScenarioSpec spec;
  spec.pattern = Pattern::kRandom;
  spec.vehicles = 200;
  spec.obstacles = 0;
  Scenario s;
  ASSERT_TRUE(generate_scenario(g, spec, 4, &s).ok());
  Router router(g);
  std::vector<int> path;
  for (const VehicleSpec& v : s.vehicles) {
    EXPECT_TRUE(router.shortest_path(v.source, v.destination, {}, &path))
        << v.source << " -> " << v.destination;
  }
}

TEST(Scenario, RandomTripsAvoidPairsJoinedOnlyThroughAZone) {
  // 0 -> 1 (a zone) -> 2: 2 is reached from 0 only through the zone, so 0 -> 2 is never drawn;
  // 2 -> 0 and the zone's own trips are.
  std::vector<Node> nodes(3);
  NetworkExtras extras;
  extras.no_through = {0, 1, 0};
  const Network g("through-a-zone", nodes, {{0, 1, 1}, {1, 2, 1}, {2, 0, 1}}, extras);
  ScenarioSpec spec;
  spec.pattern = Pattern::kRandom;
  spec.vehicles = 100;
  spec.obstacles = 0;
  Scenario s;
  ASSERT_TRUE(generate_scenario(g, spec, 2, &s).ok());
  for (const VehicleSpec& v : s.vehicles) EXPECT_FALSE(v.source == 0 && v.destination == 2);
}

TEST(Scenario, EveryBerlinCenterOdTripHasARoute) {
  const std::string net = std::string(LOOPSCOPE_SHARED_NETWORKS) + "/tntp/berlin-center_net.tntp";
  if (!std::filesystem::exists(net)) GTEST_SKIP() << net << " is absent (../shared/networks)";
  Network g;
  ASSERT_TRUE(load_network(net, &g).ok());
  ASSERT_FALSE(g.demand().empty()) << "berlin-center_trips.tntp is read with the network";
  Scenario s;
  ASSERT_TRUE(generate_scenario(g, od_spec(300, 500), 3, &s).ok());
  std::vector<char> taken(static_cast<size_t>(g.node_count()), 0);
  for (const VehicleSpec& v : s.vehicles) taken[v.source] = taken[v.destination] = 1;
  const Landmarks landmarks(g);
  Router router(g), alt(g, &landmarks);
  RouteCache cache(&alt);
  std::vector<int> path, alt_path, cached;
  for (const VehicleSpec& v : s.vehicles) {
    EXPECT_TRUE(router.shortest_path(v.source, v.destination, {}, &path))
        << g.node(v.source).id << " -> " << g.node(v.destination).id;
    EXPECT_TRUE(alt.shortest_path(v.source, v.destination, {}, &alt_path))
        << g.node(v.source).id << " -> " << g.node(v.destination).id;
    EXPECT_TRUE(cache.shortest_path(v.source, v.destination, {}, &cached));
    EXPECT_EQ(path, alt_path);
    EXPECT_EQ(path, cached);
  }
  for (const ObstacleSpec& o : s.obstacles) {
    EXPECT_FALSE(g.no_through(o.node));
    EXPECT_FALSE(taken[o.node]);
  }
}

}  // namespace
}  // namespace loopscope
