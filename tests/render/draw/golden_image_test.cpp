// The harness itself (tests/render/golden_image.h): the metric and the failure artefacts.
#include "tests/render/golden_image.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

namespace loopscope {
namespace {

namespace fs = std::filesystem;
using testing::compare_images;
using testing::GoldenTolerance;

RgbaImage flat(int w, int h, uint8_t v) {
  RgbaImage img(w, h);
  for (size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = (i % 4 == 3) ? 255 : v;
  return img;
}

TEST(GoldenImage, IdenticalImagesDifferByNothing) {
  const auto d = compare_images(flat(10, 10, 100), flat(10, 10, 100), 64);
  EXPECT_TRUE(d.same_size);
  EXPECT_EQ(d.max_channel_rms, 0.0);
  EXPECT_EQ(d.bad_pixels, 0);
}

TEST(GoldenImage, RmsIsPerChannel) {
  // Every red value off by 3: R's RMS is 3, the others 0.
  RgbaImage a = flat(10, 10, 100);
  for (size_t i = 0; i < a.pixels.size(); i += 4) a.pixels[i] = 103;
  const auto d = compare_images(a, flat(10, 10, 100), 64);
  EXPECT_DOUBLE_EQ(d.channel_rms[0], 3.0);
  EXPECT_DOUBLE_EQ(d.channel_rms[1], 0.0);
  EXPECT_DOUBLE_EQ(d.max_channel_rms, 3.0);
  EXPECT_FALSE(testing::within(d, GoldenTolerance()));  // over the 2.0 limit
}

TEST(GoldenImage, OneStrayPixelPasses) {
  // 1 of 20000 pixels wholly wrong: R's RMS is 255 / sqrt(20000) = 1.80 <= 2, and 0.005% of
  // the pixels are bad (<= 0.1%).
  RgbaImage a = flat(200, 100, 0);
  a.at(5, 5)[0] = 255;
  const auto d = compare_images(a, flat(200, 100, 0), 64);
  EXPECT_EQ(d.bad_pixels, 1);
  EXPECT_NEAR(d.channel_rms[0], 255.0 / std::sqrt(20000.0), 1e-9);
  EXPECT_TRUE(testing::within(d, GoldenTolerance()));
}

TEST(GoldenImage, TooManyBadPixelsFailEvenWithSmallRms) {
  // 30 of 20000 pixels (0.15%) off by 70, ten in each of R, G and B: each channel's RMS is
  // 70 * sqrt(10 / 20000) = 1.57 <= 2, but the bad-pixel bound (0.1%) fails.
  RgbaImage a = flat(200, 100, 0);
  for (int k = 0; k < 30; ++k) a.at(k, 10)[k % 3] = 70;
  const auto d = compare_images(a, flat(200, 100, 0), 64);
  EXPECT_EQ(d.bad_pixels, 30);
  EXPECT_LE(d.max_channel_rms, 2.0);
  EXPECT_FALSE(testing::within(d, GoldenTolerance()));
}

TEST(GoldenImage, DifferentSizesNeverMatch) {
  const auto d = compare_images(flat(10, 10, 0), flat(10, 11, 0), 64);
  EXPECT_FALSE(d.same_size);
  EXPECT_FALSE(testing::within(d, GoldenTolerance()));
}

TEST(GoldenImage, MismatchWritesActualExpectedAndDiff) {
  // Compare against a golden of the harness's own: a flat grey 40x30 image.
  if (const char* u = std::getenv("UPDATE_GOLDEN"); u && std::string(u) == "1") {
    ASSERT_TRUE(testing::matches_golden(flat(40, 30, 128), "charts/harness_flat_grey"));
    GTEST_SKIP() << "UPDATE_GOLDEN=1: wrote the golden; the comparison needs a normal run";
  }
  RgbaImage wrong = flat(40, 30, 128);
  for (int x = 0; x < 40; ++x) wrong.at(x, 15)[1] = 0;  // a green-less line
  const auto result = testing::matches_golden(wrong, "charts/harness_flat_grey");
  ASSERT_FALSE(result);
  const std::string message = result.message();
  for (const char* kind : {"actual", "expected", "diff"}) {
    const fs::path p = fs::path(LOOPSCOPE_TEST_BUILD_DIR) / "golden-failures" / "charts" /
                       (std::string("harness_flat_grey.") + kind + ".png");
    EXPECT_TRUE(fs::exists(p)) << p;
    EXPECT_NE(message.find(p.string()), std::string::npos) << message;
  }
  EXPECT_TRUE(testing::matches_golden(flat(40, 30, 128), "charts/harness_flat_grey"));
}

TEST(GoldenImage, MissingGoldenFailsAndSaysHowToCreateIt) {
  if (const char* u = std::getenv("UPDATE_GOLDEN"); u && std::string(u) == "1") {
    GTEST_SKIP() << "UPDATE_GOLDEN=1 would create the file this test needs missing";
  }
  const auto result = testing::matches_golden(flat(4, 4, 0), "charts/harness_never_created");
  ASSERT_FALSE(result);
  EXPECT_NE(std::string(result.message()).find("UPDATE_GOLDEN=1"), std::string::npos);
}

}  // namespace
}  // namespace loopscope
