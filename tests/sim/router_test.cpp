#include "sim/router.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <tuple>
#include <vector>

#include "sim/io/network_files.h"
#include "sim/io/network_generator.h"
#include "sim/io/osm_import.h"
#include "sim/landmarks.h"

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
               const std::vector<char>& blocked, double cost, std::vector<int>& path, double* best,
               std::vector<int>* best_path) {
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

// ---------------------------------------------------------------------------------------
// A* with landmarks against plain Dijkstra, the reference: same found/not found, same path,
// same distance to the bit, for random exclusion sets.

// A random network: n jittered points, each joined to a few near ones, both ways or one way.
// `integer_times`: travel times 1..4, so that equal-time routes abound and ties are tested.
Network random_network(uint64_t seed, int n, bool integer_times) {
  Lcg rng{seed};
  std::vector<Node> nodes(n);
  for (int i = 0; i < n; ++i)
    nodes[i] = {"v" + std::to_string(i), rng.unit() * 100, rng.unit() * 100};
  std::vector<Arc> arcs;
  for (int u = 0; u < n; ++u) {
    for (int k = 0; k < 3; ++k) {
      const int v = rng.below(n);
      if (v == u) continue;
      const double t = integer_times ? 1.0 + rng.below(4) : 0.5 + rng.unit() * 10;
      arcs.push_back({u, v, t});
      if (rng.below(5) != 0) arcs.push_back({v, u, integer_times ? t : 0.5 + rng.unit() * 10});
    }
  }
  return Network("random", std::move(nodes), std::move(arcs));
}

// Every query on `g` with `queries` random (s, d, exclusion) triples. Returns the nodes the
// landmark search walked along chains (router.cpp), for tests that need it to.
int64_t expect_same_answers(const Network& g, uint64_t seed, int queries, int max_excluded) {
  const Landmarks landmarks(g);
  Router plain(g), alt(g, &landmarks);
  EXPECT_TRUE(alt.uses_landmarks());
  EXPECT_FALSE(plain.uses_landmarks());
  Lcg rng{seed};
  std::vector<int> a, b;
  int found = 0;
  int64_t settled_plain = 0, settled_alt = 0, walked = 0;
  for (int q = 0; q < queries; ++q) {
    const int s = rng.below(g.node_count()), d = rng.below(g.node_count());
    std::vector<int> excluded;
    const int count = rng.below(max_excluded + 1);
    for (int k = 0; k < count; ++k) excluded.push_back(rng.below(g.node_count()));
    const bool fa = plain.shortest_path(s, d, excluded, &a);
    const bool fb = alt.shortest_path(s, d, excluded, &b);
    walked += alt.last_walked();
    EXPECT_EQ(plain.last_walked(), 0);
    if (fa != fb || a != b) {
      ADD_FAILURE() << "query " << q << ": " << s << " -> " << d << (fa ? " found" : " not found")
                    << " by Dijkstra, " << (fb ? "found" : "not found") << " with landmarks";
      return walked;
    }
    if (fa) {
      ++found;
      EXPECT_EQ(plain.last_distance(), alt.last_distance()) << "query " << q;
      settled_plain += plain.last_settled();
      settled_alt += alt.last_settled();
    }
  }
  EXPECT_GT(found, queries / 3) << "too few reachable queries to prove much";
  EXPECT_LT(settled_alt, settled_plain) << "the landmarks should save work";
  return walked;
}

// `g` with every arc (both ways where it goes both ways) cut into a chain of 1-3 pieces through
// new nodes, as road networks have them: a road's bends and its minor joins. Piece times are
// whole numbers when `integer_times`, so routes along chains tie too.
Network with_chains(const Network& g, uint64_t seed, bool integer_times) {
  Lcg rng{seed};
  std::vector<Node> nodes = g.nodes();
  std::vector<Arc> arcs;
  std::vector<char> done(static_cast<size_t>(g.arc_count()), 0);
  const auto piece = [&] { return integer_times ? 1.0 + rng.below(3) : 0.2 + rng.unit() * 4; };
  for (int u = 0; u < g.node_count(); ++u) {
    for (int a = g.first_out(u); a < g.first_out(u + 1); ++a) {
      if (done[static_cast<size_t>(a)]) continue;
      done[static_cast<size_t>(a)] = 1;
      const int v = g.head(a);
      int back = -1;  // the arc (v, u), if there is one not yet cut
      for (int b = g.first_out(v); b < g.first_out(v + 1); ++b) {
        if (g.head(b) == u && !done[static_cast<size_t>(b)]) back = b;
      }
      if (back >= 0) done[static_cast<size_t>(back)] = 1;
      const int pieces = 1 + rng.below(3);
      std::vector<int> along{u};
      for (int k = 1; k < pieces; ++k) {
        along.push_back(static_cast<int>(nodes.size()));
        nodes.push_back({"c" + std::to_string(nodes.size()), 0, 0});
      }
      along.push_back(v);
      for (size_t k = 0; k + 1 < along.size(); ++k) {
        arcs.push_back({along[k], along[k + 1], piece()});
        if (back >= 0) arcs.push_back({along[k + 1], along[k], piece()});
      }
    }
  }
  return Network("chains", std::move(nodes), std::move(arcs));
}

// Chains are walked, not settled (router.cpp): with distinct times and with ties, from and to
// nodes inside chains, and with chain nodes excluded.
TEST(Router, LandmarksGiveDijkstrasAnswersAlongChains) {
  int64_t walked = 0;
  for (uint64_t seed = 31; seed <= 34; ++seed) {
    const bool integer_times = seed % 2 == 0;
    const Network g = with_chains(random_network(seed, 150, integer_times), seed, integer_times);
    walked += expect_same_answers(g, seed * 5, 400, 40);
  }
  EXPECT_GT(walked, 10000) << "the chains should have been walked";
}

TEST(Router, LandmarksGiveDijkstrasAnswersOnRandomNetworksWithDistinctTimes) {
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    expect_same_answers(random_network(seed, 300, false), seed * 7, 400, 30);
  }
}

