#include "render/charts/box_stats.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace loopscope {
namespace {

// Every expected value below is worked by hand with numpy's "linear" rule:
// h = (n - 1) p, q = x[floor h] + (h - floor h) (x[floor h + 1] - x[floor h]).

TEST(LinearQuantile, InterpolatesBetweenOrderStatistics) {
  const std::vector<double> x{1, 2, 3, 4};
  EXPECT_DOUBLE_EQ(linear_quantile(x, 0.25), 1.75);  // h = 0.75
  EXPECT_DOUBLE_EQ(linear_quantile(x, 0.5), 2.5);    // h = 1.5
  EXPECT_DOUBLE_EQ(linear_quantile(x, 0.75), 3.25);  // h = 2.25
  EXPECT_DOUBLE_EQ(linear_quantile(x, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(linear_quantile(x, 1.0), 4.0);
}

TEST(LinearQuantile, ExactOnAnOrderStatistic) {
  const std::vector<double> x{10, 20, 30, 40, 50};  // n - 1 = 4: quartiles fall on points
  EXPECT_DOUBLE_EQ(linear_quantile(x, 0.25), 20.0);
  EXPECT_DOUBLE_EQ(linear_quantile(x, 0.5), 30.0);
  EXPECT_DOUBLE_EQ(linear_quantile(x, 0.75), 40.0);
}

TEST(BoxStats, SmallSampleWithoutOutliers) {
  const std::vector<double> x{4, 1, 3, 2};  // order does not matter
  const BoxStats s = compute_box_stats(x);
  EXPECT_EQ(s.n, 4);
  EXPECT_DOUBLE_EQ(s.q1, 1.75);
  EXPECT_DOUBLE_EQ(s.median, 2.5);
  EXPECT_DOUBLE_EQ(s.q3, 3.25);
  EXPECT_DOUBLE_EQ(s.iqr(), 1.5);
  // Fences -0.5 and 5.5 hold every point: the whiskers reach the extremes.
  EXPECT_DOUBLE_EQ(s.whisker_low, 1.0);
  EXPECT_DOUBLE_EQ(s.whisker_high, 4.0);
  EXPECT_TRUE(s.outliers.empty());
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.max, 4.0);
}

TEST(BoxStats, HighOutlierBeyondTheFence) {
  const std::vector<double> x{1, 2, 3, 4, 5, 6, 7, 8, 9, 100};
  const BoxStats s = compute_box_stats(x);
  EXPECT_DOUBLE_EQ(s.q1, 3.25);     // h = 2.25
  EXPECT_DOUBLE_EQ(s.median, 5.5);  // h = 4.5
  EXPECT_DOUBLE_EQ(s.q3, 7.75);     // h = 6.75
  // IQR 4.5: fences -3.5 and 14.5.
  EXPECT_DOUBLE_EQ(s.whisker_low, 1.0);
  EXPECT_DOUBLE_EQ(s.whisker_high, 9.0);
  ASSERT_EQ(s.outliers.size(), 1u);
  EXPECT_DOUBLE_EQ(s.outliers[0], 100.0);
  EXPECT_DOUBLE_EQ(s.mean, 14.5);
}

TEST(BoxStats, OutliersOnBothSidesAscending) {
  const std::vector<double> x{50, -40, 10, 11, 12, 13, 14, 15, 16, 17, 18, -41};
  const BoxStats s = compute_box_stats(x);
  // Sorted: -41 -40 10 11 12 13 14 15 16 17 18 50; n - 1 = 11.
  EXPECT_DOUBLE_EQ(s.q1, 10.75);  // h = 2.75: 10 + 0.75
  EXPECT_DOUBLE_EQ(s.median, 13.5);
  EXPECT_DOUBLE_EQ(s.q3, 16.25);  // h = 8.25: 16 + 0.25
  // IQR 5.5: fences 2.5 and 24.5.
  EXPECT_DOUBLE_EQ(s.whisker_low, 10.0);
  EXPECT_DOUBLE_EQ(s.whisker_high, 18.0);
  EXPECT_EQ(s.outliers, (std::vector<double>{-41, -40, 50}));
}

TEST(BoxStats, PointOnTheFenceIsNotAnOutlier) {
  // Q1 = 2, Q3 = 4 (n - 1 = 4), IQR 2: the high fence is exactly 7.
  const std::vector<double> x{1, 2, 3, 4, 7};
  const BoxStats s = compute_box_stats(x);
  EXPECT_DOUBLE_EQ(s.q1, 2.0);
  EXPECT_DOUBLE_EQ(s.q3, 4.0);
  EXPECT_DOUBLE_EQ(s.whisker_high, 7.0);
  EXPECT_TRUE(s.outliers.empty());
}

TEST(BoxStats, TiesCollapseTheBox) {
  const std::vector<double> x{2, 2, 2, 2, 2, 10};
  const BoxStats s = compute_box_stats(x);
  EXPECT_DOUBLE_EQ(s.q1, 2.0);
  EXPECT_DOUBLE_EQ(s.median, 2.0);
  EXPECT_DOUBLE_EQ(s.q3, 2.0);  // h = 3.75, between two 2s
  // IQR 0: the fences sit on the box, the whiskers have no length, 10 is an outlier.
  EXPECT_DOUBLE_EQ(s.whisker_low, 2.0);
  EXPECT_DOUBLE_EQ(s.whisker_high, 2.0);
  EXPECT_EQ(s.outliers, std::vector<double>{10.0});
  EXPECT_DOUBLE_EQ(s.mean, 20.0 / 6.0);
}

TEST(BoxStats, WhiskerNeverReachesIntoTheBox) {
  // Q3 = 25 is interpolated between 0 and 100 (h = 2.25); IQR 25, high fence 62.5. The
  // largest point inside the fence (0) lies below Q3, so the whisker ends at Q3, as in
  // matplotlib.
  const std::vector<double> x{0, 0, 0, 100};
  const BoxStats s = compute_box_stats(x);
  EXPECT_DOUBLE_EQ(s.q1, 0.0);
  EXPECT_DOUBLE_EQ(s.q3, 25.0);
  EXPECT_DOUBLE_EQ(s.whisker_high, 25.0);
  EXPECT_DOUBLE_EQ(s.whisker_low, 0.0);
  EXPECT_EQ(s.outliers, std::vector<double>{100.0});
}

TEST(BoxStats, OneValue) {
  const std::vector<double> x{7.5};
  const BoxStats s = compute_box_stats(x);
  EXPECT_EQ(s.n, 1);
  for (double v : {s.q1, s.median, s.q3, s.whisker_low, s.whisker_high, s.mean}) {
    EXPECT_DOUBLE_EQ(v, 7.5);
  }
  EXPECT_TRUE(s.outliers.empty());
}

TEST(BoxStats, TwoValues) {
  const std::vector<double> x{7, 3};
  const BoxStats s = compute_box_stats(x);
  EXPECT_DOUBLE_EQ(s.q1, 4.0);  // h = 0.25: 3 + 0.25 * 4
  EXPECT_DOUBLE_EQ(s.median, 5.0);
  EXPECT_DOUBLE_EQ(s.q3, 6.0);
  EXPECT_DOUBLE_EQ(s.whisker_low, 3.0);
  EXPECT_DOUBLE_EQ(s.whisker_high, 7.0);
}

TEST(BoxStats, NoValues) {
  const BoxStats s = compute_box_stats(std::vector<double>{});
  EXPECT_EQ(s.n, 0);
  EXPECT_TRUE(std::isnan(s.median));
  EXPECT_TRUE(s.outliers.empty());
}

TEST(BoxStats, WiderWhiskerFactorKeepsMorePoints) {
  const std::vector<double> x{1, 2, 3, 4, 5, 6, 7, 8, 9, 20};
  EXPECT_EQ(compute_box_stats(x, 1.5).outliers.size(), 1u);  // high fence 14.5
  EXPECT_TRUE(compute_box_stats(x, 3.0).outliers.empty());   // high fence 21.25
}

}  // namespace
}  // namespace loopscope
