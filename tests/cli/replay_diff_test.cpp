// `loopscope replay diff A B`: a trace with itself, Config 4 against Config 6 of the default
// draw (text and --json), and traces of two draws refused.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "tests/cli/cli_support.h"

namespace loopscope {
namespace {

namespace fs = std::filesystem;
using testing::run_loopscope;

const testing::ScratchDir scratch("loopscope_cli_diff_");

// The default draw's traces under all six configurations: <dir>/d.c1.jsonl ... d.c6.jsonl.
const fs::path& traces() {
  static const fs::path* dir = [] {
    auto* d = new fs::path(scratch.fresh("traces"));
    fs::create_directories(*d);
    const auto r = run_loopscope("run --config all --seed 1 --trace " + (*d / "d.jsonl").string());
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return d;
  }();
  return *dir;
}

std::string trace(int config) {
  return (traces() / ("d.c" + std::to_string(config) + ".jsonl")).string();
}

TEST(ReplayDiff, ATraceWithItselfIsIdentical) {
  const auto r = run_loopscope("replay diff " + trace(4) + " " + trace(4));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("identical"), std::string::npos) << r.out;
  const auto j = run_loopscope("replay diff " + trace(4) + " " + trace(4) + " --json");
  EXPECT_EQ(j.exit_code, 0);
  const nlohmann::json d = nlohmann::json::parse(j.out);
  EXPECT_TRUE(d["identical"].get<bool>());
  EXPECT_TRUE(d["first_difference"].is_null());
  EXPECT_TRUE(d["vehicles"].empty());
}

TEST(ReplayDiff, Config4AgainstConfig6SaysWhereTheyPartAndWhatMemoryChanged) {
  const auto r = run_loopscope("replay diff " + trace(4) + " " + trace(6));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("(Config 4 \u00B7 reroute-no-memory)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("first difference at line "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("  A: {\"type\":"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("vehicles that differ: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("only in A: vehicle 5 between obstacles 41 32"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("totals (means a vehicle): travel 278.43 -> 36.81"), std::string::npos)
      << r.out;

  const auto j = run_loopscope("replay diff " + trace(4) + " " + trace(6) + " --json");
  ASSERT_EQ(j.exit_code, 0);
  const nlohmann::json d = nlohmann::json::parse(j.out);
  EXPECT_FALSE(d["identical"].get<bool>());
  EXPECT_EQ(d["configs"], nlohmann::json::array({4, 6}));
  const int line = d["first_difference"]["line"];
  EXPECT_GT(line, 1);
  EXPECT_NE(d["first_difference"]["a"]["text"], d["first_difference"]["b"]["text"]);
  EXPECT_GT(d["vehicles"].size(), 0u);
  EXPECT_GT(d["loops"]["only_in_a"].size(), 0u);
  EXPECT_LE(d["loops"]["only_in_a"].size(), d["loops"]["a"].get<size_t>());
  EXPECT_LE(d["loops"]["only_in_b"].size(), d["loops"]["b"].get<size_t>());
  EXPECT_DOUBLE_EQ(d["totals"]["b"]["success_rate"].get<double>(), 1.0);
  for (const auto& v : d["vehicles"]) {
    EXPECT_DOUBLE_EQ(v["delta"]["travel_s"].get<double>(),
                     v["b"]["travel_s"].get<double>() - v["a"]["travel_s"].get<double>());
  }
}

TEST(ReplayDiff, TracesOfTwoDrawsAreRefusedNamingWhatDiffers) {
  const fs::path other = scratch.fresh("other.jsonl");
  auto r = run_loopscope("run --config 4 --seed 2 --trace " + other.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_loopscope("replay diff " + trace(4) + " " + other.string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("are not traces of one draw: the vehicles: vehicle 0 goes"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(r.out.empty());
  r = run_loopscope("replay diff " + trace(4));
  EXPECT_EQ(r.exit_code, 2) << "B is required";
  r = run_loopscope("replay diff " + trace(4) + " /nonexistent.jsonl");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("/nonexistent.jsonl"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace loopscope
