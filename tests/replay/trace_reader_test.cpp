#include "replay/trace_reader.h"

#include <cmath>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "sim/base/json_text.h"
#include "sim/io/network_json.h"
#include "tests/replay/replay_test_support.h"

namespace loopscope {
namespace {

using testing::fixture;

struct ReadOutcome {
  Status status;
  int64_t events = 0;
  bool complete = false;
  std::vector<std::string> warnings;
};

ReadOutcome read_all(const std::string& path) {
  ReadOutcome r;
  TraceReader reader;
  r.status = reader.open(path);
  if (!r.status.ok()) return r;
  TraceEventLine e;
  while (reader.next(&e)) {
  }
  r.status = reader.status();
  r.events = reader.event_count();
  r.complete = reader.complete();
  r.warnings = reader.warnings();
  return r;
}

TEST(TraceReader, ReadsTheFixtureTraceWithItsHeaderEventsAndSummary) {
  TraceReader reader;
  ASSERT_TRUE(reader.open(fixture("two_c6.jsonl")).ok());
  const TraceHeader& h = reader.header();
  EXPECT_EQ(h.config.id, 6);
  EXPECT_TRUE(h.config.memory);
  EXPECT_EQ(h.network.node_count(), 6);
  EXPECT_EQ(h.network.arc_count(), 14);
  ASSERT_EQ(h.vehicle_count(), 2);
  EXPECT_DOUBLE_EQ(h.scenario.vehicles[1].depart_s, 1.0);
  ASSERT_EQ(h.scenario.obstacles.size(), 2u);
  EXPECT_TRUE(std::isinf(h.scenario.obstacles[0].clear_s));  // "clear_s": null
  TraceEventLine e;
  ASSERT_TRUE(reader.next(&e));
  EXPECT_EQ(e.line, 2);
  EXPECT_EQ(e.event.type, EventType::kObstacleOn);
  EXPECT_EQ(e.text, R"({"type":"obstacle_on","t":0.0,"node":2})");
  int64_t n = 1;
  std::vector<int> first_route;
  while (reader.next(&e)) {
    if (n++ == 2) first_route.assign(e.event.route.begin(), e.event.route.end());
  }
  ASSERT_TRUE(reader.status().ok()) << reader.status().message();
  EXPECT_EQ(first_route, (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(reader.event_count(), 50);
  EXPECT_TRUE(reader.complete());
  EXPECT_TRUE(reader.warnings().empty());
  EXPECT_DOUBLE_EQ(reader.summary().t, 41.0);
  EXPECT_EQ(reader.summary().metrics.vehicles.size(), 2u);
}

// Every malformed fixture gives its own error, naming the file, the line and the field.
struct Malformed {
  const char* file;
  const char* message;  // expected after "<file>:"
};

class MalformedTrace : public ::testing::TestWithParam<Malformed> {};

TEST_P(MalformedTrace, IsRefusedWithItsSpecificError) {
  const Malformed& m = GetParam();
  const std::string path = fixture(std::string("bad/") + m.file);
  const ReadOutcome r = read_all(path);
  ASSERT_FALSE(r.status.ok()) << m.file << " was accepted";
  const std::string expected = path + ":" + m.message;
  EXPECT_EQ(r.status.message().substr(0, expected.size()), expected) << r.status.message();
}

INSTANTIATE_TEST_SUITE_P(
    Fixtures, MalformedTrace,
    ::testing::Values(
        Malformed{"bad_format.jsonl", "1: header.format: \"other-trace\" is not a loopscope trace"},
        Malformed{"bad_version.jsonl",
                  "1: header.version: version 2 is not supported (this reader reads version 1)"},
        Malformed{"header_not_first.jsonl",
                  "1: header.type: \"obstacle_on\": line 1 of a trace must be its header"},
        Malformed{"header_missing_network.jsonl", "1: header.network: missing"},
        Malformed{"header_node_x_string.jsonl",
                  "1: header.network.nodes[2].x: must be a number (got \"20\")"},
        Malformed{"header_arc_to_out_of_range.jsonl",
                  "1: header.network.arcs[3].to: node index 99 out of range (6 nodes)"},
        Malformed{"header_vehicle_source_out_of_range.jsonl",
                  "1: header.vehicles[1].source: node 6 out of range (6 nodes)"},
        Malformed{"header_not_json.jsonl", "1: header: not valid JSON"},
        Malformed{"empty_file.jsonl", " empty file: no trace header"},  // no line to name
        Malformed{"second_header.jsonl", "2: type: a second header"},
        Malformed{"event_not_json.jsonl", "9: not valid JSON"},
        Malformed{"event_not_object.jsonl", "8: an event line must be a JSON object"},
        Malformed{"empty_line.jsonl", "8: an empty line"},
        Malformed{"type_missing.jsonl", "8: type: missing"},
        Malformed{"t_not_a_number.jsonl", "8: arrive.t: expected a number, got \"2.0\""},
        Malformed{"negative_t.jsonl", "2: obstacle_on.t: -1.0 is negative"},
        Malformed{"event_missing_field.jsonl", "9: move.to: missing"},
        Malformed{"event_vehicle_string.jsonl",
                  "8: arrive.vehicle: expected an integer, got \"0\""},
        Malformed{"event_vehicle_out_of_range.jsonl",
                  "8: arrive.vehicle: vehicle 7 out of range (2 vehicles)"},
        Malformed{"event_node_out_of_range.jsonl", "9: move.to: node 99 out of range (6 nodes)"},
        Malformed{"depart_route_not_array.jsonl",
                  "4: depart.route: expected an array of node indices, got \"0,1,2,3\""},
        Malformed{"reroute_bad_reason.jsonl",
                  "18: reroute.reason: \"bogus\" is not one of message, self"},
        Malformed{"t_backwards.jsonl",
                  "10: arrive.t: 1.5 is before the previous event's t 2.0 (line 9)"},
        Malformed{"event_after_horizon.jsonl", "44: arrive.t: 34.0 is after the horizon_s 30.0"},
        Malformed{"move_no_arc.jsonl", "9: move: no arc 1->3 in the network"},
        Malformed{"move_off_route.jsonl",
                  "9: move.to: vehicle 0's planned route goes 1->2, not to 4"},
        Malformed{"missing_move.jsonl",
                  "11: arrive: vehicle 0 is at node 1 (line 8): its next event must be move"},
        Malformed{"arrive_wrong_node.jsonl",
                  "8: arrive.node: vehicle 0 is on its way to 1 (line 5), not 2"},
        Malformed{"arrive_wrong_time.jsonl",
                  "8: arrive.t: 2.5 is not the arrive_s 2.0 of its movement at line 5"},
        Malformed{"blocked_without_obstacle.jsonl",
                  "9: blocked.node: no obstacle is active at node 1 at t 2.0"},
        Malformed{"obstacle_not_in_header.jsonl",
                  "3: obstacle_on.node: no obstacle window of the header opens at node 5 at t 0.0"},
        Malformed{"depart_wrong_time.jsonl", "6: depart.t: 0.5 is not vehicle 1's depart_s 1.0"},
        Malformed{"receive_without_broadcast.jsonl",
                  "14: receive: no broadcast of node 2 by vehicle 0 at t 4.0"},
        Malformed{"excluded_not_ascending.jsonl",
                  "34: reroute.excluded: must be ascending and distinct"},
        Malformed{"unblocked_wrong_reason.jsonl",
                  "19: unblocked.reason: the self reroute before it found a route: must be "
                  "\"rerouted\""},
        Malformed{"backtrack_wrong_to.jsonl",
                  "20: backtrack.to: vehicle 0 came to node 2 from 1, not from 0"},
        Malformed{"finish_not_at_destination.jsonl",
                  "49: finish.node: 2 is not vehicle 0's destination 3"},
        Malformed{"missing_depart.jsonl",
                  "28: vehicle 1 departs at 1.0, within the horizon, but has no depart event"},
        Malformed{"summary_missing_field.jsonl", "52: summary.vehicles[0].travel_s: missing"},
        Malformed{"summary_not_json.jsonl", "52: summary: not valid JSON ("},
        Malformed{"line_after_summary.jsonl", "53: a line after the summary (line 52)"},
        // The limits on untrusted input (sim/base/input_limits.h).
        Malformed{"limit_header_too_deep.jsonl",
                  "1: header: JSON nesting deeper than 64 (limit 64)"},
        Malformed{"limit_event_too_deep.jsonl", "3: JSON nesting deeper than 64 (limit 64)"},
        Malformed{"limit_obstacles_over_nodes.jsonl", "1: header.obstacles: 7 entries (limit 6)"},
        Malformed{"limit_horizon_too_large.jsonl",
                  "1: header.config.horizon_s: is too large (limit 1000000000 s)"},
        Malformed{"limit_depart_too_large.jsonl",
                  "1: header.vehicles[1].depart_s: is too large (limit 1000000000 s)"},
        Malformed{"limit_coordinate_too_large.jsonl",
                  "1: header.network.nodes[2].y: -3e+20 is too large (limit "
                  "1000000000000000000)"}),
    [](const ::testing::TestParamInfo<Malformed>& param_info) {
      std::string name = param_info.param.file;
      name = name.substr(0, name.find('.'));
      return name;
    });

TEST(TraceReader, ATraceCutShortLoadsUpToItsLastCompleteLineWithAWarning) {
  for (const char* name : {"cut_after_line_30.jsonl", "cut_mid_line_31.jsonl"}) {
    SCOPED_TRACE(name);
    const std::string path = fixture(name);
    const ReadOutcome r = read_all(path);
    ASSERT_TRUE(r.status.ok()) << r.status.message();
    EXPECT_FALSE(r.complete);
    EXPECT_EQ(r.events, 29);  // lines 2..30
    ASSERT_FALSE(r.warnings.empty());
    EXPECT_NE(r.warnings.back().find(path + ": no summary line: the trace was cut short"),
              std::string::npos)
        << r.warnings.back();
    EXPECT_NE(r.warnings.back().find("up to line 30"), std::string::npos) << r.warnings.back();
  }
  const ReadOutcome mid = read_all(fixture("cut_mid_line_31.jsonl"));
  ASSERT_EQ(mid.warnings.size(), 2u);
  EXPECT_NE(mid.warnings[0].find(":31: the file ends in the middle of this line"),
            std::string::npos)
      << mid.warnings[0];
}

TEST(TraceReader, ASummaryLineCutShortIsDroppedWithAWarning) {
  const ReadOutcome r = read_all(fixture("cut_mid_summary.jsonl"));
  ASSERT_TRUE(r.status.ok()) << r.status.message();
  EXPECT_FALSE(r.complete);
  EXPECT_EQ(r.events, 50);
  ASSERT_EQ(r.warnings.size(), 2u);
  EXPECT_NE(r.warnings[0].find(":52: the file ends in the middle of this line"), std::string::npos)
      << r.warnings[0];
}

TEST(TraceReader, UnknownEventTypesAndExtraFieldsAreAllowed) {
  // docs/trace.md: fields and event kinds may be added, never renamed or dropped.
  std::vector<std::string> lines = testing::read_lines(fixture("two_c6.jsonl"));
  lines[4] =
      R"({"type":"move","t":0.0,"vehicle":0,"from":0,"to":1,"arrive_s":2.0,"lane":{"k":[1]}})";
  lines.insert(lines.begin() + 5, R"({"type":"weather","t":0.0,"rain":true})");
  lines.insert(lines.begin() + 6, R"({"type":"weather","t":0.0,"rain":false})");
  std::string text;
  for (const std::string& l : lines) text += l + "\n";
  const std::string path = testing::scratch_path("extended.jsonl");
  testing::write_text(path, text);
  const ReadOutcome r = read_all(path);
  ASSERT_TRUE(r.status.ok()) << r.status.message();
  EXPECT_EQ(r.events, 50);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find(":6: 2 line(s) of event types this reader does not know (first: "
                               "\"weather\")"),
            std::string::npos)
      << r.warnings[0];
}

TEST(TraceReader, AMissingFileIsAnErrorNamingIt) {
  const ReadOutcome r = read_all("/no/such/trace.jsonl");
  EXPECT_FALSE(r.status.ok());
  EXPECT_EQ(r.status.message().rfind("/no/such/trace.jsonl: cannot open", 0), 0u)
      << r.status.message();
}

TEST(TraceReader, ReadsATraceInMemoryAsItReadsTheFile) {
  const std::string path = fixture("two_c6.jsonl");
  const std::string text = testing::read_text(path);
  TraceReader reader;
  ASSERT_TRUE(reader.open_buffer(text, "memory.jsonl").ok()) << reader.status().message();
  TraceEventLine e;
  int64_t events = 0;
  double last_t = 0;
  while (reader.next(&e)) {
    ++events;
    last_t = e.event.t;
  }
  ASSERT_TRUE(reader.status().ok()) << reader.status().message();
  const ReadOutcome from_file = read_all(path);
  EXPECT_EQ(events, from_file.events);
  EXPECT_TRUE(reader.complete());
  EXPECT_DOUBLE_EQ(last_t, reader.last_t());
  EXPECT_EQ(reader.path(), "memory.jsonl");
  // Errors name the given name and the line, as they name a file's path.
  std::string broken = text;
  broken.insert(text.find('\n') + 1, "\n");
  TraceReader bad;
  ASSERT_TRUE(bad.open_buffer(broken, "memory.jsonl").ok());
  while (bad.next(&e)) {
  }
  EXPECT_EQ(bad.status().message(), "memory.jsonl:2: an empty line");
}

TEST(TraceReader, ALineOverTheLimitIsRefusedNamingItsLine) {
  // A 65 MiB event line: refused at the 64 MiB limit, from a file and from memory.
  std::string text = testing::read_text(fixture("two_c6.jsonl"));
  const size_t second = text.find('\n') + 1;
  text.insert(second,
              "{\"type\":\"note\",\"pad\":\"" + std::string(size_t{65} << 20, 'x') + "\"}\n");
  const std::string expected = ":2: line: longer than the limit (limit 64 MiB)";
  TraceReader memory;
  ASSERT_TRUE(memory.open_buffer(text, "big.jsonl").ok());
  TraceEventLine e;
  EXPECT_FALSE(memory.next(&e));
  EXPECT_EQ(memory.status().message(), "big.jsonl" + expected);
  const std::string path = testing::scratch_path("big.jsonl");
  testing::write_text(path, text);
  const ReadOutcome r = read_all(path);
  EXPECT_EQ(r.status.message(), path + expected);
}

TEST(TraceReader, TheHeadersNetworkIsReadAsANetworkFileIs) {
  // One reader for both (sim/io/network_json.h): the same checks, and the same message
  // after the place, which is the header's field path instead of a file's line.
  std::string text = testing::read_text(fixture("two_c6.jsonl"));
  const size_t header_end = text.find('\n');
  nlohmann::json header = nlohmann::json::parse(text.substr(0, header_end));
  header["network"]["nodes"][3]["x"] = "abc";
  header["network"]["arcs"][0]["two_way"] = true;  // allowed in both
  text.replace(0, header_end, json_text(header));
  TraceReader reader;
  const Status s = reader.open_buffer(text, "edited.jsonl");
  ASSERT_FALSE(s.ok());
  const std::string what = "nodes[3].x: must be a number (got \"abc\")";
  EXPECT_EQ(s.message(), "edited.jsonl:1: header.network." + what);
  Network g;
  const Status file = parse_network_json(json_text(header["network"]), "net.json", &g);
  ASSERT_FALSE(file.ok());
  EXPECT_EQ(file.message(), "net.json:1: " + what);
}

TEST(TraceReader, AHeaderWithMoreVehiclesThanTheLimitIsRefused) {
  // The count is checked before any entry is read, so the entries need not be vehicles.
  std::string text = testing::read_text(fixture("two_c6.jsonl"));
  const size_t start = text.find("\"vehicles\":[") + 12;
  const size_t end = text.find(']', start);
  std::string many = "0";
  for (int i = 1; i <= 100000; ++i) many += ",0";
  text.replace(start, end - start, many);
  TraceReader reader;
  const Status s = reader.open_buffer(text, "crowd.jsonl");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message(), "crowd.jsonl:1: header.vehicles: 100001 entries (limit 100000)");
}

TEST(TraceReader, EveryTraceTheEngineWritesLoads) {
  // The rules must never refuse the simulator's own output: all six configurations on
  // paper draws, with and without receive lines.
  for (int trial = 0; trial < 3; ++trial) {
    const Pattern pattern = trial % 2 ? Pattern::kRandom : Pattern::kLeftRight;
    const Scenario s = testing::paper_draw(55, 20, pattern, trial);
    for (int id = 1; id <= 6; ++id) {
      for (bool receive : {true, false}) {
        SCOPED_TRACE("trial " + std::to_string(trial) + " config " + std::to_string(id));
        const std::string path = testing::scratch_path("engine.jsonl");
        testing::write_trace(testing::default_network(), s, config_by_id(id), path, receive);
        const ReadOutcome r = read_all(path);
        ASSERT_TRUE(r.status.ok()) << r.status.message();
        EXPECT_TRUE(r.complete);
        EXPECT_TRUE(r.warnings.empty());
        EXPECT_GT(r.events, 55 * 3);
      }
    }
  }
}

}  // namespace
}  // namespace loopscope
