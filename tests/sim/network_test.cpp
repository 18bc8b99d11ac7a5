#include "sim/network.h"

#include <gtest/gtest.h>

namespace loopscope {
namespace {

TEST(Network, CsrKeepsArcsPerTailAndCountsTwoWaySegments) {
  Network g("t", {{"a", 0, 0}, {"b", 1, 0}, {"c", 2, 0}},
            {{0, 1, 1.0}, {1, 0, 1.0}, {1, 2, 2.0}, {0, 2, 5.0}});
  EXPECT_EQ(g.first_out(0), 0);
  EXPECT_EQ(g.first_out(1), 2);
  EXPECT_EQ(g.head(0), 1);
  EXPECT_EQ(g.head(1), 2);
  EXPECT_EQ(g.two_way_segment_count(), 1);
  EXPECT_DOUBLE_EQ(g.arc_travel_s(1, 2), 2.0);
  EXPECT_LT(g.arc_travel_s(2, 1), 0.0);
  EXPECT_TRUE(reachable(g, 0, 2));
  EXPECT_FALSE(reachable(g, 2, 0));
  EXPECT_FALSE(strongly_connected(g));
}

TEST(Network, CheckRefusesBadGraphs) {
  EXPECT_FALSE(check_network({}, {}).ok());
  EXPECT_NE(check_network({{"a", 0, 0}, {"a", 1, 0}}, {}).message().find("duplicate"),
            std::string::npos);
  EXPECT_FALSE(check_network({{"a", 0, 0}}, {{0, 3, 1.0}}).ok());
  EXPECT_FALSE(check_network({{"a", 0, 0}, {"b", 0, 0}}, {{0, 1, 0.0}}).ok());
  EXPECT_TRUE(check_network({{"a", 0, 0}, {"b", 0, 0}}, {{0, 1, 0.5}}).ok());
}

}  // namespace
}  // namespace loopscope
