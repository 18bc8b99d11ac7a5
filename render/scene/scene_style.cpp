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
