#include <gtest/gtest.h>

#include "sim/sweep/merge.h"
#include "sim/sweep/output.h"
#include "tests/sim/sweep/sweep_test_support.h"

namespace loopscope {
namespace {

namespace fs = std::filesystem;
using testing::files_in;
using testing::paper_data;
using testing::read_file;
using testing::scratch_dir;
using testing::small_grid;
using testing::sweep_network;
using testing::write_file;

std::string run_to(const std::string& name, const SweepGrid& grid, SweepRunOptions options) {
  const fs::path dir = scratch_dir(name);
  const Status s = write_sweep(sweep_network(), grid, options, paper_data(), dir.string(), nullptr);
  EXPECT_TRUE(s.ok()) << s.message();
  return dir.string();
}

std::vector<std::string> shards_of(const std::string& prefix, const SweepGrid& grid, int n,
                                   uint64_t seed = 1) {
  std::vector<std::string> dirs;
  for (int k = 1; k <= n; ++k) {
    dirs.push_back(
        run_to(prefix + std::to_string(k), grid, testing::run_options(seed, 2, ShardSpec{k, n})));
  }
  return dirs;
}

TEST(SweepMerge, ShardedAndMergedEqualsUnshardedByteForByte) {
  const SweepGrid grid = small_grid();
  const std::string whole = run_to("whole", grid, testing::run_options(1, 2));
  for (int n : {1, 3, 8, 11}) {  // 11 > 8 cells: some shards are empty
    std::vector<std::string> dirs = shards_of("n" + std::to_string(n) + "_", grid, n);
    std::reverse(dirs.begin(), dirs.end());  // the order on the command line does not matter
    const fs::path merged = scratch_dir("merged" + std::to_string(n));
    const Status s = merge_sweep(dirs, paper_data(), merged.string(), nullptr);
    ASSERT_TRUE(s.ok()) << s.message();
    ASSERT_EQ(files_in(merged), files_in(whole));
    for (const std::string& f : files_in(whole)) {
      EXPECT_EQ(read_file(merged / f), read_file(fs::path(whole) / f)) << n << " shards: " << f;
    }
  }
}

class SweepMergeErrors : public ::testing::Test {
 protected:
  void SetUp() override { dirs_ = shards_of("e", small_grid(), 3); }

  // Merges and expects a failure whose message contains `expected`, and no output at all.
  void expect_refused(const std::vector<std::string>& dirs, const std::string& expected) {
    const fs::path out = scratch_dir("refused");
    const Status s = merge_sweep(dirs, paper_data(), out.string(), nullptr);
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.message().find(expected), std::string::npos) << s.message();
    EXPECT_TRUE(files_in(out).empty());
  }

  std::vector<std::string> dirs_;
};

TEST_F(SweepMergeErrors, MissingShard) {
  expect_refused({dirs_[0], dirs_[2]}, "shard 2/3 is missing (2 of 3 shards given)");
}

TEST_F(SweepMergeErrors, ShardGivenTwice) {
  expect_refused({dirs_[0], dirs_[1], dirs_[1]}, "shard 2/3 is given twice");
}

TEST_F(SweepMergeErrors, ShardOfAnotherSweep) {
  const auto other_seed = shards_of("seed2_", small_grid(), 3, 2);
  expect_refused({dirs_[0], other_seed[1], dirs_[2]}, "the seed (2 vs 1) differs");
  SweepGrid grid = small_grid();
  grid.trials = 3;
  const auto other_grid = shards_of("grid_", grid, 3);
  expect_refused({dirs_[0], dirs_[1], other_grid[2]}, "the grid differs");
  const auto two = shards_of("two_", small_grid(), 2);
  expect_refused({dirs_[0], two[1]}, "the shard count (2 vs 3) differs");
}

TEST_F(SweepMergeErrors, NotASweepDirectory) {
  expect_refused({dirs_[0], scratch_dir("empty").string()},
                 "manifest.json: No such file or directory (is this a sweep output directory?)");
}

TEST_F(SweepMergeErrors, UnfinishedShardIsNamed) {
  // What a stopped shard leaves: its checkpoint, no final files.
  const fs::path shard = dirs_[1];
  for (const char* f : {"manifest.json", "runs.csv", "vehicles.csv"}) fs::remove(shard / f);
  fs::create_directories(shard / "checkpoint");
  expect_refused(dirs_, dirs_[1] + ": this shard has not finished (" + dirs_[1] +
                            "/checkpoint is there, its final files are not)");
}

TEST_F(SweepMergeErrors, TamperedRunsNamesFileAndLine) {
  const fs::path runs = fs::path(dirs_[1]) / "runs.csv";
  std::string text = read_file(runs);
  // Swap the seed of the third row for another.
  size_t line = 0;
  for (int i = 0; i < 3; ++i) line = text.find('\n', line) + 1;
  std::string row = text.substr(line, text.find('\n', line) - line);
  auto fields = row;
  size_t comma = 0;
  for (int i = 0; i < 8; ++i) comma = fields.find(',', comma) + 1;
  const size_t end = fields.find(',', comma);
  fields.replace(comma, end - comma, "12345");
  text.replace(line, row.size(), fields);
  write_file(runs, text);
  expect_refused(dirs_, runs.string() + ":4: field 'seed': 12345, but row 3 of shard 2/3 is run");
}

TEST_F(SweepMergeErrors, TruncatedVehiclesNamesFileAndLine) {
  const fs::path vehicles = fs::path(dirs_[2]) / "vehicles.csv";
  std::string text = read_file(vehicles);
  text.resize(text.rfind('\n', text.size() - 2) + 1);  // drop the last row
  write_file(vehicles, text);
  expect_refused(dirs_, vehicles.string() + ":");
  expect_refused(dirs_, "ends early");
}

TEST_F(SweepMergeErrors, CorruptNumberNamesFileLineAndField) {
  const fs::path runs = fs::path(dirs_[0]) / "runs.csv";
  std::string text = read_file(runs);
  // message_bytes is the 20th field; the row's command line (the last) has no commas here.
  const size_t line2 = text.find('\n') + 1;
  size_t at = line2;
  for (int field = 0; field < 19; ++field) at = text.find(',', at) + 1;
  text.replace(at, text.find(',', at) - at, "x");
  write_file(runs, text);
  expect_refused(dirs_, runs.string() + ":2: field 'message_bytes': 'x' is not an integer");
}

}  // namespace
}  // namespace loopscope
