#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "sim/base/csv.h"
#include "sim/sweep/output.h"
#include "tests/sim/sweep/sweep_test_support.h"

namespace loopscope {
namespace {

namespace fs = std::filesystem;
using testing::files_in;
using testing::kWholeFiles;
using testing::paper_data;
using testing::read_file;
using testing::scratch_dir;
using testing::small_grid;
using testing::sweep_network;

fs::path run_to(const std::string& name, const SweepGrid& grid, SweepRunOptions options) {
  const fs::path dir = scratch_dir(name);
  const Status s = write_sweep(sweep_network(), grid, options, paper_data(), dir.string(), nullptr);
  EXPECT_TRUE(s.ok()) << s.message();
  return dir;
}

CsvTable csv(const fs::path& p) {
  CsvTable t;
  const Status s = parse_csv(read_file(p), p.string(), &t);
  EXPECT_TRUE(s.ok()) << s.message();
  return t;
}

size_t column(const CsvTable& t, const std::string& name) {
  for (size_t c = 0; c < t.header.size(); ++c) {
    if (t.header[c] == name) return c;
  }
  ADD_FAILURE() << "no column " << name;
  return 0;
}

TEST(SweepOutput, SmallGridCsvsParseWithOneRowPerRunAndPerVehicle) {
  const SweepGrid grid = small_grid();
  const fs::path dir = run_to("small", grid, testing::run_options(1, 2));
  EXPECT_EQ(files_in(dir), kWholeFiles);  // and no .tmp left behind

  const CsvTable runs = csv(dir / "runs.csv");
  ASSERT_EQ(static_cast<int64_t>(runs.rows.size()), grid.run_count());
  int64_t expected_vehicles = 0;
  for (size_t i = 0; i < runs.rows.size(); ++i) {
    EXPECT_EQ(runs.rows[i][column(runs, "run")], std::to_string(i));
    expected_vehicles += std::stoi(runs.rows[i][column(runs, "vehicles")]);
  }
  // 5- and 12-vehicle cells, 2 patterns x 2 trials x 6 configs each.
  EXPECT_EQ(expected_vehicles, (5 + 12) * 2 * 2 * 6);
  const CsvTable vehicles = csv(dir / "vehicles.csv");
  EXPECT_EQ(static_cast<int64_t>(vehicles.rows.size()), expected_vehicles);

  // Per run, the mean of its vehicles' travel times is the run's mean_travel_s.
  std::map<std::string, std::pair<double, int>> per_run;
  for (const auto& row : vehicles.rows) {
    auto& [sum, n] = per_run[row[column(vehicles, "run")]];
    sum += std::stod(row[column(vehicles, "travel_s")]);
    ++n;
  }
  for (const auto& row : runs.rows) {
    const auto& [sum, n] = per_run[row[column(runs, "run")]];
    EXPECT_NEAR(sum / n, std::stod(row[column(runs, "mean_travel_s")]), 1e-9);
  }

  const CsvTable table1 = csv(dir / "table1.csv");
  EXPECT_EQ(static_cast<int64_t>(table1.rows.size()), grid.condition_count() * 6);
  const CsvTable summary = csv(dir / "summary.csv");
  EXPECT_EQ(summary.rows.size(), 6u + 3u);  // six configurations, three comparisons
}

// Table I and Table II recomputed here from runs.csv alone, by this test's own arithmetic.
TEST(SweepOutput, TablesAreTheMeansAndIntervalsOfRunsCsv) {
  SweepGrid grid = small_grid();
  grid.trials = 3;
  const fs::path dir = run_to("tables", grid, testing::run_options(5, 2));
  const CsvTable runs = csv(dir / "runs.csv");
  // Student t with 2 degrees of freedom has F(t) = 1/2 + t / (2 sqrt(2 + t^2)), so its
  // 0.975 quantile is a sqrt(2 / (1 - a^2)) with a = 2 * 0.975 - 1.
  const double t975_df2 = 0.95 * std::sqrt(2.0 / (1.0 - 0.95 * 0.95));

  // (vehicles, obstacles, pattern, config) -> the trials' mean travel, wait, recalculations.
  using Key = std::tuple<std::string, std::string, std::string, std::string>;
  std::map<Key, std::vector<std::array<double, 3>>> by_condition;
  std::map<std::string, std::map<std::string, std::vector<double>>> travel_by_config_trial;
  for (const auto& r : runs.rows) {
    const Key key{r[column(runs, "vehicles")], r[column(runs, "obstacles")],
                  r[column(runs, "pattern")], r[column(runs, "config")]};
    by_condition[key].push_back({std::stod(r[column(runs, "mean_travel_s")]),
                                 std::stod(r[column(runs, "mean_wait_s")]),
                                 std::stod(r[column(runs, "mean_recalculations")])});
    travel_by_config_trial[r[column(runs, "config")]][r[column(runs, "trial")]].push_back(
        std::stod(r[column(runs, "mean_travel_s")]));
  }

  const CsvTable table1 = csv(dir / "table1.csv");
  ASSERT_EQ(table1.rows.size(), by_condition.size());
  const char* metrics[] = {"travel_s", "wait_s", "recalculations"};
  for (const auto& row : table1.rows) {
    const Key key{row[0], row[1], row[2], row[3]};
    const auto& trials = by_condition.at(key);
    ASSERT_EQ(trials.size(), 3u);
    for (size_t m = 0; m < 3; ++m) {
      const double mean = (trials[0][m] + trials[1][m] + trials[2][m]) / 3;
      double ss = 0;
      for (const auto& t : trials) ss += (t[m] - mean) * (t[m] - mean);
      const double half = t975_df2 * std::sqrt(ss / 2) / std::sqrt(3.0);
      const std::string col = metrics[m];
      EXPECT_NEAR(std::stod(row[column(table1, col + "_mean")]), mean, 1e-9) << col;
      EXPECT_NEAR(std::stod(row[column(table1, col + "_ci95_lo")]), mean - half, 1e-9) << col;
      EXPECT_NEAR(std::stod(row[column(table1, col + "_ci95_hi")]), mean + half, 1e-9) << col;
    }
  }

  const CsvTable summary = csv(dir / "summary.csv");
  std::map<std::string, double> travel_mean;
  for (const auto& row : summary.rows) {
    if (row[0] != "mean") continue;
    const auto& by_trial = travel_by_config_trial.at(row[1]);
    double total = 0;
    int n = 0;
    for (const auto& [trial, values] : by_trial) {
      for (double v : values) total += v, ++n;
    }
    EXPECT_EQ(n, grid.condition_count() * 3);
    travel_mean[row[1]] = total / n;
    EXPECT_NEAR(std::stod(row[column(summary, "travel_s_mean")]), total / n, 1e-9);
  }
  for (const auto& row : summary.rows) {
    if (row[0] != "percent_change") continue;
    const double expected = (travel_mean[row[1]] - travel_mean[row[2]]) / travel_mean[row[2]] * 100;
    EXPECT_NEAR(std::stod(row[column(summary, "travel_s_mean")]), expected, 1e-9) << row[3];
    EXPECT_EQ(row[column(summary, "travel_s_ci95_lo")], "");
  }
}

TEST(SweepOutput, ByteIdenticalOnOneAndManyThreads) {
  const SweepGrid grid = small_grid();
  const fs::path one = run_to("t1", grid, testing::run_options(3, 1));
  const fs::path many = run_to("t4", grid, testing::run_options(3, 4));
  for (const std::string& f : kWholeFiles) {
    EXPECT_EQ(read_file(one / f), read_file(many / f)) << f;
  }
  const fs::path other_seed = run_to("s4", grid, testing::run_options(4, 4));
  EXPECT_NE(read_file(one / "runs.csv"), read_file(other_seed / "runs.csv"));
}

TEST(SweepOutput, PaperGridIsByteIdenticalOnOneAndTwoThreads) {
  const SweepGrid grid;  // the paper's: 216 runs
  const fs::path one = run_to("paper1", grid, testing::run_options(1, 1));
  const fs::path two = run_to("paper2", grid, testing::run_options(1, 2));
  for (const std::string& f : kWholeFiles) {
    EXPECT_EQ(read_file(one / f), read_file(two / f)) << f;
  }
  EXPECT_EQ(csv(one / "runs.csv").rows.size(), 216u);
  // Table I has the paper's 12 rows.
  const std::string md = read_file(one / "table1.md");
  EXPECT_EQ(std::count(md.begin(), md.end(), '\n'), 4 + 2 + 12);
}

TEST(SweepOutput, ShardWritesOnlyItsDataAndManifest) {
  const fs::path dir = run_to("shard", small_grid(), testing::run_options(1, 2, ShardSpec{2, 3}));
  EXPECT_EQ(files_in(dir), (std::vector<std::string>{"manifest.json", "runs.csv", "vehicles.csv"}));
  const CsvTable runs = csv(dir / "runs.csv");
  EXPECT_EQ(static_cast<int64_t>(runs.rows.size()), ShardSpec({2, 3}).cells_in(8) * 6);
  for (const auto& row : runs.rows) EXPECT_EQ(std::stoi(row[column(runs, "cell")]) % 3, 1);
}

TEST(SweepOutput, FailedSweepLeavesNoFiles) {
  const fs::path dir = scratch_dir("failed");
  SweepGrid grid = small_grid();
  grid.obstacles = {85};  // refused by the first draw, inside the run
  const Status s = write_sweep(sweep_network(), grid, testing::run_options(1, 2), paper_data(),
                               dir.string(), nullptr);
  EXPECT_FALSE(s.ok());
  EXPECT_TRUE(files_in(dir).empty());
}

}  // namespace
}  // namespace loopscope
