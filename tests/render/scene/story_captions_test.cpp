// The loop videos' words, exactly: captions from a hand-made story and from the loop fixture
// trace, the cards and the outcome lines.
#include "render/scene/story_captions.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "replay/timeline.h"
#include "replay/vehicle_story.h"
#include "sim/node_names.h"
#include "tests/render/render_fixtures.h"

namespace loopscope {
namespace {

const Timeline& loop_timeline() {
  static const Timeline* t = [] {
    auto* timeline = new Timeline();
    const Status s = Timeline::load(testing::render_trace_path("render_loop"), timeline);
    EXPECT_TRUE(s.ok()) << s.message();
    return timeline;
  }();
  return *t;
}

const NodeNames& loop_names() {
  static const NodeNames names(loop_timeline().header().network);
  return names;
}

StoryEvent blocked(double t, int node, int nth) {
  StoryEvent e;
  e.kind = StoryKind::kBlocked;
  e.t = t;
  e.node = node;
  e.nth = nth;
  return e;
}

StoryEvent reroute(double t, RerouteReason reason, std::vector<int> excluded,
                   std::vector<int> route, int backtrack_to = -1, int heard = -1) {
  StoryEvent e;
  e.kind = StoryKind::kReroute;
  e.t = t;
  e.node = route.empty() ? -1 : route.front();
  e.reason = reason;
  e.route_found = !route.empty();
  e.excluded = std::move(excluded);
  e.route = std::move(route);
  e.backtrack_to = backtrack_to;
  e.heard = heard;
  return e;
}

TEST(StoryCaptions, HandMadeStoryWithoutMemory) {
  VehicleStory story;
  story.vehicle = 0;
  StoryEvent depart;
  depart.kind = StoryKind::kDepart;
  depart.t = 0.25;
  depart.node = 0;
  depart.destination = 3;
  StoryEvent waited;
  waited.kind = StoryKind::kUnblocked;
  waited.t = 60.0;
  waited.node = 2;
  waited.unblock = UnblockReason::kWaited;
  StoryEvent cleared = waited;
  cleared.t = 61.0;
  cleared.unblock = UnblockReason::kCleared;
  StoryEvent finish;
  finish.kind = StoryKind::kFinish;
  finish.t = 64.24;
  finish.node = 3;
  story.events = {depart,
                  blocked(36.3, 2, 2),
                  reroute(44.3, RerouteReason::kSelf, {2}, {1, 4, 3}, 1),
                  blocked(52.1, 4, 1),
                  reroute(53.0, RerouteReason::kMessage, {5}, {1, 4, 3}, -1, 5),
                  reroute(54.0, RerouteReason::kSelf, {4}, {}),
                  reroute(55.0, RerouteReason::kMessage, {5}, {}, -1, 5),
                  reroute(56.0, RerouteReason::kSelf, {4}, {1, 2, 3}),
                  waited,
                  cleared,
                  finish};
  const std::vector<StoryCaption> c = story_captions(story, loop_timeline().header(), loop_names());
  const std::vector<StoryCaption> want = {
      {0.25, "t = 0.2 s  departs from 0 for 3"},
      {36.3, "t = 36.3 s  blocked at 2 (2nd time)"},
      {44.3, "t = 44.3 s  backs off to 1, new route excludes {2}"},
      {52.1, "t = 52.1 s  blocked at 4"},
      {53.0, "t = 53.0 s  hears of 5, new route excludes {5}"},
      {54.0, "t = 54.0 s  no route around {4}: waits"},
      {55.0, "t = 55.0 s  hears of 5, no route around {5}: keeps its route"},
      {56.0, "t = 56.0 s  reroutes, new route excludes {4}"},
      {60.0, "t = 60.0 s  waited 10 s at 2: drives on"},
      {61.0, "t = 61.0 s  obstacle 2 cleared: drives on"},
      {64.24, "t = 64.2 s  arrived at 3"},
  };
  EXPECT_EQ(c, want);
}

TEST(StoryCaptions, WithMemoryARecalculationSaysWhatItRemembersAndWhereItGoes) {
  TraceHeader h = loop_timeline().header();
  h.config = config_by_id(6);
  VehicleStory story;
  story.events = {reroute(40.0, RerouteReason::kSelf, {2, 4}, {1, 5, 3}, 1)};
  const std::vector<StoryCaption> c = story_captions(story, h, NodeNames(h.network));
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].text, "t = 40.0 s  backs off to 1, remembers {2, 4}: route via 5");
}