TEST(Router, LandmarksGiveDijkstrasAnswersWhenRoutesTie) {
  for (uint64_t seed = 11; seed <= 16; ++seed) {
    expect_same_answers(random_network(seed, 300, true), seed * 3, 400, 30);
  }
  // A plain grid of unit arcs: almost every query has many equal routes.
  std::vector<Node> nodes;
  std::vector<Arc> arcs;
  const int w = 20;
  for (int i = 0; i < w * w; ++i) {
    nodes.push_back(
        {"g" + std::to_string(i), static_cast<double>(i % w), static_cast<double>(i / w)});
  }
  for (int i = 0; i < w * w; ++i) {
    if (i % w + 1 < w) arcs.push_back({i, i + 1, 1.0}), arcs.push_back({i + 1, i, 1.0});
    if (i + w < w * w) arcs.push_back({i, i + w, 1.0}), arcs.push_back({i + w, i, 1.0});
  }
  expect_same_answers(Network("grid", nodes, arcs), 99, 500, 40);
}

// What the engine's first plans rely on (docs/model.md, "Routing"): excluding nodes that the
// free-flow route does not pass leaves that route the answer, tie for tie, with either search.
TEST(Router, ExcludingNodesOffTheFreeRouteKeepsItEvenWhenRoutesTie) {
  for (uint64_t seed = 21; seed <= 24; ++seed) {
    const Network g = random_network(seed, 300, /*integer_times=*/true);
    const Landmarks landmarks(g);
    Router plain(g), alt(g, &landmarks);
    Lcg rng{seed};
    std::vector<int> free_route, avoiding, with_landmarks;
    int tested = 0;
    for (int q = 0; q < 300; ++q) {
      const int s = rng.below(g.node_count()), d = rng.below(g.node_count());
      if (!plain.shortest_path(s, d, {}, &free_route)) continue;
      std::vector<int> excluded;
      for (int k = 0; k < 60; ++k) {
        const int v = rng.below(g.node_count());
        if (std::find(free_route.begin(), free_route.end(), v) == free_route.end()) {
          excluded.push_back(v);
        }
      }
      std::sort(excluded.begin(), excluded.end());
      ASSERT_TRUE(plain.shortest_path(s, d, excluded, &avoiding));
      ASSERT_TRUE(alt.shortest_path(s, d, excluded, &with_landmarks));
      EXPECT_EQ(avoiding, free_route) << s << " -> " << d;
      EXPECT_EQ(with_landmarks, free_route) << s << " -> " << d;
      ++tested;
    }
    EXPECT_GT(tested, 100);
  }
}

