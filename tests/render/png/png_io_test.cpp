#include "render/png/png_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "render/cairo/cairo_canvas.h"
#include "tests/render/chart_test_support.h"

namespace loopscope {
namespace {

namespace fs = std::filesystem;

RgbaImage gradient(int w, int h, bool opaque) {
  RgbaImage img(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      uint8_t* p = img.at(x, y);
      p[0] = static_cast<uint8_t>(x * 7);
      p[1] = static_cast<uint8_t>(y * 11);
      p[2] = static_cast<uint8_t>((x + y) * 3);
      p[3] = opaque ? 255 : static_cast<uint8_t>(x * 13 + 1);
    }
  }
  return img;
}

TEST(PngIo, RoundTripsOpaqueAndTranslucentImages) {
  const fs::path dir = testing::scratch_dir("png_roundtrip");
  for (bool opaque : {true, false}) {
    const RgbaImage img = gradient(37, 19, opaque);
    const std::string path = (dir / (opaque ? "rgb.png" : "rgba.png")).string();
    ASSERT_TRUE(write_png(img, path).ok());
    RgbaImage back;
    ASSERT_TRUE(read_png(path, &back).ok());
    EXPECT_TRUE(back == img);
  }
  // Opaque images are stored as RGB: smaller files.
  EXPECT_LT(fs::file_size(dir / "rgb.png"), fs::file_size(dir / "rgba.png"));
}

TEST(PngIo, Argb32IsUnpremultiplied) {
  // Cairo's native-endian premultiplied ARGB: 50% alpha of pure green is G = 128.
  const uint32_t pixels[2] = {0x80008000u, 0xFF0072B2u};
  const Argb32View view{reinterpret_cast<const uint8_t*>(pixels), 2, 1, 8};
  const RgbaImage img = rgba_from_argb32(view);
  EXPECT_EQ(img.at(0, 0)[1], 255);
  EXPECT_EQ(img.at(0, 0)[3], 128);
  EXPECT_EQ(img.at(1, 0)[0], 0x00);
  EXPECT_EQ(img.at(1, 0)[1], 0x72);
  EXPECT_EQ(img.at(1, 0)[2], 0xB2);
}

TEST(PngIo, CanvasPixelsRoundTripOpaqueAndTranslucent) {
  // The canvas's premultiplied ARGB written as PNG reads back as the canvas's straight RGBA.
  const fs::path dir = testing::scratch_dir("png_canvas");
  for (bool opaque : {true, false}) {
    DrawList list = build_boxplot(testing::synthetic_boxplot(), testing::test_fonts());
    if (!opaque) list.background = Color{255, 255, 255, 0};
    CairoCanvas canvas(testing::test_fonts());
    canvas.rasterize(list, 0.5);
    const std::string path = (dir / (opaque ? "opaque.png" : "clear.png")).string();
    ASSERT_TRUE(canvas.write_png(path).ok());
    RgbaImage back;
    ASSERT_TRUE(read_png(path, &back).ok());
    EXPECT_TRUE(back == canvas.rgba()) << path;
  }
}

TEST(PngIo, ErrorsNameTheFileAndLeaveNoTemporary) {
  const fs::path dir = testing::scratch_dir("png_errors");
  const std::string missing = (dir / "none" / "x.png").string();
  const Status w = write_png(gradient(4, 4, true), missing);
  ASSERT_FALSE(w.ok());
  EXPECT_NE(w.message().find(missing), std::string::npos);

  const std::string not_png = (dir / "text.png").string();
  { std::ofstream(not_png) << "not a png"; }
  RgbaImage img;
  const Status r = read_png(not_png, &img);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.message().find(not_png), std::string::npos);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

}  // namespace
}  // namespace loopscope
