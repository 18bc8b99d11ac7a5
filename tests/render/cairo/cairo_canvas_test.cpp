#include "render/cairo/cairo_canvas.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/render/chart_test_support.h"

namespace loopscope {
namespace {

using testing::test_fonts;

DrawList page(double width, double height) {
  DrawList list;
  list.width = width;
  list.height = height;
  return list;
}

bool is_white(const uint8_t* p) { return p[0] == 255 && p[1] == 255 && p[2] == 255 && p[3] == 255; }

TEST(CairoCanvas, PageSizeTimesScaleGivesThePixelSize) {
  CairoCanvas canvas(test_fonts());
  canvas.rasterize(page(576, 360), scale_for_dpi(100));  // 8 x 5 in at 100 dpi
  EXPECT_EQ(canvas.pixels().width, 800);
  EXPECT_EQ(canvas.pixels().height, 500);
  const RgbaImage img = canvas.rgba();
  EXPECT_TRUE(is_white(img.at(0, 0)));
  EXPECT_TRUE(is_white(img.at(799, 499)));
}

TEST(CairoCanvas, FilledRectLandsWhereThePointsSay) {
  DrawList list = page(100, 100);
  RectShape r;
  r.rect = Rect{20, 30, 40, 10};
  r.fill = Color::rgb(0xD55E00);
  list.add(r);
  CairoCanvas canvas(test_fonts());
  canvas.rasterize(list, 2.0);  // the rect covers pixels x 40..119, y 60..79
  const RgbaImage img = canvas.rgba();
  const uint8_t* inside = img.at(80, 70);
  EXPECT_EQ(inside[0], 0xD5);
  EXPECT_EQ(inside[1], 0x5E);
  EXPECT_EQ(inside[2], 0x00);
  EXPECT_TRUE(is_white(img.at(39, 70)));
  EXPECT_TRUE(is_white(img.at(120, 70)));
  EXPECT_TRUE(is_white(img.at(80, 59)));
  EXPECT_TRUE(is_white(img.at(80, 80)));
}

TEST(CairoCanvas, SnappedLineIsOneCrispPixelRow) {
  DrawList list = page(50, 50);
  list.add(line_shape({5, 20.3}, {45, 20.3}, solid_stroke(Color::rgb(0x000000), 1.0), true));
  CairoCanvas canvas(test_fonts());
  canvas.rasterize(list, 1.0);
  const RgbaImage img = canvas.rgba();
  EXPECT_EQ(img.at(25, 20)[0], 0);  // fully black, not spread over two grey rows
  EXPECT_TRUE(is_white(img.at(25, 19)));
  EXPECT_TRUE(is_white(img.at(25, 21)));
}

TEST(CairoCanvas, ClipHidesWhatLiesOutside) {
  DrawList list = page(100, 100);
  list.add(PushClip{Rect{0, 0, 50, 100}});
  RectShape r;
  r.rect = Rect{10, 10, 80, 80};
  r.fill = Color::rgb(0x0072B2);
  list.add(r);
  list.add(PopClip{});
  CairoCanvas canvas(test_fonts());
  canvas.rasterize(list, 1.0);
  const RgbaImage img = canvas.rgba();
  EXPECT_EQ(img.at(30, 50)[2], 0xB2);
  EXPECT_TRUE(is_white(img.at(70, 50)));
}

TEST(CairoCanvas, TextInkStaysInsideItsMeasuredBox) {
  // Layout measures with the font's metrics and Cairo draws the same glyphs: the ink of an
  // anchored label must fall inside the box measure_text reports (plus antialiasing).
  for (HAlign h : {HAlign::kLeft, HAlign::kCenter, HAlign::kRight}) {
    DrawList list = page(300, 60);
    TextShape t;
    t.text = "Mean travel time (s)";
    t.position = {150, 30};
    t.size = 14;
    t.halign = h;
    t.valign = VAlign::kMiddle;
    list.add(t);
    CairoCanvas canvas(test_fonts());
    canvas.rasterize(list, 1.0);
    const RgbaImage img = canvas.rgba();
    const TextExtent e = measure_text(test_fonts(), t);
    int ink = 0, stray = 0;
    for (int y = 0; y < img.height; ++y) {
      for (int x = 0; x < img.width; ++x) {
        if (img.at(x, y)[0] > 200) continue;  // no ink
        ++ink;
        const bool inside = x >= 150 + e.left - 2 && x <= 150 + e.right + 2 &&
                            y >= 30 + e.top - 2 && y <= 30 + e.bottom + 2;
        stray += inside ? 0 : 1;
      }
    }
    EXPECT_GT(ink, 100);
    EXPECT_EQ(stray, 0);
  }
}

TEST(CairoCanvas, RotatedTextReadsUpwards) {
  DrawList list = page(60, 200);
  TextShape t;
  t.text = "Travel time (s)";
  t.position = {10, 100};
  t.size = 12;
  t.halign = HAlign::kCenter;
  t.valign = VAlign::kTop;
  t.rotation_deg = 90;
  list.add(t);
  CairoCanvas canvas(test_fonts());
  canvas.rasterize(list, 1.0);
  const RgbaImage img = canvas.rgba();
  // Turned a quarter counter-clockwise: tall and narrow, to the right of the anchor.
  int min_x = 1000, max_x = -1, min_y = 1000, max_y = -1;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      if (img.at(x, y)[0] > 200) continue;
      min_x = std::min(min_x, x), max_x = std::max(max_x, x);
      min_y = std::min(min_y, y), max_y = std::max(max_y, y);
    }
  }
  EXPECT_GE(min_x, 9);
  EXPECT_LT(max_x - min_x, 20);
  EXPECT_GT(max_y - min_y, 60);
  EXPECT_NEAR(0.5 * (min_y + max_y), 100.0, 3.0);
}

