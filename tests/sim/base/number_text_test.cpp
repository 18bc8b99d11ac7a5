#include "sim/base/number_text.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>

#include <nlohmann/json.hpp>

namespace loopscope {
namespace {

TEST(NumberText, JsonLayoutIsNlohmannsOnEveryShape) {
  // Values where nlohmann's Grisu2 and to_chars agree on the digits: the layout must match
  // dump() exactly (positional from 1e-4 to 1e15, "2.0", exponents with two digits).
  const double cases[] = {0.0,     -0.0,    1.0,     2.0,      -3.0,     0.5,     36.3,
                          1200.0,  1e15,    1e16,    123456789012345.0,    0.0001,  0.00012,
                          1e-5,    1.5e-7,  1.5e20,  -2.5e-300, 1e100,   5e-324,  1e-4,
                          999999999999999.9, std::numeric_limits<double>::max(),
                          std::numeric_limits<double>::min()};
  for (double v : cases) EXPECT_EQ(json_number(v), nlohmann::json(v).dump()) << v;
}

TEST(NumberText, JsonNonFiniteIsNull) {
  EXPECT_EQ(json_number(std::numeric_limits<double>::infinity()), "null");
  EXPECT_EQ(json_number(std::nan("")), "null");
}

TEST(NumberText, JsonReadsBackToTheSameDoubleAndIsNeverLongerThanNlohmann) {
  std::mt19937_64 rng(7);
  int differ = 0;
  for (int i = 0; i < 200000; ++i) {
    uint64_t bits = rng();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    if (!std::isfinite(v)) continue;
    const std::string ours = json_number(v);
    EXPECT_EQ(std::strtod(ours.c_str(), nullptr), v) << ours;
    const std::string theirs = nlohmann::json(v).dump();
    EXPECT_LE(ours.size(), theirs.size()) << ours << " vs " << theirs;
    differ += ours != theirs;
  }
  // nlohmann's Grisu2 misses the shortest form for a few values in a thousand.
  EXPECT_LT(differ, 2000);
}

TEST(NumberText, KnownGrisuMissIsShortened) {
  // The one number of the paper job that changed: the same double, one digit shorter.
  EXPECT_EQ(nlohmann::json(41.124461579442404).dump(), "41.124461579442404");
  EXPECT_EQ(json_number(41.124461579442404), "41.1244615794424");
  EXPECT_EQ(41.1244615794424, 41.124461579442404);
}

TEST(NumberText, ShortestForCsvAndMessages) {
  EXPECT_EQ(shortest_number(50.0), "50");
  EXPECT_EQ(shortest_number(0.1), "0.1");
  EXPECT_EQ(shortest_number(1e21), "1e+21");
  EXPECT_EQ(shortest_number(std::nan("")), "");
  EXPECT_EQ(shortest_number(-std::numeric_limits<double>::infinity()), "-inf");
}

TEST(NumberText, FixedHasNoNegativeZero) {
  EXPECT_EQ(fixed_number(-0.04, 1), "0.0");
  EXPECT_EQ(fixed_number(2.25, 1), "2.2");
  EXPECT_EQ(fixed_number(-1.25, 2), "-1.25");
  EXPECT_EQ(fixed_number(std::nan(""), 2), "");
}

}  // namespace
}  // namespace loopscope
