#pragma once
// A draw list as one vertex buffer for the GL rasterizer (render/gl/gl_rasterizer.h): every
// stroke segment, disc, ring and rectangle becomes a quad whose fragment shader computes
// the pixel's coverage from its distance to the exact shape (anti-aliasing without
// multisampling, whose resolve is slow on llvmpipe: docs/rendering.md); convex fills become
// triangles with a one-pixel feathered rim. Built on the CPU with no GL, so it is tested
// without a context.
//
// What GL draws differently from Cairo, all invisible for the network scenes:
//  - Text is not drawn (the frame renderer draws it with Cairo over the GL image).
//  - A trail at city zoom (pieces under a pixel) is one strip with its colour interpolated
//    along it, not its pieces one by one (gl_trail_strip.h).
//  - A polyline is drawn segment by segment: round caps make round joins exactly, butt
//    caps leave a notch on the outside of a corner (Cairo mitres it), and a translucent
//    stroke is blended twice where segments meet.
//  - Fills are triangle fans: convex polygons only. `snap` is ignored. A fill without an
//    outline to hide its edge is feathered: a one-pixel rim round the fan, or, for a
//    triangle with no outline at all (a vehicle's arrow at city zoom), one larger triangle
//    whose pixels measure their distance to its edges (3 vertices instead of 21).
//  - Clip rectangles are rounded to whole pixels (a scissor).

#include <cstddef>
#include <cstdint>
#include <vector>

#include "render/draw/draw_list.h"

namespace loopscope {

// How the fragment shader computes coverage. Every kind but kFill carries the pixel's
// position in the shape's own frame (u, v), which is linear in the pixel position, so it
// is interpolated exactly and the shader only measures a distance.
enum class GlShapeKind : uint8_t {
  kFill = 0,          // coverage interpolated from the vertices (in u)
  kButtSegment = 1,   // (u, v): along and across the segment from its start; length `a`,
                      // half width `b`; optional dashes
  kRoundSegment = 2,  // the same with round caps (a capsule)
  kCircle = 3,        // (u, v): from the centre; radius `a`; a ring of half width `b`, or a
                      // filled disc when b is 0
  kStrip = 4,         // v: across a trail's strip (gl_trail_strip.h) from its middle; half
                      // width `b`; the colour interpolated between the vertices
  kTriangle = 5,      // a feathered triangle as one triangle reaching beyond it: (u, v,
                      // dash_on) the signed distances outside its three edges
};

struct GlVertex {
  float x = 0, y = 0;                    // device pixels, y downwards
  float u = 0, v = 0;                    // see GlShapeKind
  float a = 0, b = 0;                    // see GlShapeKind
  float dash_on = 0, dash_off = 0;       // pixels; dash_on 0: solid
  float dash_offset = 0;                 // length of the path before this segment
  float kind = 0;                        // a GlShapeKind
  uint8_t r = 0, g = 0, bl = 0, al = 0;  // straight alpha
};

// A run of vertices drawn under one clip.
struct GlDrawRange {
  size_t first = 0, count = 0;
  bool clipped = false;
  bool dashed = false;  // some vertex has dashes (the shader without them is cheaper)
  int clip_x = 0, clip_y = 0, clip_width = 0, clip_height = 0;  // pixels, y downwards
};

struct GlBatch {
  int width = 0, height = 0;  // pixels
  Color background;
  std::vector<GlVertex> vertices;  // triangles
  std::vector<GlDrawRange> ranges;
  size_t skipped_text = 0;  // text shapes left for Cairo
};

struct GlBatchOptions {
  // Runs of chained, opaque, round-capped pieces under kStripPieceMaxPx long (trails at
  // city zoom) as one strip each (gl_trail_strip.h); false: every piece on its own.
  bool trail_strips = true;
};

// Fills *out from `list` at `scale` pixels a point (the image is round(width * scale) x
// round(height * scale) pixels, as CairoCanvas makes it). Reuses out's buffers.
void build_gl_batch(const DrawList& list, double scale, GlBatch* out,
                    const GlBatchOptions& options = GlBatchOptions());

}  // namespace loopscope
