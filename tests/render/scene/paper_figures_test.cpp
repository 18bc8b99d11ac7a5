// Figures 2 and 4 from the small fixed traces: what they choose to show, their golden
// images (Cairo, the figures' backend) and their errors.

#include "render/scene/paper_figures.h"

#include <gtest/gtest.h>

#include "render/cairo/cairo_canvas.h"
#include "replay/state.h"
#include "tests/render/golden_image.h"
#include "tests/render/render_fixtures.h"

namespace loopscope {
namespace {

class PaperFiguresTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(load_font_set(std::string(LOOPSCOPE_ASSET_DIR) + "/fonts", &fonts_).ok());
    ASSERT_TRUE(Timeline::load(testing::render_trace_path("render_loop"), &loop_).ok());
    ASSERT_TRUE(Timeline::load(testing::render_trace_path("render_grid"), &grid_).ok());
  }
  RgbaImage raster(const DrawList& list) {
    CairoCanvas canvas(fonts_);
    canvas.rasterize(list, scale_for_dpi(100));
    return canvas.rgba();
  }
  FontSet fonts_;
  Timeline loop_, grid_;
};

TEST_F(PaperFiguresTest, Figure4FollowsTheLoopThroughItsSteps) {
  Figure4Plan plan;
  const Status s = plan_figure4(loop_, Figure4Options(), &plan);
  ASSERT_TRUE(s.ok()) << s.message();
  ASSERT_TRUE(plan.has_episode);
  EXPECT_TRUE(plan.episode.oscillation());
  EXPECT_EQ(plan.vehicles, (std::vector<int>{0, 1})) << "the two looping vehicles";
  for (size_t k = 1; k < 6; ++k) EXPECT_GT(plan.times[k], plan.times[k - 1]) << k;
  // The story the paper's caption tells: on its way to A, leaving A and then B on new
  // routes, back towards A, blocked at A again, leaving B again.
  TraceState state;
  const auto status_at = [&](size_t k) {
    state_at(loop_, plan.times[k], &state);
    return state.vehicles[0];
  };
  EXPECT_EQ(status_at(0).status, VehiclePhase::kMoving);
  EXPECT_EQ(status_at(1).status, VehiclePhase::kBacktracking);
  EXPECT_EQ(status_at(1).from, testing::kRenderLoopA);
  EXPECT_EQ(status_at(2).from, testing::kRenderLoopB);
  EXPECT_EQ(status_at(3).status, VehiclePhase::kMoving);
  EXPECT_EQ(status_at(3).to, testing::kRenderLoopA);
  EXPECT_EQ(status_at(4).status, VehiclePhase::kBlocked);
  EXPECT_EQ(status_at(4).node, testing::kRenderLoopA);
  EXPECT_NE(figure4_caption(loop_, plan, 4).find("blocked at node 2"), std::string::npos)
      << figure4_caption(loop_, plan, 4);
}

// Named for `ctest -R golden`.
class golden_figures : public PaperFiguresTest {};

TEST_F(golden_figures, Figure4OfTheLoopTrace) {
  Figure4Plan plan;
  ASSERT_TRUE(plan_figure4(loop_, Figure4Options(), &plan).ok());
  DrawList list;
  ASSERT_TRUE(figure4(loop_, fonts_, plan, Figure4Options(), &list).ok());
  EXPECT_TRUE(testing::matches_golden(raster(list), "frames/figure4_loop"));
}

TEST_F(golden_figures, Figure2OfTheGridTraceAndItsChosenVehicles) {
  const std::vector<int> chosen = figure2_vehicles(grid_, 4);
  ASSERT_EQ(chosen.size(), 4u);
  for (size_t k = 1; k < chosen.size(); ++k) EXPECT_LT(chosen[k - 1], chosen[k]);
  Figure2Options options;
  options.node_labels = true;
  DrawList list;
  ASSERT_TRUE(figure2(grid_, fonts_, options, &list).ok());
  EXPECT_TRUE(testing::matches_golden(raster(list), "frames/figure2_grid"));
}

TEST_F(PaperFiguresTest, GivenTimesAndVehiclesAreUsedAndCheckedAndATraceWithoutLoopsIsRefused) {
  Figure4Options options;
  options.times = {1, 2, 3, 4, 5, 6};
  options.vehicles = {1};
  Figure4Plan plan;
  ASSERT_TRUE(plan_figure4(loop_, options, &plan).ok());
  EXPECT_EQ(plan.vehicles, (std::vector<int>{1}));
  EXPECT_EQ(plan.times[5], 6.0);
  options.times = {1, 2, 3};
  Status s = plan_figure4(loop_, options, &plan);
  EXPECT_NE(s.message().find("six times"), std::string::npos) << s.message();
  options.times = {1, 2, 3, 4, 5, 500};
  s = plan_figure4(loop_, options, &plan);
  EXPECT_NE(s.message().find("outside the run"), std::string::npos) << s.message();
  options = Figure4Options();
  options.vehicles = {7};
  s = plan_figure4(loop_, options, &plan);
  EXPECT_NE(s.message().find("no such vehicle"), std::string::npos) << s.message();
  s = plan_figure4(grid_, Figure4Options(), &plan);  // Config 6: memory, no loops
  EXPECT_NE(s.message().find("no routing loop"), std::string::npos) << s.message();
}

}  // namespace
}  // namespace loopscope