TEST(Router, LandmarksGiveDijkstrasAnswersOnTheDefaultNetwork) {
  expect_same_answers(generate_network(), 86, 3000, 20);
}

TEST(Router, NoThroughNodesAreEndsButNeverPassed) {
  // 0 - 1 - 2 along the bottom (fast), 0 - 3 - 4 - 2 along the top (slow); 1 is a centroid.
  std::vector<Node> nodes{{"a", 0, 0}, {"b", 1, 0}, {"c", 2, 0}, {"d", 0, 1}, {"e", 2, 1}};
  std::vector<Arc> arcs;
  for (auto [u, v, t] : std::vector<std::tuple<int, int, double>>{
           {0, 1, 1.0}, {1, 2, 1.0}, {0, 3, 2.0}, {3, 4, 2.0}, {4, 2, 2.0}}) {
    arcs.push_back({u, v, t});
    arcs.push_back({v, u, t});
  }
  NetworkExtras extras;
  extras.no_through = {0, 1, 0, 0, 0};
  const Network g("centroid", nodes, arcs, extras);
  const Landmarks landmarks(g);
  Router plain(g), alt(g, &landmarks);
  for (Router* router : {&plain, &alt}) {
    std::vector<int> path;
    ASSERT_TRUE(router->shortest_path(0, 2, {}, &path));
    EXPECT_EQ(path, (std::vector<int>{0, 3, 4, 2})) << "not through the centroid 1";
    ASSERT_TRUE(router->shortest_path(1, 2, {}, &path));
    EXPECT_EQ(path, (std::vector<int>{1, 2})) << "a route may start at a centroid";
    ASSERT_TRUE(router->shortest_path(0, 1, {}, &path));
    EXPECT_EQ(path, (std::vector<int>{0, 1})) << "and end at one";
    const std::vector<int> top{3};
    EXPECT_FALSE(router->shortest_path(0, 2, top, &path)) << "the only other way is closed";
  }
  // Without the flag the bottom road is taken.
  const Network open("open", nodes, arcs);
  Router router(open);
  std::vector<int> path;
  ASSERT_TRUE(router.shortest_path(0, 2, {}, &path));
  EXPECT_EQ(path, (std::vector<int>{0, 1, 2}));
}

// The shortest-path tree from s gives shortest_path(s, d, {})'s path to every d, tie for tie.
void expect_tree_paths(const Network& g, int sources) {
  Router router(g);
  std::vector<int> pred, expected, from_tree;
  for (int s = 0; s < std::min(sources, g.node_count()); ++s) {
    router.shortest_path_tree(s, &pred);
    for (int d = 0; d < g.node_count(); ++d) {
      const bool found = router.shortest_path(s, d, {}, &expected);
      ASSERT_EQ(found, pred[d] != Router::kUnreached) << s << " -> " << d;
      if (!found) continue;
      from_tree.clear();
      for (int v = d; v != -1; v = pred[v]) from_tree.push_back(v);
      std::reverse(from_tree.begin(), from_tree.end());
      ASSERT_EQ(from_tree, expected) << s << " -> " << d;
    }
  }
}

TEST(Router, TreesGiveThePathsOfSingleQueries) {
  expect_tree_paths(random_network(41, 200, false), 20);
  expect_tree_paths(random_network(42, 200, true), 20);  // many ties
  Network base = random_network(43, 200, false);
  NetworkExtras extras;
  extras.no_through.assign(200, 0);
  for (int v = 0; v < 20; ++v) extras.no_through[v] = 1;
  expect_tree_paths(Network("zones", base.nodes(), base.arcs(), extras), 30);
}

