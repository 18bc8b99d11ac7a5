#include "render/scene/scene_style.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace loopscope {

SceneStyle scene_style_for_page(double width, double height) {
  SceneStyle style;
  style.unit = std::max(0.5, std::min(width, height) / 540.0);
  return style;
}

SceneStyle style_for_road_length(const SceneStyle& style, double road_pt) {
  constexpr double kArrowShareOfRoad = 0.5, kSmallest = 0.2;
  const double arrow_pt = style.u(style.vehicle_length);
  if (!(road_pt > 0.0) || arrow_pt <= kArrowShareOfRoad * road_pt) return style;
  const double f = std::max(kSmallest, kArrowShareOfRoad * road_pt / arrow_pt);
  SceneStyle s = style;
  for (double* size :
       {&s.road_width, &s.node_radius, &s.vehicle_length, &s.vehicle_width, &s.vehicle_edge_width,
        &s.trail_width, &s.trajectory_width, &s.route_width}) {
    *size *= f;
  }
  for (double& d : s.route_dash) d *= f;
  if (f < 0.5) s.vehicle_edge = kNoColor;
  return s;
}

Color vehicle_color(int vehicle) {
  static constexpr std::array<Color, 5> kHues = {okabe_ito::kOrange, okabe_ito::kSkyBlue,
                                                 okabe_ito::kBluishGreen, okabe_ito::kReddishPurple,
                                                 okabe_ito::kBlue};
  const Color hue = kHues[static_cast<size_t>(vehicle) % kHues.size()];
  const int shade = (vehicle / static_cast<int>(kHues.size())) % 3;
  if (shade == 0) return hue;
  // Darker shades (mixed with black) keep contrast on white; lighter ones would not.
  const double keep = shade == 1 ? 0.62 : 0.38;
  const auto dark = [keep](uint8_t v) { return static_cast<uint8_t>(std::lround(v * keep)); };
  return Color{dark(hue.r), dark(hue.g), dark(hue.b), 255};
}

}  // namespace loopscope
