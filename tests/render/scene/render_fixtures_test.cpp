// The committed render traces are what tests/render/render_fixtures.h makes: so the
// golden images are drawn from runs of the current simulator, and a change to the
// simulator that changes them is seen here first. UPDATE_GOLDEN=1 rewrites them.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/render/render_fixtures.h"

namespace loopscope {
namespace {

std::vector<std::string> read_lines(const std::string& path) {
  std::vector<std::string> lines;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// The header without its generator version, which changes with every release.
nlohmann::json header_without_generator(const std::string& line) {
  nlohmann::json j = nlohmann::json::parse(line);
  j.erase("generator");
  return j;
}

// Named for `ctest -R golden`: the traces are golden data too (UPDATE_GOLDEN=1 rewrites).
class golden_traces : public ::testing::TestWithParam<const char*> {};

TEST_P(golden_traces, CommittedTraceIsWhatTheSimulatorWrites) {
  const std::string name = GetParam();
  const std::string committed = testing::render_trace_path(name);
  const char* update = std::getenv("UPDATE_GOLDEN");
  if (update && std::string(update) == "1") {
    ASSERT_TRUE(testing::write_render_fixture(name, committed).ok());
    std::cerr << "UPDATE_GOLDEN=1: rewrote " << committed << "\n";
  }
  const std::string fresh = std::string(LOOPSCOPE_TEST_BUILD_DIR) + "/" + name + ".jsonl";
  const Status s = testing::write_render_fixture(name, fresh);
  ASSERT_TRUE(s.ok()) << s.message();
  const std::vector<std::string> want = read_lines(fresh);
  const std::vector<std::string> have = read_lines(committed);
  ASSERT_FALSE(have.empty()) << committed << " is missing: make it with UPDATE_GOLDEN=1";
  ASSERT_EQ(have.size(), want.size())
      << committed << " differs from " << fresh << " (rerun with UPDATE_GOLDEN=1 if intended)";
  EXPECT_EQ(header_without_generator(have[0]), header_without_generator(want[0]));
  for (size_t i = 1; i < have.size(); ++i) {
    ASSERT_EQ(have[i], want[i]) << committed << ":" << i + 1 << " differs from " << fresh;
  }
}

INSTANTIATE_TEST_SUITE_P(Render, golden_traces,
                         ::testing::Values("render_loop", "render_grid", "render_empty"));

}  // namespace
}  // namespace loopscope