TEST(Router, LandmarksGiveDijkstrasAnswersWithNoThroughNodes) {
  Network base = random_network(21, 300, false);
  NetworkExtras extras;
  extras.no_through.assign(300, 0);
  for (int v = 0; v < 30; ++v) extras.no_through[v] = 1;  // zones first, as TNTP numbers them
  const Network g("zones", base.nodes(), base.arcs(), extras);
  expect_same_answers(g, 5, 400, 20);
}

// A network whose first `zones` nodes are zone centroids (no through traffic), as TNTP
// numbers them.
Network with_zones(std::string name, std::vector<Node> nodes, std::vector<Arc> arcs, int zones) {
  NetworkExtras extras;
  extras.no_through.assign(nodes.size(), 0);
  for (int z = 0; z < zones; ++z) extras.no_through[static_cast<size_t>(z)] = 1;
  return Network(std::move(name), std::move(nodes), std::move(arcs), extras);
}

// As TNTP sets are made: zone centroids 0..39 (no through traffic) tied to a few road nodes by
// near-free connectors, which would be shortcuts if they could be passed.
Network zones_with_connectors() {
  Network base = random_network(31, 300, false);
  std::vector<Node> nodes;
  std::vector<Arc> arcs;
  const int zones = 40;
  for (int z = 0; z < zones; ++z) nodes.push_back({"z" + std::to_string(z), 0, 0});
  for (const Node& v : base.nodes()) nodes.push_back(v);
  for (const Arc& a : base.arcs()) arcs.push_back({a.from + zones, a.to + zones, a.travel_s});
  Lcg rng{77};
  for (int z = 0; z < zones; ++z) {
    for (int k = 0; k < 4; ++k) {
      const int v = zones + rng.below(300);
      arcs.push_back({z, v, 0.01});
      arcs.push_back({v, z, 0.01});
    }
  }
  return with_zones("zones", std::move(nodes), std::move(arcs), zones);
}

// Work of the queries from every zone to every zone (zones are nodes 0..zones-1).
struct ZoneQueries {
  int64_t settled_plain = 0, settled_alt = 0, walked = 0;
};

// Those queries, `excluded` random nodes each, with landmarks against plain Dijkstra: same
// found/not found, same path, same distance.
ZoneQueries expect_same_zone_to_zone(const Network& g, int zones, int excluded, uint64_t seed) {
  const Landmarks landmarks(g);
  Router plain(g), alt(g, &landmarks);
  Lcg rng{seed};
  std::vector<int> a, b;
  ZoneQueries work;
  for (int s = 0; s < zones; ++s) {
    for (int d = 0; d < zones; ++d) {
      std::vector<int> avoid;
      for (int k = 0; k < excluded; ++k) avoid.push_back(rng.below(g.node_count()));
      const bool fa = plain.shortest_path(s, d, avoid, &a);
      const bool fb = alt.shortest_path(s, d, avoid, &b);
      if (fa != fb || a != b || (fa && plain.last_distance() != alt.last_distance())) {
        ADD_FAILURE() << s << " -> " << d << ": the landmarks' answer is not Dijkstra's";
        return work;
      }
      work.settled_plain += plain.last_settled();
      work.settled_alt += alt.last_settled();
      work.walked += alt.last_walked();
    }
  }
  return work;
}

// Chains (with_chains) with zone centroids 0..29 tied to them: connectors, free or not, on
// chain nodes make those nodes chains with a side door, which only a trip from or to that
// zone may use (router.cpp walks them and offers only the query's own zone).
Network zones_on_chains(uint64_t seed, bool integer_times) {
  const Network base =
      with_chains(random_network(seed, 120, integer_times), seed + 1, integer_times);
  const int zones = 30, n = base.node_count();
  std::vector<Node> nodes;
  std::vector<Arc> arcs;
  for (int z = 0; z < zones; ++z) nodes.push_back({"z" + std::to_string(z), 0, 0});
  for (const Node& v : base.nodes()) nodes.push_back(v);
  for (const Arc& a : base.arcs()) arcs.push_back({a.from + zones, a.to + zones, a.travel_s});
  Lcg rng{seed * 13};
  for (int z = 0; z < zones; ++z) {
    for (int k = 0; k < 3; ++k) {
      const int v = zones + rng.below(n);
      const double t = k == 0 ? 0.0 : (integer_times ? 1.0 : 0.3 + rng.unit());
      if (rng.below(4) != 0) arcs.push_back({z, v, t});
      if (rng.below(4) != 0) arcs.push_back({v, z, t});
    }
  }
  return with_zones("zones on chains", std::move(nodes), std::move(arcs), zones);
}

