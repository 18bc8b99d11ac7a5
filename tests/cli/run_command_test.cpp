#include <gtest/gtest.h>
#include <unistd.h>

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

TEST(RunCommand, CsvHasEveryVehicleOfEveryRunAsTheSweepsVehiclesCsvDoes) {
  const fs::path csv = scratch("run.csv");
  fs::remove(csv);
  const auto r = run_loopscope("run --config all --seed 3 --vehicles 7 --obstacles 4 --csv " +
                               csv.string() + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line,
            "run,vehicles,obstacles,pattern,trial,config,vehicle,travel_s,wait_s,recalculations,"
            "encounters,repeat_encounters,backtracks,distance_m,finished,source,destination,"
            "depart_s");
  int rows = 0;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    ASSERT_EQ(f.size(), 18u) << line;
    const int run = std::stoi(f[0]), vehicle = std::stoi(f[6]);
    const auto& v = j["runs"][run]["vehicles"][vehicle];
    EXPECT_EQ(std::stoi(f[5]), j["runs"][run]["config"].get<int>());
    EXPECT_EQ(std::stod(f[7]), v["travel_s"].get<double>()) << line;
    // The same trip in both: the table and --json name its ends and its departure alike.
    EXPECT_EQ(f[15], v["source"].get<std::string>()) << line;
    EXPECT_EQ(f[16], v["destination"].get<std::string>()) << line;
    EXPECT_EQ(std::stod(f[17]), v["depart_s"].get<double>()) << line;
    EXPECT_LE(v["depart_s"].get<double>(), 10.0);
    ++rows;
  }
  EXPECT_EQ(rows, 6 * 7);
}

TEST(RunCommand, OdTripsComeFromTheTripTableAndReplayVerifiesThem) {
  const std::string net = std::string(LOOPSCOPE_TEST_DATA) + "/networks/tntp/tiny_net.tntp";
  const fs::path trace = scratch("od.jsonl");
  const std::string args =
      "run --network " + net + " --pattern od --vehicles 40 --obstacles 1 --config 6 --json";
  auto one = run_loopscope(args + " --threads 1 --trace " + trace.string());
  ASSERT_EQ(one.exit_code, 0) << one.err;
  const auto j = nlohmann::json::parse(one.out);
  ASSERT_EQ(j["runs"][0]["vehicles"].size(), 40u);
  for (const auto& v : j["runs"][0]["vehicles"]) {
    // Zones 1 and 2 (ids "1", "2") are the trip table's only origins and destinations.
    const std::string from = v["source"].get<std::string>(),
                      to = v["destination"].get<std::string>();
    EXPECT_TRUE((from == "1" && to == "2") || (from == "2" && to == "1")) << from << " " << to;
  }
  const auto two = run_loopscope(args + " --threads 2");
  ASSERT_EQ(two.exit_code, 0) << two.err;
  EXPECT_EQ(one.out, two.out) << "the same results on any number of route threads";
  for (const char* threads : {"", " --threads 1", " --threads 3"}) {  // the re-run's
    const auto verify = run_loopscope("replay verify " + trace.string() + threads);
    EXPECT_EQ(verify.exit_code, 0) << threads << verify.out << verify.err;
    EXPECT_NE(verify.out.find("re-run: ok"), std::string::npos) << threads << verify.out;
  }
  EXPECT_EQ(run_loopscope("replay verify " + trace.string() + " --threads 300").exit_code, 2);
}

TEST(RunCommand, BadArgumentsAreUsageErrorsWithExitTwo) {
  for (const char* args :
       {"run --config 7", "run --config x", "run --vehicles 0", "run --vehicles abc",
        "run --pattern diagonal", "run --bogus", "run --obstacles -1", "", "fly"}) {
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

namespace loopscope {
namespace {

// City-scale traces (docs/trace.md): gzip that zcat reads, every reader reads, and traces
// that keep only some vehicles' events, as a clip does.
TEST(RunCommand, GzipTracesAreReadByZcatAndReplay) {
  const fs::path gz = scratch("city.jsonl.gz");
  auto r = run_loopscope("run --config 6 --vehicles 15 --obstacles 6 --trace " + gz.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const fs::path plain = scratch("city.jsonl");
  r = run_loopscope("run --config 6 --vehicles 15 --obstacles 6 --trace " + plain.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto unzipped = testing::run_command("zcat " + gz.string());
  ASSERT_EQ(unzipped.exit_code, 0) << unzipped.err;
  EXPECT_EQ(unzipped.out, testing::slurp(plain.string()));
  EXPECT_LT(fs::file_size(gz), fs::file_size(plain));
  r = run_loopscope("replay verify " + gz.string());
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  // --config all names the files before both extensions.
  const fs::path all = scratch("all.jsonl.gz");
  r = run_loopscope("run --config all --vehicles 5 --obstacles 2 --trace " + all.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(scratch("all.c3.jsonl.gz")));
}

TEST(RunCommand, TraceVehiclesKeepsOnlyThoseVehiclesAndReplayAcceptsIt) {
  const fs::path some = scratch("some.jsonl");
  auto r = run_loopscope(
      "run --config 4 --vehicles 15 --obstacles 6 --trace-vehicles 2,7 --trace " + some.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string text = testing::slurp(some.string());
  const auto header = nlohmann::json::parse(text.substr(0, text.find('\n')));
  ASSERT_TRUE(header.contains("clip")) << header.dump();
  EXPECT_EQ(header["clip"]["vehicles"], nlohmann::json::array({2, 7}));
  EXPECT_EQ(header["clip"]["source"], "run");
  size_t line_start = text.find('\n') + 1;
  int events = 0;
  while (line_start < text.size()) {
    const size_t end = text.find('\n', line_start);
    const auto j = nlohmann::json::parse(text.substr(line_start, end - line_start));
    if (j.contains("vehicle") && j["type"] != "broadcast") {
      const int v = j["vehicle"];
      EXPECT_TRUE(v == 2 || v == 7) << j.dump();
    }
    ++events;
    line_start = end + 1;
  }
  EXPECT_GT(events, 4);
  r = run_loopscope("replay verify " + some.string());
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  // No temporary left beside it.
  for (const auto& entry : fs::directory_iterator(some.parent_path())) {
    EXPECT_EQ(entry.path().filename().string().find("some.jsonl.tmp"), std::string::npos)
        << entry.path();
  }
  r = run_loopscope("run --config 4 --vehicles 15 --trace-vehicles 99 --trace " +
                    scratch("none.jsonl").string());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("vehicle 99 out of range"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(scratch("none.jsonl")));
}

}  // namespace
}  // namespace loopscope
