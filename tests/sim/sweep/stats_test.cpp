#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/sweep/stats.h"

namespace loopscope {
namespace {

TEST(SweepStats, StudentQuantileMatchesPublishedTables) {
  // t_{0.975, df} as statistical tables print them (e.g. NIST/SEMATECH e-Handbook 1.3.6.7.2);
  // df 200 and 201 straddle the switch from the exact sum to the Cornish-Fisher expansion.
  const std::vector<std::pair<int, double>> table = {
      {1, 12.706204736},  {2, 4.302652730},   {3, 3.182446305},   {4, 2.776445105},
      {5, 2.570581836},   {10, 2.228138852},  {29, 2.045229642},  {30, 2.042272456},
      {100, 1.983971519}, {200, 1.971896224}, {201, 1.971836507}, {1000, 1.962339081}};
  for (auto [df, t] : table) EXPECT_NEAR(student_t_quantile(0.975, df), t, 2e-6) << df;
}

TEST(SweepStats, CdfIsSymmetricAndInvertsTheQuantile) {
  for (int df : {1, 2, 3, 7, 8, 50}) {
    EXPECT_DOUBLE_EQ(student_t_cdf(0.0, df), 0.5) << df;
    EXPECT_NEAR(student_t_cdf(-1.3, df) + student_t_cdf(1.3, df), 1.0, 1e-14) << df;
    EXPECT_NEAR(student_t_cdf(student_t_quantile(0.9, df), df), 0.9, 1e-12) << df;
  }
  // df = 1 is the Cauchy distribution: F(t) = 1/2 + atan(t)/pi.
  EXPECT_NEAR(student_t_cdf(2.0, 1), 0.5 + std::atan(2.0) / M_PI, 1e-15);
}

TEST(SweepStats, MeanAndIntervalOfKnownSample) {
  const std::vector<double> v = {1.0, 2.0, 3.0};  // mean 2, s = 1
  const MeanCi ci = mean_ci95(v);
  EXPECT_EQ(ci.n, 3);
  EXPECT_DOUBLE_EQ(ci.mean, 2.0);
  const double half = 4.302652730 / std::sqrt(3.0);
  EXPECT_NEAR(ci.lo, 2.0 - half, 1e-8);
  EXPECT_NEAR(ci.hi, 2.0 + half, 1e-8);
}

TEST(SweepStats, ConstantSampleHasZeroWidthAndOneValueHasNone) {
  const std::vector<double> same = {4.5, 4.5, 4.5, 4.5};
  const MeanCi a = mean_ci95(same);
  EXPECT_EQ(a.lo, 4.5);
  EXPECT_EQ(a.hi, 4.5);
  const std::vector<double> one = {7.0};
  const MeanCi b = mean_ci95(one);
  EXPECT_EQ(b.mean, 7.0);
  EXPECT_TRUE(std::isnan(b.lo));
  EXPECT_TRUE(std::isnan(b.hi));
  EXPECT_TRUE(std::isnan(mean_ci95(std::vector<double>{}).mean));
}

}  // namespace
}  // namespace loopscope
