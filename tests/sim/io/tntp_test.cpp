#include "sim/io/tntp.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "sim/components.h"
#include "sim/io/network_files.h"
#include "sim/landmarks.h"
#include "sim/od_demand.h"
#include "sim/router.h"
#include "tests/sim/io/network_test_support.h"

namespace loopscope {
namespace {

using testing::data_path;

std::string shared_tntp(const std::string& name) {
  return std::string(LOOPSCOPE_SHARED_NETWORKS) + "/tntp/" + name;
}

TEST(Tntp, ReadsLinksNodesUnitsAndCentroids) {
  Network g;
  const Status s = load_network(data_path("tntp/tiny_net.tntp"), &g);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(g.name(), "tiny");
  ASSERT_EQ(g.node_count(), 5);
  ASSERT_EQ(g.arc_count(), 9);
  EXPECT_EQ(g.node(3).id, "4");
  EXPECT_EQ(g.node(3).x, 300.0);  // from tiny_node.tntp beside it, metres by default
  EXPECT_TRUE(g.no_through(0));   // zones below <FIRST THRU NODE> 3
  EXPECT_TRUE(g.no_through(1));
  EXPECT_FALSE(g.no_through(2));
  EXPECT_EQ(g.arcs()[6].travel_s, 30.0);             // 0.5 min
  EXPECT_EQ(g.arcs()[0].travel_s, kMinLinkSeconds);  // a connector's 0 min
  EXPECT_EQ(g.arc_length_m(7), 450.0);               // the link's length, not Euclidean 400
  EXPECT_EQ(g.distance_m(3, 4), 450.0);
}

TEST(Tntp, RoutesNeverPassACentroid) {
  Network g;
  ASSERT_TRUE(load_network(data_path("tntp/tiny_net.tntp"), &g).ok());
  const Landmarks landmarks(g);
  Router plain(g), alt(g, &landmarks);
  for (Router* r : {&plain, &alt}) {
    std::vector<int> path;
    ASSERT_TRUE(r->shortest_path(2, 4, {}, &path));  // 3 -> 5 by TNTP number
    EXPECT_EQ(path, (std::vector<int>{2, 3, 4})) << "not the free shortcut through zone 1";
    ASSERT_TRUE(r->shortest_path(0, 1, {}, &path));  // zone 1 -> zone 2
    EXPECT_EQ(path, (std::vector<int>{0, 4, 1}));
  }
}

TEST(Tntp, UnitsCanBeOverridden) {
  NetworkLoadOptions options;
  ASSERT_TRUE(parse_tntp_time_unit("0.01h", &options.tntp).ok());
  ASSERT_TRUE(parse_tntp_length_unit("ft", &options.tntp).ok());
  ASSERT_TRUE(parse_tntp_coordinate_unit("km", &options.tntp).ok());
  Network g;
  ASSERT_TRUE(load_network(data_path("tntp/tiny_net.tntp"), &g, options).ok());
  EXPECT_EQ(g.arcs()[6].travel_s, 0.5 * 36.0);
  EXPECT_EQ(g.arc_length_m(7), 450.0 * 0.3048);
  EXPECT_EQ(g.node(3).x, 300.0 * 1000.0);
  const Status bad = parse_tntp_time_unit("fortnight", &options.tntp);
  EXPECT_EQ(bad.kind(), StatusKind::kInvalidArgument);
  EXPECT_EQ(bad.message(), "TNTP time unit: 'fortnight' is not one of min, h, 0.01h, s");
}

TEST(Tntp, RefusesBadLinesNamingFileLineAndField) {
  struct Case {
    std::string file, message;
  };
  const std::string dir = data_path("tntp/bad/");
  for (const Case& c : std::vector<Case>{
           {"missing_column_net.tntp",
            "missing_column_net.tntp:5: free_flow_time: missing (the line has 4 columns)"},
           {"unknown_node_net.tntp",
            "unknown_node_net.tntp:5: term_node: node '9' is not a node (3 nodes, numbered from "
            "1)"},
           {"node_file_bad_net.tntp",
            "node_file_bad_node.tntp:3: node: '7' is not a node of the network (3 nodes, "
            "numbered from 1)"}}) {
    Network g;
    const Status s = load_network(dir + c.file, &g);
    ASSERT_FALSE(s.ok()) << c.file;
    EXPECT_EQ(s.kind(), StatusKind::kCorrupt);
    EXPECT_EQ(s.message(), dir + c.message);
    EXPECT_EQ(g.node_count(), 0) << "a failed load leaves the network untouched";
  }
}

TEST(Tntp, NodeFileWithoutHeaderAndMissingMetadata) {
  Network g;
  const std::string net = "<NUMBER OF NODES> 2\n<END OF METADATA>\n1 2 9 10 1 ;\n2 1 9 10 1 ;\n";
  ASSERT_TRUE(
      parse_tntp_network(net, "a_net.tntp", "1 0 0 ;\n2 5 5 ;\n", "a_node.tntp", {}, &g).ok());
  EXPECT_EQ(g.node(1).y, 5.0);
  EXPECT_FALSE(g.has_no_through());  // no <FIRST THRU NODE>: every node may be passed
  const Status s =
      parse_tntp_network("<NUMBER OF ZONES> 2\n<END OF METADATA>\n", "b_net.tntp", "", "", {}, &g);
  EXPECT_EQ(s.message(), "b_net.tntp:1: NUMBER OF NODES: missing (the metadata must give it)");
}

TEST(Tntp, TheTripTableBesideTheNetworkIsItsDemand) {
  Network g;
  ASSERT_TRUE(load_network(data_path("tntp/tiny_net.tntp"), &g).ok());
  // Zone 1 -> 2: 30, zone 2 -> 1: 10 (zero flows left out); zones are nodes 0 and 1.
  EXPECT_EQ(g.demand(), (std::vector<OdWeight>{{0, 1, 30.0}, {1, 0, 10.0}}));
  Network plain;
  ASSERT_TRUE(parse_tntp_network("<NUMBER OF NODES> 2\n<END OF METADATA>\n1 2 9 10 1 ;\n",
                                 "a_net.tntp", "", "", {}, &plain)
                  .ok());
  EXPECT_TRUE(plain.demand().empty());
}

TEST(Tntp, ReadsTripTables) {
  TripTable trips;
  ASSERT_TRUE(load_tntp_trips(data_path("tntp/tiny_trips.tntp"), &trips).ok());
  EXPECT_EQ(trips.zones, 2);
  ASSERT_EQ(trips.flows.size(), 2u);  // zero flows left out
  EXPECT_EQ(trips.flows[0].origin, 1);
  EXPECT_EQ(trips.flows[0].destination, 2);
  EXPECT_EQ(trips.flows[0].flow, 30.0);
  EXPECT_EQ(trips.total, 40.0);
  const Status bad = parse_tntp_trips("<NUMBER OF ZONES> 2\n<END OF METADATA>\nOrigin 1\n 3 : 5;\n",
                                      "t_trips.tntp", &trips);
  EXPECT_EQ(bad.message(), "t_trips.tntp:4: destination: '3' is not a zone (1..2)");
}

TEST(OdDemand, DrawsInProportionToFlowDeterministically) {
  Network g;
  ASSERT_TRUE(load_network(data_path("tntp/tiny_net.tntp"), &g).ok());
  TripTable trips;
  ASSERT_TRUE(load_tntp_trips(data_path("tntp/tiny_trips.tntp"), &trips).ok());
  std::vector<OdWeight> weights;
  ASSERT_TRUE(od_weights_from_trips(g, trips, &weights).ok());
  OdDemand demand;
  ASSERT_TRUE(OdDemand::create(g, weights, &demand).ok());
  EXPECT_EQ(demand.total_flow(), 40.0);
  const std::vector<VehicleSpec> a = draw_od_vehicles(demand, 4000, 10.0, 7);
  const std::vector<VehicleSpec> b = draw_od_vehicles(demand, 4000, 10.0, 7);
  ASSERT_EQ(a.size(), 4000u);
  int one_to_two = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].source, b[i].source);
    EXPECT_EQ(a[i].depart_s, b[i].depart_s);
    EXPECT_GE(a[i].depart_s, 0.0);
    EXPECT_LT(a[i].depart_s, 10.0);
    if (a[i].source == 0 && a[i].destination == 1) ++one_to_two;
  }
  EXPECT_NEAR(one_to_two / 4000.0, 0.75, 0.03);  // 30 of 40
  EXPECT_NE(draw_od_vehicles(demand, 50, 10.0, 8)[0].depart_s, a[0].depart_s);
}

