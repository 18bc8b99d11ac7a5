#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "tests/cli/cli_support.h"

namespace loopscope {
namespace {

namespace fs = std::filesystem;
using testing::run_loopscope;
using testing::slurp;

const testing::ScratchDir scratch_dir("loopscope_cli_merge_");

fs::path scratch(const std::string& name) { return scratch_dir.fresh(name); }

const std::string kGrid = "--vehicles 5,12 --obstacles 4 --trials 2 --seed 9";

TEST(MergeCommand, ShardsMergeIntoTheUnshardedFilesByteForByte) {
  const fs::path whole = scratch("whole");
  ASSERT_EQ(run_loopscope("sweep " + kGrid + " --out " + whole.string()).exit_code, 0);
  std::string dirs;
  for (int k = 1; k <= 3; ++k) {
    const fs::path shard = scratch("shard" + std::to_string(k));
    const auto r = run_loopscope("sweep " + kGrid + " --shard " + std::to_string(k) + "/3 --out " +
                                 shard.string());
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("shard " + std::to_string(k) + "/3"), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(shard / "summary.md"));  // only the merge writes the tables
    dirs += " " + shard.string();
  }
  const fs::path merged = scratch("merged");
  const auto r = run_loopscope("merge" + dirs + " --out " + merged.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  size_t files = 0;
  for (const auto& e : fs::directory_iterator(whole)) {
    ++files;
    EXPECT_EQ(slurp(e.path().string()), slurp((merged / e.path().filename()).string()))
        << e.path().filename();
  }
  EXPECT_EQ(files, 9u);
  EXPECT_EQ(
      static_cast<size_t>(std::distance(fs::directory_iterator(merged), fs::directory_iterator())),
      9u);
  // Merging again into the same folder would mix two merges: refused unless --overwrite.
  const std::string before = slurp((merged / "runs.csv").string());
  auto again = run_loopscope("merge" + dirs + " --out " + merged.string());
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.err.find("already holds an earlier sweep's files"), std::string::npos)
      << again.err;
  EXPECT_NE(again.err.find("--overwrite replaces them"), std::string::npos) << again.err;
  again = run_loopscope("merge" + dirs + " --overwrite --quiet --out " + merged.string());
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(slurp((merged / "runs.csv").string()), before);
}

TEST(MergeCommand, ShardsOfAGridVaryingScenarioKeysMergeByteForByte) {
  // Keys in an order that is not alphabetical: the manifest must keep it.
  const fs::path grid = scratch("vary.json");
  std::ofstream(grid) << R"({"vehicles":[8],"obstacles":[4],"trials":2,"configs":[4,6],
      "vary":{"memory.capacity":[1,null],"comm.loss":[0,0.3]}})";
  const std::string g = "--grid " + grid.string();
  const fs::path whole = scratch("vary_whole");
  ASSERT_EQ(run_loopscope("sweep " + g + " --out " + whole.string()).exit_code, 0);
  std::string dirs;
  for (int k = 1; k <= 2; ++k) {
    const fs::path shard = scratch("vary_shard" + std::to_string(k));
    ASSERT_EQ(
        run_loopscope("sweep " + g + " --shard " + std::to_string(k) + "/2 --out " + shard.string())
            .exit_code,
        0);
    dirs += " " + shard.string();
  }
  const fs::path merged = scratch("vary_merged");
  const auto r = run_loopscope("merge" + dirs + " --out " + merged.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const auto& e : fs::directory_iterator(whole)) {
    EXPECT_EQ(slurp(e.path().string()), slurp((merged / e.path().filename()).string()))
        << e.path().filename();
  }
}

TEST(MergeCommand, IncompleteShardSetIsARuntimeError) {
  const fs::path a = scratch("a"), b = scratch("b");
  ASSERT_EQ(run_loopscope("sweep " + kGrid + " --shard 1/3 --out " + a.string()).exit_code, 0);
  ASSERT_EQ(run_loopscope("sweep " + kGrid + " --shard 3/3 --out " + b.string()).exit_code, 0);
  const fs::path out = scratch("out");
  const auto r = run_loopscope("merge " + a.string() + " " + b.string() + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("shard 2/3 is missing"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out / "runs.csv"));
}

// Shards 1-3 of kGrid into <name>/shard-K, as scripts/slurm/sweep.sbatch names them.
fs::path shards_in(const std::string& name, const std::string& grid = kGrid) {
  const fs::path root = scratch(name);
  for (int k = 1; k <= 3; ++k) {
    const fs::path shard = root / ("shard-" + std::to_string(k));
    const auto r = run_loopscope("sweep " + grid + " --quiet --shard " + std::to_string(k) +
                                 "/3 --out " + shard.string());
    EXPECT_EQ(r.exit_code, 0) << r.err;
  }
  return root;
}

std::string shard_args(const fs::path& root) {
  return (root / "shard-1").string() + " " + (root / "shard-2").string() + " " +
         (root / "shard-3").string();
}

TEST(MergeCommand, MissingShardFolderIsNamedAndNothingIsWritten) {
  const fs::path root = shards_in("lost");
  fs::remove_all(root / "shard-2");  // a task that never ran
  const fs::path out = root / "merged";
  const auto r = run_loopscope("merge " + shard_args(root) + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("loopscope merge: cannot read " + (root / "shard-2").string() +
                       "/manifest.json: No such file or directory"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(MergeCommand, UnfinishedShardIsNamedAndNothingIsWritten) {
  const fs::path root = shards_in("unfinished");
  // Shard 2 stopped mid-run, as a cancelled or timed-out task leaves it: the test hook holds
  // it after one cell (cli/sweep_command.cpp) until SIGTERM.
  const fs::path shard = root / "shard-2";
  fs::remove_all(shard);
  const std::string checkpoint_runs = (shard / "checkpoint" / "runs.csv").string();
  const auto stopped = testing::run_command(
      "LOOPSCOPE_TEST_HOLD_AFTER_CELLS=1 " + std::string(LOOPSCOPE_BIN) + " sweep " + kGrid +
      " --quiet --threads 1 --shard 2/3 --out " + shard.string() + " 2>/dev/null & pid=$!; " +
      "for i in $(seq 1200); do [ \"$(cat " + checkpoint_runs +
      " 2>/dev/null | wc -l)\" -ge 7 ] && break; sleep 0.05; done; kill -TERM $pid; wait $pid; "
      "echo $?");
  ASSERT_EQ(stopped.out, "143\n") << stopped.err;
  ASSERT_TRUE(fs::is_directory(shard / "checkpoint"));
  const fs::path out = root / "merged";
  const auto r = run_loopscope("merge " + shard_args(root) + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("loopscope merge: " + shard.string() + ": this shard has not finished"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("--resume"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(MergeCommand, ForeignShardIsNamedAndNothingIsWritten) {
  const fs::path mine = shards_in("mine");
  const fs::path other = shards_in("other", "--vehicles 5,12 --obstacles 4 --trials 2 --seed 10");
  const fs::path out = mine / "merged";
  const std::string foreign = (other / "shard-2").string();
  const auto r = run_loopscope("merge " + (mine / "shard-1").string() + " " + foreign + " " +
                               (mine / "shard-3").string() + " --out " + out.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(
      r.err.find("loopscope merge: " + foreign + "/manifest.json: the seed (10 vs 9) differs"),
      std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(MergeCommand, MissingArgumentsAreUsageErrors) {
  EXPECT_EQ(run_loopscope("merge --out x").exit_code, 2);
  EXPECT_EQ(run_loopscope("merge somedir").exit_code, 2);
}

}  // namespace
}  // namespace loopscope
