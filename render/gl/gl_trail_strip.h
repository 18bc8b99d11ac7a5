#pragma once
// A trail at city zoom as one strip (docs/rendering.md "Trails at city zoom"). A trail is
// drawn as a run of pieces, each an opaque round-capped line in its own colour, oldest
// first (render/scene/scene_draw_list.cpp). At city zoom the pieces are a fraction of a
// pixel long and a few pixels wide: each piece's caps and anti-aliasing fringe are shaded
// again and again over the same few pixels, and nothing of a single piece can be seen.
// The GL batch (gl_batch.h) draws such a run as what it looks like: one strip along the
// pieces, half a disc at each end (the round caps), the colour interpolated along it, and
// points that change nothing visible left out. Pure geometry, no GL: tested alone.

#include <vector>

#include "render/draw/draw_list.h"

namespace loopscope {

// Pieces at least this long (pixels) are drawn one by one, as before: a run of pieces is
// a strip only where every piece is shorter. Small scenes (the paper's network, the golden
// images) have pieces of several pixels and are drawn exactly as before.
constexpr double kStripPieceMaxPx = 1.0;
// A point is left out of a strip when it lies within this distance (pixels) of the strip
// drawn without it, and its colour within kStripColourTolerance of the colour interpolated
// there: a tenth of a pixel moves an edge pixel's coverage by at most a tenth.
constexpr double kStripTolerancePx = 0.1;
constexpr double kStripColourTolerance = 2.0;  // 0..255, each of R, G, B

struct StripPoint {
  double x = 0.0, y = 0.0;           // pixels
  double r = 0.0, g = 0.0, b = 0.0;  // colour, 0..255
  double along = 0.0;                // pixels along the run from its start
  bool operator==(const StripPoint&) const = default;
};

// The strip of a run of pieces: `points` are the run's m + 1 ends in pixels (piece k runs
// from points[k] to points[k + 1]), `colors` its m pieces' colours, `half_width` the
// stroke's half width in pixels. Where the pieces overlap, the newest drawn shows: a point
// gets the colour of the run half a width further on (along the run, up to its end),
// interpolated between the pieces' middles. Points that repeat the one before are left
// out. Reuses out's buffer. REQUIRES: colors.size() + 1 == points.size(), colors not empty.
void trail_strip_points(const std::vector<Point>& points, const std::vector<Color>& colors,
                        double half_width, std::vector<StripPoint>* out);

// The points of `points` to keep, always the first and the last: a point is left out when
// it lies within `tolerance_px` of the segment between the kept points around it and its
// colour within `colour_tolerance` of that segment's colour there (interpolated along it).
// Reuses out's buffer.
void simplify_strip(const std::vector<StripPoint>& points, double tolerance_px,
                    double colour_tolerance, std::vector<StripPoint>* out);

}  // namespace loopscope
