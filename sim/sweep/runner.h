#pragma once
// Runs the cells of a sweep (or of one shard of it) on a pool of threads, one Engine each.
// Each cell's scenario is drawn once from cell_seed(master, spec, trial) and every
// configuration of the grid runs on that one draw (common random numbers). Results reach the
// sink in grid order whatever the thread count or timing, so outputs are byte-identical on
// any number of threads.

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sim/metrics.h"
#include "sim/network.h"
#include "sim/base/status.h"
#include "sim/sweep/grid.h"
#include "sim/sweep/shard.h"

namespace loopscope {

struct CellResult {
  SweepCell cell;
  uint64_t seed = 0;             // cell_seed(master, spec, trial)
  std::vector<RunMetrics> runs;  // one per grid.configs entry, in that order
  // Whatever SweepRunOptions::prepare makes of the cell for the sink (e.g. formatted rows).
  std::vector<std::string> prepared;
};

// Called in the worker thread that ran the cell, concurrently with other cells, before the
// cell waits for its turn at the sink: for work that needs no order (formatting rows), so it
// runs in parallel, and for dropping what the sink will not need.
using CellPrepare = std::function<void(CellResult&)>;

struct SweepRunOptions {
  uint64_t seed = 1;  // the master seed
  int threads = 0;    // 0: one per core
  ShardSpec shard;
  // Progress: incremented once per finished run (read by a progress display).
  std::atomic<int64_t>* runs_done = nullptr;
  CellPrepare prepare;  // may be empty
  // Cells for which this returns true are not run (a resumed sweep's finished cells). May be
  // empty.
  std::function<bool(int64_t cell)> skip_cell;
  // Once *stop is true, workers take no new cell and abandon the one they are running between
  // two configurations; finished cells are still delivered (see any_order). run_sweep then
  // returns ok. Meant to be set from a signal handler (std::atomic<bool> is lock-free).
  const std::atomic<bool>* stop = nullptr;
  // false: the sink sees the cells in grid order (a cell finished early waits for the ones
  // before it, and is lost if the sweep stops first). true: in the order they finish, so a
  // stop loses no finished cell (a checkpoint, which records the cell of every row).
  bool any_order = false;
};

// Called once per cell of the shard (but the skipped ones), in grid order unless
// options.any_order, never concurrently. A non-ok status stops
// the sweep and is returned by run_sweep.
using CellSink = std::function<Status(CellResult&&)>;

// Draws every cell of the whole grid (not just one shard's, so every shard refuses the same
// grids) and refuses the first that cannot be drawn, naming it: "cell (55 vehicles,
// 85 obstacles, random, trial 0): 85 obstacles cannot be placed ...". Runs nothing.
Status check_sweep_cells(const Network& network, const SweepGrid& grid, uint64_t seed);

// REQUIRES: check_grid(grid) is ok.
Status run_sweep(const Network& network, const SweepGrid& grid, const SweepRunOptions& options,
                 const CellSink& sink);

}  // namespace loopscope