TEST(OdDemand, LeavesOutPairsOutsideTheLargestComponent) {
  // 0 <-> 1 <-> 2 and 3 -> 0 (3 cannot be reached back).
  const Network g("parts", {{"a", 0, 0}, {"b", 1, 0}, {"c", 2, 0}, {"d", 3, 0}},
                  {{0, 1, 1}, {1, 0, 1}, {1, 2, 1}, {2, 1, 1}, {3, 0, 1}});
  OdDemand demand;
  ASSERT_TRUE(OdDemand::create(g, {{3, 2, 100.0}, {0, 2, 1.0}, {1, 1, 5.0}}, &demand).ok());
  ASSERT_EQ(demand.pairs().size(), 1u);
  EXPECT_EQ(demand.pairs()[0].source, 0);
  const Status none = OdDemand::create(g, {{3, 2, 1.0}}, &demand);
  EXPECT_EQ(none.kind(), StatusKind::kInvalidArgument);
}

TEST(Tntp, BerlinCenterLoadsWithItsCentroidsAndDemand) {
  const std::string net = shared_tntp("berlin-center_net.tntp");
  if (!std::filesystem::exists(net)) GTEST_SKIP() << net << " is absent (../shared/networks)";
  Network g;
  ASSERT_TRUE(load_network(net, &g).ok());
  EXPECT_EQ(g.node_count(), 12981);
  EXPECT_EQ(g.arc_count(), 28376);
  int centroids = 0;
  for (int v = 0; v < g.node_count(); ++v) centroids += g.no_through(v) ? 1 : 0;
  EXPECT_EQ(centroids, 865);
  TripTable trips;
  ASSERT_TRUE(load_tntp_trips(shared_tntp("berlin-center_trips.tntp"), &trips).ok());
  EXPECT_NEAR(trips.total, 168222.302, 0.01);
  std::vector<OdWeight> weights;
  ASSERT_TRUE(od_weights_from_trips(g, trips, &weights).ok());
  OdDemand demand;
  ASSERT_TRUE(OdDemand::create(g, weights, &demand).ok());
  const std::vector<int> largest = largest_component_nodes(g);
  std::vector<char> in(static_cast<size_t>(g.node_count()), 0);
  for (int v : largest) in[v] = 1;
  for (const VehicleSpec& v : draw_od_vehicles(demand, 1000, 10.0, 1)) {
    EXPECT_TRUE(in[v.source] && in[v.destination]);
    EXPECT_TRUE(g.no_through(v.source) && g.no_through(v.destination)) << "trips are zone to zone";
  }
}

}  // namespace
}  // namespace loopscope
