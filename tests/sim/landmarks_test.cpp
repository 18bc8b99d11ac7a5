#include "sim/landmarks.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "sim/io/network_generator.h"
#include "sim/rng.h"

namespace loopscope {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(Landmarks, TimesAreExactFreeFlowTimesBothWays) {
  const Network g = generate_network();
  const Landmarks lm(g, 4);
  ASSERT_EQ(lm.count(), 4);
  ASSERT_EQ(lm.node_count(), g.node_count());
  for (int k = 0; k < lm.count(); ++k) {
    const int l = lm.nodes()[static_cast<size_t>(k)];
    const std::vector<double> out = free_flow_times(g, l, false);
    const std::vector<double> back = free_flow_times(g, l, true);
    EXPECT_EQ(lm.from_landmark(k, l), 0.0);
    for (int v = 0; v < g.node_count(); ++v) {
      EXPECT_EQ(lm.from_landmark(k, v), out[v]);
      EXPECT_EQ(lm.to_landmark(k, v), back[v]);
      EXPECT_EQ(lm.from_row(v)[k], out[v]);
    }
  }
}

TEST(Landmarks, AreDistinctSpreadAndAFunctionOfTheNetwork) {
  const Network g = generate_network();
  const Landmarks a(g), b(g);
  EXPECT_EQ(a.count(), Landmarks::kDefaultCount);
  EXPECT_EQ(a.nodes(), b.nodes());
  std::vector<int> sorted = a.nodes();
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(std::unique(sorted.begin(), sorted.end()), sorted.end());
  // The first one is on the rim of the grid: farthest from node 0 (the south-west corner).
  const Node& first = g.node(a.nodes()[0]);
  EXPECT_TRUE(first.x > 0.8 * g.max_x() || first.y > 0.8 * g.max_y()) << first.id;
}

TEST(Landmarks, FewNodesGiveFewLandmarksAndUnreachableIsInfinite) {
  // 0 <-> 1 -> 2: the largest component is {0, 1}; 2 cannot get back.
  const Network g("tail", {{"a", 0, 0}, {"b", 1, 0}, {"c", 2, 0}},
                  {{0, 1, 1.0}, {1, 0, 1.0}, {1, 2, 1.0}});
  const Landmarks lm(g);
  ASSERT_EQ(lm.count(), 2);
  for (int k = 0; k < 2; ++k) {
    EXPECT_NE(lm.nodes()[static_cast<size_t>(k)], 2);
    EXPECT_EQ(lm.to_landmark(k, 2), kInf);
    EXPECT_TRUE(std::isfinite(lm.from_landmark(k, 2)));
  }
}

}  // namespace
}  // namespace loopscope
