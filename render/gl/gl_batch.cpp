#include "render/gl/gl_batch.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "render/gl/gl_trail_strip.h"

namespace loopscope {

namespace {

// Quads reach this far (pixels) beyond a shape: the box filter of the shader reaches half
// a pixel, and the rest is slack for rounding. Every pixel of the quad is shaded, so the
// fringe is kept small: thin strokes are mostly fringe.
constexpr double kFringe = 0.6;
// A trail's strip turns at a mitre (its quads meeting on the bisector) by at most this much:
// the mitre's corner then lies within 4% of the half width of the round join's. It turns
// by more at a round join: the strip ends there and a disc covers the corner.
const double kCosMaxMitreTurn = std::cos(std::numbers::pi / 6.0);

// A piece a strip may take: opaque (so overlapping pieces show only the newest) and under
// kStripPieceMaxPx long at `scale`.
bool strip_piece(Point a, Point b, Color color, double scale) {
  const double dx = (b.x - a.x) * scale, dy = (b.y - a.y) * scale;
  return color.a == 255 && dx * dx + dy * dy < kStripPieceMaxPx * kStripPieceMaxPx;
}

class BatchBuilder {
 public:
  BatchBuilder(GlBatch* out, double scale) : out_(out), scale_(scale) {}

  void stroke_path(const PathShape& p);
  // feather: a one-pixel soft edge; one_triangle: for a triangle, as one kTriangle.
  void fill_convex(const std::vector<Point>& points, Color color, bool feather, bool one_triangle);
  void rect(const RectShape& r);
  void circle(const CircleShape& c);
  // commands[first, last): a run of trail pieces (strip_run_end), as one strip.
  void trail_run(const std::vector<DrawCommand>& commands, size_t first, size_t last);
  // A trail as one shape: its runs of short pieces as strips (if `strips`), the other
  // pieces one by one.
  void trail(const TrailShape& t, bool strips);
  void push_clip(const Rect& rect);
  void pop_clip();
  void finish_range();

 private:
  struct Px {
    double x, y;
  };
  Px px(Point p) const { return {p.x * scale_, p.y * scale_}; }
  // The unit normal of the edge from u to w on the side `outward` (+1 or -1: which way the
  // outline turns) names; none for an edge of no length.
  static Px outward_normal(Px u, Px w, double outward) {
    const double dx = w.x - u.x, dy = w.y - u.y;
    const double len = std::hypot(dx, dy);
    return len > 0 ? Px{outward * dy / len, -outward * dx / len} : Px{0, 0};
  }
  // A feathered triangle (fill_convex's) as one kTriangle; false, drawing nothing, for a
  // sliver whose corners would reach too far.
  bool feathered_triangle(const Px p[3], double outward, Color color);
  void segment(Px a, Px b, double half_width, bool round, Color color, double dash_on,
               double dash_off, double dash_offset);
  void circle_quad(Px c, double radius, double ring_half_width, Color color);
  void trail_strip(const std::vector<StripPoint>& p, double half_width);
  void strip_quad(const StripPoint& a, Px a_offset, const StripPoint& b, Px b_offset,
                  double half_width);
  void strip_cap(const StripPoint& end, Px normal, Px outwards, double half_width);
  // run_points_ (pixels) and run_colors_ (a colour a piece) as one strip.
  void strip_of_run(double half_width);
  // Corners with their (u, v) in the shape's frame.
  void quad(const Px corners[4], const Px local[4], const GlVertex& shared);
  void vertex(Px at, const GlVertex& shared, float coverage);

