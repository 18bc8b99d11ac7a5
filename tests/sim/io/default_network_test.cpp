// The shipped default network (assets/networks/paper86.graphml) is exactly what the
// committed seeded generator makes, and has the counts docs/model.md gives ("The default network").

#include <gtest/gtest.h>

#include "sim/io/network_files.h"
#include "sim/io/network_generator.h"
#include "sim/scenario.h"

namespace loopscope {
namespace {

const std::string kShipped = std::string(LOOPSCOPE_ASSET_DIR) + "/networks/paper86.graphml";

TEST(DefaultNetwork, ShippedFileHasThePapersCounts) {
  Network g;
  const Status s = load_network(kShipped, &g);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(g.name(), "paper86");
  EXPECT_EQ(g.node_count(), 86);
  EXPECT_EQ(g.two_way_segment_count(), 161);
  EXPECT_EQ(g.arc_count(), 322);
  EXPECT_TRUE(strongly_connected(g));
  EXPECT_FALSE(west_nodes(g).empty());
  EXPECT_FALSE(east_nodes(g).empty());
}

TEST(DefaultNetwork, ShippedFileIsTheGeneratorsOutputBitForBit) {
  Network shipped;
  ASSERT_TRUE(load_network(kShipped, &shipped).ok());
  const Network made = generate_network();
  ASSERT_EQ(shipped.node_count(), made.node_count());
  for (int v = 0; v < made.node_count(); ++v) {
    EXPECT_EQ(shipped.node(v).id, made.node(v).id);
    EXPECT_EQ(shipped.node(v).x, made.node(v).x) << v;
    EXPECT_EQ(shipped.node(v).y, made.node(v).y) << v;
  }
  ASSERT_EQ(shipped.arc_count(), made.arc_count());
  for (int a = 0; a < made.arc_count(); ++a) {
    EXPECT_EQ(shipped.arcs()[a].from, made.arcs()[a].from) << a;
    EXPECT_EQ(shipped.arcs()[a].to, made.arcs()[a].to) << a;
    EXPECT_EQ(shipped.arcs()[a].travel_s, made.arcs()[a].travel_s) << a;
  }
}

}  // namespace
}  // namespace loopscope
