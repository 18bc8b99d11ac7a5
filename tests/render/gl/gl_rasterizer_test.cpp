// The GL rasterizer in an OSMesa context (no display): pixels where the shapes are, the
// same pixels as Cairo within a tolerance, the same bytes twice, and clear errors.

#include "render/gl/gl_rasterizer.h"

#include <gtest/gtest.h>

#include "render/cairo/cairo_canvas.h"
#include "render/draw/font.h"
#include "tests/render/golden_image.h"

namespace loopscope {
namespace {

class GlRasterizerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const Status s = create_gl_context(GlContextKind::kOsMesa, &context_);
    ASSERT_TRUE(s.ok()) << s.message();
    const Status r = GlRasterizer::create(*context_, &gl_);
    ASSERT_TRUE(r.ok()) << r.message();
  }
  std::unique_ptr<GlContext> context_;
  std::unique_ptr<GlRasterizer> gl_;
};

// Lines of several widths and caps, a dashed polyline, discs, rings, a triangle and a
// translucent rectangle: every shape kind the scenes use.
DrawList sampler() {
  DrawList l;
  l.width = 200;
  l.height = 120;
  l.add(line_shape({10, 10}, {190, 30}, solid_stroke(Color::rgb(0x0072B2), 3)));
  l.add(line_shape({10, 40}, {190, 40}, solid_stroke(Color::rgb(0x222222), 0.5)));
  PathShape dashed;
  dashed.points = {{20, 60}, {60, 100}, {100, 60}, {140, 100}};
  dashed.stroke = solid_stroke(Color::rgb(0xD55E00), 4, true);
  dashed.stroke.dash = {6, 4};
  l.add(dashed);
  CircleShape c;
  c.center = {160, 80};
  c.radius = 15;
  c.fill = Color::rgb(0xD55E00);
  c.stroke = solid_stroke(Color::rgb(0x000000), 2);
  l.add(c);
  PathShape tri;
  tri.points = {{150, 20}, {180, 50}, {140, 50}};
  tri.closed = true;
  tri.fill = Color::rgb(0x009E73);
  tri.stroke = solid_stroke(Color::rgb(0x1A1A1A), 0.6, true);
  l.add(tri);
  RectShape r;
  r.rect = {5, 80, 40, 30};
  r.fill = Color{255, 0, 0, 128};
  r.stroke = solid_stroke(Color::rgb(0), 1);
  l.add(r);
  return l;
}

TEST_F(GlRasterizerTest, DrawsShapesWhereTheyAreAndTheBackgroundElsewhere) {
  RgbaImage image;
  const Status s = gl_->rasterize(sampler(), 2.0, &image);
  ASSERT_TRUE(s.ok()) << s.message();
  ASSERT_EQ(image.width, 400);
  ASSERT_EQ(image.height, 240);
  const uint8_t* disc = image.at(320, 160);  // the disc's centre, (160, 80) points
  EXPECT_EQ(disc[0], 0xD5);
  EXPECT_EQ(disc[1], 0x5E);
  EXPECT_EQ(disc[2], 0x00);
  const uint8_t* ring = image.at(320 + 30, 160);  // on its black stroke (radius 15 pt)
  EXPECT_LT(ring[0], 40);
  const uint8_t* empty = image.at(200, 4);
  EXPECT_EQ(empty[0], 255);
  EXPECT_EQ(empty[1], 255);
  EXPECT_EQ(empty[3], 255);
  const uint8_t* rect = image.at(50, 190);  // half-transparent red over white
  EXPECT_EQ(rect[0], 255);
  EXPECT_NEAR(rect[1], 127, 1);
  // Image rows run top to bottom: the top line (y 10 pt at x 10) is near the top.
  const uint8_t* top_line = image.at(24, 21);
  EXPECT_LT(top_line[0], 60) << "the blue line is at the top, not flipped to the bottom";
}

TEST_F(GlRasterizerTest, AgreesWithCairoWithinTolerance) {
  const DrawList list = sampler();
  RgbaImage gl_image;
  ASSERT_TRUE(gl_->rasterize(list, 2.0, &gl_image).ok());
  FontSet fonts;
  ASSERT_TRUE(load_font_set(std::string(LOOPSCOPE_ASSET_DIR) + "/fonts", &fonts).ok());
  CairoCanvas cairo(fonts);
  cairo.rasterize(list, 2.0);
  const RgbaImage cairo_image = cairo.rgba();
  const testing::ImageDifference d = testing::compare_images(gl_image, cairo_image, 64);
  ASSERT_TRUE(d.same_size);
  // Both anti-alias by coverage, GL with a box filter, Cairo exactly: edges differ a little.
  EXPECT_LT(d.max_channel_rms, 6.0);
  EXPECT_LT(d.bad_fraction, 0.005);
}

TEST_F(GlRasterizerTest, SameListTwiceGivesTheSameBytes) {
  RgbaImage a, b;
  ASSERT_TRUE(gl_->rasterize(sampler(), 1.5, &a).ok());
  ASSERT_TRUE(gl_->rasterize(sampler(), 1.5, &b).ok());
  EXPECT_TRUE(a == b);
}

TEST_F(GlRasterizerTest, TransparentBackgroundComesOutAsStraightAlpha) {
  DrawList l;
  l.width = 10;
  l.height = 10;
  l.background = kNoColor;
  RectShape r;
  r.rect = {0, 0, 10, 10};
  r.fill = Color{200, 40, 0, 128};
  l.add(r);
  RgbaImage image;
  ASSERT_TRUE(gl_->rasterize(l, 1.0, &image).ok());
  const uint8_t* p = image.at(5, 5);
  EXPECT_EQ(p[3], 128);
  EXPECT_NEAR(p[0], 200, 1);
  EXPECT_NEAR(p[1], 40, 1);
}

TEST_F(GlRasterizerTest, RefusesAnImageLargerThanTheContextCanDraw) {
  DrawList l;
  l.width = gl_->max_side() + 1;
  l.height = 10;
  RgbaImage image;
  const Status s = gl_->rasterize(l, 1.0, &image);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("too large"), std::string::npos) << s.message();
}

TEST(GlContext, WithoutGlTheErrorPointsToTheCairoBackend) {
  std::unique_ptr<GlContext> context;
  const Status s = create_gl_context(GlContextKind::kNone, &context);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("OpenGL is not available"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("--backend cairo"), std::string::npos) << s.message();
  EXPECT_EQ(context, nullptr);
}

TEST(GlContext, DescribesItselfAsACoreProfileWithoutADisplay) {
  std::unique_ptr<GlContext> context;
  ASSERT_TRUE(create_gl_context(GlContextKind::kOsMesa, &context).ok());
  EXPECT_NE(context->description().find("Core Profile"), std::string::npos)
      << context->description();
}

}  // namespace
}  // namespace loopscope
