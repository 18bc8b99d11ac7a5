#include "sim/io/network_json.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sim/base/json_text.h"
#include "sim/io/network_files.h"
#include "tests/sim/io/network_test_support.h"

namespace loopscope {
namespace {

using namespace loopscope::testing;

// ---------------------------------------------------------------------------------------
// Loading valid files

TEST(NetworkJson, LoadsJsonWithTwoWayArcsAndStringEndpoints) {
  Network g;
  const Status s = load_network_json(data_path("small.json"), &g);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(g.name(), "triangle");
  ASSERT_EQ(g.node_count(), 3);
  EXPECT_EQ(g.node(2).id, "c");
  EXPECT_EQ(g.node(2).x, 50.5);
  ASSERT_EQ(g.arc_count(), 4);
  ExpectArc(g, 0, 0, 1, 2.4);
  ExpectArc(g, 1, 1, 0, 2.4);  // two_way: the reverse right after
  ExpectArc(g, 2, 1, 2, 3.5);  // "b" -> "c"
  ExpectArc(g, 3, 2, 0, 1e-3);
}

TEST(NetworkJson, ReadsTheTraceHeaderNetworkObject) {
  // No "format"/"version" there; numeric OSM ids are ids too.
  const std::string text =
      R"({"name":"hdr","nodes":[{"id":25364271,"x":1,"y":2},{"id":"n1","x":3,"y":4}],)"
      R"("arcs":[{"from":"25364271","to":1,"travel_s":2}]})";
  Network g;
  const Status s = parse_network_json(text, "header", &g);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(g.node(0).id, "25364271");
  ExpectArc(g, 0, 0, 1, 2.0);

  Network back;
  const Status again = parse_network_json(json_text(network_to_json(g)), "header", &back);
  ASSERT_TRUE(again.ok()) << again.message();
  ExpectSameNetwork(g, back);
}

// ---------------------------------------------------------------------------------------
// A member of a parsed document (the trace header's "network"): the same reader, the same
// checks; messages name the field path instead of a line.

Status read_member(const std::string& text, Network* out) {
  const nlohmann::json doc = nlohmann::json::parse(text);
  return read_network_json(doc.at("network"), "header.network", "unnamed", out);
}

TEST(NetworkJson, AMemberReadsAsAFileDoes) {
  const std::string object =
      R"({"name":"hdr","nodes":[{"id":25364271,"x":1,"y":2},{"id":"n1","x":3,"y":4}],)"
      R"("arcs":[{"from":"25364271","to":1,"travel_s":2,"two_way":true}]})";
  Network from_file, from_member;
  ASSERT_TRUE(parse_network_json(object, "net.json", &from_file).ok());
  const Status s = read_member(R"({"network":)" + object + "}", &from_member);
  ASSERT_TRUE(s.ok()) << s.message();
  ExpectSameNetwork(from_file, from_member);

  Network unnamed;
  ASSERT_TRUE(
      read_member(R"({"network":{"nodes":[{"id":"a","x":0,"y":0}],"arcs":[]}})", &unnamed).ok());
  EXPECT_EQ(unnamed.name(), "unnamed");
}

TEST(NetworkJson, AMembersErrorsNameItsFieldPath) {
  struct Case {
    const char* network;
    const char* message;
  };
  const Case cases[] = {
      {R"([1])", "header.network: must be an object (got array)"},
      {R"({"nodes":[{"id":"a","x":0,"y":0}]})", "header.network.arcs: missing"},
      {R"({"nodes":[{"id":"a","x":0,"y":0},{"id":"b","x":"1","y":0}],"arcs":[]})",
       "header.network.nodes[1].x: must be a number (got \"1\")"},
      {R"({"nodes":[{"id":"a","x":0,"y":0},{"id":"a","x":1,"y":0}],"arcs":[]})",
       "header.network.nodes[1].id: duplicate node id 'a' (also header.network.nodes[0])"},
      {R"({"nodes":[{"id":"a","x":0,"y":0}],"arcs":[{"from":0,"to":3,"travel_s":1}]})",
       "header.network.arcs[0].to: node index 3 out of range (1 nodes)"},
      {R"({"nodes":[{"id":"a","x":0,"y":1e20}],"arcs":[]})",
       "header.network.nodes[0].y: 1e+20 is too large (limit 1000000000000000000)"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.network);
    Network g("sentinel", {{"s", 1.0, 2.0}}, {});
    const Status s = read_member(std::string(R"({"network":)") + c.network + "}", &g);
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.message().rfind(c.message, 0), 0u) << s.message();
    EXPECT_EQ(g.name(), "sentinel");
  }
}

// ---------------------------------------------------------------------------------------
// Malformed files: every message names file, line and problem; *out stays as it was.

class NetworkJsonBadFile : public ::testing::TestWithParam<BadInput> {};

TEST_P(NetworkJsonBadFile, NamesFileLineAndProblemAndLeavesOutputAlone) {
  ExpectRefused(GetParam(),
                [](const std::string& path, Network* g) { return load_network_json(path, g); });
}

const BadInput kBadJson[] = {
    {"syntax.json", 4, {"JSON syntax error"}},
    {"truncated.json", 9, {"JSON syntax error", "end of input"}},
    {"trailing_garbage.json", 14, {"JSON syntax error"}},
    {"top_array.json", 2, {"top level must be an object (got array)"}},
    {"missing_nodes.json", 1, {"nodes: missing"}},
    {"missing_arcs.json", 1, {"arcs: missing"}},
    {"nodes_not_array.json", 2, {"nodes: must be an array", "(got {"}},
    {"arcs_not_array.json", 7, {"arcs: must be an array (got 3)"}},
    {"empty_nodes.json", 2, {"nodes: empty graph"}},
    {"node_not_object.json", 3, {"nodes[0]: must be an object", "(got [\"n0\",0,0])"}},
    {"node_missing_x.json", 4, {"nodes[1].x: missing"}},
    {"node_missing_id.json", 4, {"nodes[1].id: missing"}},
    {"node_id_type.json", 5, {"nodes[2].id: must be a non-empty string (got 1.5)"}},
    {"node_y_string.json", 5, {"nodes[2].y: must be a number (got \"10\")"}},
    {"duplicate_id.json", 5, {"nodes[2].id: duplicate node id 'n0'", "nodes[0], line 3"}},
    {"missing_travel_s.json", 9, {"arcs[1].travel_s: missing"}},
    {"negative_travel_s.json", 9, {"arcs[1].travel_s: must be a number > 0 (got -1)"}},
    {"zero_travel_s.json", 8, {"arcs[0].travel_s: must be a number > 0 (got 0)"}},
    {"overflow_travel_s.json", 13, {"arcs[3].travel_s:", "'1e999'", "overflows"}},
    {"string_travel_s.json", 10, {"arcs[2].travel_s: must be a number > 0 (got \"3.0\")"}},
    {"to_out_of_range.json", 9, {"arcs[1].to: node index 7 out of range (3 nodes)"}},
    {"negative_from.json", 8, {"arcs[0].from: node index -1 out of range"}},
    {"unknown_from_id.json", 11, {"arcs[3].from: 'n9' is not a node id"}},
    {"to_float.json", 12, {"arcs[3].to: must be a node index", "(got 2.5)"}},
    {"missing_from.json", 11, {"arcs[3].from: missing"}},
    {"two_way_not_bool.json", 10, {"arcs[2].two_way: must be true or false (got \"yes\")"}},
    {"arc_not_object.json", 9, {"arcs[1]: must be an object"}},
    {"bad_format.json", 1, {"format:", "loopscope-network", "loopscope-trace"}},
    {"bad_version.json", 1, {"version: unsupported version (got 2)"}},
    {"name_not_string.json", 1, {"name: must be a string (got 86)"}},
    // The limits on untrusted input (sim/base/input_limits.h).
    {"limit_coordinate.json", 4, {"nodes[1].x: 1e+20 is too large (limit 1000000000000000000)"}},
    {"limit_travel_s.json", 9, {"arcs[1].travel_s: 5000000000 is too large (limit 1000000000)"}},
    {"limit_too_deep.json", 4, {"JSON nesting deeper than 64 (limit 64)"}},
};

INSTANTIATE_TEST_SUITE_P(NetworkJson, NetworkJsonBadFile, ::testing::ValuesIn(kBadJson), CaseName);

TEST(NetworkJson, MalformedTextNamesLineAndProblem) {
  const std::string deep = std::string(20000, '[') + std::string(20000, ']');
  const BadText cases[] = {
      {"empty json", "", 1, {"JSON syntax error"}},
      {"deep json", deep, 1, {"JSON nesting deeper than 64 (limit 64)"}},
      {"underflow is zero",
       "{\"nodes\":[{\"id\":\"a\",\"x\":0,\"y\":0}],\n\"arcs\":[{\"from\":0,\"to\":0,\n"
       "\"travel_s\":1e-400}]}",
       3,
       {"arcs[0].travel_s: must be a number > 0"}},
      {"escaped key",
       "{\"n\\u006fdes\": [\n  {\"id\": \"a\", \"x\": 0, \"y\": 0},\n  {\"id\": \"b\", \"x\": 1}\n"
       "], \"arcs\": []}",
       3,
       {"nodes[1].y: missing"}},
      {"overflow in version", "{\"version\":\n1e400}", 2, {"version:", "overflows"}},
  };
  for (const BadText& c : cases) {
    ExpectTextRefused(c, "inline.json",
                      [](std::string_view text, const std::string& name, Network* g) {
                        return parse_network_json(text, name, g);
                      });
  }
}

// ---------------------------------------------------------------------------------------
// Writer

using NetworkJsonFiles = NetworkFilesTest;

TEST_F(NetworkJsonFiles, RoundTripIsBitIdentical) {
  for (const Network& g : {TrickyTwoWayNetwork(), OneWayNetwork()}) {
    SCOPED_TRACE(g.name());
    const std::string path = Path("net.json");
    const Status saved = save_network_json(g, path);
    ASSERT_TRUE(saved.ok()) << saved.message();
    EXPECT_TRUE(OnlyFileIs("net.json"));
    Network back;
    const Status loaded = load_network(path, &back);
    ASSERT_TRUE(loaded.ok()) << loaded.message();
    ExpectSameNetwork(g, back);
  }
}

TEST_F(NetworkJsonFiles, ErrorLinesPointIntoWrittenFiles) {
  // One element a line in what we write, so a hand edit gone wrong is easy to find.
  const std::string path = Path("net.json");
  ASSERT_TRUE(save_network_json(OneWayNetwork(), path).ok());
  std::string text = read_text(path);
  const size_t at = text.find("\"travel_s\":0.7999");
  ASSERT_NE(at, std::string::npos) << text;
  text.replace(at, std::string("\"travel_s\":0.7999").size(), "\"travel_s\":-0.7999");
  Network g;
  const Status s = parse_network_json(text, "edited.json", &g);
  ASSERT_FALSE(s.ok());
  const int line =
      1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
  EXPECT_NE(s.message().find("edited.json:" + std::to_string(line) + ": arcs[2].travel_s"),
            std::string::npos)
      << s.message();
}

TEST_F(NetworkJsonFiles, RefusesIdsThatAreNotUtf8) {
  // JSON cannot hold them: written as U+FFFD they would not load back as the same id.
  const Network latin1("l", {{"caf\xE9", 0, 0}}, {});
  const std::string path = Path("net.json");
  const Status s = save_network_json(latin1, path);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message().rfind("cannot write " + path + ": node id", 0), 0u) << s.message();
  EXPECT_NE(s.message().find("not UTF-8"), std::string::npos) << s.message();
  EXPECT_TRUE(fs::is_empty(dir_));
}

}  // namespace
}  // namespace loopscope

