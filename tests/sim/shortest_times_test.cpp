#include "sim/shortest_times.h"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

#include "sim/io/network_generator.h"
#include "sim/landmarks.h"
#include "sim/rng.h"

namespace loopscope {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The plain binary-heap Dijkstra the three copies were before sim/shortest_times.h: the
// reference every time must equal bit for bit.
std::vector<double> plain_dijkstra(const CsrArcs& arcs, int source,
                                   const std::vector<char>& no_through) {
  std::vector<double> dist(static_cast<size_t>(arcs.node_count()), kInf);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap;
  dist[source] = 0.0;
  heap.push({0.0, source});
  while (!heap.empty()) {
    const auto [d, u] = heap.top();
    heap.pop();
    if (d > dist[u]) continue;
    if (u != source && !no_through.empty() && no_through[u]) continue;
    for (int a = arcs.first[u]; a < arcs.first[u + 1]; ++a) {
      const double nd = d + arcs.travel[a];
      if (nd < dist[arcs.other[a]]) {
        dist[arcs.other[a]] = nd;
        heap.push({nd, arcs.other[a]});
      }
    }
  }
  return dist;
}

// Arc times from a few values, whose sums round differently: within a small ratio (the
// bucket queue) or a wide one (the heap).
const std::vector<double> kNarrowTimes = {0.1, 0.2, 0.3, 0.7, 1.0 / 3.0, 12.5};
const std::vector<double> kWideTimes = {1e-3, 0.1, 0.3, 1.0 / 3.0, 70.0, 9e3};

// A random directed network: many equal-length alternatives, one-way arcs, unreachable
// parts, some no-through nodes.
Network random_network(uint64_t seed, int n, bool no_through,
                       const std::vector<double>& times = kNarrowTimes) {
  Rng rng(seed);
  std::vector<Node> nodes;
  for (int v = 0; v < n; ++v) nodes.push_back({"n" + std::to_string(v), 1.0 * v, 0.0});
  std::vector<Arc> arcs;
  for (int k = 0; k < 4 * n; ++k) {
    const int from = rng.uniform_int(0, n - 1), to = rng.uniform_int(0, n - 1);
    if (from == to) continue;
    arcs.push_back({from, to, times[static_cast<size_t>(rng.uniform_int(0, 5))]});
  }
  NetworkExtras extras;
  if (no_through) {
    extras.no_through.assign(static_cast<size_t>(n), 0);
    for (int v = 0; v < n; v += 7) extras.no_through[static_cast<size_t>(v)] = 1;
  }
  return Network("random", std::move(nodes), std::move(arcs), std::move(extras));
}

void ExpectSameBits(const std::vector<double>& a, const std::vector<double>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t v = 0; v < a.size(); ++v) {
    EXPECT_EQ(std::bit_cast<uint64_t>(a[v]), std::bit_cast<uint64_t>(b[v])) << "node " << v;
  }
}

TEST(ShortestTimes, EqualsPlainDijkstraBitForBitBothWays) {
  for (uint64_t seed = 1; seed <= 8; ++seed) {
    const Network g =
        random_network(seed, 300, seed % 2 == 0, seed <= 4 ? kNarrowTimes : kWideTimes);
    const ForwardArcs forward = forward_arcs(g);
    const ReverseArcs r = reverse_arcs(g);
    const CsrArcs backward{r.first_in, r.tail, r.travel};
    ShortestTimes search(g.node_count());  // reused: each run starts clean
    for (int source = 0; source < g.node_count(); source += 37) {
      SCOPED_TRACE("seed " + std::to_string(seed) + ", source " + std::to_string(source));
      search.run(forward.view(), source, g.no_through_flags());
      ExpectSameBits(search.times(), plain_dijkstra(forward.view(), source, g.no_through_flags()));
      ExpectSameBits(free_flow_times(g, source, true),
                     plain_dijkstra(backward, source, g.no_through_flags()));
    }
  }
}

TEST(ShortestTimes, StopsOnceTheTargetsAreSettledWithTheirFinalTimes) {
  for (const std::vector<double>& times : {kNarrowTimes, kWideTimes}) {
    const Network g = random_network(9, 400, false, times);
    const ForwardArcs arcs = forward_arcs(g);
    std::vector<char> is_target(static_cast<size_t>(g.node_count()), 0);
    const std::vector<int> targets = {3, 50, 51, 399};
    for (int t : targets) is_target[static_cast<size_t>(t)] = 1;
    ShortestTimes search(g.node_count());
    for (int source : {0, 3, 77, 200}) {
      const std::vector<double> all = plain_dijkstra(arcs.view(), source, {});
      search.run(arcs.view(), source, {}, is_target, static_cast<int>(targets.size()));
      for (int t : targets) EXPECT_EQ(search.time(t), all[static_cast<size_t>(t)]);
      // The next full search after an early stop is whole again.
      search.run(arcs.view(), source, {});
      ExpectSameBits(search.times(), all);
    }
  }
}

TEST(ShortestTimes, PaperNetworkTimesEqualPlainDijkstra) {
  const Network g = generate_network();
  const ForwardArcs arcs = forward_arcs(g);
  for (int source = 0; source < g.node_count(); ++source) {
    ExpectSameBits(shortest_times(arcs.view(), source, {}),
                   plain_dijkstra(arcs.view(), source, {}));
  }
}

}  // namespace
}  // namespace loopscope
