#pragma once
// A sweep directory (docs/sweep.md "Outputs"):
//   every run:        runs.csv, vehicles.csv, manifest.json
//   whole grid only:  summary.csv, summary.md, table1.csv, table1.md, table1.tex,
//                     paper-comparison.md
// A shard (N > 1) writes the first three, restricted to its runs; `loopscope merge` combines
// shards into exactly the files one unsharded run writes. Every file appears only when all of
// them are complete (sim/sweep_output_files.h).

#include <span>
#include <string>

#include "sim/network.h"
#include "sim/status.h"
#include "sim/sweep_csv.h"
#include "sim/sweep_manifest.h"
#include "sim/sweep_output_files.h"
#include "sim/sweep_paper_data.h"
#include "sim/sweep_runner.h"
#include "sim/sweep_tables.h"

namespace loopscope {

// Adds the report files for a whole grid's `records` (in run order) to `files`, and returns
// the tables in *tables (may be null).
Status add_sweep_reports(OutputFileSet* files, const SweepManifest& manifest,
                         std::span<const RunRecord> records, const PaperData& paper,
                         SweepTables* tables);

// Runs the sweep (or its shard, options.shard) and writes its directory `dir`. For a whole
// grid *tables (may be null) receives the tables. options.prepare is replaced by the row
// formatting. REQUIRES: check_grid(grid) is ok; call check_sweep_cells first to refuse an
// impossible grid before anything runs.
Status write_sweep(const Network& network, const SweepGrid& grid, const SweepRunOptions& options,
                   const PaperData& paper, const std::string& dir, SweepTables* tables);

}  // namespace loopscope
