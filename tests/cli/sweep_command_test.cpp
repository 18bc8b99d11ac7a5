#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/cli/cli_support.h"

namespace loopscope {
namespace {

namespace fs = std::filesystem;
using testing::run_loopscope;
using testing::slurp;

const testing::ScratchDir scratch_dir("loopscope_cli_sweep_");

fs::path scratch(const std::string& name) { return scratch_dir.fresh(name); }

size_t lines(const fs::path& p) {
  const std::string text = slurp(p.string());
  return static_cast<size_t>(std::count(text.begin(), text.end(), '\n'));
}

const char* kSmall = "--vehicles 5,12 --obstacles 4 --trials 2";

TEST(SweepCommand, SmallGridWritesEveryFile) {
  const fs::path out = scratch("small");
  const auto r = run_loopscope(std::string("sweep ") + kSmall + " --out " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;  // no progress line when stderr is not a terminal
  EXPECT_NE(r.out.find("48 runs (8 cells x 6 configurations)"), std::string::npos) << r.out;
  for (const char* f : {"runs.csv", "vehicles.csv", "summary.csv", "summary.md", "table1.csv",
                        "table1.md", "table1.tex", "paper-comparison.md", "manifest.json"}) {
    EXPECT_TRUE(fs::exists(out / f)) << f;
    EXPECT_FALSE(fs::exists(out / (std::string(f) + ".tmp"))) << f;
  }
  EXPECT_EQ(lines(out / "runs.csv"), 1u + 48u);
  EXPECT_EQ(lines(out / "vehicles.csv"), 1u + (5 + 12) * 2 * 2 * 6);
}

TEST(SweepCommand, GridFileAndFlagsOverrideIt) {
  const fs::path dir = scratch("grid");
  fs::create_directories(dir);
  std::ofstream(dir / "grid.json")
      << R"({"vehicles":[5],"obstacles":[3],"trials":2,"configs":[2,4,6]})";
  const auto r = run_loopscope("sweep --grid " + (dir / "grid.json").string() +
                               " --trials 3 --patterns random --out " + (dir / "out").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(lines(dir / "out" / "runs.csv"),
            1u + 1 * 3 * 3);  // 1 cell condition x 3 trials x 3 configs
  EXPECT_NE(slurp((dir / "out" / "runs.csv").string()).find(",random,"), std::string::npos);
}

TEST(SweepCommand, ThreadCountDoesNotChangeAnyByte) {
  const fs::path one = scratch("one"), two = scratch("two");
  ASSERT_EQ(run_loopscope(std::string("sweep ") + kSmall + " --threads 1 --out " + one.string())
                .exit_code,
            0);
  ASSERT_EQ(run_loopscope(std::string("sweep ") + kSmall + " --threads 2 --out " + two.string())
                .exit_code,
            0);
  for (const auto& e : fs::directory_iterator(one)) {
    EXPECT_EQ(slurp(e.path().string()), slurp((two / e.path().filename()).string()))
        << e.path().filename();
  }
}

TEST(SweepCommand, AGridVariesScenarioKeysInNamedColumnsOnAnyThreadCount) {
  const fs::path dir = scratch("vary");
  fs::create_directories(dir);
  std::ofstream(dir / "grid.json")
      << R"({"vehicles":[10],"obstacles":[4],"patterns":["left-right"],"trials":2,"configs":[4,6],
            "scenario":{"hold_down":{"duration_s":20}},
            "vary":{"memory.capacity":[1,null],"memory.policy":["persistent","expiry"]}})";
  const std::string grid = " --grid " + (dir / "grid.json").string();
  ASSERT_EQ(run_loopscope("sweep" + grid + " --threads 1 --out " + (dir / "a").string()).exit_code,
            0);
  ASSERT_EQ(run_loopscope("sweep" + grid + " --threads 2 --out " + (dir / "b").string()).exit_code,
            0);
  const std::string runs = slurp((dir / "a" / "runs.csv").string());
  EXPECT_EQ(
      runs.substr(0, runs.find('\n'))
          .find("run,cell,vehicles,obstacles,pattern,trial,memory.capacity,memory.policy,config,"),
      0u)
      << runs.substr(0, 200);
  EXPECT_EQ(lines(dir / "a" / "runs.csv"), 1u + 4 * 2 * 2);  // 4 variants x 2 trials x 2 configs
  EXPECT_NE(runs.find(",1,persistent,4,"), std::string::npos);
  EXPECT_NE(runs.find(",null,expiry,6,"), std::string::npos);
  for (const auto& e : fs::directory_iterator(dir / "a")) {
    EXPECT_EQ(slurp(e.path().string()), slurp((dir / "b" / e.path().filename()).string()))
        << e.path().filename();
  }
}

// The fields of a CSV line without quoted fields.
std::vector<std::string> fields_of(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string f; std::getline(ss, f, ',');) out.push_back(f);
  return out;
}

TEST(SweepCommand, EveryRowsCommandRerunsItExactly) {
  // A grid with a base scenario and varied keys, under a master seed other than 1: the row's
  // cell seed alone (its `seed`) would give another run.
  const fs::path dir = scratch("rerun");
  fs::create_directories(dir);
  std::ofstream(dir / "grid.json")
      << R"({"vehicles":[9],"obstacles":[5],"patterns":["random"],"trials":2,"configs":[4,6],
            "scenario":{"horizon_s":120},"vary":{"memory.capacity":[1,null]}})";
  ASSERT_EQ(run_loopscope("sweep --seed 7 --grid " + (dir / "grid.json").string() + " --out " +
                          (dir / "out").string())
                .exit_code,
            0);
  std::ifstream in(dir / "out" / "runs.csv");
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = fields_of(line);
  const auto column = [&](const std::string& name) {
    return static_cast<size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  ASSERT_EQ(header.back(), "command");
  ASSERT_LT(column("master_seed"), header.size());
  int rows = 0;
  while (std::getline(in, line)) {
    const std::vector<std::string> f = fields_of(line);
    ASSERT_EQ(f.size(), header.size()) << line;
    EXPECT_EQ(f[column("master_seed")], "7");
    const std::string command = f.back();
    ASSERT_EQ(command.rfind("loopscope run ", 0), 0u) << command;
    const auto r = run_loopscope(command.substr(std::string("loopscope ").size()) + " --json");
    ASSERT_EQ(r.exit_code, 0) << command << ": " << r.err;
    const auto j = nlohmann::json::parse(r.out)["runs"][0];
    EXPECT_EQ(j["mean"]["travel_s"].get<double>(), std::stod(f[column("mean_travel_s")]))
        << command;
    EXPECT_EQ(j["mean"]["wait_s"].get<double>(), std::stod(f[column("mean_wait_s")])) << command;
    EXPECT_EQ(j["end_s"].get<double>(), std::stod(f[column("end_s")])) << command;
    ++rows;
  }
  EXPECT_EQ(rows, 2 * 2 * 2);  // 2 variants x 2 trials x 2 configs
  // The paper's grid says nothing but the flags: no --set of a paper default.
  ASSERT_EQ(run_loopscope("sweep --vehicles 5 --obstacles 2 --trials 1 --configs 1 --out " +
                          (dir / "plain").string())
                .exit_code,
            0);
  const std::string plain = slurp((dir / "plain" / "runs.csv").string());
  EXPECT_NE(plain.find(",loopscope run --seed 1 --vehicles 5 --obstacles 2 --pattern left-right "
                       "--trial 0 --config 1\n"),
            std::string::npos)
      << plain;
}

