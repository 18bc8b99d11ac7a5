#include "render/charts/axis_ticks.h"

#include <gtest/gtest.h>

#include <cmath>

namespace loopscope {
namespace {

// The step's mantissa: 1, 2 or 5.
double mantissa(double step) { return step / std::pow(10.0, std::floor(std::log10(step) + 1e-9)); }

TEST(NiceTicks, TravelTimesUpToThreeHundred) {
  const AxisTicks t = nice_ticks(0.0, 312.0);
  EXPECT_DOUBLE_EQ(t.step, 50.0);
  EXPECT_DOUBLE_EQ(t.lo, 0.0);
  EXPECT_DOUBLE_EQ(t.hi, 350.0);
  EXPECT_EQ(t.values.size(), 8u);
  EXPECT_EQ(t.decimals, 0);
}

TEST(NiceTicks, BoundOnAStepAddsNoTick) {
  const AxisTicks t = nice_ticks(0.0, 1.0);
  EXPECT_DOUBLE_EQ(t.hi, 1.0);
  EXPECT_DOUBLE_EQ(t.step, 0.2);
  EXPECT_EQ(t.decimals, 1);
  EXPECT_EQ(format_tick(t.values[3], t.decimals), "0.6");  // 3 * 0.2, not 0.6000000000000001
}

TEST(NiceTicks, CoverTheDataWithOneTwoFiveStepsForManyRanges) {
  for (double lo : {-37.0, -1.0, 0.0, 0.001, 3.0, 22.5, 1000.0}) {
    for (double span : {0.004, 0.3, 1.0, 7.0, 55.0, 312.0, 9999.0}) {
      const double hi = lo + span;
      const AxisTicks t = nice_ticks(lo, hi, 6);
      SCOPED_TRACE(testing::Message() << lo << ".." << hi);
      // Covered up to floating-point noise (a bound that is a multiple of the step, give or
      // take an ulp, adds no tick).
      EXPECT_LE(t.lo, lo + 1e-9 * t.step);
      EXPECT_GE(t.hi, hi - 1e-9 * t.step);
      const double m = mantissa(t.step);
      EXPECT_TRUE(std::abs(m - 1) < 1e-9 || std::abs(m - 2) < 1e-9 || std::abs(m - 5) < 1e-9) << m;
      EXPECT_GE(t.values.size(), 2u);
      EXPECT_LE(t.values.size(), 10u);
      for (size_t i = 1; i < t.values.size(); ++i) {
        EXPECT_NEAR(t.values[i] - t.values[i - 1], t.step, 1e-9 * t.step);
      }
      // Less than one step of empty axis at either end.
      EXPECT_LT(lo - t.lo, t.step + 1e-9 * t.step);
      EXPECT_LT(t.hi - hi, t.step + 1e-9 * t.step);
    }
  }
}

TEST(NiceTicks, DegenerateAndReversedRanges) {
  const AxisTicks zero = nice_ticks(0.0, 0.0);
  EXPECT_LT(zero.lo, 0.0);
  EXPECT_GT(zero.hi, 0.0);
  const AxisTicks one = nice_ticks(5.0, 5.0);
  EXPECT_LT(one.lo, 5.0);
  EXPECT_GT(one.hi, 5.0);
  const AxisTicks reversed = nice_ticks(10.0, 0.0);
  EXPECT_DOUBLE_EQ(reversed.lo, 0.0);
  EXPECT_DOUBLE_EQ(reversed.hi, 10.0);
}

TEST(NiceTicks, ZeroIsATickWithoutSign) {
  const AxisTicks t = nice_ticks(-0.5, 0.5);
  bool found = false;
  for (double v : t.values) {
    if (v == 0.0) {
      EXPECT_FALSE(std::signbit(v));
      EXPECT_EQ(format_tick(v, t.decimals), "0.0");
      found = true;
    }
  }
  EXPECT_TRUE(found);
}

TEST(FormatTick, FixedDigitsLocaleIndependent) {
  EXPECT_EQ(format_tick(150.0, 0), "150");
  EXPECT_EQ(format_tick(0.25, 2), "0.25");
  EXPECT_EQ(format_tick(-2.5, 1), "-2.5");
  EXPECT_EQ(format_tick(-0.0001, 2), "0.00");
}

}  // namespace
}  // namespace loopscope
