#include "sim/io/trace_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "sim/base/file_io.h"
#include "sim/base/json_text.h"
#include "sim/base/number_text.h"
#include "sim/engine.h"
#include "sim/io/network_generator.h"
#include "tests/sim/test_support.h"

namespace loopscope {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

std::string temp_path(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "loopscope_trace_test";
  fs::create_directories(dir);
  return (dir / name).string();
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<json> read_lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<json> lines;
  std::string line;
  while (std::getline(in, line)) lines.push_back(json::parse(line));  // throws if invalid
  return lines;
}

Scenario paper_draw(const Network& g, int vehicles, int obstacles, Pattern p, int trial) {
  ScenarioSpec spec;
  spec.vehicles = vehicles;
  spec.obstacles = obstacles;
  spec.pattern = p;
  Scenario s;
  EXPECT_TRUE(generate_scenario(g, spec, cell_seed(1, spec, trial), &s).ok());
  return s;
}

Status write_trace(const Network& g, const Scenario& s, const Config& c, const std::string& path,
                   bool receive_events = true, RunMetrics* metrics = nullptr) {
  TraceWriterOptions options;
  options.receive_events = receive_events;
  TraceWriter writer(path, options);
  TraceHeaderInfo info;
  info.seed = 1;
  if (Status st = writer.begin(g, s, c, info); !st.ok()) return st;
  Engine engine(g);
  RunMetrics m = engine.run(s, c, &writer);
  if (metrics) *metrics = m;
  return writer.commit(m);
}

class TraceWriterTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { network_ = new Network(generate_network()); }
  static void TearDownTestSuite() { delete network_; }
  static Network* network_;
};
Network* TraceWriterTest::network_ = nullptr;

TEST_F(TraceWriterTest, SameSeedGivesByteIdenticalTrace) {
  const Scenario a = paper_draw(*network_, 55, 20, Pattern::kLeftRight, 0);
  const Scenario b = paper_draw(*network_, 55, 20, Pattern::kLeftRight, 0);
  const std::string p1 = temp_path("same1.jsonl"), p2 = temp_path("same2.jsonl");
  ASSERT_TRUE(write_trace(*network_, a, config_by_id(4), p1).ok());
  ASSERT_TRUE(write_trace(*network_, b, config_by_id(4), p2).ok());
  const std::string t1 = read_file(p1);
  EXPECT_GT(t1.size(), 10000u);
  EXPECT_EQ(t1, read_file(p2));
  // A different trial draws something else.
  const Scenario c = paper_draw(*network_, 55, 20, Pattern::kLeftRight, 1);
  const std::string p3 = temp_path("other.jsonl");
  ASSERT_TRUE(write_trace(*network_, c, config_by_id(4), p3).ok());
  EXPECT_NE(t1, read_file(p3));
}

TEST_F(TraceWriterTest, ConfigurationsOfOneCellShareVehiclesAndObstacles) {
  const Scenario s = paper_draw(*network_, 35, 6, Pattern::kRandom, 2);
  std::vector<json> headers;
  for (int id = 1; id <= 6; ++id) {
    const std::string p = temp_path("cell" + std::to_string(id) + ".jsonl");
    ASSERT_TRUE(write_trace(*network_, s, config_by_id(id), p).ok());
    headers.push_back(read_lines(p).front());
  }
  EXPECT_TRUE(headers[0]["obstacles"].empty());  // Config 1: obstacles removed
  EXPECT_EQ(headers[0]["config"]["comm"], false);
  for (int k = 1; k < 6; ++k) {
    EXPECT_EQ(headers[k]["vehicles"], headers[0]["vehicles"]);
    EXPECT_EQ(headers[k]["obstacles"], headers[1]["obstacles"]);
    EXPECT_EQ(headers[k]["obstacles"].size(), 6u);
    EXPECT_EQ(headers[k]["config"]["id"], k + 1);
  }
}

// Recomputes docs/model.md's per-vehicle metrics from the events alone.
struct Recomputed {
  double depart = 0, finish = -1, wait = 0, blocked_since = -1, distance = 0;
  int recalcs = 0, encounters = 0, repeats = 0, backtracks = 0;
  std::set<int> blocked_at;
  int arc_from = -1, arc_to = -1;
  double arc_t0 = 0, arc_t1 = 0;
};

