#include "render/gl/gl_trail_strip.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace loopscope {

namespace {

// The colour at `s` along the run of `p` (its points, each piece k from p[k] to p[k + 1]):
// linear between the pieces' middles, each piece's own colour at its middle, the end
// pieces' beyond them. *j is where the last search ended (s only grows from call to call).
void colour_at(double s, const std::vector<StripPoint>& p, const std::vector<Color>& colors,
               size_t* j, StripPoint* out) {
  const size_t m = colors.size();
  const auto middle = [&p](size_t k) { return 0.5 * (p[k].along + p[k + 1].along); };
  while (*j + 1 < m && middle(*j + 1) <= s) ++*j;
  const Color c0 = colors[*j];
  out->r = c0.r;
  out->g = c0.g;
  out->b = c0.b;
  if (*j + 1 >= m || s <= middle(*j)) return;
  const Color c1 = colors[*j + 1];
  const double f = (s - middle(*j)) / (middle(*j + 1) - middle(*j));
  out->r += f * (c1.r - out->r);
  out->g += f * (c1.g - out->g);
  out->b += f * (c1.b - out->b);
}

// Whether every point strictly between a and c lies within the tolerances of the segment
// from a to c.
bool segment_fits(const std::vector<StripPoint>& p, size_t a, size_t c, double tolerance_px,
                  double colour_tolerance) {
  const StripPoint& A = p[a];
  const StripPoint& B = p[c];
  const double dx = B.x - A.x, dy = B.y - A.y;
  const double length2 = dx * dx + dy * dy;
  for (size_t i = a + 1; i < c; ++i) {
    const StripPoint& q = p[i];
    const double t =
        length2 > 0 ? std::clamp(((q.x - A.x) * dx + (q.y - A.y) * dy) / length2, 0.0, 1.0) : 0.0;
    const double ex = q.x - (A.x + t * dx), ey = q.y - (A.y + t * dy);
    if (ex * ex + ey * ey > tolerance_px * tolerance_px) return false;
    if (std::abs(q.r - (A.r + t * (B.r - A.r))) > colour_tolerance ||
        std::abs(q.g - (A.g + t * (B.g - A.g))) > colour_tolerance ||
        std::abs(q.b - (A.b + t * (B.b - A.b))) > colour_tolerance) {
      return false;
    }
  }
  return true;
}

}  // namespace

void trail_strip_points(const std::vector<Point>& points, const std::vector<Color>& colors,
                        double half_width, std::vector<StripPoint>* out) {
  const size_t m = colors.size();
  std::vector<StripPoint>& p = *out;
  p.resize(m + 1);
  for (size_t k = 0; k <= m; ++k) {
    p[k] = StripPoint{points[k].x, points[k].y, 0, 0, 0, 0};
    if (k > 0) {
      p[k].along = p[k - 1].along + std::hypot(p[k].x - p[k - 1].x, p[k].y - p[k - 1].y);
    }
  }
  // Colours first (the pieces' middles need every point), then the repeats out.
  size_t j = 0;
  for (size_t k = 0; k <= m; ++k) {
    colour_at(std::min(p[k].along + half_width, p[m].along), p, colors, &j, &p[k]);
  }
  size_t kept = 0;
  for (size_t k = 0; k <= m; ++k) {
    if (kept > 0 && p[kept - 1].x == p[k].x && p[kept - 1].y == p[k].y) {
      p[kept - 1] = p[k];  // a point again: the newer colour
      continue;
    }
    p[kept++] = p[k];
  }
  p.resize(kept);
}

void simplify_strip(const std::vector<StripPoint>& points, double tolerance_px,
                    double colour_tolerance, std::vector<StripPoint>* out) {
  out->clear();
  if (points.empty()) return;
  out->push_back(points[0]);
  size_t a = 0;
  while (a + 1 < points.size()) {
    size_t b = a + 1;  // the segment a-b always fits: nothing lies between
    while (b + 1 < points.size() &&
           segment_fits(points, a, b + 1, tolerance_px, colour_tolerance)) {
      ++b;
    }
    out->push_back(points[b]);
    a = b;
  }
}

}  // namespace loopscope
