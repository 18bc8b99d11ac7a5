#include <gtest/gtest.h>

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

std::string trace(const std::string& name) {
  return std::string(LOOPSCOPE_TEST_DATA) + "/traces/" + name;
}

const testing::ScratchDir scratch_dir("loopscope_cli_replay_");

fs::path scratch(const std::string& name) { return scratch_dir.fresh(name); }

TEST(ReplayCommand, InfoDescribesTheTrace) {
  const auto r = run_loopscope("replay info " + trace("two_c6.jsonl") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["complete"], true);
  EXPECT_EQ(j["vehicles"], 2);
  EXPECT_EQ(j["events"], 50);
  EXPECT_EQ(j["event_types"]["receive"], 2);
  EXPECT_EQ(j["config"]["id"], 6);
  EXPECT_EQ(j["end_s"], 41.0);
  // Each vehicle's trip, as the header draws it.
  ASSERT_EQ(j["trips"].size(), 2u);
  EXPECT_EQ(j["trips"][1]["vehicle"], 1);
  EXPECT_EQ(j["trips"][0]["source"], "0");
  EXPECT_EQ(j["trips"][1]["depart_s"], 1.0);
  const auto text = run_loopscope("replay info " + trace("two_c6.jsonl"));
  ASSERT_EQ(text.exit_code, 0);
  EXPECT_NE(text.out.find("reroute-memory"), std::string::npos) << text.out;
}

