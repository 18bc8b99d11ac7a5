#include "sim/io/network_json_direct.h"

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sim/io/grid_generator.h"
#include "sim/io/network_json.h"
#include "tests/sim/io/network_test_support.h"

namespace loopscope {
namespace {

using testing::ExpectSameNetwork;

// The direct reader takes `text` and gives what the general reader gives, extras included.
void ExpectDirectEqualsGeneral(const std::string& text) {
  Network direct, general;
  ASSERT_TRUE(read_network_json_direct(text, "stem", &direct)) << text.substr(0, 200);
  const Status s = parse_network_json_general(text, "stem.json", &general);
  ASSERT_TRUE(s.ok()) << s.message();
  ExpectSameNetwork(direct, general);
  EXPECT_EQ(direct.extras().arc_via, general.extras().arc_via);
  EXPECT_EQ(direct.extras().arc_length_m, general.extras().arc_length_m);
  EXPECT_EQ(direct.extras().no_through, general.extras().no_through);
  EXPECT_EQ(direct.projection(), general.projection());
}

using DirectTest = testing::NetworkFilesTest;

TEST_F(DirectTest, ReadsWhatTheWriterWritesAsTheGeneralReaderDoes) {
  NetworkExtras extras;
  extras.arc_via = {{{0.5, 1.0}, {0.75, 1.5}}, {}, {}};
  extras.arc_length_m = {3.0, 1.0, 2.5};
  extras.no_through = {1, 0, 0};
  extras.projection = {"epsg:4326", "EPSG:32632"};
  const Network shaped("shaped", {{"a", 0, 0}, {"b", 1, 0}, {"c\xC3\xA9", 1, 1}},
                       {{0, 1, 2.0}, {1, 0, 2.0}, {1, 2, 1.0}}, extras);
  GridGeneratorOptions grid;
  grid.columns = 12;
  grid.rows = 9;
  for (const Network& g : {shaped, testing::OneWayNetwork(), generate_grid_network(grid)}) {
    SCOPED_TRACE(g.name());
    const std::string path = Path("net.json");
    ASSERT_TRUE(save_network_json(g, path).ok());
    ExpectDirectEqualsGeneral(testing::read_text(path));
  }
}

TEST_F(DirectTest, LeavesEscapedTextToTheGeneralReader) {
  // Quotes and ampersands in ids and the name are written escaped.
  const std::string path = Path("tricky.json");
  ASSERT_TRUE(save_network_json(testing::TrickyTwoWayNetwork(), path).ok());
  const std::string text = testing::read_text(path);
  Network direct, through, general;
  EXPECT_FALSE(read_network_json_direct(text, "stem", &direct));
  ASSERT_TRUE(parse_network_json(text, "tricky.json", &through).ok());
  ASSERT_TRUE(parse_network_json_general(text, "tricky.json", &general).ok());
  ExpectSameNetwork(through, general);
}

TEST(NetworkJsonDirect, ReadsHandWrittenFormsTheSameWay) {
  // Integers as coordinates and times (-0 is the integer 0), exponents, string endpoints,
  // members in any order, two-way arcs with shapes, no "name" (the default names it).
  ExpectDirectEqualsGeneral(R"(
    {"nodes":[{"y":-0,"x":1E2,"id":"a"},{"id":"b","x":-0.0,"y":2.5e-3}],
     "version":1,"format":"loopscope-network",
     "arcs":[{"to":"b","from":"a","travel_s":3,"two_way":true,"via":[[1,2],[3,4]]},
             {"from":1,"to":0,"travel_s":0.25,"two_way":false}]}
  )");
}

TEST(NetworkJsonDirect, LeavesToTheGeneralReaderWhatItDoesNotTake) {
  const std::string nodes = R"("nodes":[{"id":"a","x":0,"y":0},{"id":"b","x":1,"y":0}])";
  const std::string arc = R"({"from":0,"to":1,"travel_s":1})";
  // Each is valid (the general reader reads it) or an error (the general reader words it).
  const std::vector<std::string> texts = {
      "{" + nodes + R"(,"arcs":[)" + arc + R"(],"extra":1})",              // an unknown member
      "{" + nodes + R"(,"arcs":[)" + arc + R"(],"name":"a\u0062"})",       // an escape
      R"({"arcs":[)" + arc + "]," + nodes + "}",                           // arcs before nodes
      "{" + nodes + R"(,"arcs":[)" + arc + R"(],"name":"x","name":"y"})",  // a repeat
      R"({"nodes":[{"id":7,"x":0,"y":0}],"arcs":[]})",                     // a number id
      "{" + nodes + R"(,"arcs":[{"from":0,"to":1,"travel_s":-1}]})",       // an error
      "{" + nodes + R"(,"arcs":[{"from":0,"to":1,"travel_s":1e999}]})",    // overflow
      "{" + nodes + R"(,"arcs":[{"from":0,"to":1,"travel_s":01}]})",       // not JSON
      "{" + nodes + R"(,"arcs":[)" + arc + "]} x",                         // trailing text
      R"({"nodes":[{"id":"a","x":0,"y":0},{"id":"a","x":1,"y":0}],"arcs":[]})",  // duplicate
  };
  for (const std::string& text : texts) {
    SCOPED_TRACE(text);
    Network g("untouched", {{"u", 0, 0}}, {});
    EXPECT_FALSE(read_network_json_direct(text, "stem", &g));
    EXPECT_EQ(g.name(), "untouched");
    Network general, through;
    const Status a = parse_network_json_general(text, "t.json", &general);
    const Status b = parse_network_json(text, "t.json", &through);
    EXPECT_EQ(a.ok(), b.ok());
    EXPECT_EQ(a.message(), b.message());
  }
}

}  // namespace
}  // namespace loopscope