void check_required_fields(const json& e) {
  static const std::map<std::string, std::vector<std::string>> kRequired = {
      {"depart", {"vehicle", "node", "route"}},
      {"move", {"vehicle", "from", "to", "arrive_s"}},
      {"arrive", {"vehicle", "node"}},
      {"blocked", {"vehicle", "node"}},
      {"broadcast", {"vehicle", "node"}},
      {"receive", {"vehicle", "node", "sender"}},
      {"reroute", {"vehicle", "at", "reason", "excluded", "route"}},
      {"backtrack", {"vehicle", "from", "to", "arrive_s"}},
      {"unblocked", {"vehicle", "node", "reason"}},
      {"finish", {"vehicle", "node"}},
      {"obstacle_on", {"node"}},
      {"obstacle_off", {"node"}},
  };
  ASSERT_TRUE(e.contains("type") && e["type"].is_string()) << json_text(e);
  ASSERT_TRUE(e.contains("t") && e["t"].is_number()) << json_text(e);
  auto it = kRequired.find(e["type"]);
  ASSERT_NE(it, kRequired.end()) << "unknown event type: " << json_text(e);
  for (const std::string& field : it->second)
    EXPECT_TRUE(e.contains(field)) << field << " in " << json_text(e);
}

double arc_length(const json& header, int from, int to) {
  const auto& a = header["network"]["nodes"][from];
  const auto& b = header["network"]["nodes"][to];
  return std::hypot(a["x"].get<double>() - b["x"].get<double>(),
                    a["y"].get<double>() - b["y"].get<double>());
}

// Takes one vehicle event into its vehicle's recomputed metrics.
void take_event(const json& header, const json& e, Recomputed* r) {
  const double t = e["t"];
  const std::string type = e["type"];
  if (type == "depart") {
    r->depart = t;
  } else if (type == "move" || type == "backtrack") {
    r->arc_from = e["from"];
    r->arc_to = e["to"];
    r->arc_t0 = t;
    r->arc_t1 = e["arrive_s"];
    if (type == "backtrack") ++r->backtracks;
  } else if (type == "arrive") {
    r->distance += arc_length(header, r->arc_from, r->arc_to);
    r->arc_from = -1;
  } else if (type == "blocked") {
    ++r->encounters;
    if (!r->blocked_at.insert(e["node"].get<int>()).second) ++r->repeats;
    r->blocked_since = t;
  } else if (type == "unblocked") {
    r->wait += t - r->blocked_since;
    r->blocked_since = -1;
  } else if (type == "reroute") {
    ++r->recalcs;
    EXPECT_TRUE(e["route"].is_null() || e["route"].is_array());
  } else if (type == "finish") {
    r->finish = t;
  }
}

// The summary entry `sv` against what the events give; returns the vehicle's travel time.
double expect_vehicle_matches(const json& header, Recomputed r, const json& sv, size_t i) {
  const double horizon = header["config"]["horizon_s"];
  const bool finished = r.finish >= 0;
  if (!finished) {
    if (r.blocked_since >= 0) r.wait += horizon - r.blocked_since;
    if (r.arc_from >= 0) {
      r.distance +=
          arc_length(header, r.arc_from, r.arc_to) * (horizon - r.arc_t0) / (r.arc_t1 - r.arc_t0);
    }
  }
  const double travel = (finished ? r.finish : horizon) - r.depart;
  EXPECT_EQ(sv["finished"], finished) << i;
  EXPECT_NEAR(sv["travel_s"].get<double>(), travel, 1e-9) << i;
  EXPECT_NEAR(sv["wait_s"].get<double>(), r.wait, 1e-9) << i;
  EXPECT_EQ(sv["recalculations"], r.recalcs) << i;
  EXPECT_EQ(sv["encounters"], r.encounters) << i;
  EXPECT_EQ(sv["repeat_encounters"], r.repeats) << i;
  EXPECT_EQ(sv["backtracks"], r.backtracks) << i;
  EXPECT_NEAR(sv["distance_m"].get<double>(), r.distance, 1e-6) << i;
  return travel;
}

