#include "sim/io/osm_import.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <utility>

#include "sim/components.h"
#include "sim/io/osm_roads.h"

namespace loopscope {
namespace {

std::string osm_data(const std::string& name) {
  return std::string(LOOPSCOPE_TEST_DATA) + "/osm/" + name;
}

std::string shared_osm(const std::string& name) {
  return std::string(LOOPSCOPE_SHARED_NETWORKS) + "/osm/" + name;
}

using M = std::map<std::string, std::string>;

class Tags : public OsmTags {
 public:
  explicit Tags(std::map<std::string, std::string> tags) : tags_(std::move(tags)) {}
  const char* get(const char* key) const override {
    const auto it = tags_.find(key);
    return it == tags_.end() ? nullptr : it->second.c_str();
  }

 private:
  std::map<std::string, std::string> tags_;
};

TEST(OsmRoads, DriveFilterTakesRoadsAndLeavesPathsServiceAndPrivate) {
  EXPECT_TRUE(is_road(Tags(M{{"highway", "residential"}}), OsmWayFilter::kDrive));
  EXPECT_TRUE(is_road(Tags(M{{"highway", "primary"}}), OsmWayFilter::kDrive));
  EXPECT_FALSE(is_road(Tags(M{{"highway", "footway"}}), OsmWayFilter::kDrive));
  EXPECT_FALSE(is_road(Tags(M{{"highway", "service"}}), OsmWayFilter::kDrive));
  EXPECT_TRUE(is_road(Tags(M{{"highway", "service"}}), OsmWayFilter::kDriveService));
  EXPECT_FALSE(
      is_road(Tags(M{{"highway", "residential"}, {"access", "private"}}), OsmWayFilter::kDrive));
  EXPECT_FALSE(
      is_road(Tags(M{{"highway", "residential"}, {"motor_vehicle", "no"}}), OsmWayFilter::kDrive));
  EXPECT_FALSE(is_road(Tags(M{{"building", "yes"}}), OsmWayFilter::kDrive));
  EXPECT_TRUE(is_road(Tags(M{{"building", "yes"}}), OsmWayFilter::kEveryWay));
  EXPECT_TRUE(is_road(Tags(M{{"highway", "track"}}), OsmWayFilter::kDrivePrivate));
}

TEST(OsmRoads, OneWayRules) {
  const auto dir = [](M t) { return way_direction(Tags(std::move(t)), OsmWayFilter::kDrive); };
  EXPECT_EQ(dir({{"highway", "residential"}}), OsmDirection::kBoth);
  for (const char* v : {"yes", "true", "1"}) {
    EXPECT_EQ(dir({{"highway", "residential"}, {"oneway", v}}), OsmDirection::kForward) << v;
  }
  EXPECT_EQ(dir({{"highway", "residential"}, {"oneway", "-1"}}), OsmDirection::kBackward);
  EXPECT_EQ(dir({{"highway", "residential"}, {"junction", "roundabout"}}), OsmDirection::kForward);
  EXPECT_EQ(dir({{"highway", "motorway"}}), OsmDirection::kForward);
  EXPECT_EQ(dir({{"highway", "motorway"}, {"oneway", "no"}}), OsmDirection::kBoth);
}

TEST(OsmRoads, MaxspeedUnitsNoneNationalDefaultsAndHighwayDefaults) {
  EXPECT_EQ(parse_maxspeed("50"), 50.0);
  EXPECT_EQ(parse_maxspeed("50 km/h"), 50.0);
  EXPECT_NEAR(*parse_maxspeed("30 mph"), 30 * 1.609344, 1e-9);
  EXPECT_EQ(parse_maxspeed("none"), 130.0);
  EXPECT_EQ(parse_maxspeed("50;30"), 40.0);
  EXPECT_TRUE(parse_maxspeed("DE:urban").has_value());
  EXPECT_EQ(*parse_maxspeed("DE:urban"), 50.0);
  EXPECT_FALSE(parse_maxspeed("walk").has_value());
  EXPECT_GT(default_speed_kph("motorway"), default_speed_kph("residential"));
  EXPECT_EQ(default_speed_kph("no-such-type"), 40.0);
  EXPECT_EQ(way_speed_kph(Tags(M{{"highway", "residential"}, {"maxspeed", "walk"}})),
            default_speed_kph("residential"));
}

TEST(OsmImport, SmallPbfIsProjectedSimplifiedAndStronglyConnected) {
  Network g;
  OsmImportReport report;
  const Status s = import_osm(osm_data("small.osm.pbf"), {}, &g, &report);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_GT(g.node_count(), 1);
  EXPECT_LT(g.node_count(), report.raw_nodes) << "degree-2 chains are simplified";
  EXPECT_TRUE(strongly_connected_components(g).count() == 1);
  EXPECT_EQ(g.projection().from, "EPSG:4326");
  EXPECT_EQ(g.projection().to.rfind("EPSG:326", 0), 0u) << g.projection().to;  // UTM north
  bool some_shape = false;
  for (int a = 0; a < g.arc_count(); ++a) {
    EXPECT_GT(g.arcs()[a].travel_s, 0.0);
    // A shape is at least as long as the straight line between its ends.
    const Node& u = g.node(g.arcs()[a].from);
    const Node& v = g.node(g.arcs()[a].to);
    EXPECT_GE(g.arc_length_m(a) + 1e-6, std::hypot(u.x - v.x, u.y - v.y));
    some_shape = some_shape || !g.arc_via(a).empty();
  }
  EXPECT_TRUE(some_shape);
}

TEST(OsmImport, KeepAllKeepsMoreThanTheLargestComponent) {
  OsmImportOptions all;
  all.component = OsmComponent::kAll;
  Network strong, every;
  ASSERT_TRUE(import_osm(osm_data("small.osm.pbf"), {}, &strong).ok());
  ASSERT_TRUE(import_osm(osm_data("small.osm.pbf"), all, &every).ok());
  EXPECT_GE(every.node_count(), strong.node_count());
}

TEST(OsmImport, BadFilesAreRefusedAndNothingIsProduced) {
  Network g;
  const Status truncated = import_osm(osm_data("bad/truncated.osm.pbf"), {}, &g);
  EXPECT_EQ(truncated.kind(), StatusKind::kCorrupt);
  EXPECT_EQ(truncated.message(), osm_data("bad/truncated.osm.pbf") +
                                     ": not a complete OSM file (PBF error: unexpected EOF)");
  EXPECT_EQ(g.node_count(), 0);
  const Status missing = import_osm("/no/such/city.osm.pbf", {}, &g);
  EXPECT_FALSE(missing.ok());
  EXPECT_NE(missing.message().find("/no/such/city.osm.pbf"), std::string::npos);
}

// The independent check: OSMnx 1.2.3's graph_from_xml of this extract (every way, largest
// weakly connected component, simplified) has 1,010 nodes and 2,153 edges.
TEST(OsmImport, MatchesOsmnxOnAguascalientes) {
  const std::string pbf = shared_osm("aguascalientes.osm.pbf");
  if (!std::filesystem::exists(pbf)) GTEST_SKIP() << pbf << " is absent (../shared/networks)";
  OsmImportOptions osmnx;
  osmnx.filter = OsmWayFilter::kEveryWay;
  osmnx.component = OsmComponent::kLargestWeak;
  Network g;
  ASSERT_TRUE(import_osm(pbf, osmnx, &g).ok());
  EXPECT_EQ(g.node_count(), 1010);
  EXPECT_EQ(g.arc_count(), 2153);
  // The drive filter and the strongly connected default keep a subset.
  Network drive;
  ASSERT_TRUE(import_osm(pbf, {}, &drive).ok());
  EXPECT_LT(drive.node_count(), g.node_count());
  EXPECT_EQ(strongly_connected_components(drive).count(), 1);
}

// The extract `make city` imports (assets/networks/README.md): OSM XML, every car road.
TEST(OsmImport, TheShippedExtractImports) {
  const std::string osm =
      std::string(LOOPSCOPE_TEST_DATA) + "/../../assets/networks/osmnx-planet-10.068-48.135.osm";
  OsmImportOptions every_car_road;
  every_car_road.filter = OsmWayFilter::kDrivePrivate;
  Network g;
  OsmImportReport report;
  ASSERT_TRUE(import_osm(osm, every_car_road, &g, &report).ok());
  EXPECT_EQ(report.osm_nodes, 281);
  EXPECT_EQ(report.osm_ways, 56);
  EXPECT_EQ(g.node_count(), 21);
  EXPECT_EQ(g.arc_count(), 40);
  EXPECT_EQ(g.projection().to, "EPSG:32632");  // 10.07 E: UTM zone 32
  EXPECT_EQ(strongly_connected_components(g).count(), 1);
}

}  // namespace
}  // namespace loopscope
