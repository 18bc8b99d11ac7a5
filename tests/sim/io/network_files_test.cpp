#include "sim/io/network_files.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sim/base/input_limits.h"
#include "sim/io/graphml.h"
#include "sim/io/network_json.h"
#include "tests/sim/io/network_test_support.h"

namespace loopscope {
namespace {

using namespace loopscope::testing;

TEST(NetworkFiles, LoadNetworkPicksTheFormatByContent) {
  Network from_graphml;
  ASSERT_TRUE(load_network(data_path("three_nodes.graphml"), &from_graphml).ok());
  EXPECT_EQ(from_graphml.arc_count(), 3);
  Network from_json;
  ASSERT_TRUE(load_network(data_path("three_nodes.json"), &from_json).ok());
  EXPECT_EQ(from_json.arc_count(), 5);

  Network g;
  const Status s = load_network(data_path("bad/not_xml.graphml"), &g);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("not_xml.graphml:1: unknown network format"), std::string::npos)
      << s.message();
  // Errors inside a file are the same whichever entry point read it.
  Network h;
  const Status direct = load_graphml(data_path("bad/unknown_target.graphml"), &h);
  const Status sniffed = load_network(data_path("bad/unknown_target.graphml"), &h);
  EXPECT_EQ(direct.message(), sniffed.message());
  const Status json_direct = load_network_json(data_path("bad/to_out_of_range.json"), &h);
  const Status json_sniffed = load_network(data_path("bad/to_out_of_range.json"), &h);
  EXPECT_EQ(json_direct.message(), json_sniffed.message());
}

TEST(NetworkFiles, MissingFileNamesThePath) {
  Network g;
  const Status s = load_network(data_path("no_such_network.graphml"), &g);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("no_such_network.graphml"), std::string::npos) << s.message();
  EXPECT_EQ(g.node_count(), 0);
}

// ---------------------------------------------------------------------------------------
// Both writers

TEST_F(NetworkFilesTest, WritersAreDeterministicAndReplaceTheOldFile) {
  const Network g = TrickyTwoWayNetwork();
  for (const char* name : {"a.graphml", "a.json"}) {
    SCOPED_TRACE(name);
    const bool graphml = std::string(name).ends_with(".graphml");
    auto save = [&](const Network& n, const std::string& p) {
      return graphml ? save_graphml(n, p) : save_network_json(n, p);
    };
    ASSERT_TRUE(save(OneWayNetwork(), Path(name)).ok());
    ASSERT_TRUE(save(g, Path(name)).ok());  // over an existing file
    const std::string first = read_text(Path(name));
    ASSERT_TRUE(save(g, Path("b")).ok());
    EXPECT_EQ(first, read_text(Path("b")));
    fs::remove(Path("b"));
    Network back;
    ASSERT_TRUE(load_network(Path(name), &back).ok());
    ExpectSameNetwork(g, back);
  }
}

TEST_F(NetworkFilesTest, SavingWhereNoFileCanBeMadeNamesThePathAndLeavesNothing) {
  const std::string path = Path("no/such/dir/net.graphml");
  for (bool graphml : {true, false}) {
    const Status s =
        graphml ? save_graphml(OneWayNetwork(), path) : save_network_json(OneWayNetwork(), path);
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.message().find(path), std::string::npos) << s.message();
    EXPECT_EQ(s.message().rfind("cannot write " + path + ": ", 0), 0u) << s.message();
    EXPECT_FALSE(fs::exists(path));
    EXPECT_FALSE(fs::exists(path + ".tmp"));
  }
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(NetworkFilesTest, WritersRefuseWhatTheLoadersWouldRefuse) {
  const Network zero("z", {{"a", 0, 0}, {"b", 1, 0}}, {{0, 1, 0.0}});
  const Network control("c", {{"a\x01", 0, 0}}, {});
  const std::string path = Path("net.graphml");
  EXPECT_FALSE(save_graphml(zero, path).ok());
  EXPECT_FALSE(save_network_json(zero, path).ok());
  const Status s = save_graphml(control, path);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("control characters"), std::string::npos) << s.message();
  EXPECT_TRUE(fs::is_empty(dir_));
}

// ---------------------------------------------------------------------------------------
// Limits on untrusted input (sim/base/input_limits.h)

TEST_F(NetworkFilesTest, AFileOverTheSizeLimitIsRefusedBeforeItIsRead) {
  const std::string path = Path("huge.graphml");
  { std::ofstream(path) << "<"; }
  fs::resize_file(path, (uint64_t{256} << 20) + 1);  // sparse: nothing is written
  Network g("sentinel", {{"s", 1.0, 2.0}}, {});
  const Status s = load_network(path, &g);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message(),
            path + ": the network file is 268435457 bytes, larger than the limit (limit 256 MiB)");
  EXPECT_EQ(g.name(), "sentinel");
}

TEST(NetworkFiles, CheckNetworkRefusesMoreNodesOrArcsThanTheLimits) {
  // The counts come first: no id is hashed, no arc looked at, before they pass.
  std::vector<Node> nodes(limits::kMaxNodes + 1, Node{"", 0.0, 0.0});
  Status s = check_network(nodes, {}, "big.json");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message(), "big.json: 1000001 nodes (limit 1000000)");
  nodes.resize(2);
  nodes[0].id = "a";
  nodes[1].id = "b";
  const std::vector<Arc> arcs(static_cast<size_t>(limits::kMaxArcs) + 1, Arc{0, 1, 1.0});
  s = check_network(nodes, arcs, "big.json");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message(), "big.json: 10000001 arcs (limit 10000000)");
}

}  // namespace
}  // namespace loopscope
