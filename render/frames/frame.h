#pragma once
// One frame of a trace, as the two layers every backend draws: the shapes (the map, the
// HUD's panels and legend symbols) and the text over them (labels, HUD text). The page is
// the frame: one point a pixel.

#include <memory>
#include <vector>

#include "render/draw/draw_list.h"
#include "render/draw/font.h"
#include "render/scene/camera.h"
#include "render/scene/hud.h"
#include "render/scene/scene.h"
#include "render/scene/scene_style.h"
#include "render/scene/story_cards.h"
#include "render/scene/story_overlay.h"
#include "replay/timeline.h"

namespace loopscope {

struct FrameOptions {
  int width = 1920, height = 1080;  // pixels
  SceneOptions scene;
  bool hud = true;
  int follow = -1;    // vehicle the camera stays centred on; -1: the whole network
  double zoom = 1.0;  // 1: the network fits; about the followed vehicle when following
  // The story layer of a loop video (render/scene/story_overlay.h); null: the plain frame,
  // unchanged. Shared, read only, by every worker.
  std::shared_ptr<const FrameStory> story;
};

struct FrameLayers {
  // The map's base (render/scene/scene_draw_list.h append_map_base): the background, then
  // the roads, cleared obstacles and nodes clipped to the map (PushClip ... PopClip). Made
  // once for a network, camera, style and obstacle states and shared by every frame that
  // has them, so GL draws it once and starts each frame from its pixels
  // (render/frames/frame_renderer.h). Null: `shapes` is the whole frame (cards).
  std::shared_ptr<const DrawList> base;
  // Shapes only, over the base: what GL draws each frame. With a base it begins by pushing
  // the map's clip again (the base's last command pops it).
  DrawList shapes;
  DrawList text;  // text only, on a transparent page of the same size
};

// The frame's shapes as one list: the base and `shapes` joined inside the map's one clip,
// exactly what append_scene_map and the HUD draw (Cairo draws this; so would GL, uncached).
void frame_shapes(const FrameLayers& layers, DrawList* out);

// Builds the frames of one trace. Keeps its scene and buffers: one builder per thread.
class FrameBuilder {
 public:
  // `timeline` must outlive the builder.
  FrameBuilder(const Timeline& timeline, FontSet fonts);

  void build(double t, const FrameOptions& options, FrameLayers* out);
  // A title or end card of options.story (render/scene/story_cards.h) at the frame's size.
  // REQUIRES: options.story.
  void build_card(StoryCard card, const FrameOptions& options, FrameLayers* out);

  // What the last build drew, and through which camera.
  const Scene& scene() const { return scene_; }
  const Camera& camera() const { return camera_; }
  const SceneStyle& style() const { return style_; }
  const TraceState& state() const { return scenes_.state(); }

 private:
  // Keeps base_ if the frame's base is the one it holds, else makes a new one.
  void update_base(double width, double height);

  const Timeline& timeline_;
  FontSet fonts_;
  SceneBuilder scenes_;
  Scene scene_;
  Camera camera_;
  SceneStyle page_style_;  // the HUD's and the story's
  SceneStyle style_;       // the map's: page_style_ with marks sized to the roads
  double road_m_ = -1.0;   // the network's median road length (metres); -1: not yet known
  // The base of the last frame and what it was made of (beside the network, which is the
  // timeline's): a new one when any of these differs.
  std::shared_ptr<const DrawList> base_;
  Camera base_camera_;
  SceneStyle base_style_;
  std::vector<SceneObstacle> base_obstacles_;
};

// The camera of a frame of `width` x `height` pixels looking at `scene` (the map area of
// frame_layout, with a margin), centred on the followed vehicle if it has one. Exposed so
// tests can check a vehicle lands where the camera puts it.
Camera frame_camera(const Scene& scene, const TraceState& state, const FrameOptions& options,
                    const SceneStyle& style);

}  // namespace loopscope