  struct Clip {
    int x0, y0, x1, y1;
  };
  GlBatch* out_;
  double scale_;
  std::vector<Clip> clips_;
  // A trail run's buffers, reused from run to run.
  std::vector<Point> run_points_;
  std::vector<Color> run_colors_;
  std::vector<StripPoint> strip_, kept_;
  std::vector<Px> normal_;
  std::vector<double> length_;
};

void BatchBuilder::vertex(Px at, const GlVertex& shared, float coverage) {
  GlVertex v = shared;
  v.x = static_cast<float>(at.x);
  v.y = static_cast<float>(at.y);
  v.u = coverage;
  out_->vertices.push_back(v);
}

void BatchBuilder::quad(const Px c[4], const Px local[4], const GlVertex& shared) {
  // Corners in order round the quad: two triangles 0-1-2 and 0-2-3.
  for (int k : {0, 1, 2, 0, 2, 3}) {
    GlVertex v = shared;
    v.x = static_cast<float>(c[k].x);
    v.y = static_cast<float>(c[k].y);
    v.u = static_cast<float>(local[k].x);
    v.v = static_cast<float>(local[k].y);
    out_->vertices.push_back(v);
  }
}

GlVertex shape_vertex(GlShapeKind kind, Color color) {
  GlVertex v;
  v.kind = static_cast<float>(kind);
  v.r = color.r;
  v.g = color.g;
  v.bl = color.b;
  v.al = color.a;
  return v;
}

void BatchBuilder::segment(Px a, Px b, double half_width, bool round, Color color, double dash_on,
                           double dash_off, double dash_offset) {
  GlVertex v = shape_vertex(round ? GlShapeKind::kRoundSegment : GlShapeKind::kButtSegment, color);
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len = std::hypot(dx, dy);
  v.a = static_cast<float>(len);
  v.b = static_cast<float>(half_width);
  v.dash_on = static_cast<float>(dash_on);
  v.dash_off = static_cast<float>(dash_off);
  v.dash_offset = static_cast<float>(dash_offset);
  if (v.dash_on > 0) out_->ranges.back().dashed = true;
  const double ux = len > 0 ? dx / len : 1.0, uy = len > 0 ? dy / len : 0.0;
  // Butt caps end at the segment's ends: only the filter's half pixel lies beyond them.
  const double e_along = (round ? half_width : 0.0) + kFringe;
  const double e_across = half_width + kFringe;
  const Px along{ux * e_along, uy * e_along}, across{-uy * e_across, ux * e_across};
  const Px corners[4] = {{a.x - along.x - across.x, a.y - along.y - across.y},
                         {b.x + along.x - across.x, b.y + along.y - across.y},
                         {b.x + along.x + across.x, b.y + along.y + across.y},
                         {a.x - along.x + across.x, a.y - along.y + across.y}};
  const Px local[4] = {{-e_along, -e_across},
                       {len + e_along, -e_across},
                       {len + e_along, e_across},
                       {-e_along, e_across}};
  quad(corners, local, v);
}

void BatchBuilder::circle_quad(Px c, double radius, double ring_half_width, Color color) {
  GlVertex v = shape_vertex(GlShapeKind::kCircle, color);
  v.a = static_cast<float>(radius);
  v.b = static_cast<float>(ring_half_width);
  const double e = radius + ring_half_width + kFringe;
  const Px corners[4] = {
      {c.x - e, c.y - e}, {c.x + e, c.y - e}, {c.x + e, c.y + e}, {c.x - e, c.y + e}};
  const Px local[4] = {{-e, -e}, {e, -e}, {e, e}, {-e, e}};
  quad(corners, local, v);
}

void BatchBuilder::stroke_path(const PathShape& p) {
  const Stroke& s = p.stroke;
  if (!s.color.visible() || s.width <= 0.0 || p.points.empty()) return;
  // One on/off pair: the patterns the scenes use. Longer patterns use their first pair.
  double on = 0.0, off = 0.0;
  if (s.dash.size() >= 2 && s.dash[0] > 0.0 && s.dash[1] > 0.0) {
    on = s.dash[0] * scale_;
    off = s.dash[1] * scale_;
  }
  const double half_width = 0.5 * s.width * scale_;
  const size_t n = p.points.size();
  if (n == 1) {
    if (s.round_caps) segment(px(p.points[0]), px(p.points[0]), half_width, true, s.color, 0, 0, 0);
    return;
  }
  const size_t segments = p.closed ? n : n - 1;
  double along = 0.0;
  for (size_t i = 0; i < segments; ++i) {
    const Px a = px(p.points[i]);
    const Px b = px(p.points[(i + 1) % n]);
    segment(a, b, half_width, s.round_caps, s.color, on, off, along);
    along += std::hypot(b.x - a.x, b.y - a.y);
  }
}

void BatchBuilder::fill_convex(const std::vector<Point>& points, Color color, bool feather,
                               bool one_triangle) {
  const size_t n = points.size();
  if (n < 3 || !color.visible()) return;
  std::vector<Px> p(n);
  for (size_t i = 0; i < n; ++i) p[i] = px(points[i]);
  double area2 = 0.0;  // twice the signed area: its sign says which way the outline turns
  for (size_t i = 0; i < n; ++i) {
    const Px& u = p[i];
    const Px& w = p[(i + 1) % n];
    area2 += u.x * w.y - w.x * u.y;
  }
  if (area2 == 0.0) return;
  const double outward = area2 > 0 ? 1.0 : -1.0;
  if (feather && one_triangle && n == 3 && feathered_triangle(p.data(), outward, color)) return;
  // Per vertex: the average of its two edges' outward normals, scaled so the rim is half a
  // pixel wide along both edges (as Dear ImGui feathers its fills).
  std::vector<Px> inner(n), outer(n);
  for (size_t i = 0; i < n; ++i) {
    const Px& prev = p[(i + n - 1) % n];
    const Px& cur = p[i];
    const Px& next = p[(i + 1) % n];
    const Px n0 = outward_normal(prev, cur, outward), n1 = outward_normal(cur, next, outward);
    Px m{0.5 * (n0.x + n1.x), 0.5 * (n0.y + n1.y)};
    const double len2 = m.x * m.x + m.y * m.y;
    const double k = len2 > 1e-6 ? std::min(1.0 / len2, 16.0) : 0.0;
    m = {m.x * k * 0.5, m.y * k * 0.5};
    inner[i] = {cur.x - m.x, cur.y - m.y};
    outer[i] = {cur.x + m.x, cur.y + m.y};
  }
  const GlVertex v = shape_vertex(GlShapeKind::kFill, color);
  // Without the rim, the fan covers the outline itself (a stroke will hide its edge).
  const std::vector<Px>& fan = feather ? inner : p;
  for (size_t i = 1; i + 1 < n; ++i) {
    vertex(fan[0], v, 1.0f);
    vertex(fan[i], v, 1.0f);
    vertex(fan[i + 1], v, 1.0f);
  }
  if (!feather) return;
  for (size_t i = 0; i < n; ++i) {
    const size_t j = (i + 1) % n;
    vertex(inner[i], v, 1.0f);
    vertex(inner[j], v, 1.0f);
    vertex(outer[j], v, 0.0f);
    vertex(inner[i], v, 1.0f);
    vertex(outer[j], v, 0.0f);
    vertex(outer[i], v, 0.0f);
  }
}

bool BatchBuilder::feathered_triangle(const Px p[3], double outward, Color color) {
  // Edge i runs from p[i] to p[i + 1]; its outward normal, and the corners of the triangle
  // whose edges lie kFringe further out: where the two offset edges at a corner meet.
  Px normal[3];
  for (int i = 0; i < 3; ++i) {
    normal[i] = outward_normal(p[i], p[(i + 1) % 3], outward);
    if (normal[i].x == 0 && normal[i].y == 0) return false;
  }
  Px corner[3];
  for (int i = 0; i < 3; ++i) {
    const Px& a = normal[(i + 2) % 3];  // the edge into corner i
    const Px& b = normal[i];            // the edge out of it
    const double d = 1.0 + a.x * b.x + a.y * b.y;
    // A corner sharper than about 14 degrees would reach over 8 fringes out.
    if (d < 1.0 / 32.0) return false;
    corner[i] = {p[i].x + kFringe * (a.x + b.x) / d, p[i].y + kFringe * (a.y + b.y) / d};
  }
  GlVertex v = shape_vertex(GlShapeKind::kTriangle, color);
  for (const Px& c : corner) {
    float distance[3];
    for (int k = 0; k < 3; ++k) {
      distance[k] = static_cast<float>(normal[k].x * (c.x - p[k].x) + normal[k].y * (c.y - p[k].y));
    }
    v.x = static_cast<float>(c.x);
    v.y = static_cast<float>(c.y);
    v.u = distance[0];
    v.v = distance[1];
    v.dash_on = distance[2];
    out_->vertices.push_back(v);
  }
  return true;
}

void BatchBuilder::rect(const RectShape& r) {
  const Px a = px({r.rect.x, r.rect.y});
  const Px b = px({r.rect.right(), r.rect.bottom()});
  if (r.fill.visible() && b.x > a.x && b.y > a.y) {
    // A butt-capped segment along the middle is the rectangle, with exact coverage.
    const double cy = 0.5 * (a.y + b.y);
    segment({a.x, cy}, {b.x, cy}, 0.5 * (b.y - a.y), false, r.fill, 0, 0, 0);
  }
  if (r.stroke.color.visible() && r.stroke.width > 0.0) {
    const double hw = 0.5 * r.stroke.width * scale_;
    // Each side extended by the half width: square corners, as Cairo's mitres.
    segment({a.x - hw, a.y}, {b.x + hw, a.y}, hw, false, r.stroke.color, 0, 0, 0);
    segment({a.x - hw, b.y}, {b.x + hw, b.y}, hw, false, r.stroke.color, 0, 0, 0);
    segment({a.x, a.y + hw}, {a.x, b.y - hw}, hw, false, r.stroke.color, 0, 0, 0);
    segment({b.x, a.y + hw}, {b.x, b.y - hw}, hw, false, r.stroke.color, 0, 0, 0);
  }
}

void BatchBuilder::circle(const CircleShape& c) {
  const Px centre = px(c.center);
  const double radius = c.radius * scale_;
  if (c.fill.visible()) circle_quad(centre, radius, 0.0, c.fill);
  if (c.stroke.color.visible() && c.stroke.width > 0.0) {
    circle_quad(centre, radius, 0.5 * c.stroke.width * scale_, c.stroke.color);
  }
}

Color strip_colour(const StripPoint& p) {
  const auto channel = [](double v) {
    return static_cast<uint8_t>(std::lround(std::clamp(v, 0.0, 255.0)));
  };
  return Color{channel(p.r), channel(p.g), channel(p.b), 255};
}

// One quad of a strip, from a to b; the offsets reach from a and b to the quad's left
// corners (right: the opposite) at a distance of one across the segment.
void BatchBuilder::strip_quad(const StripPoint& a, Px a_offset, const StripPoint& b, Px b_offset,
                              double half_width) {
  const double e = half_width + kFringe;
  GlVertex va = shape_vertex(GlShapeKind::kStrip, strip_colour(a));
  GlVertex vb = shape_vertex(GlShapeKind::kStrip, strip_colour(b));
  va.b = vb.b = static_cast<float>(half_width);
  const auto corner = [&](const StripPoint& p, Px offset, double side, GlVertex v) {
    v.x = static_cast<float>(p.x + side * e * offset.x);
    v.y = static_cast<float>(p.y + side * e * offset.y);
    v.v = static_cast<float>(side * e);
    out_->vertices.push_back(v);
  };
  corner(a, a_offset, 1, va);
  corner(b, b_offset, 1, vb);
  corner(b, b_offset, -1, vb);
  corner(a, a_offset, 1, va);
  corner(b, b_offset, -1, vb);
  corner(a, a_offset, -1, va);
}

// The round cap at a strip's end: the half of a disc beyond it, a quad whose inner edge is
// the strip's end edge, corner for corner (so no pixel of the two is drawn twice).
void BatchBuilder::strip_cap(const StripPoint& end, Px normal, Px outwards, double half_width) {
  GlVertex v = shape_vertex(GlShapeKind::kCircle, strip_colour(end));
  v.a = static_cast<float>(half_width);
  const double e = half_width + kFringe;
  const auto corner = [&](double side, double out) {
    GlVertex c = v;
    c.x = static_cast<float>(end.x + side * e * normal.x + out * e * outwards.x);
    c.y = static_cast<float>(end.y + side * e * normal.y + out * e * outwards.y);
    c.u = static_cast<float>(side * e * normal.x + out * e * outwards.x);
    c.v = static_cast<float>(side * e * normal.y + out * e * outwards.y);
    out_->vertices.push_back(c);
  };
  corner(1, 0);
  corner(1, 1);
  corner(-1, 1);
  corner(1, 0);
  corner(-1, 1);
  corner(-1, 0);
}

void BatchBuilder::trail_strip(const std::vector<StripPoint>& p, double half_width) {
  const size_t n = p.size();
  const auto disc_at = [&](const StripPoint& q) {
    circle_quad({q.x, q.y}, half_width, 0.0, strip_colour(q));
  };
  if (n < 2) {
    disc_at(p[0]);
    return;
  }
  std::vector<Px>& normal = normal_;
  std::vector<double>& length = length_;
  normal.resize(n - 1);
  length.resize(n - 1);
  for (size_t k = 0; k + 1 < n; ++k) {
    const double dx = p[k + 1].x - p[k].x, dy = p[k + 1].y - p[k].y;
    length[k] = std::hypot(dx, dy);
    normal[k] = length[k] > 0 ? Px{-dy / length[k], dx / length[k]} : Px{0, 0};
  }
  // Point k (between segments k - 1 and k) is a mitre when the turn is small and both
  // segments are long enough for the mitre's inner corner to stay within them (its
  // corners lie e * tan(turn / 2) along from the point).
  const double e = half_width + kFringe;
  const auto mitred = [&](size_t k) {
    if (k == 0 || k + 1 >= n || length[k - 1] <= 0 || length[k] <= 0) return false;
    const Px& a = normal[k - 1];
    const Px& b = normal[k];
    const double cos_turn = a.x * b.x + a.y * b.y;
    const double tan_half_turn = std::abs(a.x * b.y - a.y * b.x) / (1.0 + cos_turn);
    return cos_turn >= kCosMaxMitreTurn && std::min(length[k - 1], length[k]) >= e * tan_half_turn;
  };
  const auto mitre = [&](size_t k) {  // reaches one across both segments
    const Px& a = normal[k - 1];
    const Px& b = normal[k];
    const double d = 1.0 + a.x * b.x + a.y * b.y;
    return Px{(a.x + b.x) / d, (a.y + b.y) / d};
  };
  // The caps: half discs beyond the end segments, or whole discs where those have no length.
  if (length[0] > 0) {
    strip_cap(p[0], normal[0], {-normal[0].y, normal[0].x}, half_width);
  } else {
    disc_at(p[0]);
  }
  for (size_t k = 0; k + 1 < n; ++k) {
    if (length[k] > 0) {
      strip_quad(p[k], mitred(k) ? mitre(k) : normal[k], p[k + 1],
                 mitred(k + 1) ? mitre(k + 1) : normal[k], half_width);
    }
    if (k + 2 < n && !mitred(k + 1)) disc_at(p[k + 1]);  // a round join
  }
  if (length[n - 2] > 0) {
    strip_cap(p[n - 1], normal[n - 2], {normal[n - 2].y, -normal[n - 2].x}, half_width);
  } else {
    disc_at(p[n - 1]);
  }
}

void BatchBuilder::trail_run(const std::vector<DrawCommand>& commands, size_t first, size_t last) {
  run_points_.clear();
  run_colors_.clear();
  for (size_t i = first; i < last; ++i) {
    const PathShape& piece = std::get<PathShape>(commands[i]);
    if (i == first) run_points_.push_back({piece.points[0].x * scale_, piece.points[0].y * scale_});
    run_points_.push_back({piece.points[1].x * scale_, piece.points[1].y * scale_});
    run_colors_.push_back(piece.stroke.color);
  }
  const PathShape& head = std::get<PathShape>(commands[first]);
  strip_of_run(0.5 * head.stroke.width * scale_);
}

void BatchBuilder::strip_of_run(double half_width) {
  trail_strip_points(run_points_, run_colors_, half_width, &strip_);
  simplify_strip(strip_, kStripTolerancePx, kStripColourTolerance, &kept_);
  trail_strip(kept_, half_width);
}

void BatchBuilder::trail(const TrailShape& t, bool strips) {
  if (t.width <= 0.0 || t.points.size() < 2) return;
  const size_t pieces = std::min(t.colors.size(), t.points.size() - 1);
  const double half_width = 0.5 * t.width * scale_;
  // As trail_piece and strip_run_end take a trail drawn as pieces: runs of two or more
  // strip pieces are strips, any other piece a round-capped line.
  const auto short_piece = [&](size_t k) {
    return strips && strip_piece(t.points[k], t.points[k + 1], t.colors[k], scale_);
  };
  size_t k = 0;
  while (k < pieces) {
    size_t end = k;
    while (end < pieces && short_piece(end)) ++end;
    if (end >= k + 2) {
      run_points_.clear();
      run_colors_.clear();
      for (size_t i = k; i <= end; ++i) {
        run_points_.push_back({t.points[i].x * scale_, t.points[i].y * scale_});
      }
      run_colors_.assign(t.colors.begin() + static_cast<std::ptrdiff_t>(k),
                         t.colors.begin() + static_cast<std::ptrdiff_t>(end));
      strip_of_run(half_width);
      k = end;
      continue;
    }
    if (t.colors[k].visible()) {
      segment(px(t.points[k]), px(t.points[k + 1]), half_width, true, t.colors[k], 0, 0, 0);
    }
    ++k;
  }
}

void BatchBuilder::finish_range() {
  GlDrawRange& last = out_->ranges.back();
  last.count = out_->vertices.size() - last.first;
}

void BatchBuilder::push_clip(const Rect& rect) {
  finish_range();
  Clip c{static_cast<int>(std::floor(rect.x * scale_ + 0.5)),
         static_cast<int>(std::floor(rect.y * scale_ + 0.5)),
         static_cast<int>(std::floor(rect.right() * scale_ + 0.5)),
         static_cast<int>(std::floor(rect.bottom() * scale_ + 0.5))};
  if (!clips_.empty()) {  // intersected with the enclosing clip
    const Clip& e = clips_.back();
    c = {std::max(c.x0, e.x0), std::max(c.y0, e.y0), std::min(c.x1, e.x1), std::min(c.y1, e.y1)};
  }
  clips_.push_back(c);
  GlDrawRange range;
  range.first = out_->vertices.size();
  range.clipped = true;
  range.clip_x = c.x0;
  range.clip_y = c.y0;
  range.clip_width = std::max(0, c.x1 - c.x0);
  range.clip_height = std::max(0, c.y1 - c.y0);
  out_->ranges.push_back(range);
}

void BatchBuilder::pop_clip() {
  if (clips_.empty()) return;
  finish_range();
  clips_.pop_back();
  GlDrawRange range;
  range.first = out_->vertices.size();
  if (!clips_.empty()) {
    const Clip& c = clips_.back();
    range.clipped = true;
    range.clip_x = c.x0;
    range.clip_y = c.y0;
    range.clip_width = std::max(0, c.x1 - c.x0);
    range.clip_height = std::max(0, c.y1 - c.y0);
  }
  out_->ranges.push_back(range);
}

// A piece of a trail (render/scene/scene_draw_list.cpp append_trail): one opaque,
// solid, round-capped line under kStripPieceMaxPx long.
const PathShape* trail_piece(const DrawCommand& command, double scale) {
  const auto* p = std::get_if<PathShape>(&command);
  if (!p || p->points.size() != 2 || p->closed || p->fill.visible()) return nullptr;
  const Stroke& s = p->stroke;
  if (!s.round_caps || !s.dash.empty() || s.width <= 0.0) return nullptr;
  return strip_piece(p->points[0], p->points[1], s.color, scale) ? p : nullptr;
}

// The end of the run of trail pieces from commands[first]: each starting where the one
// before ends, all of one width. first + 1 or less: no run.
size_t strip_run_end(const std::vector<DrawCommand>& commands, size_t first, double scale) {
  const PathShape* prev = trail_piece(commands[first], scale);
  if (!prev) return first;
  size_t end = first + 1;
  for (; end < commands.size(); ++end) {
    const PathShape* p = trail_piece(commands[end], scale);
    if (!p || p->points[0] != prev->points[1] || p->stroke.width != prev->stroke.width) break;
    prev = p;
  }
  return end;
}

}  // namespace

void build_gl_batch(const DrawList& list, double scale, GlBatch* out,
                    const GlBatchOptions& options) {
  out->width = std::max(1, static_cast<int>(std::lround(list.width * scale)));
  out->height = std::max(1, static_cast<int>(std::lround(list.height * scale)));
  out->background = list.background;
  out->vertices.clear();
  out->ranges.assign(1, GlDrawRange{});
  out->skipped_text = 0;
  BatchBuilder b(out, scale);
  for (size_t i = 0; i < list.commands.size(); ++i) {
    if (options.trail_strips) {
      const size_t end = strip_run_end(list.commands, i, scale);
      if (end >= i + 2) {
        b.trail_run(list.commands, i, end);
        i = end - 1;
        continue;
      }
    }
    const DrawCommand& command = list.commands[i];
    if (const auto* p = std::get_if<PathShape>(&command)) {
      if (p->closed && p->fill.visible()) {
        // An opaque outline at least a pixel wide hides the fill's edge: no rim needed.
        const bool outlined =
            p->stroke.color.a == 255 && p->stroke.width * scale >= 1.0 && p->stroke.dash.empty();
        // A bare triangle (a vehicle's arrow at city zoom) feathers as one larger triangle;
        // under a thinner outline the rim stays, so the frames drawn before it are the
        // same bytes (the paper's side-by-side video has such arrows).
        const bool bare = !p->stroke.color.visible() || p->stroke.width <= 0.0;
        b.fill_convex(p->points, p->fill, !outlined, bare);
      }
      b.stroke_path(*p);
    } else if (const auto* trail = std::get_if<TrailShape>(&command)) {
      b.trail(*trail, options.trail_strips);
    } else if (const auto* r = std::get_if<RectShape>(&command)) {
      b.rect(*r);
    } else if (const auto* c = std::get_if<CircleShape>(&command)) {
      b.circle(*c);
    } else if (std::holds_alternative<TextShape>(command)) {
      ++out->skipped_text;
    } else if (const auto* clip = std::get_if<PushClip>(&command)) {
      b.push_clip(clip->rect);
    } else if (std::holds_alternative<PopClip>(command)) {
      b.pop_clip();
    }
  }
  b.finish_range();
  std::erase_if(out->ranges, [](const GlDrawRange& r) { return r.count == 0; });
}

}  // namespace loopscope
