#include "sim/boundary_trips.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "sim/io/network_generator.h"
#include "sim/router.h"
#include "sim/scenario.h"

namespace loopscope {
namespace {

// The reference: one plain Dijkstra query per pair, as `network info` did before.
BoundaryTrips pair_by_pair(const Network& g, const std::vector<int>& west,
                           const std::vector<int>& east) {
  Router router(g);
  std::vector<int> path;
  BoundaryTrips out;
  double sum = 0;
  for (int s : west) {
    for (int d : east) {
      if (s == d) continue;
      if (!router.shortest_path(s, d, {}, &path)) {
        ++out.unreachable;
        continue;
      }
      const double t = router.last_distance();
      out.min_s = out.pairs == 0 ? t : std::min(out.min_s, t);
      out.max_s = out.pairs == 0 ? t : std::max(out.max_s, t);
      sum += t;
      ++out.pairs;
    }
  }
  out.mean_s = out.pairs ? sum / out.pairs : 0.0;
  return out;
}

void ExpectSame(const BoundaryTrips& a, const BoundaryTrips& b) {
  EXPECT_EQ(a.pairs, b.pairs);
  EXPECT_EQ(a.unreachable, b.unreachable);
  EXPECT_EQ(a.min_s, b.min_s);
  EXPECT_EQ(a.mean_s, b.mean_s);
  EXPECT_EQ(a.max_s, b.max_s);
}

TEST(BoundaryTrips, EqualsOneQueryPerPairOnTheDefaultNetworkOnAnyThreadCount) {
  const Network g = generate_network();
  const std::vector<int> west = west_nodes(g), east = east_nodes(g);
  ASSERT_LE(west.size(), east.size());  // the forward searches
  const BoundaryTrips reference = pair_by_pair(g, west, east);
  EXPECT_GT(reference.pairs, 0);
  for (int threads : {1, 2, 5}) ExpectSame(boundary_trips(g, west, east, threads), reference);
}

TEST(BoundaryTrips, CountsUnreachablePairsAndSearchesBackFromTheSmallerSide) {
  // 0 -> 1 -> 2, 3 -> 2; 4 cut off. West {0, 3, 4} is larger than east {2}: searches go back.
  const Network g("cut", {{"a", 0, 0}, {"b", 1, 0}, {"c", 2, 0}, {"d", 0, 1}, {"e", 0, 2}},
                  {{0, 1, 1.5}, {1, 2, 2.0}, {3, 2, 4.0}, {2, 4, 1.0}});
  const BoundaryTrips t = boundary_trips(g, {0, 3, 4}, {2}, 2);
  ExpectSame(t, pair_by_pair(g, {0, 3, 4}, {2}));
  EXPECT_EQ(t.pairs, 2);
  EXPECT_EQ(t.unreachable, 1);
  EXPECT_EQ(t.min_s, 3.5);
  EXPECT_EQ(t.max_s, 4.0);
}

TEST(BoundaryTrips, NoPairsGiveZeros) {
  const Network g("one", {{"a", 0, 0}}, {});
  const BoundaryTrips t = boundary_trips(g, {0}, {0}, 1);
  EXPECT_EQ(t.pairs, 0);
  EXPECT_EQ(t.unreachable, 0);
  EXPECT_EQ(t.mean_s, 0.0);
}

}  // namespace
}  // namespace loopscope
