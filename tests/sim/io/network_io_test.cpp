#include "sim/io/network_io.h"

#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sim/base/input_limits.h"

namespace loopscope {
namespace {

namespace fs = std::filesystem;

std::string data_path(const std::string& relative) {
  return std::string(LOOPSCOPE_TEST_DATA) + "/networks/" + relative;
}

uint64_t bits(double v) { return std::bit_cast<uint64_t>(v); }

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Exact comparison: the writers promise bit-identical doubles, so EXPECT_DOUBLE_EQ is too lax.
void ExpectSameNetwork(const Network& a, const Network& b) {
  EXPECT_EQ(a.name(), b.name());
  ASSERT_EQ(a.node_count(), b.node_count());
  for (int v = 0; v < a.node_count(); ++v) {
    SCOPED_TRACE("node " + std::to_string(v));
    EXPECT_EQ(a.node(v).id, b.node(v).id);
    EXPECT_EQ(bits(a.node(v).x), bits(b.node(v).x));
    EXPECT_EQ(bits(a.node(v).y), bits(b.node(v).y));
  }
  ASSERT_EQ(a.arc_count(), b.arc_count());
  for (int i = 0; i < a.arc_count(); ++i) {
    SCOPED_TRACE("arc " + std::to_string(i));
    EXPECT_EQ(a.arcs()[i].from, b.arcs()[i].from);
    EXPECT_EQ(a.arcs()[i].to, b.arcs()[i].to);
    EXPECT_EQ(bits(a.arcs()[i].travel_s), bits(b.arcs()[i].travel_s));
  }
}

void ExpectArc(const Network& g, int i, int from, int to, double travel_s) {
  SCOPED_TRACE("arc " + std::to_string(i));
  ASSERT_LT(i, g.arc_count());
  EXPECT_EQ(g.arcs()[i].from, from);
  EXPECT_EQ(g.arcs()[i].to, to);
  EXPECT_EQ(bits(g.arcs()[i].travel_s), bits(travel_s))
      << g.arcs()[i].travel_s << " vs " << travel_s;
}

// Doubles that shortest-form printing could get wrong, ids that need XML escaping, -0.0.
Network TrickyTwoWayNetwork() {
  const double third = 1.0 / 3.0;
  std::vector<Node> nodes = {{"25364271", -122.41700000000001, 37.776299999999999},
                             {"a<&>\"'b", 0.1 + 0.2, -0.0},
                             {"n 2", 1e15 + 0.5, third},
                             {"\xC3\xA9t\xC3\xA9", 5e-324, 123456789.123456789}};
  std::vector<Arc> arcs = {{0, 1, 0.1 + 0.2}, {1, 0, 0.1 + 0.2}, {1, 2, third}, {2, 1, third},
                           {2, 3, 1e-300},    {3, 2, 1e-300},    {3, 0, 2.4},   {0, 3, 2.4},
                           {0, 1, 7.0},       {1, 0, 7.0}};  // a parallel segment
  return Network("tricky \"one\" & <two>", std::move(nodes), std::move(arcs));
}

Network OneWayNetwork() {
  std::vector<Node> nodes = {{"a", 0, 0}, {"b", 3, 4}, {"c", 3, 4}};       // b and c coincide
  std::vector<Arc> arcs = {{0, 1, 5.0},       {1, 0, 5.0000000000000009},  // not the same time
                           {1, 2, 0.1 + 0.7}, {2, 0, 1.0 / 7.0},
                           {0, 1, 5.0},       {2, 2, 3.0}};  // parallel, self-loop
  return Network("one-way", std::move(nodes), std::move(arcs));
}

// ---------------------------------------------------------------------------------------
// Loading valid files

TEST(NetworkIo, LoadsUndirectedOsmnxGraphmlAsTwoArcsPerEdge) {
  Network g;
  const Status s = load_graphml(data_path("osmnx_undirected.graphml"), &g);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(g.name(), "osmnx_undirected");  // no graph name: the file's stem
  ASSERT_EQ(g.node_count(), 4);
  EXPECT_EQ(g.node(0).id, "25364271");
  EXPECT_EQ(g.node(3).id, "25364274");
  EXPECT_EQ(g.node(0).x, -122.4170);
  EXPECT_EQ(g.node(0).y, 37.7763);
  ASSERT_EQ(g.arc_count(), 8);
  EXPECT_EQ(g.two_way_segment_count(), 4);
  ExpectArc(g, 0, 0, 1, 12.1);  // travel_time wins over length / speed_kph
  ExpectArc(g, 1, 1, 0, 12.1);
  ExpectArc(g, 2, 1, 2, 200.0 / (40.0 / 3.6));  // length / speed_kph
  ExpectArc(g, 3, 2, 1, 200.0 / (40.0 / 3.6));
  ExpectArc(g, 4, 2, 3, 72.0 / (50.0 / 3.6));  // length at the default 50 km/h
  ExpectArc(g, 5, 3, 2, 72.0 / (50.0 / 3.6));
  ExpectArc(g, 6, 3, 0, 3.75);
  ExpectArc(g, 7, 0, 3, 3.75);
}

TEST(NetworkIo, LoadsDirectedMultiGraphmlKeepingParallelEdges) {
  Network g;
  const Status s = load_graphml(data_path("osmnx_directed.graphml"), &g);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(g.name(), "three corners");
  ASSERT_EQ(g.node_count(), 3);
  EXPECT_EQ(g.node(2).y, -86.6);
  ASSERT_EQ(g.arc_count(), 5);
  ExpectArc(g, 0, 0, 1, 9.0);
  ExpectArc(g, 1, 0, 1, 120.0 / (36.0 / 3.6));  // the parallel edge
  ExpectArc(g, 2, 1, 2, 4.5);                   // travel_s, the name our writer once used
  ExpectArc(g, 3, 2, 0, 72.0 / (50.0 / 3.6));   // directed="false" overrides the graph
  ExpectArc(g, 4, 0, 2, 72.0 / (50.0 / 3.6));
}

TEST(NetworkIo, DefaultSpeedAppliesOnlyToLengthOnlyEdges) {
  Network g;
  NetworkLoadOptions options;
  options.default_speed_kph = 36.0;
  const Status s = load_graphml(data_path("osmnx_directed.graphml"), &g, options);
  ASSERT_TRUE(s.ok()) << s.message();
  ExpectArc(g, 0, 0, 1, 9.0);
  ExpectArc(g, 1, 0, 1, 120.0 / (36.0 / 3.6));
  ExpectArc(g, 3, 2, 0, 72.0 / (36.0 / 3.6));

  options.default_speed_kph = 0.0;
  Network bad;
  const Status refused = load_graphml(data_path("osmnx_directed.graphml"), &bad, options);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.message().find("osmnx_directed.graphml:42:"), std::string::npos)
      << refused.message();
  EXPECT_NE(refused.message().find("default_speed_kph"), std::string::npos);
}

TEST(NetworkIo, GraphmlKeyDefaultsAndForAllKeysApply) {
  const std::string text =
      "<graphml>\n"
      "  <key id=\"x\" attr.name=\"x\"/>\n"  // no `for`: applies to everything
      "  <key id=\"y\" for=\"node\" attr.name=\"y\"><default>7.5</default></key>\n"
      "  <key id=\"len\" for=\"edge\" attr.name=\"length\"/>\n"
      "  <key id=\"v\" for=\"edge\" attr.name=\"speed_kph\"><default>72</default></key>\n"
      "  <graph edgedefault=\"undirected\">\n"
      "    <node id=\"a\"><data key=\"x\">1</data></node>\n"
      "    <node id=\"b\"><data key=\"x\">2</data><data key=\"y\">-1</data></node>\n"
      "    <edge source=\"a\" target=\"b\"><data key=\"len\">100</data></edge>\n"
      "    <edge source=\"b\" target=\"a\" directed=\"true\">\n"
      "      <data key=\"len\">100</data><data key=\"v\">36</data></edge>\n"
      "  </graph>\n"
      "</graphml>\n";
  Network g;
  const Status s = parse_graphml(text, "mem.graphml", &g);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(g.name(), "mem");
  EXPECT_EQ(g.node(0).y, 7.5);
  EXPECT_EQ(g.node(1).y, -1.0);
  ASSERT_EQ(g.arc_count(), 3);
  ExpectArc(g, 0, 0, 1, 100.0 / (72.0 / 3.6));
  ExpectArc(g, 1, 1, 0, 100.0 / (72.0 / 3.6));
  ExpectArc(g, 2, 1, 0, 100.0 / (36.0 / 3.6));
}

TEST(NetworkIo, LoadsJsonWithTwoWayArcsAndStringEndpoints) {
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

TEST(NetworkIo, JsonReadsTheTraceHeaderNetworkObject) {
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
  const Status again = parse_network_json(network_to_json(g).dump(), "header", &back);
  ASSERT_TRUE(again.ok()) << again.message();
  ExpectSameNetwork(g, back);
}

TEST(NetworkIo, LoadNetworkPicksTheFormatByContent) {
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
}

TEST(NetworkIo, MissingFileNamesThePath) {
  Network g;
  const Status s = load_network(data_path("no_such_network.graphml"), &g);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("no_such_network.graphml"), std::string::npos) << s.message();
  EXPECT_EQ(g.node_count(), 0);
}

// ---------------------------------------------------------------------------------------
// Malformed input: every message names file, line and problem; *out stays as it was.

struct BadInput {
  const char* file;  // under tests/data/networks/bad/
  int line;
  std::vector<std::string> words;
};

void PrintTo(const BadInput& c, std::ostream* os) { *os << c.file; }

class NetworkIoBadFile : public ::testing::TestWithParam<BadInput> {};

TEST_P(NetworkIoBadFile, NamesFileLineAndProblemAndLeavesOutputAlone) {
  const BadInput& c = GetParam();
  const std::string path = data_path(std::string("bad/") + c.file);
  ASSERT_TRUE(fs::exists(path)) << path;
  Network g("sentinel", {{"s", 1.0, 2.0}}, {});
  const bool graphml = fs::path(path).extension() == ".graphml";
  const Status s = graphml ? load_graphml(path, &g) : load_network_json(path, &g);
  ASSERT_FALSE(s.ok()) << "loaded " << c.file;
  const std::string& m = s.message();
  EXPECT_NE(m.find(std::string(c.file) + ":" + std::to_string(c.line) + ": "), std::string::npos)
      << m;
  for (const std::string& w : c.words) EXPECT_NE(m.find(w), std::string::npos) << w << " in: " << m;
  EXPECT_EQ(g.name(), "sentinel");
  EXPECT_EQ(g.node_count(), 1);
  EXPECT_EQ(g.arc_count(), 0);
}

const BadInput kBadGraphml[] = {
    {"not_xml.graphml", 1, {"not XML"}},
    {"syntax.graphml", 10, {"XML syntax error"}},
    {"wrong_root.graphml", 2, {"<gexf>", "expected <graphml>"}},
    {"no_graph.graphml", 2, {"no <graph>"}},
    {"empty_graph.graphml", 8, {"empty graph", "no <node>"}},
    {"node_without_id.graphml", 10, {"node without id"}},
    {"duplicate_node.graphml", 11, {"duplicate node id 'n1'", "first at line 10"}},
    {"missing_y.graphml", 11, {"node 'n2'", "missing y"}},
    {"x_nan.graphml", 10, {"node 'n1': x:", "finite", "'NaN'"}},
    {"y_inf.graphml", 10, {"node 'n1': y:", "finite", "'-inf'"}},
    {"x_not_number.graphml", 10, {"node 'n1': x:", "not a number", "'ten'"}},
    {"x_out_of_range.graphml", 10, {"node 'n1': x:", "out of the range", "'1e999'"}},
    {"unknown_target.graphml", 13, {"edge 'e1': target 'n99' is not a node"}},
    {"unknown_source.graphml", 13, {"edge #1: source 'x' is not a node"}},
    {"missing_source.graphml", 12, {"edge 'e0'", "missing source"}},
    {"no_length.graphml", 14, {"edge 'e2'", "missing length and travel_time"}},
    {"negative_length.graphml", 12, {"edge 'e0': length:", "> 0", "'-10'"}},
    {"nan_length.graphml", 12, {"edge 'e0': length:", "finite", "'nan'"}},
    {"zero_travel_time.graphml", 13, {"edge 'e1': travel_time:", "> 0", "'0'"}},
    {"inf_travel_time.graphml", 13, {"edge 'e1': travel_time:", "finite", "'inf'"}},
    {"speed_not_number.graphml", 14, {"edge 'e2': speed_kph:", "not a number", "'fast'"}},
    {"undeclared_key.graphml", 11, {"node 'n2'", "data key 'x'", "not declared"}},
    {"wrong_domain_key.graphml", 11, {"data key 'd2'", "declared for edge, not node"}},
    {"bad_edgedefault.graphml", 8, {"edgedefault", "'sideways'"}},
    {"bad_directed.graphml", 12, {"edge 'e0'", "directed", "'yes'"}},
    // The limits on untrusted input (sim/input_limits.h).
    {"limit_coordinate.graphml",
     10,
     {"node 'n1': y: '-2e20' is too large (limit 1000000000000000000)"}},
    {"limit_length.graphml",
     12,
     {"edge 'e0': length: '1e20' is too large (limit 1000000000000000000)"}},
    {"limit_travel_time.graphml",
     12,
     {"edge 'e0': travel time length / speed (1e+15 m at 50 km/h) is too large (limit "
      "1000000000 s)"}},
};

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
    // The limits on untrusted input (sim/input_limits.h).
    {"limit_coordinate.json", 4, {"nodes[1].x: 1e+20 is too large (limit 1000000000000000000)"}},
    {"limit_travel_s.json", 9, {"arcs[1].travel_s: 5000000000 is too large (limit 1000000000)"}},
    {"limit_too_deep.json", 4, {"JSON nesting deeper than 64 (limit 64)"}},
};

