// A trail's strip: the colour each point shows, and the simplification that leaves out
// only points within its tolerances of the strip drawn without them.

#include "render/gl/gl_trail_strip.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace loopscope {
namespace {

StripPoint at(double x, double y, double grey = 0.0) { return {x, y, grey, grey, grey, 0.0}; }

std::vector<StripPoint> simplified(const std::vector<StripPoint>& points, double tolerance_px,
                                   double colour_tolerance) {
  std::vector<StripPoint> out;
  simplify_strip(points, tolerance_px, colour_tolerance, &out);
  return out;
}

Color grey(int v) {
  const auto c = static_cast<uint8_t>(v);
  return Color{c, c, c, 255};
}

// Distance from q to the segment a-b, and how far along it (0..1) q's nearest point lies.
double distance_to_segment(const StripPoint& q, const StripPoint& a, const StripPoint& b,
                           double* t) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double l2 = dx * dx + dy * dy;
  *t = l2 > 0 ? std::clamp(((q.x - a.x) * dx + (q.y - a.y) * dy) / l2, 0.0, 1.0) : 0.0;
  return std::hypot(q.x - (a.x + *t * dx), q.y - (a.y + *t * dy));
}

TEST(TrailStripPoints, EachPointShowsTheColourHalfAWidthFurtherOnAndRepeatsAreLeftOut) {
  // Five pieces along x, oldest first: 1 px (grey 0), none (20: a repeated point), then
  // 1 px each (40, 80, 120). Their middles: 0.5, 1, 1.5, 2.5, 3.5.
  const std::vector<Point> points = {{0, 0}, {1, 0}, {1, 0}, {2, 0}, {3, 0}, {4, 0}};
  const std::vector<Color> colors = {grey(0), grey(20), grey(40), grey(80), grey(120)};
  std::vector<StripPoint> p;
  trail_strip_points(points, colors, 1.0, &p);
  ASSERT_EQ(p.size(), 5u) << "the repeated point once";
  for (size_t k = 0; k < p.size(); ++k) {
    EXPECT_EQ(p[k].x, static_cast<double>(k));
    EXPECT_EQ(p[k].along, static_cast<double>(k));
  }
  EXPECT_DOUBLE_EQ(p[0].r, 20.0) << "1 px on: the middle of the piece there";
  EXPECT_DOUBLE_EQ(p[1].r, 60.0) << "2 px on: between 40 and 80";
  EXPECT_DOUBLE_EQ(p[2].r, 100.0) << "3 px on: between 80 and 120";
  EXPECT_DOUBLE_EQ(p[3].r, 120.0) << "past the last middle: the last piece's";
  EXPECT_DOUBLE_EQ(p[4].r, 120.0) << "the end: the last piece's";
  EXPECT_DOUBLE_EQ(p[4].g, p[4].r);
}

TEST(SimplifyStrip, AStraightEvenlyFadingRunIsItsTwoEnds) {
  std::vector<StripPoint> run;
  for (int k = 0; k <= 16; ++k) run.push_back(at(0.3 * k, 0.1 * k, 10.0 * k));
  const std::vector<StripPoint> kept = simplified(run, kStripTolerancePx, kStripColourTolerance);
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_EQ(kept.front(), run.front());
  EXPECT_EQ(kept.back(), run.back());
}

TEST(SimplifyStrip, KeepsACornerFartherThanTheToleranceAndAColourStep) {
  // A point 0.3 px off the line between its neighbours stays; 0.2 px off, it goes.
  const std::vector<StripPoint> far = {at(0, 0), at(1, 0.3), at(2, 0)};
  EXPECT_EQ(simplified(far, 0.25, 2.0).size(), 3u);
  const std::vector<StripPoint> near = {at(0, 0), at(1, 0.2), at(2, 0)};
  EXPECT_EQ(simplified(near, 0.25, 2.0).size(), 2u);
  // On the line but 3 levels from the colour interpolated there: it stays.
  const std::vector<StripPoint> step = {at(0, 0, 100), at(1, 0, 103), at(2, 0, 100)};
  EXPECT_EQ(simplified(step, 0.25, 2.0).size(), 3u);
}

TEST(SimplifyStrip, EveryPointLeftOutLiesWithinTheTolerancesOfTheSegmentDrawnInstead) {
  // A wandering path of sub-pixel steps with a fading colour and a turn back on itself.
  std::vector<StripPoint> run;
  uint32_t seed = 12345;
  const auto noise = [&seed] {
    seed = seed * 1664525u + 1013904223u;
    return static_cast<double>(seed >> 8) / static_cast<double>(1u << 24) - 0.5;
  };
  double x = 0, y = 0;
  for (int k = 0; k < 200; ++k) {
    const double dir = k < 120 ? 1.0 : -1.0;
    x += dir * 0.3 + 0.1 * noise();
    y += 0.15 * noise();
    run.push_back(at(x, y, 1.2 * k + 3.0 * noise()));
  }
  const double tolerance = 0.25, colour_tolerance = 2.0;
  const std::vector<StripPoint> kept = simplified(run, tolerance, colour_tolerance);
  ASSERT_GE(kept.size(), 2u);
  EXPECT_LT(kept.size(), run.size()) << "something was left out";
  EXPECT_EQ(kept.front(), run.front());
  EXPECT_EQ(kept.back(), run.back());
  // Kept points are run's own, in order; each left-out one lies near the kept segment
  // around it, in place and in colour.
  size_t k = 0;
  for (size_t i = 0; i < run.size(); ++i) {
    if (run[i] == kept[k]) {
      ++k;
      continue;
    }
    ASSERT_GT(k, 0u);
    ASSERT_LT(k, kept.size());
    double t = 0;
    EXPECT_LE(distance_to_segment(run[i], kept[k - 1], kept[k], &t), tolerance) << i;
    EXPECT_LE(std::abs(run[i].r - (kept[k - 1].r + t * (kept[k].r - kept[k - 1].r))),
              colour_tolerance)
        << i;
  }
  EXPECT_EQ(k, kept.size()) << "every kept point is one of the run's, in order";
}

}  // namespace
}  // namespace loopscope
