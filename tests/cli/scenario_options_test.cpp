// `loopscope run --scenario/--set/--horizon/--print-scenario` and `loopscope study`, as a user
// runs them (docs/scenario.md, docs/studies.md).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/cli/cli_support.h"

namespace loopscope {
namespace {

namespace fs = std::filesystem;
using testing::run_loopscope;
using testing::ScratchDir;
using testing::slurp;

const ScratchDir scratch("loopscope_scenario_cli_");

std::string write(const std::string& name, const std::string& text) {
  const fs::path path = scratch.fresh(name);
  std::ofstream(path) << text;
  return path.string();
}

// The event lines of a trace (the header, line 1, may differ).
std::string events_of(const std::string& trace) {
  const std::string text = slurp(trace);
  return text.substr(text.find('\n') + 1);
}

TEST(ScenarioOptions, ThePrintedDefaultScenarioPlaysExactlyTheDefaultRun) {
  const auto printed = run_loopscope("run --print-scenario");
  ASSERT_EQ(printed.exit_code, 0) << printed.err;
  const std::string file = write("paper.json", printed.out);
  const std::string a = scratch.fresh("a.jsonl").string();
  const std::string b = scratch.fresh("b.jsonl").string();
  ASSERT_EQ(run_loopscope("run --config 4 --trace " + a).exit_code, 0);
  ASSERT_EQ(run_loopscope("run --config 4 --scenario " + file + " --trace " + b).exit_code, 0);
  EXPECT_EQ(slurp(a), slurp(b));  // header included: the same resolved scenario
  // Read back, it prints the same.
  EXPECT_EQ(run_loopscope("run --print-scenario --scenario " + file).out, printed.out);
}

TEST(ScenarioOptions, FlagsOverrideTheFileAndSetOverridesBoth) {
  const std::string file = write(
      "s.json", R"({"format":"loopscope-scenario","version":1,"vehicles":20,"horizon_s":100})");
  const auto r = run_loopscope("run --print-scenario --scenario " + file +
                               " --vehicles 30 --set vehicles=40 --set memory.policy=expiry"
                               " --horizon 50");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"vehicles\": 40,"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"horizon_s\": 50.0,"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"policy\": \"expiry\","), std::string::npos) << r.out;
}

TEST(ScenarioOptions, BadScenariosExitTwoNameFileLineAndKeyAndWriteNothing) {
  const std::string trace = scratch.fresh("bad.jsonl").string();
  const std::string file = write(
      "bad.json", "{\"format\":\"loopscope-scenario\",\"version\":1,\n\"comm\":{\"los\":0.5}}");
  auto r = run_loopscope("run --scenario " + file + " --trace " + trace);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "loopscope run: " + file +
                       ":2: comm.los: unknown key (did you mean comm.loss?); docs/scenario.md "
                       "lists every key\n");
  r = run_loopscope("run --set adoption.p=1.5 --trace " + trace);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "loopscope run: --set adoption.p=1.5: adoption.p: 1.5 is out of range [0, 1]\n");
  r = run_loopscope("run --scenario /nonexistent/s.json --trace " + trace);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("cannot read /nonexistent/s.json"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(trace));
}

TEST(ScenarioOptions, ANeutralMechanismLeavesTheEventLinesAlone) {
  const std::string a = scratch.fresh("n1.jsonl").string();
  const std::string b = scratch.fresh("n2.jsonl").string();
  ASSERT_EQ(run_loopscope("run --config 6 --trace " + a).exit_code, 0);
  ASSERT_EQ(run_loopscope("run --config 6 --set trust.defence=consensus --set "
                          "trust.consensus=1 --set memory.capacity=null --trace " +
                          b)
                .exit_code,
            0);
  EXPECT_EQ(events_of(a), events_of(b));
  EXPECT_NE(slurp(a), slurp(b));  // the header records what was asked
}