TEST(ReplayCommand, StateOutsideTheTracesTimeSpanIsRefused) {
  // two_c6.jsonl ends at t = 41 s; its ends themselves are states it had.
  for (const char* at : {"0", "41"}) {
    EXPECT_EQ(run_loopscope("replay state " + trace("two_c6.jsonl") + " --at " + at).exit_code, 0)
        << at;
  }
  for (const char* at : {"41.5", "-3", "5000"}) {
    const auto r = run_loopscope("replay state " + trace("two_c6.jsonl") + " --at " + at);
    EXPECT_EQ(r.exit_code, 2) << at;
    EXPECT_NE(r.err.find(std::string("loopscope replay: --at ") + at +
                         " s is outside the trace's time span (0 to 41 s in " +
                         trace("two_c6.jsonl") + ")"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(r.out, "");
  }
}

// A copy of `name` whose network calls its nodes as a user's file would.
std::string trace_with_node_ids(const std::string& name, const std::vector<std::string>& ids) {
  std::ifstream in(trace(name));
  std::string header, rest, line;
  std::getline(in, header);
  while (std::getline(in, line)) rest += line + "\n";
  auto j = nlohmann::json::parse(header);
  for (size_t k = 0; k < ids.size(); ++k) j["network"]["nodes"][k]["id"] = ids[k];
  const fs::path out = scratch("ids_" + name);
  std::ofstream(out) << j.dump() << "\n" << rest;
  return out.string();
}

TEST(ReplayCommand, NodesAreNamedByTheFilesIds) {
  const std::vector<std::string> ids = {"home", "P", "A", "Q", "B", "goal"};
  const std::string loop = trace_with_node_ids("loop_c4.jsonl", ids);
  auto r = run_loopscope("replay loops " + loop);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("oscillates between obstacles A B from 4.00 s"), std::string::npos) << r.out;
  r = run_loopscope("replay loops --json " + loop);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["loops"][0]["obstacles"], nlohmann::json::parse("[2,4]"));  // indices stay
  EXPECT_EQ(j["loops"][0]["obstacle_names"], nlohmann::json::parse(R"(["A","B"])"));

  const std::string two = trace_with_node_ids("two_c6.jsonl", ids);
  r = run_loopscope("replay events " + two + " --to 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("obstacle at A appears"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("v0 departs from home, route home P A Q"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("v0 moves home -> P, arrives 2.000"), std::string::npos) << r.out;
  r = run_loopscope("replay state " + two + " --at 13");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("active obstacles: A B"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("A->P [12.00, 14.00]"), std::string::npos) << r.out;
  // The generator's own ids (n0, n1, ...) say no more than the index: numbers, as before.
  r = run_loopscope("replay loops " + trace("loop_c4.jsonl"));
  EXPECT_NE(r.out.find("obstacles 2 4 from"), std::string::npos) << r.out;
}

TEST(ReplayCommand, StateAtTGivesEveryVehicle) {
  const auto r = run_loopscope("replay state " + trace("two_c6.jsonl") + " --at 13 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["vehicles"].size(), 2u);
  // At 13: vehicle 0 backtracks A -> P (12..14), vehicle 1 starts to (13..15).
  EXPECT_EQ(j["vehicles"][0]["status"], "backtracking");
  EXPECT_EQ(j["vehicles"][0]["from"], 2);
  EXPECT_EQ(j["vehicles"][0]["to"], 1);
  EXPECT_EQ(j["vehicles"][0]["x"], 15.0);
  EXPECT_EQ(j["vehicles"][0]["route"], nlohmann::json::parse("[1,4,3]"));
  EXPECT_EQ(j["vehicles"][0]["memory"], nlohmann::json::parse("[2]"));
  EXPECT_EQ(j["vehicles"][1]["status"], "backtracking");
  EXPECT_EQ(j["active_obstacles"], nlohmann::json::parse("[2,4]"));
  EXPECT_EQ(j["counters"]["recalculations"], 2);
  const auto text = run_loopscope("replay state " + trace("two_c6.jsonl") + " --at 13");
  ASSERT_EQ(text.exit_code, 0);
  EXPECT_NE(text.out.find("backtracking"), std::string::npos) << text.out;
}

TEST(ReplayCommand, EventsOfOneVehicleInAWindow) {
  const auto r = run_loopscope("replay events " + trace("two_c6.jsonl") +
                               " --vehicle 1 --from 4 --to 13 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream lines(r.out);
  int n = 0;
  for (std::string line; std::getline(lines, line); ++n) {
    const auto e = nlohmann::json::parse(line);
    EXPECT_EQ(e["vehicle"], 1) << line;
    EXPECT_GE(e["t"].get<double>(), 4.0);
    EXPECT_LE(e["t"].get<double>(), 13.0);
  }
  EXPECT_EQ(n, 6);  // receive, arrive, blocked, reroute, unblocked, backtrack
  const auto text = run_loopscope("replay events " + trace("two_c6.jsonl") + " --vehicle 1");
  ASSERT_EQ(text.exit_code, 0);
  EXPECT_NE(text.out.find("v1 receives obstacle 2 from v0"), std::string::npos) << text.out;
}

TEST(ReplayCommand, LoopsInConfig4AndNoneInConfig6) {
  const auto c4 = run_loopscope("replay loops " + trace("loop_c4.jsonl") + " --json");
  ASSERT_EQ(c4.exit_code, 0) << c4.err;
  const auto j = nlohmann::json::parse(c4.out);
  ASSERT_EQ(j["loops"].size(), 1u);
  EXPECT_EQ(j["loops"][0]["kind"], "oscillation");
  EXPECT_EQ(j["loops"][0]["obstacles"], nlohmann::json::parse("[2,4]"));
  EXPECT_GE(j["loops"][0]["cycles"].get<int>(), 2);
  const auto c6 = run_loopscope("replay loops " + trace("loop_c6.jsonl"));
  ASSERT_EQ(c6.exit_code, 0);
  EXPECT_NE(c6.out.find("no routing loops"), std::string::npos) << c6.out;
}

TEST(ReplayCommand, VerifyAndClip) {
  const auto ok = run_loopscope("replay verify " + trace("loop_c4.jsonl"));
  EXPECT_EQ(ok.exit_code, 0) << ok.out << ok.err;
  EXPECT_NE(ok.out.find("verify: OK"), std::string::npos);
  const fs::path clip = scratch("clip.jsonl");
  const auto c = run_loopscope("replay clip " + trace("loop_c4.jsonl") + " -o " + clip.string() +
                               " --from 10 --to 60 --json");
  ASSERT_EQ(c.exit_code, 0) << c.err;
  EXPECT_EQ(nlohmann::json::parse(c.out)["to"], 60.0);
  const auto v = run_loopscope("replay verify " + clip.string() + " --json");
  EXPECT_EQ(v.exit_code, 0) << v.out;
  EXPECT_EQ(nlohmann::json::parse(v.out)["ok"], true);
  const auto loops = run_loopscope("replay loops " + clip.string() + " --json");
  ASSERT_EQ(loops.exit_code, 0);
  EXPECT_EQ(nlohmann::json::parse(loops.out)["loops"].size(), 1u);  // the clip shows the loop

  const auto cut = run_loopscope("replay verify " + trace("cut_after_line_30.jsonl"));
  EXPECT_EQ(cut.exit_code, 1);
  EXPECT_NE(cut.err.find("warning"), std::string::npos) << cut.err;
}

TEST(ReplayCommand, BadTracesExitOneNamingFileLineAndField) {
  const std::string bad = trace("bad/event_node_out_of_range.jsonl");
  for (const char* sub : {"info", "state --at 3", "events", "loops", "verify"}) {
    const auto r = run_loopscope(std::string("replay ") + sub + " " + bad);
    EXPECT_EQ(r.exit_code, 1) << sub;
    EXPECT_NE(r.err.find(bad + ":9: move.to: node 99 out of range (6 nodes)"), std::string::npos)
        << sub << ": " << r.err;
  }
  const fs::path out = scratch("never.jsonl");
  const auto c = run_loopscope("replay clip " + bad + " -o " + out.string());
  EXPECT_EQ(c.exit_code, 1);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(out.string() + ".tmp"));
  const auto missing = run_loopscope("replay info /no/such/trace.jsonl");
  EXPECT_EQ(missing.exit_code, 1);
  EXPECT_NE(missing.err.find("/no/such/trace.jsonl"), std::string::npos);
}

TEST(ReplayCommand, UsageErrorsExitTwo) {
  const std::string t = trace("two_c6.jsonl");
  const std::vector<std::string> usage_errors = {"replay",
                                                 "replay state " + t,
                                                 "replay state " + t + " --at x",
                                                 "replay state " + t + " --at nan",
                                                 "replay fly " + t,
                                                 "replay info",
                                                 "replay clip " + t,
                                                 "replay events " + t + " --vehicle 9",
                                                 "replay events " + t + " --from 5 --to 1"};
  for (const std::string& args : usage_errors) {
    const auto r = run_loopscope(args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_FALSE(r.err.empty()) << args;
  }
}

}  // namespace
}  // namespace loopscope
