// `loopscope network info` as a user runs it: what it says of a network's coordinates.

#include <gtest/gtest.h>

#include <string>

#include "tests/cli/cli_support.h"

namespace loopscope {
namespace {

using testing::run_loopscope;

std::string network(const std::string& name) {
  return std::string(LOOPSCOPE_TEST_SOURCE) + "/data/networks/" + name;
}

// OSMnx writes lon/lat with crs epsg:4326 (projected on load) or, after ox.project_graph,
// metres with a projected crs (taken as they are).
TEST(NetworkInfo, SaysWhetherTheCoordinatesWereProjectedOrGivenInMetres) {
  const auto degrees = run_loopscope("network info " + network("osmnx_undirected.graphml"));
  ASSERT_EQ(degrees.exit_code, 0) << degrees.err;
  EXPECT_NE(degrees.out.find("projected from epsg:4326 to EPSG:32610\n"), std::string::npos)
      << degrees.out;
  EXPECT_EQ(degrees.out.find("as the file gives them"), std::string::npos) << degrees.out;

  const auto metres = run_loopscope("network info " + network("osmnx_directed.graphml"));
  ASSERT_EQ(metres.exit_code, 0) << metres.err;
  EXPECT_NE(metres.out.find("coordinates in metres of epsg:32610, as the file gives them\n"),
            std::string::npos)
      << metres.out;
  EXPECT_EQ(metres.out.find("projected from"), std::string::npos) << metres.out;

  const auto plain = run_loopscope("network info " + network("three_nodes.json"));
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_EQ(plain.out.find("projected"), std::string::npos) << plain.out;
  EXPECT_EQ(plain.out.find("coordinates in metres"), std::string::npos) << plain.out;
}

}  // namespace
}  // namespace loopscope
