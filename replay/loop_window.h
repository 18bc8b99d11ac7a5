#pragma once
// Which routing loop to film, and for how long: the stretch of a run `loopscope render
// loop` shows. Picks one of find_loops' episodes and frames it in time: from a little
// before the vehicle's first blocked encounter of the episode, through a few cycles
// (returns to the episode's first obstacle), to a little after it leaves the last
// encounter shown.

#include <span>
#include <vector>

#include "replay/loop_finder.h"
#include "replay/timeline.h"
#include "sim/base/status.h"

namespace loopscope {

struct LoopWindowOptions {
  int vehicle = -1;     // only this vehicle's episodes; -1: any vehicle's
  int cycles = 2;       // cycles to show (at least 1); fewer if the episode has fewer
  double lead_s = 5.0;  // sim seconds before the first encounter
  double tail_s = 3.0;  // sim seconds after leaving the last encounter shown
};

struct LoopWindow {
  LoopEpisode episode;
  double from_s = 0.0, to_s = 0.0;   // never before 0 nor after the run's end
  int cycles = 0;                    // cycles inside the window
  std::vector<double> encounters_s;  // when the vehicle was blocked, inside the window
};

// The index into `episodes` of the clearest loop, or -1 when there is none (of
// `vehicle`, when not -1). Clearest: an oscillation between obstacles (Config 4's A, B,
// A, B, ...) before a repeat at one obstacle; then the most cycles, the most encounters,
// the earliest start and the lowest vehicle (Figure 4 ranks them the same way).
int clearest_loop_episode(std::span<const LoopEpisode> episodes, int vehicle = -1);

// Frames `episode` (one of find_loops(timeline)'s) as options ask.
LoopWindow loop_window(const Timeline& timeline, const LoopEpisode& episode,
                       const LoopWindowOptions& options);

// find_loops, clearest_loop_episode and loop_window in one. Error when the run has no
// loop (or `options.vehicle` none), naming the timeline.
Status choose_loop_window(const Timeline& timeline, const LoopWindowOptions& options,
                          LoopWindow* out);

}  // namespace loopscope
