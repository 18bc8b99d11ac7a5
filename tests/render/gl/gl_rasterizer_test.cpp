// The GL rasterizer in an OSMesa context (no display): pixels where the shapes are, the
// same pixels as Cairo within a tolerance, the same bytes twice, and clear errors.

#include "render/gl/gl_rasterizer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <vector>

#include "render/cairo/cairo_canvas.h"
#include "render/draw/font.h"
#include "render/draw/palette.h"
#include "render/scene/scene_draw_list.h"
#include "render/scene/scene_style.h"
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

// Lines of several widths and caps, a dashed polyline, discs, rings, an outlined triangle,
// a translucent rectangle and, below them, feathered fills: every shape kind the scenes use.
DrawList sampler() {
  DrawList l;
  l.width = 200;
  l.height = 160;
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
  // Feathered fills (no outline): a triangle, arrows as small as at city zoom, a quadrangle.
  PathShape bare = tri;
  bare.stroke = Stroke();
  bare.points = {{60, 118}, {110, 128}, {75, 155}};
  l.add(bare);
  for (int k = 0; k < 6; ++k) {
    l.add(vehicle_arrow({117.0 + 6.0 * k, 136}, 0.7 * k, 2.5 + 0.5 * k, 1.8 + 0.36 * k,
                        vehicle_color(k), Stroke()));
  }
  bare.points = {{160, 118}, {190, 125}, {185, 155}, {155, 148}};
  l.add(bare);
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
  ASSERT_EQ(image.height, 320);
  const uint8_t* disc = image.at(320, 160);  // the disc's centre, (160, 80) points
  EXPECT_EQ(disc[0], 0xD5);
  EXPECT_EQ(disc[1], 0x5E);
  EXPECT_EQ(disc[2], 0x00);
  const uint8_t* ring = image.at(320 + 30, 160);  // on its black stroke (radius 15 pt)
  EXPECT_LT(ring[0], 40);
  // The feathered triangle (60,118)-(110,128)-(75,155): its colour inside, white outside.
  const uint8_t* inside = image.at(2 * 80, 2 * 132);
  EXPECT_EQ(inside[0], 0x00);
  EXPECT_EQ(inside[1], 0x9E);
  EXPECT_EQ(inside[2], 0x73);
  const uint8_t* beside = image.at(2 * 100, 2 * 145);
  EXPECT_EQ(beside[0], 255);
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

// A trail at city zoom: pieces of 0.3 px, 5 px wide (as at 1080p), oldest first, fading
// from `faded` towards the vehicle's colour: 8 px right, 6 px down, then back up over itself
// (a vehicle turning back), in 64 x 48 pixels. *line: the same path as one polyline.
DrawList city_trail(Color faded, DrawList* line) {
  DrawList l;
  l.width = 64;
  l.height = 48;
  const Color head = Color::rgb(0x0072B2);
  std::vector<Point> points{{20, 20}};
  const auto leg = [&](double dx, double dy, int n) {
    for (int k = 0; k < n; ++k) points.push_back({points.back().x + dx, points.back().y + dy});
  };
  leg(0.3, 0, 27);
  leg(0, 0.3, 20);
  leg(0, -0.3, 12);
  const size_t n = points.size() - 1;
  for (size_t k = 0; k < n; ++k) {
    const double f = static_cast<double>(k) / static_cast<double>(n - 1);
    const auto mix = [f](uint8_t a, uint8_t b) {
      return static_cast<uint8_t>(std::lround(a + f * (b - a)));
    };
    const Color c{mix(faded.r, head.r), mix(faded.g, head.g), mix(faded.b, head.b), 255};
    l.add(line_shape(points[k], points[k + 1], solid_stroke(c, 5.0, true)));
  }
  *line = l;
  line->commands.clear();
  PathShape p;
  p.points = points;
  p.stroke = solid_stroke(head, 5.0, true);
  line->add(p);
  return l;
}

struct TrailImages {
  RgbaImage strip, pieces;
  size_t strip_vertices = 0, pieces_vertices = 0;
};

TrailImages draw_trail(GlRasterizer& gl, const DrawList& list) {
  TrailImages t;
  GlBatchOptions one_by_one;
  one_by_one.trail_strips = false;
  GlBatch batch;
  build_gl_batch(list, 1.0, &batch);
  t.strip_vertices = batch.vertices.size();
  EXPECT_TRUE(gl.draw(batch, &t.strip).ok());
  build_gl_batch(list, 1.0, &batch, one_by_one);
  t.pieces_vertices = batch.vertices.size();
  EXPECT_TRUE(gl.draw(batch, &t.pieces).ok());
  return t;
}

// How much of the pixel the trail covers, from its green (the trail's is 0x72, white's 255).
double coverage(const RgbaImage& image, int x, int y) {
  return (255.0 - image.at(x, y)[1]) / (255.0 - 0x72);
}

TEST_F(GlRasterizerTest, ATrailsStripCoversWhatItsPathCoversAndItsPiecesCoverAtLeastThat) {
  DrawList line;
  const TrailImages t = draw_trail(*gl_, city_trail(Color::rgb(0x0072B2), &line));
  EXPECT_LT(t.strip_vertices * 4, t.pieces_vertices);
  // The exact coverage of the path: Cairo's stroke of it as one polyline. The strip is as
  // close to it as GL is to Cairo (docs/rendering.md "Golden images"; where the trail turns
  // back over itself its two strips blend their fringes twice), and closer than the pieces.
  FontSet fonts;
  ASSERT_TRUE(load_font_set(std::string(LOOPSCOPE_ASSET_DIR) + "/fonts", &fonts).ok());
  CairoCanvas cairo(fonts);
  cairo.rasterize(line, 1.0);
  const testing::ImageDifference d = testing::compare_images(t.strip, cairo.rgba(), 64);
  ASSERT_TRUE(d.same_size);
  EXPECT_LT(d.max_channel_rms, 6.0);
  EXPECT_LT(d.bad_fraction, 0.01);
  const testing::ImageDifference pieces = testing::compare_images(t.pieces, cairo.rgba(), 64);
  EXPECT_LT(d.max_channel_rms, pieces.max_channel_rms);
  EXPECT_LE(d.bad_pixels, pieces.bad_pixels);
  // The pieces blend their overlapping fringes again and again, so they cover the same
  // pixels and the edge ones more: never less than the strip.
  for (int y = 0; y < t.strip.height; ++y) {
    for (int x = 0; x < t.strip.width; ++x) {
      EXPECT_EQ(coverage(t.strip, x, y) > 0, coverage(t.pieces, x, y) > 0) << x << ", " << y;
      EXPECT_GE(coverage(t.pieces, x, y), coverage(t.strip, x, y) - 0.02) << x << ", " << y;
    }
  }
}

TEST_F(GlRasterizerTest, AFadingTrailsStripIsItsPiecesWithinTheGlToCairoTolerance) {
  DrawList line;
  const TrailImages t = draw_trail(*gl_, city_trail(Color::rgb(0xE0EEF8), &line));
  EXPECT_LT(t.strip_vertices * 2, t.pieces_vertices);
  const testing::ImageDifference d = testing::compare_images(t.strip, t.pieces, 64);
  ASSERT_TRUE(d.same_size);
  // The pieces' compounded fringes and their colour steps against the strip's exact edge
  // and interpolated colour: as GL and Cairo differ (docs/rendering.md "Golden images").
  EXPECT_LT(d.max_channel_rms, 6.0);
  EXPECT_LT(d.bad_fraction, 0.01);
}

TEST_F(GlRasterizerTest, TheShaderWithoutDashesDrawsTheSameBytesAsTheOneWith) {
  // The sampler's undashed shapes and a city trail's strip, alone (a range without dashes)
  // and with a dashed line off the image (the same range, drawn by the shader with dashes).
  DrawList plain = sampler();
  std::erase_if(plain.commands, [](const DrawCommand& c) {
    const auto* p = std::get_if<PathShape>(&c);
    return p && !p->stroke.dash.empty();
  });
  DrawList line;
  for (const DrawCommand& c : city_trail(Color::rgb(0xE0EEF8), &line).commands) plain.add(c);
  DrawList dashed = plain;
  PathShape off;
  off.points = {{-50, -50}, {-20, -50}};
  off.stroke = solid_stroke(Color::rgb(0), 2);
  off.stroke.dash = {3, 2};
  dashed.add(off);
  GlBatch a, b;
  build_gl_batch(plain, 2.0, &a);
  build_gl_batch(dashed, 2.0, &b);
  ASSERT_EQ(a.ranges.size(), 1u);
  ASSERT_EQ(b.ranges.size(), 1u);
  EXPECT_FALSE(a.ranges[0].dashed);
  EXPECT_TRUE(b.ranges[0].dashed);
  RgbaImage without, with;
  ASSERT_TRUE(gl_->draw(a, &without).ok());
  ASSERT_TRUE(gl_->draw(b, &with).ok());
  EXPECT_TRUE(without == with);
}

TEST_F(GlRasterizerTest, SameListTwiceGivesTheSameBytes) {
  RgbaImage a, b;
  ASSERT_TRUE(gl_->rasterize(sampler(), 1.5, &a).ok());
  ASSERT_TRUE(gl_->rasterize(sampler(), 1.5, &b).ok());
  EXPECT_TRUE(a == b);
}

// The vertex buffer is kept between frames and grown when a frame needs more: a frame after
// a larger one, and a larger one after that, draw what a rasterizer of their own draws.
TEST_F(GlRasterizerTest, AFrameDrawsTheSameAfterLargerAndSmallerOnes) {
  DrawList many;
  many.width = 200;
  many.height = 120;
  for (int k = 0; k < 4000; ++k) {  // ~100,000 vertices: past any first buffer
    const double x = (k * 37) % 190, y = (k * 53) % 110;
    many.add(line_shape({x, y}, {x + 9, y + 7}, solid_stroke(series_color(k), 1.5, true)));
  }
  const DrawList few = sampler();
  RgbaImage few_alone, many_alone;
  {
    std::unique_ptr<GlRasterizer> fresh;
    ASSERT_TRUE(GlRasterizer::create(*context_, &fresh).ok());
    ASSERT_TRUE(fresh->rasterize(few, 1.0, &few_alone).ok());
    std::unique_ptr<GlRasterizer> other;
    ASSERT_TRUE(GlRasterizer::create(*context_, &other).ok());
    ASSERT_TRUE(other->rasterize(many, 1.0, &many_alone).ok());
  }
  ASSERT_FALSE(few_alone == many_alone);
  RgbaImage image;
  for (int round = 0; round < 2; ++round) {
    ASSERT_TRUE(gl_->rasterize(few, 1.0, &image).ok());
    EXPECT_TRUE(image == few_alone) << "round " << round;
    ASSERT_TRUE(gl_->rasterize(many, 1.0, &image).ok());
    EXPECT_TRUE(image == many_alone) << "round " << round;
  }
  ASSERT_TRUE(gl_->rasterize(few, 1.0, &image).ok());
  EXPECT_TRUE(image == few_alone) << "after the larger frames";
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