TEST(Router, LandmarksGiveDijkstrasAnswersWithZonesOnChains) {
  int64_t walked = 0;
  for (uint64_t seed = 51; seed <= 54; ++seed) {
    const bool integer_times = seed % 2 == 1;
    const Network g = zones_on_chains(seed, integer_times);
    walked += expect_same_answers(g, seed, 400, 30);
    // Every zone to every zone: the ends a chain's side door leads to.
    walked += expect_same_zone_to_zone(g, 30, 10, seed).walked;
  }
  EXPECT_GT(walked, 10000) << "the chains should have been walked";
}

// Real road networks (../shared/networks: TNTP sets with zones, OpenStreetMap extracts as
// `network import` simplifies them), up to 500 excluded nodes a query. Each is skipped when
// absent, as in a clone without ../shared.
TEST(Router, LandmarksGiveDijkstrasAnswersOnRealNetworks) {
  const std::string shared = LOOPSCOPE_SHARED_NETWORKS;
  int tested = 0;
  for (const char* name :
       {"tntp/SiouxFalls_net.tntp", "tntp/ChicagoSketch_net.tntp", "tntp/berlin-center_net.tntp",
        "osm/aguascalientes.osm.pbf", "osm/West-Oakland.osm.bz2"}) {
    const std::string path = shared + "/" + name;
    if (!std::filesystem::exists(path)) continue;
    Network g;
    const Status loaded = std::string(name).starts_with("osm/")
                              ? import_osm(path, OsmImportOptions{}, &g)
                              : load_network(path, &g);
    ASSERT_TRUE(loaded.ok()) << loaded.message();
    SCOPED_TRACE(name);
    expect_same_answers(g, 7, 300, std::min(500, g.node_count() / 20));
    ++tested;
  }
  if (tested == 0) GTEST_SKIP() << "no networks in " << shared << " (a clone without ../shared)";
}

TEST(Router, LandmarksGiveDijkstrasAnswersWithCentroidConnectors) {
  expect_same_answers(zones_with_connectors(), 8, 600, 25);
}

TEST(Router, LandmarksAtZonesGiveDijkstrasAnswersFromZoneToZone) {
  // Every node a landmark, so zones are among them: a landmark's way to a zone d may need to
  // pass the zone s, so d(L,d) - d(L,s) is no bound on s's time to d (the bug this pins).
  const Network g = zones_with_connectors();
  const Landmarks landmarks(g, g.node_count());
  Router plain(g), alt(g, &landmarks);
  std::vector<int> a, b;
  for (int s = 0; s < 40; ++s) {
    for (int d = 0; d < 40; ++d) {
      ASSERT_EQ(plain.shortest_path(s, d, {}, &a), alt.shortest_path(s, d, {}, &b))
          << s << " -> " << d;
      ASSERT_EQ(a, b) << s << " -> " << d;
    }
  }
}

// A street grid (jittered times) with zones as TNTP sets have them: centroids 0..19 tied by
// free connectors (time 0) to three road nodes near each other.
Network grid_with_free_connectors() {
  const int side = 30, zones = 20;
  Lcg rng{91};
  std::vector<Node> nodes;
  std::vector<Arc> arcs;
  for (int z = 0; z < zones; ++z) nodes.push_back({"z" + std::to_string(z), 0, 0});
  const auto at = [&](int c, int r) { return zones + c * side + r; };
  for (int c = 0; c < side; ++c) {
    for (int r = 0; r < side; ++r) {
      nodes.push_back({"c" + std::to_string(c) + "r" + std::to_string(r), c * 10.0, r * 10.0});
    }
  }
  for (int c = 0; c < side; ++c) {
    for (int r = 0; r < side; ++r) {
      if (c + 1 < side) arcs.push_back({at(c, r), at(c + 1, r), 1 + rng.unit()});
      if (c > 0) arcs.push_back({at(c, r), at(c - 1, r), 1 + rng.unit()});
      if (r + 1 < side) arcs.push_back({at(c, r), at(c, r + 1), 1 + rng.unit()});
      if (r > 0) arcs.push_back({at(c, r), at(c, r - 1), 1 + rng.unit()});
    }
  }
  for (int z = 0; z < zones; ++z) {
    const int c = rng.below(side - 1), r = rng.below(side - 1);
    for (int v : {at(c, r), at(c + 1, r), at(c, r + 1)}) {
      arcs.push_back({z, v, 0.0});
      arcs.push_back({v, z, 0.0});
    }
  }
  return with_zones("grid zones", std::move(nodes), std::move(arcs), zones);
}

