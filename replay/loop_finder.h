#pragma once
// Routing loops in a trace (what the loop videos show): a vehicle blocked again at an
// obstacle it was already blocked at, alone (a repeat) or going round two or more
// obstacles (an oscillation, Config 4's A, B, A, B, ...).
//
// Per vehicle, each repeat encounter closes a cycle from its previous encounter of that
// node; cycles that overlap or touch (in the order of encounters) form one episode.

#include <vector>

#include "replay/timeline.h"

namespace loopscope {

struct LoopEpisode {
  int vehicle = -1;
  std::vector<int> obstacles;  // distinct obstacle nodes, in order of first encounter
  double start_s = 0.0;        // blocked at the episode's first encounter
  double end_s = 0.0;          // left its last encounter (or the trace's end if still there)
  int cycles = 0;              // returns to the episode's first obstacle
  int encounters = 0;          // blocked events in the episode
  int repeat_encounters = 0;   // of them, at a node blocked at before on the trip
  bool oscillation() const { return obstacles.size() > 1; }
};

// Episodes ordered by vehicle, then start time. Their repeat_encounters add up to each
// vehicle's repeat_encounters metric.
std::vector<LoopEpisode> find_loops(const Timeline& timeline);

}  // namespace loopscope
