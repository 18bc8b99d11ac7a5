#include "render/draw/palette.h"

#include <array>
#include <cassert>
#include <cmath>

namespace loopscope {

Color config_color(int config) {
  static constexpr std::array<Color, 6> kConfigColors = {
      okabe_ito::kBlue,       okabe_ito::kOrange,        okabe_ito::kSkyBlue,
      okabe_ito::kVermillion, okabe_ito::kReddishPurple, okabe_ito::kBluishGreen};
  assert(config >= 1 && config <= 6 && "configurations are numbered 1..6");
  return kConfigColors[static_cast<size_t>(config - 1)];
}

Color series_color(int k) {
  static constexpr std::array<Color, 7> kSeriesColors = {
      okabe_ito::kBlue,   okabe_ito::kVermillion,    okabe_ito::kBluishGreen,
      okabe_ito::kOrange, okabe_ito::kReddishPurple, okabe_ito::kSkyBlue,
      okabe_ito::kBlack};
  assert(k >= 0 && "series are numbered from 0");
  return kSeriesColors[static_cast<size_t>(k) % kSeriesColors.size()];
}

Color lighten(Color c, double amount) {
  const auto mix = [amount](uint8_t v) {
    return static_cast<uint8_t>(std::lround(v + (255.0 - v) * amount));
  };
  return Color{mix(c.r), mix(c.g), mix(c.b), c.a};
}

}  // namespace loopscope
