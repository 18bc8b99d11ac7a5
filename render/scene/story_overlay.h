#pragma once
// The story layer of a loop video's frame (docs/rendering.md, "The story of a loop"): what a
// frame draws over the plain one so that a new viewer follows one vehicle without its maker
// beside it, in Figure 4's visual language.
//
//  - the followed vehicle in its colour (Figure 4's orange; its palette colour with
//    --colour-all), a halo and a "vehicle V" label; the others muted grey unless colour_all;
//  - what its latest recalculation excluded, crossed out on the map;
//  - the obstacles it meets labelled with their node ids, each encounter flashing;
//  - "loop cycle k" as it returns to the first obstacle of its loop;
//  - a lower-third caption of its latest event (render/scene/story_captions.h);
//  - a timeline strip under the map: the clip's window, a tick at each encounter and
//    recalculation, a playhead;
//  - once it has arrived, a panel saying so over the map (with the time saved against the
//    other run, side by side) instead of an empty network.
// A FrameStory is made once for a video and shared by every worker; drawing reads it only.

#include <string>
#include <utility>
#include <vector>

#include "render/draw/draw_list.h"
#include "render/draw/font.h"
#include "render/scene/camera.h"
#include "render/scene/hud.h"
#include "render/scene/scene.h"
#include "render/scene/scene_style.h"
#include "render/scene/story_captions.h"
#include "replay/loop_finder.h"
#include "replay/loop_window.h"
#include "replay/state.h"
#include "replay/timeline.h"
#include "replay/vehicle_story.h"

namespace loopscope {

struct FrameStory {
  int vehicle = -1;
  Color color;              // the followed vehicle's
  bool colour_all = false;  // the others keep their palette colours
  std::vector<StoryCaption> captions;
  struct Encounter {
    double t = 0.0;
    int node = -1;
  };
  std::vector<Encounter> encounters;
  struct Exclusion {
    double t = 0.0;
    std::vector<int> nodes;  // what the recalculation at t excluded
  };
  std::vector<Exclusion> exclusions;                         // each recalculation, in order
  std::vector<std::pair<int, std::string>> obstacle_labels;  // node, its id: the ones it meets
  std::vector<double> returns_s;                  // when it came back to its loop's first obstacle
  double window_from_s = 0.0, window_to_s = 0.0;  // the timeline strip
  double flash_s = 2.0;                           // sim seconds an encounter flashes
  StoryOutcome outcome;
  std::string arrival_note;  // under the arrival panel: the time saved (side by side)
  StoryCardText title_card, end_card;
};

struct FrameStoryOptions {
  int vehicle = -1;
  bool colour_all = false;
  double window_from_s = 0.0, window_to_s = 0.0;
  double flash_s = 2.0;
  const LoopEpisode* episode = nullptr;  // its loop, for the cycle counter and the cards
};

// The followed vehicle's loop during [from, to]: the clearest of its episodes that overlap
// the window (replay/loop_window.h's order). False when it has none there.
bool loop_episode_during(const Timeline& timeline, int vehicle, double from, double to,
                         LoopEpisode* out);

// The story of `story.vehicle` in `timeline` as the frames draw it.
FrameStory make_frame_story(const Timeline& timeline, const VehicleStory& story,
                            const FrameStoryOptions& options);

// The frame's layout with the timeline strip taken from the bottom of the map.
struct StoryLayout {
  FrameLayout frame;  // frame.map is what is left for the network
  Rect strip;
};
StoryLayout story_layout(const FrameLayout& frame, const SceneStyle& style);

// What the story changes in the scene: the followed vehicle in focus in its colour, the
// others muted (no trails) unless colour_all.
void apply_story_scene_options(const FrameStory& story, SceneOptions* options);

// Appends the story layer of the frame at scene.t_s: shapes to `shapes` (GL draws them), text
// to `text`; the legend (the HUD's is left out) when the layout has a legend bar.
void append_story(const FrameStory& story, const Scene& scene, const TraceState& state,
                  const Camera& camera, const StoryLayout& layout, const SceneStyle& style,
                  const FontSet& fonts, DrawList* shapes, DrawList* text);

// The caption a frame at t shows: the latest with caption.t <= t; null before the first.
const StoryCaption* story_caption_at(const FrameStory& story, double t);
// "loop cycle k": the returns to the loop's first obstacle up to t (0: none yet).
int story_cycle_at(const FrameStory& story, double t);

}  // namespace loopscope
