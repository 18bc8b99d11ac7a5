#include "render/scene/vehicle_path.h"

#include <cmath>

#include <gtest/gtest.h>

#include "replay/state.h"
#include "tests/render/render_fixtures.h"

namespace loopscope {
namespace {

class VehiclePathTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const Status s = Timeline::load(testing::render_trace_path("render_loop"), &timeline_);
    ASSERT_TRUE(s.ok()) << s.message();
  }
  Timeline timeline_;
};

TEST_F(VehiclePathTest, EndsWhereTheStateSaysTheVehicleIs) {
  TraceState state;
  std::vector<PathPoint> path;
  for (double t : {1.0, 3.3, 12.5, 15.0, 21.7, 40.2}) {
    state_at(timeline_, t, &state);
    vehicle_path(timeline_, 0, t - 5.0, t, INFINITY, &path);
    ASSERT_FALSE(path.empty()) << t;
    EXPECT_DOUBLE_EQ(path.back().x, state.vehicles[0].x) << t;
    EXPECT_DOUBLE_EQ(path.back().y, state.vehicles[0].y) << t;
    EXPECT_DOUBLE_EQ(path.back().t, t) << t;
  }
}

TEST_F(VehiclePathTest, PassesThroughTheNodesReachedInOrder) {
  // Vehicle 0: S (0,0) at 0 -> P (10,0) at 2 -> A (20,5) at 4, blocked there until 12.
  std::vector<PathPoint> path;
  vehicle_path(timeline_, 0, 0.0, 10.0, INFINITY, &path);
  ASSERT_EQ(path.size(), 3u);
  EXPECT_DOUBLE_EQ(path[0].x, 0.0);
  EXPECT_DOUBLE_EQ(path[1].x, 10.0);
  EXPECT_DOUBLE_EQ(path[1].t, 2.0);
  EXPECT_DOUBLE_EQ(path[2].x, 20.0);
  EXPECT_DOUBLE_EQ(path[2].y, 5.0);
  EXPECT_DOUBLE_EQ(path[2].t, 10.0) << "standing still: when it was last there";
}

TEST_F(VehiclePathTest, LongMovesAreCutIntoPiecesAndNothingBeforeDeparture) {
  std::vector<PathPoint> path;
  vehicle_path(timeline_, 0, 0.0, 2.0, 0.5, &path);  // S -> P in 2 s: four pieces
  ASSERT_EQ(path.size(), 5u);
  EXPECT_DOUBLE_EQ(path[1].x, 2.5);
  EXPECT_DOUBLE_EQ(path[1].t, 0.5);
  vehicle_path(timeline_, 1, 0.0, 0.9, INFINITY, &path);  // vehicle 1 departs at 1 s
  EXPECT_TRUE(path.empty());
}

}  // namespace
}  // namespace loopscope
