#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "tests/cli/cli_support.h"

namespace loopscope {
namespace {

namespace fs = std::filesystem;
using testing::run_loopscope;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("loopscope_cli_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir / name;
}

TEST(RunCommand, AllConfigurationsSideBySideOnTheSameDraw) {
  const auto r = run_loopscope("run --config all --seed 3 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["runs"].size(), 6u);
  EXPECT_EQ(j["network"]["nodes"], 86);
  EXPECT_EQ(j["scenario"]["vehicles"], 55);
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(j["runs"][k]["config"], k + 1);
    EXPECT_EQ(j["runs"][k]["vehicles"].size(), 55u);
  }
  // Config 1 has no obstacles: no waiting, everyone arrives.
  EXPECT_EQ(j["runs"][0]["mean"]["wait_s"], 0.0);
  EXPECT_EQ(j["runs"][0]["success_rate"], 1.0);
  EXPECT_GT(j["runs"][1]["mean"]["wait_s"].get<double>(), 0.0);

  const auto text = run_loopscope("run --config all --seed 3");
  ASSERT_EQ(text.exit_code, 0);
  for (const char* name : {"no-obstacles", "no-reroute", "comm-only", "reroute-no-memory",
                           "memory-only", "reroute-memory"}) {
    EXPECT_NE(text.out.find(name), std::string::npos) << name;
  }
}

TEST(RunCommand, WritesTraceAndOneFilePerConfigurationWithAll) {
  const fs::path one = scratch("one.jsonl");
  auto r = run_loopscope("run --config 4 --vehicles 15 --obstacles 6 --trace " + one.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_TRUE(fs::exists(one));
  EXPECT_FALSE(fs::exists(one.string() + ".tmp"));
  const fs::path all = scratch("all.jsonl");
  r = run_loopscope("run --config all --vehicles 15 --obstacles 6 --pattern random --trace " +
                    all.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (int id = 1; id <= 6; ++id) {
    EXPECT_TRUE(fs::exists(scratch("all.c" + std::to_string(id) + ".jsonl"))) << id;
  }
}

TEST(RunCommand, BadArgumentsAreUsageErrorsWithExitTwo) {
  for (const char* args : {"run --config 7", "run --config x", "run --vehicles 0",
                           "run --vehicles abc", "run --pattern diagonal", "run --bogus",
                           "run --obstacles -1", "", "fly"}) {
    const auto r = run_loopscope(args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_FALSE(r.err.empty()) << args;
  }
}

TEST(RunCommand, ImpossibleScenarioIsRefusedUpFront) {
  const auto r = run_loopscope("run --obstacles 85");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("85 obstacles"), std::string::npos) << r.err;
}

TEST(RunCommand, BadNetworkFileNamesTheFileAndLeavesNoTrace) {
  const fs::path bad = scratch("bad.graphml");
  {
    std::FILE* f = std::fopen(bad.c_str(), "w");
    std::fputs("<graphml><graph>\n<node id=\"a\"/>\n</graph>", f);
    std::fclose(f);
  }
  const fs::path trace = scratch("never.jsonl");
  const auto r = run_loopscope("run --network " + bad.string() + " --trace " + trace.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(bad.string()), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(trace));
  EXPECT_FALSE(fs::exists(trace.string() + ".tmp"));
  const auto missing = run_loopscope("run --network /no/such/file.graphml");
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("/no/such/file.graphml"), std::string::npos) << missing.err;
}

TEST(RunCommand, EveryMalformedNetworkFixtureIsRefusedWithItsLineAndNoOutput) {
  int checked = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(LOOPSCOPE_TEST_DATA) / "networks/bad")) {
    const fs::path trace = scratch("bad_" + entry.path().stem().string() + ".jsonl");
    const auto r = run_loopscope("run --network " + entry.path().string() + " --trace " +
                                 trace.string() + " --json");
    EXPECT_EQ(r.exit_code, 1) << entry.path();
    EXPECT_NE(r.err.find(entry.path().filename().string() + ":"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << entry.path();
    EXPECT_FALSE(fs::exists(trace)) << entry.path();
    EXPECT_FALSE(fs::exists(trace.string() + ".tmp")) << entry.path();
    ++checked;
  }
  EXPECT_GE(checked, 10);
}

TEST(RunCommand, UnwritableTraceIsAnError) {
  const auto r = run_loopscope("run --config 2 --trace /no/such/dir/t.jsonl");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("/no/such/dir/t.jsonl"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace loopscope
