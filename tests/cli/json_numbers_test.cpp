// JSON that jq and JavaScript read exactly: integers past 2^53 as strings, read back either way.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/cli/cli_support.h"

namespace loopscope {
namespace {

using testing::run_command;
using testing::run_loopscope;

const testing::ScratchDir kScratch("loopscope_json_numbers_");

TEST(JsonNumbers, SeedsPast2To53AreStringsThatReadBackExactly) {
  const std::string trace = (kScratch.fresh("big") += ".jsonl").string();
  const auto r = run_loopscope(
      "run --config 4 --vehicles 5 --obstacles 2 --seed "
      "18446744073709551615 --json --trace " +
      trace);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["seed"], "18446744073709551615");
  ASSERT_TRUE(j["scenario"]["cell_seed"].is_string()) << j["scenario"].dump();
  // The trace's header says the same, and the trace replays exactly from it.
  const auto head = run_command("head -1 " + trace);
  EXPECT_NE(head.out.find("\"seed\":\"18446744073709551615\""), std::string::npos) << head.out;
  const auto verify = run_loopscope("replay verify " + trace);
  EXPECT_EQ(verify.exit_code, 0) << verify.out << verify.err;
  EXPECT_NE(verify.out.find("verify: OK"), std::string::npos) << verify.out;
}

TEST(JsonNumbers, SmallSeedsStayNumbers) {
  const auto r = run_loopscope("run --config 2 --vehicles 3 --obstacles 1 --seed 9 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["seed"].is_number_unsigned());
  EXPECT_EQ(j["seed"].get<uint64_t>(), 9u);
}

TEST(JsonNumbers, JqReadsTheCellSeedWithoutRounding) {
  if (run_command("command -v jq").exit_code != 0) GTEST_SKIP() << "jq is not installed";
  const auto r = run_command(std::string(LOOPSCOPE_BIN) +
                             " run --config 2 --vehicles 3 --obstacles 1 --json | jq -r "
                             "'.scenario.cell_seed'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The same draw's cell seed through the library, printed by loopscope itself.
  const auto again = run_loopscope("run --config 2 --vehicles 3 --obstacles 1 --json");
  const nlohmann::json j = nlohmann::json::parse(again.out);
  const std::string want = j["scenario"]["cell_seed"].is_string()
                               ? j["scenario"]["cell_seed"].get<std::string>()
                               : std::to_string(j["scenario"]["cell_seed"].get<uint64_t>());
  EXPECT_EQ(r.out, want + "\n");
}

}  // namespace
}  // namespace loopscope
