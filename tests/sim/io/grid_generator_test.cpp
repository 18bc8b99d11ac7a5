#include "sim/io/grid_generator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sim/components.h"
#include "tests/sim/io/network_test_support.h"

namespace loopscope {
namespace {

TEST(GridGenerator, MakesAConnectedJitteredGridOfTwoWayStreets) {
  GridGeneratorOptions o;
  o.columns = 12;
  o.rows = 9;
  o.seed = 7;
  ASSERT_TRUE(check_grid_options(o).ok());
  const Network g = generate_grid_network(o);
  EXPECT_EQ(g.name(), "grid12x9");
  EXPECT_EQ(g.node_count(), 12 * 9);
  EXPECT_EQ(g.arc_count(), 2 * (11 * 9 + 8 * 12));
  EXPECT_EQ(g.two_way_segment_count(), 11 * 9 + 8 * 12);
  EXPECT_EQ(strongly_connected_components(g).count(), 1);
  EXPECT_EQ(g.node(9 * 3 + 2).id, "c3r2");  // column-major
  EXPECT_NEAR(g.node(9 * 3 + 2).x, 300.0, 15.0 + 1e-9);
  EXPECT_NEAR(g.node(9 * 3 + 2).y, 200.0, 15.0 + 1e-9);
}

TEST(GridGenerator, IsSeeded) {
  GridGeneratorOptions o;
  o.columns = 20;
  o.rows = 20;
  const Network a = generate_grid_network(o), b = generate_grid_network(o);
  testing::ExpectSameNetwork(a, b);
  o.seed = 2;
  const Network c = generate_grid_network(o);
  EXPECT_NE(testing::bits(a.node(5).x), testing::bits(c.node(5).x));
}

TEST(GridGenerator, ArterialsAreFaster) {
  GridGeneratorOptions o;
  o.columns = 9;
  o.rows = 2;
  o.seed = 3;
  const Network g = generate_grid_network(o);
  // Column 0 is an arterial (every 8th), column 1 a local street: compare their
  // seconds per metre for the segment from row 0 to row 1.
  const auto pace = [&](int c) {
    const int a = c * 2, b = c * 2 + 1;
    return g.arc_travel_s(a, b) / std::hypot(g.node(b).x - g.node(a).x, g.node(b).y - g.node(a).y);
  };
  EXPECT_LT(pace(0), pace(1));
}

TEST(GridGenerator, RefusesTooSmallOrTooLargeGridsAndParsesSizes) {
  GridGeneratorOptions o;
  o.columns = 1;
  o.rows = 5;
  EXPECT_EQ(check_grid_options(o).message(),
            "grid generator: the grid needs at least 2 x 2 nodes (got 1 x 5)");
  o.columns = 100000;
  o.rows = 100000;
  EXPECT_EQ(check_grid_options(o).kind(), StatusKind::kInvalidArgument);
  int w = 0, h = 0;
  EXPECT_TRUE(parse_grid_size("320x200", &w, &h));
  EXPECT_EQ(w, 320);
  EXPECT_EQ(h, 200);
  for (const char* bad : {"320", "x5", "5x", "0x5", "5x-1", "10by10", "3x4x5"}) {
    EXPECT_FALSE(parse_grid_size(bad, &w, &h)) << bad;
  }
}

}  // namespace
}  // namespace loopscope