TEST_F(TraceWriterTest, EveryLineParsesHasRequiredFieldsAndSummaryMatchesEvents) {
  for (int id : {2, 3, 4, 5, 6}) {
    SCOPED_TRACE("config " + std::to_string(id));
    const Scenario s = paper_draw(*network_, 55, 20, Pattern::kLeftRight, 0);
    const std::string p = temp_path("fields" + std::to_string(id) + ".jsonl");
    ASSERT_TRUE(write_trace(*network_, s, config_by_id(id), p).ok());
    const std::vector<json> lines = read_lines(p);
    ASSERT_GE(lines.size(), 3u);
    const json& header = lines.front();
    EXPECT_EQ(header["type"], "header");
    EXPECT_EQ(header["format"], "loopscope-trace");
    EXPECT_EQ(header["version"], 1);
    for (const char* key : {"generator", "seed", "config", "network", "vehicles", "obstacles"}) {
      EXPECT_TRUE(header.contains(key)) << key;
    }
    EXPECT_EQ(header["network"]["nodes"].size(), 86u);
    EXPECT_EQ(header["network"]["arcs"].size(), 322u);
    const json& summary = lines.back();
    ASSERT_EQ(summary["type"], "summary");

    std::vector<Recomputed> v(header["vehicles"].size());
    int broadcasts = 0;
    double last_t = 0;
    for (size_t k = 1; k + 1 < lines.size(); ++k) {
      const json& e = lines[k];
      check_required_fields(e);
      const double t = e["t"];
      EXPECT_GE(t, last_t) << "t went backwards at line " << k + 1;
      last_t = t;
      if (e["type"] == "broadcast") ++broadcasts;
      if (e.contains("vehicle")) take_event(header, e, &v[e["vehicle"].get<size_t>()]);
    }
    ASSERT_EQ(summary["vehicles"].size(), v.size());
    double mean_travel = 0;
    for (size_t i = 0; i < v.size(); ++i) {
      mean_travel += expect_vehicle_matches(header, v[i], summary["vehicles"][i], i);
    }
    EXPECT_NEAR(summary["mean"]["travel_s"].get<double>(),
                mean_travel / static_cast<double>(v.size()), 1e-9);
    EXPECT_EQ(summary["messages"], broadcasts);
    EXPECT_EQ(summary["message_bytes"], 16 * broadcasts);
  }
}

TEST_F(TraceWriterTest, ReceiveEventsCanBeLeftOutAndTheHeaderSaysSo) {
  const Scenario s = paper_draw(*network_, 15, 6, Pattern::kLeftRight, 0);
  const std::string with = temp_path("with.jsonl"), without = temp_path("without.jsonl");
  ASSERT_TRUE(write_trace(*network_, s, config_by_id(5), with, true).ok());
  ASSERT_TRUE(write_trace(*network_, s, config_by_id(5), without, false).ok());
  auto count_receives = [](const std::vector<json>& lines) {
    return std::count_if(lines.begin(), lines.end(),
                         [](const json& e) { return e["type"] == "receive"; });
  };
  const auto a = read_lines(with), b = read_lines(without);
  EXPECT_GT(count_receives(a), 0);
  EXPECT_EQ(count_receives(b), 0);
  EXPECT_EQ(a.front()["receive_events"], true);
  EXPECT_EQ(b.front()["receive_events"], false);
  EXPECT_EQ(a.back(), b.back());  // same run, same summary
}

TEST_F(TraceWriterTest, NumbersAreWrittenExactlyAsNlohmannWritesThem) {
  for (double x : {0.0, 2.0, 0.1, 1.0 / 3.0, 123456.789, 1e-7, 1e21, 299.99999999999994}) {
    std::string s;
    append_json_number(&s, x);
    EXPECT_EQ(s, json(x).dump());
    EXPECT_EQ(json::parse(s).get<double>(), x);  // round trip
  }
}

TEST_F(TraceWriterTest, UnwritableTraceFailsAndAbandonedTraceLeavesNoFile) {
  const Scenario s = paper_draw(*network_, 15, 6, Pattern::kLeftRight, 0);
  const Status st = write_trace(*network_, s, config_by_id(2), "/nonexistent-dir/x/trace.jsonl");
  EXPECT_FALSE(st.ok());
  EXPECT_NE(st.message().find("/nonexistent-dir/x/trace.jsonl"), std::string::npos);
  EXPECT_EQ(st.message(), "cannot write /nonexistent-dir/x/trace.jsonl: No such file or directory");

  const std::string p = temp_path("abandoned.jsonl");
  fs::remove(p);
  {
    TraceWriter writer(p);
    ASSERT_TRUE(writer.begin(*network_, s, config_by_id(2), {}).ok());
    EXPECT_TRUE(fs::exists(temporary_path_for(p)));
    EXPECT_FALSE(fs::exists(p));  // not under its final name until commit
  }
  EXPECT_FALSE(fs::exists(temporary_path_for(p)));
  EXPECT_FALSE(fs::exists(p));
}

}  // namespace
}  // namespace loopscope
