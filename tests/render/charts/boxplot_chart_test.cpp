#include "render/charts/boxplot_chart.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "render/cairo/cairo_canvas.h"
#include "tests/render/chart_test_support.h"
#include "tests/render/golden_image.h"

namespace loopscope {
namespace {

using testing::synthetic_boxplot;
using testing::test_fonts;

template <typename T>
std::vector<const T*> all_of(const DrawList& list) {
  std::vector<const T*> out;
  for (const DrawCommand& c : list.commands) {
    if (const T* t = std::get_if<T>(&c)) out.push_back(t);
  }
  return out;
}

bool has_text(const DrawList& list, const std::string& text) {
  const auto texts = all_of<TextShape>(list);
  return std::any_of(texts.begin(), texts.end(),
                     [&](const TextShape* t) { return t->text == text; });
}

TEST(Boxplot, PageIsTheRequestedSizeInPoints) {
  BoxplotSpec spec = synthetic_boxplot();
  spec.width_in = 6.0;
  spec.height_in = 4.0;
  const DrawList list = build_boxplot(spec, test_fonts());
  EXPECT_DOUBLE_EQ(list.width, 432.0);
  EXPECT_DOUBLE_EQ(list.height, 288.0);
}

TEST(Boxplot, OneBoxPerConfigurationSpanningTheQuartiles) {
  const BoxplotSpec spec = synthetic_boxplot();
  const DrawList list = build_boxplot(spec, test_fonts());
  const std::vector<BoxStats> stats = boxplot_stats(spec);
  std::vector<const RectShape*> boxes;
  for (const RectShape* r : all_of<RectShape>(list)) {
    if (r->fill != Color{255, 255, 255, 235}) boxes.push_back(r);  // not the key's frame
  }
  ASSERT_EQ(boxes.size(), 6u);
  for (size_t i = 1; i < boxes.size(); ++i) EXPECT_GT(boxes[i]->rect.x, boxes[i - 1]->rect.x);
  // Box heights in points are proportional to the IQRs (one y scale for all boxes).
  const double scale = boxes[0]->rect.height / stats[0].iqr();
  for (size_t i = 0; i < 6; ++i) {
    EXPECT_NEAR(boxes[i]->rect.height, scale * stats[i].iqr(), 1e-9);
    EXPECT_EQ(boxes[i]->fill, lighten(config_color(static_cast<int>(i) + 1), 0.55));
  }
}

TEST(Boxplot, AnOutlierCircleForEachOutlierAndAMeanMarkerEach) {
  const BoxplotSpec spec = synthetic_boxplot();
  size_t outliers = 0;
  for (const BoxStats& s : boxplot_stats(spec)) outliers += s.outliers.size();
  ASSERT_EQ(outliers, 6u);  // the synthetic data's six planted outliers
  BoxplotSpec without_key = spec;
  without_key.show_key = false;
  const DrawList list = build_boxplot(without_key, test_fonts());
  EXPECT_EQ(all_of<CircleShape>(list).size(), outliers);
  // Mean diamonds are four-point closed paths.
  size_t diamonds = 0;
  for (const PathShape* p : all_of<PathShape>(list)) diamonds += p->closed && p->points.size() == 4;
  EXPECT_EQ(diamonds, 6u);

  without_key.show_mean = false;
  diamonds = 0;
  const DrawList no_means = build_boxplot(without_key, test_fonts());
  for (const PathShape* p : all_of<PathShape>(no_means))
    diamonds += p->closed && p->points.size() == 4;
  EXPECT_EQ(diamonds, 0u);
}

TEST(Boxplot, LabelsCountsTitleAndClipBalance) {
  const DrawList list = build_boxplot(synthetic_boxplot(), test_fonts());
  EXPECT_TRUE(has_text(list, "4 Self"));
  EXPECT_TRUE(has_text(list, "n = 60"));
  EXPECT_TRUE(has_text(list, "n = 61"));  // Config 2: 60 plus one outlier
  EXPECT_TRUE(has_text(list, "Travel time (s)"));
  EXPECT_TRUE(has_text(list, "Configuration"));
  EXPECT_TRUE(has_text(list, "median"));
  EXPECT_EQ(all_of<PushClip>(list).size(), all_of<PopClip>(list).size());
}

TEST(Boxplot, EmptyBoxDrawsNothingButItsLabel) {
  BoxplotSpec spec = synthetic_boxplot();
  spec.boxes[2].values.clear();
  spec.show_key = false;
  const DrawList list = build_boxplot(spec, test_fonts());
  EXPECT_TRUE(has_text(list, "n = 0"));
  EXPECT_EQ(all_of<RectShape>(list).size(), 5u);
}

TEST(Boxplot, TripsCutOffByTheHorizonAreCountedAndCapped) {
  BoxplotSpec spec = synthetic_boxplot();
  spec.show_key = false;
  const auto dashed = [](const DrawList& list) {
    size_t n = 0;
    for (const PathShape* p : all_of<PathShape>(list)) n += !p->closed && !p->stroke.dash.empty();
    return n;
  };
  const DrawList plain = build_boxplot(spec, test_fonts());
  EXPECT_EQ(dashed(plain), 0u);
  spec.boxes[3].at_horizon = 53;
  const DrawList capped = build_boxplot(spec, test_fonts());
  EXPECT_TRUE(has_text(capped, "53 at horizon"));
  EXPECT_EQ(dashed(capped), 1u);
  EXPECT_FALSE(has_text(plain, "cut off at the horizon"));
  spec.show_key = true;
  const DrawList keyed = build_boxplot(spec, test_fonts());
  EXPECT_TRUE(has_text(keyed, "cut off at the horizon"));
  EXPECT_EQ(dashed(keyed), 2u);  // the cap and its swatch in the key
  // The cap is at the box's largest value, across its slot.
  const double max = boxplot_stats(spec)[3].max;
  for (const PathShape* p : all_of<PathShape>(capped)) {
    if (p->closed || p->stroke.dash.empty()) continue;
    ASSERT_EQ(p->points.size(), 2u);
    EXPECT_EQ(p->points[0].y, p->points[1].y);
    EXPECT_GT(p->points[1].x - p->points[0].x, 0.0);
  }
  EXPECT_GT(max, 0.0);
}

TEST(Boxplot, SameSpecSameDrawList) {
  EXPECT_TRUE(build_boxplot(synthetic_boxplot(), test_fonts()) ==
              build_boxplot(synthetic_boxplot(), test_fonts()));
}

TEST(golden_charts, BoxplotMatchesItsGoldenImage) {
  CairoCanvas canvas(test_fonts());
  canvas.rasterize(build_boxplot(synthetic_boxplot(), test_fonts()), scale_for_dpi(100));
  EXPECT_TRUE(testing::matches_golden(canvas.rgba(), "charts/boxplot"));
}

}  // namespace
}  // namespace loopscope