std::string CaseName(const ::testing::TestParamInfo<BadInput>& info) {
  std::string name = info.param.file;
  for (char& ch : name) {
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  }
  return name;
}

INSTANTIATE_TEST_SUITE_P(NetworkIoGraphml, NetworkIoBadFile, ::testing::ValuesIn(kBadGraphml),
                         CaseName);
INSTANTIATE_TEST_SUITE_P(NetworkIoJson, NetworkIoBadFile, ::testing::ValuesIn(kBadJson), CaseName);

struct BadText {
  const char* label;
  bool graphml;
  std::string text;
  int line;
  std::vector<std::string> words;
};

TEST(NetworkIo, MalformedTextNamesLineAndProblem) {
  const std::string deep = std::string(20000, '[') + std::string(20000, ']');
  const BadText cases[] = {
      {"empty graphml", true, "", 1, {"not XML", "empty"}},
      {"crlf lines",
       true,
       "<graphml>\r\n<key id=\"x\" for=\"node\" attr.name=\"x\"/>\r\n<graph>\r\n"
       "<node id=\"a\"><data key=\"x\">1</data></node>\r\n</graph></graphml>\r\n",
       4,
       {"node 'a'", "missing y"}},
      {"bom",
       true,
       "\xEF\xBB\xBF<graphml>\n<graph><node/></graph></graphml>",
       2,
       {"node without id"}},
      {"key without id",
       true,
       "<graphml>\n<key for=\"node\"/>\n</graphml>",
       2,
       {"<key> without id"}},
      {"duplicate key",
       true,
       "<graphml>\n<key id=\"k\"/>\n<key id=\"k\"/>\n</graphml>",
       3,
       {"duplicate key id 'k'", "first at line 2"}},
      {"repeated data",
       true,
       "<graphml><key id=\"x\" attr.name=\"x\"/><key id=\"y\" attr.name=\"y\"/>\n<graph>\n"
       "<node id=\"a\"><data key=\"x\">1</data><data key=\"y\">1</data>\n"
       "<data key=\"x\">2</data></node></graph></graphml>",
       4,
       {"node 'a'", "more than one value for x", "first at line 3"}},
      {"unclosed", true, "<graphml>\n<graph>\n", 2, {"XML syntax error"}},
      {"empty json", false, "", 1, {"JSON syntax error"}},
      {"deep json", false, deep, 1, {"JSON nesting deeper than 64 (limit 64)"}},
      {"underflow is zero",
       false,
       "{\"nodes\":[{\"id\":\"a\",\"x\":0,\"y\":0}],\n\"arcs\":[{\"from\":0,\"to\":0,\n"
       "\"travel_s\":1e-400}]}",
       3,
       {"arcs[0].travel_s: must be a number > 0"}},
      {"escaped key",
       false,
       "{\"n\\u006fdes\": [\n  {\"id\": \"a\", \"x\": 0, \"y\": 0},\n  {\"id\": \"b\", \"x\": 1}\n"
       "], \"arcs\": []}",
       3,
       {"nodes[1].y: missing"}},
      {"overflow in version", false, "{\"version\":\n1e400}", 2, {"version:", "overflows"}},
  };
  for (const BadText& c : cases) {
    SCOPED_TRACE(c.label);
    const std::string name = c.graphml ? "inline.graphml" : "inline.json";
    Network g;
    const Status s =
        c.graphml ? parse_graphml(c.text, name, &g) : parse_network_json(c.text, name, &g);
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.message().find(name + ":" + std::to_string(c.line) + ": "), std::string::npos)
        << s.message();
    for (const std::string& w : c.words) {
      EXPECT_NE(s.message().find(w), std::string::npos) << w << " in: " << s.message();
    }
    EXPECT_EQ(g.node_count(), 0);
  }
}

