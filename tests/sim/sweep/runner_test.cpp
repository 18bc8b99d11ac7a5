#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>

#include "sim/engine.h"
#include "sim/sweep/runner.h"
#include "tests/sim/sweep/sweep_test_support.h"

namespace loopscope {
namespace {

using testing::small_grid;
using testing::sweep_network;

std::vector<CellResult> collect(const SweepGrid& grid, SweepRunOptions options) {
  std::vector<CellResult> cells;
  const Status s = run_sweep(sweep_network(), grid, options, [&](CellResult&& c) {
    cells.push_back(std::move(c));
    return Status::Ok();
  });
  EXPECT_TRUE(s.ok()) << s.message();
  return cells;
}

void expect_same_runs(const RunMetrics& a, const RunMetrics& b) {
  ASSERT_EQ(a.vehicles.size(), b.vehicles.size());
  EXPECT_EQ(a.end_s, b.end_s);
  EXPECT_EQ(a.mean_travel_s, b.mean_travel_s);
  EXPECT_EQ(a.messages, b.messages);
  for (size_t i = 0; i < a.vehicles.size(); ++i) {
    EXPECT_EQ(a.vehicles[i].travel_s, b.vehicles[i].travel_s);
    EXPECT_EQ(a.vehicles[i].wait_s, b.vehicles[i].wait_s);
    EXPECT_EQ(a.vehicles[i].recalculations, b.vehicles[i].recalculations);
    EXPECT_EQ(a.vehicles[i].distance_m, b.vehicles[i].distance_m);
  }
}

TEST(SweepRunner, CellsArriveInGridOrderWithEveryConfiguration) {
  const SweepGrid grid = small_grid();
  const std::vector<CellResult> cells = collect(grid, testing::run_options(1, 3));
  ASSERT_EQ(static_cast<int64_t>(cells.size()), grid.cell_count());
  for (size_t c = 0; c < cells.size(); ++c) {
    EXPECT_EQ(cells[c].cell.index, static_cast<int64_t>(c));
    ASSERT_EQ(cells[c].runs.size(), 6u);
    EXPECT_EQ(cells[c].seed, cell_seed(1, cells[c].cell.spec, cells[c].cell.trial));
    for (const RunMetrics& m : cells[c].runs) {
      EXPECT_EQ(static_cast<int>(m.vehicles.size()), cells[c].cell.spec.vehicles);
    }
  }
}

TEST(SweepRunner, OneThreadEqualsManyThreads) {
  const SweepGrid grid = small_grid();
  const auto one = collect(grid, testing::run_options(7, 1));
  const auto many = collect(grid, testing::run_options(7, 4));
  ASSERT_EQ(one.size(), many.size());
  for (size_t c = 0; c < one.size(); ++c) {
    EXPECT_EQ(one[c].seed, many[c].seed);
    for (size_t k = 0; k < one[c].runs.size(); ++k)
      expect_same_runs(one[c].runs[k], many[c].runs[k]);
  }
}

TEST(SweepRunner, AllConfigurationsRunOnTheCellsOneDraw) {
  // Common random numbers: each run equals a run on the scenario drawn from the cell seed.
  const SweepGrid grid = small_grid();
  const auto cells = collect(grid, testing::run_options(1, 2));
  Engine engine(sweep_network());
  for (const CellResult& c : {cells[0], cells[5]}) {
    Scenario scenario;
    ASSERT_TRUE(generate_scenario(sweep_network(), c.cell.spec, c.seed, &scenario).ok());
    for (size_t k = 0; k < grid.configs.size(); ++k) {
      expect_same_runs(engine.run(scenario, config_by_id(grid.configs[k])), c.runs[k]);
    }
  }
}

TEST(SweepRunner, ShardRunsOnlyItsCellsAndCountsProgress) {
  const SweepGrid grid = small_grid();
  const auto all = collect(grid, testing::run_options(1, 2));
  std::atomic<int64_t> done{0};
  const auto shard = collect(grid, testing::run_options(1, 2, ShardSpec{2, 3}, &done));
  ASSERT_EQ(static_cast<int64_t>(shard.size()), ShardSpec({2, 3}).cells_in(grid.cell_count()));
  EXPECT_EQ(done.load(), static_cast<int64_t>(shard.size() * grid.configs.size()));
  for (size_t i = 0; i < shard.size(); ++i) {
    const int64_t c = shard[i].cell.index;
    EXPECT_EQ(c % 3, 1);
    for (size_t k = 0; k < grid.configs.size(); ++k) {
      expect_same_runs(shard[i].runs[k], all[static_cast<size_t>(c)].runs[k]);
    }
  }
}

TEST(SweepRunner, PrepareSeesEveryCellBeforeTheSink) {
  SweepRunOptions options = testing::run_options(1, 3);
  options.prepare = [](CellResult& cell) {
    cell.prepared = {std::to_string(cell.cell.index) + ":" +
                     std::to_string(cell.runs[1].vehicles.size())};
    cell.runs[1].vehicles.clear();  // what the sink need not see can go here
  };
  int64_t next = 0;
  const Status s = run_sweep(sweep_network(), small_grid(), options, [&](CellResult&& cell) {
    EXPECT_EQ(cell.cell.index, next);
    EXPECT_EQ(cell.prepared, std::vector<std::string>{std::to_string(next) + ":" +
                                                      std::to_string(cell.cell.spec.vehicles)});
    EXPECT_TRUE(cell.runs[1].vehicles.empty());
    ++next;
    return Status::Ok();
  });
  EXPECT_TRUE(s.ok());
  EXPECT_EQ(next, small_grid().cell_count());
}

TEST(SweepRunner, SinkErrorStopsTheSweep) {
  int calls = 0;
  const Status s = run_sweep(
      sweep_network(), small_grid(), testing::run_options(1, 2),
      [&](CellResult&&) { return ++calls == 2 ? Status::IoError("disk full") : Status::Ok(); });
  EXPECT_EQ(s.message(), "disk full");
  EXPECT_EQ(calls, 2);
}

TEST(SweepRunner, SkippedCellsAreNotRunAndTheOthersMatchAFullSweep) {
  const auto full = collect(small_grid(), testing::run_options(5, 1));
  SweepRunOptions options = testing::run_options(5, 2);
  options.skip_cell = [](int64_t cell) { return cell % 3 == 0; };
  options.any_order = true;
  std::vector<int64_t> seen;
  std::atomic<int> in_sink{0};
  const Status s = run_sweep(sweep_network(), small_grid(), options, [&](CellResult&& c) {
    EXPECT_EQ(in_sink.fetch_add(1), 0) << "never concurrent";
    seen.push_back(c.cell.index);
    for (size_t k = 0; k < c.runs.size(); ++k) {
      expect_same_runs(c.runs[k], full[static_cast<size_t>(c.cell.index)].runs[k]);
    }
    in_sink.fetch_sub(1);
    return Status::Ok();
  });
  ASSERT_TRUE(s.ok()) << s.message();
  std::sort(seen.begin(), seen.end());
  EXPECT_EQ(seen, (std::vector<int64_t>{1, 2, 4, 5, 7}));
}

TEST(SweepRunner, StopDeliversOnlyWholeCellsAndReturnsOk) {
  for (int threads : {1, 3}) {
    std::atomic<bool> stop{false};
    SweepRunOptions options = testing::run_options(1, threads);
    options.stop = &stop;
    options.any_order = true;
    int delivered = 0;
    const Status s = run_sweep(sweep_network(), small_grid(), options, [&](CellResult&& c) {
      EXPECT_EQ(c.runs.size(), 6u);
      if (++delivered == 2) stop = true;
      return Status::Ok();
    });
    EXPECT_TRUE(s.ok()) << s.message();
    EXPECT_GE(delivered, 2);
    EXPECT_LE(delivered, 2 + threads - 1) << "only cells already running when stopped";
  }
}

TEST(SweepRunner, ImpossibleGridsAreRefusedBeforeRunningNamingTheCell) {
  SweepGrid too_many_obstacles = small_grid();
  too_many_obstacles.obstacles = {4, 85};
  Status s = check_sweep_cells(sweep_network(), too_many_obstacles, 1);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("cell (5 vehicles, 85 obstacles, left-right, trial 0)"),
            std::string::npos)
      << s.message();
  EXPECT_NE(s.message().find("85 obstacles cannot be placed"), std::string::npos);

  // So many random trips that their sources and destinations leave too few free nodes.
  SweepGrid crowded = small_grid();
  crowded.vehicles = {400};
  crowded.obstacles = {20};
  crowded.patterns = {Pattern::kRandom};
  s = check_sweep_cells(sweep_network(), crowded, 1);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("400 vehicles"), std::string::npos) << s.message();

  EXPECT_TRUE(check_sweep_cells(sweep_network(), small_grid(), 1).ok());
}

}  // namespace
}  // namespace loopscope
