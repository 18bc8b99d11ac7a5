#include "sim/node_names.h"

#include <gtest/gtest.h>

namespace loopscope {
namespace {

Network network_with_ids(const std::vector<std::string>& ids) {
  std::vector<Node> nodes;
  for (size_t k = 0; k < ids.size(); ++k) nodes.push_back({ids[k], static_cast<double>(k), 0.0});
  std::vector<Arc> arcs;
  for (int k = 0; k + 1 < static_cast<int>(ids.size()); ++k) {
    arcs.push_back({k, k + 1, 1.0});
    arcs.push_back({k + 1, k, 1.0});
  }
  return Network("ids", std::move(nodes), std::move(arcs));
}

TEST(NodeNames, TheFilesIdsAreTheNames) {
  const NodeNames names(network_with_ids({"n12", "n3", "osm:991"}));
  EXPECT_FALSE(names.numeric());
  EXPECT_EQ(names(0), "n12");
  EXPECT_EQ(names(2), "osm:991");
  EXPECT_EQ(names.list({2, 0}), "osm:991 n12");
  EXPECT_EQ(names.list({}), "-");
  EXPECT_EQ(names(7), "7");  // outside the network: the index, so a message still says which
}

TEST(NodeNames, IdsThatAreOnlyTheIndexShowAsTheNumber) {
  const NodeNames names(network_with_ids({"n0", "n1", "n2"}));
  EXPECT_TRUE(names.numeric());
  EXPECT_EQ(names(1), "1");
  EXPECT_EQ(names.list({2, 1}), "2 1");
  // One id that is not its index's: every node is named by its id.
  const NodeNames mixed(network_with_ids({"n0", "n2", "n1"}));
  EXPECT_FALSE(mixed.numeric());
  EXPECT_EQ(mixed(1), "n2");
  EXPECT_EQ(mixed(0), "n0");
  // TNTP numbers nodes from 1: "1" is node 0.
  EXPECT_EQ(NodeNames(network_with_ids({"1", "2"}))(0), "1");
}

}  // namespace
}  // namespace loopscope
