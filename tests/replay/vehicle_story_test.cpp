// A vehicle's story from its events: what is told, what is merged (the self trigger's
// reroute, unblocked and backtrack; a receive and the reroute it causes), what is left out.
#include "replay/vehicle_story.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace loopscope {
namespace {

Event event(EventType type, double t, int vehicle, int node = -1) {
  Event e;
  e.type = type;
  e.t = t;
  e.vehicle = vehicle;
  e.node = node;
  return e;
}

TEST(VehicleStory, TellsEncountersRecalculationsAndArrivalMergingWhatHappensTogether) {
  const std::vector<int> first_route = {0, 1, 2, 3}, around = {1, 4, 3}, excluded = {2};
  StoryRecorder recorder(2, {0});
  Event depart = event(EventType::kDepart, 0.0, 0, 0);
  depart.route = first_route;
  recorder.on_event(depart);
  Event move = event(EventType::kMove, 0.0, 0);
  move.from = 0;
  move.to = 1;
  recorder.on_event(move);
  recorder.on_event(event(EventType::kBlocked, 4.0, 0, 2));
  recorder.on_event(event(EventType::kBroadcast, 4.0, 0, 2));
  recorder.on_event(event(EventType::kBlocked, 5.0, 1, 2));  // another vehicle: not recorded
  Event reroute = event(EventType::kReroute, 12.0, 0, 1);
  reroute.reroute_reason = RerouteReason::kSelf;
  reroute.excluded = excluded;
  reroute.route = around;
  recorder.on_event(reroute);
  Event unblocked = event(EventType::kUnblocked, 12.0, 0, 2);
  unblocked.unblock_reason = UnblockReason::kRerouted;
  recorder.on_event(unblocked);
  Event back = event(EventType::kBacktrack, 12.0, 0);
  back.from = 2;
  back.to = 1;
  recorder.on_event(back);
  recorder.on_event(event(EventType::kBlocked, 30.0, 0, 2));
  Event receive = event(EventType::kReceive, 31.0, 0, 4);
  receive.sender = 1;
  recorder.on_event(receive);
  Event told = event(EventType::kReroute, 31.0, 0, 2);
  const std::vector<int> four = {4};  // the engine's buffer: the recorder copies it
  told.excluded = four;
  told.route_found = false;
  recorder.on_event(told);
  Event waited = event(EventType::kUnblocked, 40.0, 0, 2);
  waited.unblock_reason = UnblockReason::kWaited;
  recorder.on_event(waited);
  recorder.on_event(event(EventType::kFinish, 44.0, 0, 3));

  const VehicleStory& s = recorder.story(0);
  ASSERT_EQ(s.events.size(), 7u);
  EXPECT_EQ(s.events[0].kind, StoryKind::kDepart);
  EXPECT_EQ(s.events[0].destination, 3);
  EXPECT_EQ(s.events[1].kind, StoryKind::kBlocked);
  EXPECT_EQ(s.events[1].nth, 1);
  EXPECT_EQ(s.events[2].kind, StoryKind::kReroute);
  EXPECT_EQ(s.events[2].reason, RerouteReason::kSelf);
  EXPECT_EQ(s.events[2].backtrack_to, 1);
  EXPECT_EQ(s.events[2].excluded, excluded);
  EXPECT_EQ(s.events[2].route, around);
  EXPECT_EQ(s.events[3].nth, 2);  // the second time at node 2
  EXPECT_EQ(s.events[4].kind, StoryKind::kReroute);
  EXPECT_EQ(s.events[4].heard, 4);
  EXPECT_FALSE(s.events[4].route_found);
  EXPECT_TRUE(s.events[4].route.empty());
  EXPECT_EQ(s.events[5].kind, StoryKind::kUnblocked);
  EXPECT_EQ(s.events[5].unblock, UnblockReason::kWaited);
  EXPECT_EQ(s.events[6].kind, StoryKind::kFinish);
  EXPECT_EQ(s.finish_s(), 44.0);
  EXPECT_EQ(s.encounter_times(), (std::vector<double>{4.0, 30.0}));
  EXPECT_EQ(s.reroute_times(), (std::vector<double>{12.0, 31.0}));
}

TEST(VehicleStory, ReadFromTheLoopFixtureTrace) {
  const std::string path = std::string(LOOPSCOPE_TEST_DATA) + "/traces/render_loop.jsonl";
  VehicleStory s;
  ASSERT_TRUE(read_vehicle_story(path, 0, &s).ok());
  EXPECT_EQ(s.vehicle, 0);
  // Config 4 between A (node 2) and B (node 4) until the 90 s horizon: blocked at 4, 17, 30,
  // 43, 56, 69, 82 s, each left 8 s later by the self trigger.
  EXPECT_EQ(s.encounter_times(), (std::vector<double>{4, 17, 30, 43, 56, 69, 82}));
  EXPECT_EQ(s.reroute_times(), (std::vector<double>{12, 25, 38, 51, 64, 77, 90}));
  EXPECT_LT(s.finish_s(), 0.0);  // never arrives
  int second_at_a = 0;
  for (const StoryEvent& e : s.events) {
    if (e.kind == StoryKind::kBlocked && e.node == 2 && e.nth == 2) ++second_at_a;
  }
  EXPECT_EQ(second_at_a, 1);

  EXPECT_EQ(read_vehicle_story(path, 9, &s).kind(), StatusKind::kNotFound);
  EXPECT_EQ(read_vehicle_story("/nonexistent.jsonl", 0, &s).kind(), StatusKind::kIo);
}

}  // namespace
}  // namespace loopscope
