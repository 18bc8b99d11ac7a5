#pragma once
// The sweep's two data files (docs/sweep.md lists every column):
//   runs.csv      one row per run: the cell, configuration, trial, cell seed, run metrics;
//   vehicles.csv  one row per vehicle per run: the per-vehicle metrics (boxplots).
// Rows come in run index order (grid order, sim/sweep_grid.h).

#include <cstdint>
#include <mutex>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "sim/base/status.h"
#include "sim/metrics.h"
#include "sim/node_names.h"
#include "sim/scenario.h"
#include "sim/sweep/grid.h"
#include "sim/sweep/runner.h"

namespace loopscope {

// One run as runs.csv holds it. `metrics.vehicles` is left empty: the per-run means are what
// the tables need, and they are exactly what the row stores.
struct RunRecord {
  int64_t run = 0;
  int64_t cell = 0;
  int vehicles = 0;
  int obstacles = 0;
  Pattern pattern = Pattern::kLeftRight;
  int64_t variant = 0;  // of a grid that varies scenario keys (its columns follow trial)
  int trial = 0;
  int config = 0;
  uint64_t seed = 0;         // the cell's seed, derived from the master seed (docs/sweep.md)
  uint64_t master_seed = 0;  // the sweep's --seed: with the row's fields, what `run` needs
  RunMetrics metrics;
};

// The records of one finished cell, in configuration order (metrics without vehicles).
std::vector<RunRecord> cell_records(const SweepGrid& grid, const CellResult& result,
                                    uint64_t master_seed);

// The `loopscope run ...` command line that re-runs a row of `grid` exactly: its master seed,
// cell, trial and configuration, and --set for every scenario key whose value is not the
// paper's. That --set part depends on the row's variant only, and making it writes the
// scenario as JSON and parses it back, so it is made once per variant, the first time a row
// of it asks (from any thread: the sweep formats its rows on its workers).
class RunCommandLines {
 public:
  explicit RunCommandLines(const SweepGrid& grid) : grid_(grid) {}
  const SweepGrid& grid() const { return grid_; }
  std::string operator()(const RunRecord& record);

 private:
  const SweepGrid& grid_;
  std::mutex mutex_;
  std::unordered_map<int64_t, std::string> scenario_flags_;  // by variant
};

// The paper's grid (no varied keys); with `grid`, a column per varied key after `trial`.
std::string runs_csv_header();
std::string runs_csv_header(const SweepGrid& grid);
void append_runs_csv_row(const RunRecord& record, std::string* out);
// A row of `commands.grid()`.
void append_runs_csv_row(RunCommandLines& commands, const RunRecord& record, std::string* out);
std::string vehicles_csv_header();
// Sources and destinations by `names` (sim/node_names.h), else by index.
void append_vehicles_csv_rows(const RunRecord& record, std::span<const VehicleMetrics> vehicles,
                              std::string* out, const NodeNames* names = nullptr);

// Parses runs.csv; the header must be runs_csv_header(). Messages name the file, line and
// field.
Status parse_runs_csv(std::string_view text, const std::string& name, std::vector<RunRecord>* out);
// The same for a grid's runs.csv: the varied keys' columns are checked by name and skipped
// (a record's variant follows from its cell).
Status parse_runs_csv(std::string_view text, const std::string& name, const SweepGrid& grid,
                      std::vector<RunRecord>* out);
// A varied key's value as runs.csv writes it: strings without their quotes.
std::string csv_value_of(const std::string& json_value);
// Where a vehicles.csv row's run and vehicle index are (for checks that need no full parse).
inline constexpr int kVehiclesCsvRunColumn = 0;
inline constexpr int kVehiclesCsvVehicleColumn = 6;

}  // namespace loopscope
