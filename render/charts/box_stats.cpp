#include "render/charts/box_stats.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace loopscope {

double linear_quantile(std::span<const double> sorted, double p) {
  assert(!sorted.empty() && "linear_quantile needs at least one value");
  assert(p >= 0.0 && p <= 1.0 && "a quantile's p lies in [0, 1]");
  const double h = static_cast<double>(sorted.size() - 1) * p;
  const double lower = std::floor(h);
  const size_t i = static_cast<size_t>(lower);
  if (i + 1 >= sorted.size()) return sorted.back();
  const double t = h - lower;
  const double a = sorted[i];
  const double b = sorted[i + 1];
  // numpy's _lerp: interpolating from the nearer end keeps q exact at t = 1 and monotone.
  return t >= 0.5 ? b - (b - a) * (1.0 - t) : a + (b - a) * t;
}

BoxStats compute_box_stats(std::span<const double> values, double whisker_iqr) {
  BoxStats s;
  s.n = static_cast<int>(values.size());
  if (values.empty()) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    s.q1 = s.median = s.q3 = s.whisker_low = s.whisker_high = s.mean = s.min = s.max = nan;
    return s;
  }
  std::vector<double> x(values.begin(), values.end());
  std::sort(x.begin(), x.end());
  assert(std::isfinite(x.front()) && std::isfinite(x.back()) && "box statistics need finite data");

  // Summed in the order given, so the mean does not depend on the sort.
  double sum = 0.0;
  for (double v : values) sum += v;
  s.mean = sum / static_cast<double>(values.size());
  s.min = x.front();
  s.max = x.back();
  s.q1 = linear_quantile(x, 0.25);
  s.median = linear_quantile(x, 0.5);
  s.q3 = linear_quantile(x, 0.75);

  const double low_fence = s.q1 - whisker_iqr * s.iqr();
  const double high_fence = s.q3 + whisker_iqr * s.iqr();
  // The most extreme points inside the fences; when there is none on a side (or it lies
  // inside the box), matplotlib ends that whisker at the box.
  const auto first_in = std::lower_bound(x.begin(), x.end(), low_fence);
  s.whisker_low = (first_in != x.end() && *first_in <= s.q1) ? *first_in : s.q1;
  const auto past_in = std::upper_bound(x.begin(), x.end(), high_fence);
  s.whisker_high = (past_in != x.begin() && *(past_in - 1) >= s.q3) ? *(past_in - 1) : s.q3;

  for (double v : x) {
    if (v < s.whisker_low || v > s.whisker_high) s.outliers.push_back(v);
  }
  return s;
}

}  // namespace loopscope