TEST(Router, ZoneToZoneQueriesAreExactAndBoundedThroughTheConnectors) {
  // Trip tables join zones, so most of a city run's queries start and end at one. A bound
  // joins paths at its end, which a zone may not be; the router joins at the connectors
  // instead (router.cpp, end_times): here that settles 9.7 times fewer nodes than Dijkstra
  // (8.7 before the router walked chains); joining at no zone end settled 5.5 times fewer.
  const ZoneQueries work = expect_same_zone_to_zone(grid_with_free_connectors(), 20, 20, 5);
  EXPECT_LT(work.settled_alt * 7, work.settled_plain)
      << work.settled_alt << " settled, against " << work.settled_plain;
}

TEST(Router, AZeroTimeArcBackIntoTheSourceIsNoTie) {
  // Zone 0 tied to road node 1 by free connectors both ways; 1 -> 2 -> 3. Relaxing 1 finds
  // 0 again at time 0, its own distance: the source must keep no predecessor (the sanitizer
  // suite caught a read of the predecessor's distance at index -1 here).
  const Network g =
      with_zones("free", std::vector<Node>(4),
                 {{0, 1, 0.0}, {1, 0, 0.0}, {1, 2, 1.0}, {2, 1, 1.0}, {2, 3, 1.0}, {3, 2, 1.0}}, 1);
  const Landmarks landmarks(g, g.node_count());
  Router plain(g), alt(g, &landmarks);
  std::vector<int> a, b;
  ASSERT_TRUE(plain.shortest_path(0, 3, {}, &a));
  ASSERT_TRUE(alt.shortest_path(0, 3, {}, &b));
  EXPECT_EQ(a, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(b, a);
}

TEST(Router, ALandmarkAtAZoneBoundsNoTripFromAnotherZone) {
  // Zones L (0), s (1) and d (4); road nodes X (2) and Y (3). L ties to X, s to X and Y, d to Y.
  // L reaches s (a route may end at a zone) but never d (it would have to pass s), while s
  // reaches d by s-Y-d: d(L,d) - d(L,s) is no bound on s's time to d, it is +infinity.
  std::vector<Node> nodes(5);
  std::vector<Arc> arcs;
  const auto both = [&](int a, int b, double t) {
    arcs.push_back({a, b, t});
    arcs.push_back({b, a, t});
  };
  both(0, 2, 1);
  both(1, 2, 1);
  both(1, 3, 1);
  both(4, 3, 1);
  NetworkExtras extras;
  extras.no_through = {1, 1, 0, 0, 1};
  const Network g("zones", nodes, arcs, extras);
  const Landmarks landmarks(g, g.node_count());
  Router plain(g), alt(g, &landmarks);
  std::vector<int> a, b;
  for (int s = 0; s < g.node_count(); ++s) {
    for (int d = 0; d < g.node_count(); ++d) {
      ASSERT_EQ(plain.shortest_path(s, d, {}, &a), alt.shortest_path(s, d, {}, &b))
          << s << " -> " << d;
      ASSERT_EQ(a, b) << s << " -> " << d;
    }
  }
  ASSERT_TRUE(alt.shortest_path(1, 4, {}, &b));
  EXPECT_EQ(b, (std::vector<int>{1, 3, 4}));
}

}  // namespace
}  // namespace loopscope
