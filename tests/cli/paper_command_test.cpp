// `loopscope paper` (cli/paper_command.h) runs its steps as child processes: a step that
// fails is named with its messages, ends the job with its exit status, and leaves no file
// half-written. (The whole job's outputs are checked against the build tree's by
// tests/install/test-install.sh, which CI runs.)

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/cli/cli_support.h"

namespace loopscope {
namespace {

namespace fs = std::filesystem;
using testing::run_command;
using testing::run_loopscope;

const testing::ScratchDir scratch("loopscope_paper_");

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(PaperCommand, IsListedWithItsOption) {
  const auto top = run_loopscope("--help");
  ASSERT_EQ(top.exit_code, 0);
  EXPECT_TRUE(has(top.out, "paper ")) << top.out;
  const auto help = run_loopscope("paper --help");
  ASSERT_EQ(help.exit_code, 0) << help.err;
  EXPECT_TRUE(has(help.out, "--out")) << help.out;
  EXPECT_EQ(run_loopscope("paper --no-such-flag").exit_code, 2);
}

TEST(PaperCommand, AFailingStepIsNamedWithWhatItSaidAndWritesNothing) {
  const fs::path out = scratch.fresh("failing");
  const auto r = run_command("LOOPSCOPE_ASSETS=/no/such/assets " + std::string(LOOPSCOPE_BIN) +
                             " paper --out " + out.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out, "") << "no summary after a failure";
  EXPECT_EQ(r.err,
            "loopscope run: cannot read /no/such/assets/networks/paper86.graphml: No such file or "
            "directory\nloopscope paper: comparison: loopscope run --config all --seed 1 --trace " +
                out.string() + "/traces/default.jsonl failed (exit 1)\n")
      << "the step's own message, then which step; no progress line off a terminal";
  // The step's stdout was to become comparison.txt: neither it nor its temporary is left.
  int files = 0;
  for (const auto& entry : fs::recursive_directory_iterator(out)) {
    files += entry.is_regular_file() ? 1 : 0;
  }
  EXPECT_EQ(files, 0);
}

TEST(PaperCommand, AnOutputFolderThatCannotBeMadeIsARuntimeError) {
  const fs::path file = scratch.fresh("a_file");
  fs::create_directories(file.parent_path());
  {
    std::FILE* f = std::fopen(file.c_str(), "w");
    std::fclose(f);
  }
  const auto r = run_loopscope("paper --out " + file.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(
      has(r.err, "loopscope paper: cannot create the directory " + file.string() + "/traces"))
      << r.err;
}

}  // namespace
}  // namespace loopscope