// ---------------------------------------------------------------------------------------
// Writers

class NetworkIoFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    // One directory per test and process: ctest may run tests in parallel.
    dir_ = fs::path(::testing::TempDir()) /
           ("loopscope_network_io_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  bool OnlyFileIs(const std::string& name) const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_)) names.push_back(e.path().filename());
    return names == std::vector<std::string>{name};
  }
  fs::path dir_;
};

TEST_F(NetworkIoFiles, GraphmlRoundTripOfTwoWayNetworkIsBitIdentical) {
  const Network g = TrickyTwoWayNetwork();
  const std::string path = Path("net.graphml");
  const Status saved = save_graphml(g, path);
  ASSERT_TRUE(saved.ok()) << saved.message();
  EXPECT_TRUE(OnlyFileIs("net.graphml"));  // no .tmp left over
  const std::string text = read_text(path);
  EXPECT_NE(text.find("edgedefault=\"undirected\""), std::string::npos);
  size_t edges = 0;
  for (size_t at = text.find("<edge "); at != std::string::npos; at = text.find("<edge ", at + 1)) {
    ++edges;
  }
  EXPECT_EQ(edges, 5u);  // one per two-way segment

  Network back;
  const Status loaded = load_network(path, &back);
  ASSERT_TRUE(loaded.ok()) << loaded.message();
  ExpectSameNetwork(g, back);
}

