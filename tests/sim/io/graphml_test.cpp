#include "sim/io/graphml.h"

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sim/io/network_files.h"
#include "tests/sim/io/network_test_support.h"

namespace loopscope {
namespace {

using namespace loopscope::testing;

// ---------------------------------------------------------------------------------------
// Loading valid files

TEST(Graphml, LoadsUndirectedOsmnxGraphmlAsTwoArcsPerEdge) {
  Network g;
  const Status s = load_graphml(data_path("osmnx_undirected.graphml"), &g);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(g.name(), "osmnx_undirected");  // no graph name: the file's stem
  ASSERT_EQ(g.node_count(), 4);
  EXPECT_EQ(g.node(0).id, "25364271");
  EXPECT_EQ(g.node(3).id, "25364274");
  // crs epsg:4326 (lon/lat degrees): projected to UTM zone 10N, metres (sim/io/projection.h).
  EXPECT_EQ(g.projection().from, "epsg:4326");
  EXPECT_EQ(g.projection().to, "EPSG:32610");
  EXPECT_NEAR(g.node(0).x, 551341, 1.0);  // -122.4170, 37.7763
  EXPECT_NEAR(g.node(0).y, 4181155.5, 1.0);
  // An independent check of the projection: the great-circle distance between the nodes.
  const auto haversine = [](double lon1, double lat1, double lon2, double lat2) {
    const double r = 6371008.8, rad = 3.14159265358979323846 / 180;
    const double a = std::pow(std::sin((lat2 - lat1) * rad / 2), 2) +
                     std::cos(lat1 * rad) * std::cos(lat2 * rad) *
                         std::pow(std::sin((lon2 - lon1) * rad / 2), 2);
    return 2 * r * std::asin(std::sqrt(a));
  };
  const double great_circle = haversine(-122.4170, 37.7763, -122.4160, 37.7771);
  const double straight = std::hypot(g.node(1).x - g.node(0).x, g.node(1).y - g.node(0).y);
  EXPECT_NEAR(straight / great_circle, 1.0, 0.003);  // UTM's scale and the sphere's error
  // The edge's geometry is kept: one point between its ends, reversed on the reverse arc.
  ASSERT_EQ(g.arc_via(0).size(), 1u);
  ASSERT_EQ(g.arc_via(1).size(), 1u);
  EXPECT_EQ(g.arc_via(0)[0], g.arc_via(1)[0]);
  EXPECT_GT(g.arc_length_m(0), straight);  // the road bends
  EXPECT_EQ(g.distance_m(0, 1), g.arc_length_m(0));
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

TEST(Graphml, LoadsDirectedMultiGraphmlKeepingParallelEdges) {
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

TEST(Graphml, DefaultSpeedAppliesOnlyToLengthOnlyEdges) {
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

TEST(Graphml, KeyDefaultsAndForAllKeysApply) {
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

// ---------------------------------------------------------------------------------------
// Malformed input: every message names file, line and problem; *out stays as it was.

class GraphmlBadFile : public ::testing::TestWithParam<BadInput> {};

TEST_P(GraphmlBadFile, NamesFileLineAndProblemAndLeavesOutputAlone) {
  ExpectRefused(GetParam(),
                [](const std::string& path, Network* g) { return load_graphml(path, g); });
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
    {"unknown_crs.graphml",
     8,
     {"crs: unknown coordinate reference system 'epsg:999999' (PROJ does not know it)"}},
    // The limits on untrusted input (sim/base/input_limits.h).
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

INSTANTIATE_TEST_SUITE_P(Graphml, GraphmlBadFile, ::testing::ValuesIn(kBadGraphml), CaseName);

TEST(Graphml, AnUnknownCrsIsRefusedWithTheExactMessage) {
  Network g;
  const std::string path = data_path("bad/unknown_crs.graphml");
  const Status s = load_graphml(path, &g);
  EXPECT_EQ(s.kind(), StatusKind::kCorrupt);
  EXPECT_EQ(s.message(), path +
                             ":8: crs: unknown coordinate reference system 'epsg:999999' (PROJ "
                             "does not know it)");
  // A projected CRS in metres is kept as it is.
  Network utm;
  ASSERT_TRUE(load_graphml(data_path("osmnx_directed.graphml"), &utm).ok());
  EXPECT_EQ(utm.projection().to, "epsg:32610");
  EXPECT_EQ(utm.node(1).x, 100.0);
}

TEST(Graphml, MalformedTextNamesLineAndProblem) {
  const BadText cases[] = {
      {"empty graphml", "", 1, {"not XML", "empty"}},
      {"crlf lines",
       "<graphml>\r\n<key id=\"x\" for=\"node\" attr.name=\"x\"/>\r\n<graph>\r\n"
       "<node id=\"a\"><data key=\"x\">1</data></node>\r\n</graph></graphml>\r\n",
       4,
       {"node 'a'", "missing y"}},
      {"bom", "\xEF\xBB\xBF<graphml>\n<graph><node/></graph></graphml>", 2, {"node without id"}},
      {"key without id", "<graphml>\n<key for=\"node\"/>\n</graphml>", 2, {"<key> without id"}},
      {"duplicate key",
       "<graphml>\n<key id=\"k\"/>\n<key id=\"k\"/>\n</graphml>",
       3,
       {"duplicate key id 'k'", "first at line 2"}},
      {"repeated data",
       "<graphml><key id=\"x\" attr.name=\"x\"/><key id=\"y\" attr.name=\"y\"/>\n<graph>\n"
       "<node id=\"a\"><data key=\"x\">1</data><data key=\"y\">1</data>\n"
       "<data key=\"x\">2</data></node></graph></graphml>",
       4,
       {"node 'a'", "more than one value for x", "first at line 3"}},
      {"unclosed", "<graphml>\n<graph>\n", 2, {"XML syntax error"}},
  };
  for (const BadText& c : cases) {
    ExpectTextRefused(c, "inline.graphml",
                      [](std::string_view text, const std::string& name, Network* g) {
                        return parse_graphml(text, name, g);
                      });
  }
}

TEST(Graphml, DeeplyNestedXmlAroundTheGraphStillLoads) {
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

// ---------------------------------------------------------------------------------------
// Writer

using GraphmlFiles = NetworkFilesTest;

TEST_F(GraphmlFiles, RoundTripOfTwoWayNetworkIsBitIdentical) {
  const Network g = TrickyTwoWayNetwork();
  const std::string path = Path("net.graphml");
  const Status saved = save_graphml(g, path);
  ASSERT_TRUE(saved.ok()) << saved.message();
  EXPECT_TRUE(OnlyFileIs("net.graphml"));  // no temporary file left over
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

TEST_F(GraphmlFiles, RoundTripOfOneWayNetworkIsBitIdentical) {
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

TEST_F(GraphmlFiles, PairsEachArcWithTheEarliestReverseAfterIt) {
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

TEST_F(GraphmlFiles, RefusesControlCharactersXmlCannotHold) {
  const Network control("c", {{"a\x01", 0, 0}}, {});
  const std::string path = Path("net.graphml");
  const Status s = save_graphml(control, path);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("control characters"), std::string::npos) << s.message();
  EXPECT_EQ(s.message().rfind("cannot write " + path + ": ", 0), 0u) << s.message();
  EXPECT_TRUE(fs::is_empty(dir_));
}

}  // namespace
}  // namespace loopscope

namespace loopscope {
namespace {

using ShapesTest = testing::NetworkFilesTest;

TEST_F(ShapesTest, ShapesAndTheProjectedCrsSurviveASaveAndALoad) {
  Network g;
  ASSERT_TRUE(load_graphml(testing::data_path("osmnx_undirected.graphml"), &g).ok());
  const std::string path = Path("projected.graphml");
  ASSERT_TRUE(save_graphml(g, path).ok());
  Network back;
  const Status s = load_graphml(path, &back);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(back.projection().to, "EPSG:32610");  // metres now: kept as they are
  ASSERT_EQ(back.arc_count(), g.arc_count());
  for (int a = 0; a < g.arc_count(); ++a) {
    ASSERT_EQ(back.arc_via(a).size(), g.arc_via(a).size()) << a;
    for (size_t k = 0; k < g.arc_via(a).size(); ++k) EXPECT_EQ(back.arc_via(a)[k], g.arc_via(a)[k]);
    EXPECT_EQ(back.arcs()[a].travel_s, g.arcs()[a].travel_s);
  }
  for (int v = 0; v < g.node_count(); ++v) EXPECT_EQ(back.node(v).x, g.node(v).x);
}

}  // namespace
}  // namespace loopscope
