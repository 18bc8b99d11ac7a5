#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <functional>
#include <set>
#include <tuple>

#include "sim/sweep/grid.h"
#include "sim/sweep/shard.h"

namespace loopscope {
namespace {

TEST(SweepGrid, PaperGridHas36CellsAnd216Runs) {
  const SweepGrid g;
  EXPECT_EQ(g.condition_count(), 12);
  EXPECT_EQ(g.cell_count(), 36);
  EXPECT_EQ(g.run_count(), 216);
  EXPECT_TRUE(check_grid(g).ok());
}

TEST(SweepGrid, CellsFollowGridOrderTrialInnermost) {
  const SweepGrid g;
  const SweepCell first = sweep_cell(g, 0);
  EXPECT_EQ(first.spec.vehicles, 15);
  EXPECT_EQ(first.spec.obstacles, 6);
  EXPECT_EQ(first.spec.pattern, Pattern::kLeftRight);
  EXPECT_EQ(first.trial, 0);
  const SweepCell c4 = sweep_cell(g, 4);  // trials 0..2 of 15/6/LR, then 15/6/random
  EXPECT_EQ(c4.spec.pattern, Pattern::kRandom);
  EXPECT_EQ(c4.trial, 1);
  EXPECT_EQ(c4.condition, 1);
  const SweepCell last = sweep_cell(g, 35);
  EXPECT_EQ(last.spec.vehicles, 55);
  EXPECT_EQ(last.spec.obstacles, 20);
  EXPECT_EQ(last.spec.pattern, Pattern::kRandom);
  EXPECT_EQ(last.trial, 2);
  EXPECT_EQ(last.condition, 11);
  // Every (vehicles, obstacles, pattern, trial) appears exactly once.
  std::set<std::tuple<int, int, int, int>> seen;
  for (int64_t c = 0; c < g.cell_count(); ++c) {
    const SweepCell cell = sweep_cell(g, c);
    seen.insert(
        {cell.spec.vehicles, cell.spec.obstacles, static_cast<int>(cell.spec.pattern), cell.trial});
  }
  EXPECT_EQ(seen.size(), 36u);
}

TEST(SweepGrid, RefusesImpossibleGridsNamingTheField) {
  struct Case {
    std::function<void(SweepGrid*)> edit;
    const char* field;
  };
  const std::vector<Case> cases = {
      {[](SweepGrid* g) { g->trials = 0; }, "trials: must be at least 1 (got 0)"},
      {[](SweepGrid* g) { g->vehicles = {}; }, "vehicles"},
      {[](SweepGrid* g) {
         g->vehicles = {15, 0};
       },
       "vehicles: 0 is out of range"},
      {[](SweepGrid* g) { g->obstacles = {-1}; }, "obstacles"},
      {[](SweepGrid* g) {
         g->configs = {1, 7};
       },
       "configs: 7 is out of range"},
      {[](SweepGrid* g) {
         g->configs = {2, 2};
       },
       "configs: 2 is listed twice"},
      {[](SweepGrid* g) {
         g->patterns = {Pattern::kRandom, Pattern::kRandom};
       },
       "patterns"},
      {[](SweepGrid* g) { g->max_depart_s = -1; }, "max_depart_s"},
  };
  for (const Case& c : cases) {
    SweepGrid g;
    c.edit(&g);
    const Status s = check_grid(g);
    ASSERT_FALSE(s.ok()) << c.field;
    EXPECT_NE(s.message().find(c.field), std::string::npos) << s.message();
  }
}

TEST(SweepGrid, JsonGridOverridesOnlyTheKeysItHasAndRoundTrips) {
  SweepGrid g;
  ASSERT_TRUE(
      parse_grid_json(R"({"vehicles":[10,20],"trials":30,"patterns":["random"]})", "g.json", &g)
          .ok());
  EXPECT_EQ(g.vehicles, (std::vector<int>{10, 20}));
  EXPECT_EQ(g.trials, 30);
  EXPECT_EQ(g.patterns, (std::vector<Pattern>{Pattern::kRandom}));
  EXPECT_EQ(g.obstacles, (std::vector<int>{6, 20}));  // the paper's
  SweepGrid back;
  ASSERT_TRUE(parse_grid_json(grid_to_json(g).dump(), "x", &back).ok());
  EXPECT_EQ(back, g);
}

TEST(SweepGrid, BadJsonGridNamesFileAndField) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"({"vehicles":[15,"x"]})", "g.json: field 'vehicles[1]': must be an integer"},
      {R"({"trials":0})", "g.json: trials: must be at least 1"},
      {R"({"trails":3})", "g.json: field 'trails': is not a grid field"},
      {R"({"patterns":["diagonal"]})", "g.json: field 'patterns[0]'"},
      {"{\n\"trials\": 3,\n}", "g.json: not valid JSON"},
      {"[1]", "g.json: must be a JSON object"},
  };
  for (const auto& [text, expected] : cases) {
    SweepGrid g;
    const Status s = parse_grid_json(text, "g.json", &g);
    ASSERT_FALSE(s.ok()) << text;
    EXPECT_NE(s.message().find(expected), std::string::npos) << s.message();
  }
  // A syntax error carries nlohmann's line number.
  SweepGrid g;
  EXPECT_NE(parse_grid_json("{\n\"trials\": 3,\n}", "g.json", &g).message().find("line 3"),
            std::string::npos);
}

