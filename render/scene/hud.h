#pragma once
// The frame's heads-up display: a bar along the top with the sim clock, the configuration
// and the run's counters (finished, blocked now, recalculations so far), and a legend
// along the bottom. The map is fitted between the two (frame_layout), so the HUD never
// covers a road.

#include "render/draw/draw_list.h"
#include "render/draw/font.h"
#include "render/scene/scene.h"
#include "render/scene/scene_style.h"

namespace loopscope {

struct FrameLayout {
  Rect map;         // where the network is fitted (before the camera's margin)
  Rect top_bar;     // empty without a HUD
  Rect legend_bar;  // empty without a HUD
};

// The layout of a `width` x `height` page, with or without a HUD.
FrameLayout frame_layout(double width, double height, const SceneStyle& style, bool hud);

// Appends the HUD's panels and legend symbols to `shapes` and its text to `text`. Text
// shrinks (to 60% at least) when a narrow frame cannot hold it at its size. `legend` false
// leaves the legend bar to the caller (a story frame draws its own: story_overlay.h).
void append_hud(const Scene& scene, const FrameLayout& layout, const SceneStyle& style,
                const FontSet& fonts, DrawList* shapes, DrawList* text, bool legend = true);

// "t = 12.3 s" and the like, as the HUD prints them.
std::string hud_clock_text(const SceneHud& hud);
std::string hud_config_text(const SceneHud& hud);
std::string hud_counters_text(const SceneHud& hud);

}  // namespace loopscope
