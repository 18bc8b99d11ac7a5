#include "sim/route_cache.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "sim/io/network_generator.h"
#include "sim/rng.h"

namespace loopscope {
namespace {

TEST(RouteCache, AnswersExactlyAsTheRouterDoesAndRemembersRepeats) {
  const Network g = generate_network();
  Router plain(g), cached_router(g);
  RouteCache cache(&cached_router, 150);  // fewer than the 200 queries: it gets emptied too
  Rng rng(5);
  std::vector<int> a, b;
  for (int q = 0; q < 3000; ++q) {
    // Few distinct queries, asked many times, as the engine does.
    Rng pick(static_cast<uint64_t>(rng.uniform_int(0, 199)));
    const int s = pick.uniform_int(0, 85), d = pick.uniform_int(0, 85);
    std::vector<int> excluded;
    for (int k = 0; k < pick.uniform_int(0, 6); ++k) excluded.push_back(pick.uniform_int(0, 85));
    std::sort(excluded.begin(), excluded.end());
    excluded.erase(std::unique(excluded.begin(), excluded.end()), excluded.end());
    const bool found_plain = plain.shortest_path(s, d, excluded, &a);
    const bool found_cached = cache.shortest_path(s, d, excluded, &b);
    ASSERT_EQ(found_plain, found_cached) << q;
    ASSERT_EQ(a, b) << q;
  }
  EXPECT_GT(cache.hits(), 1000u);
  EXPECT_GT(cache.misses(), 100u);
}

TEST(RouteCache, StartAndDestinationInTheExclusionSetGiveTheSameAnswer) {
  const Network g = generate_network();
  Router router(g);
  RouteCache cache(&router);
  std::vector<int> with, without;
  const std::vector<int> ex_with{0, 40, 85}, ex_without{40};
  ASSERT_TRUE(cache.shortest_path(0, 85, ex_with, &with));
  ASSERT_TRUE(cache.shortest_path(0, 85, ex_without, &without));
  EXPECT_EQ(with, without);
  EXPECT_EQ(cache.hits(), 1u);  // one key for both
}

TEST(RouteCache, PeekGivesOnlyWhatItHoldsAndAsksNothing) {
  const Network g = generate_network();
  Router plain(g), cached_router(g);
  RouteCache cache(&cached_router);
  std::vector<int> peeked, expected;
  bool found = false;
  const std::vector<int> excluded{40};
  EXPECT_FALSE(cache.peek(0, 85, excluded, &peeked, &found));  // not asked yet
  ASSERT_TRUE(cache.shortest_path(0, 85, excluded, &expected));
  ASSERT_TRUE(cache.peek(0, 85, excluded, &peeked, &found));
  EXPECT_TRUE(found);
  EXPECT_EQ(peeked, expected);
  EXPECT_FALSE(cache.peek(0, 85, {}, &peeked, &found));  // another query
  // A source asked often enough gets a tree: peek answers every destination from it.
  for (int k = 0; k < RouteCache::kTreeAfterQueries; ++k)
    cache.shortest_path(3, 10 + k, {}, &expected);
  for (int d : {2, 50, 85}) {
    ASSERT_TRUE(cache.peek(3, d, {}, &peeked, &found)) << d;
    ASSERT_TRUE(plain.shortest_path(3, d, {}, &expected));
    EXPECT_EQ(peeked, expected) << d;
  }
  EXPECT_EQ(cache.hits() + cache.misses(),
            1u + RouteCache::kTreeAfterQueries);  // peeks not counted
}

TEST(RouteCache, FullTreesStayAndOtherSourcesAskTheRouter) {
  const Network g = generate_network();
  Router plain(g), cached_router(g);
  RouteCache cache(&cached_router, 1 << 16, 2 * static_cast<size_t>(g.node_count()));  // 2 trees
  std::vector<int> a, b;
  bool found = false;
  for (int s : {0, 1, 2}) {
    for (int k = 0; k < 2 * RouteCache::kTreeAfterQueries; ++k) {
      const int d = 10 + k;
      ASSERT_EQ(plain.shortest_path(s, d, {}, &a), cache.shortest_path(s, d, {}, &b));
      ASSERT_EQ(a, b) << s << " -> " << d;
    }
  }
  // Sources 0 and 1 have trees (every destination known); source 2 found no room and was
  // answered by the router, query by query (only what it was asked is held).
  EXPECT_TRUE(cache.peek(0, 80, {}, &b, &found));
  EXPECT_TRUE(cache.peek(1, 80, {}, &b, &found));
  EXPECT_FALSE(cache.peek(2, 80, {}, &b, &found));
  EXPECT_TRUE(cache.peek(2, 10, {}, &b, &found));
}

TEST(RouteCache, FreeQueriesFromTreesAndPrefetchedQueriesAnswerAsTheRouterDoes) {
  const Network g = generate_network();
  Router plain(g), cached_router(g);
  RouteCache cache(&cached_router, 64);
  std::vector<int> a, b;
  // Many queries with nothing excluded from three sources: trees answer most of them.
  for (int q = 0; q < 300; ++q) {
    const int s = q % 3, d = (q * 7) % 86;
    ASSERT_EQ(plain.shortest_path(s, d, {}, &a), cache.shortest_path(s, d, {}, &b)) << q;
    ASSERT_EQ(a, b) << q;
  }
  EXPECT_GT(cache.hits(), 250u);
  // Prefetched on three threads, then asked one by one: the router's answers, from memory.
  Rng rng(9);
  std::vector<RouteCache::Query> queries;
  for (int q = 0; q < 40; ++q) {
    RouteCache::Query one{rng.uniform_int(0, 85), rng.uniform_int(0, 85), {}};
    for (int k = 0; k < 5; ++k) one.excluded.push_back(rng.uniform_int(0, 85));
    std::sort(one.excluded.begin(), one.excluded.end());
    one.excluded.erase(std::unique(one.excluded.begin(), one.excluded.end()), one.excluded.end());
    queries.push_back(one);
  }
  cache.prefetch(queries, 3);
  const size_t misses = cache.misses();
  for (const RouteCache::Query& q : queries) {
    ASSERT_EQ(plain.shortest_path(q.s, q.d, q.excluded, &a),
              cache.shortest_path(q.s, q.d, q.excluded, &b));
    ASSERT_EQ(a, b);
  }
  EXPECT_EQ(cache.misses(), misses) << "every prefetched query is answered from memory";
}

TEST(RouteCache, PrefetchedFreeQueriesAnswerFromMemory) {
  // The engine finds departures' first plans ahead: free queries from sources with no tree.
  const Network g = generate_network();
  Router plain(g), cached_router(g);
  RouteCache cache(&cached_router, 1024);
  std::vector<int> a, b;
  std::vector<RouteCache::Query> queries;
  for (int q = 0; q < 60; ++q) queries.push_back({10 + q % 30, (q * 11) % 86, {}});
  cache.prefetch(queries, 2);
  const size_t misses = cache.misses();
  for (const RouteCache::Query& q : queries) {
    ASSERT_EQ(plain.shortest_path(q.s, q.d, {}, &a), cache.shortest_path(q.s, q.d, {}, &b));
    ASSERT_EQ(a, b);
  }
  EXPECT_EQ(cache.misses(), misses) << "every prefetched free query is answered from memory";
}

}  // namespace
}  // namespace loopscope
