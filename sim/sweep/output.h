#pragma once
// A sweep directory (docs/sweep.md "Outputs"):
//   every run:        runs.csv, vehicles.csv, manifest.json
//   whole grid only:  summary.csv, summary.md, table1.csv, table1.md, table1.tex,
//                     paper-comparison.md
// A shard (N > 1) writes the first three, restricted to its runs; `loopscope merge` combines
// shards into exactly the files one unsharded run writes. Every file appears only when all of
// them are complete (sim/sweep/output_files.h). While the sweep runs, finished cells go to
// <dir>/checkpoint (sim/sweep/checkpoint.h), from which the final files are written in grid
// order at the end; an interrupted sweep resumes from it.

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <string_view>

#include "sim/base/status.h"
#include "sim/network.h"
#include "sim/sweep/manifest.h"
#include "sim/sweep/output_files.h"
#include "sim/sweep/paper_data.h"
#include "sim/sweep/records.h"
#include "sim/sweep/runner.h"
#include "sim/sweep/tables.h"

namespace loopscope {

// Whether `name` is a file (or the checkpoint folder) that a sweep writes into its directory.
bool is_sweep_file(std::string_view name);

// What a folder holds before a sweep (or a merge) writes into it. An earlier sweep's files
// would mix with this one's, so they are refused (InvalidArgument naming the folder and
// files) unless `overwrite`, which removes them first and nothing else. A checkpoint is
// check_checkpoint_use's business (resumed with `resume`, refused without). With `resume`,
// the same sweep found complete (its manifest in place, no checkpoint) sets *complete:
// nothing is left to run.
// Other files in the folder are left alone either way.
Status prepare_sweep_folder(const std::string& dir, const SweepManifest& manifest, bool resume,
                            bool overwrite, bool* complete);

// Adds the report files for a whole grid's `records` (in run order) to `files`, and returns
// the tables in *tables (may be null).
Status add_sweep_reports(OutputFileSet* files, const SweepManifest& manifest,
                         std::span<const RunRecord> records, const PaperData& paper,
                         SweepTables* tables);

struct SweepWriteOptions {
  // Continue the checkpoint in <dir>/checkpoint, running only the cells it lacks; with no
  // checkpoint there, start from the beginning. Without resume an existing checkpoint is
  // refused (it holds finished runs).
  bool resume = false;
  // Called after each cell reaches the checkpoint, with the number of cells in it, in the
  // thread that appended it and before any other cell is appended (tests hold a sweep there
  // to interrupt it at a known point).
  std::function<void(int64_t cells)> on_checkpoint;
};

struct SweepWriteReport {
  int64_t runs = 0;             // the runs of the shard (the whole grid when unsharded)
  int64_t runs_finished = 0;    // in the checkpoint when the sweep ended or stopped
  int64_t runs_resumed = 0;     // of those, found in the checkpoint at the start
  int64_t dropped_records = 0;  // torn or invalid cells cut off the checkpoint, recomputed
  bool resumed = false;         // a checkpoint was found and continued
  bool interrupted = false;     // options.stop was set: the final files were not written
};

// Runs the sweep (or its shard, options.shard) and writes its directory `dir`. For a whole
// grid *tables (may be null) receives the tables. options.prepare, skip_cell and any_order
// are replaced; options.stop interrupts the sweep: the call then returns ok with
// report->interrupted set, the finished cells in the checkpoint and no final file written.
// A failed sweep keeps the checkpoint when it holds finished runs. REQUIRES:
// check_grid(grid) is ok; call check_sweep_cells first to refuse an impossible grid before
// anything runs.
Status write_sweep(const Network& network, const SweepGrid& grid, const SweepRunOptions& options,
                   const PaperData& paper, const std::string& dir, SweepTables* tables,
                   const SweepWriteOptions& write_options = {}, SweepWriteReport* report = nullptr);

}  // namespace loopscope
