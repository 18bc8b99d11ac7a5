// The bad-grid catalogue: every malformed grid under tests/data/grids/bad/ with the exact
// error `sweep --grid` must give for it (docs/bad-inputs.md counts them).
#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "sim/base/input_limits.h"
#include "sim/sweep/grid.h"

namespace loopscope {
namespace {

std::string grid_path(const std::string& name) {
  return std::string(LOOPSCOPE_TEST_DATA) + "/grids/bad/" + name;
}

struct BadGrid {
  const char* file;
  const char* message;  // expected right after "<path>: "
};

void PrintTo(const BadGrid& c, std::ostream* os) { *os << c.file; }

class BadGridFile : public ::testing::TestWithParam<BadGrid> {};

TEST_P(BadGridFile, IsRefusedWithItsErrorAndLeavesTheGridAlone) {
  const BadGrid& c = GetParam();
  const std::string path = grid_path(c.file);
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  SweepGrid grid;
  grid.trials = 7;  // a sentinel: a refused grid must not change *out
  const Status s = load_grid_json(path, &grid);
  ASSERT_FALSE(s.ok()) << c.file << " was accepted";
  const std::string expected = path + ": " + c.message;
  EXPECT_EQ(s.message().substr(0, expected.size()), expected) << s.message();
  EXPECT_EQ(grid.trials, 7);
}

const BadGrid kBadGrids[] = {
    {"not_json.json", "not valid JSON: [json.exception.parse_error.101] parse error at line 2"},
    {"empty.json", "not valid JSON: [json.exception.parse_error.101] parse error at line 1"},
    {"not_object.json", "must be a JSON object"},
    {"unknown_field.json",
     "field 'trails': is not a grid field (vehicles, obstacles, patterns, configs, trials, "
     "max_depart_s, scenario, vary)"},
    {"trials_string.json", "field 'trials': must be an integer"},
    {"trials_zero.json", "trials: must be at least 1 (got 0)"},
    {"trials_float.json", "field 'trials': must be an integer"},
    {"trials_huge.json", "field 'trials': must be an integer"},  // past uint64: a double
    {"vehicles_negative.json", "vehicles: -3 is out of range [1, 100000]"},
    {"vehicles_too_many.json", "vehicles: 200000 is out of range [1, 100000]"},
    {"vehicles_float.json", "field 'vehicles[0]': must be an integer"},
    {"vehicles_not_array.json", "field 'vehicles': must be an array of integers"},
    {"vehicles_twice.json", "vehicles: 15 is listed twice"},
    {"vehicles_empty.json", "vehicles: must list at least one value"},
    {"obstacles_negative.json", "obstacles: -1 is out of range [0, 1000000]"},
    {"configs_seven.json", "configs: 7 is out of range [1, 6]"},
    {"pattern_unknown.json", "field 'patterns[1]': must be \"left-right\" or \"random\""},
    {"patterns_twice.json", "patterns: random is listed twice"},
    {"max_depart_negative.json", "max_depart_s: must be a finite number >= 0"},
    {"max_depart_huge.json", "max_depart_s: too large (limit 1000000000)"},
    {"max_depart_string.json", "field 'max_depart_s': must be a number"},
    {"max_depart_overflow.json", "not valid JSON: a number overflows a double"},
    {"too_many_runs.json", "the grid has more than 10000000 runs (limit 10000000)"},
};

std::string CaseName(const ::testing::TestParamInfo<BadGrid>& info) {
  std::string name = info.param.file;
  name = name.substr(0, name.find('.'));
  return name;
}

INSTANTIATE_TEST_SUITE_P(Catalogue, BadGridFile, ::testing::ValuesIn(kBadGrids), CaseName);

// too_deep.json names its line: the nesting is refused before nlohmann parses it.
TEST(BadGrid, NestingDeeperThanTheLimitIsRefusedWithItsLine) {
  const std::string path = grid_path("too_deep.json");
  SweepGrid grid;
  const Status s = load_grid_json(path, &grid);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message(), path + ":2: JSON nesting deeper than 64 (limit 64)");
}

TEST(BadGrid, EveryFixtureIsInTheCatalogue) {
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(grid_path(""))) {
    (void)e;
    ++files;
  }
  EXPECT_EQ(files, static_cast<int>(std::size(kBadGrids)) + 1);  // + too_deep.json
}

TEST(BadGrid, AFileOverTheSizeLimitIsRefusedBeforeItIsRead) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("loopscope_big_grid_" + std::to_string(::getpid()) + ".json"))
                               .string();
  { std::ofstream(path) << "{"; }
  std::filesystem::resize_file(path, (uint64_t{1} << 20) + 1);  // sparse
  SweepGrid grid;
  const Status s = load_grid_json(path, &grid);
  std::filesystem::remove(path);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message(),
            path + ": the grid file is 1048577 bytes, larger than the limit (limit 1 MiB)");
  // The same limit holds for text handed over in memory.
  const Status t = parse_grid_json(std::string((size_t{1} << 20) + 1, ' '), "mem.json", &grid);
  ASSERT_FALSE(t.ok());
  EXPECT_EQ(t.message(), "mem.json: the grid is larger than the limit (limit 1 MiB)");
}

TEST(BadGrid, ALongListIsCheckedForDuplicatesInReasonableTime) {
  // 100,000 distinct vehicle counts fit in a 1 MiB grid; a pairwise duplicate test would
  // take 5e9 comparisons. With the paper's other lists it makes 7.2 million runs: allowed.
  std::string text = "{\"vehicles\":[1";
  for (int v = 2; v <= limits::kMaxVehicles; ++v) text += "," + std::to_string(v);
  text += "]}";
  ASSERT_LE(text.size(), size_t{1} << 20);
  SweepGrid grid;
  const Status s = parse_grid_json(text, "long.json", &grid);
  ASSERT_TRUE(s.ok()) << s.message();
  EXPECT_EQ(grid.vehicles.size(), static_cast<size_t>(limits::kMaxVehicles));
  EXPECT_EQ(grid.run_count(), 7'200'000);
}

}  // namespace
}  // namespace loopscope
