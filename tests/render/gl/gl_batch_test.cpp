#include "render/gl/gl_batch.h"

#include <gtest/gtest.h>

namespace loopscope {
namespace {

DrawList page(double w, double h) {
  DrawList l;
  l.width = w;
  l.height = h;
  return l;
}

TEST(GlBatch, OneQuadPerSegmentCircleAndRectangleFillWithItsPixelGeometry) {
  DrawList l = page(100, 50);
  PathShape p;
  p.points = {{10, 10}, {40, 10}, {40, 30}};
  p.stroke = solid_stroke(Color::rgb(0x0072B2), 2.0, true);
  l.add(p);
  CircleShape c;
  c.center = {70, 25};
  c.radius = 5;
  c.fill = Color::rgb(0xD55E00);
  c.stroke = solid_stroke(Color::rgb(0), 1.0);
  l.add(c);
  GlBatch b;
  build_gl_batch(l, 2.0, &b);
  EXPECT_EQ(b.width, 200);
  EXPECT_EQ(b.height, 100);
  // Two segments, a disc and a ring: four quads of two triangles.
  ASSERT_EQ(b.vertices.size(), 4u * 6u);
  // The second segment, (80, 20) -> (80, 60) in pixels: 40 long, half width 2 (half of 2
  // points at 2 pixels a point). Its first corner is behind its start and to its right,
  // by the cap and the fringe, and knows where it is in the segment's frame.
  const GlVertex& seg = b.vertices[6];
  EXPECT_EQ(seg.kind, static_cast<float>(GlShapeKind::kRoundSegment));
  EXPECT_FLOAT_EQ(seg.a, 40.0f);
  EXPECT_FLOAT_EQ(seg.b, 2.0f);
  EXPECT_FLOAT_EQ(seg.y, 20.0f + seg.u) << "u runs along the segment (downwards here)";
  EXPECT_FLOAT_EQ(seg.x, 80.0f - seg.v) << "v runs across it";
  EXPECT_LT(seg.u, -2.0f) << "round caps reach a half width beyond the end";
  const GlVertex& ring = b.vertices[18];
  EXPECT_EQ(ring.kind, static_cast<float>(GlShapeKind::kCircle));
  EXPECT_FLOAT_EQ(ring.a, 10.0f);
  EXPECT_FLOAT_EQ(ring.b, 1.0f);
  EXPECT_FLOAT_EQ(ring.x - ring.u, 140.0f) << "(u, v) is the offset from the centre";
  EXPECT_FLOAT_EQ(ring.y - ring.v, 50.0f);
  ASSERT_EQ(b.ranges.size(), 1u);
  EXPECT_EQ(b.ranges[0].count, b.vertices.size());
}

TEST(GlBatch, DashesCarryTheLengthOfThePathBeforeEachSegment) {
  DrawList l = page(100, 100);
  PathShape p;
  p.points = {{0, 0}, {30, 0}, {30, 40}};
  p.stroke = solid_stroke(Color::rgb(0), 1.0);
  p.stroke.dash = {4, 2};
  l.add(p);
  GlBatch b;
  build_gl_batch(l, 1.0, &b);
  ASSERT_EQ(b.vertices.size(), 12u);
  EXPECT_EQ(b.vertices[0].kind, static_cast<float>(GlShapeKind::kButtSegment));
  EXPECT_FLOAT_EQ(b.vertices[0].dash_on, 4.0f);
  EXPECT_FLOAT_EQ(b.vertices[0].dash_off, 2.0f);
  EXPECT_FLOAT_EQ(b.vertices[0].dash_offset, 0.0f);
  EXPECT_FLOAT_EQ(b.vertices[6].dash_offset, 30.0f);
}

TEST(GlBatch, ConvexFillIsAFanWithAFeatheredRimAndTextIsLeftForCairo) {
  DrawList l = page(50, 50);
  PathShape tri;
  tri.points = {{10, 10}, {40, 10}, {25, 40}};
  tri.closed = true;
  tri.fill = Color::rgb(0x009E73);
  l.add(tri);
  TextShape t;
  t.text = "hello";
  l.add(t);
  GlBatch b;
  build_gl_batch(l, 1.0, &b);
  // One inner triangle and two rim triangles per edge.
  ASSERT_EQ(b.vertices.size(), 3u + 3u * 6u);
  EXPECT_EQ(b.skipped_text, 1u);
  for (size_t i = 0; i < 3; ++i) EXPECT_FLOAT_EQ(b.vertices[i].u, 1.0f);  // inside: covered
  // The rim's outer vertices lie half a pixel outside the edge and are uncovered.
  const GlVertex& outer = b.vertices[3 + 2];
  EXPECT_FLOAT_EQ(outer.u, 0.0f);
  EXPECT_NEAR(outer.y, 9.5, 1e-5) << "the top edge y = 10 moved half a pixel outwards";
}

TEST(GlBatch, ClipsBecomeScissoredRangesIntersectedWithTheEnclosingClip) {
  DrawList l = page(100, 100);
  const auto dot = [&](double x) {
    CircleShape c;
    c.center = {x, 50};
    c.radius = 2;
    c.fill = Color::rgb(0);
    l.add(c);
  };
  dot(5);
  l.add(PushClip{{10, 10, 50, 50}});
  dot(20);
  l.add(PushClip{{40, 0, 100, 100}});
  dot(45);
  l.add(PopClip{});
  l.add(PopClip{});
  dot(90);
  GlBatch b;
  build_gl_batch(l, 1.0, &b);
  ASSERT_EQ(b.ranges.size(), 4u);
  EXPECT_FALSE(b.ranges[0].clipped);
  EXPECT_TRUE(b.ranges[1].clipped);
  EXPECT_EQ(b.ranges[1].clip_width, 50);
  EXPECT_TRUE(b.ranges[2].clipped);
  EXPECT_EQ(b.ranges[2].clip_x, 40);
  EXPECT_EQ(b.ranges[2].clip_width, 20);  // 40..60
  EXPECT_EQ(b.ranges[2].clip_height, 50);
  EXPECT_FALSE(b.ranges[3].clipped);
  for (const GlDrawRange& r : b.ranges) EXPECT_EQ(r.count, 6u);
}

TEST(GlBatch, AnOutlinedFillNeedsNoRim) {
  DrawList l = page(50, 50);
  PathShape tri;
  tri.points = {{10, 10}, {40, 10}, {25, 40}};
  tri.closed = true;
  tri.fill = Color::rgb(0x009E73);
  tri.stroke = solid_stroke(Color::rgb(0x1A1A1A), 1.0, true);
  l.add(tri);
  GlBatch b;
  build_gl_batch(l, 1.0, &b);
  // The fan on the outline itself, then three round-capped segments over its edge.
  ASSERT_EQ(b.vertices.size(), 3u + 3u * 6u);
  EXPECT_FLOAT_EQ(b.vertices[0].x, 10.0f);
  EXPECT_FLOAT_EQ(b.vertices[0].y, 10.0f);
  EXPECT_EQ(b.vertices[3].kind, static_cast<float>(GlShapeKind::kRoundSegment));
}

}  // namespace
}  // namespace loopscope
