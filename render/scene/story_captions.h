#pragma once
// What the loop videos say, as text: a caption per event of the followed vehicle's story
// (replay/vehicle_story.h), and the lines of the title and end cards. Pure functions of the
// trace, so the frames' lower thirds and the WebVTT subtitles beside the MP4 say the same
// words (docs/rendering.md, "The story of a loop").
//
// Nodes are named by the network file's ids (the trace header's network carries them) through
// the network's NodeNames (sim/node_names.h), which the caller makes once per story (making
// them reads every node), as the obstacles' labels on the map are:
//   "t = 36.3 s  blocked at n41 (2nd time)"
//   "t = 44.3 s  backs off to n33, new route excludes {n41}"
//   "t = 44.3 s  backs off to n33, remembers {n32, n41}: route via n27"   (with memory)

#include <string>
#include <vector>

#include "replay/loop_finder.h"
#include "replay/trace_header.h"
#include "replay/vehicle_story.h"
#include "sim/node_names.h"

namespace loopscope {

struct StoryCaption {
  double t = 0.0;    // sim time of the event it tells
  std::string text;  // "t = 36.3 s  blocked at n41 (2nd time)"
  bool operator==(const StoryCaption&) const = default;
};

// The node's name by `names`, the network's (its id in the network file, "n41", or its
// index); "?" for a node outside the network.
std::string story_node_name(const Network& network, const NodeNames& names, int node);
// "{n32, n41}", "{}" for none.
std::string story_node_set(const Network& network, const NodeNames& names,
                           const std::vector<int>& nodes);
// "1st", "2nd", "3rd", "4th", ..., "11th", "12th", "13th", "21st", ...
std::string ordinal(int n);
// "t = 36.3 s"
std::string story_clock(double t);

// One caption per told event of the story, in order (departure, encounters, recalculations,
// leaving an obstacle, arrival). The header gives the node names and whether the vehicle
// remembers (Config 5 and 6 word a recalculation by the memory it excludes); `names` are
// its network's.
std::vector<StoryCaption> story_captions(const VehicleStory& story, const TraceHeader& header,
                                         const NodeNames& names);

// A card's text: a title line and smaller lines under it.
struct StoryCardText {
  std::string title;
  std::vector<std::string> lines;
  bool operator==(const StoryCardText&) const = default;
};

// "Config 4 · reroute-no-memory"
std::string story_config_text(const Config& config);

// The title card: the configuration, the vehicle, the obstacles it loops between (the
// episode's, when there is one), the seed and the scenario (vehicles, obstacles, pattern,
// trial, network).
StoryCardText story_title_card(const TraceHeader& header, const NodeNames& names, int vehicle,
                               const LoopEpisode* episode);

// How the followed vehicle's run ended, for the end card and the arrival panel.
struct StoryOutcome {
  bool arrived = false;
  double arrived_s = 0.0;  // when it reached its destination
  double end_s = 0.0;      // when the run ended (the horizon if vehicles were still out)
  int cycles = 0;          // loop cycles of its episode (0: none)
  bool operator==(const StoryOutcome&) const = default;
};
StoryOutcome story_outcome(const VehicleStory& story, double end_s, const LoopEpisode* episode);
// "arrived at t = 64.2 s", "still looping at t = 300 s after 11 cycles", "still on its way at
// t = 300 s".
std::string story_outcome_text(const StoryOutcome& outcome);
// The comparison a side-by-side half adds for its arrival: against the other run's outcome,
// "235.8 s sooner than Config 4 (still looping at t = 300 s)": at least that much when the
// other run's vehicle never arrived. Empty when this one did not arrive.
std::string story_saving_text(const StoryOutcome& outcome, const StoryOutcome& other,
                              const std::string& other_name);

// The end card: the configuration and vehicle, the outcome, and its counts (encounters,
// recalculations) from the story.
StoryCardText story_end_card(const TraceHeader& header, const VehicleStory& story,
                             const StoryOutcome& outcome);

}  // namespace loopscope
