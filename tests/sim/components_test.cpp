#include "sim/components.h"

#include <gtest/gtest.h>

#include <vector>

#include "sim/io/network_generator.h"

namespace loopscope {
namespace {

TEST(Components, FindsEachStronglyConnectedComponent) {
  // {0,1,2} a cycle, 2 -> 3, {3,4} both ways, 5 alone with an arc into 0.
  const Network g("parts",
                  {{"a", 0, 0}, {"b", 1, 0}, {"c", 2, 0}, {"d", 3, 0}, {"e", 4, 0}, {"f", 5, 0}},
                  {{0, 1, 1}, {1, 2, 1}, {2, 0, 1}, {2, 3, 1}, {3, 4, 1}, {4, 3, 1}, {5, 0, 1}});
  const Components c = strongly_connected_components(g);
  ASSERT_EQ(c.count(), 3);
  EXPECT_EQ(c.of_node[0], c.of_node[1]);
  EXPECT_EQ(c.of_node[1], c.of_node[2]);
  EXPECT_EQ(c.of_node[3], c.of_node[4]);
  EXPECT_NE(c.of_node[0], c.of_node[3]);
  EXPECT_NE(c.of_node[5], c.of_node[0]);
  EXPECT_EQ(c.sizes[c.largest], 3);
  EXPECT_EQ(c.of_node[0], c.largest);
  EXPECT_EQ(largest_component_nodes(g), (std::vector<int>{0, 1, 2}));
}

TEST(Components, TheDefaultNetworkIsOneComponent) {
  const Network g = generate_network();
  const Components c = strongly_connected_components(g);
  EXPECT_EQ(c.count(), 1);
  EXPECT_EQ(static_cast<int>(largest_component_nodes(g).size()), g.node_count());
}

TEST(Components, ALongPathNeedsNoRecursion) {
  // 200,000 nodes in one directed path and back: a recursive Tarjan would overflow the stack.
  const int n = 200000;
  std::vector<Node> nodes(n);
  std::vector<Arc> arcs;
  for (int i = 0; i < n; ++i) nodes[i] = {std::to_string(i), static_cast<double>(i), 0};
  for (int i = 0; i + 1 < n; ++i) arcs.push_back({i, i + 1, 1.0});
  const Network one_way("path", nodes, arcs);
  EXPECT_EQ(strongly_connected_components(one_way).count(), n);
  arcs.push_back({n - 1, 0, 1.0});
  const Network ring("ring", nodes, arcs);
  EXPECT_EQ(strongly_connected_components(ring).count(), 1);
}

TEST(Components, TripEndpointsWithoutNoThroughNodesAreTheLargestComponent) {
  const Network g("parts", {{"a", 0, 0}, {"b", 1, 0}, {"c", 2, 0}, {"d", 3, 0}},
                  {{0, 1, 1}, {1, 0, 1}, {1, 2, 1}, {2, 1, 1}, {3, 0, 1}});
  EXPECT_EQ(trip_endpoint_flags(g), (std::vector<char>{1, 1, 1, 0}));
}

TEST(Components, AZoneJoinedOnlyThroughAnotherZoneIsNoTripEndpoint) {
  // Through nodes 0 <-> 1; zone 2 has arcs to and from 0; zone 3 only to and from zone 2, so a
  // trip from 3 would have to pass zone 2, which traffic may not. Node 4 is a through node with
  // arcs out of the core only.
  std::vector<Node> nodes(5);
  NetworkExtras extras;
  extras.no_through = {0, 0, 1, 1, 0};
  const Network g("zones", nodes,
                  {{0, 1, 1}, {1, 0, 1}, {2, 0, 1}, {0, 2, 1}, {3, 2, 1}, {2, 3, 1}, {1, 4, 1}},
                  extras);
  // The plain components would put 0..3 together: the rule is the zones' own.
  EXPECT_EQ(largest_component_nodes(g), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(trip_endpoint_flags(g), (std::vector<char>{1, 1, 1, 0, 0}));
}

}  // namespace
}  // namespace loopscope
