#pragma once
// The project's colours: Okabe and Ito's colourblind-safe palette ("Color Universal
// Design", 2008), which stays distinguishable under the common colour-vision deficiencies
// and in greyscale print by lightness. Yellow (#F0E442) is left out: too faint on white.

#include "render/draw/draw_list.h"

namespace loopscope {

namespace okabe_ito {
constexpr Color kBlack = Color::rgb(0x000000);
constexpr Color kOrange = Color::rgb(0xE69F00);
constexpr Color kSkyBlue = Color::rgb(0x56B4E9);
constexpr Color kBluishGreen = Color::rgb(0x009E73);
constexpr Color kYellow = Color::rgb(0xF0E442);
constexpr Color kBlue = Color::rgb(0x0072B2);
constexpr Color kVermillion = Color::rgb(0xD55E00);
constexpr Color kReddishPurple = Color::rgb(0xCC79A7);
}  // namespace okabe_ito

// The colour of configuration 1..6 (docs/model.md), the same in every figure: the baseline
// blue, the failing Config 4 vermillion, the best Config 6 bluish green.
// REQUIRES: 1 <= config <= 6.
Color config_color(int config);

// The colour of the k-th series of a line chart (k >= 0), cycling through the palette:
// blue, vermillion, bluish green, orange, reddish purple, sky blue, black.
Color series_color(int k);

// `c` mixed with white: `amount` 0 gives `c`, 1 gives white. Opaque, so overlaps do not
// darken and vector and raster outputs agree.
Color lighten(Color c, double amount);

// Neutral tones of the chart furniture.
namespace chart_colors {
constexpr Color kText = Color::rgb(0x222222);
constexpr Color kMutedText = Color::rgb(0x555555);
constexpr Color kAxis = Color::rgb(0x444444);
constexpr Color kGrid = Color::rgb(0xDDDDDD);
constexpr Color kMedian = Color::rgb(0x1A1A1A);
}  // namespace chart_colors

}  // namespace loopscope
