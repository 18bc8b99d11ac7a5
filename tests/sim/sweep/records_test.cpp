#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "sim/base/csv.h"
#include "sim/rng.h"
#include "sim/sweep/records.h"

namespace loopscope {
namespace {

TEST(SweepCsv, NumbersReadBackBitIdentical) {
  Rng rng(42);
  for (int i = 0; i < 2000; ++i) {
    const double v = (rng.uniform01() - 0.5) * std::pow(10.0, rng.uniform_int(-12, 12));
    double back = 0;
    ASSERT_TRUE(csv_double(shortest_number(v), "f", 2, "x", &back).ok());
    EXPECT_EQ(std::memcmp(&v, &back, sizeof v), 0) << shortest_number(v);
  }
  EXPECT_EQ(shortest_number(0.1), "0.1");
  EXPECT_EQ(shortest_number(300.0), "300");
  EXPECT_EQ(shortest_number(std::nan("")), "");
  double nan = 0;
  ASSERT_TRUE(csv_double("", "f", 2, "x", &nan).ok());
  EXPECT_TRUE(std::isnan(nan));
}

TEST(SweepCsv, FixedNumbersForPeople) {
  EXPECT_EQ(fixed_number(23.15, 1), "23.1");  // 23.15 is 23.149999... in binary
  EXPECT_EQ(fixed_number(2.0, 2), "2.00");
  EXPECT_EQ(fixed_number(-0.04, 1), "0.0");  // no "-0.0"
  EXPECT_EQ(fixed_number(-1.25, 1), "-1.2");
  EXPECT_EQ(fixed_number(std::nan(""), 1), "");
}

TEST(SweepCsv, ParseErrorsNameFileLineAndField) {
  CsvTable t;
  Status s = parse_csv("a,b\n1,2\n3\n", "x.csv", &t);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message(), "x.csv:3: 1 fields, the header has 2");
  EXPECT_FALSE(parse_csv("", "x.csv", &t).ok());
  EXPECT_NE(parse_csv("a\n\"q\"\n", "x.csv", &t).message().find("x.csv:2: quoted"),
            std::string::npos);
  ASSERT_TRUE(parse_csv("# comment\na,b\n# more\n1,2\n", "x.csv", &t, true).ok());
  ASSERT_EQ(t.rows.size(), 1u);
  EXPECT_EQ(t.row_lines[0], 4);
  int64_t v = 0;
  s = csv_int("1.5", "x.csv", 7, "trial", &v);
  EXPECT_EQ(s.message(), "x.csv:7: field 'trial': '1.5' is not an integer");
}

RunRecord sample_record() {
  RunRecord r;
  r.run = 17;
  r.cell = 2;
  r.vehicles = 35;
  r.obstacles = 6;
  r.pattern = Pattern::kRandom;
  r.trial = 2;
  r.config = 5;
  r.seed = 0xfedcba9876543210ULL;
  r.metrics.end_s = 123.456;
  r.metrics.mean_travel_s = 1.0 / 3.0;
  r.metrics.mean_wait_s = 2.5e-7;
  r.metrics.mean_recalculations = 1.6;
  r.metrics.mean_encounters = 0.2;
  r.metrics.mean_repeat_encounters = 0.0;
  r.metrics.mean_backtracks = 0.1;
  r.metrics.mean_distance_m = 1234.5678;
  r.metrics.success_rate = 34.0 / 35.0;
  r.metrics.messages = 6;
  r.metrics.message_bytes = 96;
  return r;
}

TEST(SweepCsv, RunsRowsRoundTripToTheSameBytes) {
  std::string text = runs_csv_header();
  append_runs_csv_row(sample_record(), &text);
  std::vector<RunRecord> back;
  ASSERT_TRUE(parse_runs_csv(text, "runs.csv", &back).ok());
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].seed, 0xfedcba9876543210ULL);
  EXPECT_EQ(back[0].pattern, Pattern::kRandom);
  EXPECT_EQ(back[0].metrics.mean_travel_s, 1.0 / 3.0);
  std::string again = runs_csv_header();
  append_runs_csv_row(back[0], &again);
  EXPECT_EQ(again, text);
}

