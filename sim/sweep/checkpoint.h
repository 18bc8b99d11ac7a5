#pragma once
// The checkpoint of a running sweep (docs/sweep.md "Interruptions and --resume"):
//
//   <out>/checkpoint/manifest.json  the sweep's manifest: which sweep and shard this is
//   <out>/checkpoint/runs.csv       a runs.csv (same header and rows) of the finished runs
//   <out>/checkpoint/vehicles.csv   a vehicles.csv of their vehicles
//
// Rows come a whole cell at a time, in the order the cells finish (every row carries its run
// and cell index). They are the exact bytes the final files hold, so a resumed sweep writes
// the same files as an uninterrupted one. Each cell's vehicle rows are appended before its
// run rows; a cell counts as finished only when both are complete. Reopening keeps the
// longest prefix of whole, valid cells and cuts off the rest (a record torn by a kill), which
// is then recomputed.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "sim/base/status.h"
#include "sim/sweep/manifest.h"
#include "sim/sweep/output_files.h"

namespace loopscope {

inline constexpr const char* kCheckpointDirName = "checkpoint";

// "<out_dir>/checkpoint".
std::string checkpoint_dir(const std::string& out_dir);

// Whether `out_dir` may be used: with no checkpoint there, always; with one, only to resume
// (resume) the same sweep and shard as `manifest`. Errors say what to do.
Status check_checkpoint_use(const std::string& out_dir, const SweepManifest& manifest, bool resume);

class SweepCheckpoint {
 public:
  ~SweepCheckpoint();
  SweepCheckpoint(const SweepCheckpoint&) = delete;
  SweepCheckpoint& operator=(const SweepCheckpoint&) = delete;

  // Starts an empty checkpoint in <out_dir>/checkpoint (replacing whatever was there).
  static Status create(const std::string& out_dir, const SweepManifest& manifest,
                       std::unique_ptr<SweepCheckpoint>* out);
  // Reopens the checkpoint of the same sweep, keeping its whole cells. REQUIRES:
  // check_checkpoint_use(out_dir, manifest, true) is ok and the checkpoint exists.
  static Status reopen(const std::string& out_dir, const SweepManifest& manifest,
                       std::unique_ptr<SweepCheckpoint>* out);

  bool has_cell(int64_t cell) const;
  int64_t cells_done() const { return cells_done_; }
  int64_t runs_done() const;
  // Cells found torn or invalid by reopen() and cut off (to be recomputed).
  int64_t dropped_records() const { return dropped_; }

  // Appends one finished cell: its runs.csv rows and its vehicles.csv rows. Not concurrent.
  // Syncs to disk about once a second.
  Status append(int64_t cell, std::string_view runs_rows, std::string_view vehicles_rows);
  // Flushes both files to disk (fsync).
  Status sync();

  // The finished runs' rows in grid order, with the header: the final runs.csv.
  // REQUIRES (for the final file): every cell of the shard is done.
  std::string runs_csv() const;
  // Streams the header and the finished vehicle rows, in grid order, to `out`: the final
  // vehicles.csv. Checks *stop (may be null) between cells: once it is set, returns ok with
  // *stopped = true.
  Status write_vehicles_csv(OutputStream* out, const std::atomic<bool>* stop, bool* stopped) const;

  // Closes and deletes the checkpoint directory (after the final files are in place).
  Status remove();

 private:
  struct Cell {
    bool done = false;
    std::string runs_rows;
    int64_t vehicles_offset = 0;
    int64_t vehicles_bytes = 0;
  };

  SweepCheckpoint(std::string dir, const SweepManifest& manifest);
  Status open_files(int64_t runs_size, int64_t vehicles_size);
  // Truncates both files to their headers (a new checkpoint, or one that cannot be used).
  Status start_files();
  Cell& cell_slot(int64_t cell);
  const Cell& cell_slot(int64_t cell) const;

  std::string dir_;
  SweepManifest manifest_;
  std::vector<Cell> cells_;  // by slot: the shard's k-th cell
  int64_t cells_done_ = 0;
  int64_t dropped_ = 0;
  int runs_fd_ = -1;
  int vehicles_fd_ = -1;
  int64_t runs_size_ = 0;
  int64_t vehicles_size_ = 0;
  std::chrono::steady_clock::time_point last_sync_;
};

}  // namespace loopscope
