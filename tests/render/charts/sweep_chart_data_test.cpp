#include "render/charts/sweep_chart_data.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "sim/sweep/records.h"
#include "sim/sweep/stats.h"
#include "tests/render/chart_test_support.h"

namespace loopscope {
namespace {

namespace fs = std::filesystem;

// A two-scenario, two-trial, three-configuration sweep, written with the sweep's own writer
// (sim/sweep_csv.h), so these tests read exactly what `loopscope sweep` writes.
struct FakeSweep {
  fs::path dir;
  std::string vehicles_path, runs_path;
};

RunRecord record(int64_t run, int vehicles, int obstacles, int trial, int config) {
  RunRecord r;
  r.run = run;
  r.cell = run / 3;
  r.vehicles = vehicles;
  r.obstacles = obstacles;
  r.pattern = Pattern::kLeftRight;
  r.trial = trial;
  r.config = config;
  r.seed = 7;
  return r;
}

// Vehicle k of a run travels 10 * config + k + trial seconds.
FakeSweep write_fake_sweep(const std::string& name) {
  FakeSweep f;
  f.dir = testing::scratch_dir(name);
  std::string vehicles = vehicles_csv_header(), runs = runs_csv_header();
  int64_t run = 0;
  for (int v : {3, 5}) {
    for (int trial = 0; trial < 2; ++trial) {
      for (int config : {1, 4, 6}) {
        RunRecord r = record(run++, v, 2, trial, config);
        std::vector<VehicleMetrics> metrics(static_cast<size_t>(v));
        double sum = 0;
        for (int k = 0; k < v; ++k) {
          metrics[static_cast<size_t>(k)].travel_s = 10.0 * config + k + trial;
          metrics[static_cast<size_t>(k)].wait_s = config == 1 ? 0.0 : 2.0 * k;
          // Config 4's last vehicle of each run is still travelling at the horizon.
          metrics[static_cast<size_t>(k)].finished = !(config == 4 && k == v - 1);
          sum += metrics[static_cast<size_t>(k)].travel_s;
        }
        r.metrics.mean_travel_s = sum / v;
        append_vehicles_csv_rows(r, metrics, &vehicles);
        append_runs_csv_row(r, &runs);
      }
    }
  }
  f.vehicles_path = (f.dir / "vehicles.csv").string();
  f.runs_path = (f.dir / "runs.csv").string();
  std::ofstream(f.vehicles_path) << vehicles;
  std::ofstream(f.runs_path) << runs;
  return f;
}

std::string write_file(const fs::path& dir, const std::string& name, const std::string& text) {
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

TEST(ChartMetric, NamesRoundTrip) {
  for (const char* name : {"travel", "wait", "recalculations", "encounters", "repeat-encounters",
                           "backtracks", "distance"}) {
    ChartMetric m;
    ASSERT_TRUE(parse_chart_metric(name, &m)) << name;
    EXPECT_STREQ(chart_metric_info(m).name, name);
  }
  ChartMetric m;
  EXPECT_FALSE(parse_chart_metric("speed", &m));
}

TEST(SweepBoxplot, PoolsTrialsPerConfiguration) {
  const FakeSweep f = write_fake_sweep("box_pool");
  std::vector<SweepSample> samples;
  ASSERT_TRUE(read_vehicle_samples(f.vehicles_path, ChartMetric::kTravel, &samples).ok());
  EXPECT_EQ(samples.size(), 2u * 3u * (3u + 5u));
  BoxplotSelection sel;
  sel.vehicles = 5;
  sel.obstacles = 2;
  BoxplotSpec spec;
  ASSERT_TRUE(make_sweep_boxplot(samples, ChartMetric::kTravel, sel, "vehicles.csv", &spec).ok());
  ASSERT_EQ(spec.boxes.size(), 3u);
  EXPECT_EQ(spec.boxes[0].label, "1 No Obs");
  EXPECT_EQ(spec.boxes[1].label, "4 Self");
  EXPECT_EQ(spec.boxes[2].label, "6 Self+OMM");
  EXPECT_EQ(spec.boxes[1].color, config_color(4));
  // Config 4, trials 0 and 1: 40..44 and 41..45.
  EXPECT_EQ(spec.boxes[1].values, (std::vector<double>{40, 41, 42, 43, 44, 41, 42, 43, 44, 45}));
  EXPECT_NE(spec.title.find("5 vehicles, 2 obstacles, left-right (2 trials)"), std::string::npos)
      << spec.title;
  EXPECT_EQ(spec.y_label, "Travel time (s)");
  // One trip per run of Config 4 ends at the horizon: two in the box, none elsewhere.
  EXPECT_EQ(spec.boxes[0].at_horizon, 0);
  EXPECT_EQ(spec.boxes[1].at_horizon, 2);
  EXPECT_EQ(spec.boxes[2].at_horizon, 0);
}

TEST(SweepBoxplot, OneTrialAndChosenConfigurationsInPaperOrder) {
  const FakeSweep f = write_fake_sweep("box_trial");
  std::vector<SweepSample> samples;
  ASSERT_TRUE(read_vehicle_samples(f.vehicles_path, ChartMetric::kWait, &samples).ok());
  BoxplotSelection sel;
  sel.vehicles = 3;
  sel.obstacles = 2;
  sel.trial = 1;
  sel.configs = {6, 4};
  BoxplotSpec spec;
  ASSERT_TRUE(make_sweep_boxplot(samples, ChartMetric::kWait, sel, "v.csv", &spec).ok());
  ASSERT_EQ(spec.boxes.size(), 2u);
  EXPECT_EQ(spec.boxes[0].label, "6 Self+OMM");  // in the order asked
  EXPECT_EQ(spec.boxes[0].values, (std::vector<double>{0, 2, 4}));
  EXPECT_EQ(spec.y_label, "Wait time (s)");

  sel.configs.clear();
  sel.order = ConfigOrder::kPaper;
  sel.trial = -1;
  ASSERT_TRUE(make_sweep_boxplot(samples, ChartMetric::kWait, sel, "v.csv", &spec).ok());
  ASSERT_EQ(spec.boxes.size(), 3u);  // 1, 4, 6 are already in the paper's order
  EXPECT_EQ(spec.boxes[1].label, "4 Self");
}

TEST(SweepBoxplot, EmptySelectionSaysWhatTheSweepHolds) {
  const FakeSweep f = write_fake_sweep("box_empty");
  std::vector<SweepSample> samples;
  ASSERT_TRUE(read_vehicle_samples(f.vehicles_path, ChartMetric::kTravel, &samples).ok());
  BoxplotSelection sel;  // 55 vehicles, 20 obstacles: not in this sweep
  BoxplotSpec spec;
  const Status s = make_sweep_boxplot(samples, ChartMetric::kTravel, sel, f.vehicles_path, &spec);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find(f.vehicles_path), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("55 vehicles, 20 obstacles, left-right"), std::string::npos);
  EXPECT_NE(s.message().find("vehicles 3, 5; obstacles 2"), std::string::npos) << s.message();

  sel.vehicles = 3;
  sel.obstacles = 2;
  sel.configs = {2};
  const Status missing = make_sweep_boxplot(samples, ChartMetric::kTravel, sel, "v.csv", &spec);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.message().find("configuration 2"), std::string::npos) << missing.message();
}

TEST(SweepLines, MeanAndCiOverTrialsPerVehicleCount) {
  const FakeSweep f = write_fake_sweep("lines");
  std::vector<SweepSample> samples;
  ASSERT_TRUE(read_run_samples(f.runs_path, ChartMetric::kTravel, &samples).ok());
  LineSelection sel;
  sel.obstacles = 2;
  LineChartSpec spec;
  ASSERT_TRUE(make_sweep_line_chart(samples, ChartMetric::kTravel, sel, "runs.csv", &spec).ok());
  ASSERT_EQ(spec.series.size(), 2u);
  EXPECT_EQ(spec.series[0].label, "3 vehicles");
  EXPECT_EQ(spec.series[1].label, "5 vehicles");
  ASSERT_EQ(spec.categories.size(), 3u);
  // 5 vehicles, config 6: run means 62 (trial 0) and 63 (trial 1).
  const std::vector<double> trials{62.0, 63.0};
  const MeanCi expected = mean_ci95(trials);
  EXPECT_DOUBLE_EQ(spec.series[1].y[2], 62.5);
  EXPECT_DOUBLE_EQ(spec.series[1].lo[2], expected.lo);
  EXPECT_DOUBLE_EQ(spec.series[1].hi[2], expected.hi);
  EXPECT_LT(spec.series[1].lo[2], 62.5);
  EXPECT_EQ(spec.y_label, "Mean travel time (s)");

  sel.vehicles = {5};
  ASSERT_TRUE(make_sweep_line_chart(samples, ChartMetric::kTravel, sel, "runs.csv", &spec).ok());
  EXPECT_EQ(spec.series.size(), 1u);
  sel.vehicles = {55};
  const Status s = make_sweep_line_chart(samples, ChartMetric::kTravel, sel, "runs.csv", &spec);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("55 vehicles"), std::string::npos) << s.message();
}