TEST(SweepCsv, EachRowsCommandLineSetsItsOwnVariantsValues) {
  SweepGrid grid;
  grid.vary = {{"memory.policy", {"\"persistent\"", "\"expiry\""}}, {"comm.loss", {"0", "0.5"}}};
  grid.max_depart_s = 40.0;
  RunCommandLines commands(grid);
  RunRecord r = sample_record();
  const std::string base =
      "loopscope run --seed 0 --vehicles 35 --obstacles 6 --pattern random --trial 2 --config 5";
  // Variants in the order the grid makes them, the last key fastest; each asked again after
  // another, so a line made once per variant is still that variant's.
  const std::string want[] = {
      base + " --set departure_window_s=40.0",
      base + " --set comm.loss=0.5 --set departure_window_s=40.0",
      base + " --set departure_window_s=40.0 --set memory.policy=expiry",
      base + " --set comm.loss=0.5 --set departure_window_s=40.0 --set memory.policy=expiry"};
  for (int pass = 0; pass < 2; ++pass) {
    for (int64_t v = 3; v >= 0; --v) {
      r.variant = v;
      EXPECT_EQ(commands(r), want[v]) << v;
    }
  }
  // Another row of a variant made before: its own fields, the variant's --set.
  r.trial = 0;
  r.variant = 1;
  EXPECT_EQ(commands(r),
            "loopscope run --seed 0 --vehicles 35 --obstacles 6 --pattern random --trial 0 "
            "--config 5 --set comm.loss=0.5 --set departure_window_s=40.0");
}

TEST(SweepCsv, BadRunsRowNamesLineAndField) {
  std::string text = runs_csv_header();
  append_runs_csv_row(sample_record(), &text);
  std::string bad = text;
  bad.replace(bad.find(",random,"), 8, ",diagonal,");
  std::vector<RunRecord> back;
  Status s = parse_runs_csv(bad, "d/runs.csv", &back);
  EXPECT_EQ(s.message(),
            "d/runs.csv:2: field 'pattern': 'diagonal' is not left-right, random or od");
  bad = text;
  bad.replace(bad.find("memory-only"), 11, "reroute-memory");
  s = parse_runs_csv(bad, "d/runs.csv", &back);
  EXPECT_NE(s.message().find("d/runs.csv:2: field 'config_name'"), std::string::npos)
      << s.message();
  s = parse_runs_csv("run,cell\n1,2\n", "d/runs.csv", &back);
  EXPECT_NE(s.message().find("d/runs.csv:1: not a runs.csv header"), std::string::npos);
}

TEST(SweepCsv, VehicleRowsOnePerVehicle) {
  const RunRecord r = sample_record();
  std::vector<VehicleMetrics> v(3);
  v[1].travel_s = 300.0;
  v[1].finished = false;
  v[2].finished = true;
  std::string text;
  append_vehicles_csv_rows(r, v, &text);
  CsvTable t;
  ASSERT_TRUE(parse_csv(vehicles_csv_header() + text, "v.csv", &t).ok());
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_EQ(t.header[kVehiclesCsvVehicleColumn], "vehicle");
  EXPECT_EQ(t.rows[1][kVehiclesCsvRunColumn], "17");
  EXPECT_EQ(t.rows[1][kVehiclesCsvVehicleColumn], "1");
  EXPECT_EQ(t.rows[1][7], "300");
  EXPECT_EQ(t.rows[2][14], "1");
  EXPECT_EQ(t.rows[1][14], "0");
  // Whose trip: source, destination (by index without names) and departure.
  ASSERT_EQ(t.header.size(), 18u);
  EXPECT_EQ(t.header[15], "source");
  EXPECT_EQ(t.header[17], "depart_s");
  v[2].source = 4;
  v[2].destination = 9;
  v[2].depart_s = 2.5;
  std::string named;
  append_vehicles_csv_rows(r, v, &named);
  ASSERT_TRUE(parse_csv(vehicles_csv_header() + named, "v.csv", &t).ok());
  EXPECT_EQ(t.rows[2][15], "4");
  EXPECT_EQ(t.rows[2][16], "9");
  EXPECT_EQ(t.rows[2][17], "2.5");
}

}  // namespace
}  // namespace loopscope
