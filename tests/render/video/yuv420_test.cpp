#include "render/video/yuv420.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>

namespace loopscope {
namespace {

RgbaImage filled(int width, int height, uint8_t r, uint8_t g, uint8_t b) {
  RgbaImage img(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      uint8_t* p = img.at(x, y);
      p[0] = r, p[1] = g, p[2] = b, p[3] = 255;
    }
  }
  return img;
}

RgbaImage noise(int width, int height, uint32_t seed) {
  RgbaImage img(width, height);
  std::mt19937 rng(seed);
  for (uint8_t& byte : img.pixels) byte = static_cast<uint8_t>(rng() & 0xff);
  return img;
}

// BT.601 limited range in floating point, the definition the integers approximate.
double ref_y(double r, double g, double b) {
  return 16 + (65.481 * r + 128.553 * g + 24.966 * b) / 255;
}
double ref_u(double r, double g, double b) {
  return 128 + (-37.797 * r - 74.203 * g + 112.0 * b) / 255;
}
double ref_v(double r, double g, double b) {
  return 128 + (112.0 * r - 93.786 * g - 18.214 * b) / 255;
}

TEST(Yuv420, PrimariesGreyBlackAndWhiteGetTheirStandardCodes) {
  struct Case {
    uint8_t r, g, b;
    int y, u, v;
  };
  for (const Case& c : {Case{0, 0, 0, 16, 128, 128}, Case{255, 255, 255, 235, 128, 128},
                        Case{128, 128, 128, 126, 128, 128}, Case{255, 0, 0, 81, 90, 240},
                        Case{0, 255, 0, 145, 54, 34}, Case{0, 0, 255, 41, 240, 110}}) {
    Yuv420Image out;
    rgba_to_yuv420(filled(6, 4, c.r, c.g, c.b), &out);
    ASSERT_EQ(out.y.size(), 24u);
    ASSERT_EQ(out.u.size(), 6u);
    ASSERT_EQ(out.v.size(), 6u);
    const std::string what =
        std::to_string(c.r) + "," + std::to_string(c.g) + "," + std::to_string(c.b);
    for (uint8_t y : out.y) EXPECT_EQ(y, c.y) << what;
    for (uint8_t u : out.u) EXPECT_EQ(u, c.u) << what;
    for (uint8_t v : out.v) EXPECT_EQ(v, c.v) << what;
  }
}

TEST(Yuv420, EverySampleRoundsTheExactFormulaAndChromaIsTheBlockMean) {
  const int w = 70, h = 38;  // 32 blocks a row in SIMD steps (where there are), 3 after
  const RgbaImage img = noise(w, h, 7);
  Yuv420Image out;
  rgba_to_yuv420(img, &out);
  ASSERT_EQ(out.width, w);
  ASSERT_EQ(out.height, h);
  int exact = 0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const uint8_t* p = img.at(x, y);
      const double want = ref_y(p[0], p[1], p[2]);
      const int got = out.y[static_cast<size_t>(y) * w + x];
      ASSERT_LE(std::abs(got - want), 0.5 + 0.02) << x << "," << y;
      exact += got == static_cast<int>(std::lround(want));
    }
  }
  EXPECT_GT(exact, w * h * 99 / 100);  // fixed point rounds like the formula nearly always
  for (int y = 0; y < h / 2; ++y) {
    for (int x = 0; x < w / 2; ++x) {
      double r = 0, g = 0, b = 0;
      for (int dy = 0; dy < 2; ++dy) {
        for (int dx = 0; dx < 2; ++dx) {
          const uint8_t* p = img.at(2 * x + dx, 2 * y + dy);
          r += p[0] / 4.0, g += p[1] / 4.0, b += p[2] / 4.0;
        }
      }
      const size_t i = static_cast<size_t>(y) * (w / 2) + x;
      ASSERT_LE(std::abs(out.u[i] - ref_u(r, g, b)), 0.5 + 0.02) << x << "," << y;
      ASSERT_LE(std::abs(out.v[i] - ref_v(r, g, b)), 0.5 + 0.02) << x << "," << y;
    }
  }
}

TEST(Yuv420, ABlockGetsTheSameCodesInEveryColumn) {
  // Blocks are converted four at a time where the CPU has SIMD and one at a time at the end
  // of a row: both must give the same bytes. Every 2x2 block here has the same pixels.
  const RgbaImage block = noise(2, 2, 5);
  const int w = 78, h = 4;
  RgbaImage img(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      for (int c = 0; c < 4; ++c) img.at(x, y)[c] = block.at(x % 2, y % 2)[c];
    }
  }
  Yuv420Image out;
  rgba_to_yuv420(img, &out);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      ASSERT_EQ(out.y[static_cast<size_t>(y) * w + x],
                out.y[static_cast<size_t>(y % 2) * w + x % 2])
          << x << "," << y;
    }
  }
  for (size_t i = 1; i < out.u.size(); ++i) {
    ASSERT_EQ(out.u[i], out.u[0]) << i;
    ASSERT_EQ(out.v[i], out.v[0]) << i;
  }
}

TEST(Yuv420, AlphaIsIgnored) {
  RgbaImage a = noise(16, 8, 3), b = a;
  for (size_t i = 3; i < b.pixels.size(); i += 4)
    b.pixels[i] = static_cast<uint8_t>(255 - b.pixels[i]);
  Yuv420Image ya, yb;
  rgba_to_yuv420(a, &ya);
  rgba_to_yuv420(b, &yb);
  EXPECT_EQ(ya.y, yb.y);
  EXPECT_EQ(ya.u, yb.u);
  EXPECT_EQ(ya.v, yb.v);
}

TEST(Yuv420, BandsConvertedSeparatelyGiveTheWholeImagesBytes) {
  const RgbaImage img = noise(48, 30, 11);
  Yuv420Image whole, bands;
  rgba_to_yuv420(img, &whole);
  size_yuv420(48, 30, &bands);
  rgba_to_yuv420_rows(img, 12, 30, &bands);  // any order: bands are disjoint
  rgba_to_yuv420_rows(img, 0, 4, &bands);
  rgba_to_yuv420_rows(img, 4, 12, &bands);
  EXPECT_EQ(whole.y, bands.y);
  EXPECT_EQ(whole.u, bands.u);
  EXPECT_EQ(whole.v, bands.v);
}

TEST(Yuv420, BuffersFollowTheImageSize) {
  Yuv420Image out;
  rgba_to_yuv420(noise(32, 16, 1), &out);
  rgba_to_yuv420(filled(4, 2, 0, 0, 0), &out);
  EXPECT_EQ(out.width, 4);
  EXPECT_EQ(out.height, 2);
  EXPECT_EQ(out.y, std::vector<uint8_t>(8, 16));
  EXPECT_EQ(out.u, std::vector<uint8_t>(2, 128));
}

}  // namespace
}  // namespace loopscope
