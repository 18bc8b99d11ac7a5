#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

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

TEST(MergeCommand, MissingArgumentsAreUsageErrors) {
  EXPECT_EQ(run_loopscope("merge --out x").exit_code, 2);
  EXPECT_EQ(run_loopscope("merge somedir").exit_code, 2);
}

}  // namespace
}  // namespace loopscope