TEST(SweepLines, OverlappingIntervalsGetDodgedErrorBarsUnlessAsked) {
  // Two trials give t intervals wide enough that the 3- and 5-vehicle lines' overlap.
  const FakeSweep f = write_fake_sweep("lines-ci");
  std::vector<SweepSample> samples;
  ASSERT_TRUE(read_run_samples(f.runs_path, ChartMetric::kTravel, &samples).ok());
  LineSelection sel;
  sel.obstacles = 2;
  LineChartSpec spec;
  ASSERT_TRUE(make_sweep_line_chart(samples, ChartMetric::kTravel, sel, "runs.csv", &spec).ok());
  ASSERT_TRUE(intervals_overlap(spec));
  EXPECT_EQ(spec.ci, CiStyle::kBars);
  EXPECT_TRUE(spec.dodge);
  EXPECT_NE(spec.title.find("bars: 95% CI"), std::string::npos) << spec.title;

  sel.ci = LineSelection::Ci::kBands;
  ASSERT_TRUE(make_sweep_line_chart(samples, ChartMetric::kTravel, sel, "runs.csv", &spec).ok());
  EXPECT_EQ(spec.ci, CiStyle::kBands);
  EXPECT_FALSE(spec.dodge);
  EXPECT_NE(spec.title.find("bands: 95% CI"), std::string::npos) << spec.title;

  sel.ci = LineSelection::Ci::kNone;
  ASSERT_TRUE(make_sweep_line_chart(samples, ChartMetric::kTravel, sel, "runs.csv", &spec).ok());
  EXPECT_EQ(spec.ci, CiStyle::kNone);
  EXPECT_EQ(spec.title.find("95% CI"), std::string::npos) << spec.title;
}

