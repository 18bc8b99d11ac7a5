#pragma once
// The paper's two network figures, as draw lists from a trace (Cairo writes them to PNG,
// PDF and SVG: render/cairo/figure_file.h):
//  - Figure 2: the road network, its obstacle nodes (red) and example vehicle
//    trajectories (coloured paths).
//  - Figure 4: the routing loop in six panels: two highlighted vehicles (orange and
//    reddish purple, as in the paper) with trails and planned routes, at six moments
//    around a loop episode that replay's loop finder found (or at times given). Panels
//    run in the paper's order: top left, top centre, top right, then bottom right,
//    bottom centre, bottom left, each numbered with its step.

#include <array>
#include <string>
#include <vector>

#include "render/draw/draw_list.h"
#include "render/draw/font.h"
#include "replay/loop_finder.h"
#include "replay/timeline.h"
#include "sim/base/status.h"

namespace loopscope {

struct Figure2Options {
  std::vector<int> vehicles;  // trajectories to draw; empty: up to four, chosen
  double width_pt = 360.0, height_pt = 300.0;
  bool node_labels = false;
};

// The example vehicles Figure 2 draws when none are given: up to `count` vehicles that
// departed, finished ones first, spread over the vehicle indices, with distinct trips.
std::vector<int> figure2_vehicles(const Timeline& timeline, int count);

// Errors: no vehicles, a vehicle out of range.
Status figure2(const Timeline& timeline, const FontSet& fonts, const Figure2Options& options,
               DrawList* out);

struct Figure4Options {
  std::vector<double> times;  // six times; empty: chosen around a loop episode
  std::vector<int> vehicles;  // one or two highlighted; empty: chosen with the episode
  double width_pt = 504.0, height_pt = 330.0;
  double trail_s = 15.0;
};

// What Figure 4 shows: which vehicles, when, and the episode that chose them.
struct Figure4Plan {
  std::vector<int> vehicles;      // 1 or 2: the looping vehicle first
  std::array<double, 6> times{};  // step 1..6
  bool has_episode = false;
  LoopEpisode episode;  // when has_episode
};

// Picks the episode (an oscillation between obstacles before a repeat at one, then the
// most cycles, then the earliest), its vehicle, a second vehicle (one looping at the same
// time, or the nearest on the road) and six moments: on the way to the first obstacle,
// leaving it with a new route, leaving the second with another, on the way back, blocked at
// the first again, and the cycle repeating. Given times and vehicles take precedence.
// Errors: no loop in the trace and no times given, times not six or outside the run,
// vehicles out of range.
Status plan_figure4(const Timeline& timeline, const Figure4Options& options, Figure4Plan* out);

Status figure4(const Timeline& timeline, const FontSet& fonts, const Figure4Plan& plan,
               const Figure4Options& options, DrawList* out);

// Panel k's caption ("vehicle 8 blocked at node 40"), from the state at plan.times[k].
std::string figure4_caption(const Timeline& timeline, const Figure4Plan& plan, int k);

}  // namespace loopscope