TEST_F(NetworkIoFiles, GraphmlRoundTripOfOneWayNetworkIsBitIdentical) {
  const Network g = OneWayNetwork();
  const std::string path = Path("net.graphml");
  const Status saved = save_graphml(g, path);
  ASSERT_TRUE(saved.ok()) << saved.message();
  EXPECT_NE(read_text(path).find("edgedefault=\"directed\""), std::string::npos);
  EXPECT_TRUE(OnlyFileIs("net.graphml"));
  Network back;
  const Status loaded = load_graphml(path, &back);
  ASSERT_TRUE(loaded.ok()) << loaded.message();
  ExpectSameNetwork(g, back);
}

TEST_F(NetworkIoFiles, GraphmlPairsEachArcWithTheEarliestReverseAfterIt) {
  // Forward arcs first, reverses after: the file is undirected, and loading gives the
  // documented order, each forward arc followed by its reverse.
  const Network g("pairs", {{"a", 0, 0}, {"b", 1, 0}, {"c", 2, 0}},
                  {{0, 1, 1.0}, {1, 2, 2.0}, {1, 0, 1.0}, {2, 1, 2.0}});
  const std::string path = Path("pairs.graphml");
  ASSERT_TRUE(save_graphml(g, path).ok());
  EXPECT_NE(read_text(path).find("edgedefault=\"undirected\""), std::string::npos);
  Network back;
  ASSERT_TRUE(load_graphml(path, &back).ok());
  ASSERT_EQ(back.arc_count(), 4);
  ExpectArc(back, 0, 0, 1, 1.0);
  ExpectArc(back, 1, 1, 0, 1.0);
  ExpectArc(back, 2, 1, 2, 2.0);
  ExpectArc(back, 3, 2, 1, 2.0);
}