TEST(StoryCaptions, TheLoopFixtureTraceTellsItsLoop) {
  VehicleStory story;
  ASSERT_TRUE(read_vehicle_story(testing::render_trace_path("render_loop"), 0, &story).ok());
  const std::vector<StoryCaption> c = story_captions(story, loop_timeline().header(), loop_names());
  ASSERT_EQ(c.size(), 15u);  // departure, 7 encounters, 7 recalculations
  EXPECT_EQ(c[0].text, "t = 0.0 s  departs from 0 for 3");
  EXPECT_EQ(c[1].text, "t = 4.0 s  blocked at 2");
  EXPECT_EQ(c[2].text, "t = 12.0 s  backs off to 1, new route excludes {2}");
  EXPECT_EQ(c[3].text, "t = 17.0 s  blocked at 4");
  EXPECT_EQ(c[4].text, "t = 25.0 s  backs off to 1, new route excludes {4}");
  EXPECT_EQ(c[5].text, "t = 30.0 s  blocked at 2 (2nd time)");
  EXPECT_EQ(c[7].text, "t = 43.0 s  blocked at 4 (2nd time)");
  EXPECT_EQ(c[13].text, "t = 82.0 s  blocked at 2 (4th time)");
  // The horizon: its last recalculation, as it backs off once more.
  EXPECT_EQ(c[14].t, 90.0);
  EXPECT_EQ(c[14].text, "t = 90.0 s  backs off to 1, new route excludes {2}");
}

TEST(StoryCaptions, OrdinalsAndNodeSets) {
  EXPECT_EQ(ordinal(1), "1st");
  EXPECT_EQ(ordinal(2), "2nd");
  EXPECT_EQ(ordinal(3), "3rd");
  EXPECT_EQ(ordinal(4), "4th");
  EXPECT_EQ(ordinal(11), "11th");
  EXPECT_EQ(ordinal(12), "12th");
  EXPECT_EQ(ordinal(13), "13th");
  EXPECT_EQ(ordinal(21), "21st");
  EXPECT_EQ(ordinal(112), "112th");
  const Network& g = loop_timeline().header().network;
  EXPECT_EQ(story_node_set(g, NodeNames(g), {}), "{}");
  EXPECT_EQ(story_node_set(g, NodeNames(g), {2, 4}), "{2, 4}");
  EXPECT_EQ(story_node_name(g, NodeNames(g), 99), "?");
  // A user's file names its nodes: captions say those names.
  std::vector<Node> nodes = g.nodes();
  for (Node& n : nodes) n.id = "osm" + n.id;
  const Network named("named", nodes, g.arcs());
  EXPECT_EQ(story_node_set(named, NodeNames(named), {2, 4}), "{osmn2, osmn4}");
}

TEST(StoryCaptions, CardsAndOutcomes) {
  const TraceHeader& h = loop_timeline().header();
  LoopEpisode ep;
  ep.vehicle = 0;
  ep.obstacles = {2, 4};
  ep.cycles = 3;
  const StoryCardText title = story_title_card(h, NodeNames(h.network), 0, &ep);
  EXPECT_EQ(title.title, "Vehicle 0 under Config 4 \u00B7 reroute-no-memory");
  ASSERT_EQ(title.lines.size(), 4u);
  EXPECT_EQ(title.lines[0], "loops between obstacles 2 and 4");
  EXPECT_EQ(title.lines[1], "from 0 to 3, departing at t = 0.0 s");
  EXPECT_EQ(title.lines[2], "2 vehicles \u00B7 2 obstacles \u00B7 network test");
  EXPECT_EQ(title.lines[3], "seed 0");

  VehicleStory story;
  ASSERT_TRUE(read_vehicle_story(testing::render_trace_path("render_loop"), 0, &story).ok());
  const StoryOutcome looping = story_outcome(story, 90.0, &ep);
  EXPECT_EQ(story_outcome_text(looping), "still looping at t = 90 s after 3 cycles");
  const StoryCardText end = story_end_card(h, story, looping);
  EXPECT_EQ(end.title, "Vehicle 0 still looping at t = 90 s after 3 cycles");
  EXPECT_EQ(end.lines, (std::vector<std::string>{"Config 4 \u00B7 reroute-no-memory",
                                                 "7 encounters \u00B7 7 recalculations"}));

  StoryOutcome arrived;
  arrived.arrived = true;
  arrived.arrived_s = 64.24;
  arrived.end_s = 300.0;
  EXPECT_EQ(story_outcome_text(arrived), "arrived at t = 64.2 s");
  StoryOutcome still = looping;
  still.end_s = 300.0;
  still.cycles = 11;
  EXPECT_EQ(story_outcome_text(still), "still looping at t = 300 s after 11 cycles");
  EXPECT_EQ(story_saving_text(arrived, still, "Config 4"),
            "at least 235.8 s sooner than Config 4 (still looping at t = 300 s after 11 cycles)");
  StoryOutcome later = arrived;
  later.arrived_s = 70.0;
  EXPECT_EQ(story_saving_text(arrived, later, "Config 4"), "5.8 s sooner than Config 4");
  EXPECT_EQ(story_saving_text(still, arrived, "Config 6"), "");
}

}  // namespace
}  // namespace loopscope