TEST(SweepCsv, MissingColumnIsNamed) {
  const FakeSweep f = write_fake_sweep("csv_missing");
  std::string text;
  {
    std::ifstream in(f.vehicles_path);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  // Rename the wait_s column: a sweep file of another version.
  text.replace(text.find("wait_s"), 6, "wait_x");
  const std::string path = write_file(f.dir, "renamed.csv", text);
  std::vector<SweepSample> samples;
  EXPECT_TRUE(read_vehicle_samples(path, ChartMetric::kTravel, &samples).ok());
  const Status s = read_vehicle_samples(path, ChartMetric::kWait, &samples);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find(path + ":1: missing column 'wait_s'"), std::string::npos)
      << s.message();
}

TEST(SweepCsv, AnotherFileIsNotTakenForTheSweeps) {
  const fs::path dir = testing::scratch_dir("csv_other");
  const std::string path = write_file(dir, "vehicles.csv", "name,age\nada,36\n");
  std::vector<SweepSample> samples;
  const Status s = read_vehicle_samples(path, ChartMetric::kTravel, &samples);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("not a sweep's vehicles.csv"), std::string::npos) << s.message();

  // runs.csv where vehicles.csv belongs: the header gives it away.
  const FakeSweep f = write_fake_sweep("csv_swapped");
  const Status swapped = read_vehicle_samples(f.runs_path, ChartMetric::kTravel, &samples);
  ASSERT_FALSE(swapped.ok());
  EXPECT_NE(swapped.message().find(f.runs_path + ":1: not a sweep's vehicles.csv"),
            std::string::npos)
      << swapped.message();

  const std::string empty = write_file(dir, "empty.csv", "");
  const Status e = read_vehicle_samples(empty, ChartMetric::kTravel, &samples);
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.message().find(empty), std::string::npos) << e.message();
}

TEST(SweepCsv, BadFieldNamesFileLineAndColumn) {
  const fs::path dir = testing::scratch_dir("csv_bad");
  std::string text = vehicles_csv_header();
  text += "0,3,2,left-right,0,1,0,23.5,0,0,0,0,0,400,1,0,1,0\n";
  text += "0,3,2,left-right,0,1,1,fast,0,0,0,0,0,400,1,0,1,0\n";
  const std::string path = write_file(dir, "vehicles.csv", text);
  std::vector<SweepSample> samples;
  const Status s = read_vehicle_samples(path, ChartMetric::kTravel, &samples);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find(path + ":3:"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("travel_s"), std::string::npos) << s.message();

  std::string bad_config =
      vehicles_csv_header() + "0,3,2,left-right,0,9,0,23.5,0,0,0,0,0,400,1,0,1,0\n";
  const std::string path2 = write_file(dir, "config.csv", bad_config);
  const Status c = read_vehicle_samples(path2, ChartMetric::kTravel, &samples);
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.message().find(path2 + ":2: field 'config'"), std::string::npos) << c.message();
}

TEST(SweepCsv, MissingFileIsNamed) {
  std::vector<SweepSample> samples;
  const Status s = read_run_samples("/nonexistent/runs.csv", ChartMetric::kTravel, &samples);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("/nonexistent/runs.csv"), std::string::npos);
}

}  // namespace
}  // namespace loopscope
