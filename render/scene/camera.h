#pragma once
// The map from the network's metres (y up) to a page's points (y down): fit the network
// into a viewport with margins, zoom about a centre, or follow a vehicle (centre on it).
// Any viewport size works, odd pixel counts included: nothing is rounded.

#include "render/draw/draw_list.h"

namespace loopscope {

// A box in metres.
struct WorldBox {
  double min_x = 0.0, min_y = 0.0, max_x = 0.0, max_y = 0.0;
  double width() const { return max_x - min_x; }
  double height() const { return max_y - min_y; }
};

struct CameraOptions {
  Rect viewport{0, 0, 576, 360};          // where on the page, points
  double margin = 0.0;                    // points kept free inside each side of the viewport
  double zoom = 1.0;                      // 1: the box just fits; 2: twice as close
  bool centered = false;                  // true: look at `center` instead of the box's centre
  double center_x = 0.0, center_y = 0.0;  // metres
};

class Camera {
 public:
  Camera() = default;
  // Fits `box` (a point or a line is widened to a square around it) into the viewport less
  // its margins, keeping the aspect ratio, then zooms. REQUIRES: zoom > 0.
  static Camera fit(const WorldBox& box, const CameraOptions& options);

  Point to_page(double x, double y) const {
    return {page_x_ + (x - world_x_) * scale_, page_y_ - (y - world_y_) * scale_};
  }
  // The inverse of to_page.
  void to_world(Point p, double* x, double* y) const {
    *x = world_x_ + (p.x - page_x_) / scale_;
    *y = world_y_ - (p.y - page_y_) / scale_;
  }
  double points_per_metre() const { return scale_; }
  const Rect& viewport() const { return viewport_; }
  bool operator==(const Camera&) const = default;

 private:
  Rect viewport_;
  double scale_ = 1.0;                // points a metre
  double world_x_ = 0, world_y_ = 0;  // looked at ...
  double page_x_ = 0, page_y_ = 0;    // ... from here on the page
};

}  // namespace loopscope