TEST(ScenarioOptions, AMechanismTraceVerifies) {
  const std::string t = scratch.fresh("m.jsonl").string();
  ASSERT_EQ(run_loopscope("run --config 6 --vehicles 20 --set memory.policy=expiry --set "
                          "memory.delta_s=20 --set comm.range_m=150 --set comm.loss=0.1 --trace " +
                          t)
                .exit_code,
            0);
  const std::string events = events_of(t);
  EXPECT_NE(events.find("\"type\":\"forget\""), std::string::npos);
  EXPECT_NE(events.find("\"type\":\"lost\""), std::string::npos);
  const auto v = run_loopscope("replay verify " + t);
  EXPECT_EQ(v.exit_code, 0) << v.out << v.err;
}

TEST(ScenarioOptions, EveryMechanismsTraceVerifiesAndClips) {
  const char* sets[] = {
      "--set memory.policy=confirmation --set memory.delta_s=15 --set "
      "obstacle_windows.duration=fixed --set obstacle_windows.duration_s=20",
      "--set memory.policy=soft --set memory.delta_s=30 --set blockage.partial_fraction=0.5",
      "--set memory.capacity=2 --set hold_down.duration_s=30 --set adoption.p=0.5",
      "--set comm.latency_s=0.5 --set comm.relay=true --set comm.range_m=120",
      "--set trust.attackers=0.3 --set trust.defence=reputation",
      "--set trust.attackers=0.3 --set trust.defence=consensus",
  };
  int k = 0;
  for (const char* set : sets) {
    SCOPED_TRACE(set);
    const std::string t = scratch.fresh("v" + std::to_string(k) + ".jsonl").string();
    const std::string c = scratch.fresh("c" + std::to_string(k++) + ".jsonl").string();
    ASSERT_EQ(run_loopscope(std::string("run --config 6 --vehicles 25 ") + set + " --trace " + t)
                  .exit_code,
              0);
    const auto v = run_loopscope("replay verify " + t);
    EXPECT_EQ(v.exit_code, 0) << v.out << v.err;
    const auto clip = run_loopscope("replay clip " + t + " --from 5 --to 40 -o " + c);
    EXPECT_EQ(clip.exit_code, 0) << clip.err;
    const auto vc = run_loopscope("replay verify " + c);
    EXPECT_EQ(vc.exit_code, 0) << vc.out << vc.err;
  }
}

TEST(StudyCommand, WritesCsvAndSummaryAndRefusesABadStudy) {
  const std::string study = write("s.json", R"({"format":"loopscope-study","version":1,
    "title":"t","base":{"vehicles":10,"obstacles":4},"parameter":"memory.capacity",
    "values":[1,null],"configs":[6],"trials":2})");
  const fs::path out = scratch.fresh("study");
  const auto r =
      run_loopscope("study " + study + " --out " + out.string() + " --no-charts --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string csv = slurp((out / "study.csv").string());
  EXPECT_EQ(csv.rfind("parameter,value,label,series,series_label,config,config_name,trials,", 0),
            0u);
  EXPECT_NE(csv.find("\nmemory.capacity,1,1,"), std::string::npos) << csv;
  EXPECT_TRUE(fs::exists(out / "summary.md"));
  // Again into the same folder: refused, unless --overwrite (which keeps a user's files).
  std::ofstream(out / "notes.txt") << "mine";
  const std::string again = "study " + study + " --out " + out.string() + " --no-charts --quiet";
  const auto refused = run_loopscope(again);
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find(out.string() + " is not empty (notes.txt, study.csv, summary.md)"),
            std::string::npos)
      << refused.err;
  ASSERT_EQ(run_loopscope(again + " --overwrite").exit_code, 0);
  EXPECT_EQ(slurp((out / "study.csv").string()), csv);
  EXPECT_EQ(slurp((out / "notes.txt").string()), "mine");

  const std::string bad = write("bad.json", R"({"format":"loopscope-study","version":1,
    "parameter":"memory.capcity","values":[1]})");
  const fs::path none = scratch.fresh("none");
  const auto b = run_loopscope("study " + bad + " --out " + none.string());
  EXPECT_EQ(b.exit_code, 2);
  EXPECT_NE(b.err.find(":2: parameter: 'memory.capcity' is no scenario key a study sweeps (did "
                       "you mean memory.capacity?)"),
            std::string::npos)
      << b.err;
  EXPECT_FALSE(fs::exists(none));
}

}  // namespace
}  // namespace loopscope
