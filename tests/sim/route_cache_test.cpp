#include "sim/route_cache.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace loopscope
