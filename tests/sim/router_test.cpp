#include "sim/router.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <vector>

namespace loopscope {
namespace {

// A tiny deterministic generator so this test does not depend on sim/rng.h.
struct Lcg {
  uint64_t s;
  uint64_t next() { return s = s * 6364136223846793005ULL + 1442695040888963407ULL; }
  int below(int n) { return static_cast<int>((next() >> 33) % static_cast<uint64_t>(n)); }
  double unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
};

// Brute force: enumerate every simple path s..d that avoids `blocked` nodes.
void enumerate(const Network& g, int u, int d, std::vector<char>& on_path,
               const std::vector<char>& blocked, double cost, std::vector<int>& path,
               double* best, std::vector<int>* best_path) {
  if (u == d) {
    if (cost < *best) {
      *best = cost;
      *best_path = path;
    }
    return;
  }
  for (int a = g.first_out(u); a < g.first_out(u + 1); ++a) {
    const int v = g.head(a);
    if (on_path[v] || blocked[v]) continue;
    on_path[v] = 1;
    path.push_back(v);
    enumerate(g, v, d, on_path, blocked, cost + g.travel(a), path, best, best_path);
    path.pop_back();
    on_path[v] = 0;
  }
}

TEST(Router, MatchesBruteForceOnManySmallRandomGraphs) {
  Lcg rng{12345};
  int found_count = 0, unreachable_count = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int n = 2 + rng.below(7);
    std::vector<Node> nodes(n);
    for (int i = 0; i < n; ++i) nodes[i] = {"v" + std::to_string(i), 0, 0};
    std::vector<Arc> arcs;
    const int m = rng.below(n * 3);
    for (int k = 0; k < m; ++k) {
      const int u = rng.below(n), v = rng.below(n);
      if (u != v) arcs.push_back({u, v, 0.1 + rng.unit() * 10});  // parallel arcs allowed
    }
    Network g("rand", nodes, arcs);
    Router router(g);
    for (int q = 0; q < 6; ++q) {
      const int s = rng.below(n), d = rng.below(n);
      std::vector<int> excluded;
      std::vector<char> blocked(n, 0);
      for (int v = 0; v < n; ++v) {
        if (rng.below(4) == 0) {
          excluded.push_back(v);
          if (v != s && v != d) blocked[v] = 1;  // O' = O \ {s, d}
        }
      }
      double best = std::numeric_limits<double>::infinity();
      std::vector<int> best_path, path{s};
      std::vector<char> on_path(n, 0);
      on_path[s] = 1;
      enumerate(g, s, d, on_path, blocked, 0.0, path, &best, &best_path);

      std::vector<int> got;
      const bool ok = router.shortest_path(s, d, excluded, &got);
      ASSERT_EQ(ok, best_path.size() > 0) << "trial " << trial << " s=" << s << " d=" << d;
      if (!ok) {
        EXPECT_TRUE(got.empty());
        ++unreachable_count;
        continue;
      }
      ++found_count;
      EXPECT_DOUBLE_EQ(router.last_distance(), best) << "trial " << trial;
      EXPECT_EQ(got, best_path) << "trial " << trial;  // continuous weights: unique optimum
      for (int v : got) EXPECT_FALSE(blocked[v]);
    }
  }
  // The generator must exercise both outcomes, or the test proves little.
  EXPECT_GT(found_count, 300);
  EXPECT_GT(unreachable_count, 100);
}

TEST(Router, SourceAndDestinationAreNeverExcluded) {
  Network g("line", {{"a", 0, 0}, {"b", 1, 0}, {"c", 2, 0}}, {{0, 1, 1.0}, {1, 2, 1.0}});
  Router router(g);
  std::vector<int> path;
  const std::vector<int> excluded{0, 2};
  ASSERT_TRUE(router.shortest_path(0, 2, excluded, &path));
  EXPECT_EQ(path, (std::vector<int>{0, 1, 2}));
  const std::vector<int> middle{1};
  EXPECT_FALSE(router.shortest_path(0, 2, middle, &path));
  EXPECT_TRUE(path.empty());
}

TEST(Router, TiesBreakTowardSmallerNodeIndexAndFirstFound) {
  // Two equal-cost routes 0-1-3 and 0-2-3: node 1 is settled first (smaller index), so
  // 3's predecessor is set from 1 and not replaced by the equal distance through 2.
  Network g("diamond", {{"a", 0, 0}, {"b", 1, 1}, {"c", 1, -1}, {"d", 2, 0}},
            {{0, 2, 1.0}, {0, 1, 1.0}, {2, 3, 1.0}, {1, 3, 1.0}});
  Router router(g);
  std::vector<int> path;
  ASSERT_TRUE(router.shortest_path(0, 3, {}, &path));
  EXPECT_EQ(path, (std::vector<int>{0, 1, 3}));
  // Reusing the router: the exclusion of the last query must not leak into the next.
  const std::vector<int> ex{1};
  ASSERT_TRUE(router.shortest_path(0, 3, ex, &path));
  EXPECT_EQ(path, (std::vector<int>{0, 2, 3}));
  ASSERT_TRUE(router.shortest_path(0, 3, {}, &path));
  EXPECT_EQ(path, (std::vector<int>{0, 1, 3}));
}

}  // namespace
}  // namespace loopscope