TEST(CairoCanvas, ATrailShapeDrawsThePixelsOfItsPieces) {
  DrawList shape = page(80, 40), pieces = page(80, 40);
  TrailShape trail;
  trail.width = 3.0;
  trail.points = {{10, 30}};
  for (int k = 0; k < 12; ++k) {  // a bend, fading piece by piece, over its own round caps
    trail.points.push_back({trail.points.back().x + (k < 8 ? 6.0 : -1.0), 30.0 - 2.0 * k});
    const Color c{static_cast<uint8_t>(200 - 15 * k), 80, static_cast<uint8_t>(15 * k), 255};
    trail.colors.push_back(c);
    pieces.add(line_shape(trail.points[static_cast<size_t>(k)],
                          trail.points[static_cast<size_t>(k) + 1], solid_stroke(c, 3.0, true)));
  }
  shape.add(trail);
  CairoCanvas a(test_fonts()), b(test_fonts());
  a.rasterize(shape, 2.0);
  b.rasterize(pieces, 2.0);
  const RgbaImage drawn = a.rgba();
  EXPECT_TRUE(drawn == b.rgba());
  EXPECT_FALSE(is_white(drawn.at(20, 60)));  // on its first piece, (10, 30) pt
  EXPECT_TRUE(is_white(drawn.at(150, 70)));
}

TEST(CairoCanvas, SameListSamePixels) {
  const DrawList list = build_boxplot(testing::synthetic_boxplot(), test_fonts());
  CairoCanvas a(test_fonts());
  a.rasterize(list, 1.0);
  const RgbaImage first = a.rgba();
  a.rasterize(list, 1.0);  // reused canvas
  CairoCanvas b(test_fonts());
  b.rasterize(list, 1.0);  // fresh canvas
  EXPECT_TRUE(first == a.rgba());
  EXPECT_TRUE(first == b.rgba());
}

TEST(CairoCanvas, TransparentBackgroundStaysTransparent) {
  DrawList list = page(20, 20);
  list.background = kNoColor;
  CircleShape c;
  c.center = {10, 10};
  c.radius = 5;
  c.fill = Color::rgb(0x009E73).with_alpha(128);
  list.add(c);
  CairoCanvas canvas(test_fonts());
  canvas.rasterize(list, 1.0);
  const RgbaImage img = canvas.rgba();
  EXPECT_EQ(img.at(0, 0)[3], 0);
  EXPECT_NEAR(img.at(10, 10)[3], 128, 1);
  EXPECT_NEAR(img.at(10, 10)[1], 0x9E, 2);  // straight colour after unpremultiplying
}

}  // namespace
}  // namespace loopscope
