// The binary finds its assets relative to itself (cli/assets.h): share/loopscope/ of the
// folder above its own (an installed prefix; the build tree's link to the source's
// assets/), or $LOOPSCOPE_ASSETS; never through a path compiled into it.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/cli/cli_support.h"

namespace loopscope {
namespace {

namespace fs = std::filesystem;
using testing::run_command;
using testing::run_loopscope;

const testing::ScratchDir scratch("loopscope_assets_");

std::string network_path_of(const testing::CommandResult& r) {
  return nlohmann::json::parse(r.out)["network"]["path"].get<std::string>();
}

TEST(Assets, TheBuildTreeBinaryReportsTheSourcesNetworkByItsRealPath) {
  const auto r = run_loopscope("run --config 1 --vehicles 2 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(network_path_of(r),
            (fs::canonical(LOOPSCOPE_ASSET_DIR) / "networks/paper86.graphml").string());
}

TEST(Assets, ABinaryInAPrefixLooksOnlyInItsOwnShareFolder) {
  const fs::path prefix = scratch.fresh("prefix");
  fs::create_directories(prefix / "bin");
  fs::copy_file(LOOPSCOPE_BIN, prefix / "bin/loopscope");
  const std::string bin = (prefix / "bin/loopscope").string();
  const auto missing = run_command(bin + " run --config 1 --vehicles 2");
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_EQ(missing.err, "loopscope run: cannot read " + (prefix / "share/loopscope").string() +
                             "/networks/paper86.graphml: No such file or directory\n");

  fs::create_directories(prefix / "share/loopscope/networks");
  fs::copy_file(fs::path(LOOPSCOPE_ASSET_DIR) / "networks/paper86.graphml",
                prefix / "share/loopscope/networks/paper86.graphml");
  const auto found = run_command(bin + " run --config 1 --vehicles 2 --json");
  ASSERT_EQ(found.exit_code, 0) << found.err;
  EXPECT_EQ(network_path_of(found),
            (fs::canonical(prefix) / "share/loopscope/networks/paper86.graphml").string());
}

TEST(Assets, LoopscopeAssetsOverridesTheLookup) {
  const auto r = run_command("LOOPSCOPE_ASSETS=/no/such/assets " + std::string(LOOPSCOPE_BIN) +
                             " network info");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("/no/such/assets/networks/paper86.graphml"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace loopscope