TEST(SweepGrid, CommandLineLists) {
  std::vector<int> v;
  ASSERT_TRUE(parse_int_list("15, 35,55", "--vehicles", &v).ok());
  EXPECT_EQ(v, (std::vector<int>{15, 35, 55}));
  EXPECT_FALSE(parse_int_list("15,,35", "--vehicles", &v).ok());
  EXPECT_NE(parse_int_list("abc", "--vehicles", &v).message().find("--vehicles: 'abc'"),
            std::string::npos);
  ASSERT_TRUE(parse_config_list("all", &v).ok());
  EXPECT_EQ(v, (std::vector<int>{1, 2, 3, 4, 5, 6}));
  std::vector<Pattern> p;
  ASSERT_TRUE(parse_pattern_list("random,left-right", &p).ok());
  EXPECT_EQ(p, (std::vector<Pattern>{Pattern::kRandom, Pattern::kLeftRight}));
  EXPECT_FALSE(parse_pattern_list("lr", &p).ok());
}

TEST(SweepShard, ParsesKOverN) {
  ShardSpec s;
  ASSERT_TRUE(parse_shard("3/10", &s).ok());
  EXPECT_EQ(s.index, 3);
  EXPECT_EQ(s.count, 10);
  for (const char* bad : {"0/3", "4/3", "3", "a/b", "1/0", "-1/3", "1/3x", ""}) {
    EXPECT_FALSE(parse_shard(bad, &s).ok()) << bad;
  }
}

TEST(SweepShard, ShardsPartitionTheCells) {
  for (int64_t cells : {0, 1, 5, 36, 37}) {
    for (int n = 1; n <= 8; ++n) {
      int64_t total = 0;
      for (int64_t c = 0; c < cells; ++c) {
        int owners = 0;
        for (int k = 1; k <= n; ++k) owners += ShardSpec{k, n}.contains_cell(c) ? 1 : 0;
        EXPECT_EQ(owners, 1) << "cell " << c << " of " << n << " shards";
      }
      for (int k = 1; k <= n; ++k) {
        int64_t mine = 0;
        for (int64_t c = 0; c < cells; ++c) mine += ShardSpec{k, n}.contains_cell(c) ? 1 : 0;
        EXPECT_EQ(ShardSpec({k, n}).cells_in(cells), mine);
        total += mine;
      }
      EXPECT_EQ(total, cells);
    }
  }
}

}  // namespace
}  // namespace loopscope
