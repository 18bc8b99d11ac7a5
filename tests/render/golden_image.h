#pragma once
// Golden-image tests: compare a rendered image with tests/golden/<name>.png.
//
// The metric (docs/charts.md "Golden images"): the images must have the same size, and
//   - the RMS difference of each channel (R, G, B, A separately, over all pixels, in 0..255
//     units) is at most `max_channel_rms` (default 2.0), and
//   - at most `max_bad_fraction` of the pixels (default 0.001, i.e. 0.1%) differ by more than
//     `bad_pixel_threshold` (default 64) in any channel.
// The first bound absorbs antialiasing noise spread over the image (another FreeType or
// pixman build); the second allows a few glyph edges to move, but not a line, a box or a
// label to change.
//
// On a mismatch the actual image, the expected one and a diff image go to
// LOOPSCOPE_TEST_BUILD_DIR/golden-failures/<name>.{actual,expected,diff}.png and the failure
// message names them. The diff is the expected image faded to grey, with pixels that differ
// in red (brighter: more) and those over the threshold in magenta.
//
// Regenerating is always on purpose: UPDATE_GOLDEN=1 in the environment rewrites the golden
// file (and passes, saying so). Without it a missing golden file is a failure that says how
// to create it.

#include <string>

#include <gtest/gtest.h>

#include "render/draw/image.h"

namespace loopscope::testing {

struct GoldenTolerance {
  double max_channel_rms = 2.0;
  double max_bad_fraction = 0.001;
  int bad_pixel_threshold = 64;
};

struct ImageDifference {
  bool same_size = false;
  double channel_rms[4] = {0, 0, 0, 0};  // R, G, B, A
  double max_channel_rms = 0.0;
  long bad_pixels = 0;  // differing by more than the threshold in some channel
  double bad_fraction = 0.0;
};

// REQUIRES: same size for anything but same_size = false.
ImageDifference compare_images(const RgbaImage& actual, const RgbaImage& expected,
                               int bad_pixel_threshold);
bool within(const ImageDifference& d, const GoldenTolerance& tolerance);

// The golden file of `name` ("charts/boxplot" -> <tests>/golden/charts/boxplot.png).
std::string golden_path(const std::string& name);

// EXPECT_TRUE(matches_golden(image, "charts/boxplot"));
::testing::AssertionResult matches_golden(const RgbaImage& actual, const std::string& name,
                                          const GoldenTolerance& tolerance = GoldenTolerance());

}  // namespace loopscope::testing