namespace loopscope {
namespace {

// The optional members round-trip: shapes, lengths, no-through nodes and the projection.
using ExtrasTest = testing::NetworkFilesTest;

TEST_F(ExtrasTest, ExtrasRoundTripThroughAFile) {
  NetworkExtras extras;
  extras.arc_via = {{{0.5, 1.0}, {0.75, 1.5}}, {}, {}};
  extras.arc_length_m = {3.0, 1.0, 2.5};
  extras.no_through = {1, 0, 0};
  extras.projection = {"epsg:4326", "EPSG:32632"};
  const Network g("shaped", {{"a", 0, 0}, {"b", 1, 0}, {"c", 1, 1}},
                  {{0, 1, 2.0}, {1, 0, 2.0}, {1, 2, 1.0}}, extras);
  const std::string path = Path("shaped.json");
  ASSERT_TRUE(save_network_json(g, path).ok());
  Network back;
  const Status s = load_network_json(path, &back);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(back.extras().arc_via, extras.arc_via);
  EXPECT_EQ(back.extras().arc_length_m, extras.arc_length_m);
  EXPECT_EQ(back.extras().no_through, extras.no_through);
  EXPECT_EQ(back.projection(), extras.projection);
  EXPECT_EQ(back.distance_m(0, 1), 3.0);
  // A two-way arc's reverse gets the shape reversed.
  Network two;
  ASSERT_TRUE(parse_network_json(
                  R"({"nodes":[{"id":"a","x":0,"y":0},{"id":"b","x":2,"y":0}],
                      "arcs":[{"from":0,"to":1,"travel_s":1,"two_way":true,"via":[[1,1]]}]})",
                  "two.json", &two)
                  .ok());
  ASSERT_EQ(two.arc_count(), 2);
  EXPECT_EQ(two.arc_via(1).size(), 1u);
  EXPECT_NEAR(two.arc_length_m(0), 2 * std::sqrt(2.0), 1e-12);
  const Status bad = parse_network_json(
      R"({"nodes":[{"id":"a","x":0,"y":0}],"arcs":[],"no_through":[3]})", "bad.json", &two);
  EXPECT_EQ(bad.message(), "bad.json:1: no_through[0]: must be a node index (1 nodes) (got 3)");
}

}  // namespace
}  // namespace loopscope