TEST(SweepCommand, BadFlagsAreUsageErrors) {
  for (const char* args : {"--trials 0", "--trials x", "--vehicles 15,abc", "--vehicles 0",
                           "--configs 7", "--configs 1,1", "--patterns diagonal", "--shard 0/3",
                           "--shard 4/3", "--shard 2", "--threads -1", "--bogus"}) {
    const fs::path out = scratch("bad");
    const auto r = run_loopscope(std::string("sweep ") + args + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_FALSE(r.err.empty()) << args;
    EXPECT_FALSE(fs::exists(out)) << args;
  }
  const auto r = run_loopscope("sweep --trials 0");
  EXPECT_NE(r.err.find("trials: must be at least 1 (got 0)"), std::string::npos) << r.err;
}

// A job array's task index outside 1..N (an --array=0-3 or 1-5 for 4 shards) is refused
// before anything is read or run: before the network, and before a checkpoint in --out.
TEST(SweepCommand, ShardOutsideTheArrayIsRefusedUpFront) {
  for (const char* shard : {"5/4", "0/4"}) {
    const fs::path out = scratch("outside");
    const auto r = run_loopscope(std::string("sweep --network /no/such/network.graphml --shard ") +
                                 shard + " --resume --out " + out.string());
    EXPECT_EQ(r.exit_code, 2) << shard;
    EXPECT_NE(
        r.err.find(std::string("loopscope sweep: --shard: '") + shard + "' needs 1 <= K <= N"),
        std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(out)) << shard;
  }
}

TEST(SweepCommand, ImpossibleGridIsRefusedUpFrontAndWritesNothing) {
  const fs::path out = scratch("impossible");
  auto r = run_loopscope("sweep --obstacles 6,85 --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("cell (15 vehicles, 85 obstacles, left-right, trial 0)"), std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(out));
  // More vehicles than the network's nodes can host beside 20 obstacles.
  r = run_loopscope("sweep --vehicles 400 --patterns random --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("too few free nodes"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  // A shard refuses the grid too, even when the impossible cell is another shard's.
  r = run_loopscope("sweep --obstacles 6,85 --shard 2/2 --out " + out.string());
  EXPECT_EQ(r.exit_code, 2);
}

TEST(SweepCommand, BadGridFileNamesFileAndField) {
  const fs::path dir = scratch("badgrid");
  fs::create_directories(dir);
  std::ofstream(dir / "g.json") << R"({"vehicles":[15,"many"]})";
  auto r =
      run_loopscope("sweep --grid " + (dir / "g.json").string() + " --out " + (dir / "o").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("g.json: field 'vehicles[1]': must be an integer"), std::string::npos)
      << r.err;
  r = run_loopscope("sweep --grid " + (dir / "missing.json").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("cannot read " + (dir / "missing.json").string() + ": No such file"),
            std::string::npos)
      << r.err;
}

TEST(SweepCommand, UnwritableOutputIsARuntimeError) {
  const fs::path dir = scratch("ro");
  fs::create_directories(dir);
  std::ofstream(dir / "file") << "x";  // a file where the output directory should go
  const auto r =
      run_loopscope(std::string("sweep ") + kSmall + " --out " + (dir / "file").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("cannot create the directory " + (dir / "file").string()), std::string::npos)
      << r.err;
}

}  // namespace
}  // namespace loopscope
