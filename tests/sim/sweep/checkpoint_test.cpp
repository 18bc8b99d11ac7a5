// Interrupting a sweep (the stop flag a signal handler sets) and resuming it from its
// checkpoint: the final files must be the bytes of an uninterrupted sweep.
#include <gtest/gtest.h>

#include <atomic>

#include "sim/base/csv.h"
#include "sim/sweep/checkpoint.h"
#include "sim/sweep/output.h"
#include "sim/sweep/records.h"
#include "tests/sim/sweep/sweep_test_support.h"

namespace loopscope {
namespace {

namespace fs = std::filesystem;
using testing::files_in;
using testing::kWholeFiles;
using testing::paper_data;
using testing::read_file;
using testing::scratch_dir;
using testing::small_grid;
using testing::sweep_network;
using testing::write_file;

Status sweep_into(const fs::path& dir, SweepRunOptions options, const SweepWriteOptions& write,
                  SweepWriteReport* report, const SweepGrid& grid = small_grid()) {
  return write_sweep(sweep_network(), grid, options, paper_data(), dir.string(), nullptr, write,
                     report);
}

fs::path uninterrupted(const std::string& name, int threads, ShardSpec shard = {}) {
  const fs::path dir = scratch_dir(name);
  SweepWriteReport report;
  const Status s = sweep_into(dir, testing::run_options(1, threads, shard), {}, &report);
  EXPECT_TRUE(s.ok()) << s.message();
  EXPECT_FALSE(report.interrupted);
  return dir;
}

// Runs the small grid into `dir` and stops it once `cells` cells are in the checkpoint, as
// a SIGTERM does: the flag is set from inside the sweep, at a known point.
SweepWriteReport interrupt_after(const fs::path& dir, int64_t cells, int threads,
                                 ShardSpec shard = {}) {
  std::atomic<bool> stop{false};
  SweepRunOptions options = testing::run_options(1, threads, shard);
  options.stop = &stop;
  SweepWriteOptions write;
  write.on_checkpoint = [&](int64_t n) {
    if (n == cells) stop = true;
  };
  SweepWriteReport report;
  const Status s = sweep_into(dir, options, write, &report);
  EXPECT_TRUE(s.ok()) << s.message();
  return report;
}

SweepWriteReport resume(const fs::path& dir, int threads, ShardSpec shard = {}) {
  SweepWriteOptions write;
  write.resume = true;
  SweepWriteReport report;
  const Status s = sweep_into(dir, testing::run_options(1, threads, shard), write, &report);
  EXPECT_TRUE(s.ok()) << s.message();
  return report;
}

void expect_same_files(const fs::path& a, const fs::path& b) {
  EXPECT_EQ(files_in(a), files_in(b));
  for (const std::string& f : files_in(a)) EXPECT_EQ(read_file(a / f), read_file(b / f)) << f;
}

TEST(SweepCheckpoint, InterruptedSweepKeepsFinishedRunsReadableAndWritesNoFinalFile) {
  const fs::path dir = scratch_dir("interrupted");
  const SweepWriteReport report = interrupt_after(dir, 3, 1);
  EXPECT_TRUE(report.interrupted);
  EXPECT_EQ(report.runs, 48);
  EXPECT_EQ(report.runs_finished, 3 * 6);  // one thread: exactly the three cells
  EXPECT_EQ(files_in(dir), std::vector<std::string>{"checkpoint"});
  const fs::path cp = checkpoint_dir(dir.string());
  EXPECT_EQ(files_in(cp), (std::vector<std::string>{"manifest.json", "runs.csv", "vehicles.csv"}));
  // The checkpoint's runs.csv is a runs.csv of the finished runs.
  std::vector<RunRecord> runs;
  const Status s = parse_runs_csv(read_file(cp / "runs.csv"), "runs.csv", &runs);
  ASSERT_TRUE(s.ok()) << s.message();
  ASSERT_EQ(runs.size(), 18u);
  for (size_t i = 0; i < runs.size(); ++i) EXPECT_EQ(runs[i].run, static_cast<int64_t>(i));
  // ... and they are the rows an uninterrupted sweep writes.
  const fs::path whole = uninterrupted("whole_for_rows", 1);
  const std::string full = read_file(whole / "runs.csv");
  EXPECT_EQ(full.compare(0, read_file(cp / "runs.csv").size(), read_file(cp / "runs.csv")), 0);
}

TEST(SweepCheckpoint, ResumeWritesTheBytesOfAnUninterruptedSweepOnAnyThreadCount) {
  const fs::path whole = uninterrupted("whole", 2);
  for (int threads : {1, 2}) {
    for (int64_t cells : {1, 5}) {
      const fs::path dir = scratch_dir("resumed");
      const SweepWriteReport stopped = interrupt_after(dir, cells, threads);
      ASSERT_TRUE(stopped.interrupted);
      EXPECT_GE(stopped.runs_finished, cells * 6);
      EXPECT_LT(stopped.runs_finished, 48);
      // Resumed on the other thread count.
      const SweepWriteReport resumed = resume(dir, 3 - threads);
      EXPECT_TRUE(resumed.resumed);
      EXPECT_FALSE(resumed.interrupted);
      EXPECT_EQ(resumed.runs_resumed, stopped.runs_finished);
      EXPECT_EQ(resumed.runs_finished, 48);
      EXPECT_EQ(resumed.dropped_records, 0);
      EXPECT_EQ(files_in(dir), kWholeFiles) << "the checkpoint is removed";
      expect_same_files(dir, whole);
    }
  }
}

TEST(SweepCheckpoint, ResumedShardEqualsUninterruptedShard) {
  const ShardSpec shard{2, 3};
  const fs::path whole = uninterrupted("shard_whole", 2, shard);
  const fs::path dir = scratch_dir("shard_resumed");
  ASSERT_TRUE(interrupt_after(dir, 1, 2, shard).interrupted);
  resume(dir, 1, shard);
  expect_same_files(dir, whole);
}

TEST(SweepCheckpoint, TornLastRecordIsDroppedAndRecomputed) {
  const fs::path whole = uninterrupted("torn_whole", 2);
  struct Tear {
    const char* name;
    const char* file;
    bool cut;  // cut the last record in half rather than append half a record
  };
  for (const Tear& tear :
       {Tear{"runs half row", "runs.csv", false}, Tear{"vehicles half row", "vehicles.csv", false},
        Tear{"runs cut", "runs.csv", true}, Tear{"vehicles cut", "vehicles.csv", true}}) {
    const fs::path dir = scratch_dir("torn");
    ASSERT_TRUE(interrupt_after(dir, 4, 1).interrupted);
    const fs::path file = checkpoint_dir(dir.string()) + "/" + tear.file;
    std::string text = read_file(file);
    if (tear.cut) {
      text.resize(text.size() - 17);  // into the last line of the last cell
    } else {
      // The start of a record a kill interrupted.
      const size_t last_line = text.rfind('\n', text.size() - 2) + 1;
      text += text.substr(last_line, 9);
    }
    write_file(file, text);
    const SweepWriteReport resumed = resume(dir, 2);
    EXPECT_EQ(resumed.dropped_records, 1) << tear.name;
    EXPECT_EQ(resumed.runs_resumed, tear.cut ? 3 * 6 : 4 * 6) << tear.name;
    expect_same_files(dir, whole);
  }
}

TEST(SweepCheckpoint, ResumeRefusesAnotherSweepsCheckpoint) {
  const fs::path dir = scratch_dir("other");
  ASSERT_TRUE(interrupt_after(dir, 2, 1).interrupted);
  const SweepManifest mine = make_sweep_manifest(sweep_network(), small_grid(), 1, ShardSpec{});
  EXPECT_TRUE(check_checkpoint_use(dir.string(), mine, true).ok());
  SweepManifest other_seed = mine;
  other_seed.seed = 2;
  Status s = check_checkpoint_use(dir.string(), other_seed, true);
  EXPECT_NE(s.message().find("cannot resume"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("the seed (1 vs 2)"), std::string::npos) << s.message();
  SweepManifest other_grid = mine;
  other_grid.grid.trials = 3;
  s = check_checkpoint_use(dir.string(), other_grid, true);
  EXPECT_NE(s.message().find("the grid"), std::string::npos) << s.message();
  SweepManifest other_shard = mine;
  other_shard.shard = ShardSpec{1, 2};
  EXPECT_FALSE(check_checkpoint_use(dir.string(), other_shard, true).ok());
  // Without --resume the checkpoint is not overwritten either.
  s = check_checkpoint_use(dir.string(), mine, false);
  EXPECT_NE(s.message().find("--resume"), std::string::npos) << s.message();

  // write_sweep refuses the same way and leaves the checkpoint as it was.
  const std::string before = read_file(checkpoint_dir(dir.string()) + "/runs.csv");
  SweepWriteOptions write;
  write.resume = true;
  EXPECT_FALSE(write_sweep(sweep_network(), small_grid(), testing::run_options(2, 1), paper_data(),
                           dir.string(), nullptr, write)
                   .ok());
  EXPECT_FALSE(write_sweep(sweep_network(), small_grid(), testing::run_options(1, 1), paper_data(),
                           dir.string(), nullptr)
                   .ok());
  EXPECT_EQ(read_file(checkpoint_dir(dir.string()) + "/runs.csv"), before);
}

TEST(SweepCheckpoint, ResumeWithoutACheckpointRunsTheWholeSweep) {
  const fs::path whole = uninterrupted("nocp_whole", 2);
  const fs::path dir = scratch_dir("nocp");
  const SweepWriteReport report = resume(dir, 2);
  EXPECT_FALSE(report.resumed);
  EXPECT_EQ(report.runs_finished, 48);
  expect_same_files(dir, whole);
}

TEST(SweepCheckpoint, StopDuringTheLastCellStillLeavesAResumableCheckpoint) {
  // Stopping once every cell is in: the final files are not written, the checkpoint is
  // complete and a resume only writes them.
  const fs::path whole = uninterrupted("last_whole", 1);
  const fs::path dir = scratch_dir("last");
  const SweepWriteReport stopped = interrupt_after(dir, 8, 1);
  EXPECT_TRUE(stopped.interrupted);
  EXPECT_EQ(stopped.runs_finished, 48);
  EXPECT_EQ(files_in(dir), std::vector<std::string>{"checkpoint"});
  const SweepWriteReport resumed = resume(dir, 1);
  EXPECT_EQ(resumed.runs_resumed, 48);
  expect_same_files(dir, whole);
}

}  // namespace
}  // namespace loopscope
