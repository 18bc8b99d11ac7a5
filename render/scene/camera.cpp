#include "render/scene/camera.h"

#include <algorithm>
#include <cassert>

namespace loopscope {

Camera Camera::fit(const WorldBox& box, const CameraOptions& options) {
  assert(options.zoom > 0.0 && "zoom must be positive");
  Camera c;
  c.viewport_ = options.viewport;
  const double usable_w = std::max(1e-9, options.viewport.width - 2.0 * options.margin);
  const double usable_h = std::max(1e-9, options.viewport.height - 2.0 * options.margin);
  // A degenerate box (one node, or nodes in a line) gets the extent of its longer side, or
  // one metre: something to fit.
  const double extent = std::max({box.width(), box.height(), 1.0});
  const double w = box.width() > 0 ? box.width() : extent;
  const double h = box.height() > 0 ? box.height() : extent;
  c.scale_ = std::min(usable_w / w, usable_h / h) * options.zoom;
  c.world_x_ = options.centered ? options.center_x : 0.5 * (box.min_x + box.max_x);
  c.world_y_ = options.centered ? options.center_y : 0.5 * (box.min_y + box.max_y);
  c.page_x_ = options.viewport.x + 0.5 * options.viewport.width;
  c.page_y_ = options.viewport.y + 0.5 * options.viewport.height;
  return c;
}

}  // namespace loopscope
