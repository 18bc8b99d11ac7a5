#include "sim/rng.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <climits>
#include <vector>

namespace loopscope {
namespace {

// Pinned from an independent Python implementation of splitmix64 + xoshiro256**: a change
// here changes every generated network and every experiment draw.
TEST(Rng, FixedSeedGivesPinnedOutputs) {
  Rng zero(0);
  EXPECT_EQ(zero.next(), 0x99ec5f36cb75f2b4ULL);
  EXPECT_EQ(zero.next(), 0xbf6e1f784956452aULL);
  EXPECT_EQ(zero.next(), 0x1a5f849d4933e6e0ULL);
  EXPECT_EQ(zero.next(), 0x6aa594f1262d2d2cULL);

  Rng paper(86161);
  EXPECT_EQ(paper.next(), 0x4b09990cf9bee758ULL);
  EXPECT_EQ(paper.next(), 0xc613d09bde5b05e9ULL);
  EXPECT_EQ(paper.next(), 0x2161605ef2612241ULL);
  EXPECT_EQ(paper.next(), 0x2dced67373fd5169ULL);
}

TEST(Rng, Uniform01UsesTheTop53Bits) {
  Rng rng(0);
  EXPECT_EQ(rng.uniform01(), static_cast<double>(0x99ec5f36cb75f2b4ULL >> 11) * 0x1.0p-53);
}

TEST(Rng, Uniform01StaysInHalfOpenUnitInterval) {
  Rng rng(7);
  double lo = 1.0, hi = 0.0;
  for (int i = 0; i < 100000; ++i) {
    const double u = rng.uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    lo = std::min(lo, u);
    hi = std::max(hi, u);
  }
  EXPECT_LT(lo, 0.001);
  EXPECT_GT(hi, 0.999);
}

TEST(Rng, UniformStaysInRange) {
  Rng rng(11);
  for (int i = 0; i < 10000; ++i) {
    const double u = rng.uniform(-3.5, 2.0);
    ASSERT_GE(u, -3.5);
    ASSERT_LT(u, 2.0);
  }
}

TEST(Rng, UniformIntStaysInRangeAndHitsEveryValue) {
  Rng rng(42);
  std::vector<int> hits(13, 0);
  for (int i = 0; i < 13000; ++i) {
    const int v = rng.uniform_int(-6, 6);
    ASSERT_GE(v, -6);
    ASSERT_LE(v, 6);
    ++hits[v + 6];
  }
  for (int h : hits) {
    EXPECT_GT(h, 800);  // expected 1000 each; a biased or stuck generator falls far below
    EXPECT_LT(h, 1200);
  }
  EXPECT_EQ(rng.uniform_int(5, 5), 5);
}

TEST(Rng, UniformIntCoversTheWholeIntRange) {
  Rng rng(3);
  bool negative = false, positive = false;
  for (int i = 0; i < 64; ++i) {
    const int v = rng.uniform_int(INT_MIN, INT_MAX);
    negative = negative || v < 0;
    positive = positive || v > 0;
  }
  EXPECT_TRUE(negative);
  EXPECT_TRUE(positive);
}

TEST(Rng, SameSeedSameStreamDifferentSeedDifferentStream) {
  Rng a(123), b(123), c(124);
  bool differs = false;
  for (int i = 0; i < 16; ++i) {
    const uint64_t x = a.next();
    EXPECT_EQ(x, b.next());
    differs = differs || x != c.next();
  }
  EXPECT_TRUE(differs);
}

TEST(Rng, MixSeedIsPinnedAndOrderSensitive) {
  EXPECT_EQ(mix_seed(1, 2), 0x081a5c1377856b73ULL);
  EXPECT_EQ(mix_seed(2, 1), 0xf2826f98653e9e57ULL);
  EXPECT_EQ(derive_seed(86161, {1, 2}), 0x81a8a5f9a8f87a73ULL);
  EXPECT_EQ(derive_seed(86161, {1, 2}), mix_seed(mix_seed(86161, 1), 2));
  EXPECT_EQ(derive_seed(86161, {}), 86161u);
  EXPECT_NE(derive_seed(86161, {1, 2}), derive_seed(86161, {2, 1}));
}

}  // namespace
}  // namespace loopscope
