#include "render/frames/composite.h"

#include <algorithm>
#include <cstring>
#include <vector>

#include <gtest/gtest.h>

namespace loopscope {
namespace {

// One premultiplied ARGB32 pixel as Cairo stores it (native-endian).
std::vector<uint8_t> argb(uint32_t a, uint32_t r, uint32_t g, uint32_t b) {
  const uint32_t v = (a << 24) | (r << 16) | (g << 8) | b;
  std::vector<uint8_t> bytes(4);
  std::memcpy(bytes.data(), &v, 4);
  return bytes;
}

TEST(Composite, PremultipliedTextOverAnOpaqueImage) {
  RgbaImage base(2, 1);
  for (int x = 0; x < 2; ++x) {
    uint8_t* p = base.at(x, 0);
    p[0] = 200, p[1] = 100, p[2] = 0, p[3] = 255;
  }
  std::vector<uint8_t> top = argb(128, 0, 0, 128);  // blue at half coverage
  const std::vector<uint8_t> clear = argb(0, 0, 0, 0);
  top.insert(top.end(), clear.begin(), clear.end());
  composite_over(Argb32View{top.data(), 2, 1, 8}, &base);
  const uint8_t* p = base.at(0, 0);
  EXPECT_EQ(p[0], 100);  // 200 * 127 / 255
  EXPECT_EQ(p[1], 50);
  EXPECT_EQ(p[2], 128);
  EXPECT_EQ(p[3], 255);
  const uint8_t* q = base.at(1, 0);  // untouched where the text layer is empty
  EXPECT_EQ(q[0], 200);
  EXPECT_EQ(q[1], 100);
}

TEST(Composite, OverATransparentImageGivesStraightAlpha) {
  RgbaImage base(1, 1);                           // transparent black
  std::vector<uint8_t> top = argb(64, 64, 0, 0);  // red at a quarter, premultiplied
  composite_over(Argb32View{top.data(), 1, 1, 4}, &base);
  const uint8_t* p = base.at(0, 0);
  EXPECT_EQ(p[3], 64);
  EXPECT_EQ(p[0], 255) << "un-premultiplied";
  EXPECT_EQ(p[1], 0);
}

TEST(Composite, SkipsRunsOfTransparentPixelsWithoutMissingTheOneAfter) {
  RgbaImage base(19, 1);
  for (int x = 0; x < 19; ++x) base.at(x, 0)[3] = 255;  // opaque black
  std::vector<uint8_t> top(19 * 4, 0);
  const std::vector<uint8_t> white = argb(255, 255, 255, 255);
  std::copy(white.begin(), white.end(), top.begin() + 4 * 17);  // after two empty runs of 8
  composite_over(Argb32View{top.data(), 19, 1, 19 * 4}, &base);
  EXPECT_EQ(base.at(17, 0)[0], 255);
  EXPECT_EQ(base.at(16, 0)[0], 0);
  EXPECT_EQ(base.at(18, 0)[0], 0);
}

TEST(Composite, CopyIsASwizzleForOpaquePixelsAndUnpremultipliesTheRest) {
  std::vector<uint8_t> px = argb(255, 10, 20, 30);
  const std::vector<uint8_t> half = argb(128, 64, 0, 128);
  px.insert(px.end(), half.begin(), half.end());
  RgbaImage out(5, 5);  // the wrong size: replaced
  copy_argb32(Argb32View{px.data(), 2, 1, 8}, &out);
  ASSERT_EQ(out.width, 2);
  EXPECT_EQ(out.at(0, 0)[0], 10);
  EXPECT_EQ(out.at(0, 0)[1], 20);
  EXPECT_EQ(out.at(0, 0)[2], 30);
  EXPECT_EQ(out.at(0, 0)[3], 255);
  EXPECT_EQ(out.at(1, 0)[0], 128);  // 64 / (128 / 255)
  EXPECT_EQ(out.at(1, 0)[2], 255);
  EXPECT_EQ(out.at(1, 0)[3], 128);
  const RgbaImage reference = rgba_from_argb32(Argb32View{px.data(), 2, 1, 8});
  EXPECT_TRUE(out == reference) << "the same as png_io's conversion";
}

}  // namespace
}  // namespace loopscope
