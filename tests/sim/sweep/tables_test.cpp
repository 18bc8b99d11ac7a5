#include <gtest/gtest.h>

#include <cmath>

#include "sim/sweep/tables.h"

namespace loopscope {
namespace {

// A hand-made set of records: 1 vehicle count x 1 obstacle count x 2 patterns x 2 trials,
// configs {2, 4, 6}, with travel = 10 * config + trial + (random ? 100 : 0).
std::vector<RunRecord> records(const SweepGrid& g) {
  std::vector<RunRecord> out;
  for (int64_t c = 0; c < g.cell_count(); ++c) {
    const SweepCell cell = sweep_cell(g, c);
    for (size_t k = 0; k < g.configs.size(); ++k) {
      RunRecord r;
      r.run = c * static_cast<int64_t>(g.configs.size()) + static_cast<int64_t>(k);
      r.cell = c;
      r.vehicles = cell.spec.vehicles;
      r.obstacles = cell.spec.obstacles;
      r.pattern = cell.spec.pattern;
      r.trial = cell.trial;
      r.config = g.configs[k];
      const double base = cell.spec.pattern == Pattern::kRandom ? 100 : 0;
      r.metrics.mean_travel_s = 10.0 * r.config + cell.trial + base;
      r.metrics.mean_wait_s = r.config == 2 ? 0.0 : 1.0;
      r.metrics.mean_recalculations = r.config == 2 ? 0.0 : r.config;
      // Config 4 leaves a quarter of its trips at the horizon; the others finish.
      r.metrics.success_rate = r.config == 4 ? 0.75 : 1.0;
      out.push_back(r);
    }
  }
  return out;
}

SweepGrid grid() {
  SweepGrid g;
  g.vehicles = {15};
  g.obstacles = {6};
  g.configs = {6, 2, 4};
  g.trials = 2;
  return g;
}

TEST(SweepTables, MeansPerConditionAndOverConditions) {
  const SweepGrid g = grid();
  SweepTables t;
  ASSERT_TRUE(build_sweep_tables(g, records(g), &t).ok());
  ASSERT_EQ(t.conditions.size(), 6u);
  const ConditionStats* c = t.find(15, 6, Pattern::kRandom, 4);
  ASSERT_NE(c, nullptr);
  EXPECT_DOUBLE_EQ(c->metrics[kTravel].mean, 140.5);  // trials 140 and 141
  // n = 2: t_{0.975,1} * s / sqrt(2) with s = sqrt(0.5): 12.706 * 0.5
  EXPECT_NEAR(c->metrics[kTravel].hi - c->metrics[kTravel].mean, 12.706204736 * 0.5, 1e-8);
  const ConfigSummary* s = t.find_summary(4);
  ASSERT_NE(s, nullptr);
  EXPECT_DOUBLE_EQ(s->metrics[kTravel].mean, (40 + 41 + 140 + 141) / 4.0);
  EXPECT_EQ(s->conditions, 2);
  // Per trial the mean over both patterns is 90 and 91: CI over those two.
  EXPECT_NEAR(s->metrics[kTravel].lo, 90.5 - 12.706204736 * 0.5, 1e-8);
}

TEST(SweepTables, PaperComparisonsInPercentUndefinedAgainstZero) {
  const SweepGrid g = grid();
  SweepTables t;
  ASSERT_TRUE(build_sweep_tables(g, records(g), &t).ok());
  ASSERT_EQ(t.comparisons.size(), 3u);
  EXPECT_EQ(t.comparisons[0].config, 4);
  EXPECT_EQ(t.comparisons[0].baseline, 2);
  EXPECT_NEAR(t.comparisons[0].percent[kTravel], (90.5 - 70.5) / 70.5 * 100, 1e-9);
  EXPECT_TRUE(std::isnan(t.comparisons[0].percent[kWait]));  // Config 2 waits 0 here
  EXPECT_EQ(t.comparisons[2].config, 6);
  EXPECT_EQ(t.comparisons[2].baseline, 4);
  const std::string md = summary_md(t);
  EXPECT_NE(md.find("| Config 4 vs Config 2 | +28.4% | - |"), std::string::npos) << md;
}

TEST(SweepTables, TablesUseThePapersColumnOrder) {
  EXPECT_EQ(paper_column_order({1, 2, 3, 4, 5, 6}), (std::vector<int>{1, 2, 3, 5, 4, 6}));
  EXPECT_EQ(paper_column_order({6, 4}), (std::vector<int>{4, 6}));
  const SweepGrid g = grid();
  SweepTables t;
  ASSERT_TRUE(build_sweep_tables(g, records(g), &t).ok());
  const std::string md = table1_md(t);
  EXPECT_LT(md.find("Obs (2)"), md.find("Self (4)"));
  EXPECT_LT(md.find("Self (4)"), md.find("Self+OMM (6)"));
  EXPECT_NE(
      md.find(
          "| 15 | 6 | Rand | 120.5 | 0% | 0.0 | 0.0 | 140.5 | 25% | 1.0 | 4.0 | 160.5 | 0% | 1.0 "
          "| 6.0 |"),
      std::string::npos)
      << md;
  const std::string tex = table1_tex(t);
  EXPECT_NE(tex.find("15 & 6 & LR & 20.5 & 0\\% & 0.0 & 0.0 & 40.5 & 25\\% & "), std::string::npos)
      << tex;
  EXPECT_NE(tex.find("\\begin{tabular}{|l|l|l|cccc|cccc|cccc|}"), std::string::npos);
  // Table II says how many trips a travel mean leaves at the horizon.
  const std::string summary = summary_md(t);
  EXPECT_NE(summary.find("| Configuration | Travel time (s) | Unfinished |"), std::string::npos)
      << summary;
  EXPECT_NE(summary.find("| 4. reroute-no-memory | 90.50 | 25.0% |"), std::string::npos) << summary;
}

TEST(SweepTables, RefusesAnIncompleteSetOfRuns) {
  const SweepGrid g = grid();
  std::vector<RunRecord> r = records(g);
  r.pop_back();
  SweepTables t;
  EXPECT_FALSE(build_sweep_tables(g, r, &t).ok());
}

}  // namespace
}  // namespace loopscope
