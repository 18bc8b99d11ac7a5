#include "render/frames/frame.h"

#include <algorithm>
#include <memory>
#include <utility>
#include <vector>

#include "render/scene/scene_draw_list.h"

namespace loopscope {

namespace {
constexpr double kMapMargin = 24.0;  // style units round the fitted network
}  // namespace

Camera frame_camera(const Scene& scene, const TraceState& state, const FrameOptions& options,
                    const SceneStyle& style) {
  FrameLayout layout = frame_layout(options.width, options.height, style, options.hud);
  if (options.story) layout = story_layout(layout, style).frame;  // the strip under the map
  CameraOptions c;
  c.viewport = layout.map;
  c.margin = std::min(style.u(kMapMargin), 0.2 * std::min(layout.map.width, layout.map.height));
  c.zoom = options.zoom;
  if (options.follow >= 0 && options.follow < static_cast<int>(state.vehicles.size())) {
    const VehicleState& v = state.vehicles[static_cast<size_t>(options.follow)];
    c.centered = true;
    c.center_x = v.x;
    c.center_y = v.y;
  }
  return Camera::fit({scene.min_x, scene.min_y, scene.max_x, scene.max_y}, c);
}

void frame_shapes(const FrameLayers& layers, DrawList* out) {
  out->width = layers.shapes.width;
  out->height = layers.shapes.height;
  out->background = layers.shapes.background;
  out->commands.clear();
  const std::vector<DrawCommand>& over = layers.shapes.commands;
  if (!layers.base) {
    out->commands = over;
    return;
  }
  // The base's closing PopClip and the shapes' opening PushClip of the same rectangle cancel.
  const std::vector<DrawCommand>& base = layers.base->commands;
  out->commands.reserve(base.size() + over.size() - 2);
  out->commands.insert(out->commands.end(), base.begin(), base.end() - 1);
  out->commands.insert(out->commands.end(), over.begin() + 1, over.end());
}

FrameBuilder::FrameBuilder(const Timeline& timeline, FontSet fonts)
    : timeline_(timeline), fonts_(std::move(fonts)), scenes_(timeline) {}

void FrameBuilder::build(double t, const FrameOptions& options, FrameLayers* out) {
  const double w = options.width, h = options.height;
  page_style_ = scene_style_for_page(w, h);
  SceneOptions scene_options = options.scene;
  if (options.follow >= 0 && std::find(scene_options.focus.begin(), scene_options.focus.end(),
                                       options.follow) == scene_options.focus.end()) {
    scene_options.focus.push_back(options.follow);  // the followed vehicle is in focus
  }
  if (options.story) apply_story_scene_options(*options.story, &scene_options);
  scenes_.build(t, scene_options, &scene_);
  camera_ = frame_camera(scene_, scenes_.state(), options, page_style_);
  if (road_m_ < 0) road_m_ = median_road_length(scene_);  // the network never changes
  style_ = style_for_road_length(page_style_, road_m_ * camera_.points_per_metre());

  for (DrawList* list : {&out->shapes, &out->text}) {
    list->width = w;
    list->height = h;
    list->commands.clear();
  }
  out->shapes.background = page_style_.background;
  out->text.background = kNoColor;
  update_base(w, h);
  out->base = base_;
  out->shapes.add(PushClip{camera_.viewport()});
  append_map_over_base(scene_, camera_, style_, &out->shapes);
  out->shapes.add(PopClip{});
  append_scene_labels(scene_, camera_, style_, &out->text);
  const FrameLayout layout = frame_layout(w, h, page_style_, options.hud);
  if (!options.story) {
    append_hud(scene_, layout, page_style_, fonts_, &out->shapes, &out->text);
    return;
  }
  const StoryLayout story = story_layout(layout, page_style_);
  append_hud(scene_, story.frame, page_style_, fonts_, &out->shapes, &out->text,
             /*legend=*/false);
  append_story(*options.story, scene_, scenes_.state(), camera_, story, page_style_, fonts_,
               &out->shapes, &out->text);
}

void FrameBuilder::update_base(double width, double height) {
  if (base_ && base_->width == width && base_->height == height && base_camera_ == camera_ &&
      base_style_ == style_ && base_obstacles_ == scene_.obstacles) {
    return;
  }
  auto base = std::make_shared<DrawList>();
  base->width = width;
  base->height = height;
  base->background = style_.background;
  base->add(PushClip{camera_.viewport()});
  append_map_base(scene_, camera_, style_, base.get());
  base->add(PopClip{});
  base_ = std::move(base);
  base_camera_ = camera_;
  base_style_ = style_;
  base_obstacles_ = scene_.obstacles;
}

void FrameBuilder::build_card(StoryCard card, const FrameOptions& options, FrameLayers* out) {
  out->base.reset();
  for (DrawList* list : {&out->shapes, &out->text}) {
    list->width = options.width;
    list->height = options.height;
    list->commands.clear();
  }
  out->shapes.background = style_.background;
  out->text.background = kNoColor;
  const FrameStory& story = *options.story;
  append_story_card(card == StoryCard::kTitle ? story.title_card : story.end_card, story.color,
                    options.width, options.height, fonts_, &out->shapes, &out->text);
}

}  // namespace loopscope
