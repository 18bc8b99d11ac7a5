#include "render/gl/gl_batch.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <utility>
#include <variant>
#include <vector>

namespace loopscope {
namespace {

DrawList page(double w, double h) {
  DrawList l;
  l.width = w;
  l.height = h;
  return l;
}

// A trail as render/scene/scene_draw_list.cpp draws it: `pieces` pieces of `step` points
// along x from (10, 10), each a round-capped line of `width`, lighter from piece to piece.
void add_trail(DrawList* l, int pieces, double step, double width, uint8_t alpha = 255) {
  for (int k = 0; k < pieces; ++k) {
    const auto c = static_cast<uint8_t>(k * 200 / pieces);
    l->add(line_shape({10 + step * k, 10}, {10 + step * (k + 1), 10},
                      solid_stroke(Color{c, 100, 50, alpha}, width, true)));
  }
}

bool same_vertices(const GlBatch& a, const GlBatch& b) {
  return a.vertices.size() == b.vertices.size() &&
         std::memcmp(a.vertices.data(), b.vertices.data(), a.vertices.size() * sizeof(GlVertex)) ==
             0;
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
  PathShape quad;
  quad.points = {{10, 10}, {40, 10}, {45, 30}, {20, 40}};
  quad.closed = true;
  quad.fill = Color::rgb(0x009E73);
  l.add(quad);
  TextShape t;
  t.text = "hello";
  l.add(t);
  GlBatch b;
  build_gl_batch(l, 1.0, &b);
  // Two inner triangles and two rim triangles per edge.
  ASSERT_EQ(b.vertices.size(), 2u * 3u + 4u * 6u);
  EXPECT_EQ(b.skipped_text, 1u);
  for (size_t i = 0; i < 6; ++i) {
    EXPECT_EQ(b.vertices[i].kind, static_cast<float>(GlShapeKind::kFill));
    EXPECT_FLOAT_EQ(b.vertices[i].u, 1.0f);  // inside: covered
  }
  // The rim's outer vertices lie half a pixel outside the edge and are uncovered.
  const GlVertex& outer = b.vertices[6 + 2];
  EXPECT_FLOAT_EQ(outer.u, 0.0f);
  EXPECT_NEAR(outer.y, 9.5, 1e-5) << "the top edge y = 10 moved half a pixel outwards";
}

// The signed distance of (x, y) outside the edge from a to b of a triangle turning `turn`
// (+1: clockwise on the page, as y grows downwards).
double outside(Point a, Point b, double turn, double x, double y) {
  const double dx = b.x - a.x, dy = b.y - a.y, len = std::hypot(dx, dy);
  return turn * (dy * (x - a.x) - dx * (y - a.y)) / len;
}

TEST(GlBatch, AFeatheredTriangleIsOneLargerTriangleWhosePixelsMeasureItsEdges) {
  for (const bool clockwise : {true, false}) {
    DrawList l = page(50, 50);
    PathShape tri;
    tri.points = {{10, 10}, {40, 10}, {25, 40}};
    if (!clockwise) std::swap(tri.points[1], tri.points[2]);
    tri.closed = true;
    tri.fill = Color::rgb(0x009E73);
    l.add(tri);
    GlBatch b;
    build_gl_batch(l, 1.0, &b);
    ASSERT_EQ(b.vertices.size(), 3u) << "one triangle instead of a fan and a rim of 21 vertices";
    const std::vector<Point>& p = tri.points;
    const double turn = clockwise ? 1.0 : -1.0;
    for (size_t i = 0; i < 3; ++i) {
      const GlVertex& v = b.vertices[i];
      EXPECT_EQ(v.kind, static_cast<float>(GlShapeKind::kTriangle));
      EXPECT_EQ(v.r, 0x00);
      EXPECT_EQ(v.g, 0x9E);
      // Its distances outside the three edges, as the pixels there get them interpolated.
      const float d[3] = {v.u, v.v, v.dash_on};
      for (size_t k = 0; k < 3; ++k) {
        EXPECT_NEAR(d[k], outside(p[k], p[(k + 1) % 3], turn, v.x, v.y), 1e-4)
            << "corner " << i << ", edge " << k;
      }
      // Each corner lies 0.6 px (the fringe) outside the two edges that meet there, and
      // inside the third.
      EXPECT_NEAR(d[i], 0.6, 1e-5);
      EXPECT_NEAR(d[(i + 2) % 3], 0.6, 1e-5);
      EXPECT_LT(d[(i + 1) % 3], 0.0);
    }
  }
}

TEST(GlBatch, ASliverTriangleKeepsTheFanAndRim) {
  DrawList l = page(50, 50);
  PathShape sliver;
  sliver.points = {{10, 10}, {45, 11}, {10, 12}};  // 3 degrees at its tip
  sliver.closed = true;
  sliver.fill = Color::rgb(0x009E73);
  l.add(sliver);
  GlBatch b;
  build_gl_batch(l, 1.0, &b);
  ASSERT_EQ(b.vertices.size(), 3u + 3u * 6u) << "its tip would reach far beyond it";
  EXPECT_EQ(b.vertices[0].kind, static_cast<float>(GlShapeKind::kFill));
}

// A trail as one TrailShape and as a PathShape a piece.
struct TrailPair {
  DrawList shape, pieces;
};

TrailPair trail_pair(const std::vector<Point>& points, double width, uint8_t alpha = 255) {
  TrailPair t{page(100, 60), page(100, 60)};
  TrailShape trail;
  trail.points = points;
  trail.width = width;
  for (size_t k = 0; k + 1 < points.size(); ++k) {
    const Color c{static_cast<uint8_t>(20 * k), 100, 50, alpha};
    trail.colors.push_back(c);
    t.pieces.add(line_shape(points[k], points[k + 1], solid_stroke(c, width, true)));
  }
  t.shape.add(trail);
  return t;
}

TEST(GlBatch, ATrailShapeIsBatchedExactlyAsItsPiecesAre) {
  // Pieces under a pixel (strips), over one (one by one), and mixed, turning corners.
  std::vector<Point> fine{{10, 10}}, coarse{{10, 10}}, mixed{{10, 10}};
  for (int k = 0; k < 30; ++k) fine.push_back({fine.back().x + 0.3, 10 + (k > 15 ? 0.2 * k : 0)});
  for (int k = 0; k < 6; ++k) coarse.push_back({coarse.back().x + 7, 10 + 3.0 * (k % 2)});
  for (int k = 0; k < 12; ++k) {
    const double step = k % 5 == 4 ? 6.0 : 0.4;  // a long piece now and then splits the run
    mixed.push_back({mixed.back().x + step, mixed.back().y + 0.1 * k});
  }
  for (const auto& points : {fine, coarse, mixed}) {
    for (const uint8_t alpha : {uint8_t{255}, uint8_t{128}}) {  // translucent: never a strip
      for (const bool strips : {true, false}) {                 // false: every piece on its own
        GlBatchOptions options;
        options.trail_strips = strips;
        const TrailPair t = trail_pair(points, 2.5, alpha);
        GlBatch a, b;
        build_gl_batch(t.shape, 1.5, &a, options);
        build_gl_batch(t.pieces, 1.5, &b, options);
        EXPECT_GT(a.vertices.size(), 0u);
        EXPECT_TRUE(same_vertices(a, b))
            << points.size() << " points, alpha " << int{alpha} << ", strips " << strips << ": "
            << a.vertices.size() << " against " << b.vertices.size();
      }
    }
  }
  // A trail of one point, or of no width, draws nothing.
  GlBatch none;
  build_gl_batch(trail_pair({{5, 5}}, 2.0).shape, 1.0, &none);
  EXPECT_TRUE(none.vertices.empty());
  build_gl_batch(trail_pair(fine, 0.0).shape, 1.0, &none);
  EXPECT_TRUE(none.vertices.empty());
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
  // Under an outline thinner than a pixel the fill keeps its rim (not one feathered
  // triangle: frames drawn before it keep their bytes), then the outline.
  std::get<PathShape>(l.commands[0]).stroke.width = 0.8;
  build_gl_batch(l, 1.0, &b);
  ASSERT_EQ(b.vertices.size(), 3u + 3u * 6u + 3u * 6u);
  EXPECT_EQ(b.vertices[0].kind, static_cast<float>(GlShapeKind::kFill));
  EXPECT_EQ(b.vertices[21].kind, static_cast<float>(GlShapeKind::kRoundSegment));
}

TEST(GlBatch, ATrailOfSubPixelPiecesIsOneStripWithAHalfDiscAtEachEnd) {
  DrawList l = page(100, 50);
  for (int k = 0; k < 16; ++k) {  // 16 pieces of 0.3 px in one colour, along x
    l.add(line_shape({10 + 0.3 * k, 10}, {10 + 0.3 * (k + 1), 10},
                     solid_stroke(Color::rgb(0x0072B2), 6.0, true)));
  }
  GlBatch strip, pieces;
  build_gl_batch(l, 1.0, &strip);
  GlBatchOptions one_by_one;
  one_by_one.trail_strips = false;
  build_gl_batch(l, 1.0, &pieces, one_by_one);
  EXPECT_EQ(pieces.vertices.size(), 16u * 6u);
  // A half disc, one quad along the whole trail (every point between lies on it), a half
  // disc.
  ASSERT_EQ(strip.vertices.size(), 3u * 6u);
  EXPECT_EQ(strip.vertices[0].kind, static_cast<float>(GlShapeKind::kCircle));
  EXPECT_FLOAT_EQ(strip.vertices[0].a, 3.0f) << "the cap: a disc of the half width";
  for (size_t k = 0; k < 6; ++k) {  // its half behind the start, the other's beyond the end
    EXPECT_LE(strip.vertices[k].x, 10.0f);
    EXPECT_GE(strip.vertices[12 + k].x, static_cast<float>(10 + 0.3 * 16));
  }
  const GlVertex& start = strip.vertices[6];
  const GlVertex& end = strip.vertices[7];
  EXPECT_EQ(start.kind, static_cast<float>(GlShapeKind::kStrip));
  EXPECT_FLOAT_EQ(start.b, 3.0f);
  EXPECT_FLOAT_EQ(start.x, 10.0f);
  EXPECT_FLOAT_EQ(end.x, static_cast<float>(10 + 0.3 * 16));
  EXPECT_FLOAT_EQ(std::abs(start.v), 3.0f + 0.6f) << "across: the half width and the fringe";
  EXPECT_EQ(strip.vertices[12].kind, static_cast<float>(GlShapeKind::kCircle));
}

TEST(GlBatch, AFadingStripCarriesItsColourAtEachPoint) {
  DrawList l = page(100, 50);
  add_trail(&l, 16, 0.3, 6.0);  // red from 0 to 187, oldest first
  GlBatch b;
  build_gl_batch(l, 1.0, &b);
  ASSERT_GE(b.vertices.size(), 3u * 6u);
  EXPECT_LT(b.vertices.size(), 16u * 6u / 2);
  EXPECT_LT(b.vertices[0].r, b.vertices[b.vertices.size() - 1].r) << "tail disc paler";
  EXPECT_EQ(b.vertices[b.vertices.size() - 1].r, 187) << "the head: the newest piece's";
  for (size_t q = 1; q + 1 < b.vertices.size() / 6; ++q) {
    const GlVertex& start = b.vertices[6 * q];
    if (start.kind != static_cast<float>(GlShapeKind::kStrip)) continue;
    EXPECT_LE(start.r, b.vertices[6 * q + 1].r) << "the colour runs along each quad";
  }
}

TEST(GlBatch, PiecesOfAPixelOrMoreAreBatchedAsBeforeOneByOne) {
  // The paper's network and the golden frames: trail pieces of several pixels.
  DrawList l = page(100, 50);
  add_trail(&l, 8, 2.0, 3.0);
  add_trail(&l, 8, 1.0, 3.0);  // exactly a pixel: not under it
  GlBatch a, b;
  build_gl_batch(l, 1.0, &a);
  GlBatchOptions one_by_one;
  one_by_one.trail_strips = false;
  build_gl_batch(l, 1.0, &b, one_by_one);
  EXPECT_EQ(a.vertices.size(), 16u * 6u);
  EXPECT_TRUE(same_vertices(a, b));
}

TEST(GlBatch, OnlyOpaqueSolidRoundCappedChainedPiecesOfOneWidthJoinAStrip) {
  GlBatchOptions one_by_one;
  one_by_one.trail_strips = false;
  const auto unchanged = [&](const DrawList& l) {
    GlBatch a, b;
    build_gl_batch(l, 1.0, &a);
    build_gl_batch(l, 1.0, &b, one_by_one);
    return same_vertices(a, b);
  };
  DrawList translucent = page(50, 50);
  add_trail(&translucent, 8, 0.3, 3.0, 128);
  EXPECT_TRUE(unchanged(translucent)) << "translucent pieces blend where they overlap";
  DrawList gaps = page(50, 50);
  for (int k = 0; k < 8; ++k) {
    gaps.add(line_shape({10.0 + k, 10}, {10.5 + k, 10}, solid_stroke(Color::rgb(0), 3.0, true)));
  }
  EXPECT_TRUE(unchanged(gaps)) << "pieces that do not meet";
  DrawList widths = page(50, 50);
  for (int k = 0; k < 8; ++k) {
    widths.add(line_shape({10 + 0.3 * k, 10}, {10 + 0.3 * (k + 1), 10},
                          solid_stroke(Color::rgb(0), 2.0 + k, true)));
  }
  EXPECT_TRUE(unchanged(widths)) << "pieces of different widths";
  DrawList butt = page(50, 50);
  for (int k = 0; k < 8; ++k) {
    butt.add(line_shape({10 + 0.3 * k, 10}, {10 + 0.3 * (k + 1), 10},
                        solid_stroke(Color::rgb(0), 3.0, false)));
  }
  EXPECT_TRUE(unchanged(butt)) << "butt caps";
}

TEST(GlBatch, AStripTurnsAtAMitreWhereItBendsALittleAndAtADiscWhereItTurnsACorner) {
  DrawList l = page(100, 100);
  const Stroke s = solid_stroke(Color::rgb(0x0072B2), 4.0, true);
  // 10 px right in pieces of 0.5 px, then 10 px bending 20 degrees down, then 10 px down.
  Point at{10, 10};
  const auto leg = [&](double dx, double dy) {
    for (int k = 0; k < 20; ++k) {
      const Point next{at.x + dx * 0.5, at.y + dy * 0.5};
      l.add(line_shape(at, next, s));
      at = next;
    }
  };
  leg(1, 0);
  leg(std::cos(0.349), std::sin(0.349));
  leg(0, 1);
  GlBatch b;
  build_gl_batch(l, 1.0, &b);
  // Disc, quad, quad (a mitre between them), disc at the corner, quad, disc.
  ASSERT_EQ(b.vertices.size(), 6u * 6u);
  const GlShapeKind kinds[6] = {GlShapeKind::kCircle, GlShapeKind::kStrip, GlShapeKind::kStrip,
                                GlShapeKind::kCircle, GlShapeKind::kStrip, GlShapeKind::kCircle};
  for (size_t q = 0; q < 6; ++q) EXPECT_EQ(b.vertices[6 * q].kind, static_cast<float>(kinds[q]));
  // The mitre: the first quad's end corners are the second's start corners, exactly.
  EXPECT_EQ(b.vertices[6 + 1].x, b.vertices[12 + 0].x);
  EXPECT_EQ(b.vertices[6 + 1].y, b.vertices[12 + 0].y);
  EXPECT_EQ(b.vertices[6 + 2].x, b.vertices[12 + 5].x);
  EXPECT_EQ(b.vertices[6 + 2].y, b.vertices[12 + 5].y);
}

}  // namespace
}  // namespace loopscope
