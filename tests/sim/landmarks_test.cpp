#include "sim/landmarks.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "sim/io/network_files.h"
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

// The mean over random pairs of the landmarks' best lower bound on the time between them,
// as a share of that time (1: exact).
double bound_share(const Network& g, const Landmarks& lm, int pairs) {
  Rng rng(3);
  double sum = 0.0;
  int counted = 0;
  for (int q = 0; q < pairs; ++q) {
    const int s = rng.uniform_int(0, g.node_count() - 1);
    const int d = rng.uniform_int(0, g.node_count() - 1);
    if (s == d || g.no_through(s) || g.no_through(d)) continue;
    const double t = free_flow_times(g, s, false)[static_cast<size_t>(d)];
    if (!std::isfinite(t) || t <= 0.0) continue;
    double best = 0.0;
    for (int k = 0; k < lm.count(); ++k) {
      if (std::isfinite(lm.from_landmark(k, s)) && std::isfinite(lm.from_landmark(k, d))) {
        best = std::max(best, lm.from_landmark(k, d) - lm.from_landmark(k, s));
      }
      if (std::isfinite(lm.to_landmark(k, s)) && std::isfinite(lm.to_landmark(k, d))) {
        best = std::max(best, lm.to_landmark(k, s) - lm.to_landmark(k, d));
      }
    }
    sum += best / t;
    ++counted;
  }
  return counted > 0 ? sum / counted : 0.0;
}

TEST(Landmarks, AvoidSelectionBoundsCityStreetsTighterThanFarthestAlone) {
  // Farthest selection puts every landmark on the network's edge; a city's interior is then
  // bounded loosely (sim/landmarks.h). Berlin-Center, when the networks are at hand.
  const std::string path = std::string(LOOPSCOPE_SHARED_NETWORKS) + "/tntp/berlin-center_net.tntp";
  Network g;
  if (!load_network(path, &g).ok()) GTEST_SKIP() << "no " << path << " (a clone without ../shared)";
  const Landmarks avoid(g), farthest(g, Landmarks::kDefaultCount, Landmarks::Selection::kFarthest);
  EXPECT_EQ(std::vector<int>(avoid.nodes().begin(), avoid.nodes().begin() + 8),
            std::vector<int>(farthest.nodes().begin(), farthest.nodes().begin() + 8))
      << "the first half is farthest selection's";
  for (const Landmarks* lm : {&avoid, &farthest}) {
    for (int k = 0; k < lm->count(); ++k) {
      const int l = lm->nodes()[static_cast<size_t>(k)];
      EXPECT_FALSE(g.no_through(l)) << "a landmark at zone " << l;
      // Each is reached from the first and reaches it: none stands in a pocket behind zones.
      EXPECT_TRUE(std::isfinite(lm->from_landmark(0, l))) << l;
      EXPECT_TRUE(std::isfinite(lm->to_landmark(0, l))) << l;
    }
  }
  const double a = bound_share(g, avoid, 150), f = bound_share(g, farthest, 150);
  EXPECT_GT(a, f) << "avoid " << a << ", farthest alone " << f;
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