TEST_F(NetworkIoFiles, JsonRoundTripIsBitIdentical) {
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

TEST_F(NetworkIoFiles, WritersAreDeterministicAndReplaceTheOldFile) {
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

TEST_F(NetworkIoFiles, JsonErrorLinesPointIntoWrittenFiles) {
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

TEST_F(NetworkIoFiles, SavingWhereNoFileCanBeMadeNamesThePathAndLeavesNothing) {
  const std::string path = Path("no/such/dir/net.graphml");
  for (bool graphml : {true, false}) {
    const Status s =
        graphml ? save_graphml(OneWayNetwork(), path) : save_network_json(OneWayNetwork(), path);
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.message().find(path), std::string::npos) << s.message();
    EXPECT_FALSE(fs::exists(path));
    EXPECT_FALSE(fs::exists(path + ".tmp"));
  }
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(NetworkIoFiles, WritersRefuseWhatTheLoadersWouldRefuse) {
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
// Limits on untrusted input (sim/input_limits.h)

TEST_F(NetworkIoFiles, AFileOverTheSizeLimitIsRefusedBeforeItIsRead) {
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

TEST(NetworkIo, CheckNetworkRefusesMoreNodesOrArcsThanTheLimits) {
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

TEST(NetworkIo, DeeplyNestedXmlAroundTheGraphStillLoads) {
  // pugixml parses and frees without recursion and the reader looks only at fixed depths,
  // so XML needs no nesting limit: 100,000 levels of a foreign element are just skipped.
  std::string text = read_text(data_path("three_nodes.graphml"));
  const size_t graph_end = text.find("</graph>") + 8;
  std::string deep;
  for (int i = 0; i < 100000; ++i) deep += "<x>";
  for (int i = 0; i < 100000; ++i) deep += "</x>";
  text.insert(graph_end, deep);
  Network g;
  const Status s = parse_graphml(text, "deep.graphml", &g);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(g.node_count(), 3);
}

}  // namespace
}  // namespace loopscope
